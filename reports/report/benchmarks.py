"""Section: the latest micro-benchmark figures (Google Benchmark JSON)."""
import glob
import os
import re

import matplotlib.pyplot as plt

import results as R
from .core import NotAvailable, esc


def bench_files(ctx):
    for d in ([ctx.bench_dir] if ctx.bench_dir else []) + [os.path.join(ctx.results, "bench")]:
        files = sorted(glob.glob(os.path.join(d, "*.json")))
        files = [f for f in files if (R.load_json(f) or {}).get("benchmarks")]
        if files:
            return d, files
    return None, []


def bench_rows(files):
    """[(binary, name, series, N, ns_per_particle)] from mean aggregates (or single runs)."""
    rows = []
    for fpath in files:
        j = R.load_json(fpath)
        binary = os.path.splitext(os.path.basename(fpath))[0]
        bs = j["benchmarks"]
        has_agg = any(b.get("run_type") == "aggregate" for b in bs)
        for b in bs:
            if has_agg and b.get("aggregate_name") != "mean":
                continue
            name = b.get("run_name", b["name"])
            ns = b.get("ns_per_particle")
            if ns is None:
                continue
            parts = [p for p in name.split("/") if not re.match(r"(repeats|iterations|real_time|min_time)", p)]
            nums = [p for p in parts if re.fullmatch(r"\d+", p)]
            if not nums:
                continue
            N = int(nums[0])
            series = "/".join(p for p in parts if p != nums[0])
            rows.append((binary, name, series, N, float(ns)))
    return rows


def fig_benchmarks(ctx):
    d, files = bench_files(ctx)
    if not files:
        raise NotAvailable("no Google Benchmark JSON (run benchmarks/run_benchmarks.sh RESULTS_DIR/bench --quick, "
                           "or pass --bench DIR)")
    rows = bench_rows(files)
    if not rows:
        raise NotAvailable(f"{d}: no benchmark with an ns_per_particle counter")
    groups = {}
    for binary, _, series, N, ns in rows:
        groups.setdefault(binary, {}).setdefault(series, []).append((N, ns))
    fig, axes = plt.subplots(1, len(groups), figsize=(6.5 * len(groups), 5), squeeze=False)
    for ax, (binary, series) in zip(axes[0], sorted(groups.items())):
        for sname, pts in sorted(series.items()):
            pts = sorted(pts)
            ax.plot([p[0] for p in pts], [p[1] for p in pts], "o-", ms=4, label=sname)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("particles N")
        ax.set_ylabel("time per particle (ns)")
        ax.set_title(binary)
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=7)
    meta = ""
    mpath = os.path.join(d, "meta.txt")
    if os.path.isfile(mpath):
        with open(mpath) as f:
            meta = "; ".join(line.strip() for line in f if line.strip())
    cap = (f"Google Benchmark results ({len(rows)} benchmarks, mean of the repetitions) from "
           f"{esc(os.path.relpath(d, ctx.results) if d.startswith(ctx.results) else os.path.basename(d))}"
           f"{': ' + esc(meta) if meta else ''}. One-thread benchmarks report CPU time, "
           "threaded ones wall time; see docs/performance.md.")
    return fig, cap, rows


def build(ctx, sec):
    table = []

    def make():
        fig, cap, rows = fig_benchmarks(ctx)
        table.extend(sorted(rows, key=lambda r: (r[0], r[2], r[3])))
        return fig, cap

    sec.figure("benchmarks", "Latest micro-benchmark figures", make)
    if table:
        sec.table(["binary", "benchmark", "N", "ns per particle"],
                  [(b, n, N, f"{ns:.1f}") for b, n, _, N, ns in table])
