#!/usr/bin/env bash
# The fault path on the target: the replay image told to fault reads unmapped memory (a precise
# BusFault), the handler records the cause in .noinit, the watchdog (never kicked again) resets
# the board, and the image after the reset finds the record: exit status 10 means it was the
# BusFault that was injected (11: another exception was recorded).
# Usage: run_fault_test.sh IMAGE WORK_DIR
set -uo pipefail
image=$1 work=$2
rm -rf "$work" && mkdir -p "$work"
out=$(bash "$(dirname "$0")/run_qemu.sh" "$image" "$work/none.bin" "$work/none.out" fault)
status=$?
echo "$out"
[ "$status" -eq 77 ] && exit 77
if [ "$status" -ne 10 ]; then
  echo "FAIL: exit status $status, expected 10 (the recorded BusFault found after the watchdog reset)"
  exit 1
fi
# UART0: the fault as the handler reported it, then the boot after the reset with the record.
# CFSR 0x8200: BFARVALID | PRECISERR; BFAR the address read.
for expect in "FAULT exception 5 cfsr 0x00008200" "reset by the watchdog after a fault: exception 5 cfsr 0x00008200" "bfar 0x30000000 count 1"; do
  if ! grep -q "$expect" <<<"$out"; then
    echo "FAIL: the log lacks \"$expect\""
    exit 1
  fi
done
echo "OK: BusFault recorded, watchdog reset, record read after the reset"
