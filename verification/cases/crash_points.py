"""Kills at crash points, for the tests that a killed run loses no work.

A process that dies never tears a system call, so the instants a kill can land at are the
gaps between the calls that change its output directory. The shim kill_at_write.so (loaded
with LD_PRELOAD; kill_at_write.c) counts those calls (write, pwrite, rename, unlink under the
directory) and sends the process SIGKILL just before the Nth."""
import os
import shutil
import subprocess


def arguments(argv):
    """(exe, shim, scene, work, max_points, extra) of the command line SLOPE_SPH SHIM SCENE
    WORK_DIR MAX_POINTS [--set KEY=VALUE ...]; WORK_DIR made anew, empty."""
    exe, shim, scene, work, max_points = argv[1], argv[2], argv[3], argv[4], int(argv[5])
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    return exe, shim, scene, work, max_points, argv[6:]


def run(cmd, out_dir, shim, kill_at, count_file=None):
    """Runs cmd + ["--out", out_dir] under the shim, killed before call kill_at (0: not killed;
    the number of calls is then written to count_file)."""
    env = dict(os.environ, LD_PRELOAD=os.path.abspath(shim), KILL_DIR=os.path.abspath(out_dir),
               KILL_AT=str(kill_at))
    # A sanitized build checks that its runtime is loaded first; the shim comes before it.
    env["ASAN_OPTIONS"] = ":".join(filter(None, [os.environ.get("ASAN_OPTIONS"), "verify_asan_link_order=0"]))
    if count_file:
        env["KILL_COUNT"] = count_file
    return subprocess.run(cmd + ["--out", out_dir], env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                          text=True)


def count(cmd, out_dir, shim):
    """(the process, its number of crash points) of an uninterrupted run into out_dir."""
    count_file = out_dir.rstrip("/") + ".crash_points"
    p = run(cmd, out_dir, shim, 0, count_file)
    if p.returncode != 0:
        return p, 0
    with open(count_file) as f:
        return p, int(f.read())


def spread(total, max_points):
    """Up to max_points crash points of 1..total, evenly spread, the first and the last among them."""
    if total < 1:
        return []
    k = min(max_points, total)
    return sorted({1 + (i * (total - 1)) // max(1, k - 1) for i in range(k)})


def kill_at_each(cmd, work, shim, total, max_points, check, passed):
    """Kills cmd at up to max_points of its total crash points (spread), each time in a fresh
    directory WORK/kill_at_NNNNN, and then calls check(directory), which returns a line saying
    what the kill left or raises on a finding; a point's directory is removed when it passed.
    Prints a line per point and the count of those that `passed` (a phrase); returns the exit
    status: 0 when every point passed, else 1."""
    points = spread(total, max_points)
    failed = 0
    for n in points:
        d = os.path.join(work, f"kill_at_{n:05d}")
        p = run(cmd, d, shim, n)
        try:
            if p.returncode != -9:
                raise RuntimeError(f"the process was not killed there (exit {p.returncode})")
            print(f"crash point {n:5d}: {check(d)}")
            shutil.rmtree(d, ignore_errors=True)
        except Exception as e:  # noqa: BLE001 - any failure of the check is the finding
            failed += 1
            print(f"crash point {n:5d}: FAIL: {type(e).__name__}: {e}")
    print(f"{len(points) - failed} of {len(points)} crash points (of {total}) {passed}; {failed} did not")
    return 1 if failed else 0
