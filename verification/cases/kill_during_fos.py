"""A factor-of-safety search killed at any instant resumes to the fos.json of an uninterrupted one.

`slope-sph fos SCENE` (one SRF run at a time, so that its calls come in one order) is run once
under the shim to count its crash points (crash_points.py) and keep its fos.json; then, each
time in a fresh directory, killed at one of MAX_POINTS crash points spread over them; after each
kill every JSON file it left must parse, and `slope-sph fos --resume` (no shim) must end with
exit 0, replay every SRF run the kill left finished in fos_runs.json (no work lost) and write a
fos.json equal to the uninterrupted one in every field but wall times (numbers bit for bit as
parsed doubles; fos_compare.py).
Usage: kill_during_fos.py SLOPE_SPH SHIM SCENE WORK_DIR MAX_POINTS [--set KEY=VALUE ...]
Exit 0 when all holds, 1 otherwise; prints each crash point and how many runs the resume replayed.
"""
import json
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import crash_points  # noqa: E402
from fos_compare import differences, strip  # noqa: E402


def load_json_files(d):
    """{name: parsed} of every *.json in d; raises on one that does not parse."""
    out = {}
    for name in sorted(os.listdir(d)):
        if name.endswith(".json"):
            with open(os.path.join(d, name)) as f:
                out[name] = json.load(f)
    return out


def main():
    exe, shim, scene, work, max_points, extra = crash_points.arguments(sys.argv)
    cmd = [exe, "fos", scene, "--parallel", "1", "--quiet"] + extra

    ref = os.path.join(work, "reference")
    p, total = crash_points.count(cmd, ref, shim)
    if p.returncode != 0 or total < 1:
        print(f"FAIL: the counting run exited {p.returncode} with {total} crash points: {p.stderr.strip()}")
        return 1
    with open(os.path.join(ref, "fos.json")) as f:
        want = json.load(f)
    print(f"uninterrupted search: FOS {want['fos']}, {len(want['runs'])} SRF runs, {total} crash points")
    def check(d):
        left = load_json_files(d) if os.path.isdir(d) else {}  # raises on a JSON that does not parse
        r = subprocess.run([a for a in cmd if a != "--quiet"] + ["--out", d, "--resume"], capture_output=True,
                           text=True)
        if r.returncode != 0:
            raise RuntimeError(f"--resume exited {r.returncode}: {r.stderr.strip()}")
        with open(os.path.join(d, "fos.json")) as f:
            got = json.load(f)
        diff = differences(strip(want), strip(got))
        if diff:
            raise RuntimeError("the resumed fos.json differs: " + "; ".join(diff[:5]))
        kept = len(left.get("fos_runs.json", {}).get("runs", []))
        replayed = r.stdout.count("finished before, replayed")
        if replayed != kept:
            raise RuntimeError(f"the kill left {kept} finished runs, --resume replayed {replayed}")
        return f"left {sorted(left) or 'no JSON'}; --resume replayed its {kept} finished runs, fos.json equal"

    return crash_points.kill_at_each(cmd, work, shim, total, max_points, check, "resumed to the uninterrupted fos.json")


if __name__ == "__main__":
    sys.exit(main())
