"""Bad scene input (DESIGN.md section 7): exit code 2, one line on stderr naming the key, and
no output directory written. Usage: check_bad_input.py SLOPE_FEM SCENES_DIR WORK_DIR
"""
import os
import shutil
import sys

from femtest import Checks, run_fem

exe, scenes, work = sys.argv[1:4]
column = os.path.join(scenes, "gravity_column.toml")
gl = os.path.join(scenes, "griffiths_lane_ex1.toml")
cases = [  # (command, scene, overrides, key the message must name)
    ("run", column, ["material.youngs_modulus = -1.0"], "material.youngs_modulus"),
    ("fos", gl, ["fem.max_iterations = 0"], "fem.max_iterations"),
    ("fos", gl, ["fem.no_such_key = 1"], "fem.no_such_key"),
    ("fos", gl, ["strength_reduction.max = 0.5"], "strength_reduction.max"),
    ("run", gl, ["fem.element_size = 50.0"], "fem.element_size"),
    ("fos", gl, ["loading.plane = 'stress'"], "loading.plane"),
    ("run", os.path.join(work, "no_such_scene.toml"), [], "<file>"),
]
c = Checks()
if os.path.isdir(work):
    shutil.rmtree(work)
for i, (cmd, scene, sets, key) in enumerate(cases):
    out = os.path.join(work, f"case{i}")
    args = [cmd, scene]
    for s in sets:
        args += ["--set", s]
    rc, so, se, _ = run_fem(exe, args, out)
    lines = [l for l in se.splitlines() if l.strip()]
    label = f"{cmd} {' '.join(sets) or os.path.basename(scene)}"
    c.check(f"{label}: exit 2", rc == 2, f"rc = {rc}")
    c.check(f"{label}: one line naming {key}", len(lines) == 1 and key in lines[0],
            f"stderr = {se.strip()!r}")
    c.check(f"{label}: nothing written", not os.path.exists(out), "")

# A plan that cannot bracket: exit 3, a message on stderr, fos.json with the run made.
import json
out = os.path.join(work, "no_bracket")
rc, so, se, _ = run_fem(exe, ["fos", gl, "--set", "strength_reduction.min = 1.6",
                              "--set", "strength_reduction.max = 2.0"], out)
c.check("plan min = 1.6 (fails): exit 3", rc == 3, f"rc = {rc}")
c.check("plan min = 1.6: message names strength_reduction.min", "strength_reduction.min" in se,
        f"stderr = {se.strip()!r}")
fos_json = os.path.join(out, "fos.json")
runs = json.load(open(fos_json))["runs"] if os.path.exists(fos_json) else []
c.check("plan min = 1.6: fos.json holds the run made", len(runs) == 1 and not runs[0]["converged"],
        f"{len(runs)} run(s)")
c.finish()
