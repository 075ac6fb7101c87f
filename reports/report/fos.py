"""Section: the factor of safety by strength reduction (SPH, FEM: fos.json, schema slope-fos/1),
Bishop's method (LEM) and the published values (slope-exact published, read by published.py)."""
import os

import matplotlib.pyplot as plt
import numpy as np

import results as R
from .common import SLOPES, collapse_dir, draw_outline, fos_inputs, left_out_note, published
from .core import NotAvailable, esc, ref

# How each solver's runs are drawn and named. `since`: the state the plotted displacement is
# measured from: "geostatic" (SPH: fos.json's displacement already is), "first_stable" (FEM:
# its displacement includes the gravity loading, so the vector displacement of the smallest
# stable SRF is subtracted, to compare with SPH).
SOLVERS = {
    "fem": dict(name="FEM", tool="slope-fem fos", cmap=plt.cm.Greens, fos_ls="-", stable="converged",
                failed="not converged (last state)", since="first_stable"),
    "sph": dict(name="SPH", tool="slope-sph fos", cmap=plt.cm.Blues, fos_ls="-.", stable="stable",
                failed="failed", since="geostatic"),
}
MARKERS = ["o", "s", "D", "v"]


def is_stable(run):
    return run.get("verdict", "failed" if run.get("failed") else "stable") == "stable"


def displacement_points(res):
    """([(srf, normalised displacement, stable)], SRF of the reference state or None) of one
    search, the displacement measured as SOLVERS[solver]["since"] says."""
    runs = res.runs
    if SOLVERS[res.solver]["since"] == "first_stable" and all("feature_displacement" in r for r in runs):
        base = next((r for r in runs if is_stable(r)), runs[0])
        u0 = np.array(base["feature_displacement"], dtype=float)
        out = []
        for r in runs:
            norm = r.get("displacement_m", 0.0)
            factor = r["normalised_displacement"] / norm if norm and norm > 0 else np.nan
            du = np.linalg.norm(np.array(r["feature_displacement"], dtype=float) - u0) * factor
            out.append((r["srf"], du, is_stable(r)))
        return out, base["srf"]
    return [(r["srf"], r["normalised_displacement"], is_stable(r)) for r in runs
            if r.get("normalised_displacement") is not None], None


def fig_srf_displacement(ctx):
    avail = [(k, t, *fos_inputs(ctx, k)) for k, t, _ in SLOPES]
    avail = [a for a in avail if a[2] or a[3]]
    if not avail:
        raise NotAvailable("no FEM or SPH factor-of-safety run (steps *_fem_fos_h*, *_sph_fos_dx*)"
                           + left_out_note(ctx))
    fig, axes = plt.subplots(1, len(avail), figsize=(7.5 * len(avail), 7.5), squeeze=False,
                             constrained_layout=True)
    pub = published(ctx)
    notes, since = [], set()
    if pub.missing:
        notes.append(f"published values not available: {esc(pub.missing)}")
    for ax, (key, title, fem, sph, lem) in zip(axes[0], avail):
        for solver, results in (("fem", fem), ("sph", sph)):
            st = SOLVERS[solver]
            for k, res in enumerate(results):
                pts, srf0 = displacement_points(res)
                if srf0 is not None:
                    since.add((st["name"], srf0))
                pts = [p for p in pts if p[1] > 0]
                col = st["cmap"](0.45 + 0.5 * k / max(1, len(results) - 1))
                lab = f"{st['name']} {res.resolution_text}"
                ax.plot([p[0] for p in pts], [p[1] for p in pts], "-", color=col, lw=0.8)
                ax.plot([p[0] for p in pts if p[2]], [p[1] for p in pts if p[2]], MARKERS[k % 4], color=col,
                        label=f"{lab}, {st['stable']}")
                ax.plot([p[0] for p in pts if not p[2]], [p[1] for p in pts if not p[2]], MARKERS[k % 4],
                        mfc="none", color=col, label=f"{lab}, {st['failed']}")
                if res.fos is not None:
                    ref(ax.axvline(res.fos, color=col, ls=st["fos_ls"], lw=1.2, alpha=0.8))
            if not results and solver == "sph":
                notes.append(f"{title}: SPH factor of safety not available ({st['tool']} not run)")
                ax.text(0.02, 0.02, "SPH: not available", transform=ax.transAxes, va="bottom", fontsize=9,
                        color="tab:blue")
        if lem:
            ref(ax.axvline(lem["fos"], color="tab:orange", ls="--", lw=1.5, label=f"LEM Bishop {lem['fos']:.3f}"))
        for p in pub.for_slope(key):
            ref(ax.axvline(p.value, color="0.3", ls=":", lw=1.5, label=f"published: {p.label()}"))
        for lo, hi, name in pub.ranges(key):
            ref(ax.axvspan(lo.value, hi.value, color="0.5", alpha=0.12, lw=0,
                           label=f"published: {name} {lo.text} to {hi.text}"))
        ax.set_yscale("log")
        ax.set_xlabel("strength reduction factor SRF (-)")
        ax.set_ylabel("feature-point displacement, $E |\\Delta u| / (\\gamma H^2)$ (-)")
        ax.set_title(title)
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.12), ncol=2)
    ref_states = ", ".join(f"{srf:g}" for srf in sorted({srf for _, srf in since}))
    fem_text = (f"the displacement of each SRF solve minus that of the smallest converged SRF (SRF = {ref_states}), "
                "so that it compares with SPH's" if since else "the displacement since the unloaded state")
    cap = ("Analogue of the paper's Fig. 7: feature-point (crest) displacement at the end of each "
           "strength-reduction run, normalised by E/(&gamma;H&sup2;). SPH: the displacement since the geostatic "
           f"state. FEM: {fem_text}; FEM runs that fail stop at their last converged load step, so the FEM "
           "criterion is non-convergence, not the size of the jump. Solid (FEM) and dash-dotted (SPH) vertical "
           "lines: each search's FOS; dashed: LEM; dotted and shaded: published values.")
    if notes:
        cap += " " + "; ".join(notes) + "."
    return fig, cap


def fig_srf_histories(ctx):
    panels = []
    for key, title, _ in SLOPES:
        _, sph, _ = fos_inputs(ctx, key)
        if sph:
            panels.append((title, sph[-1]))
    if not panels:
        raise NotAvailable("no slope-sph fos result (steps gl_sph_fos_dx*, one_crack_sph_fos_dx*)"
                           + left_out_note(ctx))
    fig, axes = plt.subplots(1, len(panels), figsize=(7.5 * len(panels), 5.2), squeeze=False,
                             constrained_layout=True)
    caps = []
    for ax, (title, res) in zip(axes[0], panels):
        runs = res.runs
        cmap = plt.cm.coolwarm
        lo, hi = runs[0]["srf"], runs[-1]["srf"]
        for r in runs:
            h = np.array(r.get("history") or [])
            if h.ndim != 2 or len(h) < 2:
                continue
            ls = "-" if is_stable(r) else "--"
            ax.plot(h[:, 0], h[:, 1], ls, color=cmap((r["srf"] - lo) / max(hi - lo, 1e-12)), lw=1.2,
                    label=f"SRF {r['srf']:.3f} ({r.get('verdict', '?')})")
        crit = res.criterion
        if isinstance(crit, dict) and crit.get("delta_fail"):
            ref(ax.axhline(crit["delta_fail"], color="k", ls=":", lw=1, label=f"delta_fail = {crit['delta_fail']:g}"))
        ax.set_yscale("symlog", linthresh=1e-3)
        ax.set_xlabel("time after the geostatic stage (s)")
        ax.set_ylabel("$\\delta = E |\\Delta u| / (\\gamma H^2)$ of the feature point (-)")
        fos = f"FOS {res.fos:.3f}" if res.fos is not None else "not bracketed"
        ax.set_title(f"{title}: SPH, {res.resolution_text}, {fos}")
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=7, ncol=2, loc="upper left")
        caps.append(f"{title}: {res.srf_runs} SRF runs, {res.wall_time_s:.0f} s wall")
    cap = ("SPH strength-reduction runs of slope-sph fos: the crest displacement since the geostatic state "
           "against time, one line per SRF (solid: stable, dashed: failed). Under the onset criterion (the "
           "default) a run with local damping is stable once at rest and failed as soon as the slope accelerates "
           "after its first response; under the creep criterion it is judged at t_settle by its creep exponent "
           "log2(u(t)/u(t/2)) (stopping earlier once converged or past delta_fail); under the threshold criterion "
           "it stops once it has settled or passed delta_fail. "
           + "; ".join(caps) + ".")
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
    where the band has run through (event band_links_toe_and_top), or the first one with a band:
    (time, centre line, fields, eps_p threshold, summary) or None."""
    s = R.sph_summary(d)
    snaps = R.read_snapshots(os.path.join(d, "fields.h5"))
    t_ev = s.get("failure", {}).get("events", {}).get("band_links_toe_and_top")
    thr = float(s.get("failure", {}).get("eps_p_threshold", 0.01))
    cand = [sn for sn in snaps if t_ev is None or sn[0] >= t_ev - 1e-9]
    cand = [sn for sn in cand if (sn[1]["eps_p"] >= thr).sum() > 0]
    if not cand:
        return None
    t, f = cand[0]
    dx = s["settings"]["dx"]
    return t, band_centreline(f["x0"], f["y0"], f["eps_p"], 2 * dx), f, thr, s


def fig_failure_surfaces(ctx):
    panels = []
    for key, title, scene_name in SLOPES:
        fem, sph, lem = fos_inputs(ctx, key)
        coll = None
        if key == "one_crack":
            try:
                coll = collapse_dir(ctx, "one_crack")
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
    caps, coll_srf = [], None
    for ax, (key, title, scene_name, fem, sph, lem, coll) in zip(axes[:, 0], panels):
        sc = R.scene(R.scene_file(scene_name))
        draw_outline(ax, sc, ls="-", label="slope outline")
        parts = []
        # The finest search of each solver that has a failure surface (at its smallest failed SRF).
        for solver, results, mk, col in (("fem", fem, "o-", "tab:green"), ("sph", sph, "s-", "tab:blue")):
            with_surface = [r for r in results if r.failure_surface is not None]
            if not with_surface:
                continue
            res = with_surface[-1]
            srf, p = res.failure_surface
            name = SOLVERS[solver]["name"]
            ax.plot(p[:, 0], p[:, 1], mk, color=col, ms=3,
                    label=f"{name} fos, {res.resolution_text} (eps_p band at SRF {srf:.3f})")
            parts.append(f"{name} fos {res.resolution_text} at SRF {srf:.3f}")
        if lem:
            p = np.array(lem["slip_surface"])
            ax.plot(p[:, 0], p[:, 1], "-", color="tab:orange", lw=2, label=f"LEM Bishop circle, FOS {lem['fos']:.3f}")
            parts.append("LEM")
        if coll:
            res = sph_collapse_surface(coll)
            if res is not None:
                t, p, f, thr, s = res
                coll_srf = s["settings"]["srf"]
                dxc = s["settings"]["dx"]
                m = f["eps_p"] >= thr
                ref(ax.scatter(f["x0"][m], f["y0"][m], s=4, c="lightsteelblue",
                               label=f"SPH collapse: $\\varepsilon_p \\geq$ {thr:g} (initial positions)"))
                if len(p):
                    ax.plot(p[:, 0], p[:, 1], "s--", color="tab:purple", ms=3,
                            label=f"SPH collapse band, dx = {dxc:g} m, SRF {coll_srf:g}, t = {t:.2f} s")
                    parts.append(f"SPH collapse dx = {dxc:g} m at SRF {coll_srf:g}, t = {t:.2f} s")
        ax.set_aspect("equal")
        ax.set_xlabel("x (m)")
        ax.set_ylabel("y (m)")
        ax.set_title(title if parts else title + " (no failure surface)")
        ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0))
        caps.append(f"{title}: " + (", ".join(parts) if parts else "none"))
    coll_text = (f"the collapse run at SRF {coll_srf:g}, at the snapshot when the band first links toe and top"
                 if coll_srf is not None else "a collapse run, when there is one")
    cap = ("Failure surfaces on the slope outline. FEM and SPH strength reduction: the centre line of the "
           "plastic band at the smallest failed SRF (fos.json's failure_surface; SPH on the particles' initial "
           "positions); LEM: the critical Bishop circle; SPH collapse: the centre line of the plastic-strain "
           f"band on the initial positions, of {coll_text}. " + "; ".join(caps) + ".")
    return fig, cap


def fmt_bracket(br):
    lo, hi = br
    if lo is None and hi is None:
        return "-"
    return "[" + ", ".join("-" if v is None else f"{v:.4f}" for v in (lo, hi)) + "]"


def table_rows(ctx):
    rows = []
    for key, title, _ in SLOPES:
        fem, sph, lem = fos_inputs(ctx, key)
        for solver, results in (("fem", fem), ("sph", sph)):
            st = SOLVERS[solver]
            for res in results:
                rows.append((title, f"{st['name']} ({st['tool']})",
                             res.resolution_text + (f", {res.model_size}" if res.model_size else ""),
                             f"{res.fos:.4f}" if res.fos is not None else "not bracketed",
                             fmt_bracket(res.bracket), res.srf_runs, f"{res.wall_time_s:.1f}"))
            if not results and solver == "sph":
                rows.append((title, f"{st['name']} ({st['tool']})", "-", "not available", "-", "-", "-"))
        if lem:
            rows.append((title, "LEM Bishop simplified", f"{R.n_slices(lem)} slices", f"{lem['fos']:.4f}",
                         "-", f"{lem.get('evaluations', '?')} circles", "-"))
        pub = published(ctx)
        if pub.missing:
            rows.append((title, "published values", "-", "not available", "-", "-", "-"))
        for p in pub.for_slope(key):
            rows.append((title, f"published: {p.method}", "-", p.text, "-", "-", "-"))
        for lo, hi, name in pub.ranges(key):
            rows.append((title, f"published: {name}", "-", f"{lo.text} to {hi.text}", "-", "-", "-"))
    return rows


def not_bracketed_notes(ctx):
    notes = []
    for key, title, _ in SLOPES:
        fem, sph, _ = fos_inputs(ctx, key)
        for res in fem + sph:
            if not res.bracketed:
                notes.append(f"{esc(title)}, {SOLVERS[res.solver]['name']} {res.resolution_text}: "
                             f"not bracketed: {esc(res.message or 'no message')}")
    return notes


def sources_html(ctx):
    pub = published(ctx)
    if pub.missing:
        return f"Published values not available: {esc(pub.missing)}."
    items = [f"{esc(v.method)} {esc(v.text)}: {esc(v.source)}" for key, _, _ in SLOPES for v in pub.for_slope(key)]
    items += [f"{esc(name)} {esc(lo.text)} to {esc(hi.text)}: {esc(lo.source)}; {esc(hi.source)}"
              for key, _, _ in SLOPES for lo, hi, name in pub.ranges(key)]
    return ("Published values (reference_solutions/published_values.h, through slope-exact published): "
            + "; ".join(items) + ".")


def build(ctx, sec):
    sec.intro("Strength reduction c/SRF, tan&phi;/SRF with SPH and FEM; Bishop's simplified method with a "
              "circle search (LEM); published values.")
    sec.figure("srf_displacement", "Feature-point displacement against SRF (Fig. 7)",
               lambda: fig_srf_displacement(ctx))
    sec.figure("srf_histories", "SPH strength-reduction runs: displacement against time",
               lambda: fig_srf_histories(ctx))
    sec.figure("failure_surfaces", "Failure surfaces: SPH, FEM and LEM", lambda: fig_failure_surfaces(ctx))
    rows = table_rows(ctx)
    if rows:
        sec.table(["slope", "method", "resolution", "FOS", "bracket", "SRF runs", "wall (s)"], rows)
    notes = not_bracketed_notes(ctx)
    if notes:
        sec.para("; ".join(notes) + ".")
    sec.sources(sources_html(ctx))
