"""Griffiths & Lane (1999) Example 1: FOS by strength reduction on a mesh close to theirs
(verification/scenes/griffiths_lane_ex1.toml, h = 1 m).

Published: FE 1.4 (stable at 1.35, failed at 1.40); Bishop & Morgenstern 1.380; FE results
1.36-1.42 on common meshes. Tolerance: the issue's band [1.33, 1.42], i.e. the published FE
spread widened by the bisection tolerance (0.01). The wall time is printed (the issue asks for
under a minute on a 2-core machine); it is not a pass/fail check: a test must not fail
because a machine is slow or busy.
Usage: check_griffiths_lane.py SLOPE_FEM SCENES_DIR WORK_DIR
"""
import os
import sys

from femtest import Checks, load, run_fem

exe, scenes, work = sys.argv[1:4]
c = Checks()
rc, so, se, wall = run_fem(exe, ["fos", os.path.join(scenes, "griffiths_lane_ex1.toml")], work)
c.check("exit code", rc == 0, f"rc = {rc} {se.strip()}")
if rc == 0:
    r = load(os.path.join(work, "fos.json"))
    print(f"mesh: {r['mesh']['cells']} cells, {r['mesh']['dofs']} dofs, h = {r['mesh']['element_size']} m")
    for run in sorted(r["runs"], key=lambda x: x["srf"]):
        print(f"  SRF {run['srf']:.4f}: {'stable' if run['converged'] else 'FAILED'}, "
              f"{run['iterations']} it, |u| = {run['feature_displacement_norm']:.4e} m, "
              f"E|u|/(gamma H^2) = {run['normalised_displacement']:.3f}, jump = {run['displacement_jump']}, "
              f"{run['wall_time_s']:.2f} s")
    fos, (lo, hi) = r["fos"], r["bracket"]
    c.check("FOS in [1.33, 1.42]", 1.33 <= fos <= 1.42, f"measured {fos:.4f} bracket [{lo:.4f}, {hi:.4f}]")
    c.check("bracket width <= tolerance", hi - lo <= r["plan"]["tolerance"] + 1e-12,
            f"{hi - lo:.4f} <= {r['plan']['tolerance']}")
    d = r["displacement_signal"]
    print(f"displacement-jump signal (factor {d['jump_factor']}): bracket {d['bracket']}")
    c.check("failure surface has points", len(r.get("failure_surface", {}).get("points", [])) >= 5,
            f"{len(r.get('failure_surface', {}).get('points', []))} points")
    print(f"wall time {wall:.1f} s, {r['n_runs']} SRF runs, "
          f"{r['total_newton_iterations']} Newton iterations")
c.finish()
