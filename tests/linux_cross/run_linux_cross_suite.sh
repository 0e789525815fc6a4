#!/usr/bin/env bash
# Configures the source tree for a Linux board with its toolchain file in a fresh build folder,
# builds it and runs its tests under qemu-user through CTest (the toolchain file sets
# CMAKE_CROSSCOMPILING_EMULATOR; see toolchain/linux-cross-common.cmake).
# Usage: run_linux_cross_suite.sh <cmake> <ctest> <generator> <source dir> <build dir> <toolchain file> ci|full
#   ci    builds hins-fw, hins-tlm and the executables of the CI subset (the target
#         hins_cross_ci, tests/CMakeLists.txt: HINS_CROSS_CI_TESTS) and runs their tests (label
#         cross_ci): what .ci/run affords.
#   full  builds everything and runs every test except those labelled `long`.
# Exits 77 (the test's SKIP_RETURN_CODE) only when the cross compiler or qemu-user is missing.
set -euo pipefail
cmake_bin=$1 ctest_bin=$2 generator=$3 src=$4 build=$5 toolchain=$6 mode=$7

triplet=$(sed -n 's/^set(HINS_CROSS_TRIPLET \(.*\))$/\1/p' "$toolchain")
qemu=$(sed -n 's/^set(HINS_QEMU_NAME \(.*\))$/\1/p' "$toolchain")
if ! command -v "$triplet-g++" >/dev/null 2>&1; then
  echo "SKIPPED: $triplet-g++ not found on PATH (toolchain/setup.sh installs the cross compilers)"
  exit 77
fi
if ! command -v "$qemu-static" >/dev/null 2>&1 && ! command -v "$qemu" >/dev/null 2>&1; then
  echo "SKIPPED: $qemu(-static) not found on PATH (toolchain/setup.sh installs qemu-user-static)"
  exit 77
fi

# The host's flag variables must not leak into the target build (e.g. -fsanitize, -march).
unset CFLAGS CXXFLAGS CPPFLAGS LDFLAGS
start=$(date +%s)
rm -rf "$build"
"$cmake_bin" -S "$src" -B "$build" -G "$generator" \
  -DCMAKE_TOOLCHAIN_FILE="$toolchain" -DCMAKE_BUILD_TYPE=Release
case "$mode" in
  ci)
    "$cmake_bin" --build "$build" --target hins_cross_ci -j2
    built=$(date +%s)
    "$ctest_bin" --test-dir "$build" -L cross_ci -j2 --output-on-failure --no-tests=error --timeout 1500
    ;;
  full)
    "$cmake_bin" --build "$build" -j2
    built=$(date +%s)
    "$ctest_bin" --test-dir "$build" -LE long -j2 --output-on-failure --no-tests=error --timeout 7200
    ;;
  *) echo "mode must be ci or full, not $mode" >&2; exit 2 ;;
esac
end=$(date +%s)
echo "OK: $triplet ($mode): configure + build $((built - start)) s, tests under $qemu $((end - built)) s"
