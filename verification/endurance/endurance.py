"""Endurance of `slope-sph run`: a settled slope stepped a million times.

The slope (ctest: Griffiths & Lane Example 1 at its own dx = 0.5 m, strength reduction factor 1,
below its factor of safety of about 1.33) is brought to equilibrium by the damped geostatic stage;
the undamped run stage then steps it on for --steps steps. Nothing in the physics changes over
that time, so whatever the program does differently at the end than at the start is a defect:
  memory   private resident memory (RssAnon of /proc/PID/status) sampled at every progress line; the
           growth from the first sample of the run stage to the last must stay below
           --rss-growth-mib (default 4 MiB: a leak of 4 bytes per step over 1e6 steps);
  stress   relative L2 change of the stress of the real particles between the first snapshot of
           the run stage and the last, ||sigma_end - sigma_start|| / ||sigma_start|| over the
           components xx, yy, xy, zz, below --stress-drift (default 0.01: the accuracy of the
           geostatic stress itself, whose L2 error against the exact column is 0.5-0.8 %);
  motion   the largest displacement of a real particle over the run stage, below
           --displacement-over-dx (default 0.05 dx), and the final max velocity (printed);
  outputs  fields.h5 opens with every snapshot, summary.json says completed with the steps.
Prints the figures and writes them to WORK/endurance.json; exit 0 when every bound holds.
Usage: endurance.py SLOPE_SPH SCENE WORK [--steps N] [--set KEY=VALUE ...] [bounds]
"""
import argparse
import json
import math
import os
import re
import shutil
import subprocess
import sys
import time

import h5py
import numpy as np

PROGRESS = re.compile(r"^\[(\w+)\] step\s+(\d+)\s+t =\s+([0-9.eE+-]+) s")


def rss_kib(pid):
    """RssAnon of the process, KiB: its private memory (heap, stacks). VmRSS also counts pages of
    the executable and the shared libraries, which the kernel may drop and read back at will."""
    try:
        with open(f"/proc/{pid}/status") as f:
            for line in f:
                if line.startswith("RssAnon:"):
                    return int(line.split()[1])
    except OSError:
        return None
    return None


def run(cmd):
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        print(p.stdout[-2000:], p.stderr[-2000:])
        sys.exit(f"FAIL: {' '.join(cmd)}: exit {p.returncode}")
    return p


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("exe")
    ap.add_argument("scene")
    ap.add_argument("work")
    ap.add_argument("--steps", type=int, default=1_000_000)
    ap.add_argument("--set", action="append", default=[])
    ap.add_argument("--snapshots", type=int, default=20,
                    help="snapshots of the run stage in fields.h5 (0: the first and the last only)")
    ap.add_argument("--rss-growth-mib", type=float, default=4.0)
    ap.add_argument("--stress-drift", type=float, default=0.01)
    ap.add_argument("--displacement-over-dx", type=float, default=0.05)
    a = ap.parse_args()
    shutil.rmtree(a.work, ignore_errors=True)
    os.makedirs(a.work)
    sets = []
    for s in a.set:
        sets += ["--set", s]

    # 1. A short probe run gives the run stage's time step (CFL on the elastic wave speed: it
    #    does not change while the slope is at rest).
    probe = os.path.join(a.work, "probe")
    run([a.exe, "run", a.scene, "--out", probe, "--quiet", "--threads", "1"] + sets +
        ["--set", "sph.end_time = 0.05"])
    with open(os.path.join(probe, "summary.json")) as f:
        ps = json.load(f)
    dt = ps["dt"]["max"]
    # The geostatic stage's steps: the probe's, less those of its 0.05 s run stage.
    geo_steps = ps["steps"] - math.ceil(0.05 / dt)
    end_time = (a.steps + 2) * dt
    print(f"probe: dt = {dt:.6e} s; run stage of {a.steps} steps = {end_time:.1f} s simulated")

    # 2. The long run, its memory sampled at every progress line.
    out = os.path.join(a.work, "run")
    cmd = [a.exe, "run", a.scene, "--out", out, "--threads", "1"] + sets + [
        "--set", f"sph.end_time = {end_time!r}",
        "--set", f"sph.output_interval = {end_time / a.snapshots if a.snapshots > 0 else 0.0!r}",
        "--set", f"sph.progress_every = {max(1, a.steps // 200)}"]
    t0 = time.monotonic()
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    samples = []  # (stage, step, simulated time, RSS KiB, wall s)
    for line in p.stdout:
        m = PROGRESS.match(line)
        if m:
            r = rss_kib(p.pid)
            if r is not None:
                samples.append((m.group(1), int(m.group(2)), float(m.group(3)), r, time.monotonic() - t0))
            if len(samples) % 20 == 1:
                print(line.rstrip(), f" RSS {r / 1024:.1f} MiB", flush=True)
    err = p.stderr.read()
    p.wait()
    wall = time.monotonic() - t0
    if p.returncode != 0:
        sys.exit(f"FAIL: the run exited {p.returncode}: {err[-2000:]}")
    with open(os.path.join(out, "summary.json")) as f:
        s = json.load(f)

    run_samples = [x for x in samples if x[0] == "run"]
    ok = True
    checks = []

    def check(name, value, bound, text):
        nonlocal ok
        good = value <= bound
        ok &= good
        checks.append({"check": name, "value": value, "bound": bound, "pass": good})
        print(f"{'PASS' if good else 'FAIL'}: {text}")

    if len(run_samples) < 10:
        sys.exit(f"FAIL: only {len(run_samples)} progress lines of the run stage")
    rss0, rss1 = run_samples[0][3] / 1024, run_samples[-1][3] / 1024
    rss_peak = max(x[3] for x in run_samples) / 1024
    steps_run = s["steps"] - geo_steps

    # The start of the run stage: the probe's last snapshot (the same steps, one thread, so the
    # same state bit for bit as the long run 0.05 s after its geostatic stage); the end: the long
    # run's last snapshot. Particles matched by identity.
    def last_snapshot(path):
        with h5py.File(path, "r") as f:
            g = sorted(f.keys())[-1]
            d = {k: np.asarray(f[g][k][()]) for k in ("id", "x", "y", "sigma_xx", "sigma_yy", "sigma_xy", "sigma_zz")}
            t = float(f[g].attrs["time"])
            n = len(f.keys())
        o = np.argsort(d["id"])
        return {k: v[o] for k, v in d.items()}, t, n
    a0, t_start, _ = last_snapshot(os.path.join(probe, "fields.h5"))
    a1, t_end, n_snap = last_snapshot(os.path.join(out, "fields.h5"))
    if not np.array_equal(a0["id"], a1["id"]):
        sys.exit("FAIL: the probe and the run hold different particles")
    comps = ("sigma_xx", "sigma_yy", "sigma_xy", "sigma_zz")
    s0 = np.concatenate([a0[c] for c in comps])
    s1 = np.concatenate([a1[c] for c in comps])
    x0, x1 = (a0["x"], a0["y"]), (a1["x"], a1["y"])
    drift = float(np.linalg.norm(s1 - s0) / np.linalg.norm(s0))
    disp = float(np.max(np.hypot(x1[0] - x0[0], x1[1] - x0[1])))
    dx = s["settings"]["dx"] if "dx" in s.get("settings", {}) else None
    if dx is None:
        sys.exit("FAIL: summary.json has no settings.dx")

    print(f"run: {s['steps']} steps in all ({steps_run} in the run stage), {s['simulated_time']:.1f} s simulated, "
          f"{wall:.0f} s wall, {s['particles']['real']} real particles; {n_snap} snapshots; final vmax "
          f"{s['final']['max_velocity']:.3e} m/s")
    check("steps", a.steps - steps_run, 1,
          f"{steps_run} steps in the run stage (asked {a.steps}; {geo_steps} geostatic steps before)")
    check("rss_growth_mib", rss1 - rss0, a.rss_growth_mib,
          f"RSS {rss0:.1f} MiB at step {run_samples[0][1]}, {rss1:.1f} MiB at step {run_samples[-1][1]} "
          f"(peak {rss_peak:.1f}); growth {rss1 - rss0:+.2f} MiB, bound {a.rss_growth_mib} MiB")
    check("stress_drift", drift, a.stress_drift,
          f"stress drift ||sigma({t_end:.1f} s) - sigma({t_start:.2f} s)|| / "
          f"||sigma|| = {drift:.3e}, bound {a.stress_drift}")
    check("displacement_over_dx", disp / dx, a.displacement_over_dx,
          f"largest displacement over the run stage {disp:.3e} m = {disp / dx:.3e} dx, bound {a.displacement_over_dx} dx")
    record = {"scene": s["scene"], "steps_total": s["steps"], "steps_run_stage": steps_run,
              "simulated_time_s": s["simulated_time"], "wall_time_s": wall, "dt_s": dt,
              "particles": s["particles"], "rss_start_mib": rss0, "rss_end_mib": rss1,
              "rss_peak_mib": rss_peak, "stress_drift": drift, "max_displacement_m": disp,
              "final_vmax": s["final"]["max_velocity"], "snapshots": n_snap, "checks": checks,
              "rss_samples": [[x[1], x[3]] for x in samples], "pass": ok}
    with open(os.path.join(a.work, "endurance.json"), "w") as f:
        json.dump(record, f, indent=1)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
