"""Helpers shared by the FEM reference's ctest scripts: run slope-fem, read its JSON."""
import json
import os
import shutil
import subprocess
import sys
import time


def run_fem(exe, args, out_dir, fresh=True):
    """Runs `slope-fem ARGS --out OUT_DIR`; returns (exit code, stdout, stderr, wall seconds)."""
    if fresh and os.path.isdir(out_dir):
        shutil.rmtree(out_dir)
    t0 = time.monotonic()
    p = subprocess.run([exe] + args + ["--out", out_dir], capture_output=True, text=True)
    return p.returncode, p.stdout, p.stderr, time.monotonic() - t0


def load(path):
    with open(path) as f:
        return json.load(f)


class Checks:
    """Prints every measured figure with its tolerance; exit status 1 if any fails."""

    def __init__(self):
        self.failures = 0

    def check(self, what, ok, detail):
        print(f"{what:<52} {detail}  {'ok' if ok else 'FAIL'}")
        if not ok:
            self.failures += 1

    def finish(self):
        print("PASSED" if self.failures == 0 else f"FAILED: {self.failures} check(s)")
        sys.exit(1 if self.failures else 0)
