#!/usr/bin/python3
"""The published benchmark suite: the factor of safety of each case against the published codes'
values (docs/benchmarks.md). A comparison, not a verification: the published values are other
codes' answers, not exact ones.

    benchmarks.py --build BUILD --out OUT_DIR --level quick|standard|full [--records DIR]
                  [--case NAME ...] [--solver lem|sph|fem ...] [--reuse-only]

The cases are data (verification/benchmarks/cases.toml: scene, source, published codes); their
published values come from `slope-exact published` (reference_solutions/published_values.h,
keys <case>_<code>), never from this file. For each case the runner runs slope-lem (Bishop),
`slope-sph fos` and `slope-fem fos` (through the GCI study's run_fos: a finished search with the
same arguments by the same program is reused, OUT_DIR/work/<case>_<solver>/) at the level's
resolutions (LEVELS below):
- quick (ctest benchmarks_quick): the cases marked quick; SPH at dx 1, FEM at h 1;
- standard: every case; SPH at dx 0.5 (the suite's coarse spacing), FEM at h 1;
- full (ctest benchmarks_full): every case; three spacings per solver whose finest is the
  standard level's, refinement ratio sqrt(2) (above the 1.3 the GCI procedure asks for), and the
  grid convergence index of verification/convergence/gci.py: the full level states how far the
  standard level's FOS may lie from its converged value, at about 1.6 times its cost.
A case's `spacing_scale` (cases.toml, default 1) multiplies every spacing: a slope much lower
than the others keeps about as many particles and elements over its height.
Verdict per case and solver: pass when its FOS lies within [min, max] of the published values,
widened by half a unit of their last digit (the source's `rounding`: they are rounded) and by
the solver's own uncertainty: at quick and standard the half-width of its final SRF bracket
(the search tolerance; none for the LEM), at full the GCI uncertainty of its finest FOS
(GCI |f1| + half bracket). A search that does not bracket the FOS within the scene's
[strength_reduction.min, max] fails its verdict (its FOS lies outside that range).

Writes OUT_DIR/benchmarks.json (schema slope-benchmarks/1), OUT_DIR/benchmarks.md (the summary
table) and, with --records, one verification record per solver (the format of
verification/cases/record.h): its passes over the level's whole case set against the level's
floor, the check that fails the run; a case's verdict against the published range is a
comparison, reported in the table and the JSON, and is no record of its own. Prints the table,
the passes per solver and the wall time.

Exit status: a failed verdict is reported (table, JSON), not an error. Exit 1 only when
a run crashes (any exit but 0, or 3 = not bracketed with its fos.json), a result is missing,
or, when the level's whole case set ran, the passes of a solver fall below the floor
cases.toml states for the level (a regression check, measured); 0 otherwise.
"""
import argparse
import datetime
import json
import os
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
SRC = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(SRC, "verification", "convergence"))
from gci import gci  # noqa: E402
from gci_study import file_digest, run_fos  # noqa: E402
sys.path.insert(0, os.path.join(SRC, "reports"))
from write_records import write  # noqa: E402
sys.path.insert(0, os.path.join(SRC, "verification", "exact_fos"))
import exact_fos  # noqa: E402

import tomllib  # noqa: E402

SCHEMA = "slope-benchmarks/1"
SOLVERS = ("lem", "sph", "fem")
KEYS = {"sph": "sph.dx", "fem": "fem.element_size"}
# Spacings per level (m): SPH dx, FEM element size h (the default element, Q9/P1 in plane strain).
LEVELS = {
    "quick": {"sph": [1.0], "fem": [1.0]},
    "standard": {"sph": [0.5], "fem": [1.0]},
    "full": {"sph": [1.0, 0.7071, 0.5], "fem": [2.0, 1.4142, 1.0]},
}
# slope-sph runs its SRF runs one at a time (the suite runs one solver process at a time, on one
# core); slope-fem gets --threads 1 from run_fos.
OPTIONS = {"sph": ["--parallel", "1"], "fem": []}


def load_cases(path):
    with open(path, "rb") as f:
        d = tomllib.load(f)
    return d["case"], d["source"], d.get("floors", {})


def published(build):
    return exact_fos.published(build)


def published_of(case, source, pub):
    """[(code name, value)] of a case, and the missing keys."""
    vals, missing = [], []
    for code in case["codes"]:
        key = f"{case['name']}_{code}"
        if key in pub:
            vals.append((source["codes"].get(code, code), pub[key]["value"]))
        else:
            missing.append(key)
    return vals, missing


def commit():
    try:
        return subprocess.run(["git", "-C", SRC, "rev-parse", "--short", "HEAD"], capture_output=True, text=True,
                              check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return None


def verdict(fos, lo, hi, widen):
    return lo - widen <= fos <= hi + widen


def run_lem(a, case):
    r = exact_fos.run_lem(a.build, os.path.join(SRC, case["scene"]), os.path.join(a.out, "work", f"{case['name']}_lem"))
    if r is None:
        return {"solver": "lem", "error": "slope-lem failed"}
    return {"solver": "lem", "fos": r["fos"], "bracketed": True, "uncertainty": 0.0, "wall_time_s": r["wall_time_s"],
            "resolution": "Bishop circle search"}


def run_solver(a, case, solver, spacings):
    """One search per spacing; the finest's FOS, its uncertainty (half bracket, or the GCI's at
    three spacings) and the runs. 'error' when a run crashed."""
    scene = os.path.join(SRC, case["scene"])
    work = os.path.join(a.out, "work", f"{case['name']}_{solver}")
    os.makedirs(work, exist_ok=True)
    key = KEYS[solver]
    runs = []
    for v in spacings:
        if a.reuse_only and not (os.path.isfile(os.path.join(work, f"{solver}_{v}", "fos.json")) and
                                 os.path.isfile(os.path.join(work, f"{solver}_{v}.args.json"))):
            return {"solver": solver, "parameter": key, "spacings": spacings, "runs": runs, "not_run": True,
                    "resolution": f"{key.split('.')[-1]} = {v:g} m", "wall_time_s": 0.0}
        t0 = time.monotonic()
        j = run_fos(a.build, solver, scene, key, v, [], work, OPTIONS[solver], unbracketed_ok=True)
        if j is None:
            return {"solver": solver, "parameter": key, "spacings": spacings, "runs": runs,
                    "error": f"slope-{solver} fos at {key} = {v} failed (crash or bad exit)"}
        run = {"spacing": float(v), "bracketed": bool(j.get("bracketed")), "fos": j.get("fos"),
               "bracket": j.get("bracket"), "srf_runs": j.get("srf_runs"), "wall_time_s": j.get("wall_time_s"),
               "message": j.get("message")}
        runs.append(run)
        shown = f"{run['fos']:.4f}" if run["bracketed"] else f"not bracketed {run['bracket']}"
        print(f"benchmarks: {case['name']} {solver} {key} = {v}: FOS {shown}, {run['srf_runs']} SRF runs, "
              f"{run['wall_time_s']:.1f} s ({time.monotonic() - t0:.1f} s here)", flush=True)
    finest = min(runs, key=lambda r: r["spacing"])
    st = {"solver": solver, "parameter": key, "spacings": spacings, "runs": runs,
          "resolution": f"{key.split('.')[-1]} = {finest['spacing']:g} m",
          "wall_time_s": sum(r["wall_time_s"] or 0.0 for r in runs), "bracketed": finest["bracketed"],
          "fos": finest["fos"]}
    if not finest["bracketed"]:
        # Stable up to max (bracket [max, None]) or failed down to min ([None, min]): the FOS
        # lies beyond that end, which is what the table shows.
        lo_b, hi_b = finest["bracket"] if finest["bracket"] else (None, None)
        st["beyond"] = lo_b if lo_b is not None else hi_b
        st["uncertainty"] = 0.0
        return st
    u = 0.5 * (finest["bracket"][1] - finest["bracket"][0])
    st["uncertainty"] = u
    if len(runs) >= 3:
        if not all(r["bracketed"] for r in runs):
            st["gci"] = None
            st["uncertainty_from"] = "half bracket (a coarser search did not bracket: no GCI)"
            return st
        g = gci([r["spacing"] for r in runs], [r["fos"] for r in runs],
                u=[0.5 * (r["bracket"][1] - r["bracket"][0]) for r in runs])
        st["gci"] = g
        if g.get("uncertainty") is not None:
            st["uncertainty"] = g["uncertainty"]
            st["uncertainty_from"] = "GCI band"
        else:
            st["uncertainty_from"] = "half bracket (no GCI band)"
    else:
        st["uncertainty_from"] = "half bracket"
    return st


def judge(st, lo, hi, rounding):
    """The verdict of one solver's result `st` on one case against the published range [lo, hi]."""
    if "error" in st:
        st["verdict"] = "ERROR"
        return
    if st.get("not_run"):
        st["verdict"] = "NOT RUN"
        return
    if lo is None:  # no published value: a curve's point, shown and not judged
        st["verdict"] = "NOT JUDGED"
        return
    widen = rounding + st["uncertainty"]
    ok = st["bracketed"] and verdict(st["fos"], lo, hi, widen)
    st["widened"] = [lo - widen, hi + widen]
    st["verdict"] = "PASS" if ok else "FAIL"


def fmt(st):
    if st is None:
        return "-"
    if "error" in st:
        return "crash"
    if st.get("not_run"):
        return "not run"
    if not st["bracketed"]:
        return f"n.b. (beyond {st['beyond']:g})"
    u = st.get("uncertainty") if st["solver"] != "lem" and st.get("uncertainty_from") == "GCI band" else None
    return f"{st['fos']:.3f}" + (f" +- {u:.3f}" if u is not None else "")


def table(doc):
    head = "| case | published (" + "; ".join(["codes"]) + ") | min-max | LEM | SPH | FEM | verdicts LEM/SPH/FEM |"
    lines = [head, "|---|---|---|---|---|---|---|"]
    for e in doc["cases"]:
        if not e.get("run", True):
            lines.append(f"| {e['case']} | {e.get('known', '-')} | - | - | - | - | by reference: exact_fos.py |")
            continue
        pubs = ", ".join(f"{n} {v:g}" for n, v in e["published"])
        by = {s["solver"]: s for s in e["results"]}
        v = "/".join(by[s]["verdict"].lower() if s in by else "-" for s in SOLVERS)
        rng = f"{e['range'][0]:g}-{e['range'][1]:g}" if e["range"][0] is not None else "-"
        lines.append(f"| {e['case']} | {pubs or 'none'} | {rng} | {fmt(by.get('lem'))} | "
                     f"{fmt(by.get('sph'))} | {fmt(by.get('fem'))} | {v} |")
    p = doc["passes"]
    lines.append("")
    lines.append(f"Passes: LEM {p['lem']}/{doc['judged']['lem']}, SPH {p['sph']}/{doc['judged']['sph']}, "
                 f"FEM {p['fem']}/{doc['judged']['fem']}; level {doc['level']}, {doc['wall_time_s']:.0f} s wall "
                 f"({doc['searches_wall_time_s']:.0f} s in the searches, reused ones included), "
                 f"commit {doc.get('commit')}, {doc['date']}.")
    return "\n".join(lines) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--build", required=True, help="build folder with bin/slope-{sph,fem,lem,exact}")
    ap.add_argument("--out", required=True)
    ap.add_argument("--level", choices=list(LEVELS), required=True)
    ap.add_argument("--records")
    ap.add_argument("--cases", default=os.path.join(HERE, "cases.toml"))
    ap.add_argument("--case", action="append", help="run only these cases (no floor check)")
    ap.add_argument("--solver", action="append", choices=SOLVERS, help="run only these solvers (no floor check)")
    ap.add_argument("--reuse-only", action="store_true",
                    help="start no SPH or FEM search: report the finished ones of OUT_DIR/work, the others as not run "
                         "(no floor check; the table of a run cut short)")
    a = ap.parse_args()
    a.build, a.out = os.path.abspath(a.build), os.path.abspath(a.out)
    if a.records:
        a.records = os.path.abspath(a.records)
    os.makedirs(a.out, exist_ok=True)
    cases, sources, floors = load_cases(a.cases)
    pub = published(a.build)
    t_all = time.monotonic()
    doc = {"schema": SCHEMA, "level": a.level, "commit": commit(),
           "programs": {s: file_digest(os.path.join(a.build, "bin", f"slope-{s}"))[:12] for s in SOLVERS},
           "date": datetime.date.today().isoformat(), "spacings": LEVELS[a.level], "cases": []}
    hard = []  # what makes the exit status 1
    solvers = a.solver or list(SOLVERS)
    for case in cases:
        if a.case and case["name"] not in a.case:
            continue
        if a.level == "quick" and not case.get("quick") and not a.case and case.get("run", True):
            continue
        src = sources[case["source"]]
        entry = {"case": case["name"], "scene": case["scene"], "source": src["citation"], "run": case.get("run", True)}
        if not case.get("run", True):
            ex = exact_fos.CASES.get(case["name"])
            if ex:
                lo, hi, _, _ = exact_fos.known_interval(pub, ex)
                entry["known"] = (f"exact [{lo:.5f}, {hi:.5f}]" if ex.get("kind") != "published"
                                  else f"published {lo:g}, not exact")
            entry["note"] = case.get("note", "")
            doc["cases"].append(entry)
            continue
        vals, missing = published_of(case, src, pub)
        if missing or (not vals and case["codes"]):
            hard.append(f"{case['name']}: published values missing: {', '.join(missing) or 'none listed'}")
            continue
        if "curve" in case:
            entry["curve"] = case["curve"]
        lo, hi = (min(v for _, v in vals), max(v for _, v in vals)) if vals else (None, None)
        entry.update(published=vals, range=[lo, hi], rounding=src.get("rounding", 0.0), results=[])
        for solver in solvers:
            scale = case.get("spacing_scale", 1.0)
            if isinstance(scale, dict):
                scale = scale.get(solver, 1.0)
            st = run_lem(a, case) if solver == "lem" else \
                run_solver(a, case, solver, [scale * v for v in LEVELS[a.level][solver]])
            judge(st, lo, hi, entry["rounding"])
            if st["verdict"] == "ERROR":
                hard.append(f"{case['name']} {solver}: {st['error']}")
            entry["results"].append(st)
            print(f"benchmarks: {case['name']} {solver}: {fmt(st)} in [{lo:g}, {hi:g}] widened to "
                  f"[{st.get('widened', [0, 0])[0]:.4f}, {st.get('widened', [0, 0])[1]:.4f}] -> {st['verdict']}"
                  if lo is not None else f"benchmarks: {case['name']} {solver}: {fmt(st)} (no published value)",
                  flush=True)
        doc["cases"].append(entry)
    run = [e for e in doc["cases"] if e.get("run", True)]
    doc["passes"] = {s: sum(1 for e in run for st in e["results"] if st["solver"] == s and st["verdict"] == "PASS")
                     for s in SOLVERS}
    doc["judged"] = {s: sum(1 for e in run for st in e["results"]
                            if st["solver"] == s and st["verdict"] not in ("NOT RUN", "NOT JUDGED"))
                     for s in SOLVERS}
    doc["wall_time_s"] = time.monotonic() - t_all
    # The searches' own wall times (from their fos.json / lem run): the same when a rerun reuses them.
    doc["searches_wall_time_s"] = sum(st.get("wall_time_s") or 0.0 for e in run for st in e["results"])
    whole = not a.case and not a.solver and not a.reuse_only
    floor = floors.get(a.level, {})
    doc["floors"] = floor
    if whole:
        for s in SOLVERS:
            if doc["passes"][s] < floor.get(s, 0):
                hard.append(f"{s}: {doc['passes'][s]} passes, below the floor {floor[s]} of level {a.level}")
            if a.records:
                write(a.records, f"benchmarks_{a.level}_{s}", "passes", doc["passes"][s], "min", floor.get(s, 0),
                      doc["judged"][s], f"passes of the {doc['judged'][s]} judged published cases (within the codes' "
                      f"range, widened), against the floor of cases.toml for level {a.level}", f"level {a.level}",
                      sum(st.get("wall_time_s") or 0.0 for e in run for st in e["results"] if st["solver"] == s))
    doc["hard_failures"] = hard
    tmp = os.path.join(a.out, "benchmarks.json.tmp")
    with open(tmp, "w") as f:
        json.dump(doc, f, indent=1)
        f.write("\n")
    os.replace(tmp, os.path.join(a.out, "benchmarks.json"))
    text = table(doc)
    with open(os.path.join(a.out, "benchmarks.md"), "w") as f:
        f.write(text)
    print("\n" + text)
    for h in hard:
        print(f"benchmarks: FAIL: {h}")
    print(f"benchmarks: {os.path.join(a.out, 'benchmarks.json')} ({doc['wall_time_s']:.0f} s)")
    return 1 if hard else 0


if __name__ == "__main__":
    sys.exit(main())
