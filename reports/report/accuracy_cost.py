"""Section: accuracy against cost (column error and G&L FOS deviation against wall time)."""
import matplotlib.pyplot as plt

import results as R
from . import published as P
from .common import column_runs, fem_column_runs, fos_inputs, published
from .core import NotAvailable, esc


def threads_text(runs):
    """'N threads' of the SPH steps (their --threads), or '' when not recorded."""
    ts = sorted({R.meta_option(d, "--threads") for _, d, _ in runs} - {None})
    return f", SPH {'/'.join(ts)} thread{'s' if ts != ['1'] else ''}" if ts else ""


def fig_accuracy_cost(ctx):
    col_s = column_runs(ctx, "uncorrected")  # sph.kernel_correction = "none"
    col_c = column_runs(ctx, "treated")      # the default, "bonet_lok"
    col_f = fem_column_runs(ctx)
    gl_f, gl_c, _ = fos_inputs(ctx, "gl")
    gl_s = fos_inputs(ctx, "gluncorrected")[1]
    pub = published(ctx)
    chart = pub.get(P.GL_CHART)
    cap = ["Accuracy against cost."]
    if (gl_f or gl_s or gl_c) and chart is None:
        cap.append(f"G&L panel not available: no published chart value ({esc(pub.missing or P.GL_CHART)}).")
        gl_f, gl_s, gl_c = [], [], []
    if not (col_s or col_c or col_f or gl_f or gl_s or gl_c):
        raise NotAvailable("no column or G&L runs" + (f"; {pub.missing}" if pub.missing else ""))
    ncols = (1 if (col_s or col_c or col_f) else 0) + (1 if (gl_f or gl_s or gl_c) else 0)
    fig, axes = plt.subplots(1, ncols, figsize=(7.5 * ncols, 5.2), squeeze=False)
    axs = list(axes[0])
    if col_s or col_c or col_f:
        ax = axs.pop(0)
        if col_s:
            w = [s["wall_time_s"] for _, _, s in col_s]
            e = [s["verification"]["sigma_yy_rel_l2"] for _, _, s in col_s]
            ax.plot(w, e, "o-", color="tab:blue", label="SPH, uncorrected (treated walls)")
            for (dx, _, s), wi, ei in zip(col_s, w, e):
                ax.annotate(f"dx = {dx:g}", (wi, ei), textcoords="offset points", xytext=(5, 5), fontsize=8)
            cap.append(f"Column, SPH: relative L2 error of &sigma;<sub>yy</sub> from {e[0]:.4f} "
                       f"(dx = {col_s[0][0]:g} m) to {e[-1]:.4f} (dx = {col_s[-1][0]:g} m), dominated by the "
                       "kernel-gradient deficit (docs/sph_method.md).")
        if col_c:
            w = [s["wall_time_s"] for _, _, s in col_c]
            e = [s["verification"]["sigma_yy_rel_l2"] for _, _, s in col_c]
            ax.plot(w, e, "s--", color="tab:purple", label="SPH, Bonet-Lok corrected (default)")
            for (dx, _, s), wi, ei in zip(col_c, w, e):
                ax.annotate(f"dx = {dx:g}", (wi, ei), textcoords="offset points", xytext=(5, -12), fontsize=8)
            cap.append(f"Corrected SPH (kernel_correction = bonet_lok): from {e[0]:.4f} to {e[-1]:.4f}, "
                       "without the uncorrected scheme's floor.")
        if col_f:
            w = [s["run"]["wall_time_s"] for _, _, s in col_f]
            e = [max(s["verification"]["sigma_yy_rel_l2"], 1e-16) for _, _, s in col_f]
            ax.plot(w, e, "^-", color="tab:green", label="FEM Q8")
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
    if gl_f or gl_s or gl_c:
        ax = axs.pop(0)
        for runs, lab, mk, col in ((gl_f, "FEM Q8", "^-", "tab:green"), (gl_s, "SPH, uncorrected", "o-", "tab:blue"),
                                   (gl_c, "SPH, Bonet-Lok corrected (default)", "s--", "tab:purple")):
            pts = [r for r in runs if r.fos is not None]
            if not pts:
                continue
            w = [r.wall_time_s for r in pts]
            e = [max(abs(r.fos / chart.value - 1), 1e-5) for r in pts]
            ax.plot(w, e, mk, color=col, label=lab)
            for r, wi, ei in zip(pts, w, e):
                ax.annotate(f"{r.size_label} = {r.size:g}: FOS {r.fos:.3f}", (wi, ei), textcoords="offset points",
                            xytext=(5, 5), fontsize=8)
            if len(pts) > 1:
                cap.append(f"G&L, {lab}: the FOS goes from {pts[0].fos:.3f} ({pts[0].resolution_text}) to "
                           f"{pts[-1].fos:.3f} ({pts[-1].resolution_text}) with refinement.")
        if not (gl_s or gl_c):
            ax.text(0.98, 0.98, "SPH: not available (slope-sph fos not run)", transform=ax.transAxes,
                    va="top", ha="right", fontsize=9, color="tab:blue")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("wall time (s), whole FOS search")
        ax.set_ylabel(f"deviation from the chart, |FOS / {chart.text} $-$ 1| (-)")
        ax.set_title("Griffiths & Lane Example 1 factor of safety")
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=8, loc="lower left")
        ax.margins(x=0.25, y=0.15)
        cap.append(f"G&L: deviation of the FOS from the {chart.method} value {chart.text} ({esc(chart.source)}).")
    cap.append("Wall times come from the machine that ran the steps, which may be shared: compare them as "
               "ratios.")
    return fig, " ".join(cap)


def build(ctx, sec):
    sec.figure("accuracy_cost", "Error against wall time", lambda: fig_accuracy_cost(ctx))
