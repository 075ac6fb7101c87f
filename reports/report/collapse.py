"""Section: the collapse of the cracked slopes (paper Figs. 6 and 9), SPH strength-reduced runs."""
import os

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.colors import LogNorm

import results as R
from .common import collapse_dir, draw_outline, reference_fos, runs_at_srf, scene_of
from .core import NotAvailable, esc

# (step name, scene, paper figure)
COLLAPSES = (("one_crack", "slope_one_crack", "Fig. 6"), ("three_cracks", "slope_three_cracks", "Fig. 9"))


def collapse_srf(ctx, name, scene_name):
    """(SRF of the collapse run, where it comes from): the run's summary, else the scene file."""
    try:
        s = R.sph_summary(collapse_dir(ctx, name))
        return float(s["settings"]["srf"]), "run"
    except NotAvailable:
        sc = R.scene(R.scene_file(scene_name))
        return float(sc.get("strength_reduction", {}).get("srf", 1.0)), "scene"


def relation_to_fos(ctx, srf, key="one_crack"):
    """HTML: how the collapse SRF compares with the slope's computed FOS, or that it has none."""
    ref_fos = reference_fos(ctx, key)
    if ref_fos is None:
        return "no factor of safety computed for this slope"
    fos, where = ref_fos
    word = "above" if srf > fos else "at or below"
    return f"{word} the computed FOS, {fos:.3f} by {where}"


def intro(ctx):
    parts = []
    for name, scene_name, _ in COLLAPSES:
        srf, src = collapse_srf(ctx, name, scene_name)
        ctx.quote(f"{name}_collapse_srf", srf)
        rel = relation_to_fos(ctx, srf, name)
        parts.append(f"{name.replace('_', ' ')}: SRF {srf:g}"
                     + (" (scene value; no run)" if src == "scene" else "")
                     + (f", {rel}" if rel else ""))
    text = ("SPH runs strength-reduced (the scenes' <code>strength_reduction.srf</code>, after a geostatic "
            "stage at full strength) to show the failure process: " + "; ".join(parts) + ".")
    at_one = runs_at_srf(ctx, "one_crack", 1.0)
    if at_one:
        stable = [s for s, v in at_one if v == "stable"]
        if len(stable) == len(at_one):
            text += (f" At the paper's strength (SRF 1) the one-crack slope stands in every "
                     f"strength-reduction run at SRF 1 ({', '.join(sorted(set(stable)))}).")
        else:
            failed = sorted(set(s for s, v in at_one if v != "stable"))
            text += f" At the paper's strength (SRF 1) the one-crack slope fails in the {', '.join(failed)} run."
    return text


def fig_collapse(ctx, name, paper_fig):
    d = collapse_dir(ctx, name)
    s = R.sph_summary(d)
    sc = scene_of(d, s)
    t_geo = float(sc["sph"].get("geostatic_time", 0.0))
    snaps = [sn for sn in R.read_snapshots(os.path.join(d, "fields.h5")) if sn[0] > t_geo - 1e-9]
    if len(snaps) < 2:
        raise NotAvailable(f"{os.path.basename(d)}: fewer than two snapshots after the geostatic stage")
    pick = sorted(set(np.linspace(0, len(snaps) - 1, min(4, len(snaps))).round().astype(int)))
    snaps = [snaps[i] for i in pick]
    n = len(snaps)
    poly = np.array(sc["geometry"]["polygon"])
    xmax = max(np.max(f["x"]) for _, f in snaps) + 0.1
    ymax = float(poly[:, 1].max()) + 0.2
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
            ax.set_ylim(-0.1, ymax)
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
    ctx.quote(f"{name}_events", ev)
    srf = s["settings"]["srf"]
    rel = relation_to_fos(ctx, srf, name)
    cap = (f"Analogue of the paper's {paper_fig}: SPH, dx = {s['settings']['dx']:g} m "
           f"({s['particles']['real']} particles), geostatic stage {t_geo:g} s at full strength, then "
           f"SRF = {srf:g} ({rel}), {s['wall_time_s']:.0f} s wall. Events: {esc(evs) or 'none recorded'}. "
           "Particles at their current positions; the dashed line is the initial slope.")
    return fig, cap


def build(ctx, sec):
    sec.intro(intro(ctx))
    titles = {"one_crack": "One pre-crack", "three_cracks": "Three pre-cracks"}
    for name, _, paper_fig in COLLAPSES:
        sec.figure(f"collapse_{name}", f"{titles[name]}: plastic strain and speed ({paper_fig})",
                   lambda name=name, paper_fig=paper_fig: fig_collapse(ctx, name, paper_fig))
