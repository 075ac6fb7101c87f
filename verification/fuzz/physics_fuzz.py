#!/usr/bin/env python3
"""Physics fuzz: random scenes within the accepted input ranges, stepped a bounded number of steps.

Usage: physics_fuzz.py SLOPE_SPH OUT_DIR [--budget SECONDS] [--seed N] [--max-runs N]

Each scene is drawn at random (seeded, so a failing draw can be replayed with its seed):
  geometry   a column or a slope (trapezoid) of size 0.1-20 m, with a fixed floor (a run-out
             beyond the toe of 0-2 widths) and a fixed, free-slip or no left wall;
  material   elastic or Drucker-Prager (both fits), E 1e6-1e9 Pa, nu 0-0.45, rho 1000-3000,
             c 0-1e5 Pa (scaled with the size), phi 0-45 deg, psi 0-phi;
  SPH        dx for 200-3000 particles, h/dx 1.05-2.0, either kernel, either correction,
             treated or untreated walls, the plastic factor on or off, cfl 0.05-1.0, a
             geostatic stage or none, a release velocity of up to 0.3 of the P-wave speed;
  length     end_time for 300-2000 steps of the initial CFL step.
The scene file records its draw. Every run must either complete (exit 0) or stop with the
documented divergence message (exit 4, "diverged at t = ..."); it must never crash (a signal,
exit 139, any other code) and, when it completes, leave no particle beyond a wall
(summary.json stability.wall_crossings == 0). Runs go on until the wall-time budget is spent.
It prints one line per run and the counts of outcomes, writes OUT_DIR/physics_fuzz.json, and
exits 1 if any run broke a rule (the failing scenes stay in OUT_DIR/failures).
"""
import argparse
import json
import math
import os
import random
import shutil
import subprocess
import sys
import time


def draw(rng, index):
    size = 10 ** rng.uniform(-1, math.log10(20))  # m
    slope = rng.random() < 0.5
    width = size * rng.uniform(0.5, 2.0)
    height = size
    if slope:
        crest = width * rng.uniform(0.2, 0.7)
        polygon = [[0.0, 0.0], [width, 0.0], [crest, height], [0.0, height]]
    else:
        polygon = [[0.0, 0.0], [width, 0.0], [width, height], [0.0, height]]
    area = width * height - (0.5 * (width - crest) * height if slope else 0.0)
    n_target = rng.uniform(200, 3000)
    dx = math.sqrt(area / n_target)
    dx = min(dx, 0.25 * min(width, height))
    walls = [{"name": "floor", "type": "fixed", "from": [0.0, 0.0], "to": [width, 0.0],
              "extend": [0.0, round(width * rng.uniform(0.0, 2.0), 6)]}]
    left = rng.choice(["fixed", "free_slip", None])
    if left:
        walls.append({"name": "left", "type": left, "from": [0.0, 0.0], "to": [0.0, height]})
    elastic = rng.random() < 0.25
    E = 10 ** rng.uniform(6, 9)
    nu = rng.uniform(0.0, 0.45)
    rho = rng.uniform(1000, 3000)
    phi = rng.uniform(0.0, 45.0)
    psi = rng.uniform(0.0, phi) if rng.random() < 0.5 else 0.0
    fit = "plane_strain_psi0" if psi == 0.0 and rng.random() < 0.5 else "eq14"
    cohesion = rng.choice([0.0, rng.uniform(0, 1) * rho * 9.81 * height * 0.5])
    cp = math.sqrt(E * (1 - nu) / ((1 + nu) * (1 - 2 * nu)) / rho)
    cfl = rng.uniform(0.05, 1.0)
    h_over_dx = rng.uniform(1.05, 2.0)
    v0 = [0.0, 0.0]
    if rng.random() < 0.3:
        speed = rng.uniform(0.0, 0.3) * cp
        angle = rng.uniform(0, 2 * math.pi)
        v0 = [speed * math.cos(angle), speed * math.sin(angle)]
    dt0 = cfl * h_over_dx * dx / (cp + math.hypot(*v0))
    steps = rng.randint(300, 2000)
    geostatic = rng.random() < 0.3
    end_time = steps * dt0
    sph = {
        "dx": dx, "h_over_dx": h_over_dx,
        "kernel": rng.choice(["cubic_spline", "wendland_c2"]),
        "kernel_correction": rng.choice(["none", "bonet_lok"]),
        "boundary_treatment": rng.choice(["treated", "untreated"]),
        "plastic_factor": rng.random() < 0.5,
        "cfl": cfl,
        "geostatic_time": 0.5 * end_time if geostatic else 0.0,
        "end_time": end_time,
        "output_interval": 0.0,
    }
    lines = [f"# physics fuzz draw {index}", "[scene]", f'name = "fuzz_{index}"', "[geometry]",
             f"polygon = {json.dumps(polygon)}"]
    for w in walls:
        lines += ["[[wall]]"] + [f"{k} = {json.dumps(v)}" for k, v in w.items()]
    lines += ["[loading]", "gravity = [0.0, -9.81]", f"initial_velocity = {json.dumps(v0)}",
              f'plane = "{rng.choice(["strain", "stress"])}"', "[material]"]
    if elastic:
        lines += ['model = "elastic"']
    else:
        lines += ['model = "drucker_prager"', f"cohesion = {cohesion!r}", f"friction_angle = {phi!r}",
                  f"dilatancy_angle = {psi!r}", f'mc_fit = "{fit}"']
    lines += [f"density = {rho!r}", f"youngs_modulus = {E!r}", f"poisson_ratio = {nu!r}", "[sph]"]
    for k, v in sph.items():
        lines.append(f"{k} = {json.dumps(v)}")
    return "\n".join(lines) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("binary")
    ap.add_argument("out")
    ap.add_argument("--budget", type=float, default=60.0, help="wall seconds (default 60)")
    ap.add_argument("--seed", type=int, default=20261223)
    ap.add_argument("--max-runs", type=int, default=100000)
    a = ap.parse_args()
    os.makedirs(os.path.join(a.out, "failures"), exist_ok=True)
    rng = random.Random(a.seed)
    counts = {"completed": 0, "diverged (exit 4)": 0, "broken": 0}
    runs = []
    start = time.time()
    index = 0
    while time.time() - start < a.budget and index < a.max_runs:
        text = draw(rng, index)
        scene = os.path.join(a.out, "scene.toml")
        with open(scene, "w") as f:
            f.write(text)
        out = os.path.join(a.out, "run")
        shutil.rmtree(out, ignore_errors=True)
        t0 = time.time()
        p = subprocess.run([a.binary, "run", scene, "--out", out, "--quiet", "--no-fields",
                            "--threads", "1"], capture_output=True, text=True)
        wall = time.time() - t0
        summary = None
        try:
            with open(os.path.join(out, "summary.json")) as f:
                summary = json.load(f)
        except (OSError, ValueError):
            pass
        err = p.stderr.strip().splitlines()
        problem = None
        if p.returncode == 0:
            outcome = "completed"
            crossings = (summary or {}).get("stability", {}).get("wall_crossings")
            if crossings != 0:
                problem = f"completed with wall_crossings = {crossings}"
        elif p.returncode == 4 and any(l.startswith("slope-sph: diverged at t = ") for l in err):
            outcome = "diverged (exit 4)"
        else:
            outcome = "broken"
            problem = f"exit {p.returncode}: {err[-1] if err else 'no message'}"
        if problem:
            outcome = "broken"
            shutil.copy(scene, os.path.join(a.out, "failures", f"fuzz_{index}.toml"))
        counts[outcome] += 1
        runs.append({"index": index, "outcome": outcome, "problem": problem, "exit": p.returncode,
                     "steps": (summary or {}).get("steps"), "wall_s": round(wall, 2),
                     "message": (summary or {}).get("message")})
        print(f"run {index:4d}: {outcome:18s} steps {str((summary or {}).get('steps')):>6s} "
              f"{wall:6.2f} s  {problem or (summary or {}).get('message') or ''}", flush=True)
        index += 1
    record = {"schema": "slope-sph-physics-fuzz/1", "seed": a.seed, "budget_s": a.budget,
              "runs": len(runs), "counts": counts, "details": runs}
    with open(os.path.join(a.out, "physics_fuzz.json"), "w") as f:
        json.dump(record, f, indent=2)
    print(f"physics fuzz: {len(runs)} runs in {time.time() - start:.0f} s (seed {a.seed}): " +
          ", ".join(f"{k} {v}" for k, v in counts.items()))
    return 1 if counts["broken"] else 0


if __name__ == "__main__":
    sys.exit(main())
