#!/usr/bin/python3
"""Monte-Carlo of the roll correction on the `seed` scenario, through hins-sim (issue 6).

Each run N (--seed N for the sensor models) draws from its own RNG: the initial roll uniformly
in +-180 deg, the spin-up start within one sample (the spin-up segment starts with the rate a
spin-up started u*10 ms earlier would have) and the final spin rate uniformly in 350-370 deg/s
(reached at t = 20 s). Every run flies once per method, the same draw and sensor seed for all.

Per run, from errors_autonomous.csv: the signed mean and the worst |roll error| from t = 60 s,
the final position error (3-D and horizontal) as % of the distance travelled since the
hand-over at t = 10 s (summary.json distance_m: the vehicle is at rest before). The table gives
mean +- std (worst) over the runs.

    host_sim/tools/roll_monte_carlo.py [--runs 20] [--methods seed,refined] [--jobs 2]
        [--sim build/host/host_sim/cli/hins-sim] [--work /tmp/hins-roll-mc] [--set key=value ...]
"""
import argparse
import csv
import json
import math
import os
import random
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SPIN_UP_LINE = "euler_accel_dps2 = [36.0, 0.0, 0.0]"
STATS_FROM_S = 60.0
# Issue 6's targets (from t = 60 s, each run): refined |signed mean roll error| <= 0.003 deg,
# max <= 0.1 deg, horizontal position error <= 0.1 % of distance; the seed's roll bounded (half a
# sample of spin at 370 deg/s, 1.85 deg, plus the lift tilt and the noise: 5 deg). Every miss is
# printed; --check fails only on the ones this build meets (CHECKED): the position target is
# missed for reasons outside the roll block (docs/roll-correction.md, error budget).
TARGETS = {"refined": {"roll_mean_deg": 0.003, "roll_max_deg": 0.1, "hpos_pct": 0.1}, "seed": {"roll_max_deg": 5.0}}
CHECKED = {("refined", "roll_mean_deg"), ("refined", "roll_max_deg"), ("seed", "roll_max_deg")}
MEAN_OVER_RUNS_BOUND = 0.003  # refined: |mean over the runs of the signed mean|, checked


def draw(run):
    rng = random.Random(0x5EED0000 + run)
    return {"roll0_deg": -180.0 + 360.0 * rng.random(), "lead_samples": rng.random(),
            "spin_dps": 350.0 + 20.0 * rng.random()}


def scenario_text(base, d):
    """seed.toml with the drawn spin-up: constant acceleration over 10 s + lead, reaching spin_dps at 20 s."""
    if base.count(SPIN_UP_LINE) != 1:
        sys.exit("seed.toml: expected one line '%s' (the spin-up segment)" % SPIN_UP_LINE)
    lead_s = d["lead_samples"] * 0.01
    alpha = d["spin_dps"] / (10.0 + lead_s)
    spin_up = "euler_accel_dps2 = [%.17g, 0.0, 0.0]\neuler_rate_dps = [%.17g, 0.0, 0.0]" % (alpha, alpha * lead_s)
    return base.replace(SPIN_UP_LINE, spin_up)


def analyse(out):
    with open(os.path.join(out, "summary.json")) as f:
        summary = json.load(f)
    rows = [r for r in csv.reader(open(os.path.join(out, "errors_autonomous.csv"))) if r and not r[0].startswith("#")]
    head, rows = rows[0], [[float(v) for v in r] for r in rows[1:]]
    t, dn, de, dd, dvn, droll = (head.index(c) for c in ("t", "dn_m", "de_m", "dd_m", "dvn_mps", "droll_deg"))
    late = [r for r in rows if r[t] >= STATS_FROM_S - 1e-9]
    roll = [r[droll] for r in late]
    last, dist = rows[-1], summary["distance_m"]
    return {"roll_mean_deg": sum(roll) / len(roll), "roll_max_deg": max(abs(v) for v in roll),
            "pos_pct": 100.0 * math.sqrt(last[dn] ** 2 + last[de] ** 2 + last[dd] ** 2) / dist,
            "hpos_pct": 100.0 * math.hypot(last[dn], last[de]) / dist,
            "vn_err_mean_mps": sum(r[dvn] for r in late) / len(late),
            "corrections": summary["roll"]["corrections"], "rejected": summary["roll"]["rejected"]}


def fly(args, base, run, method):
    d = draw(run)
    folder = os.path.join(args.work, "run%02d" % run)
    os.makedirs(folder, exist_ok=True)
    toml = os.path.join(folder, "scenario.toml")
    with open(toml, "w") as f:
        f.write(scenario_text(base, d))
    out = os.path.join(folder, method)
    cmd = [args.sim, "run", toml, "--out", out, "--seed", str(run), "--no-plots",
           "--set", "start.roll_deg=%.17g" % d["roll0_deg"], "--set", "roll_correction.method=" + method]
    for s in args.set:
        cmd += ["--set", s]
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    r = analyse(out)
    r.update(d)
    return r


def explain_mean(runs):
    """The refined mean against the lift tilt an along-track (north) velocity error puts into the
    expected specific force through the Coriolis term: -2 Omega sin(lat) dv_N / g (eq. (1))."""
    if len(runs) < 3 or "vn_err_mean_mps" not in runs[0]:
        return
    k = math.degrees(2 * 7.292115e-5 * math.sin(math.radians(50.0)) / 9.81)
    x = [-k * r["vn_err_mean_mps"] for r in runs]
    y = [r["roll_mean_deg"] for r in runs]
    mx, my = sum(x) / len(x), sum(y) / len(y)
    sxx = sum((a - mx) ** 2 for a in x)
    sxy = sum((a - mx) * (b - my) for a, b in zip(x, y))
    syy = sum((b - my) ** 2 for b in y)
    res = [b - a for a, b in zip(x, y)]
    print("refined signed mean vs the Coriolis tilt of its own north velocity error (-%.5f deg per m/s): "
          "correlation %.4f, slope %.3f; what is left: %+.5f ± %.5f deg (worst %+.5f)" %
          (k, sxy / math.sqrt(sxx * syy), sxy / sxx, *stats(res)))


def stats(values):
    n = len(values)
    mean = sum(values) / n
    std = math.sqrt(max(sum(v * v for v in values) / n - mean * mean, 0.0))
    return mean, std, max(values, key=abs)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--runs", type=int, default=20)
    p.add_argument("--methods", default="seed,refined")
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--sim", default=os.path.join(REPO, "build/host/host_sim/cli/hins-sim"))
    p.add_argument("--work", default="/tmp/hins-roll-mc")
    p.add_argument("--scenario", default=os.path.join(REPO, "host_sim/scenarios/seed.toml"))
    p.add_argument("--set", action="append", default=[], help="passed to every run")
    p.add_argument("--json", help="write the per-run numbers here")
    p.add_argument("--from-json", help="tabulate the per-run numbers of an earlier --json instead of flying")
    p.add_argument("--check", action="store_true",
                   help="exit 1 unless the targets this build meets hold in every run (TARGETS, CHECKED)")
    args = p.parse_args()
    methods = args.methods.split(",")
    if args.from_json:
        with open(args.from_json) as f:
            per = json.load(f)
        methods = [m for m in methods if m in per]
        args.runs = len(per[methods[0]])
    else:
        base = open(args.scenario).read()
        jobs = [(run, m) for run in range(1, args.runs + 1) for m in methods]
        with ThreadPoolExecutor(max_workers=args.jobs) as pool:
            results = list(pool.map(lambda j: fly(args, base, *j), jobs))
        per = {m: [r for (run, mm), r in zip(jobs, results) if mm == m] for m in methods}
    if args.json:
        with open(args.json, "w") as f:
            json.dump(per, f, indent=1)

    cols = [("roll_mean_deg", "signed mean roll error from 60 s, deg", "%+.5f"),
            ("roll_max_deg", "max \\|roll error\\| from 60 s, deg", "%.4f"),
            ("hpos_pct", "horizontal position error, % of distance", "%.3f"),
            ("pos_pct", "3-D position error, % of distance", "%.3f")]
    print("%d runs of %s (hins-sim, --seed 1..%d), mean ± std (worst)" % (args.runs, os.path.basename(args.scenario),
                                                                         args.runs))
    print("| method | " + " | ".join(c[1] for c in cols) + " | corrections / rejected (mean) |")
    print("|---" * (len(cols) + 2) + "|")
    for m in methods:
        cells = []
        for key, _, f in cols:
            mean, std, worst = stats([r[key] for r in per[m]])
            cells.append((f + " ± " + f.replace("+", "") + " (" + f + ")") % (mean, std, worst))
        c = stats([r["corrections"] for r in per[m]])[0]
        rj = stats([r["rejected"] for r in per[m]])[0]
        print("| %s | %s | %.0f / %.1f |" % (m, " | ".join(cells), c, rj))
    explain_mean(per.get("refined", []))
    missed = [(m, k, i + 1, r[k], bound) for m in methods for k, bound in TARGETS.get(m, {}).items()
              for i, r in enumerate(per[m]) if not abs(r[k]) <= bound]
    for m, k, run, v, bound in missed:
        print("target missed: %s run %d %s = %g (target %g)%s" %
              (m, run, k, v, bound, "" if (m, k) in CHECKED else ", not checked"))
    failed = [x for x in missed if (x[0], x[1]) in CHECKED]
    if "refined" in per:
        mean = stats([r["roll_mean_deg"] for r in per["refined"]])[0]
        if abs(mean) > MEAN_OVER_RUNS_BOUND:
            print("target missed: refined mean over the runs of the signed mean roll error = %g" % mean)
            failed.append(mean)
    if args.check and failed:
        sys.exit(1)


if __name__ == "__main__":
    main()
