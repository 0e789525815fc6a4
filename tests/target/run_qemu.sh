#!/usr/bin/env bash
# Runs an mps2-an500 image under qemu-system-arm with semihosting (its stdout and exit status
# are the image's; with semihosting off the first BKPT would lock the core up).
# Usage: run_qemu.sh IMAGE [ARG ...]   (ARGs become the image's semihosting command line)
# Exits 77 (skip) only when qemu-system-arm is not installed.
set -euo pipefail
image=$1
shift
if ! command -v qemu-system-arm >/dev/null 2>&1; then
  echo "SKIPPED: qemu-system-arm not found (Debian: apt-get install qemu-system-arm; toolchain/setup.sh)"
  exit 77
fi
cfg="enable=on,target=native,arg=$(basename "$image")"
for a in "$@"; do cfg="$cfg,arg=$a"; done
exec timeout 600 qemu-system-arm -M mps2-an500 -display none -monitor none -icount shift=0,sleep=off \
  -serial stdio -semihosting-config "$cfg" -kernel "$image"
