#!/usr/bin/env python3
"""Stress test of numerical stability: large-deformation runs that must stay inside their walls.

Usage: stability_suite.py SLOPE_SPH OUT_DIR [--level quick|full] [--only NAME ...]

Every case is a `slope-sph run` of a scene in verification/stability/scenes, or of
verification/scenes/slope_three_cracks.toml (with --set overrides), run to its end time on 1 thread and, where the case says so, again on 2 threads.
Each run must:
  - complete (exit 0, status "completed": no divergence, no non-finite value);
  - leave no real particle on the far side of a wall (summary.json stability.wall_crossings);
  - keep its energy balance: E = E_kin + E_pot + E_el may only be dissipated, so
    max_t (E(t) - E(t0)) / (m g H) <= ENERGY_TOL (stability.max_energy_drift; the
    symplectic step's own error is far below it, an instability feeding on the walls
    creates energy of the order of the released potential energy, 0.1-0.2 of m g H here);
  - end at rest: final kinetic energy below REST_TOL of m g H;
  - on 1 and 2 threads: the same deposit, bit for bit (the solver's loops are gathers).
It prints one table row per case and writes OUT_DIR/stability.json (the report's Stability
section reads it). Exit status 1 if any case fails.
"""
import argparse
import json
import math
import os
import subprocess
import sys
import time

import h5py
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
SCENES = os.path.join(HERE, "scenes")
ENERGY_TOL = 0.01
REST_TOL = 1e-4

# name, scene, --set overrides, threads to compare ([1] or [1, 2])
COLUMN = "granular_column_a05.toml"
# The paper's three-crack slope with its plastic factor, at dx 0.16 m for 10 s (the collapse
# ends by 3 s): cracked particles pressed against the floor once took up seven times their
# energy and left the floor's far end at t = 8.3 s (docs/collapse.md).
THREE_CRACKS = os.path.join("..", "..", "scenes", "slope_three_cracks.toml")  # relative to SCENES
THREE_CRACKS_SETS = ['sph.dx = 0.16', 'sph.end_time = 10.0', 'sph.output_interval = 0.5']
QUICK_DX = 'sph.dx = 0.005'
CASES = {
    "quick": [
        ("column a=0.5", COLUMN, [QUICK_DX], [1, 2]),
        ("column a=0.5 wendland_c2", COLUMN, [QUICK_DX, 'sph.kernel = "wendland_c2"'], [1]),
        ("column a=0.5 uncorrected", COLUMN, [QUICK_DX, 'sph.kernel_correction = "none"'], [1]),
        ("column a=0.5 untreated walls", COLUMN, [QUICK_DX, 'sph.boundary_treatment = "untreated"'], [1]),
        ("column a=2", "granular_column_a2.toml", ['sph.dx = 0.005'], [1]),
        ("cohesive slope SRF 2.0", "cohesive_slope_flow.toml", ['sph.dx = 1.0'], [1, 2]),
        ("impact 14 m/s", "confined_impact.toml",
         ['sph.dx = 0.008', 'loading.initial_velocity = [-10.0, -10.0]'], [1]),
        ("impact 28 m/s alpha 1", "confined_impact.toml",
         ['sph.dx = 0.008', 'sph.viscosity_alpha = 1.0'], [1, 2]),
        ("three cracks, plastic factor", THREE_CRACKS, THREE_CRACKS_SETS, [1, 2]),
    ],
    "full": [
        ("column a=0.5", COLUMN, [], [1, 2]),
        ("column a=0.5 uncorrected", COLUMN, ['sph.kernel_correction = "none"'], [1]),
        ("column a=0.5 wendland_c2", COLUMN, ['sph.kernel = "wendland_c2"'], [1]),
        ("column a=0.5 untreated walls", COLUMN, ['sph.boundary_treatment = "untreated"'], [1]),
        ("column a=1", "granular_column_a1.toml", [], [1]),
        ("column a=2", "granular_column_a2.toml", [], [1]),
        ("column a=4", "granular_column_a4.toml", [], [1]),
        ("cohesive slope SRF 2.0", "cohesive_slope_flow.toml", [], [1, 2]),
        ("impact 14 m/s", "confined_impact.toml", ['loading.initial_velocity = [-10.0, -10.0]'], [1]),
        ("impact 28 m/s alpha 1", "confined_impact.toml", ['sph.viscosity_alpha = 1.0'], [1, 2]),
        ("three cracks, plastic factor", THREE_CRACKS, THREE_CRACKS_SETS, [1, 2]),
    ],
}


def run(binary, scene, sets, out, threads):
    cmd = [binary, "run", os.path.join(SCENES, scene), "--out", out, "--quiet", "--threads", str(threads)]
    for s in sets:
        cmd += ["--set", s]
    start = time.time()
    proc = subprocess.run(cmd, capture_output=True, text=True)
    wall = time.time() - start
    summary = None
    path = os.path.join(out, "summary.json")
    if os.path.exists(path):
        with open(path) as f:
            summary = json.load(f)
    return proc, summary, wall


def final_positions(out):
    """(id-sorted x, y) of the last snapshot's real particles."""
    with h5py.File(os.path.join(out, "fields.h5"), "r") as f:
        last = sorted(k for k in f.keys() if k.startswith("snapshot_"))[-1]
        g = f[last]
        order = np.argsort(g["id"][:])
        return g["x"][:][order], g["y"][:][order]


def deposit(x, y, dx):
    """Run-out (largest x) and height at the wall (highest particle within dx of x = 0)."""
    near = x < dx
    return float(x.max()), float(y[near].max()) if near.any() else 0.0


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("binary")
    ap.add_argument("out")
    ap.add_argument("--level", choices=sorted(CASES), default="quick")
    ap.add_argument("--only", nargs="*", help="case names to run (default: all of the level)")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    rows, failures = [], []
    print(f"{'case':32s} {'steps':>7s} {'wall s':>7s} {'run-out m':>9s} {'h wall m':>8s} "
          f"{'E drift max':>11s} {'E final':>8s} {'contacts':>9s} {'depth dx':>9s} {'crossed':>7s}  outcome")
    for name, scene, sets, threads in CASES[a.level]:
        if a.only and name not in a.only:
            continue
        tag = name.replace(" ", "_").replace("=", "").replace(".", "")
        results = []
        problems = []
        for t in threads:
            out = os.path.join(a.out, f"{tag}_t{t}")
            proc, s, wall = run(a.binary, scene, sets, out, t)
            results.append((t, out, proc, s, wall))
            if proc.returncode != 0 or s is None or s.get("status") != "completed":
                msg = (s or {}).get("message") or proc.stderr.strip().splitlines()[-1:] or ["no summary"]
                problems.append(f"{t} thread(s): exit {proc.returncode}: {msg}")
        t1, out1, _, s1, wall1 = results[0]
        row = {"case": name, "scene": scene, "set": sets, "threads": threads}
        if s1 is not None and "stability" in s1:
            st = s1["stability"]
            dx = s1["settings"]["dx"]
            ke = s1["final"]["kinetic_energy"]
            scale = st["energy_scale_J_per_m"]
            row.update({"steps": s1["steps"], "wall_time_s": wall1, "dx": dx,
                        "max_energy_drift": st["max_energy_drift"],
                        "final_energy_drift": st["final_energy_drift"],
                        "final_kinetic_energy_rel": ke / scale if scale > 0 else math.inf,
                        "wall_contacts": st["wall_contacts"],
                        "max_contact_depth_dx": st["max_contact_depth_dx"],
                        "wall_crossings": st["wall_crossings"],
                        "status": s1["status"]})
            if st["wall_crossings"] != 0:
                problems.append(f"{st['wall_crossings']} particle(s) crossed a wall")
            if not st["max_energy_drift"] <= ENERGY_TOL:
                problems.append(f"energy drift {st['max_energy_drift']:.3g} > {ENERGY_TOL}")
            if s1["status"] == "completed" and not row["final_kinetic_energy_rel"] <= REST_TOL:
                problems.append(f"not at rest: E_kin/(m g H) = {row['final_kinetic_energy_rel']:.3g} > {REST_TOL}")
            if s1["status"] == "completed":
                x, y = final_positions(out1)
                row["run_out_m"], row["height_at_wall_m"] = deposit(x, y, dx)
                for t, out, proc, s, _ in results[1:]:
                    if s is None or s.get("status") != "completed":
                        continue
                    xt, yt = final_positions(out)
                    diff = float(max(np.abs(xt - x).max(), np.abs(yt - y).max()))
                    row[f"deposit_difference_{t}_threads_m"] = diff
                    if diff != 0.0:
                        problems.append(f"deposit on {t} threads differs by {diff:.3g} m")
        else:
            problems.append("no stability record")
        row["outcome"] = "PASS" if not problems else "FAIL: " + "; ".join(problems)
        rows.append(row)
        if problems:
            failures.append(name)
        print(f"{name:32s} {row.get('steps', 0):7d} {row.get('wall_time_s', 0):7.1f} "
              f"{row.get('run_out_m', math.nan):9.4f} {row.get('height_at_wall_m', math.nan):8.4f} "
              f"{row.get('max_energy_drift', math.nan):11.3g} {row.get('final_energy_drift', math.nan):8.3f} "
              f"{row.get('wall_contacts', 0):9d} {row.get('max_contact_depth_dx', math.nan):9.2g} "
              f"{row.get('wall_crossings', -1):7d}  {row['outcome']}", flush=True)
    record = {"schema": "slope-sph-stability/1", "level": a.level, "energy_tolerance": ENERGY_TOL,
              "rest_tolerance": REST_TOL, "cases": rows,
              "verdict": "PASS" if not failures else "FAIL"}
    with open(os.path.join(a.out, "stability.json"), "w") as f:
        json.dump(record, f, indent=2)
    print(f"stability suite ({a.level}): {len(rows) - len(failures)} of {len(rows)} cases pass")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
