"""Elastic gravity column (verification/scenes/gravity_column*.toml) on the scene's own mesh.

Exact: sigma_yy = -rho g (H - y), sigma_xx = K0 sigma_yy, K0 = nu/(1-nu) (plane strain) or nu
(plane stress). Quadratic elements reproduce the linear stress field exactly in theory, so the
relative L2 errors at the Gauss points are round-off; the tolerance 0.5% is the issue's
acceptance bound, far above round-off and far below what a wrong K0 (> 40%), a wrong sign or a
wrong weight (100%) or a missing roller (sigma_xx would differ by tens of %) would give.
Usage: check_gravity_column.py SLOPE_FEM SCENES_DIR WORK_DIR
"""
import os
import sys

from femtest import Checks, load, run_fem

exe, scenes, work = sys.argv[1:4]
c = Checks()
for scene in ["gravity_column.toml", "gravity_column_plane_stress.toml"]:
    path = os.path.join(scenes, scene)
    if not os.path.exists(path):
        c.check(f"{scene} exists", scene != "gravity_column.toml", "missing")
        continue
    out = os.path.join(work, scene[:-5])
    rc, so, se, wall = run_fem(exe, ["run", path], out)
    c.check(f"{scene}: exit code", rc == 0, f"rc = {rc} {se.strip()}")
    if rc != 0:
        continue
    s = load(os.path.join(out, "summary.json"))
    v = s["verification"]
    print(f"{scene}: mesh {s['mesh']['cells']} cells, h = {s['mesh']['element_size']} m, "
          f"{s['mesh']['dofs']} dofs, K0 = {v['k0']:.6f}, {s['run']['iterations']} Newton iterations, {wall:.2f} s")
    for key in ["sigma_yy_rel_l2", "sigma_xx_rel_l2"]:
        c.check(f"{scene}: {key}", v[key] <= 5e-3, f"measured {v[key]:.3e}  tol 5.0e-03")
    c.check(f"{scene}: solution.vtu written", os.path.getsize(os.path.join(out, "solution.vtu")) > 0, "")
c.finish()
