"""Section: accuracy against cost: the column's stress error against the exact solution, and the
error of the factor of safety against a known answer (the exact-FOS cases), against wall time."""
import matplotlib.pyplot as plt

import results as R
from . import exact_fos as X
from .common import column_runs, fem_column_runs, fem_element
from .core import NotAvailable, esc, ref


def threads_text(runs):
    """'N threads' of the SPH steps (their --threads), or '' when not recorded."""
    ts = sorted({R.meta_option(d, "--threads") for _, d, _ in runs} - {None})
    return f", SPH {'/'.join(ts)} thread{'s' if ts != ['1'] else ''}" if ts else ""


def fig_accuracy_cost(ctx):
    col_s = column_runs(ctx, "uncorrected")  # sph.kernel_correction = "none"
    col_c = column_runs(ctx, "treated")      # the default, "bonet_lok"
    col_f = fem_column_runs(ctx)
    try:
        # the cases with an exact interval (a published value or a one-sided bound is no known answer)
        exact = [(k, c) for k, c in X.load(ctx)[0].items()
                 if c.get("kind", "exact") == "exact" and any(st["runs"] for st in c["studies"])]
    except NotAvailable:
        exact = []
    cap = ["Accuracy against cost."]
    if not (col_s or col_c or col_f or exact):
        raise NotAvailable("no column runs and no exact-FOS searches")
    ncols = (1 if (col_s or col_c or col_f) else 0) + (1 if exact else 0)
    fig, axes = plt.subplots(1, ncols, figsize=(7.5 * ncols, 5.2), squeeze=False)
    axs = list(axes[0])
    if col_s or col_c or col_f:
        ax = axs.pop(0)
        if col_s:
            w = [s["wall_time_s"] for _, _, s in col_s]
            e = [s["verification"]["sigma_yy_rel_l2"] for _, _, s in col_s]
            ax.plot(w, e, "o-", color="tab:blue", label="SPH, uncorrected (treated walls)")
            for (dx, _, s), wi, ei in zip(col_s, w, e):  # above-left; the corrected scheme's below-right
                ax.annotate(f"dx = {dx:g}", (wi, ei), textcoords="offset points", xytext=(-6, 6), ha="right",
                            fontsize=8, color="tab:blue")
            cap.append(f"Column, SPH: relative L2 error of &sigma;<sub>yy</sub> from {e[0]:.4f} "
                       f"(dx = {col_s[0][0]:g} m) to {e[-1]:.4f} (dx = {col_s[-1][0]:g} m), dominated by the "
                       "kernel-gradient deficit (docs/sph_method.md).")
        if col_c:
            w = [s["wall_time_s"] for _, _, s in col_c]
            e = [s["verification"]["sigma_yy_rel_l2"] for _, _, s in col_c]
            ax.plot(w, e, "s--", color="tab:purple", label="SPH, Bonet-Lok corrected (default)")
            for (dx, _, s), wi, ei in zip(col_c, w, e):
                ax.annotate(f"dx = {dx:g}", (wi, ei), textcoords="offset points", xytext=(6, -12), fontsize=8,
                            color="tab:purple")
            cap.append(f"Corrected SPH (kernel_correction = bonet_lok): from {e[0]:.4f} to {e[-1]:.4f}, "
                       "without the uncorrected scheme's floor.")
        if col_f:
            w = [s["run"]["wall_time_s"] for _, _, s in col_f]
            e = [max(s["verification"]["sigma_yy_rel_l2"], 1e-16) for _, _, s in col_f]
            ax.plot(w, e, "^-", color="tab:green", label=f"FEM {fem_element(col_f[-1][2])}")
            for (h, _, s), wi, ei in zip(col_f, w, e):
                ax.annotate(f"h = {h:g}", (wi, ei), textcoords="offset points", xytext=(5, -12), fontsize=8)
            cap.append(f"FEM: at most {max(e):.1e} at every h (the linear stress field lies in the element "
                       "space), so its points show only the cost.")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("wall time (s), one run" + threads_text(col_s + col_c))
        ax.set_ylabel("relative L2 error of $\\sigma_{yy}$ (-)")
        ax.set_title("gravity column against the exact solution")
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=8, loc="center right")
        ax.margins(x=0.25, y=0.15)
    if exact:
        ax = axs.pop(0)
        for k, (key, c) in enumerate(exact):
            lo, hi = c["exact"]
            mid = 0.5 * (lo + hi)
            for st in c["studies"]:
                pts = sorted(st["runs"], key=lambda r: -r["spacing"])
                if not pts:
                    continue
                mk, col = X.STYLE.get(st["config"], ("x-", "k"))
                # an adaptive study's cycle: the search up to it (its wall_time_s is the cycle's alone)
                w = [r.get("search_wall_time_s", r["wall_time_s"]) for r in pts]
                e = [max(abs(r["fos"] - mid) / mid, 1e-5) for r in pts]
                ax.plot(w, e, mk, color=col, label=f"{X.CONFIG_NAMES.get(st['config'], st['config'])}, "
                                                   f"{X.NAMES.get(key, key)}")
                # Labels: SPH above-left of its points, FEM below-right, so that two solvers of
                # similar cost and error do not write over each other.
                sph = st["solver"] == "sph"
                for r, wi, ei in zip(pts, w, e):
                    ax.annotate(f"{r['cells']} cells" if "cells" in r else f"{'dx' if sph else 'h'} {r['spacing']:g}",
                                (wi, ei), textcoords="offset points",
                                xytext=(-6, 6) if sph else (6, -10), ha="right" if sph else "left", fontsize=7,
                                color=col)
                cap.append(f"{esc(X.NAMES.get(key, key))}, {esc(X.CONFIG_NAMES.get(st['config'], st['config']))}: "
                           f"error {100 * e[0]:.1f} % ({'dx' if sph else 'h'} = {pts[0]['spacing']:.3g} m) to "
                           f"{100 * e[-1]:.1f} % ({'dx' if sph else 'h'} = {pts[-1]['spacing']:.3g} m).")
            ref(ax.axhline((hi - lo) / (2 * mid), color="k", ls=":", lw=1,
                           label="half-width of the exact interval" if k == 0 else None))
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("wall time (s), whole FOS search")
        ax.set_ylabel("|FOS - exact| / exact (-)")
        ax.set_title("factor of safety against a known answer")
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=8, loc="lower left")
        ax.margins(x=0.3, y=0.2)
        cap.append("FOS panel: error against the midpoint of the exact interval (section Exact factors of safety), "
                   "against the wall time of the whole search.")
    cap.append("Wall times come from the machine that ran the steps, which may be shared: compare them as "
               "ratios.")
    return fig, " ".join(cap)


def build(ctx, sec):
    sec.figure("accuracy_cost", "Error against wall time", lambda: fig_accuracy_cost(ctx))
