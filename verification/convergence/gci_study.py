"""Grid-convergence study of a factor of safety: three resolutions per solver, GCI (gci.py).

    gci_study.py --build BUILD --scene SCENE --solver sph|fem --values V1 V2 V3 --work DIR
                 [--set KEY=VALUE ...] [--option=--FLAG=VALUE ...] [--check V4] [--out STUDY.json]
    gci_study.py --compare SPH_STUDY.json FEM_STUDY.json [--out COMPARISON.json]

A study runs `slope-sph fos` (sph.dx = V) or `slope-fem fos` (fem.element_size = V) at each
value (--option: a command-line option passed on, e.g. --option=--criterion=onset), unless
DIR/<solver>_<V>/fos.json exists already (a rerun is cheap; delete it to redo),
and writes the FOS per resolution, the observed order, the Richardson-extrapolated FOS and the
GCI band of the finest solution (discretisation plus the half-width of its bisection bracket,
gci.py; for an oscillatory sequence the band of its range instead), with each run's wall time.
A comparison states the two solvers' estimates (extrapolated FOS, or the fine one where the
sequence oscillates), their difference and whether it lies within the combined uncertainty (the sum of the two
bands' half-widths). --check V4 tests the study's band at a fourth, finer resolution: one
search confined to the band [lo, hi] of the finest of the three, its first batch the two SRF
runs at lo and hi (strength_reduction.min = lo, max = hi, step = hi - lo, tolerance just under
hi - lo, so that a bracket of the two ends the search). Stable at lo and failed at hi puts the
finer FOS inside the band; failed at lo puts it below, stable at hi above (the search then
ends unbracketed, exit 3, and the check records which). Two runs where a full search would
take a dozen, and the runs placed where the claim is made. A comparison fails when the check
does. Exit 0 when written; 1 when a run failed.
"""
import argparse
import hashlib
import json
import os
import shutil
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from gci import gci  # noqa: E402


def file_digest(exe):
    """SHA-256 of a file: a rebuilt program (a changed default) or an edited scene is a different one."""
    h = hashlib.sha256()
    with open(exe, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def run_fos(build, solver, scene, key, value, extra, work, options=(), tag="", unbracketed_ok=False):
    # A finished run is reused only when it was made with the same arguments by the same program
    # on the same scene file (all three recorded beside its fos.json): a study whose settings
    # changed (a tolerance, an option, a key of the scene) or whose program was rebuilt runs afresh.
    # unbracketed_ok: a search that ends without a bracket (exit 3, fos.json written) is a result.
    out = os.path.join(work, f"{solver}_{value}{tag}")
    path = os.path.join(out, "fos.json")
    # slope-fem on one thread: the studies and the campaign run their searches side by side.
    args = ["fos", scene, "--out", out, "--set", f"{key} = {value}"] + \
           [a for e in extra for a in ("--set", e)] + list(options) + (["--quiet"] if solver == "sph" else ["--threads", "1"])
    exe = os.path.join(build, "bin", f"slope-{solver}")
    made_by = {"args": args, "program": file_digest(exe), "scene": file_digest(scene)}
    record = os.path.join(work, f"{solver}_{value}{tag}.args.json")
    reusable = False
    if os.path.isfile(path) and os.path.isfile(record):
        with open(record) as f:
            reusable = json.load(f) == made_by
    if not reusable:
        if os.path.isdir(out):
            shutil.rmtree(out)
        cmd = [exe] + args
        t0 = time.monotonic()
        p = subprocess.run(cmd, capture_output=True, text=True)
        print(f"{solver} {key} = {value}: exit {p.returncode}, {time.monotonic() - t0:.1f} s", flush=True)
        if p.returncode != 0 and not (unbracketed_ok and p.returncode == 3 and os.path.isfile(path)):
            print(p.stderr, file=sys.stderr)
            return None
        with open(record, "w") as f:
            json.dump(made_by, f)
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
        out["check"] = band_check(a, key, g["band"])
        out["wall_time_s"] += out["check"].get("wall_time_s", 0.0)
    return out


def band_check(a, key, band):
    """The finer resolution a.check against the band of the finest of the three: its SRF runs
    at the band's ends (module docstring). within_band is True only when lo is stable and hi
    failed."""
    if band is None:
        return {"value": float(a.check), "within_band": False, "band": None,
                "verdict": "no band to check (the three did not converge)"}
    lo, hi = band
    width = hi - lo
    confine = [f"strength_reduction.min = {lo!r}", f"strength_reduction.max = {hi!r}",
               f"strength_reduction.step = {width!r}", f"strength_reduction.tolerance = {width - 1e-10!r}"]
    j = run_fos(a.build, a.solver, a.scene, key, a.check, a.set + confine, a.work, a.option,
                tag="_band", unbracketed_ok=True)
    if j is None:
        return {"value": float(a.check), "within_band": False, "band": band, "verdict": "the check's run failed"}
    verdicts = {f"{r['srf']:.6g}": ("failed" if r["failed"] else "stable") for r in j["runs"]}
    if j.get("bracketed"):
        where = "within"
    elif j["bracket"][0] is None:
        where = "below"   # failed at lo
    else:
        where = "above"   # stable at hi
    return {"value": float(a.check), "band": band, "within_band": where == "within", "fos_relative_to_band": where,
            "runs": verdicts, "bracket": j["bracket"], "wall_time_s": j["wall_time_s"]}


def compare(sph, fem):
    gs, gf = sph["gci"], fem["gci"]
    out = {"scene": sph["scene"], "sph": gs, "fem": gf}
    # Each study's estimate: its extrapolated FOS, or for an oscillatory study its fine value
    # (gci.py); a study with neither (divergent, no order) cannot be compared.
    if gs.get("estimate") is None or gf.get("estimate") is None:
        out["verdict"] = "no estimate (a study diverged or showed no order)"
        return out
    diff = abs(gs["estimate"] - gf["estimate"])
    combined = gs["uncertainty"] + gf["uncertainty"]
    out.update(estimate_difference=diff, combined_uncertainty=combined,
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


if __name__ == "__main__":
    main()
