#!/usr/bin/env bash
# Runs what the comparison report needs and writes each step into RESULTS_DIR/<step>/.
#
#   reports/run_comparison.sh RESULTS_DIR [--level quick|standard|full] [--threads N] [--no-bench]
#                             [--build DIR] [--jobs N] [--launch PREFIX] [--fos-launch PREFIX]
#
#     --level L    the resolutions (docs/reports.md, Levels):
#                    standard (default, ./run.sh): every section from coarse triples (G&L SPH
#                      dx 2, 1, 0.5; one-crack SPH dx 0.4, 0.2, 0.1; FEM h 4, 2, 1 and
#                      0.4, 0.2, 0.1), the collapses at dx 0.08;
#                    full (./run.sh full): the grid-convergence study's resolutions
#                      (verification/convergence/run_studies.sh), hours on 2 cores;
#                    quick (the ctest fixture): one tiny resolution per solver, no triples.
#     --quick      the same as --level quick
#     --threads N  OpenMP threads of a slope-sph run, and SRF runs at a time of a slope-sph
#                  search (default: --jobs). The thread governor of slope-sph takes the second
#                  thread only while a core is free, so steps side by side share the cores and
#                  a step that runs alone takes them; results do not depend on the threads.
#     --no-bench   do not run the quick micro-benchmarks nor the time-to-FOS benchmark (the
#                  report then shows the latest benchmark JSON it finds under RESULTS_DIR/bench,
#                  or "not available")
#     --build DIR  the CMake build holding bin/slope-sph, slope-fem, slope-lem, slope-exact
#                  (default: build)
#     --jobs N     up to N independent steps at once (default: the number of cores); the
#                  benchmarks run alone after them
#     --launch P   prefix of every single-process step, e.g. "srun --exclusive -n 1 -c 2"
#     --fos-launch P  prefix of the factor-of-safety steps, whose SRF runs spread over MPI
#                  ranks, e.g. "mpirun -n 4" or "srun --exclusive -n 4 -c 2" (docs/campaigns.md)
#     --dry-run    list the steps that would run, longest first, with their estimated costs and
#                  the ETA, and run nothing (RESULTS_DIR is only read)
#
# The steps are queued, then run longest first (by the costs recorded in
# reports/step_costs.json, which reports/step_costs.py rewrites from a finished results
# folder), up to --jobs at a time; each start and end prints the steps done, running and left
# and an ETA from the recorded costs. A step that finished has RESULTS_DIR/<step>/.done (and
# its wall time in wall_s) and is skipped on a rerun, so a rerun is cheap; delete a step's
# folder to redo it. An SPH search that was interrupted (killed, or the machine went away)
# goes on where it stopped: its rerun passes --resume, which replays the SRF runs it had
# finished (fos_runs.json), and its wall_s is that of the rerun alone (meta.json says
# "resumed"); an exact-FOS step reuses the searches it had finished (its work/ folder). A step that fails is logged (RESULTS_DIR/<step>/log) and the others go
# on; the exit status is 1 when any step failed. RESULTS_DIR/campaign.json records the level,
# the commit and the date. The exact solutions and published values (RESULTS_DIR/exact/, from
# slope-exact) and the records are rewritten on every run.
# Then: /usr/bin/python3 reports/make_report.py RESULTS_DIR OUT_DIR
set -uo pipefail
src=$(cd "$(dirname "$0")/.." && pwd)
results=""; level=standard; threads=""; bench=1; build="$src/build"; jobs=$(nproc); launch=""; fos_launch=""; dry=0
usage() { sed -n '2,41p' "$0"; }
while [ $# -gt 0 ]; do
  case "$1" in
    --level) level=$2; shift ;;
    --quick) level=quick ;;
    --threads) threads=$2; shift ;;
    --no-bench) bench=0 ;;
    --build) build=$(cd "$2" && pwd); shift ;;
    --jobs) jobs=$2; shift ;;
    --launch) launch=$2; shift ;;
    --fos-launch) fos_launch=$2; shift ;;
    --dry-run) dry=1 ;;
    -h|--help) usage; exit 0 ;;
    -*) echo "run_comparison: unknown option $1" >&2; exit 2 ;;
    *) results=$1 ;;
  esac
  shift
done
[ -n "$results" ] || { usage; exit 2; }
case "$level" in quick|standard|full) ;; *) echo "run_comparison: --level: expected quick, standard or full, got '$level'" >&2; exit 2 ;; esac
[[ "$jobs" =~ ^[1-9][0-9]*$ ]] || { echo "run_comparison: --jobs: expected a positive integer, got '$jobs'" >&2; exit 2; }
[ -n "$threads" ] || threads=$jobs
[[ "$threads" =~ ^[1-9][0-9]*$ ]] || { echo "run_comparison: --threads: expected a positive integer, got '$threads'" >&2; exit 2; }
[ $dry -eq 1 ] || mkdir -p "$results" || exit 2
[ -d "$results" ] && results=$(cd "$results" && pwd)
sph="$build/bin/slope-sph"; fem="$build/bin/slope-fem"; lem="$build/bin/slope-lem"
exact="$build/bin/slope-exact"
for b in "$sph" "$fem" "$lem" "$exact"; do
  [ -x "$b" ] || { echo "run_comparison: $b missing: build first (./test.sh or scripts/build.sh)" >&2; exit 2; }
done
scenes="$src/verification/scenes"
cd "$src" || exit 2   # summary.json records the scene path relative to the repository
failed=()
campaign_t0=$EPOCHREALTIME

# The campaign's record: level, commit (with "-dirty" for uncommitted changes), date, cores.
commit=$(git -C "$src" rev-parse --short HEAD 2>/dev/null || echo unknown)
[ -n "$(git -C "$src" status --porcelain --untracked-files=no 2>/dev/null)" ] && commit="$commit-dirty"
write_campaign() {  # STATUS [WALL_S]
  printf '{"schema": "slope-campaign/1", "level": "%s", "commit": "%s", "date": "%s", "jobs": %s, "threads": %s, "status": "%s"%s}\n' \
    "$level" "$commit" "$(date -u +%Y-%m-%dT%H:%M:%SZ)" "$jobs" "$threads" "$1" \
    "${2:+, \"wall_time_s\": $2}" > "$results/campaign.json.tmp" && mv "$results/campaign.json.tmp" "$results/campaign.json"
}
[ $dry -eq 1 ] || write_campaign running

# The cost of each queued step (seconds): recorded for this level in reports/step_costs.json,
# scaled from another spacing of the same step, or unknown (60 s); step_costs.py says how.
declare -A COST COST_HOW

# step NAME KIND -- COMMAND...: queues COMMAND with its output in RESULTS_DIR/NAME/ (the token
# @OUT in COMMAND is replaced by that folder) unless NAME/.done exists. KIND is recorded in
# NAME/meta.json together with the command, for the report. A step prefixed by --launch or,
# for factor-of-safety steps, --fos-launch runs under that launcher. `run_queue` runs them.
QUEUE=()
declare -A QCMD
step() {
  local name=$1 kind=$2; shift 3
  local dir="$results/$name"
  if [ -f "$dir/.done" ]; then echo "run_comparison: $name: done before, skipped"; return 0; fi
  if [ $dry -eq 1 ]; then QUEUE+=("$name"); return 0; fi
  local resume=()
  if [ "$kind" = fos_sph ] && [ -f "$dir/fos_runs.json" ]; then
    resume=(--resume); rm -f "$dir/.failed" "$dir/.finished"
  elif { [ "$kind" = exact_fos ] || [ "$kind" = benchmark_suite ]; } && [ -d "$dir/work" ]; then
    rm -f "$dir/.failed" "$dir/.finished"  # exact_fos.py reuses the searches it finished (work/)
  else
    rm -rf "$dir"; mkdir -p "$dir"
  fi
  set -- "$@" "${resume[@]}"
  local args=() a prefix=$launch
  case "$kind" in fos_sph|fos_fem) prefix=$fos_launch ;; bench) prefix="" ;; esac
  # shellcheck disable=SC2206
  [ -n "$prefix" ] && args=($prefix)
  for a in "$@"; do args+=("${a//@OUT/$dir}"); done
  printf '{"step": "%s", "kind": "%s", "level": "%s", "command": [' "$name" "$kind" "$level" > "$dir/meta.json"
  local first=1
  for a in "$@"; do
    [ $first -eq 1 ] || printf ', ' >> "$dir/meta.json"; first=0
    a=${a//\\/\\\\}; a=${a//\"/\\\"}
    printf '"%s"' "${a//$src\//}" >> "$dir/meta.json"
  done
  printf '], "resumed": %s}\n' "$([ ${#resume[@]} -gt 0 ] && echo true || echo false)" >> "$dir/meta.json"
  QUEUE+=("$name"); QCMD[$name]=$(printf '%q ' "${args[@]}")
}

# Runs one queued step (in the background): NAME/log, and NAME/.done with NAME/wall_s, or
# NAME/.failed with the exit status; NAME/.finished either way.
run_step() {
  local name=$1 dir="$results/$1" t0=$EPOCHREALTIME
  eval "set -- ${QCMD[$name]}"
  if "$@" > "$dir/log" 2>&1; then
    awk -v a="$t0" -v b="$EPOCHREALTIME" 'BEGIN { printf "%.1f\n", b - a }' > "$dir/wall_s"
    touch "$dir/.done"
  else
    local rc=$?
    # slope-fem fos exits 3 when the plan cannot bracket; its fos.json still holds the runs.
    echo "run_comparison: $name FAILED (exit $rc), see $dir/log" >&2; tail -5 "$dir/log" >&2
    echo "$rc" > "$dir/.failed"
  fi
  touch "$dir/.finished"
}

mmss() { printf '%d min %02d s' $(($1 / 60)) $(($1 % 60)); }

# run_queue MAX: runs the queued steps longest first (recorded cost; 60 s where none is
# recorded), up to MAX at a time, printing at each start and end the steps done, running and
# to go and the ETA: the recorded cost of the steps to go and what is left of the running
# ones, spread over the MAX slots, and at least the longest of them.
run_queue() {
  local max=$1 name order=() running=() still n c r how
  [ ${#QUEUE[@]} -gt 0 ] || return 0
  while read -r n c how; do COST[$n]=$c; COST_HOW[$n]=$how; done < <(
    /usr/bin/python3 "$src/reports/step_costs.py" --estimate "$level" "${QUEUE[@]}")
  mapfile -t order < <(for name in "${QUEUE[@]}"; do echo "${COST[$name]:-60} $name"; done |
                       sort -s -k1,1gr | cut -d' ' -f2)
  local total=${#order[@]} next=0 ndone=0 unknown=0 scaled=0
  for name in "${order[@]}"; do
    case "${COST_HOW[$name]:-none}" in none) unknown=$((unknown + 1)) ;; scaled) scaled=$((scaled + 1)) ;; esac
  done
  local basis="recorded costs"
  [ $scaled -gt 0 ] && basis="$basis, $scaled scaled from other spacings"
  [ $unknown -gt 0 ] && basis="$basis, $unknown unknown (60 s)"
  declare -A T0
  progress() {  # WHAT
    local left=0 longest=0 k
    for ((k = next; k < total; k++)); do left=$((left + ${COST[${order[$k]}]:-60})); done
    for n in "${running[@]}"; do
      r=$(( ${COST[$n]:-60} - (SECONDS - T0[$n]) )); [ $r -lt 0 ] && r=0
      left=$((left + r)); [ $r -gt $longest ] && longest=$r
    done
    local eta=$(( (left + max - 1) / max )); [ $eta -lt $longest ] && eta=$longest
    echo "run_comparison: [$ndone/$total done, ${#running[@]} running, $((total - next)) to go] $1; ETA $(mmss $eta)"
  }
  reap() {  # takes the finished steps off the running list, then says so
    local ended=()
    still=()
    for n in "${running[@]}"; do
      if [ -f "$results/$n/.finished" ]; then ended+=("$n"); else still+=("$n"); fi
    done
    running=("${still[@]}")
    for n in "${ended[@]}"; do
      ndone=$((ndone + 1))
      if [ -f "$results/$n/.done" ]; then
        progress "$n done in $(cat "$results/$n/wall_s") s (estimated ${COST[$n]} s)"
      else
        progress "$n FAILED"
      fi
    done
  }
  echo "run_comparison: $total steps, up to $max at a time, longest first; ETA from $basis"
  if [ $dry -eq 1 ]; then
    for name in "${order[@]}"; do printf 'run_comparison:   %-36s %6s s  %s\n' "$name" "${COST[$name]}" "${COST_HOW[$name]}"; done
    progress "dry run, nothing started"
    QUEUE=()
    return 0
  fi
  while [ $next -lt $total ] || [ ${#running[@]} -gt 0 ]; do
    if [ $next -lt $total ] && [ ${#running[@]} -lt "$max" ]; then
      name=${order[$next]}; next=$((next + 1)); T0[$name]=$SECONDS
      run_step "$name" &
      running+=("$name")
      progress "$name started"
    else
      wait -n 2> /dev/null || true
      reap
    fi
  done
  QUEUE=()
}

# Waits for the queued steps and collects the failed ones.
finish_steps() {
  run_queue "$1"
  local f
  for f in "$results"/*/.failed; do
    [ -e "$f" ] || continue
    rm -f "$f"; f=${f%/.failed}; failed+=("${f##*/}")
  done
}

S=("$sph" run --threads "$threads" --quiet)
case $level in
  quick)
    col_dx=(0.16 0.08); col_fine=0.08; fem_h=(0.4 0.2); slope_dx=0.16; slope_end=1.0; slope_int=0.25
    gl_h=(2.0); one_h=(0.4); gl_sph_dx=(1.0); one_sph_dx=(0.2); gl_tol=(); one_tol=(); one_fem_tol=() ;;
  standard)
    # Coarse triples, refinement ratio 2, of spacings that divide the domain's box: enough for
    # every section (the convergence section's order and band included), in minutes. dx 2 and 1
    # on G&L lie outside the asymptotic range (docs/verification.md): the report says which
    # level each figure comes from, and takes the full level's triples where they exist.
    col_dx=(0.16 0.08 0.04); col_fine=0.04; fem_h=(0.4 0.2 0.1); slope_dx=0.08; slope_end=3.0; slope_int=0.5
    gl_h=(4.0 2.0 1.0); one_h=(0.4 0.2 0.1); gl_sph_dx=(2.0 1.0 0.5); one_sph_dx=(0.4 0.2 0.1)
    gl_tol=(); one_tol=(); one_fem_tol=() ;;
  full)
    col_dx=(0.16 0.08 0.04); col_fine=0.04; fem_h=(0.4 0.2 0.1); slope_dx=0.08; slope_end=3.0; slope_int=0.5
    # The factors of safety at the grid-convergence study's resolutions
    # (verification/convergence/run_studies.sh): spacings that divide the domain's box,
    # refinement ratio 2, the SPH searches to tolerance 0.0025 (their differences between
    # resolutions are 0.001-0.006) and the one-crack FEM to 0.01.
    gl_h=(2.0 1.0 0.5); one_h=(0.1 0.05 0.025); gl_sph_dx=(0.5 0.25 0.125)
    one_sph_dx=(0.1 0.05 0.025)
    gl_tol=("--set" "strength_reduction.tolerance = 0.0025")
    one_tol=("--set" "strength_reduction.tolerance = 0.0025"); one_fem_tol=("--set" "strength_reduction.tolerance = 0.01") ;;
esac
# 0. Exact solutions and published values, from their one home (reference_solutions/, through
#    slope-exact): the gravity column the report draws the SPH and FEM stresses against, and
#    the published factors of safety it quotes.
if [ $dry -eq 0 ]; then
mkdir -p "$results/exact"
if ! { "$exact" column "$scenes/gravity_column.toml" --out "$results/exact/gravity_column.json" &&
       "$exact" published --out "$results/exact/published.json"; } > "$results/exact/log" 2>&1; then
  echo "run_comparison: slope-exact FAILED, see $results/exact/log" >&2; failed+=(exact)
fi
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
  step "column_fem_h$h" column_fem -- "$fem" run "$scenes/gravity_column.toml" --threads 1 --out @OUT \
    --set "fem.element_size = $h"
done

# 2. Collapses (at the scenes' strength_reduction.srf), about six snapshots.
for s in one_crack three_cracks; do
  step "${s}_sph_dx$slope_dx" collapse_sph -- "${S[@]}" "$scenes/slope_$s.toml" --out @OUT \
    --set "sph.dx = $slope_dx" --set "sph.end_time = $slope_end" \
    --set "sph.output_interval = $slope_int"
done

# 3. Stress test of numerical stability (verification/stability/stability_suite.py; the quick
#    level of the suite, about 1-2 minutes on 2 cores): large-deformation runs of
#    verification/stability/scenes on 1 thread and, where a case says so, on 2, into
#    @OUT/<case>_t<threads>/, and @OUT/stability.json; it fails when a case fails. Level full
#    runs all its cases, standard three (the a = 0.5 column, the cohesive slope, the 14 m/s
#    impact), quick (the ctest fixture) the two cheapest (ctest stability_quick runs them all).
stability_only=()
[ "$level" = quick ] && stability_only=(--only "cohesive slope SRF 2.0" "impact 14 m/s")
[ "$level" = standard ] && stability_only=(--only "column a=0.5" "cohesive slope SRF 2.0" "impact 14 m/s")
step stability stability -- /usr/bin/python3 "$src/verification/stability/stability_suite.py" "$sph" @OUT \
  --level quick "${stability_only[@]}"

# 3a. Validation of the collapse against laboratory rod columns
#     (verification/validation/granular_validation.py at the campaign's level: quick the a = 1
#     column at dx 0.005, standard the family at dx 0.004, full at dx 0.002 with the resolution
#     study), into @OUT/<case>/ and @OUT/validation.json; it fails when a judged check fails.
step validation validation -- /usr/bin/python3 "$src/verification/validation/granular_validation.py" "$sph" @OUT \
  --level "$level" --jobs 1

# 3b. Exact factors of safety (verification/exact_fos/exact_fos.py, at this level: quick one
#    coarse spacing, standard the coarse triples, full the ladders): one step per solver
#    configuration, so that they run side by side; the report merges their exact_fos.json.
#    The quick level (the report fixture) runs them at spacing 2 m, not judged.
case $level in full) exact_configs=(sph fem_adaptive fem_q8 fem_q8_reduced fem_q9p1) ;; standard) exact_configs=(sph fem_adaptive fem_q8 fem_q8_reduced fem_q9p1) ;; *) exact_configs=(sph fem_q9p1) ;; esac
exact_opt=(); [ "$level" = quick ] && exact_opt=(--spacing 2.0)
for c in "${exact_configs[@]}"; do
  step "exact_fos_$c" exact_fos -- /usr/bin/python3 "$src/verification/exact_fos/exact_fos.py" --build "$build" \
    --out @OUT --level "$level" --solver "$c" "${exact_opt[@]}"
done

# 3c. The published benchmark suite (verification/benchmarks/benchmarks.py, docs/benchmarks.md)
#    into @OUT/benchmarks.json; it fails only on a crash, a missing result or a solver's passes
#    below the measured floor, not on a case's verdict. One level below the campaign's, since
#    the suite's SPH searches are long (its standard level: 18 cases at dx 0.5, hours on one
#    core): quick (the report fixture) the LEM of the suite's quick cases (under a second),
#    standard the suite's quick level (4 cases, about 4 minutes), full its standard level.
case $level in full) bench_opt=(--level standard) ;; standard) bench_opt=(--level quick) ;; *) bench_opt=(--level quick --solver lem) ;; esac
step benchmark_suite benchmark_suite -- /usr/bin/python3 "$src/verification/benchmarks/benchmarks.py" --build "$build" \
  --out @OUT "${bench_opt[@]}"

# 4. Factors of safety: LEM, FEM and SPH on both slopes at every resolution. The FEM ladders of
#    these non-associated slopes keep the 8-node displacement element (the convergence studies'
#    element, verification/convergence/run_studies.sh): it converges at first order, the
#    default Q9/P1 at about 0.4 (docs/fem_reference.md).
#    Each FEM step runs on one thread (slope-fem --threads 1): the campaign runs its steps side
#    by side, one per core.
fem_q8=(--set 'fem.quadratic = "serendipity"' --set 'fem.volumetric_strain = "gauss_point"')
step gl_lem lem -- "$lem" "$scenes/griffiths_lane_ex1.toml" --out @OUT/lem.json
step one_crack_lem lem -- "$lem" "$scenes/slope_one_crack.toml" --out @OUT/lem.json
for h in "${gl_h[@]}"; do
  step "gl_fem_fos_h$h" fos_fem -- "$fem" fos "$scenes/griffiths_lane_ex1.toml" --threads 1 --out @OUT \
    --set "fem.element_size = $h" "${fem_q8[@]}"
done
for h in "${one_h[@]}"; do
  step "one_crack_fem_fos_h$h" fos_fem -- "$fem" fos "$scenes/slope_one_crack.toml" --threads 1 --out @OUT \
    --set "fem.element_size = $h" "${one_fem_tol[@]}" "${fem_q8[@]}"
done
# Under --fos-launch the SRF runs go one per core of all ranks (slope-sph's default batch);
# otherwise --threads of them at a time (a search beside another shares the cores with it, one
# that runs alone has them all).
if [ -n "$fos_launch" ]; then F=("$sph" fos --quiet); else F=("$sph" fos --parallel "$threads" --quiet); fi
for dx in "${gl_sph_dx[@]}"; do
  step "gl_sph_fos_dx$dx" fos_sph -- "${F[@]}" "$scenes/griffiths_lane_ex1.toml" --out @OUT \
    --set "sph.dx = $dx" "${gl_tol[@]}"
done
for dx in "${one_sph_dx[@]}"; do
  step "one_crack_sph_fos_dx$dx" fos_sph -- "${F[@]}" "$scenes/slope_one_crack.toml" \
    --out @OUT --set "sph.dx = $dx" "${one_tol[@]}"
done

finish_steps "$jobs"

# 5. Time to a factor of safety (benchmarks/time_to_fos.py): slope-sph fos and slope-fem fos on
#    both slopes, back to back, alone (after the steps above); --quick: coarse resolutions.
if [ $bench -eq 1 ]; then
  # The converged FOS of each configuration: the estimate of this campaign's own triples (step 4).
  ttf=(/usr/bin/python3 "$src/benchmarks/time_to_fos.py" --build "$build" --out @OUT --converged "$results")
  # Full: the cases at matched accuracy (each solver within 0.01 of its converged FOS, about 10
  # minutes on 2 cores), the search as it was before the creep criterion (docs/fos.md),
  # uncorrected, for comparison, and the vertical cut against its exact FOS (--exact).
  if [ "$level" != full ]; then ttf+=(--quick); else
    ttf+=(--exact --variant "before=--criterion threshold --equal-spacing --set sph.kernel_correction=\"none\""); fi
  step time_to_fos bench -- "${ttf[@]}"
fi

# 6. Micro-benchmarks (quick set, about 30 s; in --quick mode two tiny neighbour-search
#    benchmarks, run directly so that nothing is rebuilt).
if [ $bench -eq 1 ]; then
  if [ "$level" = quick ]; then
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

finish_steps 1
[ $dry -eq 1 ] && exit 0

# 7. Verification records: those the ctest cases wrote (a copy, refreshed every run), and the
#    report's own comparison records computed from the results above.
rm -rf "$results/records/ctest"
if compgen -G "$build/records/*.json" > /dev/null; then
  mkdir -p "$results/records/ctest" && cp "$build"/records/*.json "$results/records/ctest/"
fi
/usr/bin/python3 "$src/reports/write_records.py" "$results" || failed+=(records)

wall=$(awk -v a="$campaign_t0" -v b="$EPOCHREALTIME" 'BEGIN { printf "%.0f", b - a }')
if [ ${#failed[@]} -gt 0 ]; then
  write_campaign failed "$wall"
  echo "run_comparison: failed steps: ${failed[*]}" >&2
  exit 1
fi
write_campaign completed "$wall"
echo "run_comparison: results in $results (level $level, $(mmss "$wall"))"
