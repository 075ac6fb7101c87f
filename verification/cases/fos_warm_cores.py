"""A warm-started factor-of-safety search gives the same fos.json on any number of cores.

A warm SRF run starts from the end state of the largest stable run before it, and its verdict
depends on that state (docs/fos.md, Where the runs start): runs side by side would make the
search's path, and so its FOS, depend on the cores of the machine. So by default a warm search
runs its SRF runs one at a time, each on all the cores. This test runs the same warm search
with the default `--parallel` and with `--parallel 1` (one run at a time on one thread) and
requires the same fos.json in every field but the machine's (numbers bit for bit as parsed
doubles: a run's result does not depend on its team), and one run at a time by default. Then
`--parallel 2` on a copy of the default's folder with `--resume`: two at a time, reusing none of
the kept runs (they started from states of another path; the warning names warm_batch). On a
machine of one core the first two commands are the same search and the test says so.
Usage: fos_warm_cores.py SLOPE_SPH SCENE WORK_DIR [--set KEY=VALUE ...]
"""
import json
import os
import shutil
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from fos_compare import case_arguments, differences, strip  # noqa: E402


def main():
    exe, scene, work, extra = case_arguments(sys.argv)

    def search(name, *flags, copy_of=None):
        out = os.path.join(work, name)
        if copy_of:
            shutil.copytree(os.path.join(work, copy_of), out)
        t0 = time.monotonic()
        p = subprocess.run([exe, "fos", scene, "--out", out] + list(flags) + extra, capture_output=True, text=True)
        if p.returncode != 0:
            print(f"FAIL: fos {' '.join(flags)}: exit {p.returncode}: {p.stderr}")
            sys.exit(1)
        with open(os.path.join(out, "fos.json")) as f:
            j = json.load(f)
        print(f"{name}: {time.monotonic() - t0:.1f} s: FOS {j['fos']}, bracket {j['bracket']}, {j['srf_runs']} runs, "
              f"{j['details']['parallel_runs']} at a time, batch {j['plan']['batch']}")
        return j, p

    default, _ = search("default", "--quiet")
    one, _ = search("parallel_1", "--quiet", "--parallel", "1")
    if not default["criterion"]["warm_start"]:
        print("FAIL: the scene's search does not start warm: this test needs an associated scene")
        return 1
    if os.cpu_count() == 1:
        print("one core: the default is --parallel 1 here, so the comparison below cannot fail")
    d = differences(strip(default), strip(one))
    if default["details"]["parallel_runs"] != 1 or default["plan"]["batch"] != 1 or d:
        print(f"FAIL: the default ran {default['details']['parallel_runs']} runs at a time (plan batch "
              f"{default['plan']['batch']}); " + "; ".join(d[:10]))
        return 1
    print(f"fos.json equal over {default['srf_runs']} runs: FOS {default['fos']} by default and with --parallel 1")
    # --parallel 2 is still two at a time, on a path of its own: resumed from the default's folder
    # it reuses none of its runs (their starts came from another path) and says why.
    two, p = search("parallel_2", "--parallel", "2", "--resume", copy_of="default")
    replayed = p.stdout.count("finished before, replayed")
    said = "(/warm_batch)" in p.stderr
    print(f"--parallel 2 resumed from the default's runs: {replayed} replayed, warning names /warm_batch: {said}")
    if two["details"]["parallel_runs"] != 2 or two["plan"]["batch"] != 2 or replayed != 0 or not said:
        print(f"FAIL: --parallel 2 on a warm search: batch {two['plan']['batch']}, {replayed} runs replayed from "
              f"another batch's path:\n{p.stderr}")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
