"""Mesh refinement of the Griffiths & Lane Example 1 FOS: h = 2, 1, 0.5 m (label full).

Prints the table that docs/fem_reference.md records. Checks: every FOS in the published FE band
widened by the bisection tolerance, [1.33, 1.45] (the coarse 2 m mesh is coarser than any of
theirs, so 0.03 above their 1.42 is allowed), and the FOS does not rise by more than the
bisection tolerance from one mesh to the next finer one (the published results drift down).
Usage: check_refinement.py SLOPE_FEM SCENES_DIR WORK_DIR
"""
import os
import sys

from femtest import Checks, load, run_fem

exe, scenes, work = sys.argv[1:4]
scene = os.path.join(scenes, "griffiths_lane_ex1.toml")
c = Checks()
rows = []
for h in [2.0, 1.0, 0.5]:
    out = os.path.join(work, f"h{h}")
    rc, so, se, wall = run_fem(exe, ["fos", scene, "--set", f"fem.element_size = {h}"], out)
    c.check(f"h = {h}: exit code", rc == 0, f"rc = {rc} {se.strip()}")
    if rc != 0:
        continue
    r = load(os.path.join(out, "fos.json"))
    rows.append((h, r["mesh"]["cells"], r["mesh"]["dofs"], r["fos"], r["bracket"], r["n_runs"],
                 r["total_newton_iterations"], wall, r["displacement_signal"]["bracket"]))
print("| h (m) | cells | dofs | FOS | bracket | SRF runs | Newton it. | wall (s) | jump bracket |")
print("|---|---|---|---|---|---|---|---|---|")
for h, cells, dofs, fos, br, n, it, wall, jb in rows:
    print(f"| {h} | {cells} | {dofs} | {fos:.4f} | [{br[0]:.4f}, {br[1]:.4f}] | {n} | {it} | {wall:.1f} | {jb} |")
for h, cells, dofs, fos, br, n, it, wall, jb in rows:
    c.check(f"h = {h}: FOS in [1.33, 1.45]", 1.33 <= fos <= 1.45, f"measured {fos:.4f}")
for a, b in zip(rows, rows[1:]):
    c.check(f"FOS(h={b[0]}) <= FOS(h={a[0]}) + 0.01", b[3] <= a[3] + 0.01, f"{b[3]:.4f} vs {a[3]:.4f}")
c.finish()
