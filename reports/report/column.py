"""Section: the gravity column (paper section 3.2, Figs. 3-4), SPH and FEM against the exact
solution that `slope-exact column` writes (RESULTS_DIR/exact/gravity_column.json)."""
import os

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.colors import TwoSlopeNorm

import results as R
from .common import column_runs, exact_column, fem_column_runs, fem_element, last_snapshot
from .core import NotAvailable, esc, ref


def column_scene(ctx):
    """The column's scene (as the runs read it: the first run's scene file and --set overrides)."""
    for dx, d, s in column_runs(ctx, "treated") + column_runs(ctx, "untreated"):
        if s.get("scene_file"):
            path = s["scene_file"]
            shown = os.path.relpath(path, R.REPO) if path.startswith(R.REPO + os.sep) else path
            return R.scene(path, R.meta_sets(d)), shown
    path = R.scene_file("gravity_column")
    return R.scene(path), os.path.relpath(path, R.REPO)


def intro(ctx):
    sc, path = column_scene(ctx)
    poly = np.array(sc["geometry"]["polygon"])
    width, height = np.ptp(poly[:, 0]), np.ptp(poly[:, 1])
    walls = ", ".join(f"{w.get('name', '?')} {w.get('type', '?').replace('_', '-')}" for w in sc.get("wall", []))
    mat = sc["material"]
    return (f"{width:g} m &times; {height:g} m {esc(mat.get('model', ''))} block "
            f"(&rho; = {mat['density']:g} kg/m&sup3;, E = {mat['youngs_modulus'] / 1e6:g} MPa, "
            f"&nu; = {mat['poisson_ratio']:g}) under its own weight, walls: {esc(walls)}; plane "
            f"{esc(sc['loading'].get('plane', 'strain'))} (paper section 3.2; scene <code>{esc(path)}</code>). "
            "Exact solution: <code>slope-exact column</code> (reference_solutions/).")


def heights(f):
    """Reference (initial) heights of the particles, where the exact solution is defined."""
    return f["y0"] if "y0" in f else f["y"]


def row_deviation(y, syy, ex):
    """Row means of (sigma_yy - exact) / (gamma (top - base)) at the distinct heights y."""
    rows = np.unique(np.round(y, 6))
    mean = np.array([np.mean(syy[np.abs(y - r) < 1e-6]) for r in rows])
    return rows, (mean - ex.sigma_yy(rows)) / ex.base_stress


def fig_column_profile(ctx):
    treated = [t for t in column_runs(ctx, "treated") if os.path.isfile(os.path.join(t[1], "fields.h5"))]
    untreated = [t for t in column_runs(ctx, "untreated") if os.path.isfile(os.path.join(t[1], "fields.h5"))]
    fem = [t for t in fem_column_runs(ctx) if os.path.isfile(os.path.join(t[1], "solution.vtu"))]
    if not treated and not fem:
        raise NotAvailable("no column run (steps column_sph_treated_dx*, column_fem_h*)")
    ex = exact_column(ctx)
    fig, axes = plt.subplots(1, 3, figsize=(15, 5.2))
    ref(axes[0].plot(ex.syy / 1e3, ex.y, "k-", lw=1.5, label="exact  $-\\gamma\\,(y_{top} - y)$"))
    ref(axes[1].plot(ex.sxx / 1e3, ex.y, "k-", lw=1.5,
                     label=f"exact  $K_0 \\sigma_{{yy}}$, $K_0$ = {ex.k0:.3f}"))
    ref(axes[2].axvline(0, color="k", lw=1))
    cap = []
    for kind, runs, mk, dmk, col, alpha in (("treated", treated, ".", "o-", "tab:blue", 0.5),
                                            ("untreated", untreated, "x", "s-", "tab:red", 0.4)):
        if not runs:
            continue
        dx, d, s = runs[-1]
        t, f = last_snapshot(d)
        lab = f"SPH {kind}, dx = {dx:g} m"
        ms = 2 if mk == "." else 2.5
        axes[0].plot(f["sigma_yy"] / 1e3, f["y"], mk, ms=ms, color=col, alpha=alpha, label=lab)
        axes[1].plot(f["sigma_xx"] / 1e3, f["y"], mk, ms=ms, color=col, alpha=alpha, label=lab)
        rows, dev = row_deviation(heights(f), f["sigma_yy"], ex)
        axes[2].plot(100 * dev, rows, dmk, ms=3, color=col, label=lab)
        v = s["verification"]
        if kind == "treated":
            cap.append(f"SPH treated (dx = {dx:g} m, {s['particles']['real']} particles): relative L2 error "
                       f"of &sigma;<sub>yy</sub> {v['sigma_yy_rel_l2']:.4f}, of &sigma;<sub>xx</sub> "
                       f"{v['sigma_xx_rel_l2']:.4f}, largest deviation in the bottom rows "
                       f"{v['bottom_rows_max_rel_dev']:.4f}")
        else:
            cap.append(f"SPH untreated (dx = {dx:g} m): {v['sigma_yy_rel_l2']:.4f}, {v['sigma_xx_rel_l2']:.4f}, "
                       f"bottom rows {v['bottom_rows_max_rel_dev']:.4f}")
    if fem:
        h, d, s = fem[-1]
        c, cells = R.fem_cells(os.path.join(d, "solution.vtu"))
        axes[0].plot(cells["sigma_yy"] / 1e3, c[:, 1], "^", ms=3, mfc="none", color="tab:green",
                     label=f"FEM {fem_element(s)}, h = {h:g} m (cell means)")
        axes[1].plot(cells["sigma_xx"] / 1e3, c[:, 1], "^", ms=3, mfc="none", color="tab:green",
                     label=f"FEM {fem_element(s)}, h = {h:g} m (cell means)")
        rows, dev = row_deviation(c[:, 1], cells["sigma_yy"], ex)
        axes[2].plot(100 * dev, rows, "^-", ms=3, color="tab:green", label=f"FEM, h = {h:g} m")
        v = s["verification"]
        cap.append(f"FEM (h = {h:g} m, {s['mesh']['cells']} cells): {v['sigma_yy_rel_l2']:.2e}, "
                   f"{v['sigma_xx_rel_l2']:.2e} (Gauss points; the exact field is in the element space)")
    axes[0].set_xlabel("$\\sigma_{yy}$ (kPa)")
    axes[1].set_xlabel("$\\sigma_{xx}$ (kPa)")
    axes[2].set_xlabel("row mean of ($\\sigma_{yy}$ $-$ exact) / ($\\gamma H$) (%)")
    for ax, ttl in zip(axes, ("vertical stress", "horizontal stress", "relative deviation by row")):
        ax.set_ylabel("height above the base y (m)")
        ax.set_title(ttl)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, loc="best")
    fig.suptitle(f"Gravity column (paper section 3.2), plane {ex.plane}, after the damped geostatic stage")
    return fig, ("; ".join(cap) + ". Exact: " + esc(ex.formula) + f" (&gamma; = {ex.unit_weight:g} N/m&sup3;, "
                 f"K<sub>0</sub> = {ex.k0:.4f}). Right: the error of each particle row (SPH, rows of initial "
                 "height) or cell row (FEM), as a fraction of the base stress &gamma;H.")


def fig_column_base(ctx):
    treated = {t[0]: t for t in column_runs(ctx, "treated")}
    untreated = {t[0]: t for t in column_runs(ctx, "untreated")}
    common = sorted(set(treated) & set(untreated))
    if not common:
        raise NotAvailable("needs the column with and without boundary treatment at one dx "
                           "(steps column_sph_treated_dxD and column_sph_untreated_dxD)")
    dx = common[0]
    ex = exact_column(ctx)
    data = []
    for label, run in (("with boundary treatment", treated[dx]), ("without boundary treatment", untreated[dx])):
        t, f = last_snapshot(run[1], with_dummy=True)
        data.append((label, run[2], f))
    fig, axes = plt.subplots(2, 2, figsize=(15, 7.5), gridspec_kw={"height_ratios": [1.3, 1]})
    smin = min(np.min(f["sigma_yy"]) for _, _, f in data) / 1e3
    for k, (label, s, f) in enumerate(data):
        ax = axes[0, k]
        sc = ax.scatter(f["x"], f["y"], c=f["sigma_yy"] / 1e3, s=4, cmap="viridis", vmin=smin, vmax=0)
        ax.set_title(f"$\\sigma_{{yy}}$, {label} (dx = {dx:g} m)")
        fig.colorbar(sc, ax=ax, label="$\\sigma_{yy}$ (kPa)")
        ax.set_aspect("equal")
        ax.set_xlabel("x (m)")
        ax.set_ylabel("y (m)")
    band = max(0.5, 6 * dx)
    devs = []
    for _, _, f in data:
        m = f["y"] - ex.base < band
        devs.append(f["sigma_yy"][m] / ex.sigma_yy(heights(f)[m]) - 1)
    lim = max(0.02, float(np.percentile(np.abs(np.concatenate(devs)), 99)))
    for k, ((label, s, f), dev) in enumerate(zip(data, devs)):
        ax = axes[1, k]
        m = f["y"] - ex.base < band
        sc = ax.scatter(f["x"][m], f["y"][m], c=100 * dev, s=10, cmap="RdBu_r",
                        norm=TwoSlopeNorm(0, -100 * lim, 100 * lim))
        dm = f["dummy"]
        ref(ax.scatter(dm["x"], dm["y"], s=3, c="0.6", marker="s", label="dummy particles"))
        ax.set_title(f"deviation from the exact $\\sigma_{{yy}}$ near the base, {label}")
        fig.colorbar(sc, ax=ax, label="$\\sigma_{yy}$ / exact $-$ 1 (%)")
        ax.set_xlabel("x (m)")
        ax.set_ylabel("y (m)")
        ax.legend(loc="upper right", fontsize=8)
    vt, vu = data[0][1]["verification"], data[1][1]["verification"]
    ratio = ctx.quote("column_bottom_rows_ratio",
                      vu["bottom_rows_max_rel_dev"] / max(vt["bottom_rows_max_rel_dev"], 1e-300))
    cap = (f"Analogue of the paper's Fig. 4. Largest row deviation near the base: "
           f"{vt['bottom_rows_max_rel_dev']:.4f} with the treatment, {vu['bottom_rows_max_rel_dev']:.4f} "
           f"without ({ratio:.1f} times larger); relative L2 error of &sigma;<sub>yy</sub> "
           f"{vt['sigma_yy_rel_l2']:.4f} and {vu['sigma_yy_rel_l2']:.4f}. Colour scale of the lower row: "
           f"&plusmn;{100 * lim:.1f} % (99th percentile of |deviation|), bottom {band:g} m.")
    return fig, cap


def table_rows(ctx):
    rows = []
    for kind in ("treated", "untreated"):
        for dx, d, s in column_runs(ctx, kind):
            v = s["verification"]
            rows.append((f"SPH {kind}", f"dx = {dx:g} m", s["particles"]["real"], f"{v['sigma_yy_rel_l2']:.4g}",
                         f"{v['sigma_xx_rel_l2']:.4g}", f"{v['bottom_rows_max_rel_dev']:.4g}",
                         f"{s['wall_time_s']:.2f}"))
    for h, d, s in fem_column_runs(ctx):
        v = s["verification"]
        rows.append((f"FEM {fem_element(s)}", f"h = {h:g} m", f"{s['mesh']['cells']} cells", f"{v['sigma_yy_rel_l2']:.3g}",
                     f"{v['sigma_xx_rel_l2']:.3g}", "-", f"{s['run']['wall_time_s']:.2f}"))
    return rows


def build(ctx, sec):
    sec.intro(intro(ctx))
    sec.figure("column_profile", "Stress against height: SPH and FEM against the exact solution",
               lambda: fig_column_profile(ctx))
    sec.figure("column_base", "Stress near the base with and without boundary treatment (Fig. 4)",
               lambda: fig_column_base(ctx))
    rows = table_rows(ctx)
    if rows:
        sec.table(["method", "resolution", "particles / cells", "sigma_yy rel. L2", "sigma_xx rel. L2",
                   "bottom rows max rel. dev.", "wall (s)"], rows)
