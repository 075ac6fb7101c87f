"""A run killed at any instant leaves fields.h5, fields.xdmf and checkpoint.h5 whole.

The kills land at crash points (crash_points.py: the gaps between the calls that change the
output directory, which are where a kill from outside can land). The run is made once to count
its crash points, then killed at each of them (or at MAX_POINTS spread evenly over them), each
time in a fresh directory; after each kill
  - fields.h5, if there, opens with h5py; every snapshot it lists opens, has its `time`
    attribute and fields of one length (real and dummy groups); the times increase;
  - every dataset fields.xdmf names exists and has the length the XDMF states;
  - checkpoint.h5, if there, opens and holds /solver.
Usage: kill_during_output.py SLOPE_SPH SHIM SCENE WORK_DIR MAX_POINTS [--set KEY=VALUE ...]
Exit 0 when all holds, 1 otherwise; prints the crash points tried and what each left.
"""
import os
import re
import sys

import h5py

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import crash_points  # noqa: E402


def check_output(d):
    """(snapshots in fields.h5, datasets fields.xdmf names); raises when anything is not whole."""
    n_snap, items = 0, 0
    path = os.path.join(d, "fields.h5")
    if os.path.exists(path):
        with h5py.File(path, "r") as f:
            times = []
            for g in sorted(f.keys()):
                grp = f[g]
                times.append(float(grp.attrs["time"]))
                for sub in [grp] + ([grp["dummy"]] if "dummy" in grp else []):
                    lengths = {len(sub[k][()]) for k in sub.keys() if isinstance(sub[k], h5py.Dataset)}
                    if len(lengths) != 1:
                        raise RuntimeError(f"{g}: fields of lengths {sorted(lengths)}")
            if any(b <= a for a, b in zip(times, times[1:])):
                raise RuntimeError(f"snapshot times do not increase: {times}")
            n_snap = len(times)
    xdmf = os.path.join(d, "fields.xdmf")
    if os.path.exists(xdmf):
        with open(xdmf) as x:
            text = x.read()
        if not text.rstrip().endswith("</Xdmf>"):
            raise RuntimeError("fields.xdmf is cut short")
        for n, file, obj in re.findall(r'<DataItem Dimensions="(\d+)"[^>]*>([^:<]+):(/[^<]+)</DataItem>', text):
            with h5py.File(os.path.join(d, file), "r") as f:
                if len(f[obj][()]) != int(n):
                    raise RuntimeError(f"fields.xdmf: {file}:{obj} has {len(f[obj][()])} values, not {n}")
            items += 1
    ckpt = os.path.join(d, "checkpoint.h5")
    if os.path.exists(ckpt):
        with h5py.File(ckpt, "r") as f:
            if "solver" not in f:
                raise RuntimeError("checkpoint.h5 has no /solver")
    return n_snap, items


def main():
    exe, shim, scene, work, max_points, extra = crash_points.arguments(sys.argv)
    cmd = [exe, "run", scene, "--threads", "1", "--quiet"] + extra

    p, total = crash_points.count(cmd, os.path.join(work, "count"), shim)
    if p.returncode != 0:
        print(f"FAIL: the counting run exited {p.returncode}: {p.stderr.strip()}")
        return 1
    n_ref, items_ref = check_output(os.path.join(work, "count"))
    print(f"uninterrupted run: {total} crash points (calls that change the output directory); "
          f"{n_ref} snapshots, {items_ref} datasets named by fields.xdmf")
    if total < 1:
        print("FAIL: the shim counted no call: it was not loaded, or the run wrote nothing")
        return 1

    def check(d):
        snaps, items = check_output(d)
        return f"whole, {snaps} snapshots, fields.xdmf names {items} datasets"

    return crash_points.kill_at_each(cmd, work, shim, total, max_points, check, "left whole output")


if __name__ == "__main__":
    sys.exit(main())
