#!/usr/bin/python3
"""The SPH / FEM / LEM comparison report, from the results of reports/run_comparison.sh.

    /usr/bin/python3 reports/make_report.py RESULTS_DIR OUT_DIR [--bench DIR] [--records DIR ...]

Writes OUT_DIR/index.html (self-contained: inline style, no scripts, no network) with the PNG
figures beside it, and OUT_DIR/figures.json: one entry per figure with its status ("ok" with the
number of data points drawn, or "not_available" with the missing input). A figure whose inputs
exist but which ends up with an empty panel is an error (exit 1): every panel must show data
beyond the reference lines. Benchmarks: the Google Benchmark JSON in --bench DIR, else in
RESULTS_DIR/bench. Records: RESULTS_DIR/records/**/*.json and every --records DIR.
Run with Debian's /usr/bin/python3 (matplotlib, h5py, numpy).
"""
import argparse
import datetime
import glob
import html
import json
import os
import re
import subprocess
import sys
import traceback

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.colors import LogNorm, TwoSlopeNorm  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import results as R  # noqa: E402

REF = "ref"  # gid of reference artists (exact lines, outlines, published values): not data


class NotAvailable(Exception):
    """An input of a figure is missing: the report says so instead of drawing it."""


class EmptyFigure(Exception):
    pass


def ref(artist):
    """Marks artists (or lists of them) as reference, not counted as data."""
    items = artist if isinstance(artist, (list, tuple)) else [artist]
    for a in items:
        a.set_gid(REF)
    return artist


def count_points(ax):
    """Finite data points drawn in one axes, reference artists excluded."""
    n = 0
    for line in ax.get_lines():
        if line.get_gid() == REF:
            continue
        xy = np.asarray(line.get_xydata(), dtype=float)
        if xy.size:
            n += int(np.isfinite(xy).all(axis=1).sum())
    for c in ax.collections:
        if c.get_gid() == REF:
            continue
        off = np.asarray(c.get_offsets(), dtype=float)
        if off.ndim == 2 and len(off) and c.get_offsets() is not None:
            n += int(np.isfinite(off).all(axis=1).sum())
        elif hasattr(c, "get_segments"):
            n += sum(len(s) for s in c.get_segments())
    for p in ax.patches:
        if p.get_gid() != REF and p.get_label() == "bar":
            n += 1
    for im in ax.images:
        n += int(np.asarray(im.get_array()).size)
    return n


def check_figure(fig, fid):
    """Every data axes (not colour bars, not switched off) must hold data."""
    total = 0
    for ax in fig.axes:
        if not ax.axison or ax.get_label() == "<colorbar>":
            continue
        n = count_points(ax)
        if n == 0:
            raise EmptyFigure(f"figure {fid}: panel '{ax.get_title() or ax.get_ylabel()}' has no data")
        total += n
    if total == 0:
        raise EmptyFigure(f"figure {fid}: no data")
    return total


class Report:
    def __init__(self, results, out, bench_dir, record_dirs):
        self.results, self.out = results, out
        self.bench_dir = bench_dir
        self.record_dirs = record_dirs
        self.figures = []   # dicts for figures.json
        self.sections = []  # html fragments
        self.numbers = {}   # figures quoted in the text, also written to numbers.json

    # -- helpers -------------------------------------------------------------------------
    def figure(self, fid, title, make):
        """make() returns (fig, caption_html) or raises NotAvailable."""
        entry = {"id": fid, "title": title}
        try:
            fig, caption = make()
        except NotAvailable as e:
            entry.update(status="not_available", reason=str(e))
            self.figures.append(entry)
            self.sections.append(
                f'<figure class="na" id="{fid}"><h3>{html.escape(title)}</h3>'
                f'<p class="na">Not available: {html.escape(str(e))}</p></figure>')
            return
        n = check_figure(fig, fid)
        path = os.path.join(self.out, fid + ".png")
        fig.savefig(path, dpi=100, bbox_inches="tight")
        plt.close(fig)
        entry.update(status="ok", points=n, file=fid + ".png")
        self.figures.append(entry)
        self.sections.append(
            f'<figure id="{fid}"><h3>{html.escape(title)}</h3>'
            f'<img src="{fid}.png" alt="{html.escape(title)}"><figcaption>{caption}</figcaption></figure>')

    def h2(self, text, intro=""):
        self.sections.append(f"<h2>{html.escape(text)}</h2>" + (f"<p>{intro}</p>" if intro else ""))

    def table(self, header, rows, cls=""):
        out = [f'<table class="{cls}"><tr>' + "".join(f"<th>{html.escape(h)}</th>" for h in header) + "</tr>"]
        for r in rows:
            cells = []
            for c in r:
                if isinstance(c, tuple):  # (text, css class)
                    cells.append(f'<td class="{c[1]}">{html.escape(str(c[0]))}</td>')
                else:
                    cells.append(f"<td>{html.escape(str(c))}</td>")
            out.append("<tr>" + "".join(cells) + "</tr>")
        out.append("</table>")
        self.sections.append("\n".join(out))

    def para(self, text_html):
        self.sections.append(f"<p>{text_html}</p>")

    # -- inputs ----------------------------------------------------------------------------
    def column_runs(self, kind):
        """[(dx, dir, summary)] of the SPH column steps of one treatment, finest last."""
        out = []
        for d in R.step_dirs(self.results, f"column_sph_{kind}_dx"):
            s = R.sph_summary(d)
            dx = R.number_suffix(d, "_dx")
            if s and dx:
                out.append((dx, d, s))
        return sorted(out, key=lambda t: -t[0])

    def fem_column_runs(self):
        out = []
        for d in R.step_dirs(self.results, "column_fem_h"):
            s = R.fem_summary(d)
            h = R.number_suffix(d, "_h")
            if s and h and "verification" in s:
                out.append((h, d, s))
        return sorted(out, key=lambda t: -t[0])


# ---------------------------------------------------------------------------------------------
# Gravity column
# ---------------------------------------------------------------------------------------------
def column_exact():
    sc = R.scene(R.scene_file("gravity_column"))
    rho = sc["material"]["density"]
    g = abs(sc["loading"]["gravity"][1])
    H = max(p[1] for p in sc["geometry"]["polygon"])
    nu = sc["material"]["poisson_ratio"]
    k0 = nu / (1 - nu) if sc["loading"].get("plane", "strain") == "strain" else nu
    return rho, g, H, k0


def last_snapshot(d, with_dummy=False):
    h5 = os.path.join(d, "fields.h5")
    if not os.path.isfile(h5):
        return None
    snaps = R.read_snapshots(h5, with_dummy)
    return snaps[-1] if snaps else None


def fig_column_profile(rep):
    treated = [t for t in rep.column_runs("treated") if os.path.isfile(os.path.join(t[1], "fields.h5"))]
    untreated = [t for t in rep.column_runs("untreated") if os.path.isfile(os.path.join(t[1], "fields.h5"))]
    fem = [t for t in rep.fem_column_runs() if os.path.isfile(os.path.join(t[1], "solution.vtu"))]
    if not treated and not fem:
        raise NotAvailable("no column run (steps column_sph_treated_dx*, column_fem_h*)")
    rho, g, H, k0 = column_exact()
    fig, axes = plt.subplots(1, 3, figsize=(15, 5.2))
    yy = np.linspace(0, H, 50)
    exact = -rho * g * (H - yy) / 1e3
    ref(axes[0].plot(exact, yy, "k-", lw=1.5, label="exact  $-\\rho g (H - y)$"))
    ref(axes[1].plot(k0 * exact, yy, "k-", lw=1.5, label=f"exact  $K_0 \\sigma_{{yy}}$, $K_0$ = {k0:.3f}"))
    ref(axes[2].axvline(0, color="k", lw=1))
    cap = []

    def sph_rows(f):
        y, syy = f["y"], f["sigma_yy"]
        rows = np.unique(np.round(y, 6))
        dev = (np.array([np.mean(syy[np.abs(y - r) < 1e-6]) for r in rows]) + rho * g * (H - rows)) / (rho * g * H)
        return rows, dev

    if treated:
        dx, d, s = treated[-1]
        t, f = last_snapshot(d)
        axes[0].plot(f["sigma_yy"] / 1e3, f["y"], ".", ms=2, color="tab:blue", alpha=0.5,
                     label=f"SPH treated, dx = {dx:g} m")
        axes[1].plot(f["sigma_xx"] / 1e3, f["y"], ".", ms=2, color="tab:blue", alpha=0.5,
                     label=f"SPH treated, dx = {dx:g} m")
        rows, dev = sph_rows(f)
        axes[2].plot(100 * dev, rows, "o-", ms=3, color="tab:blue", label=f"SPH treated, dx = {dx:g} m")
        v = s["verification"]
        cap.append(f"SPH treated (dx = {dx:g} m, {s['particles']['real']} particles): relative L2 error "
                   f"of &sigma;<sub>yy</sub> {v['sigma_yy_rel_l2']:.4f}, of &sigma;<sub>xx</sub> "
                   f"{v['sigma_xx_rel_l2']:.4f}, largest deviation in the bottom rows "
                   f"{v['bottom_rows_max_rel_dev']:.4f}")
    if untreated:
        dx, d, s = untreated[-1]
        t, f = last_snapshot(d)
        axes[0].plot(f["sigma_yy"] / 1e3, f["y"], "x", ms=2.5, color="tab:red", alpha=0.4,
                     label=f"SPH untreated, dx = {dx:g} m")
        axes[1].plot(f["sigma_xx"] / 1e3, f["y"], "x", ms=2.5, color="tab:red", alpha=0.4,
                     label=f"SPH untreated, dx = {dx:g} m")
        rows, dev = sph_rows(f)
        axes[2].plot(100 * dev, rows, "s-", ms=3, color="tab:red", label=f"SPH untreated, dx = {dx:g} m")
        v = s["verification"]
        cap.append(f"SPH untreated (dx = {dx:g} m): {v['sigma_yy_rel_l2']:.4f}, {v['sigma_xx_rel_l2']:.4f}, "
                   f"bottom rows {v['bottom_rows_max_rel_dev']:.4f}")
    if fem:
        h, d, s = fem[-1]
        c, cells = R.fem_cells(os.path.join(d, "solution.vtu"))
        axes[0].plot(cells["sigma_yy"] / 1e3, c[:, 1], "^", ms=3, mfc="none", color="tab:green",
                     label=f"FEM Q8, h = {h:g} m (cell means)")
        axes[1].plot(cells["sigma_xx"] / 1e3, c[:, 1], "^", ms=3, mfc="none", color="tab:green",
                     label=f"FEM Q8, h = {h:g} m (cell means)")
        rows = np.unique(np.round(c[:, 1], 6))
        dev = (np.array([np.mean(cells["sigma_yy"][np.abs(c[:, 1] - r) < 1e-6]) for r in rows]) +
               rho * g * (H - rows)) / (rho * g * H)
        axes[2].plot(100 * dev, rows, "^-", ms=3, color="tab:green", label=f"FEM, h = {h:g} m")
        v = s["verification"]
        cap.append(f"FEM (h = {h:g} m, {s['mesh']['cells']} cells): {v['sigma_yy_rel_l2']:.2e}, "
                   f"{v['sigma_xx_rel_l2']:.2e} (Gauss points; the exact field is in the element space)")
    axes[0].set_xlabel("$\\sigma_{yy}$ (kPa)")
    axes[1].set_xlabel("$\\sigma_{xx}$ (kPa)")
    axes[2].set_xlabel("row mean of ($\\sigma_{yy}$ $-$ exact) / ($\\rho g H$) (%)")
    for ax, ttl in zip(axes, ("vertical stress", "horizontal stress", "relative deviation by row")):
        ax.set_ylabel("height above the base y (m)")
        ax.set_title(ttl)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, loc="best")
    fig.suptitle("Gravity column (paper section 3.2), plane strain, after the damped geostatic stage")
    return fig, "; ".join(cap) + ". Right: the error of each particle row (SPH) or cell row (FEM), as a fraction of the base stress &rho;gH."


def fig_column_base(rep):
    treated = {t[0]: t for t in rep.column_runs("treated")}
    untreated = {t[0]: t for t in rep.column_runs("untreated")}
    common = sorted(set(treated) & set(untreated))
    if not common:
        raise NotAvailable("needs the column with and without boundary treatment at one dx "
                           "(steps column_sph_treated_dxD and column_sph_untreated_dxD)")
    dx = common[0]
    rho, g, H, _ = column_exact()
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
        m = f["y"] < band
        devs.append(f["sigma_yy"][m] / (-rho * g * (H - f["y"][m])) - 1)
    lim = max(0.02, float(np.percentile(np.abs(np.concatenate(devs)), 99)))
    for k, ((label, s, f), dev) in enumerate(zip(data, devs)):
        ax = axes[1, k]
        m = f["y"] < band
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
    ratio = vu["bottom_rows_max_rel_dev"] / max(vt["bottom_rows_max_rel_dev"], 1e-300)
    rep.numbers["column_bottom_rows_ratio"] = ratio
    cap = (f"Analogue of the paper's Fig. 4. Largest row deviation near the base: "
           f"{vt['bottom_rows_max_rel_dev']:.4f} with the treatment, {vu['bottom_rows_max_rel_dev']:.4f} "
           f"without ({ratio:.1f} times larger); relative L2 error of &sigma;<sub>yy</sub> "
           f"{vt['sigma_yy_rel_l2']:.4f} and {vu['sigma_yy_rel_l2']:.4f}. Colour scale of the lower row: "
           f"&plusmn;{100 * lim:.1f} % (99th percentile of |deviation|), bottom {band:g} m.")
    return fig, cap


# ---------------------------------------------------------------------------------------------
# Collapses
# ---------------------------------------------------------------------------------------------
def scene_of(d, summary):
    return R.scene(summary["scene_file"], R.meta_sets(d))


def draw_outline(ax, sc, color="k", lw=1.0, ls="--", label="initial slope"):
    poly = np.array(sc["geometry"]["polygon"] + [sc["geometry"]["polygon"][0]])
    ref(ax.plot(poly[:, 0], poly[:, 1], ls, color=color, lw=lw, label=label))
    for k, cr in enumerate(sc.get("crack", [])):
        a, b = cr["from"], cr["to"]
        ref(ax.plot([a[0], b[0]], [a[1], b[1]], "-", color="m", lw=2.5,
                    label="pre-crack" if k == 0 else None))


def collapse_dir(rep, name):
    dirs = [d for d in R.step_dirs(rep.results, f"{name}_sph_dx")
            if R.sph_summary(d) and os.path.isfile(os.path.join(d, "fields.h5"))]
    if not dirs:
        raise NotAvailable(f"no finished SPH collapse run (step {name}_sph_dx*)")
    return sorted(dirs, key=lambda d: R.number_suffix(d, "_dx"))[0]


def fig_collapse(rep, name, paper_fig):
    d = collapse_dir(rep, name)
    s = R.sph_summary(d)
    sc = scene_of(d, s)
    t_geo = float(sc["sph"].get("geostatic_time", 0.0))
    snaps = [sn for sn in R.read_snapshots(os.path.join(d, "fields.h5")) if sn[0] > t_geo - 1e-9]
    if len(snaps) < 2:
        raise NotAvailable(f"{os.path.basename(d)}: fewer than two snapshots after the geostatic stage")
    pick = sorted(set(np.linspace(0, len(snaps) - 1, min(4, len(snaps))).round().astype(int)))
    snaps = [snaps[i] for i in pick]
    n = len(snaps)
    xmax = max(np.max(f["x"]) for _, f in snaps) + 0.1
    emax = max(1.0, max(np.max(f["eps_p"]) for _, f in snaps))
    vmax = max(np.max(f["speed"]) for _, f in snaps)
    fig, axes = plt.subplots(n, 2, figsize=(16, 1.5 + 2.0 * n), squeeze=False, constrained_layout=True)
    for r, (t, f) in enumerate(snaps):
        e = np.clip(f["eps_p"], 1e-3, None)
        a0 = axes[r, 0]
        s0 = a0.scatter(f["x"], f["y"], c=e, s=5, cmap="inferno_r", norm=LogNorm(1e-3, emax))
        a1 = axes[r, 1]
        s1 = a1.scatter(f["x"], f["y"], c=f["speed"], s=5, cmap="viridis", vmin=0, vmax=vmax)
        for ax, what in ((a0, "plastic strain"), (a1, "speed")):
            draw_outline(ax, sc, lw=0.8)
            ax.set_xlim(-0.1, xmax)
            ax.set_ylim(-0.1, 2.2)
            ax.set_aspect("equal")
            ax.set_title(f"{what}, t = {t:.2f} s ({t - t_geo:.2f} s after the geostatic stage)", fontsize=10)
            ax.set_ylabel("y (m)")
        if r == n - 1:
            a0.set_xlabel("x (m)")
            a1.set_xlabel("x (m)")
    fig.colorbar(s0, ax=axes[:, 0], location="bottom", shrink=0.7, aspect=40,
                 label="equivalent plastic strain $\\varepsilon_p$ (-), log scale")
    fig.colorbar(s1, ax=axes[:, 1], location="bottom", shrink=0.7, aspect=40, label="speed |v| (m/s)")
    axes[0, 0].legend(loc="upper right", fontsize=7)
    ev = s.get("failure", {}).get("events", {})
    evs = ", ".join(f"{k.replace('_', ' ')} at t = {v:.2f} s" for k, v in sorted(ev.items(), key=lambda kv: kv[1]))
    rep.numbers[f"{name}_events"] = ev
    srf = s["settings"]["srf"]
    cap = (f"Analogue of the paper's {paper_fig}: SPH, dx = {s['settings']['dx']:g} m "
           f"({s['particles']['real']} particles), geostatic stage {t_geo:g} s at full strength, then "
           f"SRF = {srf:g} (beyond the computed FOS, so that the slope collapses), "
           f"{s['wall_time_s']:.0f} s wall. Events: {evs or 'none recorded'}. Particles at their current "
           f"positions; the dashed line is the initial slope.")
    return fig, cap


# ---------------------------------------------------------------------------------------------
# Factor of safety
# ---------------------------------------------------------------------------------------------
def fem_increment(runs):
    """(srf, E|u - u(SRF_min)|/(gamma H^2), converged) of FEM fos runs."""
    runs = sorted(runs, key=lambda r: r["srf"])
    base = next((r for r in runs if r.get("converged")), runs[0])
    u0 = np.array(base["feature_displacement"])
    out = []
    for r in runs:
        norm = r.get("feature_displacement_norm", 0.0)
        factor = r["normalised_displacement"] / norm if norm > 0 else np.nan
        du = np.linalg.norm(np.array(r["feature_displacement"]) - u0) * factor
        out.append((r["srf"], du, bool(r.get("converged"))))
    return out, base["srf"]


def sph_points(runs):
    out = []
    for r in sorted(runs, key=lambda r: r["srf"]):
        d = r.get("final_normalised_displacement")
        if d is None:
            continue
        out.append((r["srf"], d, r.get("verdict", "stable" if not r.get("failed") else "failed") == "stable"))
    return out


def fos_inputs(rep, key):
    fem = R.finished_fem_fos(rep.results, f"{key}_fem_fos_h")
    sph = R.finished_sph_fos(rep.results, f"{key}_sph_fos_dx")
    lem_dirs = R.step_dirs(rep.results, f"{key}_lem")
    lem = R.lem_json(lem_dirs[0]) if lem_dirs else None
    return fem, sph, lem


def fig_srf_displacement(rep):
    panels = [("gl", "Griffiths & Lane Example 1", [(R.GL_FE_PUBLISHED, "G&L FE 1.4"),
                                                       (R.GL_BISHOP_PUBLISHED, "Bishop & Morgenstern 1.38")]),
              ("one_crack", "slope with one pre-crack", [(R.PAPER_ONE_CRACK_FOS, "paper 1.1")])]
    avail = [(k, t, p, *fos_inputs(rep, k)) for k, t, p in panels]
    avail = [a for a in avail if a[3] or a[4]]
    if not avail:
        raise NotAvailable("no FEM or SPH factor-of-safety run (steps *_fem_fos_h*, *_sph_fos_dx*)")
    fig, axes = plt.subplots(1, len(avail), figsize=(7.5 * len(avail), 7.5), squeeze=False,
                             constrained_layout=True)
    notes = []
    markers = ["o", "s", "D", "v"]
    for ax, (key, title, published, fem, sph, lem) in zip(axes[0], avail):
        for k, (h, d, j) in enumerate(fem):
            pts, srf0 = fem_increment(j["runs"])
            pts = [p for p in pts if p[1] > 0]
            col = plt.cm.Greens(0.45 + 0.5 * k / max(1, len(fem) - 1))
            x = [p[0] for p in pts]
            y = [p[1] for p in pts]
            ax.plot(x, y, "-", color=col, lw=0.8)
            ax.plot([p[0] for p in pts if p[2]], [p[1] for p in pts if p[2]], markers[k % 4], color=col,
                    label=f"FEM h = {h:g} m, converged")
            ax.plot([p[0] for p in pts if not p[2]], [p[1] for p in pts if not p[2]], markers[k % 4],
                    mfc="none", color=col, label=f"FEM h = {h:g} m, not converged (last state)")
            if j.get("fos"):
                ref(ax.axvline(j["fos"], color=col, ls="-", lw=1.2, alpha=0.8))
        for k, (dx, d, j) in enumerate(sph):
            pts = [p for p in sph_points(j["runs"]) if p[1] > 0]
            col = plt.cm.Blues(0.45 + 0.5 * k / max(1, len(sph) - 1))
            ax.plot([p[0] for p in pts], [p[1] for p in pts], "-", color=col, lw=0.8)
            ax.plot([p[0] for p in pts if p[2]], [p[1] for p in pts if p[2]], markers[k % 4], color=col,
                    label=f"SPH dx = {dx:g} m, stable")
            ax.plot([p[0] for p in pts if not p[2]], [p[1] for p in pts if not p[2]], markers[k % 4],
                    mfc="none", color=col, label=f"SPH dx = {dx:g} m, failed")
            if j.get("fos"):
                ref(ax.axvline(j["fos"], color=col, ls="-.", lw=1.2))
        if not sph:
            notes.append(f"{title}: SPH factor of safety not available (slope-sph fos not run)")
            ax.text(0.02, 0.02, "SPH: not available", transform=ax.transAxes, va="bottom", fontsize=9,
                    color="tab:blue")
        if lem:
            ref(ax.axvline(lem["fos"], color="tab:orange", ls="--", lw=1.5, label=f"LEM Bishop {lem['fos']:.3f}"))
        for v, lab in published:
            ref(ax.axvline(v, color="0.3", ls=":", lw=1.5, label=f"published: {lab}"))
        ax.set_yscale("log")
        ax.set_xlabel("strength reduction factor SRF (-)")
        ax.set_ylabel("feature-point displacement since SRF = 1, $E |\\Delta u| / (\\gamma H^2)$ (-)")
        ax.set_title(title)
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.12), ncol=2)
    cap = ("Analogue of the paper's Fig. 7: crest displacement at the end of each strength-reduction run, "
           "normalised by E/(&gamma;H&sup2;). FEM: the displacement of each SRF solve minus that of the "
           "first converged one (SRF = 1), so that it compares with SPH's displacement since the "
           "geostatic state; FEM runs that fail stop at their last converged load step, so the FEM "
           "criterion is non-convergence, not the size of the jump. Solid vertical lines: each run's FOS; "
           "dashed: LEM; dotted: published values.")
    if notes:
        cap += " " + "; ".join(notes) + "."
    return fig, cap


def fig_srf_histories(rep):
    panels = []
    for key, title in (("gl", "Griffiths & Lane Example 1"), ("one_crack", "slope with one pre-crack")):
        _, sph, _ = fos_inputs(rep, key)
        if sph:
            panels.append((title, sph[-1]))
    if not panels:
        raise NotAvailable("no slope-sph fos result (steps gl_sph_fos_dx*, one_crack_sph_fos_dx*)")
    fig, axes = plt.subplots(1, len(panels), figsize=(7.5 * len(panels), 5.2), squeeze=False,
                             constrained_layout=True)
    caps = []
    for ax, (title, (dx, d, j)) in zip(axes[0], panels):
        runs = sorted(j["runs"], key=lambda r: r["srf"])
        cmap = plt.cm.coolwarm
        lo, hi = runs[0]["srf"], runs[-1]["srf"]
        for r in runs:
            h = np.array(r.get("history") or [])
            if h.ndim != 2 or len(h) < 2:
                continue
            ls = "-" if r.get("verdict") == "stable" else "--"
            ax.plot(h[:, 0], h[:, 1], ls, color=cmap((r["srf"] - lo) / max(hi - lo, 1e-12)), lw=1.2,
                    label=f"SRF {r['srf']:.3f} ({r.get('verdict', '?')})")
        crit = j.get("criterion", {})
        if isinstance(crit, dict) and crit.get("delta_fail"):
            ref(ax.axhline(crit["delta_fail"], color="k", ls=":", lw=1, label=f"delta_fail = {crit['delta_fail']:g}"))
        ax.set_yscale("symlog", linthresh=1e-3)
        ax.set_xlabel("time after the geostatic stage (s)")
        ax.set_ylabel("$\\delta = E |\\Delta u| / (\\gamma H^2)$ of the feature point (-)")
        ax.set_title(f"{title}: SPH, dx = {dx:g} m, FOS {j.get('fos') or float('nan'):.3f}")
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=7, ncol=2, loc="upper left")
        caps.append(f"{title}: {len(runs)} SRF runs, {R.fos_wall(j):.0f} s wall")
    cap = ("SPH strength-reduction runs of slope-sph fos: the crest displacement since the geostatic state "
           "against time, one line per SRF (solid: stable, dashed: failed). A run stops early once it has "
           "settled or passed delta_fail. " + "; ".join(caps) + ".")
    return fig, cap


def band_centreline(x, y, w, bin_width, frac=0.1):
    """FEM-style centre line: per x bin, eps-weighted mean y of the points above half the bin's peak."""
    if len(x) == 0 or w.max() <= 0:
        return np.zeros((0, 2))
    edges = np.arange(x.min(), x.max() + bin_width, bin_width)
    pts = []
    for a, b in zip(edges[:-1], edges[1:]):
        m = (x >= a) & (x < b)
        if not m.any() or w[m].max() < frac * w.max():
            continue
        mm = m & (w >= 0.5 * w[m].max())
        pts.append((np.average(x[mm], weights=w[mm]), np.average(y[mm], weights=w[mm])))
    return np.array(pts)


def sph_collapse_surface(d):
    """SPH slip band of a collapse run on the reference (initial) positions, at the snapshot
    where the band has run through (event band_links_toe_and_top), or the first one with a band."""
    s = R.sph_summary(d)
    snaps = R.read_snapshots(os.path.join(d, "fields.h5"))
    t_ev = s.get("failure", {}).get("events", {}).get("band_links_toe_and_top")
    thr = s.get("failure", {}).get("eps_p_threshold", 0.01)
    cand = [sn for sn in snaps if t_ev is None or sn[0] >= t_ev - 1e-9]
    cand = [sn for sn in cand if (sn[1]["eps_p"] >= thr).sum() > 0]
    if not cand:
        return None
    t, f = cand[0]
    dx = s["settings"]["dx"]
    return t, band_centreline(f["x0"], f["y0"], f["eps_p"], 2 * dx), f


def fig_failure_surfaces(rep):
    panels = []
    for key, title, scene_name in (("gl", "Griffiths & Lane Example 1", "griffiths_lane_ex1"),
                                   ("one_crack", "slope with one pre-crack", "slope_one_crack")):
        fem, sph, lem = fos_inputs(rep, key)
        coll = None
        if key == "one_crack":
            try:
                coll = collapse_dir(rep, "one_crack")
            except NotAvailable:
                coll = None
        if fem or sph or lem or coll:
            panels.append((key, title, scene_name, fem, sph, lem, coll))
    if not panels:
        raise NotAvailable("no FEM, SPH or LEM result of a slope")
    ratios = []
    for p in panels:
        poly = np.array(R.scene(R.scene_file(p[2]))["geometry"]["polygon"])
        ratios.append(max(0.25, np.ptp(poly[:, 1]) / np.ptp(poly[:, 0])))
    fig, axes = plt.subplots(len(panels), 1, figsize=(11, 7.5 * sum(ratios) + 1.2 * len(panels)),
                             squeeze=False, constrained_layout=True, gridspec_kw={"height_ratios": ratios})
    caps = []
    for ax, (key, title, scene_name, fem, sph, lem, coll) in zip(axes[:, 0], panels):
        sc = R.scene(R.scene_file(scene_name))
        draw_outline(ax, sc, ls="-", label="slope outline")
        parts = []
        fem_pts = [(h, j) for h, d, j in fem if j.get("failure_surface", {}).get("points")]
        if fem_pts:
            h, j = fem_pts[-1]
            p = np.array(j["failure_surface"]["points"])
            ax.plot(p[:, 0], p[:, 1], "o-", color="tab:green", ms=3,
                    label=f"FEM, h = {h:g} m (eps_p band at SRF {j['failure_surface'].get('srf', float('nan')):.3f})")
            parts.append(f"FEM h = {h:g} m")
        if lem:
            p = np.array(lem["slip_surface"])
            ax.plot(p[:, 0], p[:, 1], "-", color="tab:orange", lw=2, label=f"LEM Bishop circle, FOS {lem['fos']:.3f}")
            parts.append("LEM")
        for dx, d, j in sph[-1:]:
            fs = j.get("failure_surface", {})
            if isinstance(fs, dict) and fs.get("points"):
                p = np.array(fs["points"])
                ax.plot(p[:, 0], p[:, 1], "s-", color="tab:blue", ms=3, label=f"SPH fos, dx = {dx:g} m")
                parts.append(f"SPH fos dx = {dx:g} m")
        if coll:
            res = sph_collapse_surface(coll)
            if res is not None:
                t, p, f = res
                dxc = R.sph_summary(coll)["settings"]["dx"]
                m = f["eps_p"] >= 0.01
                ref(ax.scatter(f["x0"][m], f["y0"][m], s=4, c="lightsteelblue",
                               label="SPH collapse: $\\varepsilon_p \\geq$ 0.01 (initial positions)"))
                if len(p):
                    ax.plot(p[:, 0], p[:, 1], "s-", color="tab:blue", ms=3,
                            label=f"SPH collapse band, dx = {dxc:g} m, t = {t:.2f} s")
                    parts.append(f"SPH collapse dx = {dxc:g} m at t = {t:.2f} s")
        if not parts:
            ax.set_title(title + " (no failure surface)")
        ax.set_aspect("equal")
        ax.set_xlabel("x (m)")
        ax.set_ylabel("y (m)")
        ax.set_title(title)
        ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0))
        caps.append(f"{title}: " + (", ".join(parts) if parts else "none"))
    cap = ("Failure surfaces on the slope outline. FEM: centre line of the plastic band at the smallest "
           "failed SRF; LEM: the critical Bishop circle; SPH: the centre line of the plastic-strain band "
           "drawn on the particles' initial positions (collapse run at SRF 3.8, the snapshot when the band "
           "first links toe and top; and the SPH FOS run when slope-sph fos provides one). " +
           "; ".join(caps) + ".")
    return fig, cap


def fig_accuracy_cost(rep):
    col_s = rep.column_runs("treated")
    col_f = rep.fem_column_runs()
    gl_f, gl_s, _ = fos_inputs(rep, "gl")
    if not (col_s or col_f or gl_f or gl_s):
        raise NotAvailable("no column or G&L runs")
    ncols = (1 if (col_s or col_f) else 0) + (1 if (gl_f or gl_s) else 0)
    fig, axes = plt.subplots(1, ncols, figsize=(7.5 * ncols, 5.2), squeeze=False)
    axs = list(axes[0])
    if col_s or col_f:
        ax = axs.pop(0)
        if col_s:
            w = [s["wall_time_s"] for _, _, s in col_s]
            e = [s["verification"]["sigma_yy_rel_l2"] for _, _, s in col_s]
            ax.plot(w, e, "o-", color="tab:blue", label="SPH (treated walls)")
            for (dx, _, s), wi, ei in zip(col_s, w, e):
                ax.annotate(f"dx = {dx:g}", (wi, ei), textcoords="offset points", xytext=(5, 5), fontsize=8)
        if col_f:
            w = [s["run"]["wall_time_s"] for _, _, s in col_f]
            e = [max(s["verification"]["sigma_yy_rel_l2"], 1e-16) for _, _, s in col_f]
            ax.plot(w, e, "^-", color="tab:green", label="FEM Q8")
            for (h, _, s), wi, ei in zip(col_f, w, e):
                ax.annotate(f"h = {h:g}", (wi, ei), textcoords="offset points", xytext=(5, -12), fontsize=8)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("wall time (s), one run, 1 thread")
        ax.set_ylabel("relative L2 error of $\\sigma_{yy}$ (-)")
        ax.set_title("gravity column against the exact solution")
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=8, loc="center right")
        ax.margins(x=0.25, y=0.15)
    if gl_f or gl_s:
        ax = axs.pop(0)
        for runs, lab, mk, col, key in ((gl_f, "FEM Q8", "^-", "tab:green", "h"),
                                        (gl_s, "SPH", "o-", "tab:blue", "dx")):
            pts = [(size, R.fos_wall(j), j["fos"], j.get("bracket")) for size, _, j in runs if j.get("fos")]
            if not pts:
                continue
            w = [p[1] for p in pts]
            e = [max(abs(p[2] / R.GL_BISHOP_PUBLISHED - 1), 1e-5) for p in pts]
            ax.plot(w, e, mk, color=col, label=lab)
            for (size, wi, fos, br), ei in zip(pts, e):
                ax.annotate(f"{key} = {size:g}: FOS {fos:.3f}", (wi, ei), textcoords="offset points",
                            xytext=(5, 5), fontsize=8)
        if not gl_s:
            ax.text(0.98, 0.98, "SPH: not available (slope-sph fos not run)", transform=ax.transAxes,
                    va="top", ha="right", fontsize=9, color="tab:blue")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("wall time (s), whole FOS search")
        ax.set_ylabel("deviation from the chart, |FOS / 1.380 $-$ 1| (-)")
        ax.set_title("Griffiths & Lane Example 1 factor of safety")
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=8, loc="lower left")
        ax.margins(x=0.25, y=0.15)
    cap = ("Accuracy against cost. Column: SPH error is dominated by the kernel-gradient deficit "
           "(docs/sph_method.md), FEM reproduces the linear stress field to round-off at any h (so its "
           "error only shows the cost). G&L: deviation of the FOS from the chart value 1.380; the FE "
           "result itself drifts with mesh size (published 1.36 to 1.42). Wall times on a shared 2-core "
           "machine: &plusmn;50 %.")
    return fig, cap


# ---------------------------------------------------------------------------------------------
# Benchmarks
# ---------------------------------------------------------------------------------------------
def bench_files(rep):
    for d in ([rep.bench_dir] if rep.bench_dir else []) + [os.path.join(rep.results, "bench")]:
        files = sorted(glob.glob(os.path.join(d, "*.json")))
        files = [f for f in files if (R.load_json(f) or {}).get("benchmarks")]
        if files:
            return d, files
    return None, []


def bench_rows(files):
    """[(binary, name, series, N, ns_per_particle)] from mean aggregates (or single runs)."""
    rows = []
    for fpath in files:
        j = R.load_json(fpath)
        binary = os.path.splitext(os.path.basename(fpath))[0]
        bs = j["benchmarks"]
        has_agg = any(b.get("run_type") == "aggregate" for b in bs)
        for b in bs:
            if has_agg and b.get("aggregate_name") != "mean":
                continue
            name = b.get("run_name", b["name"])
            ns = b.get("ns_per_particle")
            if ns is None:
                continue
            parts = [p for p in name.split("/") if not re.match(r"(repeats|iterations|real_time|min_time)", p)]
            nums = [p for p in parts if re.fullmatch(r"\d+", p)]
            if not nums:
                continue
            N = int(nums[0])
            series = "/".join(p for p in parts if p != nums[0])
            rows.append((binary, name, series, N, float(ns)))
    return rows


def fig_benchmarks(rep):
    d, files = bench_files(rep)
    if not files:
        raise NotAvailable("no Google Benchmark JSON (run benchmarks/run_benchmarks.sh RESULTS_DIR/bench --quick, "
                           "or pass --bench DIR)")
    rows = bench_rows(files)
    if not rows:
        raise NotAvailable(f"{d}: no benchmark with an ns_per_particle counter")
    groups = {}
    for binary, _, series, N, ns in rows:
        groups.setdefault(binary, {}).setdefault(series, []).append((N, ns))
    fig, axes = plt.subplots(1, len(groups), figsize=(6.5 * len(groups), 5), squeeze=False)
    for ax, (binary, series) in zip(axes[0], sorted(groups.items())):
        for sname, pts in sorted(series.items()):
            pts = sorted(pts)
            ax.plot([p[0] for p in pts], [p[1] for p in pts], "o-", ms=4, label=sname)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("particles N")
        ax.set_ylabel("time per particle (ns)")
        ax.set_title(binary)
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=7)
    meta = ""
    mpath = os.path.join(d, "meta.txt")
    if os.path.isfile(mpath):
        with open(mpath) as f:
            meta = "; ".join(line.strip() for line in f if line.strip())
    rep.bench_table = sorted(rows, key=lambda r: (r[0], r[2], r[3]))
    cap = (f"Google Benchmark results ({len(rows)} benchmarks, mean of the repetitions) from "
           f"{html.escape(os.path.relpath(d, rep.results) if d.startswith(rep.results) else os.path.basename(d))}"
           f"{': ' + html.escape(meta) if meta else ''}. One-thread benchmarks report CPU time, "
           "threaded ones wall time; see docs/performance.md.")
    return fig, cap


# ---------------------------------------------------------------------------------------------
# Tables
# ---------------------------------------------------------------------------------------------
def records(rep):
    dirs = [os.path.join(rep.results, "records")] + rep.record_dirs
    recs, seen = [], set()
    for d in dirs:
        for fpath in sorted(glob.glob(os.path.join(d, "**", "*.json"), recursive=True)):
            j = R.load_json(fpath)
            if not isinstance(j, dict) or "case" not in j or "metric" not in j:
                continue
            src = os.path.basename(os.path.dirname(fpath))
            key = (j["case"], j["metric"])
            if key in seen:
                continue
            seen.add(key)
            recs.append((src, j))
    return recs


def fmt_tol(t):
    k = t.get("kind", "max")
    if k == "max":
        return f"<= {t.get('upper'):.4g}"
    if k == "min":
        return f">= {t.get('lower'):.4g}"
    return f"in [{t.get('lower'):.4g}, {t.get('upper'):.4g}]"


def column_table(rep):
    rows = []
    for kind in ("treated", "untreated"):
        for dx, d, s in rep.column_runs(kind):
            v = s["verification"]
            rows.append((f"SPH {kind}", f"dx = {dx:g} m", s["particles"]["real"], f"{v['sigma_yy_rel_l2']:.4g}",
                         f"{v['sigma_xx_rel_l2']:.4g}", f"{v['bottom_rows_max_rel_dev']:.4g}",
                         f"{s['wall_time_s']:.2f}"))
    for h, d, s in rep.fem_column_runs():
        v = s["verification"]
        rows.append(("FEM Q8", f"h = {h:g} m", f"{s['mesh']['cells']} cells", f"{v['sigma_yy_rel_l2']:.3g}",
                     f"{v['sigma_xx_rel_l2']:.3g}", "-", f"{s['run']['wall_time_s']:.2f}"))
    return rows


def fos_table(rep):
    rows = []
    for key, title in (("gl", "G&L Example 1"), ("one_crack", "one pre-crack")):
        fem, sph, lem = fos_inputs(rep, key)
        for h, d, j in fem:
            br = j.get("bracket") or [None, None]
            rows.append((title, "FEM (slope-fem fos)", f"h = {h:g} m",
                         f"{j['fos']:.4f}" if j.get("fos") else "not bracketed",
                         f"[{br[0]:.4f}, {br[1]:.4f}]" if None not in br else "-",
                         len(j["runs"]), f"{R.fos_wall(j):.1f}"))
        for dx, d, j in sph:
            br = j.get("bracket") or [None, None]
            rows.append((title, "SPH (slope-sph fos)", f"dx = {dx:g} m",
                         f"{j['fos']:.4f}" if j.get("fos") else "not bracketed",
                         f"[{br[0]:.4f}, {br[1]:.4f}]" if None not in br else "-",
                         len(j["runs"]), f"{R.fos_wall(j):.1f}"))
        if not sph:
            rows.append((title, "SPH (slope-sph fos)", "-", "not available", "-", "-", "-"))
        if lem:
            rows.append((title, "LEM Bishop simplified", f"{R.n_slices(lem)} slices", f"{lem['fos']:.4f}",
                         "-", f"{lem.get('evaluations', '?')} circles", "-"))
        if key == "gl":
            rows.append((title, "published: Griffiths & Lane FE", "-", "1.4", "[1.35, 1.40]", "-", "-"))
            rows.append((title, "published: Bishop & Morgenstern chart", "-", "1.380", "-", "-", "-"))
        else:
            rows.append((title, "published: the paper (SPH)", "-", "1.1", "-", "-", "-"))
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[1])
    ap.add_argument("results")
    ap.add_argument("out")
    ap.add_argument("--bench", help="folder of Google Benchmark JSON files")
    ap.add_argument("--records", action="append", default=[], help="extra folder of verification records")
    a = ap.parse_args()
    results = os.path.abspath(a.results)
    if not os.path.isdir(results):
        print(f"make_report: {a.results}: no such folder", file=sys.stderr)
        return 2
    os.makedirs(a.out, exist_ok=True)
    for old in glob.glob(os.path.join(a.out, "*.png")):
        os.remove(old)
    rep = Report(results, os.path.abspath(a.out), a.bench and os.path.abspath(a.bench),
                 [os.path.abspath(d) for d in a.records])
    rep.bench_table = []
    plt.rcParams.update({"font.size": 10, "axes.titlesize": 11})

    rep.h2("1. Gravity column", "4 m &times; 2 m elastic block under its own weight, fixed base, "
           "free-slip sides (paper section 3.2; scene gravity_column.toml).")
    rep.figure("column_profile", "Stress against height: SPH and FEM against the exact solution",
               lambda: fig_column_profile(rep))
    rep.figure("column_base", "Stress near the base with and without boundary treatment (Fig. 4)",
               lambda: fig_column_base(rep))
    rows = column_table(rep)
    if rows:
        rep.table(["method", "resolution", "particles / cells", "sigma_yy rel. L2", "sigma_xx rel. L2",
                   "bottom rows max rel. dev.", "wall (s)"], rows)

    rep.h2("2. Collapse of the cracked slopes", "SPH runs strength-reduced beyond the computed FOS "
           "(SRF 3.8) to show the failure process; the slope at the paper's strength stands.")
    rep.figure("collapse_one_crack", "One pre-crack: plastic strain and speed (Fig. 6)",
               lambda: fig_collapse(rep, "one_crack", "Fig. 6"))
    rep.figure("collapse_three_cracks", "Three pre-cracks: plastic strain and speed (Fig. 9)",
               lambda: fig_collapse(rep, "three_cracks", "Fig. 9"))

    rep.h2("3. Factor of safety", "Strength reduction c/SRF, tan&phi;/SRF with SPH and FEM; Bishop's "
           "simplified method with a circle search (LEM); published values.")
    rep.figure("srf_displacement", "Feature-point displacement against SRF (Fig. 7)",
               lambda: fig_srf_displacement(rep))
    rep.figure("srf_histories", "SPH strength-reduction runs: displacement against time",
               lambda: fig_srf_histories(rep))
    rep.figure("failure_surfaces", "Failure surfaces: SPH, FEM and LEM", lambda: fig_failure_surfaces(rep))
    rows = fos_table(rep)
    if rows:
        rep.table(["slope", "method", "resolution", "FOS", "bracket", "SRF runs", "wall (s)"], rows)

    rep.h2("4. Accuracy against cost")
    rep.figure("accuracy_cost", "Error against wall time", lambda: fig_accuracy_cost(rep))

    rep.h2("5. Verification records", "Every record the ctest cases wrote (copied by run_comparison.sh "
           "from the build's records folder) and the report's own comparison records "
           "(reports/write_records.py).")
    recs = records(rep)
    if recs:
        rows = [(src, j["case"], j["metric"], f"{j['value']:.5g}", fmt_tol(j.get("tolerance", {})),
                 (j.get("verdict", "?"), "pass" if j.get("verdict") == "pass" else "fail"),
                 j.get("reference", ""), j.get("resolution", ""), f"{j.get('wall_time_s', 0):.1f}")
                for src, j in recs]
        rep.table(["source", "case", "metric", "value", "tolerance", "verdict", "reference", "resolution",
                   "wall (s)"], rows, "records")
        npass = sum(1 for _, j in recs if j.get("verdict") == "pass")
        rep.para(f"{npass} of {len(recs)} records pass.")
        rep.numbers["records"] = {"total": len(recs), "pass": npass}
    else:
        rep.para('<span class="na">Not available: no verification records (run ctest, then '
                 'run_comparison.sh, which copies them).</span>')

    rep.h2("6. Benchmarks")
    rep.figure("benchmarks", "Latest micro-benchmark figures", lambda: fig_benchmarks(rep))
    if rep.bench_table:
        rep.table(["binary", "benchmark", "N", "ns per particle"],
                  [(b, n, N, f"{ns:.1f}") for b, n, _, N, ns in rep.bench_table])

    try:
        commit = subprocess.run(["git", "-C", R.REPO, "rev-parse", "--short", "HEAD"], capture_output=True,
                                text=True, timeout=10).stdout.strip() or "unknown"
    except (OSError, subprocess.SubprocessError):
        commit = "unknown"
    na = [f for f in rep.figures if f["status"] != "ok"]
    head = (f"<p>Generated {datetime.datetime.now(datetime.timezone.utc):%Y-%m-%d %H:%M} UTC from "
            f"<code>{html.escape(os.path.basename(results))}</code>, commit {html.escape(commit)}. "
            f"{len(rep.figures) - len(na)} of {len(rep.figures)} figures drawn"
            + (": not available: " + ", ".join(html.escape(f["id"]) for f in na) if na else "") + ".</p>")
    style = """body{font-family:sans-serif;max-width:1350px;margin:1em auto;color:#222;background:#fff}
h1{border-bottom:2px solid #444}h2{margin-top:1.6em;border-bottom:1px solid #aaa}
figure{margin:1em 0;padding:0.5em;border:1px solid #ddd}figure img{max-width:100%}
figcaption{font-size:0.9em;color:#333;margin-top:0.4em}table{border-collapse:collapse;font-size:0.85em;margin:0.8em 0}
td,th{border:1px solid #bbb;padding:2px 6px;text-align:left}th{background:#eee}
td.pass{background:#d9f2d9}td.fail{background:#f6d0d0}.na{color:#a33;font-weight:bold}"""
    doc = ("<!DOCTYPE html><html><head><meta charset=\"utf-8\"><title>slope-sph comparison report</title>"
           f"<style>{style}</style></head><body><h1>slope-sph: SPH, FEM and LEM comparison report</h1>"
           + head + "\n".join(rep.sections) + "</body></html>\n")
    with open(os.path.join(rep.out, "index.html"), "w") as f:
        f.write(doc)
    with open(os.path.join(rep.out, "figures.json"), "w") as f:
        json.dump(rep.figures, f, indent=2)
    with open(os.path.join(rep.out, "numbers.json"), "w") as f:
        json.dump(rep.numbers, f, indent=2, default=float)
    for fg in rep.figures:
        print(f"make_report: {fg['id']:22s} {fg['status']}"
              + (f" ({fg['points']} points)" if fg["status"] == "ok" else f": {fg['reason']}"))
    print(f"make_report: {os.path.join(a.out, 'index.html')}")
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except EmptyFigure as e:
        print(f"make_report: error: {e}", file=sys.stderr)
        sys.exit(1)
    except Exception:  # noqa: BLE001
        traceback.print_exc()
        sys.exit(1)
