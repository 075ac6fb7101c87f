#!/usr/bin/env python3
"""A disk that fills up during a run: one line, exit 5, no crash, whole files, a resume that goes on.

Usage: full_disk.py SLOPE_SPH SLOPE_FEM SHIM SCENE_DIR OUT_DIR

The shim (kill_at_write.c, LD_PRELOAD) makes every write under OUT_DIR fail with ENOSPC from
its FULL_AT-th write call on, as a file system that has just filled up does. For
  - `slope-sph run` on the gravity column (dx 0.2, snapshots every 0.1 s, a checkpoint after
    every step),
  - `slope-sph fos` on Griffiths & Lane (dx 1, no artificial stress: fast),
  - `slope-fem run` on Griffiths & Lane (h 2),
the run's write calls are counted once, and the disk is filled at points spread over them.
Each such run must exit 5 with exactly one stderr line "PROGRAM: cannot write PATH: No space
left on device", never crash; every output file present afterwards must be readable
(fields.h5 and each snapshot it links, checkpoint.h5, summary.json, fos_runs.json), and
`--resume` without the shim (space free again) must finish: `run` where a checkpoint was left,
`fos` always, with the fos.json factor of an uninterrupted search.
"""
import json
import os
import shutil
import subprocess
import sys

import h5py

ENOSPC_LINE = "No space left on device"


def run(cmd, env_extra=None):
    env = dict(os.environ)
    env.update(env_extra or {})
    return subprocess.run(cmd, capture_output=True, text=True, env=env)


def count_writes(cmd, shim, out):
    shutil.rmtree(out, ignore_errors=True)
    count_file = out + ".count"
    p = run(cmd, {"LD_PRELOAD": shim, "KILL_DIR": os.path.abspath(out), "KILL_AT": "0",
                  "KILL_COUNT": count_file})
    if p.returncode != 0:
        sys.exit(f"full_disk: the uninterrupted run failed ({p.returncode}): {p.stderr}")
    with open(count_file) as f:
        return int(f.read())


def readable(out):
    """Opens every output file present; returns the list of problems."""
    problems = []
    for name in ("fields.h5", "checkpoint.h5"):
        path = os.path.join(out, name)
        if not os.path.exists(path):
            continue
        try:
            with h5py.File(path, "r") as f:
                if name == "fields.h5":
                    for k in f.keys():
                        _ = f[k]["x"][:]  # follows the external link into fields/
        except Exception as e:  # noqa: BLE001 - any failure to read is the finding
            problems.append(f"{name} unreadable: {e}")
    for name in ("summary.json", "fos_runs.json", "fos.json"):
        path = os.path.join(out, name)
        if os.path.exists(path):
            try:
                with open(path) as f:
                    json.load(f)
            except ValueError as e:
                problems.append(f"{name} unreadable: {e}")
    return problems


def check(program, cmd, shim, out, resume_cmd=None, always_resume=False, reference=None, points=6):
    total = count_writes(cmd, shim, out)
    uninterrupted = None
    if reference:
        with open(os.path.join(out, reference)) as f:
            uninterrupted = json.load(f)["fos"]
    fails = []
    ats = sorted({1, 2, max(1, total // 4), max(1, total // 2), max(1, 3 * total // 4), total}
                 if points > 2 else {1, total})
    for at in ats:
        shutil.rmtree(out, ignore_errors=True)
        p = run(cmd, {"LD_PRELOAD": shim, "KILL_DIR": os.path.abspath(out), "FULL_AT": str(at)})
        lines = [l for l in p.stderr.strip().splitlines() if l]
        ok_line = (len(lines) == 1 and lines[0].startswith(f"{program}: cannot write ")
                   and lines[0].endswith(ENOSPC_LINE))
        problems = []
        # The last counted call may be a rename or an unlink, which a full disk lets through:
        # then nothing is written after it and the run completes.
        no_write_after = at == total and p.returncode == 0 and not lines
        if p.returncode != 5 and not no_write_after:
            problems.append(f"exit {p.returncode}")
        if not ok_line and not no_write_after:
            problems.append(f"stderr {lines!r}")
        problems += readable(out)
        resumed = "-"
        if resume_cmd and (always_resume or os.path.exists(os.path.join(out, "checkpoint.h5"))):
            r = run(resume_cmd)
            resumed = f"exit {r.returncode}"
            if r.returncode != 0:
                problems.append(f"--resume exit {r.returncode}: {r.stderr.strip()}")
            elif uninterrupted is not None:
                with open(os.path.join(out, reference)) as f:
                    got = json.load(f)["fos"]
                resumed += f", FOS {got}"
                if got != uninterrupted:
                    problems.append(f"resumed FOS {got} != {uninterrupted}")
        print(f"{program} {cmd[1]}: disk full at write {at} of {total}: exit {p.returncode}, "
              f"{lines[-1] if lines else 'no message'}; resume {resumed}: "
              f"{'ok' if not problems else 'FAIL ' + '; '.join(problems)}", flush=True)
        if problems:
            fails.append(at)
    return fails


def main():
    if len(sys.argv) != 6:
        sys.exit(__doc__)
    sph, fem, shim, scenes, base = sys.argv[1:]
    os.makedirs(base, exist_ok=True)
    fails = []
    out = os.path.join(base, "run")
    run_cmd = [sph, "run", os.path.join(scenes, "gravity_column.toml"), "--out", out, "--quiet",
               "--threads", "1", "--set", "sph.dx = 0.2", "--set", "sph.geostatic_time = 0.3",
               "--set", "sph.end_time = 0.3", "--set", "sph.output_interval = 0.1",
               "--set", "sph.checkpoint_interval = 1e-9"]
    fails += check("slope-sph", run_cmd, shim, out, resume_cmd=run_cmd + ["--resume"])
    out = os.path.join(base, "fos")
    fos_cmd = [sph, "fos", os.path.join(scenes, "griffiths_lane_ex1.toml"), "--out", out, "--quiet",
               "--set", "sph.dx = 1.0", "--artificial-stress", "0"]
    fails += check("slope-sph", fos_cmd, shim, out, resume_cmd=fos_cmd + ["--resume"],
                   always_resume=True, reference="fos.json")
    if fem != "-":
        out = os.path.join(base, "fem")
        fem_cmd = [fem, "run", os.path.join(scenes, "griffiths_lane_ex1.toml"), "--out", out,
                   "--set", "fem.element_size = 2.0"]
        fails += check("slope-fem", fem_cmd, shim, out, points=2)
    print(f"full_disk: {'PASS' if not fails else 'FAIL'}")
    return 1 if fails else 0


if __name__ == "__main__":
    sys.exit(main())
