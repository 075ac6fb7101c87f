#!/usr/bin/env python3
"""Plot the mechanism of one SPH strength-reduction run: its final equivalent plastic strain and
displacement, on the particles' initial positions.

The fields come from `slope-sph fos --fields` (DIR/runs/srf_<SRF>/fields.h5, one snapshot: the
run's final state). Usage:

    plot_srf_run.py FOS_DIR SRF [--out FILE.png] [--window x0 x1 y0 y1]

Top: eps_p (logarithmic, from 1e-5); bottom: |u| of the run, since the geostatic state
(runs/geostatic/, written by the same search): the displacement field the mechanism moves.
With --window only the particles inside it are drawn (e.g. the toe corner). Prints the largest
eps_p and |u| and where they are.
"""
import argparse
import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import results  # noqa: E402


def run_record(fos_dir, srf):
    """The fos.json record of the run at SRF (the nearest within 5e-5), or exit with a message."""
    path = os.path.join(fos_dir, "fos.json")
    with open(path) as f:
        runs = json.load(f)["runs"]
    best = min(runs, key=lambda r: abs(r["srf"] - srf), default=None)
    if best is None or abs(best["srf"] - srf) > 5e-5:
        tried = ", ".join("%.4f" % r["srf"] for r in runs)
        sys.exit(f"plot_srf_run.py: {path}: no run at SRF {srf} (runs: {tried})")
    if "fields" not in best:
        sys.exit(f"plot_srf_run.py: {path}: the run at SRF {srf} has no fields (run the search with --fields)")
    return best


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("fos_dir")
    ap.add_argument("srf", type=float)
    ap.add_argument("--out", help="PNG file (default: FOS_DIR/runs/srf_<SRF>/mechanism.png)")
    ap.add_argument("--window", type=float, nargs=4, metavar=("X0", "X1", "Y0", "Y1"))
    a = ap.parse_args()

    run = run_record(a.fos_dir, a.srf)
    h5 = os.path.join(a.fos_dir, os.path.dirname(run["fields"]), "fields.h5")
    time, f = results.read_snapshots(h5)[-1]
    # The run's own displacement: less that of the geostatic state, particle by particle (id).
    _, g = results.read_snapshots(os.path.join(a.fos_dir, "runs", "geostatic", "fields.h5"))[-1]
    at = results.index_by_id(g["id"], f["id"])
    x0, y0, eps = f["x0"], f["y0"], f["eps_p"]
    u = np.hypot(f["ux"] - g["ux"][at], f["uy"] - g["uy"][at])
    keep = np.ones_like(x0, dtype=bool)
    if a.window:
        keep = (x0 >= a.window[0]) & (x0 <= a.window[1]) & (y0 >= a.window[2]) & (y0 <= a.window[3])
    i, j = int(np.argmax(np.where(keep, eps, -1))), int(np.argmax(np.where(keep, u, -1)))
    verdict = "failed" if run["failed"] else "stable"
    print(f"SRF {run['srf']:.4f} ({verdict}, {run.get('reason', '')}), t = {time:.4f} s, {keep.sum()} particles: "
          f"eps_p max {eps[i]:.3e} at ({x0[i]:.4f}, {y0[i]:.4f}), |u| max {u[j]:.3e} m at ({x0[j]:.4f}, {y0[j]:.4f})")

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.colors import LogNorm

    xs, ys = np.ptp(x0[keep]) or 1.0, np.ptp(y0[keep]) or 1.0
    fig, axes = plt.subplots(2, 1, figsize=(8, 1.2 + 2 * 6.5 * min(1.0, ys / xs)), sharex=True)
    size = max(0.5, 4e4 / max(1, keep.sum()))
    s0 = axes[0].scatter(x0[keep], y0[keep], c=np.maximum(eps[keep], 1e-5), s=size, cmap="magma_r",
                         norm=LogNorm(vmin=1e-5, vmax=max(1e-4, eps[keep].max())), linewidths=0)
    fig.colorbar(s0, ax=axes[0], label="equivalent plastic strain")
    s1 = axes[1].scatter(x0[keep], y0[keep], c=u[keep] * 1e3, s=size, cmap="viridis", linewidths=0)
    fig.colorbar(s1, ax=axes[1], label="|u| (mm)")
    for ax, title in zip(axes, ("eps_p", "|u|")):
        ax.set_aspect("equal")
        ax.set_ylabel("y (m)")
        ax.set_title(f"{title}, SRF {run['srf']:.4f}: {verdict}")
    axes[1].set_xlabel("x (m), initial position")
    out = a.out or os.path.join(os.path.dirname(h5), "mechanism.png")
    fig.tight_layout()
    fig.savefig(out, dpi=130)
    print(out)


if __name__ == "__main__":
    main()
