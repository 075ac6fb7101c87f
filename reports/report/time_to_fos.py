"""Section: time to a factor of safety, SPH against FEM (benchmarks/time_to_fos.py).

Reads RESULTS_DIR/time_to_fos/time_to_fos.json (schema slope-time-to-fos/1): for each slope the
wall time of `slope-sph fos` and `slope-fem fos`, run back to back in one invocation, their FOS,
SRF run counts and errors against each solver's own converged FOS."""
import os

import matplotlib.pyplot as plt

import results as R
from .core import NotAvailable, esc

NAMES = {"griffiths_lane_ex1": "Griffiths & Lane Ex. 1", "slope_one_crack": "one-crack slope",
         "tresca_vertical_cut": "Tresca vertical cut"}


def load(ctx):
    path = os.path.join(ctx.results, "time_to_fos", "time_to_fos.json")
    j = R.load_json(path)
    if not j or j.get("schema") != "slope-time-to-fos/1":
        raise NotAvailable("RESULTS_DIR/time_to_fos/time_to_fos.json missing (run_comparison.sh runs "
                           "benchmarks/time_to_fos.py)")
    return j


def resolution(r):
    (k, v), = r["resolution"].items()
    return f"{'dx' if k.startswith('sph') else 'h'} {v:g} m"


def fig_time(j):
    cases = [r for r in j["cases"] if r.get("exit_code") == 0 and r.get("scene")]
    if not cases:
        raise NotAvailable("no case of time_to_fos.json finished")
    scenes = sorted({r["scene"] for r in cases})
    per_scene = max(len([r for r in cases if r["scene"] == s]) for s in scenes)
    fig, ax = plt.subplots(figsize=(4.0 + 1.6 * per_scene * len(scenes), 4.8))
    width = 0.8 / per_scene
    for i, scene in enumerate(scenes):
        rs = sorted((r for r in cases if r["scene"] == scene), key=lambda r: (r["solver"] != "sph", r.get("variant", "")))
        for k, r in enumerate(rs):
            x = i + (k - 0.5 * (len(rs) - 1)) * width
            col = "tab:blue" if r["solver"] == "sph" else "tab:green"
            for patch in ax.bar([x], [r["wall_time_s"]], width * 0.9, color=col, hatch="//" if r.get("variant") else None,
                                alpha=0.6 if r.get("variant") else 1.0):
                patch.set_label("bar")  # a data patch for the figure check (core.count_points)
            err = r.get("error")
            name = r["solver"].upper() + (f" {r['variant']}" if r.get("variant") else "")
            tag = f"{name}\n{resolution(r)}\nFOS {r['fos']:.4f}" + (
                f"\n({err:+.4f})" if isinstance(err, float) else "") + f"\n{r['srf_runs']} runs"
            ax.text(x, r["wall_time_s"], tag, ha="center", va="bottom", fontsize=7)
    ax.set_xticks(range(len(scenes)))
    ax.set_xticklabels([NAMES.get(s, s) for s in scenes])
    ax.set_ylabel("wall time of the search (s)")
    ax.set_ylim(0, 1.6 * max(r["wall_time_s"] for r in cases))
    ax.grid(alpha=0.3, axis="y")
    ratios = "; ".join(f"{esc(NAMES.get(s, s))}: SPH/FEM = {q:.2f}" for s, q in sorted(j["ratio_sph_over_fem"].items()))
    cap = (f"Wall time of the whole factor-of-safety search (blue SPH, green FEM; hatched: SPH variants named in "
           f"time_to_fos.json, e.g. the search before this change) on a machine of {j.get('cores')} "
           f"cores, the two commands run back to back{' (quick resolutions)' if j.get('quick') else ''}; each bar "
           "gives the resolution, the FOS with its difference from the solver's own converged FOS (the vertical cut: "
           "from its exact interval), and the SRF runs. "
           f"{ratios}.")
    return fig, cap


def build(ctx, sec):
    sec.intro("How long each solver takes to give a factor of safety within 0.01 of its own converged value "
              "(benchmarks/time_to_fos.py). The converged value of a configuration is the estimate of this "
              "campaign's own triple of it (section Convergence of the factor of safety: the Richardson "
              "extrapolation, or the finest FOS of an oscillatory triple); the vertical cut's error is its "
              "distance from the exact interval. A row without an error has no such triple. Wall times on a "
              "shared machine are noisy: the load average before and after each command is recorded.")
    try:
        j = load(ctx)
    except NotAvailable as e:
        missing = str(e)

        def unavailable():
            raise NotAvailable(missing)
        sec.figure("time_to_fos", "Time to a factor of safety", unavailable)
        return
    rows = []
    for r in j["cases"]:
        err = r.get("error")
        conv = r.get("converged_fos")
        rows.append([NAMES.get(r.get("scene"), r.get("scene") or r["case"]), r["solver"].upper(), resolution(r),
                     "-" if r.get("fos") is None else f"{r['fos']:.4f}",
                     "-" if conv is None else f"{conv:.4f}",
                     f"{err:+.4f}" if isinstance(err, float) else "-",
                     "yes" if r.get("within_tolerance") else "no",
                     r.get("srf_runs", "-"), f"{r['wall_time_s']:.1f}",
                     "-" if r.get("cpu_time_s") is None else f"{r['cpu_time_s']:.1f}",
                     "-" if r.get("load_before") is None else f"{r['load_before'][0]:.1f}"])
    sec.table(["slope", "solver", "resolution", "FOS", "converged FOS", "error", f"within {j.get('tolerance', 0.01):g}",
               "SRF runs", "wall (s)", "CPU (s)", "load"], rows)
    for s, q in sorted(j["ratio_sph_over_fem"].items()):
        ctx.quote(f"time_to_fos_ratio_{s}", q)
    sec.figure("time_to_fos", "Time to a factor of safety", lambda: fig_time(j))
