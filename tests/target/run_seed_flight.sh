#!/usr/bin/env bash
# The whole firmware on the target navigates a recorded `seed` flight: the host flies the
# scenario (hins-sim run) and replays its logs (hins-sim replay), the recording is packed for
# the target (hins-m7-pack-flight), the mps2-an500 replay image flies it under
# qemu-system-arm -icount shift=0 (1 instruction = 1 ns of virtual time, the tick paced by it),
# and its nav output, instructions per cycle and telemetry are compared with the host's.
# Usage: run_seed_flight.sh HINS_SIM PACK_TOOL M7_BUILD_DIR SOURCE_DIR WORK_DIR DURATION_S BOUNDS_JSON MAX_FILTER_INSTR
# Exits 77 (skip) only when qemu-system-arm is not installed.
set -euo pipefail
sim=$1 pack=$2 m7=$3 src=$4 work=$5 duration=$6 bounds=$7 max_filter=$8
if ! command -v qemu-system-arm >/dev/null 2>&1; then
  echo "SKIPPED: qemu-system-arm not found (Debian: apt-get install qemu-system-arm; toolchain/setup.sh)"
  exit 77
fi
image=$m7/platform/cortex-m7/mps2-an500/hins-fw-mps2-an500-replay.elf
rm -rf "$work" && mkdir -p "$work"
set_args=(--set "scenario.duration_s=$duration")
t0=$(date +%s%N)
"$sim" run seed --out "$work/run" "${set_args[@]}" --no-plots >/dev/null
rec=(--sensors "$work/run/sensors.csv" --gnss "$work/run/gnss.csv" --alt "$work/run/alt.csv" --config seed "${set_args[@]}")
"$sim" replay "${rec[@]}" --out "$work/replay" >/dev/null
"$pack" "${rec[@]}" --out "$work/flight.bin"
t1=$(date +%s%N)
# -icount shift=0,sleep=off: instructions count virtual time; while the CPU sleeps in WFI the
# virtual clock jumps to the next tick instead of waiting in real time.
status=0
timeout 3000 qemu-system-arm -M mps2-an500 -display none -monitor none -icount shift=0,sleep=off \
  -serial "file:$work/uart0.log" -serial "file:$work/slcan.txt" \
  -semihosting-config "enable=on,target=native,arg=hins-fw,arg=$work/flight.bin,arg=$work/nav.bin" \
  -kernel "$image" || status=$?
t2=$(date +%s%N)
cat "$work/uart0.log"
echo "host run + replay + pack: $(( (t1 - t0) / 1000000 )) ms; the target under qemu: $(( (t2 - t1) / 1000000 )) ms"
if [ "$status" -ne 0 ]; then
  echo "FAIL: the target image exited with status $status"
  exit 1
fi
# The budget: at most 1 M instructions in the worst cycle (2 ms of the 10 ms at 480 MHz).
python3 "$src/tests/target/compare_nav.py" --target "$work/nav.bin" --host "$work/replay" --bounds "$bounds" \
  --max-instr 1000000 --max-filter-instr "$max_filter"
# HINS_SCHED (0x112) carries the measured cycle load: the target's own, the host's simulated.
python3 "$src/tests/target/compare_telemetry.py" --slcan "$work/slcan.txt" --candump "$work/run/telemetry.candump" \
  --allow-differing-ids 112
