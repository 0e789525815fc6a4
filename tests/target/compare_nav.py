#!/usr/bin/env python3
"""Compares the nav output of the firmware on the target (the NavRecords the mps2-an500 replay
image writes, platform/cortex-m7/mps2-an500/include/hins/m7/recorded_flight_format.hpp) with
the host's `hins-sim replay` of the same recording (nav_corrected.csv, nav_autonomous.csv,
nav_selected.csv, docs/file-formats.md), and reports the instructions per cycle.

  compare_nav.py --target NAV_BIN --host DIR [--bounds FILE_OR_JSON] [--max-instr N]
                 [--max-filter-instr N]

Prints, per channel, the largest differences over the flight (horizontal position, height,
velocity, attitude) and where they occur; every cycle's channel mode and flight mode must be
the same. With bounds, exits 1 when a difference exceeds its bound. Instructions are the
cycle's timer ticks x 40 (qemu -icount shift=0: 1 instruction = 1 ns, the timer counts 25 MHz).
"""
import argparse
import csv
import json
import math
import statistics
import struct
import sys

CHANNEL_MODES = ["off", "align", "align_failed", "gyro", "abins"]
FLIGHT_MODES = ["bit", "align", "ready", "flight", "gnss_lost", "fault"]
CH = struct.Struct("<II9d")  # NavChannelRecord, 80 bytes
REC = struct.Struct("<qBBBBII8II")  # NavRecord's head, 56 bytes
REC_SIZE = REC.size + 3 * CH.size
assert REC_SIZE == 296
TASKS = ["sense", "aiding", "alignment", "nav_corrected", "modes", "nav_autonomous", "publish", "telemetry"]
A = 6378137.0
E2 = 6.69437999014e-3
INSTR_PER_TICK = 40


def read_target(path):
    data = open(path, "rb").read()
    if len(data) % REC_SIZE:
        sys.exit(f"compare_nav: {path}: {len(data)} bytes is not a whole number of 296-byte records")
    rows = []
    for off in range(0, len(data), REC_SIZE):
        head = REC.unpack_from(data, off)
        t_us, ok, fm, sel, nfix, ticks, missed = head[:7]
        task_ticks = head[7:15]
        nc_ticks = task_ticks[3]
        chans = {}
        for i, name in enumerate(("corrected", "autonomous", "selected")):
            v = CH.unpack_from(data, off + REC.size + i * CH.size)
            chans[name] = {"mode": v[0], "lat": v[2], "lon": v[3], "h": v[4], "v": v[5:8], "eul": v[8:11]}
        rows.append({"t_us": t_us, "ok": ok, "flight_mode": fm, "fixes": nfix, "ticks": ticks,
                     "nc_ticks": nc_ticks, "task_ticks": task_ticks, "missed": missed, "ch": chans})
    return rows


def read_host(path):
    out = {}
    with open(path) as f:
        lines = [l for l in f if not l.startswith("#")]
    for r in csv.DictReader(lines):
        t_us = round(float(r["t"]) * 1e6)
        out[t_us] = r
    return out


def wrap_deg(d):
    return (d + 180.0) % 360.0 - 180.0


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--target", required=True)
    ap.add_argument("--host", required=True)
    ap.add_argument("--bounds", help="JSON: {channel: {pos_m, h_m, vel_mps, att_deg}}")
    ap.add_argument("--max-instr", type=float, help="worst instructions per cycle allowed")
    ap.add_argument("--max-filter-instr", type=float, help="worst instructions of the corrected channel's task on a cycle with a GNSS fix")
    a = ap.parse_args()

    target = read_target(a.target)
    failures = []
    print(f"target: {len(target)} cycles, {sum(r['ok'] for r in target)} with a sample")
    if any(r["missed"] for r in target):
        failures.append(f"{sum(1 for r in target if r['missed'])} cycles saw missed ticks")
    result = {}
    for name in ("corrected", "autonomous", "selected"):
        host = read_host(f"{a.host}/nav_{name}.csv")
        worst = {"pos_m": (0.0, 0), "h_m": (0.0, 0), "vel_mps": (0.0, 0), "att_deg": (0.0, 0)}
        matched = 0
        mode_mismatch = 0
        for r in target:
            if not r["ok"]:
                continue
            h = host.get(r["t_us"])
            if h is None:
                if name == "corrected" and not host:
                    continue  # channel disabled: an empty file
                failures.append(f"{name}: t = {r['t_us'] / 1e6:.2f} s is in the target's output, not in the host's")
                break
            matched += 1
            c = r["ch"][name]
            if CHANNEL_MODES[c["mode"]] != h["mode"] or FLIGHT_MODES[r["flight_mode"]] != h["flight_mode"]:
                mode_mismatch += 1
            lat_h = math.radians(float(h["lat_deg"]))
            lon_h = math.radians(float(h["lon_deg"]))
            s = math.sin(lat_h)
            rn = A / math.sqrt(1 - E2 * s * s)
            rm = rn * (1 - E2) / (1 - E2 * s * s)
            dn = (c["lat"] - lat_h) * rm
            de = (c["lon"] - lon_h) * rn * math.cos(lat_h)
            d = {
                "pos_m": math.hypot(dn, de),
                "h_m": abs(c["h"] - float(h["h_m"])),
                "vel_mps": math.sqrt(sum((c["v"][i] - float(h[k])) ** 2 for i, k in enumerate(("vn_mps", "ve_mps", "vd_mps")))),
                "att_deg": max(abs(wrap_deg(math.degrees(c["eul"][i]) - float(h[k])))
                               for i, k in enumerate(("roll_deg", "pitch_deg", "yaw_deg"))),
            }
            for k, v in d.items():
                if not v <= worst[k][0]:
                    worst[k] = (v, r["t_us"])
        if matched != len(host):
            failures.append(f"{name}: {matched} rows matched, the host wrote {len(host)}")
        if mode_mismatch:
            failures.append(f"{name}: {mode_mismatch} cycles with a different channel or flight mode")
        result[name] = {k: v[0] for k, v in worst.items()}
        print(f"{name:10s} {matched:6d} cycles: max |d position| {worst['pos_m'][0]:.3e} m (t {worst['pos_m'][1] / 1e6:.2f} s), "
              f"height {worst['h_m'][0]:.3e} m, velocity {worst['vel_mps'][0]:.3e} m/s, "
              f"attitude {worst['att_deg'][0]:.3e} deg (t {worst['att_deg'][1] / 1e6:.2f} s); modes differ in {mode_mismatch}")

    ticks = [r["ticks"] for r in target]
    filt = [r["nc_ticks"] for r in target if r["fixes"] > 0]
    nofilt = [r["nc_ticks"] for r in target if r["fixes"] == 0 and r["ok"]]
    worst_i = max(ticks) * INSTR_PER_TICK
    worst_at = target[ticks.index(max(ticks))]["t_us"] / 1e6
    med_i = statistics.median(ticks) * INSTR_PER_TICK
    print(f"instructions per cycle: worst {worst_i} (t {worst_at:.2f} s), median {med_i:.0f}")
    if filt:
        print(f"corrected channel's task on the {len(filt)} cycles with a GNSS fix (the 1 Hz filter update): "
              f"worst {max(filt) * INSTR_PER_TICK}, median {statistics.median(filt) * INSTR_PER_TICK:.0f}; "
              f"on the other cycles: worst {max(nofilt) * INSTR_PER_TICK}, median {statistics.median(nofilt) * INSTR_PER_TICK:.0f}")
    print("instructions per task (worst / median over the cycles):")
    for i, name in enumerate(TASKS):
        col = [r["task_ticks"][i] for r in target]
        print(f"  {name:15s} {max(col) * INSTR_PER_TICK:8d} / {statistics.median(col) * INSTR_PER_TICK:8.0f}")
    if a.max_instr is not None and worst_i > a.max_instr:
        failures.append(f"worst cycle {worst_i} instructions exceeds {a.max_instr:.0f}")
    if a.max_filter_instr is not None and filt and max(filt) * INSTR_PER_TICK > a.max_filter_instr:
        failures.append(f"worst filter update {max(filt) * INSTR_PER_TICK} instructions exceeds {a.max_filter_instr:.0f}")
    if a.bounds:
        bounds = json.loads(a.bounds) if a.bounds.lstrip().startswith("{") else json.load(open(a.bounds))
        for name, b in bounds.items():
            for k, lim in b.items():
                if not result[name][k] <= lim:
                    failures.append(f"{name} {k}: {result[name][k]:.3e} exceeds the bound {lim:.3e}")
    for f in failures:
        print("FAIL:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
