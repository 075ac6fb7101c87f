#!/usr/bin/python3
"""Instruction-count regression check of slope-sph (ctest label `perf`).

Runs perf_probe (a fixed gravity-column run: setup + 50 steps at dx = 0.1, one thread) under
`valgrind --tool=callgrind`, counting only the instructions of perf_probe_region() (the SPH
run, not the process start or the scene reading), and compares the count with the baseline
stored in benchmarks/perf_baseline.json:

  fails (exit 1)    count > baseline * (1 + margin)              a slowdown
  passes (exit 0)   otherwise; a count below baseline * (1 - margin) is reported as a
                    speed-up worth recording with --update
  skips (exit 77)   valgrind missing, or the baseline was recorded with another compiler or
                    build type (counts are not comparable then; record one for this build)

  perf_check.py --probe BIN --baseline JSON --scenes DIR [--compiler ID] [--build-type T]
                [--margin 0.10] [--update] [--valgrind PATH] [--result JSON]

--update writes the measured count as the new baseline (keeping the margin) instead of
comparing. Standard library only.
"""
import argparse
import datetime
import json
import os
import shutil
import subprocess
import sys
import tempfile

SKIP = 77


def count_instructions(valgrind, probe, scenes):
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "callgrind.out")
        cmd = [valgrind, "--tool=callgrind", "--callgrind-out-file=" + out,
               "--collect-atstart=no", "--toggle-collect=perf_probe_region", probe, scenes]
        env = dict(os.environ, OMP_NUM_THREADS="1")
        run = subprocess.run(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                             universal_newlines=True)
        if run.returncode != 0:
            sys.stderr.write(run.stdout + run.stderr)
            raise SystemExit("perf_check: perf_probe failed under valgrind (exit %d)" % run.returncode)
        events, totals = None, None
        with open(out) as f:
            for line in f:
                if line.startswith("events:"):
                    events = line.split()[1:]
                elif line.startswith("totals:") or line.startswith("summary:"):
                    totals = [int(v) for v in line.split()[1:]]
        if not events or not totals or "Ir" not in events:
            raise SystemExit("perf_check: no instruction total in callgrind's output")
        ir = totals[events.index("Ir")]
        if ir == 0:
            raise SystemExit("perf_check: zero instructions counted: was perf_probe_region "
                             "inlined or renamed?")
        return ir, run.stdout.strip()


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--probe", required=True)
    ap.add_argument("--baseline", required=True)
    ap.add_argument("--scenes", required=True)
    ap.add_argument("--compiler", default="")
    ap.add_argument("--build-type", default="")
    ap.add_argument("--margin", type=float, default=None,
                    help="relative margin; default: the baseline's, else 0.10")
    ap.add_argument("--update", action="store_true")
    ap.add_argument("--valgrind", default=shutil.which("valgrind"))
    ap.add_argument("--result", default="", help="also write the measurement here (JSON)")
    a = ap.parse_args()

    if not a.valgrind or not os.path.exists(a.valgrind):
        print("perf_check: valgrind not found: skipped")
        return SKIP

    base = {}
    if os.path.exists(a.baseline):
        with open(a.baseline) as f:
            base = json.load(f)
    margin = a.margin if a.margin is not None else float(base.get("margin", 0.10))

    ir, probe_out = count_instructions(a.valgrind, a.probe, a.scenes)
    print(probe_out)
    measured = {"instructions": ir, "compiler": a.compiler, "build_type": a.build_type}
    if a.result:
        with open(a.result, "w") as f:
            json.dump(measured, f, indent=2)

    if a.update:
        new = {
            "what": "instructions (callgrind Ir) of perf_probe_region: gravity column, "
                    "dx = 0.1, setup + 50 steps, one thread",
            "instructions": ir,
            "margin": margin,
            "compiler": a.compiler,
            "build_type": a.build_type,
            "recorded": datetime.date.today().isoformat(),
        }
        if base.get("instructions"):
            new["previous_instructions"] = base["instructions"]
        with open(a.baseline, "w") as f:
            json.dump(new, f, indent=2)
            f.write("\n")
        print("perf_check: baseline updated: %d instructions (was %s)"
              % (ir, base.get("instructions", "none")))
        return 0

    if not base.get("instructions"):
        print("perf_check: no baseline in %s: record one with --update "
              "(benchmarks/update_perf_baseline.sh): skipped" % a.baseline)
        return SKIP
    for key, mine in (("compiler", a.compiler), ("build_type", a.build_type)):
        theirs = base.get(key, "")
        if mine and theirs and mine != theirs:
            print("perf_check: baseline recorded with %s '%s', this build is '%s': counts are "
                  "not comparable; record a baseline for this build "
                  "(benchmarks/update_perf_baseline.sh): skipped" % (key, theirs, mine))
            return SKIP

    ref = int(base["instructions"])
    ratio = ir / ref
    print("perf_check: %d instructions, baseline %d: ratio %.4f (margin +-%.0f %%)"
          % (ir, ref, ratio, 100 * margin))
    if ratio > 1.0 + margin:
        print("perf_check: FAIL: %.1f %% more instructions than the baseline. If the extra "
              "work is intended, record a new baseline (benchmarks/update_perf_baseline.sh) "
              "and say why in the commit." % (100 * (ratio - 1)))
        return 1
    if ratio < 1.0 - margin:
        print("perf_check: %.1f %% fewer instructions than the baseline: consider recording "
              "it (benchmarks/update_perf_baseline.sh)" % (100 * (1 - ratio)))
    print("perf_check: passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
