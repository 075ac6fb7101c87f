#!/usr/bin/python3
"""Time to a factor of safety: `slope-sph fos` and `slope-fem fos` back to back, on one machine,
in one invocation, at resolutions chosen to be within 0.01 of each solver's own converged FOS.

For every case (scene, solver, resolution) it runs the command once (wall time measured here,
monotonic clock, output in OUT_DIR/<case>/), reads its fos.json and records the FOS, bracket,
SRF run count, wall time, the error against the solver's own converged FOS and whether that
error is within `tolerance`; per scene the ratio of SPH to FEM wall time. The machine's load
average is recorded before and after each command (a shared machine makes wall times noisy:
compare only runs made back to back).

  benchmarks/time_to_fos.py --build BUILD --out OUT_DIR [--quick | --report] [--exact] [--label NAME]
                            [--variant NAME=ARGS ...] [--only SCENE] [--case SCENE:SOLVER:SPACING ...]
                            [--converged DIR ...]

The converged FOS of the two non-associated slopes (Griffiths & Lane Example 1, the one-crack
slope) is measured, not recorded: --converged DIR names a campaign (reports/run_comparison.sh's
results, whose FOS steps hold the triples; run_comparison passes its own) or the GCI studies of
verification/convergence/run_studies.sh (ctest gci_studies), and each configuration's converged
FOS is the estimate of its three finest bracketed searches there (verification/convergence/gci.py:
the Richardson extrapolation, or the finest FOS of an oscillatory sequence). A case whose
configuration (SPH criterion, FEM element) has no such triple is timed and reported without an
error. The vertical cut's error (--exact) is its distance from the exact interval.

Default: the cases chosen within 0.01 of each solver's converged FOS on Griffiths & Lane (about
ten minutes on 2 cores, the FEM's fine mesh most of it). --report: the comparison campaign's cases (a few
minutes; the FEM there is not within the tolerance). --quick: coarse resolutions (seconds; for
the report fixture; not within the tolerance).
--variant NAME=ARGS: run `slope-sph fos` once more per variant with these extra arguments (e.g.
"before=--criterion threshold --equal-spacing"), in the same invocation; the ratio uses the
first SPH case of each scene (the default, without extra arguments).
--exact: also the Tresca vertical cut, whose FOS is known (docs/exact_fos.md): SPH with its
defaults at the scene's dx 0.5, the FEM's Q9/P1 element uniform at h 0.5 and adaptive from h 1
(two cycles). Their error is the distance from the exact interval, from `slope-exact
published` and the scene's stability number, as verification/exact_fos/exact_fos.py takes it.
Writes OUT_DIR/time_to_fos.json (schema slope-time-to-fos/1) and prints a table.
"""
import argparse
import json
import os
import resource
import subprocess
import sys
import time

SRC = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(SRC, "reports"))
import results as R  # noqa: E402

SCENES = os.path.join(SRC, "verification", "scenes")

# The two non-associated slopes have no exact FOS: each solver's error is taken against its own
# converged FOS, the estimate of a grid-convergence study (verification/convergence/gci.py) of
# three bracketed searches of the same configuration (SPH criterion, FEM element) that this
# script is given (--converged), never a recorded value. Their directories' names for the slopes:
SLOPE_KEYS = {"griffiths_lane_ex1": "gl", "slope_one_crack": "one_crack"}

# The FEM cases of the two non-associated slopes run the 8-node displacement element, the
# element of the campaign's and the GCI studies' FEM triples there (the default element, Q9/P1,
# converges there at an order of about 0.4 and has no extrapolated value of its own;
# docs/fem_reference.md).
Q8 = ['fem.quadratic = "serendipity"', 'fem.volumetric_strain = "gauss_point"']
# (scene file, solver, resolution key, value, extra --set): for each solver the coarsest spacing
# measured within 0.01 of its converged FOS. Griffiths & Lane (2026-12-25, GCI studies of
# run_studies.sh): SPH at dx 0.5 searched to tolerance 0.0025 (1.3216 against its extrapolated
# 1.3307; with the scene's 0.01 the bracket's midpoint is 1.3204, 0.0103 below); the FEM's Q8 at h 0.4,
# which needs the 1000-iteration Newton ceiling (with the scene's 100 its failing runs stop at
# the ceiling: 1.2906; h 0.5 gives 1.3594 against the extrapolated 1.3344). The one-crack slope
# is not among them: its SPH triple (dx 0.1, 0.05, 0.025) diverges, so SPH has no converged
# value there to be matched (docs/fos.md); --report and --quick time it.
CONVERGED_CASES = [
    ("griffiths_lane_ex1.toml", "sph", "sph.dx", 0.5, ["strength_reduction.tolerance = 0.0025"]),
    ("griffiths_lane_ex1.toml", "fem", "fem.element_size", 0.4, ["fem.max_iterations = 1000"] + Q8),
]
# --report: the comparison campaign's cases (run.sh: minutes, not the 40 of the FEM above): the
# FEM at h 0.5 and 0.1 with the scenes' Newton ceiling, 0.025 and 0.075 from its converged FOS.
REPORT = [
    ("griffiths_lane_ex1.toml", "sph", "sph.dx", 0.5, []),
    ("griffiths_lane_ex1.toml", "fem", "fem.element_size", 0.5, Q8),
    ("slope_one_crack.toml", "sph", "sph.dx", 0.0666666666666667, ["strength_reduction.tolerance = 0.01"]),
    ("slope_one_crack.toml", "fem", "fem.element_size", 0.1, ["strength_reduction.tolerance = 0.01"] + Q8),
]
# --exact: the vertical cut at two accuracies, each solver at the spacing that reaches it
# (measured 2026-12-24 with the scene's tolerance 0.01): about 1.1 % above the exact interval,
# SPH dx 0.5 (+1.13 %) and the FEM's Q9/P1 uniform h 0.5 (+1.13 %); about 0.7 %, SPH dx 0.25
# (+0.72 %), the FEM adaptive from h 1 after two cycles (+0.67 %) and uniform h 0.25 (+0.72 %).
# Both solvers run as `fos` does by default on the machine: slope-sph one SRF run per core (the
# warm-started vertical cut one at a time on all of them), slope-fem the look-ahead with one
# solve per core.
Q9P1 = ['fem.quadratic = "lagrange"', 'fem.volumetric_strain = "cell_linear"']
UNIFORM = ['fem.refinement = "uniform"']  # the scene ships adaptive refinement (three cycles)
EXACT = [
    ("tresca_vertical_cut.toml", "sph", "sph.dx", 0.5, []),
    ("tresca_vertical_cut.toml", "fem", "fem.element_size", 0.5, Q9P1 + UNIFORM),
    ("tresca_vertical_cut.toml", "sph", "sph.dx", 0.25, []),
    ("tresca_vertical_cut.toml", "fem", "fem.element_size", 1.0,
     Q9P1 + ['fem.refinement = "adaptive"', "fem.refinement_cycles = 2"]),
    ("tresca_vertical_cut.toml", "fem", "fem.element_size", 0.25, Q9P1 + UNIFORM),
]
QUICK = [
    ("griffiths_lane_ex1.toml", "sph", "sph.dx", 1.0, []),
    ("griffiths_lane_ex1.toml", "fem", "fem.element_size", 2.0, Q8),
    ("slope_one_crack.toml", "sph", "sph.dx", 0.2, []),
    ("slope_one_crack.toml", "fem", "fem.element_size", 0.4, Q8),
]


def load():
    try:
        return list(os.getloadavg())
    except OSError:
        return None


def configuration(j):
    """What a search's converged FOS belongs to, besides scene and solver: SPH's verdict criterion,
    the FEM's element, integration and volumetric strain (fos.json)."""
    if j.get("solver") == "sph":
        return (j.get("criterion") or {}).get("name", "threshold")
    d = j.get("details") or {}
    mesh = d.get("mesh") or {}
    return ", ".join(str(x) for x in (mesh.get("element", d.get("element", "")), mesh.get("integration"),
                                      mesh.get("volumetric_strain")) if x)


def converged_from(directory):
    """{(scene, solver, configuration): (estimate, source)} of the triples in `directory`: a
    campaign of reports/run_comparison.sh (its FOS steps gl_sph_fos_dx*, gl_fem_fos_h*,
    one_crack_...) or the GCI studies of verification/convergence/run_studies.sh (work/<slope>_<solver>/).
    The three finest bracketed searches of one configuration give the study (gci.py, with each
    FOS's half bracket); its estimate is the extrapolated FOS, or the finest of an oscillatory
    sequence. A triple without an estimate (divergent, no observable order) gives none."""
    found = {}
    studies = os.path.isdir(os.path.join(directory, "work"))
    for scene, key in SLOPE_KEYS.items():
        for solver in ("sph", "fem"):
            runs = (R.study_fos_results(directory, key, solver) if studies else
                    R.fos_results(directory, f"{key}_{solver}_fos_{'h' if solver == 'fem' else 'dx'}"))
            by_config = {}
            for r in runs:
                if r.bracketed:
                    by_config.setdefault(configuration(r.json), []).append(r)
            for config, rs in by_config.items():
                study = R.finest_triple_gci(rs)
                if study is None:
                    continue
                done, g = study
                if g.get("estimate") is None:
                    continue
                what = "Richardson extrapolation" if g.get("extrapolated") is not None else "finest FOS (oscillatory)"
                spacings = ", ".join(f"{r.size:g}" for r in reversed(done))
                source = (f"{what} of {solver.upper()} {done[0].size_label} {spacings} m in "
                          f"{os.path.basename(os.path.abspath(directory))}/ "
                          f"({'GCI studies' if studies else 'campaign'}; band +- {g['uncertainty']:.4f})")
                found[(scene, solver, config)] = (g["estimate"], source)
    return found


def exact_intervals(build):
    """{scene name: (lo, hi, source)} of the exact-FOS cases with bounds (exact_fos.py's CASES)."""
    sys.path.insert(0, os.path.join(SRC, "verification", "exact_fos"))
    import exact_fos  # noqa: E402
    pub = exact_fos.published(build)
    out = {}
    for case in exact_fos.CASES.values():
        if case.get("kind", "exact") == "exact":
            lo, hi, sources, _ = exact_fos.known_interval(pub, case)
            out[os.path.splitext(case["scene"])[0]] = (lo, hi, sources[0])
    return out


def run_case(build, out_dir, scene_file, solver, key, value, sets, sph_args, tolerance, variant="", converged=None,
             exact=None):
    name = f"{os.path.splitext(scene_file)[0]}_{solver}_{key.split('.')[-1]}{value:g}" + (f"_{variant}" if variant else "")
    if any("adaptive" in x for x in sets):
        name += "_adaptive"
    out = os.path.join(out_dir, name)
    os.makedirs(out, exist_ok=True)
    exe = os.path.join(build, "bin", "slope-sph" if solver == "sph" else "slope-fem")
    cmd = [exe, "fos", os.path.join(SCENES, scene_file), "--out", out, "--set", f"{key} = {value}"]
    for s in sets:
        cmd += ["--set", s]
    if solver == "sph":
        cmd += ["--quiet"] + list(sph_args)
    load_before = load()
    r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.monotonic()
    p = subprocess.run(cmd, capture_output=True, text=True)
    wall = time.monotonic() - t0
    r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)
    with open(os.path.join(out, "log"), "w") as f:
        f.write(p.stdout + p.stderr)
    rec = {"case": name, "variant": variant, "sph_args": list(sph_args) if solver == "sph" else [], "solver": solver, "resolution": {key: value}, "set": sets,
           "command": [os.path.relpath(c, SRC) if c.startswith(SRC) else c.replace(out_dir, "OUT_DIR") for c in cmd],
           "exit_code": p.returncode, "wall_time_s": wall, "cpu_time_s": cpu, "load_before": load_before, "load_after": load()}
    try:
        with open(os.path.join(out, "fos.json")) as f:
            j = json.load(f)
    except (OSError, ValueError):
        rec["error"] = "no fos.json"
        return rec
    scene = j["scene"]
    rec.update(scene=scene, fos=j["fos"], bracket=j["bracket"], srf_runs=j["srf_runs"],
               solver_wall_time_s=j["wall_time_s"], plan_tolerance=j["plan"]["tolerance"],
               criterion_text=(j.get("criterion") or {}).get("text"))
    if solver == "sph":
        d = j.get("details", {})
        rec["steps"] = sum(r.get("steps", 0) for r in j["runs"])
        rec["simulated_time_s"] = sum(r.get("simulated_time", 0.0) for r in j["runs"])
        rec["geostatic_wall_time_s"] = d.get("geostatic", {}).get("wall_time_s")
        rec["particles"] = d.get("particles")
    else:
        rec["newton_iterations"] = j.get("details", {}).get("total_newton_iterations")
    rec["configuration"] = configuration(j)
    conv = (converged or {}).get((scene, solver, rec["configuration"]))
    if exact and scene in exact and j["fos"] is not None:
        lo, hi, source = exact[scene]
        rec["exact_interval"], rec["converged_source"] = [lo, hi], f"exact interval: {source}"
        rec["converged_fos"] = 0.5 * (lo + hi)
        rec["error"] = j["fos"] - hi if j["fos"] > hi else j["fos"] - lo if j["fos"] < lo else 0.0
        rec["within_tolerance"] = abs(rec["error"]) <= tolerance
    elif conv and j["fos"] is not None:
        rec["converged_fos"], rec["converged_source"] = conv
        rec["error"] = j["fos"] - conv[0]
        rec["within_tolerance"] = abs(rec["error"]) <= tolerance
    return rec


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--build", default=os.path.join(SRC, "build"))
    ap.add_argument("--out", required=True)
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--report", action="store_true", help="the comparison campaign's cheaper cases")
    ap.add_argument("--label", default="")
    ap.add_argument("--exact", action="store_true", help="also the vertical cut, against its exact FOS")
    ap.add_argument("--variant", action="append", default=[], help="NAME=ARGS, extra slope-sph fos arguments")
    ap.add_argument("--only", help="scene name prefix, e.g. griffiths or slope_one")
    ap.add_argument("--tolerance", type=float, default=0.01)
    ap.add_argument("--converged", action="append", default=[],
                    help="a campaign's results or run_studies.sh's output: the triples that give each configuration's "
                         "converged FOS (later ones take precedence)")
    ap.add_argument("--case", action="append", default=[],
                    help="SCENE_FILE:SOLVER:SPACING instead of the built-in cases, e.g. griffiths_lane_ex1.toml:fem:0.2")
    a = ap.parse_args()
    converged = {}
    for d in a.converged:
        if not os.path.isdir(d):
            ap.error(f"--converged {d!r}: no such directory")
        converged.update(converged_from(d))
    cases = list(QUICK if a.quick else REPORT if a.report else CONVERGED_CASES)
    if a.exact:
        cases += EXACT
    if a.case:
        cases = []
        for c in a.case:
            parts = c.split(":")
            if len(parts) != 3:
                ap.error(f"--case {c!r}: expected SCENE_FILE:SOLVER:SPACING")
            scene_file, solver, spacing = parts
            if not os.path.isfile(os.path.join(SCENES, scene_file)):
                ap.error(f"--case {c!r}: no scene {scene_file!r} in verification/scenes")
            if solver not in ("sph", "fem"):
                ap.error(f"--case {c!r}: solver must be sph or fem, not {solver!r}")
            try:
                spacing_value = float(spacing)
            except ValueError:
                spacing_value = float("nan")
            if not spacing_value > 0:
                ap.error(f"--case {c!r}: spacing must be a positive number, not {spacing!r}")
            sets = ["strength_reduction.tolerance = 0.01"] if scene_file.startswith("slope_one_crack") else []
            if solver == "fem" and scene_file.startswith(("griffiths_lane_ex1", "slope_one_crack")):
                sets += Q8  # the element of the triples that give the converged value
            cases.append((scene_file, solver, "sph.dx" if solver == "sph" else "fem.element_size", spacing_value, sets))
    if a.only:
        cases = [c for c in cases if c[0].startswith(a.only)]
    os.makedirs(a.out, exist_ok=True)
    exact = exact_intervals(a.build) if any(c[0].startswith("tresca") for c in cases) else None
    variants = [("", [])]
    for v in a.variant:
        name, _, args = v.partition("=")
        variants.append((name, args.split()))
    records = []
    for c in cases:
        for vname, vargs in (variants if c[1] == "sph" else [("", [])]):
            r = run_case(a.build, a.out, *c, vargs, a.tolerance, vname, converged, exact)
            records.append(r)
            print(f"time_to_fos: {r['case']}: FOS {r.get('fos')} ({r.get('srf_runs')} SRF runs) in {r['wall_time_s']:.1f} s,"
                  f" exit {r['exit_code']}", flush=True)
    ratios = {}
    for scene in sorted({r.get("scene") for r in records if r.get("scene")}):
        w = {r["solver"]: r["wall_time_s"] for r in reversed(records)
             if r.get("scene") == scene and r["exit_code"] == 0 and not r["variant"]}
        if "sph" in w and "fem" in w:
            ratios[scene] = w["sph"] / w["fem"]
    doc = {"schema": "slope-time-to-fos/1", "label": a.label, "quick": a.quick,
           "cases_set": "quick" if a.quick else "report" if a.report else "converged", "tolerance": a.tolerance,
           "cores": os.cpu_count(), "variants": a.variant,
           "note": "wall times of one invocation, solvers run back to back; slope-sph runs its SRF runs one "
                   "per core (a warm-started scene one at a time), slope-fem as it runs by default",
           "cases": records, "ratio_sph_over_fem": ratios}
    tmp = os.path.join(a.out, "time_to_fos.json.tmp")
    with open(tmp, "w") as f:
        json.dump(doc, f, indent=1)
    os.replace(tmp, os.path.join(a.out, "time_to_fos.json"))
    print(f"{'case':44s} {'FOS':>7s} {'error':>8s} {'runs':>4s} {'wall s':>7s} {'CPU s':>7s}")
    for r in records:
        err = r.get("error")
        print(f"{r['case']:44s} {r.get('fos') or float('nan'):7.4f} "
              f"{(err if isinstance(err, float) else float('nan')):8.4f} {r.get('srf_runs') or 0:4d} {r['wall_time_s']:7.1f} {r['cpu_time_s']:7.1f}")
    for s, q in ratios.items():
        print(f"{s}: SPH/FEM wall = {q:.2f}")
    return 0 if all(r["exit_code"] == 0 for r in records) else 1


if __name__ == "__main__":
    sys.exit(main())
