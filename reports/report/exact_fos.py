"""Section: exact factors of safety (verification/exact_fos/exact_fos.py).

Reads RESULTS_DIR/exact_fos_<config>/exact_fos.json (schema slope-exact-fos/1; one step per
solver configuration, merged here by case): for each case with a known FOS interval (from
limit-analysis bounds, `slope-exact published`), the LEM against it, and each configuration's
FOS at each spacing with its error, the observed order and whether the GCI band contains the
exact interval. The figure draws the error against the spacing, log-log."""
import glob
import math
import os

import matplotlib.pyplot as plt

import results as R
from .core import NotAvailable, esc, ref

SCHEMA = "slope-exact-fos/1"
NAMES = {"tresca_vertical_cut": "Tresca vertical cut",
         "associated_vertical_cut_phi30": "Vertical cut, associated phi = 30 deg",
         "taylor_undrained_slope_60": "Undrained 60 deg slope on a firm base",
         "griffiths_lane_ex4_undrained": "Griffiths & Lane Ex. 4 (cu2/cu1 = 1)"}
CONFIG_NAMES = {"sph": "SPH", "fem_q8": "FEM Q8 (full integration)", "fem_q8_reduced": "FEM Q8 (reduced)",
                "fem_q9p1": "FEM Q9/P1", "fem_adaptive": "FEM adaptive (scene default)"}
STYLE = {"sph": ("o-", "tab:blue"), "fem_q8": ("^-", "tab:green"), "fem_q8_reduced": ("v--", "tab:olive"),
         "fem_q9p1": ("s-", "tab:red"), "fem_adaptive": ("D-", "tab:brown")}


def load(ctx):
    """{case: entry with every configuration's study}, and the level."""
    cases, level = {}, None
    for path in sorted(glob.glob(os.path.join(ctx.results, "exact_fos_*", "exact_fos.json"))):
        j = R.load_json(path)
        if not j or j.get("schema") != SCHEMA:
            continue
        level = j.get("level")
        for e in j["cases"]:
            c = cases.setdefault(e["case"], dict(e, studies=[]))
            c["studies"].extend(e["studies"])
    if not cases:
        raise NotAvailable("no RESULTS_DIR/exact_fos_*/exact_fos.json (run_comparison.sh runs "
                           "verification/exact_fos/exact_fos.py)")
    return cases, level


def pct(e):
    return f"{100 * e:+.2f}"


def known(c):
    """The known FOS of a case as the table and the figure name it."""
    lo, hi = c["exact"]
    if c.get("kind") == "upper_bound":
        return f"at most {hi:.4f} (kinematic bound)"
    return f"published {lo:.3f} (not exact)" if c.get("kind") == "published" else f"[{lo:.5f}, {hi:.5f}]"


def fig_errors(cases):
    drawn = [(k, c) for k, c in cases.items() if any(st["runs"] for st in c["studies"])]
    if not drawn:
        raise NotAvailable("no exact-FOS search finished")
    ncols = min(2, len(drawn))
    nrows = (len(drawn) + ncols - 1) // ncols
    fig, axes = plt.subplots(nrows, ncols, figsize=(7.0 * ncols, 4.8 * nrows), squeeze=False)
    for ax in axes.flat[len(drawn):]:
        ax.set_visible(False)
    for ax, (key, c) in zip(axes.flat, drawn):
        lo, hi = c["exact"]
        mid = hi if lo is None else 0.5 * (lo + hi)
        for st in c["studies"]:
            if not st["runs"]:
                continue
            mk, col = STYLE.get(st["config"], ("x-", "k"))
            h = [r["spacing"] for r in st["runs"]]
            e = [max(abs(r["fos"] - mid) / mid, 1e-5) for r in st["runs"]]
            order = (st.get("gci") or {}).get("observed_order")
            label = CONFIG_NAMES.get(st["config"], st["config"]) + (
                f" (GCI order {order:.2f})" if order is not None and math.isfinite(order) else "")
            ax.plot(h, e, mk, color=col, label=label)
        if c.get("kind") not in ("published", "upper_bound"):  # no interval to draw
            ref(ax.axhline((hi - lo) / (2 * mid), color="k", ls=":", lw=1,
                           label="half-width of the exact interval"))
        if "lem" in c:
            ref(ax.axhline(abs(c["lem"]["fos"] - mid) / mid, color="tab:purple", ls="--", lw=1,
                           label="LEM (Bishop)"))
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("spacing (m): SPH dx, FEM h (adaptive: (area / cells)^(1/2))")
        ax.set_ylabel("|FOS - known| / known")
        ax.set_title(f"{NAMES.get(key, key)}\n" + ("FOS " if c.get("kind") == "upper_bound" else
                                                  "" if c.get("kind") == "published" else "exact FOS ")
                     + known(c), fontsize=10)
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=8)
    cap = ("Relative error of the factor of safety against the midpoint of the exact interval (a published case: "
           "against its published value, which is not exact), against the spacing, log-log: a straight line of "
           "slope p is convergence of order p. Errors below the dotted line lie inside the interval. A case with a "
           "kinematic bound only: against the bound, which the exact FOS does not exceed.")
    fig.tight_layout()
    return fig, cap


def build(ctx, sec):
    sec.intro("Solution verification against factors of safety that are known: each case's FOS is confined by "
              "rigorous limit-analysis bounds (static and kinematic) to an interval, which both solvers must converge "
              "to. The Tresca vertical cut (phi = psi = 0) is associated, so its collapse load is unique, unlike the "
              "non-associated slopes of the other sections, where SPH and FEM are compared with each other and with "
              "published values that are not exact (docs/verification.md).")
    try:
        cases, level = load(ctx)
    except NotAvailable as e:
        missing = str(e)

        def unavailable():
            raise NotAvailable(missing)
        sec.figure("exact_fos", "Error against resolution", unavailable)
        return
    rows = []
    for key, c in cases.items():
        name = NAMES.get(key, key)
        if "lem" in c:
            rows.append([name, known(c), "LEM (Bishop)", "-", f"{c['lem']['fos']:.4f}",
                         pct(c["lem"]["error"]), "-", "-", "check " + f"{c['lem']['check']:.4f}"])
        for st in c["studies"]:
            g = st.get("gci") or {}
            band = g.get("band")
            contains = st.get("band_contains_exact")
            verdict = st.get("verdict", "-")
            rows.append([name, known(c), CONFIG_NAMES.get(st["config"], st["config"]),
                         ", ".join(f"{r['spacing']:.3g}" for r in st["runs"]),
                         ", ".join(f"{r['fos']:.4f}" for r in st["runs"]),
                         ", ".join(pct(r["error"]) for r in st["runs"]),
                         "-" if g.get("observed_order") is None else f"{g['observed_order']:.2f}",
                         "-" if contains is None else (f"{'yes' if contains else 'no'} "
                                                       f"[{band[0]:.4f}, {band[1]:.4f}]" if band else "no band"),
                         (verdict, "pass" if verdict == "PASS" else "fail" if verdict == "FAIL" else "")])
            ctx.quote(f"exact_fos_{key}_{st['config']}", [r["fos"] for r in st["runs"]])
    sec.table(["case", "known FOS", "method", "spacings (m)", "FOS", "error (%)", "GCI order",
               "band contains exact", "verdict"], rows)
    sec.para(f"Level {esc(str(level))}. The error is the signed distance from the exact interval (0 inside it). "
             "A study passes when the GCI band of its finest FOS contains the exact interval and the finest FOS lies "
             "within 1 % (FEM) or 2 % (SPH) of it; the quick level checks one coarse spacing against a stated "
             "regression bound, the standard level's coarse triples are shown and not judged. A published case "
             "(Griffiths & Lane's Example 4: their FE value, not exact) is compared, never judged. A case with only a "
             "kinematic bound (Chen's log spiral, Taylor's toe circle) is judged one-sided: its finest FOS at most "
             "1 % (FEM) or 2 % (SPH) above the bound, and its GCI band reaching down to it; for phi = 0 "
             "the LEM's circle is a kinematic bound, so the exact FOS lies at or below it "
             "(verification/exact_fos/exact_fos.py).")
    sec.figure("exact_fos", "Error against resolution", lambda: fig_errors(cases))
