"""Section: the published benchmark suite (verification/benchmarks/benchmarks.py).

Reads RESULTS_DIR/benchmark_suite/benchmarks.json (schema slope-benchmarks/1): per case the
published codes' factors of safety (from `slope-exact published`, as the runner read them), the
LEM, SPH and FEM factors of safety and each solver's verdict against the published range. The
figure draws, per case, the published range and each solver's FOS; the table has one row per
case and the summary line the passes per solver. A comparison with other codes, not an exact
verification (docs/benchmarks.md)."""
import os

import matplotlib.pyplot as plt

import results as R
from .core import NotAvailable, esc, ref

SCHEMA = "slope-benchmarks/1"
STEP = "benchmark_suite"
SOLVERS = (("lem", "LEM (Bishop)", "D", "tab:purple"), ("sph", "SPH", "o", "tab:blue"),
           ("fem", "FEM", "s", "tab:red"))


def load(ctx):
    """The suite's results with the most judged results: this campaign's, or an earlier long run's
    (make_report.py --reuse DIR: DIR/benchmark_suite/benchmarks.json); ties go to this campaign.
    Returns (json, where it came from)."""
    best, where = None, None
    for label, d in [("this campaign", ctx.results)] + [(os.path.basename(os.path.normpath(r)), r) for r in ctx.reuse]:
        j = R.load_json(os.path.join(d, STEP, "benchmarks.json"))
        if not j or j.get("schema") != SCHEMA:
            continue
        n = sum((j.get("judged") or {}).values())
        if best is None or n > sum((best.get("judged") or {}).values()):
            best, where = j, label
    if best is None:
        raise NotAvailable(f"RESULTS_DIR/{STEP}/benchmarks.json missing or of another schema (run_comparison.sh "
                           "runs verification/benchmarks/benchmarks.py)")
    return best, where


def shown(st):
    """The FOS cell of one solver's result."""
    if st is None:
        return "-"
    if "error" in st:
        return "crash"
    if st.get("not_run"):
        return "not run"
    if not st.get("bracketed"):
        return f"not bracketed (beyond {st['beyond']:g})"
    if st.get("uncertainty_from") == "GCI band":
        return f"{st['fos']:.3f} +- {st['uncertainty']:.3f}"
    return f"{st['fos']:.3f}"


def verdict_cell(st):
    if st is None:
        return "-"
    v = st.get("verdict", "-")
    return (v, "pass" if v == "PASS" else "fail" if v in ("FAIL", "ERROR") else "")


def fig_cases(run):
    if not run:
        raise NotAvailable("no benchmark case ran")
    fig, ax = plt.subplots(figsize=(max(8.0, 0.55 * len(run) + 2.0), 5.0))
    top, labelled = 0.0, set()

    def label(what):  # each legend entry once
        if what in labelled:
            return None
        labelled.add(what)
        return what
    for i, e in enumerate(run):
        lo, hi = e["range"]
        ref(ax.fill_between([i - 0.35, i + 0.35], [lo, lo], [hi, hi], color="0.8",
                            label="published range (min-max of the codes)" if i == 0 else None))
        ref(ax.plot([i - 0.35, i + 0.35], [lo, lo], color="0.4", lw=1)[0])
        ref(ax.plot([i - 0.35, i + 0.35], [hi, hi], color="0.4", lw=1)[0])
        top = max(top, hi)
        by = {st["solver"]: st for st in e["results"]}
        for k, (s, name, mk, col) in enumerate(SOLVERS):
            st = by.get(s)
            if not st or "error" in st or st.get("not_run"):
                continue
            x = i - 0.2 + 0.2 * k
            if st.get("bracketed"):
                y = st["fos"]
                ax.plot([x], [y], mk, color=col, label=label(name))
                if st.get("uncertainty_from") == "GCI band":
                    ax.errorbar([x], [y], yerr=[st["uncertainty"]], color=col, fmt="none", capsize=2)
            else:  # beyond the search range: an open marker at its end, pointing out of it
                y = st["beyond"]
                ax.plot([x], [y], "^" if y > hi else "v", color=col, mfc="none", ms=8,
                        label=label(f"{name}: not bracketed (FOS beyond the search's end)"))
            top = max(top, y)
    ax.set_xticks(range(len(run)))
    ax.set_xticklabels([e["case"] for e in run], rotation=60, ha="right", fontsize=8)
    ax.set_ylabel("factor of safety")
    ax.set_ylim(0, 1.1 * top)
    ax.grid(alpha=0.3, axis="y")
    ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    cap = ("Factor of safety of each benchmark case: grey, the range of the published codes' values; markers, the "
           "LEM (Bishop), SPH and FEM of this project at the level's resolution (with the GCI uncertainty as an error "
           "bar where a three-spacing study exists); an open triangle marks a search that did not bracket the FOS "
           "within the scene's SRF range, drawn at the range's end.")
    return fig, cap


def fig_curve(points, name):
    """FOS against the curve's parameter (Griffiths & Lane Example 4: cu2/cu1), each solver a line,
    the published values as crosses."""
    if not points:
        raise NotAvailable(f"no case of the curve {name} ran")
    points = sorted(points, key=lambda e: e["curve"]["x"])
    fig, ax = plt.subplots(figsize=(7.5, 4.8))
    for s, label, mk, col in SOLVERS:
        xs, ys = [], []
        for e in points:
            st = {r["solver"]: r for r in e["results"]}.get(s)
            if st and st.get("bracketed") and "error" not in st and not st.get("not_run"):
                xs.append(e["curve"]["x"])
                ys.append(st["fos"])
        if xs:
            ax.plot(xs, ys, "-" + mk, color=col, label=label, ms=5)
    pubs = {}
    for e in points:
        for code, v in e.get("published") or []:
            pubs.setdefault(code, []).append((e["curve"]["x"], v))
    for k, (code, xy) in enumerate(sorted(pubs.items())):
        ref(ax.plot([x for x, _ in xy], [v for _, v in xy], "x" if k == 0 else "+", color="k", ms=9, mew=1.8,
                    ls="none", label=f"published: {code}")[0])
    ax.set_xlabel("foundation strength ratio cu2 / cu1")
    ax.set_ylabel("factor of safety")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    cap = ("Griffiths & Lane's Example 4: the factor of safety of the undrained 2:1 slope against the strength of "
           "its foundation, cu2/cu1, by slope-lem (Bishop), slope-sph and slope-fem at the suite's resolution, "
           "with the values the paper publishes (its FE at 1, 1.5 and 4, as code_aster's ssnp507 takes them; Taylor's "
           "chart at 1). Below about 1.5 the critical mechanism runs deep through the foundation and the FOS grows "
           "with cu2; above it a toe mechanism in the slope governs and the FOS stays at about 2.03.")
    return fig, cap


def build(ctx, sec):
    sec.intro("A comparison with published codes, not an exact verification: each case's factor of safety from "
              "slope-lem (Bishop), slope-sph fos and slope-fem fos against the range of the factors of safety that "
              "other codes published for it (Pruska 2003, as the RS2 verification manual reproduces it: RS2, Z-Soil, "
              "PLAXIS, GEO FEM, Slide2; code_aster's ssnp006: Plaxis and Bishop; Griffiths & Lane's Example 4, a slope on a "
              "foundation of another strength, over cu2/cu1 from 0.6 to 4). The published values are read "
              "from <code>slope-exact published</code> (reference_solutions/published_values.h); the exact and "
              "bounded cases are those of the section Exact factors of safety (docs/benchmarks.md).")
    try:
        j, where = load(ctx)
    except NotAvailable as e:
        def unavailable(err=e):
            raise err
        sec.figure("benchmark_suite", "Benchmark cases against the published codes", unavailable)
        return
    run = [e for e in j["cases"] if e.get("run", True)]
    rows = []
    for e in run:
        by = {st["solver"]: st for st in e["results"]}
        rows.append([e["case"], "; ".join(f"{n} {v:g}" for n, v in e["published"]) or "none (a point of the curve)",
                     f"{e['range'][0]:g}-{e['range'][1]:g}" if e["range"][0] is not None else "-"] +
                    [shown(by.get(s)) for s, _, _, _ in SOLVERS] + [verdict_cell(by.get(s)) for s, _, _, _ in SOLVERS])
    for e in j["cases"]:
        if not e.get("run", True):
            rows.append([e["case"], e.get("known", "-"), "-", "-", "-", "-", "by reference", "-", "-"])
    sec.table(["case", "published FOS", "min-max", "LEM", "SPH", "FEM", "LEM verdict", "SPH verdict", "FEM verdict"],
              rows)
    p, n = j["passes"], j["judged"]
    ctx.quote("benchmark_suite", {"level": j.get("level"), "passes": p, "judged": n})
    sp = j.get("spacings", {})
    sec.para(f"Passes: LEM {p['lem']} of {n['lem']}, SPH {p['sph']} of {n['sph']}, FEM {p['fem']} of {n['fem']} "
             f"(level {esc(j.get('level'))}, SPH dx {esc(', '.join(f'{v:g}' for v in sp.get('sph', [])))} m, FEM h "
             f"{esc(', '.join(f'{v:g}' for v in sp.get('fem', [])))} m, times a case's spacing_scale; "
             f"{j['wall_time_s']:.0f} s of wall time, commit {esc(j.get('commit'))}, {esc(j.get('date'))}; from "
             f"{esc(where)}). A verdict "
             "passes when the FOS lies within the published min-max widened by half a unit of the values' last digit "
             "and by the solver's own uncertainty (the half-width of its final SRF bracket; at level full the GCI "
             "band). A failed verdict is reported here, not a test failure (verification/benchmarks/benchmarks.py). "
             "Cases listed by reference are run and judged by the exact-FOS suite.")
    judged = [e for e in run if e["range"][0] is not None]
    sec.figure("benchmark_suite", "Benchmark cases against the published codes", lambda: fig_cases(judged))
    curves = sorted({e["curve"]["name"] for e in run if e.get("curve")})
    for name in curves:
        pts = [e for e in run if e.get("curve", {}).get("name") == name]
        sec.figure(f"benchmark_curve_{name}", "Griffiths & Lane Example 4: FOS against cu2/cu1",
                   lambda pts=pts, name=name: fig_curve(pts, name))
