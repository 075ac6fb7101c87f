#!/usr/bin/env python3
"""`slope-sph fos` reports every SRF run as it goes: progress lines and one verdict line per run.

Usage: fos_progress.py SLOPE_SPH SCENE WORKDIR [slope-sph fos options...]

The search runs two SRF runs at a time with a progress line every 200 steps
(sph.progress_every). Checked on its standard output against its own fos.json:
1. every run of fos.json has exactly one verdict line "[fos] SRF <srf>: <stable|failed> after
   <t> s simulated ...", with the run's verdict and simulated time;
2. progress lines "[SRF <srf>] step N  t = ...  dt = ...  vmax = ...  ETA ...  E|du|/(gamma H^2) = ..."
   name only SRF values of fos.json, their steps are multiples of 200 and rise within each run,
   and every run longer than 200 steps has at least one;
3. each run's verdict line comes after its last progress line;
4. a finished run hands its thread to the run of its batch still going (fos.json
   `threads_at_end`): of each batch, the run whose verdict line comes first ended with its own
   thread, and at least one run of the search ended with two.
Prints what it counted; exits 1 on the first mismatch.
"""
import json
import os
import re
import shutil
import subprocess
import sys

EVERY = 200
PROGRESS = re.compile(r"^\[SRF (\d+\.\d{4})\] step +(\d+) +t = +[0-9.]+ s +dt = \S+ s +vmax = \S+ m/s +"
                      r"[0-9.]+% +ETA \d+ s +E\|du\|/\(gamma H\^2\) = \S+")
VERDICT = re.compile(r"^\[fos\] SRF (\d+\.\d{4}): (stable|failed) after ([0-9.]+) s simulated")


def fail(msg):
    print("FAIL:", msg)
    sys.exit(1)


def main():
    exe, scene, work = sys.argv[1:4]
    extra = sys.argv[4:]
    out = os.path.join(work, "fos")
    shutil.rmtree(out, ignore_errors=True)
    cmd = [exe, "fos", scene, "--out", out, "--parallel", "2", "--set", f"sph.progress_every = {EVERY}"] + extra
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        fail(f"{' '.join(cmd)} exited {p.returncode}: {p.stderr.strip()}")
    with open(os.path.join(out, "fos.json")) as f:
        in_order = json.load(f)["runs"]
    runs = {f"{r['srf']:.4f}": r for r in in_order}
    lines = p.stdout.splitlines()
    verdict_at, progress = {}, {}
    for n, line in enumerate(lines):
        m = VERDICT.match(line)
        if m:
            srf, verdict, t = m.group(1), m.group(2), float(m.group(3))
            if srf not in runs:
                fail(f"verdict line for SRF {srf}, not a run of fos.json: {line}")
            if srf in verdict_at:
                fail(f"two verdict lines for SRF {srf}")
            r = runs[srf]
            if verdict != ("failed" if r["failed"] else "stable"):
                fail(f"SRF {srf}: line says {verdict}, fos.json {r['failed']}")
            if abs(t - r["simulated_time"]) > 1e-3:
                fail(f"SRF {srf}: line says {t} s, fos.json {r['simulated_time']}")
            verdict_at[srf] = n
        m = PROGRESS.match(line)
        if m:
            srf, step = m.group(1), int(m.group(2))
            if srf not in runs:
                fail(f"progress line for SRF {srf}, not a run of fos.json: {line}")
            if step % EVERY != 0:
                fail(f"progress at step {step}, not a multiple of {EVERY}: {line}")
            if srf in verdict_at:
                fail(f"SRF {srf}: progress line after its verdict: {line}")
            steps = progress.setdefault(srf, [])
            if steps and step <= steps[-1]:
                fail(f"SRF {srf}: steps do not rise: {steps[-1]} then {step}")
            steps.append(step)
    missing = sorted(set(runs) - set(verdict_at))
    if missing:
        fail(f"no verdict line for SRF {missing}")
    for srf, r in runs.items():
        if r["steps"] > EVERY and srf not in progress:
            fail(f"SRF {srf}: {r['steps']} steps and no progress line")
    # The batches: the runs of fos.json two by two, in the order run.
    for a, b in zip(in_order[0::2], in_order[1::2]):
        ka, kb = f"{a['srf']:.4f}", f"{b['srf']:.4f}"
        first = a if verdict_at[ka] < verdict_at[kb] else b
        if first["threads_at_end"] != 1:
            fail(f"SRF {first['srf']:.4f} finished first in its batch, yet ended with {first['threads_at_end']} threads")
    took = [f"{r['srf']:.4f}" for r in in_order if r["threads_at_end"] == 2]
    if not took:
        fail("no run took the thread of a finished run beside it")
    print(f"{len(runs)} SRF runs, one verdict line each; {sum(len(v) for v in progress.values())} progress lines "
          f"over {len(progress)} runs; {len(took)} runs ended with the thread of the run beside them")


if __name__ == "__main__":
    main()
