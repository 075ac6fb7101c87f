#!/usr/bin/env bash
# Speed-up of 2 threads over 1, on an idle machine and with another process busy on one core
# (issue 12): a 2-thread run must never be slower than 1 thread.
#
#   benchmarks/thread_contention.sh OUT_DIR [--build BUILD_DIR] [--quick]
#
# Three phases, one after the other, in one go:
#   idle        nothing else started by this script
#   busy        a competing busy loop (sh -c 'while :; do :; done') on the machine
#   busy_fixed  the same, with the solver's thread governor off (SLOPE_ADAPTIVE_THREADS=0:
#               always the full team), to show what the governor avoids
# In each: bench_step's Step/{elastic,yielding}/{1e4,1e5}/threads:{1,2} (wall time; 9
# repetitions of each row, interleaved in a random order, and the ratio of the medians: a 1e5
# repetition is 6 steps, and with 3 of them the machine's drift alone moved a ratio by 10 %), and the
# three-crack scene (verification/scenes/slope_three_cracks.toml at its dx = 0.04: 4345 real
# and 2250 dummy particles) run by slope-sph for a fixed simulated time on 1 and 2 threads,
# alternately, 3 times each (the medians are compared; every run is recorded). In the idle
# phase also two 1-thread scene runs side by side: the machine's ceiling for two of anything.
# Writes OUT_DIR/contention.json (every figure, the commit, the start time, the load average
# before each phase; the last record run is benchmarks/thread_contention_measured.json) and
# OUT_DIR/contention.txt (a table), and the raw outputs beside them. The machine is never
# quite idle where it is shared: read the load averages beside the ratios.
# --quick: the 1e4 size only and a shorter scene run.
set -euo pipefail
src=$(cd "$(dirname "$0")/.." && pwd)
out=""; build="$src/build"; quick=0
while [ $# -gt 0 ]; do
  case "$1" in
    --build) build=$(cd "$2" && pwd); shift ;;
    --quick) quick=1 ;;
    -*) echo "thread_contention: unknown option $1" >&2; exit 2 ;;
    *) out=$1 ;;
  esac
  shift
done
[ -n "$out" ] || { sed -n '2,23p' "$0"; exit 2; }
[ -x "$build/bin/bench_step" ] && [ -x "$build/bin/slope-sph" ] || {
  echo "thread_contention: build bench_step and slope-sph in $build first" >&2; exit 2; }
mkdir -p "$out"
out=$(cd "$out" && pwd)
if [ $quick = 1 ]; then
  filter='Step/(elastic|yielding)/10000/threads:[12]/'
  step_reps=3
  scene_time=(--set "sph.geostatic_time = 0.01" --set "sph.end_time = 0.02")
  scene_reps=1
else
  filter='Step/(elastic|yielding)/(10000|100000)/threads:[12]/'
  step_reps=9
  scene_time=(--set "sph.geostatic_time = 0.05" --set "sph.end_time = 0.15")
  scene_reps=3
fi
scene="$src/verification/scenes/slope_three_cracks.toml"
busy=""
stop_busy() { if [ -n "$busy" ]; then kill "$busy" 2>/dev/null || true; wait "$busy" 2>/dev/null || true; busy=""; fi; }
trap stop_busy EXIT

phase() {  # name, then env assignments for the measured programs
  local name=$1; shift
  cut -d' ' -f1-3 /proc/loadavg > "$out/$name.load"
  env "$@" "$build/bin/bench_step" --repetitions "$step_reps" --benchmark_filter="$filter" \
    --benchmark_out="$out/$name.step.json" \
    --benchmark_out_format=json --benchmark_color=false > "$out/$name.step.txt" 2>&1
  # The scene alternately on 1 and 2 threads, scene_reps times each: the machine's speed
  # drifts by tens of percent over minutes, so the medians are compared, not one run each.
  local r t t0 t1
  for r in $(seq 1 "$scene_reps"); do
    for t in 1 2; do
      t0=$(date +%s.%N)
      env "$@" "$build/bin/slope-sph" run "$scene" --out "$out/$name.scene$t.$r" --threads "$t" --quiet \
        --no-fields "${scene_time[@]}" > "$out/$name.scene$t.$r.log" 2>&1
      t1=$(date +%s.%N)
      echo "$t0 $t1" > "$out/$name.scene$t.$r.time"
    done
  done
  if [ "$name" = idle ]; then
    # The machine's own ceiling: two 1-thread runs side by side, which share nothing but the
    # machine (memory bandwidth, caches, clock, the host's scheduling). Their throughput
    # against one run alone bounds what two threads of one run can gain here.
    env "$@" "$build/bin/slope-sph" run "$scene" --out "$out/$name.pair_a" --threads 1 --quiet \
      --no-fields "${scene_time[@]}" > "$out/$name.pair_a.log" 2>&1 &
    local pa=$!
    env "$@" "$build/bin/slope-sph" run "$scene" --out "$out/$name.pair_b" --threads 1 --quiet \
      --no-fields "${scene_time[@]}" > "$out/$name.pair_b.log" 2>&1
    wait "$pa"
  fi
  cut -d' ' -f1-3 /proc/loadavg > "$out/$name.load_after"
}

started=$(date -u +%Y-%m-%dT%H:%M:%SZ)
echo "thread_contention: idle phase"
phase idle
echo "thread_contention: busy phase (a competing busy loop)"
timeout 3600 sh -c 'while :; do :; done' &
busy=$!
sleep 2
phase busy
echo "thread_contention: busy phase, thread governor off"
phase busy_fixed SLOPE_ADAPTIVE_THREADS=0
stop_busy

COMMIT=$(git -C "$src" rev-parse --short HEAD 2>/dev/null || echo unknown) STARTED=$started \
SCENE_REPS=$scene_reps /usr/bin/python3 - "$out" <<'PY'
import json, os, sys
out = sys.argv[1]
record = {"what": "2-thread against 1-thread wall time, idle and with a competing busy loop",
          "commit": os.environ["COMMIT"], "started": os.environ["STARTED"],
          "cores": os.cpu_count(), "phases": {}}
lines = []
for name in ("idle", "busy", "busy_fixed"):
    ph = {"load_before": open(f"{out}/{name}.load").read().split(),
          "load_after": open(f"{out}/{name}.load_after").read().split(), "step": {}, "scene": {}}
    bench = json.load(open(f"{out}/{name}.step.json"))
    medians = {b["run_name"]: b["ns_per_particle"] for b in bench["benchmarks"]
               if b.get("aggregate_name") == "median"}
    # The governor's choice: the fraction of the timed steps of each repetition on the full team.
    teams = {}
    for b in bench["benchmarks"]:
        if b.get("run_type") == "iteration":
            teams.setdefault(b["run_name"], []).append(b.get("full_team"))
    for run, ns in sorted(medians.items()):
        if "threads:1" not in run:
            continue
        run2 = run.replace("threads:1", "threads:2")
        two = medians.get(run2)
        key = run.split("/threads")[0]
        ph["step"][key] = {"ns_per_particle_1": ns, "ns_per_particle_2": two,
                           "speedup": ns / two if two else None,
                           "full_team_2": teams.get(run2, [])}
    wall = {}
    reps = int(os.environ["SCENE_REPS"])
    for t in (1, 2):
        walls, process, teams = [], [], []
        for r in range(1, reps + 1):
            t0, t1 = map(float, open(f"{out}/{name}.scene{t}.{r}.time").read().split())
            summary = json.load(open(f"{out}/{name}.scene{t}.{r}/summary.json"))
            walls.append(summary["wall_time_s"])  # the run loop (geostatic stage and run)
            process.append(t1 - t0)
            teams.append(summary.get("threads", {}).get("steps_on_full_team"))
            ph["scene"][f"steps_{t}"] = summary.get("steps")
        wall[t] = sorted(walls)[len(walls) // 2]  # median
        ph["scene"][f"wall_s_{t}"] = wall[t]
        ph["scene"][f"wall_s_{t}_runs"] = walls
        ph["scene"][f"process_s_{t}_runs"] = process
        ph["scene"][f"steps_on_full_team_{t}_runs"] = teams
    ph["scene"]["speedup"] = wall[1] / wall[2]
    ph["scene"]["speedups_per_pair"] = [a / b for a, b in zip(ph["scene"]["wall_s_1_runs"],
                                                              ph["scene"]["wall_s_2_runs"])]
    if name == "idle":
        side = [json.load(open(f"{out}/idle.pair_{x}/summary.json"))["wall_time_s"] for x in "ab"]
        # Two runs' work in the time of the slower one, against one run's work alone.
        ph["scene"]["side_by_side_wall_s"] = side
        ph["scene"]["ceiling"] = 2.0 * wall[1] / max(side)
    record["phases"][name] = ph
    lines.append(f"{name}: load {' '.join(ph['load_before'])} -> {' '.join(ph['load_after'])}")
    for key, v in ph["step"].items():
        lines.append(f"  {key:28s} 1 thread {v['ns_per_particle_1']:8.0f}  2 threads "
                     f"{v['ns_per_particle_2']:8.0f} ns/particle  speed-up {v['speedup']:.2f}x"
                     f"  (medians; 2-thread row on the full team: "
                     f"{sum(v['full_team_2']) / max(len(v['full_team_2']), 1):.2f} of its steps)")
    lines.append(f"  {'three-crack scene (median)':28s} 1 thread {wall[1]:8.2f}  2 threads {wall[2]:8.2f} s"
                 f"            speed-up {ph['scene']['speedup']:.2f}x (pairs: "
                 + ", ".join(f"{x:.2f}" for x in ph["scene"]["speedups_per_pair"]) + ")")
    if "ceiling" in ph["scene"]:
        lines.append(f"  {'machine ceiling':28s} two 1-thread scene runs side by side: "
                     + ", ".join(f"{x:.2f}" for x in ph["scene"]["side_by_side_wall_s"])
                     + f" s: {ph['scene']['ceiling']:.2f}x the work of one run alone")
json.dump(record, open(f"{out}/contention.json", "w"), indent=1)
open(f"{out}/contention.txt", "w").write("\n".join(lines) + "\n")
print("\n".join(lines))
PY
echo "thread_contention: results in $out"
