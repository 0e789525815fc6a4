#!/usr/bin/env bash
# Installs what hins needs on Debian 12 (idempotent: packages already present are skipped).
# Usage: toolchain/setup.sh            host build, tests, cross compilers for the presets
#        HINS_SETUP_QUIET=1 toolchain/setup.sh   (less output)
set -euo pipefail

packages=(
  # host build and tests
  build-essential cmake ninja-build pkg-config git
  libeigen3-dev libgtest-dev libgmock-dev libbenchmark-dev
  libtomlplusplus-dev nlohmann-json3-dev zlib1g-dev libcli11-dev
  libgpiod-dev  # platform/linux: data-ready and PPS edges (libgpiod 1.6, Debian 12)
  nodejs $(command -v npm >/dev/null 2>&1 || echo npm)  # DBC test (tests/telemetry); some nodejs builds bundle npm
  # plots written by hins-sim run
  gnuplot-nox
  # benchmarks by instruction count
  valgrind
  # cross toolchains of the presets (aarch64-linux, armhf-linux, cortex-m7)
  gcc-arm-none-eabi libstdc++-arm-none-eabi-newlib libnewlib-arm-none-eabi
  g++-aarch64-linux-gnu g++-arm-linux-gnueabihf
  # cross-built tests run under qemu-user
  qemu-user-static
  # the Cortex-M7 images run on the emulated mps2-an500 board (tests/target, docs/cortex-m7.md);
  # python3 runs its comparison and budget scripts
  qemu-system-arm python3
  # packaging (cpack DEB: dpkg-shlibdeps) and its install test into a fresh Debian root
  dpkg-dev file debootstrap
)

# Target libraries of the Linux board presets (and GoogleTest / Google Benchmark for their tests),
# through Debian multiarch. Multi-Arch: same
# packages must match the host's version, so installing them may also upgrade the host's
# libc6 (and zlib1g, ...) to the mirror's current point release.
foreign_arches=(arm64 armhf)
target_packages=(libstdc++6 zlib1g-dev libtomlplusplus-dev libgpiod-dev
                 libgtest-dev libgmock-dev libbenchmark-dev)
for arch in "${foreign_arches[@]}"; do
  for p in "${target_packages[@]}"; do packages+=("$p:$arch"); done
done

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

# The DBC test's one npm dependency (candied, pinned by package-lock.json), installed here so
# that the test suite itself runs offline; skipped when the installed tree matches the lock file.
install_dbc_check_modules() {
  local dir
  dir="$(cd "$(dirname "$0")/.." && pwd)/tests/telemetry/dbc_check"
  if ! cmp -s "$dir/package-lock.json" "$dir/node_modules/.hins-package-lock.json" 2>/dev/null; then
    echo "setup: npm ci in tests/telemetry/dbc_check"
    (cd "$dir" && npm ci --no-audit --no-fund --loglevel=error)
    cp "$dir/package-lock.json" "$dir/node_modules/.hins-package-lock.json"
  fi
}

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  install_dbc_check_modules
  exit 0
fi

echo "setup: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
for arch in "${foreign_arches[@]}"; do
  if ! dpkg --print-foreign-architectures | grep -qx "$arch"; then
    echo "setup: adding the dpkg architecture $arch (multiarch)"
    $SUDO dpkg --add-architecture "$arch"
  fi
done
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
install_dbc_check_modules
echo "setup: done"
