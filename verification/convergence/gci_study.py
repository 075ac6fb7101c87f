"""Grid-convergence study of a factor of safety: three resolutions per solver, GCI (gci.py).

    gci_study.py --build BUILD --scene SCENE --solver sph|fem --values V1 V2 V3 --work DIR
                 [--set KEY=VALUE ...] [--option=--FLAG=VALUE ...] [--check V4] [--out STUDY.json]
    gci_study.py --compare SPH_STUDY.json FEM_STUDY.json [--out COMPARISON.json]

A study runs `slope-sph fos` (sph.dx = V) or `slope-fem fos` (fem.element_size = V) at each
value (--option: a command-line option passed on, e.g. --option=--criterion=onset), unless
DIR/<solver>_<V>/fos.json exists already (a rerun is cheap; delete it to redo),
and writes the FOS per resolution, the observed order, the Richardson-extrapolated FOS and the
GCI band of the finest solution (discretisation plus the half-width of its bisection bracket,
gci.py), with each run's wall time. A comparison states the two solvers' extrapolated FOS,
their difference and whether it lies within the combined uncertainty (the sum of the two
bands' half-widths). --check V4 runs a fourth, finer resolution and records whether its FOS
lies in the band of the finest of the three (a comparison fails when it does not). Exit 0 when written; 1 when a run failed.
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from gci import gci  # noqa: E402


def run_fos(build, solver, scene, key, value, extra, work, options=()):
    # A finished run is reused only when it was made with the same arguments (recorded beside
    # its fos.json): a study whose settings changed (a tolerance, an option) runs afresh.
    out = os.path.join(work, f"{solver}_{value}")
    path = os.path.join(out, "fos.json")
    args = ["fos", scene, "--out", out, "--set", f"{key} = {value}"] + \
           [a for e in extra for a in ("--set", e)] + list(options) + (["--quiet"] if solver == "sph" else [])
    record = os.path.join(work, f"{solver}_{value}.args.json")
    reusable = False
    if os.path.isfile(path) and os.path.isfile(record):
        with open(record) as f:
            reusable = json.load(f) == args
    if not reusable:
        if os.path.isdir(out):
            shutil.rmtree(out)
        exe = os.path.join(build, "bin", f"slope-{solver}")
        cmd = [exe] + args
        t0 = time.monotonic()
        p = subprocess.run(cmd, capture_output=True, text=True)
        print(f"{solver} {key} = {value}: exit {p.returncode}, {time.monotonic() - t0:.1f} s", flush=True)
        if p.returncode != 0:
            print(p.stderr, file=sys.stderr)
            return None
        with open(record, "w") as f:
            json.dump(args, f)
    with open(path) as f:
        return json.load(f)


def study(a):
    key = "sph.dx" if a.solver == "sph" else "fem.element_size"
    rows = []
    for v in a.values:
        j = run_fos(a.build, a.solver, a.scene, key, v, a.set, a.work, a.option)
        if j is None or not j.get("bracketed"):
            return None
        rows.append({"value": float(v), "fos": j["fos"], "bracket": j["bracket"], "srf_runs": j["srf_runs"],
                     "wall_time_s": j["wall_time_s"]})
    g = gci([r["value"] for r in rows], [r["fos"] for r in rows],
            u=[0.5 * (r["bracket"][1] - r["bracket"][0]) for r in rows])
    out = {"scene": os.path.basename(a.scene), "solver": a.solver, "parameter": key, "options": a.option,
           "runs": rows, "gci": g,
           "wall_time_s": sum(r["wall_time_s"] for r in rows)}
    if a.check is not None:
        # A finer run tests the study's claim: its FOS must lie in the band of the finest of the
        # three (widened by its own bisection half-width), or the three were not asymptotic.
        j = run_fos(a.build, a.solver, a.scene, key, a.check, a.set, a.work, a.option)
        if j is None or not j.get("bracketed"):
            return None
        u = 0.5 * (j["bracket"][1] - j["bracket"][0])
        band = g["band"]
        ok = band is not None and band[0] - u <= j["fos"] <= band[1] + u
        out["check"] = {"value": float(a.check), "fos": j["fos"], "bracket": j["bracket"], "within_band": ok,
                        "wall_time_s": j["wall_time_s"]}
        out["wall_time_s"] += j["wall_time_s"]
    return out


def compare(sph, fem):
    gs, gf = sph["gci"], fem["gci"]
    out = {"scene": sph["scene"], "sph": gs, "fem": gf}
    if gs["extrapolated"] is None or gf["extrapolated"] is None:
        out["verdict"] = "no extrapolation (a study did not converge monotonically)"
        return out
    diff = abs(gs["extrapolated"] - gf["extrapolated"])
    combined = gs["uncertainty"] + gf["uncertainty"]
    out.update(extrapolated_difference=diff, combined_uncertainty=combined,
               within_combined_uncertainty=diff <= combined,
               within_0_02=diff <= 0.02)
    for name, st in (("sph", sph), ("fem", fem)):
        if "check" in st:
            out[f"{name}_check"] = st["check"]
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--build"); ap.add_argument("--scene"); ap.add_argument("--solver", choices=["sph", "fem"])
    ap.add_argument("--values", nargs=3); ap.add_argument("--work"); ap.add_argument("--set", action="append", default=[])
    ap.add_argument("--option", action="append", default=[])
    ap.add_argument("--check"); ap.add_argument("--compare", nargs=2); ap.add_argument("--out")
    a = ap.parse_args()
    if a.compare:
        res = compare(*[json.load(open(p)) for p in a.compare])
    else:
        os.makedirs(a.work, exist_ok=True)
        res = study(a)
        if res is None:
            sys.exit(1)
    text = json.dumps(res, indent=2)
    if a.out:
        with open(a.out + ".tmp", "w") as f:
            f.write(text + "\n")
        os.replace(a.out + ".tmp", a.out)
    print(text)


main()
