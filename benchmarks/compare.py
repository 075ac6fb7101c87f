#!/usr/bin/python3
"""Compares two Google Benchmark results of slope-sph, benchmark by benchmark.

  compare.py OLD NEW [--sigma 2.0] [--floor 0.02] [--fail-on-slower]

OLD and NEW are JSON files written with --benchmark_out, or folders written by
run_benchmarks.sh (files of the same name are paired). For every benchmark present in both it
prints the mean time per iteration of each (real time for benchmarks that ran with
UseRealTime, CPU time otherwise), the ratio NEW / OLD (> 1: slower) and the noise it measured:
the combined relative standard deviation of the two means,

    noise = sqrt((sd_old / mean_old)^2 / n_old + (sd_new / mean_new)^2 / n_new),

from the repetitions' stddev aggregates (n = repetitions). A change is flagged SLOWER or
FASTER when |ratio - 1| exceeds both sigma x noise and the floor (default 2 x noise and 2 %);
without repetitions there is no noise estimate and only the floor applies ("?" in the table).
--fail-on-slower exits 1 if anything is flagged SLOWER. Standard library only.
"""
import argparse
import json
import math
import os
import sys


def load(path):
    """{run_name: {"mean", "sd", "n", "unit"}} of one JSON file."""
    with open(path) as f:
        data = json.load(f)
    runs = {}
    singles = {}
    for b in data.get("benchmarks", []):
        if b.get("error_occurred"):
            continue
        name = b.get("run_name", b["name"])
        key = "real_time" if "real_time" in name.split("/") else "cpu_time"
        unit = b.get("time_unit", "ns")
        if b.get("run_type") == "aggregate":
            r = runs.setdefault(name, {"unit": unit, "n": b.get("repetitions", 1)})
            agg = b.get("aggregate_name")
            if agg == "mean":
                r["mean"] = b[key]
            elif agg == "stddev":
                r["sd"] = b[key]
        else:
            singles.setdefault(name, []).append((b[key], unit))
    for name, vals in singles.items():
        if name in runs and "mean" in runs[name]:
            continue
        xs = [v for v, _ in vals]
        m = sum(xs) / len(xs)
        r = {"unit": vals[0][1], "n": len(xs), "mean": m}
        if len(xs) > 1:
            r["sd"] = math.sqrt(sum((x - m) ** 2 for x in xs) / (len(xs) - 1))
        runs[name] = r
    return {k: v for k, v in runs.items() if "mean" in v}


SCALE = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}


def pairs(old, new):
    if os.path.isdir(old) and os.path.isdir(new):
        names = sorted(f for f in os.listdir(old) if f.endswith(".json") and
                       os.path.exists(os.path.join(new, f)))
        return [(os.path.join(old, f), os.path.join(new, f)) for f in names]
    return [(old, new)]


def fmt_time(ns):
    for unit, s in (("s", 1e9), ("ms", 1e6), ("us", 1e3)):
        if ns >= s:
            return "%.3g %s" % (ns / s, unit)
    return "%.3g ns" % ns


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("old")
    ap.add_argument("new")
    ap.add_argument("--sigma", type=float, default=2.0)
    ap.add_argument("--floor", type=float, default=0.02)
    ap.add_argument("--fail-on-slower", action="store_true")
    a = ap.parse_args()

    slower = faster = 0
    files = pairs(a.old, a.new)
    if not files:
        sys.exit("compare: no result files in common")
    for fo, fn in files:
        o, n = load(fo), load(fn)
        common = [k for k in o if k in n]
        print("== %s  (%d benchmarks in common, %d only old, %d only new)"
              % (os.path.basename(fn), len(common), len(set(o) - set(n)), len(set(n) - set(o))))
        if not common:
            continue
        w = max(len(k) for k in common)
        print("%-*s %10s %10s %8s %8s  %s" % (w, "benchmark", "old", "new", "ratio", "noise", "flag"))
        for k in common:
            ro, rn = o[k], n[k]
            to = ro["mean"] * SCALE.get(ro["unit"], 1.0)
            tn = rn["mean"] * SCALE.get(rn["unit"], 1.0)
            ratio = tn / to if to > 0 else float("inf")
            if "sd" in ro and "sd" in rn and to > 0 and tn > 0:
                noise = math.sqrt((ro["sd"] / ro["mean"]) ** 2 / max(ro["n"], 1) +
                                  (rn["sd"] / rn["mean"]) ** 2 / max(rn["n"], 1))
                noise_s = "%.1f%%" % (100 * noise)
            else:
                noise, noise_s = 0.0, "?"
            threshold = max(a.sigma * noise, a.floor)
            flag = ""
            if ratio - 1 > threshold:
                flag, slower = "SLOWER", slower + 1
            elif 1 - ratio > threshold:
                flag, faster = "FASTER", faster + 1
            print("%-*s %10s %10s %8.3f %8s  %s" % (w, k, fmt_time(to), fmt_time(tn), ratio,
                                                   noise_s, flag))
    print("compare: %d slower, %d faster beyond the noise (sigma %.1f, floor %.0f %%)"
          % (slower, faster, a.sigma, 100 * a.floor))
    return 1 if a.fail_on_slower and slower else 0


if __name__ == "__main__":
    sys.exit(main())
