#!/usr/bin/python3
"""Solution verification of the factor of safety against known answers (docs/verification.md,
Exact factors of safety).

    exact_fos.py --build BUILD --out OUT_DIR --level quick|standard|full [--records DIR]
                 [--case NAME ...] [--solver NAME ...]

Each case (CASES below) is a scene of verification/scenes whose factor of safety is known: an
interval [lo, hi] from rigorous limit-analysis bounds, read from `slope-exact published` (the
one home of published values, reference_solutions/published_values.h) and turned into a FOS
by the scene's stability number gamma H / c. A case of kind "upper_bound" has only a kinematic
bound (no lower bound read): its FOS is at most hi, and its studies are judged one-sided. A case
of kind "published" has instead a
published FOS that is not exact (lo = hi = that value): its studies are compared with it and
reported, never judged. For each solver configuration the level gives spacings:
- quick: one coarse spacing per solver. A regression check, not a verification: it passes
  when the FOS lies between lo (1 - 0.02) and hi (1 + bound), `bound` stated per configuration
  below from the error measured at its introduction (a change that moves the coarse result
  by a few per cent fails).
- --spacing V: that one spacing for every configuration, reported and not judged (the report
  fixture, run_comparison.sh --level quick).
- standard, full: three spacings, refinement ratio 2 (an adaptive search: its last three cycles,
  at the effective spacings of their cell counts; the full SPH ladder of a verified case,
  SHIPPED_LADDER: the scene's dx, its double and its half); the grid convergence index
  (verification/convergence/gci.py) gives the observed order, the estimate and its band. A
  study passes when the band contains the exact interval and the finest FOS lies within
  `finest` (1 % for the FEM reference, 2 % for SPH) of it. Only the defaults as the scenes ship
  them are judged (judged(): SPH, and the case's FEM default, the adaptive search of the exact
  scenes, whose last three cycles are its study: adaptive_runs); the uniform ladders are
  reported. The ladders search to LADDER_TOLERANCE, not the scene's. The standard level's triples are
  coarse (./run.sh) and are reported, not judged: their verdict is "not judged (coarse)".
Each search runs `slope-sph fos` / `slope-fem fos` through gci_study.run_fos (a finished run
with the same arguments is reused: OUT_DIR/work/<case>_<config>/). The LEM (`slope-lem`,
Bishop) is run once per case against the case's limit-equilibrium check value.
Writes OUT_DIR/exact_fos.json (schema slope-exact-fos/1) and, with --records, one verification
record per judged figure (the format of verification/cases/record.h). Prints a table. Exit 1
when a judged check fails or a run fails, 0 otherwise.
"""
import argparse
import json
import math
import os
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
SRC = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(SRC, "verification", "convergence"))
from gci import gci  # noqa: E402
from gci_study import run_fos  # noqa: E402
sys.path.insert(0, os.path.join(SRC, "reports"))
from write_records import passed, write  # noqa: E402

try:
    import tomllib
except ImportError:  # pragma: no cover
    tomllib = None

# The solver configurations: name, program, resolution key, extra scene keys.
# The uniform ladders name their mesh: the exact scenes ship adaptive refinement.
UNIFORM = ['fem.refinement = "uniform"']
CONFIGS = {
    "sph": ("sph", "sph.dx", []),
    # the 8-node displacement element, full integration (the default until 2026-12-24)
    "fem_q8": ("fem", "fem.element_size",
               UNIFORM + ['fem.quadratic = "serendipity"', 'fem.volumetric_strain = "gauss_point"']),
    "fem_q8_reduced": ("fem", "fem.element_size", UNIFORM + ['fem.integration = "reduced"']),
    # the default element in plane strain, named so that the configuration does not follow a default
    "fem_q9p1": ("fem", "fem.element_size",
                 UNIFORM + ['fem.quadratic = "lagrange"', 'fem.volumetric_strain = "cell_linear"']),
    # what the exact scenes ship: the scene's element (its reader's default) on the structured mesh
    # of the one spacing given, refined adaptively ADAPTIVE_CYCLES times; one search, whose last
    # three cycles are the study (adaptive_runs)
    "fem_adaptive": ("fem", "fem.element_size", ['fem.refinement = "adaptive"']),
}
ADAPTIVE_CYCLES = 3
FINEST = {"sph": 0.02, "fem": 0.01}  # the finest FOS within this fraction of the exact interval
# The configurations a ladder judges: the solvers' defaults as the scene ships them, SPH and the
# FEM's default, which is Q9/P1 on uniform meshes unless the case names another (key
# "fem_default": "fem_adaptive" for the scenes that ship adaptive refinement, whose element is the
# scene reader's: Q8 with reduced integration for a dilatant scene, else Q9/P1;
# docs/fem_reference.md). The other ladders measure which elements lock and how a uniform mesh
# converges, and are reported with what the same criteria say of them, not judged.
def judged(case, config):
    """Whether `config` is one of the case's defaults."""
    return config == "sph" or config == case.get("fem_default", "fem_q9p1")
# The search tolerance of the ladders (standard, full) instead of the scene's 0.01: the GCI
# reads the differences between the three FOS, and with the scene's tolerance each FOS is a
# bracket midpoint known to +-0.003, the size of the differences themselves between the finer
# spacings (0.006 on the vertical cut). 0.0025 leaves a final bracket of at most 0.0025, a
# quarter of that.
LADDER_TOLERANCE = 0.0025
# The full level's SPH ladder of a verified case: the scene's own dx (the resolution it ships),
# its double and its half, so that the study says how far the shipped result lies from the
# converged one and its three levels sit around it. On the associated phi = 30 cut, which ships
# dx 0.25, dx 1 (ten rows over H, +5.9 %) lies outside the asymptotic range: the ratio of
# successive differences is 2.6 from dx 1 to 0.25 and 1.6 from dx 0.5 to 0.125, so a ladder
# from dx 1 extrapolates from a coarse level that does not fit the fine ones (docs/exact_fos.md).
SHIPPED_LADDER = object()  # marker in CASES: the scene's dx, its double and its half


def read_scene(scene):
    """The parsed TOML of verification/scenes/<scene>."""
    with open(os.path.join(SRC, "verification", "scenes", scene), "rb") as f:
        return tomllib.load(f)


def sph_dx(scene):
    return float(read_scene(scene)["sph"]["dx"])


def resolve_spacings(case, spec):
    """The spacings of a level's entry: a list as given, or SHIPPED_LADDER for the scene's dx."""
    if spec is not SHIPPED_LADDER:
        return spec
    dx = sph_dx(case["scene"])
    return [2.0 * dx, dx, 0.5 * dx]


def level_spacings(case, level, spec, spacing=None):
    """(spacings, regression bound) of one configuration's entry `spec` of case[level]: quick
    entries are (spacings, bound), the ladders' a list or SHIPPED_LADDER (bound None); one
    --spacing replaces them all (not judged)."""
    if spacing:
        return [spacing], None
    if level == "quick":
        return spec
    return resolve_spacings(case, spec), None

# Cases: scene, height H of the stability number, the published keys of the bounds on
# gamma H / c, the limit-equilibrium check, and per level the spacings of each configuration
# (quick: one spacing and the stated regression bound on the error above hi).
CASES = {
    "tresca_vertical_cut": {
        "scene": "tresca_vertical_cut.toml", "height": 10.0,
        "lower": "tresca_vertical_cut_static_bound", "upper": "tresca_vertical_cut_kinematic_bound",
        "lem_check": "tresca_vertical_cut_toe_circle",
        # quick bounds: SPH dx 1.0 lies 1.5 % above hi with its small-strain runs (3.8 % in large
        # strain, the default before 2026-12-24, which this bound must catch), the default FEM
        # element (Q9/P1) at h 1.0 2.4 % (Q8 7.3 %; 2026-12-24, on the mesh that follows the toe's
        # step); the bounds leave 2 and 5 points (6 and 16 bisection half-widths of the scene's
        # tolerance 0.01) for changes that do not regress.
        "fem_default": "fem_adaptive",
        "quick": {"sph": ([1.0], 0.035), "fem_q9p1": ([1.0], 0.075)},
        "standard": {"sph": [2.0, 1.0, 0.5], "fem_q9p1": [4.0, 2.0, 1.0], "fem_q8": [4.0, 2.0, 1.0],
                     "fem_adaptive": [2.0]},
        "full": {"sph": SHIPPED_LADDER, "fem_adaptive": [1.0], "fem_q8": [1.0, 0.5, 0.25],
                 "fem_q8_reduced": [1.0, 0.5, 0.25], "fem_q9p1": [1.0, 0.5, 0.25]},
    },
    # Kinematic (upper) bounds only (kind "upper_bound"): the exact FOS lies at or below `hi`, no
    # lower bound read. phi = 0: hi = (gamma H / c of the bound) / (the scene's gamma H / c); phi > 0:
    # the FOS is not proportional to c, so the scene's c is the bound's (gamma H / c equal to it)
    # and hi = 1. Judged one-sided: the finest FOS at most `finest` above hi, and the GCI band
    # reaching down to hi. The LEM is checked against hi itself (no "lem_check" key).
    # psi = phi: the FEM's default element is Q8 with reduced integration (the scene reader's for a
    # dilatant scene; adaptive from h 1 as the scene ships it); its uniform ladder and Q9/P1's, the
    # element of the non-dilatant cases, are reported beside it (Q9/P1 locks: +3.7 % at h 0.25).
    "associated_vertical_cut_phi30": {
        "scene": "associated_vertical_cut_phi30.toml", "height": 10.0, "kind": "upper_bound",
        "upper": "associated_vertical_cut_phi30_log_spiral", "upper_is": "gamma_h_over_c",
        "fem_default": "fem_adaptive",
        # quick bound: the default element at h 2 lies 14.1 % above hi (2026-12-25); Q9/P1, the
        # element this case had before, 22.4 %: the bound 18 % catches a fall back to it.
        "quick": {"fem_q8_reduced": ([2.0], 0.18)},
        "standard": {"sph": [2.0, 1.0, 0.5], "fem_q8_reduced": [4.0, 2.0, 1.0], "fem_q9p1": [4.0, 2.0, 1.0],
                     "fem_adaptive": [2.0]},
        "full": {"sph": SHIPPED_LADDER, "fem_adaptive": [1.0], "fem_q8_reduced": [1.0, 0.5, 0.25],
                 "fem_q9p1": [1.0, 0.5, 0.25]},
    },
    "taylor_undrained_slope_60": {
        "scene": "taylor_undrained_slope_60.toml", "height": 10.0, "kind": "upper_bound",
        "upper": "taylor_undrained_slope_60_stability_number", "upper_is": "c_over_gamma_h",
        "fem_default": "fem_adaptive",
        # quick: the scene's adaptive FEM from h 2, one cycle (the path the scenes ship, in 8 s):
        # 1.2719, 1.75 % above the bound (2026-12-25); the structured mesh it refines gives
        # 1.3031 (+4.25 %), so the bound 3 % catches a refinement that does nothing and leaves
        # four bisection half-widths for changes that do not regress.
        "quick": {"fem_adaptive": ([2.0], 0.03)},
        "standard": {"sph": [2.0, 1.0, 0.5], "fem_q9p1": [4.0, 2.0, 1.0], "fem_adaptive": [2.0]},
        "full": {"sph": SHIPPED_LADDER, "fem_adaptive": [1.0], "fem_q9p1": [1.0, 0.5, 0.25]},
    },
    # Griffiths & Lane (1999) Example 4 with cu2/cu1 = 1: a published FE value (1.448), not exact;
    # Bishop's circle search is for phi = 0 a kinematic bound (rigid rotation on a circle), so the
    # exact FOS lies at or below the LEM's. The FEM runs Q9/P1 (the mesher follows the toe flat's
    # step and the face since the mapped zone is clipped at the face's foot; h 1: 1.4531 in 56 s).
    "griffiths_lane_ex4_undrained": {
        "scene": "griffiths_lane_ex4_undrained.toml", "kind": "published",
        "published": "griffiths_lane_ex4_fe_fos", "lem_check": "griffiths_lane_ex4_taylor_fos",
        "quick": {},
        # SPH at dx 2 (five rows over H) fails at every SRF of the plan, the FOS below its minimum
        # 1 (2026-12-25): the standard triple starts at dx 1.25, which divides the 75 m x 20 m box
        "standard": {"sph": [1.25, 1.0, 0.5], "fem_q9p1": [4.0, 2.0, 1.0]},
        "full": {"sph": [1.0, 0.5, 0.25], "fem_q9p1": [2.0, 1.0, 0.5]},
    },
}


def published(build):
    out = subprocess.run([os.path.join(build, "bin", "slope-exact"), "published"], capture_output=True,
                         text=True, check=True).stdout
    return json.loads(out)["values"]  # {key: {"value", "source"}}


def stability_number(scene, height):
    """gamma H / c of the scene (unit weight from density and gravity, the material's cohesion)
    and its friction angle (degrees)."""
    sc = read_scene(scene)
    g = sc["loading"]["gravity"]
    gamma = sc["material"]["density"] * (g[0] ** 2 + g[1] ** 2) ** 0.5
    return gamma * height / sc["material"]["cohesion"], sc["material"].get("friction_angle", 0.0)


def bound_as_fos(pub, case, key, n, phi):
    """A published stability number (gamma H / c, or c / (gamma H) where case['upper_is'] says so)
    as the FOS of the scene whose gamma H / c is n (see CASES, kind "upper_bound")."""
    v = pub[key]["value"]
    big_n = 1.0 / v if case.get("upper_is") == "c_over_gamma_h" else v
    if phi == 0.0:
        return big_n / n
    if abs(n / big_n - 1.0) > 1e-3:
        raise SystemExit(f"exact_fos: {case['scene']}: gamma H / c = {n:.5g}, not the bound's {big_n:.5g}: with "
                         "phi > 0 the bound is a FOS only at its own stability number")
    return 1.0


def known_interval(pub, case):
    """The known FOS of a case as [lo, hi], its sources and the stability number that turned the
    published bounds into it (a published case: lo = hi = its value, n = 1)."""
    if case.get("kind") == "published":
        v = pub[case["published"]]
        return v["value"], v["value"], [v["source"]], 1.0
    n, phi = stability_number(case["scene"], case["height"])
    if case.get("kind") == "upper_bound":  # lo None: no lower bound
        return None, bound_as_fos(pub, case, case["upper"], n, phi), [pub[case["upper"]]["source"]], n
    return (pub[case["lower"]]["value"] / n, pub[case["upper"]]["value"] / n,
            [pub[case["lower"]]["source"], pub[case["upper"]]["source"]], n)


def error_from(fos, lo, hi):
    """Signed relative distance of fos from [lo, hi]: 0 inside, + above hi (over hi), - below lo.
    An upper bound alone (lo None): the signed distance from hi, negative below it."""
    if lo is None:
        return (fos - hi) / hi
    if fos > hi:
        return (fos - hi) / hi
    if fos < lo:
        return (fos - lo) / lo
    return 0.0


def known_text(lo, hi):
    return f"at most {hi:.5f}" if lo is None else f"[{lo:.5f}, {hi:.5f}]"


def run_lem(build, scene, work):
    os.makedirs(work, exist_ok=True)
    out = os.path.join(work, "lem.json")
    t0 = time.monotonic()
    p = subprocess.run([os.path.join(build, "bin", "slope-lem"), scene, "--out", out], capture_output=True, text=True)
    if p.returncode != 0:
        print(p.stderr, file=sys.stderr)
        return None
    with open(out) as f:
        j = json.load(f)
    return {"fos": j["fos"], "wall_time_s": time.monotonic() - t0}


def write_record(dirname, case, metric, value, kind, lower, upper, reference, resolution, wall):
    """One verification record in the format of verification/cases/record.h, through the
    project's Python writer of it (reports/write_records.py); printed only without a folder."""
    if dirname:
        write(dirname, case, metric, value, kind, lower, upper, reference, resolution, wall)
    else:
        print(f"[record] {case:34s} {metric:28s} {value:12.6g}  "
              f"{'PASS' if passed(value, kind, lower, upper) else 'FAIL'}  [{resolution}]")
    return passed(value, kind, lower, upper)


def adaptive_runs(j, h0, lo, hi, n):
    """The last n cycles of an adaptive search (fos.json details.refinement.cycles) as the runs of a
    study: each cycle's FOS and bracket at the effective spacing h0 sqrt(N0 / N) of its N cells (N0 those of
    the structured mesh of h0; Celik et al.'s representative cell size (A / N)^(1/2)), and its own wall
    time and that of the search up to it, cycle 0 included (search_wall_time_s: what a search that
    stopped there costs)."""
    cycles = j["details"]["refinement"]["cycles"]
    n0 = cycles[0]["cells"]
    upto = [sum(c["wall_time_s"] for c in cycles[:k + 1]) for k in range(len(cycles))]
    return [{"spacing": h0 * math.sqrt(n0 / c["cells"]), "cycle": c["cycle"], "cells": c["cells"], "fos": c["fos"],
             "bracket": c["bracket"], "srf_runs": c["srf_runs"], "wall_time_s": c["wall_time_s"],
             "search_wall_time_s": t, "error": error_from(c["fos"], lo, hi)}
            for c, t in list(zip(cycles, upto))[-n:]]


def run_study(a, name, case, config, spacings, lo, hi, regression_bound):
    program, key, extra = CONFIGS[config]
    scene = os.path.join(SRC, "verification", "scenes", case["scene"])
    work = os.path.join(a.out, "work", f"{name}_{config}")
    os.makedirs(work, exist_ok=True)
    runs = []

    def failed(why):
        return {"config": config, "solver": program, "spacings": spacings, "runs": runs, "verdict": "FAIL",
                "why": why}
    adaptive = config == "fem_adaptive"
    # an adaptive search is a ladder of its own (its last three cycles) but in the quick level,
    # where it runs one cycle as a regression check
    ladder = (len(spacings) > 1 or (adaptive and a.level != "quick")) and not a.spacing
    if ladder:
        extra = extra + [f"strength_reduction.tolerance = {LADDER_TOLERANCE}"]
    if adaptive:
        extra = extra + [f"fem.refinement_cycles = {ADAPTIVE_CYCLES if ladder else 1}"]
        t0 = time.monotonic()
        j = run_fos(a.build, program, scene, key, spacings[0], extra, work)
        if j is None or not j.get("bracketed"):
            return failed(f"the adaptive search from {key} = {spacings[0]} did not bracket")
        h0 = spacings[0]
        cycles = j["details"]["refinement"]["cycles"]
        want = 1 + (ADAPTIVE_CYCLES if ladder else 1)
        cells = [c["cells"] for c in cycles]
        if len(cycles) != want or any(b <= a for a, b in zip(cells, cells[1:])):
            # a search that stopped refining (fem.max_cells, no cell flagged) or a cycle that did not
            # grow the mesh has no study of three distinct meshes
            return failed(f"the adaptive search from {key} = {h0} ran {len(cycles)} cycles on {cells} cells, "
                          f"not {want} on growing meshes")
        runs = adaptive_runs(j, h0, lo, hi, 3 if ladder else 1)
        spacings = [r["spacing"] for r in runs]
        for r in runs:
            print(f"exact_fos: {name} {config} cycle {r['cycle']} ({r['cells']} cells, effective h {r['spacing']:.3f}): "
                  f"FOS {r['fos']:.4f} ({100 * r['error']:+.2f} % from {known_text(lo, hi)}), {r['wall_time_s']:.1f} s",
                  flush=True)
        print(f"exact_fos: {name} {config}: {j['wall_time_s']:.1f} s in all ({time.monotonic() - t0:.1f} s here)",
              flush=True)
    for v in ([] if adaptive else spacings):
        t0 = time.monotonic()
        j = run_fos(a.build, program, scene, key, v, extra, work)
        if j is None or not j.get("bracketed"):
            return failed(f"the search at {key} = {v} did not bracket")
        runs.append({"spacing": float(v), "fos": j["fos"], "bracket": j["bracket"], "srf_runs": j["srf_runs"],
                     "wall_time_s": j["wall_time_s"], "error": error_from(j["fos"], lo, hi)})
        print(f"exact_fos: {name} {config} {key} = {v}: FOS {j['fos']:.4f} ({100 * runs[-1]['error']:+.2f} % "
              f"from {known_text(lo, hi)}), {j['wall_time_s']:.1f} s ({time.monotonic() - t0:.1f} s here)", flush=True)
    st = {"config": config, "solver": program, "parameter": key, "spacings": spacings, "runs": runs,
          "wall_time_s": j["wall_time_s"] if adaptive else sum(r["wall_time_s"] for r in runs)}
    finest = runs[-1] if adaptive else min(runs, key=lambda r: r["spacing"])  # adaptive: the last cycle
    res = f"{key.split('.')[-1]} = {finest['spacing']:g} m"
    if adaptive:
        st["adaptive_from"] = h0
        res = f"adaptive, cycle {finest['cycle']}: {finest['cells']} cells (effective h {finest['spacing']:.3g} m)"
    ref = (f"kinematic bound: FOS at most {hi:.5f} (no lower bound read)" if lo is None else
           f"exact: FOS in [{lo:.5f}, {hi:.5f}] (limit-analysis bounds)")
    if len(runs) == 1 and regression_bound is None:
        st["verdict"] = "not judged (--spacing)"
        return st
    compared = case.get("kind") == "published"
    if compared and len(runs) == 1:
        st["verdict"] = "compared (published, not exact)"
        return st
    if len(runs) == 1:
        st["regression_bound"] = regression_bound
        ok = write_record(a.records, f"exact_fos_{name}_{config}", "fos_error_above_exact", finest["error"],
                          "range", -0.02, regression_bound, ref + ", coarse regression bound", res,
                          finest["wall_time_s"])
        st["verdict"] = "PASS" if ok else "FAIL"
        return st
    g = gci([r["spacing"] for r in runs], [r["fos"] for r in runs],
            u=[0.5 * (r["bracket"][1] - r["bracket"][0]) for r in runs])
    st["gci"] = g
    band = g.get("band")
    if lo is None:  # an upper bound: the band reaches down to it, the finest at most `finest` above
        st["band_contains_exact"] = bool(band) and band[0] <= hi
        st["finest_within"] = finest["error"] <= FINEST[program]
    else:
        st["band_contains_exact"] = bool(band) and band[0] <= lo and hi <= band[1]
        st["finest_within"] = abs(finest["error"]) <= FINEST[program]
    st["finest_error"] = finest["error"]
    # The observed order of the error itself (against the exact interval's midpoint), from the
    # two finest spacings: what the log-log plot shows.
    mid = hi if lo is None else 0.5 * (lo + hi)
    r2 = sorted(runs, key=lambda r: r["spacing"])[:2]
    e0, e1 = abs(r2[0]["fos"] - mid), abs(r2[1]["fos"] - mid)
    st["error_order"] = math.log(e1 / e0) / math.log(r2[1]["spacing"] / r2[0]["spacing"]) if e0 > 0 and e1 > 0 else None
    if compared:
        st["verdict"] = "compared (published, not exact)"
        return st
    if a.level == "standard":
        st["verdict"] = "not judged (coarse)"
        return st
    if not judged(case, config):
        # by the same criteria, so that a uniform ladder's shortfall stays visible
        st["verdict"] = (f"reported (not a default; band {'holds' if st['band_contains_exact'] else 'misses'} the known "
                         f"value, finest {'within' if st['finest_within'] else 'outside'} "
                         f"{100 * FINEST[program]:g} %)")
        return st
    if lo is None:
        ok1 = write_record(a.records, f"exact_fos_{name}_{config}", "band_reaches_bound",
                           float(st["band_contains_exact"]), "min", 1.0, 1.0,
                           ref + ": the GCI band of the finest reaches down to it", res, st["wall_time_s"])
        ok2 = write_record(a.records, f"exact_fos_{name}_{config}", "finest_excess_over_bound", finest["error"],
                           "max", -1.0, FINEST[program], ref, res, st["wall_time_s"])
    else:
        ok1 = write_record(a.records, f"exact_fos_{name}_{config}", "band_contains_exact",
                           float(st["band_contains_exact"]), "min", 1.0, 1.0,
                           ref + ": the GCI band of the finest contains it", res, st["wall_time_s"])
        ok2 = write_record(a.records, f"exact_fos_{name}_{config}", "finest_error_from_exact", abs(finest["error"]),
                           "max", 0.0, FINEST[program], ref, res, st["wall_time_s"])
    st["verdict"] = "PASS" if ok1 and ok2 else "FAIL"
    return st


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--build", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--level", choices=["quick", "standard", "full"], required=True)
    ap.add_argument("--records")
    ap.add_argument("--case", action="append")
    ap.add_argument("--solver", action="append", help="configurations to run, of " + ", ".join(CONFIGS) + " (default: the level's)")
    ap.add_argument("--spacing", type=float,
                    help="one spacing for every configuration instead of the level's, reported and not judged "
                         "(the report fixture)")
    a = ap.parse_args()
    a.build, a.out = os.path.abspath(a.build), os.path.abspath(a.out)
    os.makedirs(a.out, exist_ok=True)
    pub = published(a.build)
    t_all = time.monotonic()
    doc = {"schema": "slope-exact-fos/1", "level": a.level, "cases": []}
    failed = False
    for name, case in CASES.items():
        if a.case and name not in a.case:
            continue
        lo, hi, sources, n = known_interval(pub, case)
        entry = {"case": name, "scene": case["scene"], "kind": case.get("kind", "exact"), "stability_number": n,
                 "exact": [lo, hi], "sources": sources, "studies": []}
        lem = run_lem(a.build, os.path.join(SRC, "verification", "scenes", case["scene"]),
                      os.path.join(a.out, "work", f"{name}_lem"))
        if lem:
            bound = case.get("kind") == "upper_bound"
            check = hi if bound else pub[case["lem_check"]]["value"] / n
            entry["lem"] = dict(lem, check=check, check_source=sources[0] if bound else pub[case["lem_check"]]["source"],
                                error=error_from(lem["fos"], lo, hi))
        for config, spec in case[a.level].items():
            if a.solver and config not in a.solver:
                continue
            spacings, bound = level_spacings(case, a.level, spec, a.spacing)
            st = run_study(a, name, case, config, spacings, lo, hi, bound)
            entry["studies"].append(st)
            failed |= st["verdict"] == "FAIL"
        doc["cases"].append(entry)
    doc["wall_time_s"] = time.monotonic() - t_all
    tmp = os.path.join(a.out, "exact_fos.json.tmp")
    with open(tmp, "w") as f:
        json.dump(doc, f, indent=1)
        f.write("\n")
    os.replace(tmp, os.path.join(a.out, "exact_fos.json"))
    for e in doc["cases"]:
        if e["kind"] == "published":
            print(f"\n{e['case']}: published FOS {e['exact'][0]:.4f}, not exact ({e['sources'][0]})")
        elif e["kind"] == "upper_bound":
            print(f"\n{e['case']}: FOS at most {e['exact'][1]:.4f} (kinematic bound; gamma H / c = "
                  f"{e['stability_number']:g}; {e['sources'][0]})")
        else:
            print(f"\n{e['case']}: exact FOS [{e['exact'][0]:.5f}, {e['exact'][1]:.5f}] "
                  f"(gamma H / c = {e['stability_number']:g})")
        if "lem" in e:
            print(f"  LEM (Bishop) {e['lem']['fos']:.4f} ({100 * e['lem']['error']:+.2f} %), "
                  f"check {e['lem']['check']:.4f}")
        for st in e["studies"]:
            fos = ", ".join(f"{r['fos']:.4f}" for r in st["runs"])
            err = ", ".join(f"{100 * r['error']:+.2f}" for r in st["runs"])
            extra = ""
            if "gci" in st:
                g = st["gci"]
                band = g.get("band")
                extra = (f"; order {g.get('observed_order') if g.get('observed_order') is None else round(g['observed_order'], 2)}"
                         f", band {'-' if not band else f'[{band[0]:.4f}, {band[1]:.4f}]'}"
                         f", contains exact: {st['band_contains_exact']}")
            sp = ", ".join(f"{v:.3g}" for v in st['spacings'])
            print(f"  {st['config']:15s} {st.get('parameter', '')} [{sp}]: FOS {fos} (error % {err}){extra}"
                  f" -> {st['verdict']}")
    print(f"exact_fos: {os.path.join(a.out, 'exact_fos.json')} ({doc['wall_time_s']:.0f} s)")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
