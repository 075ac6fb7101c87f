#!/usr/bin/env bash
# Runs what the comparison report needs and writes each step into RESULTS_DIR/<step>/.
#
#   reports/run_comparison.sh RESULTS_DIR [--quick] [--threads N] [--no-bench] [--build DIR]
#                             [--jobs N] [--launch PREFIX] [--fos-launch PREFIX]
#
#     --quick      tiny resolutions (the ctest fixture, about 45 s with --jobs 2)
#     --threads N  OpenMP threads of slope-sph (default 1: the machines are shared)
#     --no-bench   do not run the quick micro-benchmarks nor the time-to-FOS benchmark (the
#                  report then shows the latest benchmark JSON it finds under RESULTS_DIR/bench,
#                  or "not available")
#     --build DIR  the CMake build holding bin/slope-sph, slope-fem, slope-lem, slope-exact
#                  (default: build)
#     --jobs N     up to N independent steps at once (default 1); the benchmarks run alone
#                  after them
#     --launch P   prefix of every single-process step, e.g. "srun --exclusive -n 1 -c 2"
#     --fos-launch P  prefix of the factor-of-safety steps, whose SRF runs spread over MPI
#                  ranks, e.g. "mpirun -n 4" or "srun --exclusive -n 4 -c 2" (docs/campaigns.md)
#
# A step that finished has RESULTS_DIR/<step>/.done and is skipped on a rerun, so a rerun is
# cheap; delete a step's folder to redo it. A step that fails is logged (RESULTS_DIR/<step>/log)
# and the others go on; the exit status is 1 when any step failed. The exact solutions and
# published values (RESULTS_DIR/exact/, from slope-exact) and the records are rewritten on
# every run. The full set, with the three-resolution FOS studies of the report's convergence
# section, is estimated at about 1.5 hours with --jobs 2 on 2 cores (docs/reports.md).
# Then: /usr/bin/python3 reports/make_report.py RESULTS_DIR OUT_DIR
set -uo pipefail
src=$(cd "$(dirname "$0")/.." && pwd)
results=""; quick=0; threads=1; bench=1; build="$src/build"; jobs=1; launch=""; fos_launch=""
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) quick=1 ;;
    --threads) threads=$2; shift ;;
    --no-bench) bench=0 ;;
    --build) build=$(cd "$2" && pwd); shift ;;
    --jobs) jobs=$2; shift ;;
    --launch) launch=$2; shift ;;
    --fos-launch) fos_launch=$2; shift ;;
    -h|--help) sed -n '2,26p' "$0"; exit 0 ;;
    -*) echo "run_comparison: unknown option $1" >&2; exit 2 ;;
    *) results=$1 ;;
  esac
  shift
done
[ -n "$results" ] || { sed -n '2,26p' "$0"; exit 2; }
[[ "$jobs" =~ ^[1-9][0-9]*$ ]] || { echo "run_comparison: --jobs: expected a positive integer, got '$jobs'" >&2; exit 2; }
mkdir -p "$results" || exit 2
results=$(cd "$results" && pwd)
sph="$build/bin/slope-sph"; fem="$build/bin/slope-fem"; lem="$build/bin/slope-lem"
exact="$build/bin/slope-exact"
for b in "$sph" "$fem" "$lem" "$exact"; do
  [ -x "$b" ] || { echo "run_comparison: $b missing: build first (./test.sh or scripts/build.sh)" >&2; exit 2; }
done
scenes="$src/verification/scenes"
cd "$src" || exit 2   # summary.json records the scene path relative to the repository
failed=()

# step NAME KIND -- COMMAND...: runs COMMAND with its output in RESULTS_DIR/NAME/ (the token
# @OUT in COMMAND is replaced by that folder) unless NAME/.done exists. KIND is recorded in
# NAME/meta.json together with the command, for the report. With --jobs N up to N steps run
# at once (in the background; `finish_steps` waits for them); a step prefixed by --launch or,
# for factor-of-safety steps, --fos-launch runs under that launcher. A failed step leaves
# NAME/.failed.
step() {
  local name=$1 kind=$2; shift 3
  local dir="$results/$name"
  if [ -f "$dir/.done" ]; then echo "run_comparison: $name: done before, skipped"; return 0; fi
  rm -rf "$dir"; mkdir -p "$dir"
  local args=() a prefix=$launch
  case "$kind" in fos_sph|fos_fem) prefix=$fos_launch ;; bench) prefix="" ;; esac
  # shellcheck disable=SC2206
  [ -n "$prefix" ] && args=($prefix)
  for a in "$@"; do args+=("${a//@OUT/$dir}"); done
  printf '{"step": "%s", "kind": "%s", "command": [' "$name" "$kind" > "$dir/meta.json"
  local first=1
  for a in "$@"; do
    [ $first -eq 1 ] || printf ', ' >> "$dir/meta.json"; first=0
    a=${a//\\/\\\\}; a=${a//\"/\\\"}
    printf '"%s"' "${a//$src\//}" >> "$dir/meta.json"
  done
  printf ']}\n' >> "$dir/meta.json"
  if [ "$jobs" -gt 1 ] && [ "$kind" != bench ]; then
    while [ "$(jobs -rp | wc -l)" -ge "$jobs" ]; do wait -n || true; done
    run_step "$name" "$dir" "${args[@]}" &
  else
    run_step "$name" "$dir" "${args[@]}"
  fi
}

run_step() {
  local name=$1 dir=$2; shift 2
  echo "run_comparison: $name ..."
  local t0=$SECONDS
  if "$@" > "$dir/log" 2>&1; then
    touch "$dir/.done"; echo "run_comparison: $name done in $((SECONDS - t0)) s"
  else
    local rc=$?
    # slope-fem fos exits 3 when the plan cannot bracket; its fos.json still holds the runs.
    echo "run_comparison: $name FAILED (exit $rc), see $dir/log" >&2; tail -5 "$dir/log" >&2
    echo "$rc" > "$dir/.failed"
  fi
}

# Waits for the steps running in the background and collects the failed ones.
finish_steps() {
  wait
  local f
  for f in "$results"/*/.failed; do
    [ -e "$f" ] || continue
    f=${f%/.failed}; failed+=("${f##*/}"); rm -f "$f"
  done
}

S=("$sph" run --threads "$threads" --quiet)
if [ $quick -eq 1 ]; then
  col_dx=(0.16 0.08); col_fine=0.08; fem_h=(0.4 0.2); slope_dx=0.16; slope_end=1.0; slope_int=0.25
  gl_h=(2.0); one_h=(0.4); gl_sph_dx=(1.0); one_sph_dx=(0.2); gl_tol=(); one_tol=(); one_fem_tol=()
else
  col_dx=(0.16 0.08 0.04); col_fine=0.04; fem_h=(0.4 0.2 0.1); slope_dx=0.08; slope_end=3.0; slope_int=0.5
  # The factors of safety at the grid-convergence study's resolutions
  # (verification/convergence/run_studies.sh), so that the report's convergence section has
  # three of each solver on both slopes: spacings that divide the domain's box, refinement
  # ratio 2, the SPH searches to tolerance 0.0025 (their differences between resolutions are
  # 0.001-0.006) and the one-crack FEM to 0.01.
  gl_h=(2.0 1.0 0.5); one_h=(0.1 0.05 0.025); gl_sph_dx=(0.5 0.25 0.125)
  one_sph_dx=(0.1 0.05 0.025)
  gl_tol=("--set" "strength_reduction.tolerance = 0.0025")
  one_tol=("--set" "strength_reduction.tolerance = 0.0025"); one_fem_tol=("--set" "strength_reduction.tolerance = 0.01")
fi

# 0. Exact solutions and published values, from their one home (reference_solutions/, through
#    slope-exact): the gravity column the report draws the SPH and FEM stresses against, and
#    the published factors of safety it quotes.
mkdir -p "$results/exact"
if ! { "$exact" column "$scenes/gravity_column.toml" --out "$results/exact/gravity_column.json" &&
       "$exact" published --out "$results/exact/published.json"; } > "$results/exact/log" 2>&1; then
  echo "run_comparison: slope-exact FAILED, see $results/exact/log" >&2; failed+=(exact)
fi

# 1. Gravity column: SPH treated at every dx, untreated at the finest; FEM at every h.
for dx in "${col_dx[@]}"; do
  step "column_sph_treated_dx$dx" column_sph -- "${S[@]}" "$scenes/gravity_column.toml" --out @OUT \
    --set "sph.dx = $dx"
done
# The paper's uncorrected scheme (sph.kernel_correction = "none"; the default is "bonet_lok")
# at every dx, for the accuracy-against-cost figure.
for dx in "${col_dx[@]}"; do
  step "column_sph_uncorrected_dx$dx" column_sph -- "${S[@]}" "$scenes/gravity_column.toml" --out @OUT \
    --set "sph.dx = $dx" --set 'sph.kernel_correction = "none"'
done
step "column_sph_untreated_dx$col_fine" column_sph -- "${S[@]}" "$scenes/gravity_column.toml" \
  --out @OUT --set "sph.dx = $col_fine" --set 'sph.boundary_treatment = "untreated"'
for h in "${fem_h[@]}"; do
  step "column_fem_h$h" column_fem -- "$fem" run "$scenes/gravity_column.toml" --out @OUT \
    --set "fem.element_size = $h"
done

# 2. Collapses (at the scenes' strength_reduction.srf), about six snapshots.
for s in one_crack three_cracks; do
  step "${s}_sph_dx$slope_dx" collapse_sph -- "${S[@]}" "$scenes/slope_$s.toml" --out @OUT \
    --set "sph.dx = $slope_dx" --set "sph.end_time = $slope_end" \
    --set "sph.output_interval = $slope_int"
done

# 3. Stress test of numerical stability (verification/stability/stability_suite.py; the quick
#    level, about 1-2 minutes on 2 cores): large-deformation runs of
#    verification/stability/scenes on 1 thread and, where a case says so, on 2, into
#    @OUT/<case>_t<threads>/, and @OUT/stability.json; it fails when a case fails. --quick (the
#    ctest fixture): its two cheapest cases only (ctest stability_quick runs them all).
stability_only=()
[ $quick -eq 1 ] && stability_only=(--only "cohesive slope SRF 2.0" "impact 14 m/s")
step stability stability -- /usr/bin/python3 "$src/verification/stability/stability_suite.py" "$sph" @OUT \
  --level quick "${stability_only[@]}"

# 4. Factors of safety: LEM, FEM and SPH on both slopes at every resolution.
step gl_lem lem -- "$lem" "$scenes/griffiths_lane_ex1.toml" --out @OUT/lem.json
step one_crack_lem lem -- "$lem" "$scenes/slope_one_crack.toml" --out @OUT/lem.json
for h in "${gl_h[@]}"; do
  step "gl_fem_fos_h$h" fos_fem -- "$fem" fos "$scenes/griffiths_lane_ex1.toml" --out @OUT \
    --set "fem.element_size = $h"
done
for h in "${one_h[@]}"; do
  step "one_crack_fem_fos_h$h" fos_fem -- "$fem" fos "$scenes/slope_one_crack.toml" --out @OUT \
    --set "fem.element_size = $h" "${one_fem_tol[@]}"
done
# Under --fos-launch the SRF runs go one per core of all ranks (slope-sph's default batch);
# otherwise --threads of them at a time.
if [ -n "$fos_launch" ]; then F=("$sph" fos --quiet); else F=("$sph" fos --parallel "$threads" --quiet); fi
for dx in "${gl_sph_dx[@]}"; do
  step "gl_sph_fos_dx$dx" fos_sph -- "${F[@]}" "$scenes/griffiths_lane_ex1.toml" --out @OUT \
    --set "sph.dx = $dx" "${gl_tol[@]}"
done
for dx in "${gl_sph_dx[@]}"; do
  step "gluncorrected_sph_fos_dx$dx" fos_sph -- "${F[@]}" "$scenes/griffiths_lane_ex1.toml" --out @OUT \
    --set "sph.dx = $dx" --set 'sph.kernel_correction = "none"' "${gl_tol[@]}"
done
for dx in "${one_sph_dx[@]}"; do
  step "one_crack_sph_fos_dx$dx" fos_sph -- "${F[@]}" "$scenes/slope_one_crack.toml" \
    --out @OUT --set "sph.dx = $dx" "${one_tol[@]}"
done

finish_steps

# 5. Time to a factor of safety (benchmarks/time_to_fos.py): slope-sph fos and slope-fem fos on
#    both slopes, back to back, alone (after the steps above); --quick: coarse resolutions.
if [ $bench -eq 1 ]; then
  ttf=(/usr/bin/python3 "$src/benchmarks/time_to_fos.py" --build "$build" --out @OUT)
  # Full: also the search as it was before the creep criterion (docs/fos.md), uncorrected, for
  # comparison.
  if [ $quick -eq 1 ]; then ttf+=(--quick); else
    ttf+=(--report --variant "before=--criterion threshold --equal-spacing --set sph.kernel_correction=\"none\""); fi
  step time_to_fos bench -- "${ttf[@]}"
fi

# 6. Micro-benchmarks (quick set, about 30 s; in --quick mode two tiny neighbour-search
#    benchmarks, run directly so that nothing is rebuilt).
if [ $bench -eq 1 ]; then
  if [ $quick -eq 1 ]; then
    if [ -x "$build/bin/bench_neighbours" ]; then
      step bench bench -- "$build/bin/bench_neighbours" --benchmark_out=@OUT/bench_neighbours.json \
        --benchmark_out_format=json --benchmark_color=false \
        '--benchmark_filter=(CellList|Nanoflann)/Query/1000/' --benchmark_min_time=0.01
    else
      echo "run_comparison: $build/bin/bench_neighbours missing: benchmarks skipped"
    fi
  else
    step bench bench -- "$src/benchmarks/run_benchmarks.sh" @OUT --quick --build "$build"
  fi
fi

finish_steps

# 7. Verification records: those the ctest cases wrote (a copy, refreshed every run), and the
#    report's own comparison records computed from the results above.
rm -rf "$results/records/ctest"
if compgen -G "$build/records/*.json" > /dev/null; then
  mkdir -p "$results/records/ctest" && cp "$build"/records/*.json "$results/records/ctest/"
fi
/usr/bin/python3 "$src/reports/write_records.py" "$results" || failed+=(records)

if [ ${#failed[@]} -gt 0 ]; then
  echo "run_comparison: failed steps: ${failed[*]}" >&2
  exit 1
fi
echo "run_comparison: results in $results"
