"""`slope-sph fos --resume` skips the SRF runs already finished and ends with the same fos.json.

Runs `slope-sph fos SCENE` once to the end (the reference), then, in a second directory holding
the reference's fos_runs.json cut to its first few runs (what a run killed after those batches
leaves) and no geostatic state, `fos --resume`: it must replay the kept runs (not run them) and
write a fos.json equal to the reference's in every field but wall times (numbers bit for bit as
parsed doubles). A third `--resume` in the reference directory runs no SRF at all. Then the settings: a copy of
the reference resumed with another criterion option (--delta-fail) must replay no run (it keeps
the geostatic state), and one resumed with another scene key (sph.cfl) must reuse neither the
runs nor the geostatic state, each saying which setting differs.
Usage: fos_resume.py SLOPE_SPH SCENE WORK_DIR [--set KEY=VALUE ...]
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
    ref, cut = os.path.join(work, "reference"), os.path.join(work, "resumed")
    base = [exe, "fos", scene, "--parallel", "2"] + extra

    def run(out, *flags):
        t0 = time.monotonic()
        p = subprocess.run(base + ["--out", out] + list(flags), capture_output=True, text=True)
        if p.returncode != 0:
            print(f"FAIL: fos {' '.join(flags)}: exit {p.returncode}: {p.stderr}")
            sys.exit(1)
        return p.stdout, time.monotonic() - t0

    out, wall = run(ref, "--quiet")
    print(f"reference: {wall:.1f} s: {out.strip()}")
    with open(os.path.join(ref, "fos_runs.json")) as f:
        runs = json.load(f)
    keep = max(1, len(runs["runs"]) // 2)
    os.makedirs(cut)
    runs["runs"] = runs["runs"][:keep]
    with open(os.path.join(cut, "fos_runs.json"), "w") as f:
        json.dump(runs, f)
    out, wall = run(cut, "--resume")
    replayed = out.count("finished before, replayed")
    print(f"resumed with {keep} finished runs: {wall:.1f} s, {replayed} replayed")
    with open(os.path.join(ref, "fos.json")) as f:
        a = json.load(f)
    with open(os.path.join(cut, "fos.json")) as f:
        b = json.load(f)
    d = differences(strip(a), strip(b))
    if replayed != keep or d:
        print(f"FAIL: {replayed} of {keep} runs replayed; " + "; ".join(d[:10]))
        return 1
    out, wall = run(ref, "--resume")
    n = len(a["runs"])
    if out.count("finished before, replayed") != n or "geostatic state from" not in out:
        print(f"FAIL: a resume of the finished search did not replay all {n} runs:\n{out}")
        return 1
    with open(os.path.join(ref, "fos.json")) as f:
        c = json.load(f)
    d = differences(strip(a), strip(c))
    if d:
        print("FAIL: " + "; ".join(d[:10]))
        return 1
    print(f"fos.json equal; a resume of the finished search replays all {n} runs in {wall:.1f} s")
    # Resumed under other settings: the kept runs are not theirs.
    for flags, differing, keeps_geostatic in ((["--delta-fail", "4.5"], "/criterion/delta_fail", True),
                                              (["--set", "sph.cfl = 0.25"], "/scene/sph/cfl", False)):
        other = os.path.join(work, "other_" + flags[-1].split()[0])
        shutil.copytree(ref, other)
        p = subprocess.run(base + ["--out", other, "--resume"] + flags, capture_output=True, text=True)
        replayed = p.stdout.count("finished before, replayed")
        geo = "geostatic state from" in p.stdout
        said = f"made with other settings ({differing})" in p.stderr or \
            f"made with other scene settings ({differing})" in p.stderr
        print(f"resumed with {' '.join(flags)}: exit {p.returncode}, {replayed} replayed, geostatic reused: {geo}, "
              f"warning names {differing}: {said}")
        if p.returncode != 0 or replayed != 0 or geo != keeps_geostatic or not said:
            print(f"FAIL: a resume under other settings ({' '.join(flags)}) reused what it should not:\n{p.stderr}")
            return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
