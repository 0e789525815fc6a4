#!/usr/bin/env bash
# Configures the source tree with toolchain/cortex-m7.cmake into a fresh build folder and
# builds everything there. Cross-compiling turns HINS_BUILD_HOST_SIM off, so "everything" is
# the OS-free core (hal, firmware/*, drivers/*) and the bare-metal images of platform/cortex-m7
# with the target's unit-test images (tests/target/unit): the images tests/target runs (this
# test is their fixture). Headers that belong to a FILE_SET are also compiled one by one, so
# an OS header in a header-only target cannot hide.
# Usage: build_core_for_cortex_m7.sh <cmake> <generator> <source dir> <build dir>
# Exits 77 (the test's SKIP_RETURN_CODE) only when arm-none-eabi-g++ is not installed.
set -euo pipefail
cmake_bin=$1 generator=$2 src=$3 build=$4

if ! command -v arm-none-eabi-g++ >/dev/null 2>&1; then
  echo "SKIPPED: arm-none-eabi-g++ not found on PATH, cannot check the Cortex-M7 build" \
       "(Debian: apt-get install gcc-arm-none-eabi libstdc++-arm-none-eabi-newlib)"
  exit 77
fi

# The host's flag variables must not leak into the target build (e.g. -fsanitize, -march).
unset CFLAGS CXXFLAGS CPPFLAGS LDFLAGS
rm -rf "$build"
"$cmake_bin" -S "$src" -B "$build" -G "$generator" \
  -DCMAKE_TOOLCHAIN_FILE="$src/toolchain/cortex-m7.cmake" \
  -DCMAKE_BUILD_TYPE=MinSizeRel \
  -DCMAKE_VERIFY_INTERFACE_HEADER_SETS=ON
"$cmake_bin" --build "$build" -j2
if "$cmake_bin" --build "$build" --target help | grep -qw all_verify_interface_header_sets; then
  "$cmake_bin" --build "$build" --target all_verify_interface_header_sets -j2
fi
echo "OK: the OS-free core builds with $(arm-none-eabi-g++ --version | head -n1)"
