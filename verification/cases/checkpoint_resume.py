"""Checkpoint and resume of `slope-sph run`: a killed run loses no work.

1. An uninterrupted run (the reference).
2. The same run, killed with SIGKILL once a checkpoint exists; its fields.h5 must open with
   h5py and every snapshot in it must be whole (every output file is written whole and renamed
   into place; kill_during_output.py kills at every kind of instant).
3. `--resume`, stopped with SIGTERM once it has written a new checkpoint: exit 143,
   summary.json status "interrupted", checkpoint.h5 written.
4. `--resume` again, to the end.
The final state (every dataset and attribute of /solver in the final checkpoint.h5), every snapshot of
fields.h5 (times and datasets) and summary.json's steps, dt, final, failure (events of a plastic
scene) and verification figures must equal the reference's bit for bit.
Usage: checkpoint_resume.py SLOPE_SPH SCENE WORK_DIR [--set KEY=VALUE ...]
Exit 0 when all holds, 1 otherwise.
"""
import json
import os
import shutil
import signal
import subprocess
import sys
import time

import h5py
import numpy as np


def fail(msg):
    print("FAIL: " + msg)
    sys.exit(1)


def solver_state(path):
    """{name: bytes} of every attribute and dataset of a checkpoint's /solver group
    (checkpoint.h), and the number of bytes they hold."""
    out = {}
    with h5py.File(path, "r") as f:
        if f.attrs.get("format") != b"slope-sph-checkpoint/2" and f.attrs.get("format") != "slope-sph-checkpoint/2":
            fail(f"{path}: not a slope-sph checkpoint")
        g = f["solver"]
        for k, v in g.attrs.items():
            out["@" + k] = np.asarray(v).tobytes()
        for k, d in g.items():
            out[k] = np.asarray(d[()]).tobytes()
    return out, sum(len(b) for b in out.values())


def snapshots(path):
    """{group: (time, {dataset path: bytes})} of every snapshot in fields.h5."""
    out = {}
    with h5py.File(path, "r") as f:
        for g in sorted(f.keys()):
            data = {}
            f[g].visititems(lambda name, obj: data.__setitem__(name, np.asarray(obj[()]).tobytes())
                            if isinstance(obj, h5py.Dataset) else None)
            out[g] = (float(f[g].attrs["time"]), data)
    return out


def wait_for_new_checkpoint(p, path, after_mtime, extra_s):
    t0 = time.monotonic()
    while time.monotonic() - t0 < 120:
        if p.poll() is not None:
            fail(f"run ended (exit {p.returncode}) before a checkpoint was written")
        if os.path.exists(path) and os.stat(path).st_mtime_ns > after_mtime:
            time.sleep(extra_s)
            if p.poll() is not None:
                fail(f"run ended (exit {p.returncode}) before it could be stopped; make it longer")
            return
        time.sleep(0.02)
    fail("no checkpoint within 120 s")


def main():
    exe, scene, work = sys.argv[1:4]
    extra = sys.argv[4:]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    ref, cut = os.path.join(work, "reference"), os.path.join(work, "killed")
    base = [exe, "run", scene, "--threads", "1", "--quiet"] + extra

    t0 = time.monotonic()
    p = subprocess.run(base + ["--out", ref], capture_output=True, text=True)
    print(f"reference: exit {p.returncode}, {time.monotonic() - t0:.1f} s: {p.stdout.strip().splitlines()[0]}")
    if p.returncode != 0:
        fail(p.stderr)

    # SIGKILL once a checkpoint exists (and a little later, so that work after it is lost).
    ckpt = os.path.join(cut, "checkpoint.h5")
    p = subprocess.Popen(base + ["--out", cut], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    wait_for_new_checkpoint(p, ckpt, -1, 0.1)
    p.send_signal(signal.SIGKILL)
    p.wait()
    if os.path.exists(os.path.join(cut, "summary.json")):
        fail("the killed run wrote summary.json: it was not killed mid-way")
    killed = snapshots(os.path.join(cut, "fields.h5"))
    if not killed:
        fail("fields.h5 of the killed run has no snapshot")
    for g, (t, data) in killed.items():
        if len(data) == 0:
            fail(f"fields.h5 of the killed run: {g} is empty")
    with h5py.File(ckpt, "r") as f:
        t_ckpt = float(f["solver"].attrs["time"])
    print(f"killed (SIGKILL): checkpoint at t = {t_ckpt:.4f} s, fields.h5 opens with "
          f"{len(killed)} snapshots (last t = {max(t for t, _ in killed.values()):.3f} s)")

    # Resume, stop with SIGTERM after a new checkpoint: exit 143 and a checkpoint.
    m = os.stat(ckpt).st_mtime_ns
    p = subprocess.Popen(base + ["--out", cut, "--resume"], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                         text=True)
    wait_for_new_checkpoint(p, ckpt, m, 0.05)
    m = os.stat(ckpt).st_mtime_ns
    p.send_signal(signal.SIGTERM)
    _, err = p.communicate()
    if p.returncode != 143:
        fail(f"SIGTERM: exit {p.returncode}, expected 143: {err}")
    with open(os.path.join(cut, "summary.json")) as f:
        s = json.load(f)
    if s["status"] != "interrupted" or s.get("signal") != signal.SIGTERM:
        fail(f"SIGTERM: summary.json status {s['status']!r}")
    if os.stat(ckpt).st_mtime_ns <= m:
        fail("SIGTERM: no checkpoint written on the signal")
    print(f"resumed, then SIGTERM: exit 143, checkpoint at t = {s['simulated_time']:.4f} s: {err.strip()}")

    # Resume to the end.
    p = subprocess.run(base + ["--out", cut, "--resume"], capture_output=True, text=True)
    if p.returncode != 0:
        fail(f"resume: exit {p.returncode}: {p.stderr}")
    with open(os.path.join(ref, "summary.json")) as f:
        a = json.load(f)
    with open(os.path.join(cut, "summary.json")) as f:
        b = json.load(f)
    for k in ["status", "steps", "simulated_time", "dt", "final", "failure", "verification"]:
        if a.get(k) != b.get(k):
            fail(f"summary.json {k}: {a.get(k)!r} != {b.get(k)!r}")
    (sa, na), (sb, _) = solver_state(os.path.join(ref, "checkpoint.h5")), solver_state(ckpt)
    if sorted(sa) != sorted(sb):
        fail(f"final solver state: fields {sorted(sa)} != {sorted(sb)}")
    for k in sa:
        if sa[k] != sb[k]:
            fail(f"final solver state: {k} differs")
    ra, rb = snapshots(os.path.join(ref, "fields.h5")), snapshots(os.path.join(cut, "fields.h5"))
    if list(ra) != list(rb):
        fail(f"fields.h5 snapshots {list(ra)} != {list(rb)}")
    for g in ra:
        if ra[g][0] != rb[g][0] or ra[g][1] != rb[g][1]:
            fail(f"fields.h5 {g} differs")
    print(f"resumed to the end: {b['steps']} steps, t = {b['simulated_time']} s; final state "
          f"({len(sa)} fields, {na} bytes) and {len(ra)} snapshots of fields.h5 equal bit for bit")
    return 0


if __name__ == "__main__":
    sys.exit(main())
