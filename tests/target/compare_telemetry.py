#!/usr/bin/env python3
"""Compares the telemetry the target sent as SLCAN text on its UART (the mps2-an500 replay
image's second serial port) with the frames of the host's run of the same flight
(telemetry.candump, docs/telemetry.md): frame for frame, identifier and payload.

  compare_telemetry.py --slcan FILE --candump FILE [--allow-differing-ids ID,ID...]

Frames whose payload carries the scheduler's measured times (the host's are simulated costs,
the target's its own timer) are the ones allowed to differ, by identifier; every other frame
must be identical, and the sequence of identifiers must be the same.
"""
import argparse
import collections
import sys


def slcan_frames(path):
    out = []
    with open(path, newline="") as f:
        text = f.read()
    for line in text.split("\r"):
        if not line:
            continue
        if line[0] == "t":
            ident, n, data = line[1:4], int(line[4]), line[5:]
        elif line[0] == "T":
            ident, n, data = line[1:9], int(line[9]), line[10:]
        else:
            sys.exit(f"compare_telemetry: not an SLCAN frame: {line!r}")
        if len(data) != 2 * n:
            sys.exit(f"compare_telemetry: length {n} does not match the data {data!r}")
        out.append((int(ident, 16), data.upper()))
    return out


def candump_frames(path):
    out = []
    for line in open(path):
        if not line.strip():
            continue
        ident, data = line.split()[2].split("#")
        out.append((int(ident, 16), data.upper()))
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--slcan", required=True)
    ap.add_argument("--candump", required=True)
    ap.add_argument("--allow-differing-ids", default="")
    a = ap.parse_args()
    allowed = {int(x, 16) for x in a.allow_differing_ids.split(",") if x}
    tgt, host = slcan_frames(a.slcan), candump_frames(a.candump)
    print(f"telemetry: target {len(tgt)} frames (SLCAN), host {len(host)} frames (candump)")
    failures = []
    if len(tgt) != len(host):
        failures.append("frame counts differ")
    differ = collections.Counter()
    for i, ((ti, td), (hi, hd)) in enumerate(zip(tgt, host)):
        if ti != hi:
            failures.append(f"frame {i}: identifier 0x{ti:X} on the target, 0x{hi:X} on the host")
            break
        if td != hd:
            differ[ti] += 1
    for ident, n in sorted(differ.items()):
        ok = ident in allowed
        print(f"  0x{ident:03X}: {n} frames with another payload ({'allowed: scheduler times' if ok else 'NOT allowed'})")
        if not ok:
            failures.append(f"0x{ident:X}: {n} payloads differ")
    print(f"  identical frames: {sum(1 for (ti, td), (hi, hd) in zip(tgt, host) if ti == hi and td == hd)}")
    for f in failures:
        print("FAIL:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
