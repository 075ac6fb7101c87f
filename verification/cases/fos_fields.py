#!/usr/bin/env python3
"""`slope-sph fos --fields` writes the final state of every SRF run, and what it writes is that state.

Usage: fos_fields.py SLOPE_SPH SCENE WORKDIR [slope-sph fos options...]

1. The search with --fields (two runs at a time, so that two runs' snapshots are written after
   one batch): every run record names runs/srf_<SRF>/fields.xdmf, next to it a
   fields.h5 of one snapshot; runs/geostatic/fields.h5 holds the geostatic state.
2. Each run's snapshot is its final state: its time is the geostatic time plus the run's
   simulated time, and one real particle has moved, from the geostatic state, by exactly the
   record's final_displacement of the feature point (to 1e-12 m).
3. The same search without --fields writes no runs/ directory and the same runs (SRF, verdict,
   displacement).
4. reports/plot_srf_run.py draws the last run's mechanism from them.
Prints what it compared; exits 1 on the first mismatch.
"""
import json
import os
import shutil
import subprocess
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "reports"))
import results  # noqa: E402


def fail(msg):
    print("FAIL:", msg)
    sys.exit(1)


def search(exe, scene, out, extra):
    shutil.rmtree(out, ignore_errors=True)
    cmd = [exe, "fos", scene, "--out", out, "--quiet", "--parallel", "2"] + extra
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        fail(f"{' '.join(cmd)} exited {p.returncode}: {p.stderr.strip()}")
    with open(os.path.join(out, "fos.json")) as f:
        return json.load(f)


def main():
    exe, scene, work = sys.argv[1:4]
    extra = sys.argv[4:]
    with_fields = search(exe, scene, os.path.join(work, "with"), extra + ["--fields"])
    without = search(exe, scene, os.path.join(work, "without"), extra)

    base = os.path.join(work, "with")
    geo_h5 = os.path.join(base, "runs", "geostatic", "fields.h5")
    if not os.path.isfile(geo_h5):
        fail(f"{geo_h5} missing")
    t_geo, geo = results.read_snapshots(geo_h5)[-1]
    runs = with_fields["runs"]
    for r in runs:
        if "fields" not in r:
            fail(f"run at SRF {r['srf']} has no 'fields'")
        xdmf = os.path.join(base, r["fields"])
        h5 = os.path.join(os.path.dirname(xdmf), "fields.h5")
        if not (os.path.isfile(xdmf) and os.path.isfile(h5)):
            fail(f"{xdmf} or {h5} missing")
        snaps = results.read_snapshots(h5)
        if len(snaps) != 1:
            fail(f"{h5}: {len(snaps)} snapshots, expected 1")
        t, f = snaps[0]
        if abs(t - (t_geo + r["simulated_time"])) > 1e-9:
            fail(f"{h5}: time {t}, expected {t_geo} + {r['simulated_time']}")
        at = results.index_by_id(geo["id"], f["id"])
        dx, dy = f["x"] - geo["x"][at], f["y"] - geo["y"][at]
        want = r["final_displacement"]
        err = np.hypot(dx - want[0], dy - want[1]).min()
        if err > 1e-12:
            fail(f"{h5}: no particle moved by the record's final_displacement {want} (nearest off by {err:.3e} m)")
        print(f"SRF {r['srf']:.4f} ({'failed' if r['failed'] else 'stable'}): snapshot at t = {t:.4f} s, "
              f"{len(f['x'])} real particles, feature displacement matched to {err:.1e} m")
    if os.path.exists(os.path.join(work, "without", "runs")):
        fail("the search without --fields wrote runs/")
    key = [(r["srf"], r["failed"], r["normalised_displacement"]) for r in runs]
    if key != [(r["srf"], r["failed"], r["normalised_displacement"]) for r in without["runs"]]:
        fail("the searches with and without --fields differ in their runs")
    print(f"{len(runs)} runs, the same with and without --fields; FOS {with_fields['fos']}")

    png = os.path.join(work, "mechanism.png")
    plot = os.path.join(HERE, "..", "..", "reports", "plot_srf_run.py")
    p = subprocess.run([sys.executable, plot, base, str(runs[-1]["srf"]), "--out", png], capture_output=True, text=True)
    if p.returncode != 0 or not os.path.getsize(png):
        fail(f"plot_srf_run.py exited {p.returncode}: {p.stderr.strip()}")
    print(p.stdout.strip().splitlines()[0])
    print("PASS")


if __name__ == "__main__":
    main()
