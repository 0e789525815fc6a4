#!/usr/bin/env bash
# The fault path on the target: the replay image told to fault reads unmapped memory (a precise
# BusFault), the handler records the cause in .noinit, the watchdog (never kicked again) resets
# the board, and the image after the reset finds the record: exit status 10 means it was the
# BusFault that was injected (11: another exception was recorded).
# Then the watchdog itself: the image told to hang stops after 100 cycles of a 3 s seed flight
# (flown by HINS_SIM, packed by PACK_TOOL) without kicking it; the first expiry (50 ms) raises
# the NMI, recorded as a fault, the second resets, and the image after the reset exits 12.
# Usage: run_fault_test.sh IMAGE WORK_DIR [HINS_SIM PACK_TOOL]
set -uo pipefail
image=$1 work=$2 sim=${3:-} pack=${4:-}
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
[ -z "$sim" ] && exit 0
"$sim" run seed --out "$work/run" --set scenario.duration_s=3 --no-plots >/dev/null || exit 1
"$pack" --sensors "$work/run/sensors.csv" --gnss "$work/run/gnss.csv" --alt "$work/run/alt.csv" --config seed \
  --set scenario.duration_s=3 --out "$work/flight.bin" || exit 1
flight=$work/flight.bin
out=$(bash "$(dirname "$0")/run_qemu.sh" "$image" "$flight" "$work/hang.out" hang)
status=$?
echo "$out"
if [ "$status" -ne 12 ]; then
  echo "FAIL: exit status $status, expected 12 (the watchdog's NMI recorded, then its reset)"
  exit 1
fi
for expect in "hanging after 100 cycles" "FAULT exception 2" "reset by the watchdog after a fault: exception 2"; do
  if ! grep -q "$expect" <<<"$out"; then
    echo "FAIL: the log lacks \"$expect\""
    exit 1
  fi
done
echo "OK: unkicked watchdog: NMI recorded, then the reset"
