"""Strong-scaling model of a comparison campaign, from the costs measured in its results.

    /usr/bin/python3 reports/campaign_model.py RESULTS_DIR [--cores 64 ...]

Reads every step of a run_comparison.sh results folder (meta.json with the command, and the
summary.json / fos.json it wrote) and projects the campaign's wall time on P cores:
- a single-process step costs its measured wall time times the threads it used (core-seconds);
- a factor-of-safety search with R ranks (one core each) runs the shared search
  (strength_reduction/srf_search.h) again on a threshold model at the measured FOS with a batch
  of R: stepping from clamp(1, min, max) by `step`, then R interior points per bisection batch;
  a batch lasts as long as its slowest run, each run costing the measured single-core time of
  the measured run nearest in SRF; plus the geostatic stage;
- the campaign: every search gets R ranks (the R that minimises its time within the cores),
  the steps are list-scheduled longest first onto P cores; the makespan is printed next to the
  two lower bounds (longest step; core-seconds / P).
It models, it does not measure: the per-run costs are the measured ones, the scaling is this
model's (no MPI communication cost: the geostatic state is broadcast once, a few MB).
"""
import argparse
import json
import math
import os


def load(path):
    with open(path) as f:
        return json.load(f)


def option(cmd, name, default):
    return cmd[cmd.index(name) + 1] if name in cmd else default


def search_batches(plan, fos, batch):
    """SRFs per batch of the shared search on a slope that fails above `fos`."""
    lo, hi, step, tol = plan["min"], plan["max"], plan["step"], plan["tolerance"]
    start = min(max(1.0, lo), hi)
    stable, failed = -math.inf, math.inf
    batches = []
    up, down, first = start, start - step, True
    while not (math.isfinite(stable) and math.isfinite(failed)):
        go_up = first or not math.isfinite(failed)
        srfs = []
        for _ in range(batch):
            if go_up:
                if up > hi + 1e-9:
                    break
                srfs.append(min(up, hi)); up = srfs[-1] + step
            else:
                if down < lo - 1e-9:
                    break
                srfs.append(max(down, lo)); down = srfs[-1] - step
        first = False
        if not srfs:
            return batches
        batches.append(srfs)
        for s in srfs:
            if s > fos:
                failed = min(failed, s)
            else:
                stable = max(stable, s)
        if go_up and math.isfinite(failed) and not math.isfinite(stable):
            down = min(down, failed - step)
    if plan["plan"] == "bisect":
        while failed - stable > tol + 1e-9:
            srfs = [stable + (failed - stable) * k / (batch + 1) for k in range(1, batch + 1)]
            batches.append(srfs)
            for s in srfs:
                if s > fos:
                    failed = min(failed, s)
                else:
                    stable = max(stable, s)
    return batches


def fos_step(name, meta, fos):
    runs = fos["runs"]
    det = fos.get("details", {})
    if fos["solver"] == "sph":
        inner = max(1, det.get("parallel_runs", 1) // max(1, fos["plan"]["batch"]))
        setup = det.get("geostatic", {}).get("wall_time_s", 0.0) * det.get("parallel_runs", 1)
    else:
        inner, setup = 1, 0.0
    measured = [(r["srf"], r["wall_time_s"] * inner) for r in runs]
    value = fos["fos"] if fos.get("fos") is not None else fos["bracket"][0]

    def run_cost(s):
        return min(measured, key=lambda m: abs(m[0] - s))[1]

    def time_on(ranks):
        return setup / ranks + sum(max(run_cost(s) for s in b) for b in search_batches(fos["plan"], value, ranks))

    return {"name": name, "kind": "fos", "core_s": setup + sum(c for _, c in measured), "time_on": time_on}


def single_step(name, meta, dirpath):
    cmd = meta["command"]
    threads = int(option(cmd, "--threads", 1))
    for f in ("summary.json", "lem.json"):
        p = os.path.join(dirpath, f)
        if os.path.isfile(p):
            j = load(p)
            wall = j.get("wall_time_s", j.get("run", {}).get("wall_time_s", 0.1))
            return {"name": name, "kind": meta["kind"], "core_s": wall * threads, "time_on": lambda r, w=wall: w}
    return None


def steps(results):
    out = []
    for name in sorted(os.listdir(results)):
        d = os.path.join(results, name)
        if not os.path.isfile(os.path.join(d, "meta.json")) or name == "bench":
            continue
        meta = load(os.path.join(d, "meta.json"))
        if meta["kind"].startswith("fos") and os.path.isfile(os.path.join(d, "fos.json")):
            out.append(fos_step(name, meta, load(os.path.join(d, "fos.json"))))
        else:
            s = single_step(name, meta, d)
            if s:
                out.append(s)
    return out


def schedule(jobs, cores):
    """Longest first onto `cores`; each job (time, width) takes `width` cores until it ends."""
    free = [0.0] * cores
    for t, w in sorted(jobs, reverse=True):
        free.sort()
        start = free[w - 1]
        for k in range(w):
            free[k] = start + t
    return max(free)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("results")
    ap.add_argument("--cores", type=int, nargs="+", default=[2, 8, 64])
    ap.add_argument("--max-ranks", type=int, default=16)
    ap.add_argument("--extra", nargs="*", default=[], metavar="NAME=SECONDS",
                    help="further single-core jobs (e.g. the full label's tests, from ctest's times)")
    a = ap.parse_args()
    st = steps(a.results)
    for e in a.extra:
        name, sec = e.split("=")
        st.append({"name": name, "kind": "extra", "core_s": float(sec), "time_on": lambda r, w=float(sec): w})
    total = sum(s["core_s"] for s in st)
    print(f"{len(st)} steps, {total:.0f} core-seconds measured")
    print("| step | kind | core-s | 1 rank | 2 ranks | 4 ranks | 8 ranks | 16 ranks |")
    print("|---|---|---|---|---|---|---|---|")
    for s in st:
        if s["kind"] == "fos":
            cols = " | ".join(f"{s['time_on'](r):.1f}" for r in (1, 2, 4, 8, 16))
            print(f"| {s['name']} | fos | {s['core_s']:.1f} | {cols} |")
    for p in a.cores:
        jobs = []
        for s in st:
            if s["kind"] == "fos":
                best = min(range(1, min(p, a.max_ranks) + 1), key=lambda r: (s["time_on"](r), r))
                jobs.append((s["time_on"](best), best))
            else:
                jobs.append((s["time_on"](1), 1))
        longest = max(t for t, _ in jobs)
        print(f"P = {p:3d} cores: projected {schedule(jobs, p):8.1f} s "
              f"(bounds: longest step {longest:.1f} s, core-seconds / P {total / p:.1f} s)")


main()
