"""A warm-started factor-of-safety search gives the same fos.json on any number of cores.

A warm SRF run starts from the end state of the largest stable run before it, and its verdict
depends on that state (docs/fos.md, Where the runs start): runs side by side would make the
search's path, and so its FOS, depend on the cores of the machine. So by default a warm search
runs its SRF runs one at a time, each on all the cores. This test runs the same warm search
with the default `--parallel` and with `--parallel 1` (one run at a time on one thread) and
requires the same fos.json in every field but the machine's (numbers bit for bit as parsed
doubles: a run's result does not depend on its team), and one run at a time in both. On a
machine of one core the two commands are the same search and the test says so.
Usage: fos_warm_cores.py SLOPE_SPH SCENE WORK_DIR [--set KEY=VALUE ...]
"""
import json
import os
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from fos_compare import case_arguments, differences, strip  # noqa: E402


def main():
    exe, scene, work, extra = case_arguments(sys.argv)

    def search(name, *flags):
        out = os.path.join(work, name)
        t0 = time.monotonic()
        p = subprocess.run([exe, "fos", scene, "--out", out, "--quiet"] + list(flags) + extra,
                           capture_output=True, text=True)
        if p.returncode != 0:
            print(f"FAIL: fos {' '.join(flags)}: exit {p.returncode}: {p.stderr}")
            sys.exit(1)
        with open(os.path.join(out, "fos.json")) as f:
            j = json.load(f)
        print(f"{name}: {time.monotonic() - t0:.1f} s: FOS {j['fos']}, bracket {j['bracket']}, {j['srf_runs']} runs, "
              f"{j['details']['parallel_runs']} at a time, batch {j['plan']['batch']}")
        return j

    default = search("default")
    one = search("parallel_1", "--parallel", "1")
    if not default["criterion"]["warm_start"]:
        print("FAIL: the scene's search does not start warm: this test needs an associated scene")
        return 1
    if os.cpu_count() == 1:
        print("one core: the default is --parallel 1 here")
    bad = [f"{name}: {j['details']['parallel_runs']} runs at a time, plan batch {j['plan']['batch']}"
           for name, j in (("default", default), ("parallel_1", one))
           if j["details"]["parallel_runs"] != 1 or j["plan"]["batch"] != 1]
    d = differences(strip(default), strip(one))
    if bad or d:
        print("FAIL: " + "; ".join(bad + d[:10]))
        return 1
    print(f"fos.json equal over {default['srf_runs']} runs: FOS {default['fos']} on the default cores "
          f"and on one")
    return 0


if __name__ == "__main__":
    sys.exit(main())
