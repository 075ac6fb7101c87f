"""The SRF runs of `slope-sph fos` spread over MPI ranks give the single-process result.

Runs `slope-sph fos SCENE --parallel 2` once as one process and once under `mpirun -n 2`, and
compares the two fos.json: every field equal (numbers bit for bit, as parsed doubles) except
those that measure the machine (wall times) or the launch (details.mpi_ranks).
Usage: mpi_fos_equal.py MPIEXEC SLOPE_SPH SCENE WORK_DIR [--set KEY=VALUE ...]
Exit 0 when equal, 1 otherwise (also when either run fails).
"""
import json
import os
import shutil
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from fos_compare import differences, strip  # noqa: E402


def main():
    mpiexec, exe, scene, work = sys.argv[1:5]
    extra = sys.argv[5:]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    base = [exe, "fos", scene, "--parallel", "2", "--quiet"] + extra
    runs = {}
    for name, prefix in [("serial", []),
                         ("mpi2", [mpiexec, "-n", "2", "--oversubscribe"] +
                          (["--allow-run-as-root"] if os.geteuid() == 0 else []))]:
        out = os.path.join(work, name)
        t0 = time.monotonic()
        p = subprocess.run(prefix + base + ["--out", out], capture_output=True, text=True)
        wall = time.monotonic() - t0
        print(f"{name}: exit {p.returncode}, {wall:.1f} s wall: {p.stdout.strip()}")
        if p.returncode != 0:
            print(p.stderr)
            sys.exit(1)
        with open(os.path.join(out, "fos.json")) as f:
            runs[name] = json.load(f)
    a, b = strip(runs["serial"]), strip(runs["mpi2"])
    diff = differences(a, b)
    print(f"FOS serial {runs['serial']['fos']} vs 2 ranks {runs['mpi2']['fos']}; "
          f"{runs['serial']['srf_runs']} SRF runs; details.mpi_ranks = {runs['mpi2']['details'].get('mpi_ranks')}")
    print(f"fields compared: {len(json.dumps(a))} characters; differences: {len(diff)}")
    for d in diff[:20]:
        print("  " + d)
    if runs["mpi2"]["details"].get("mpi_ranks") != 2:
        print("the MPI run did not run on 2 ranks")
        sys.exit(1)
    sys.exit(1 if diff else 0)


main()
