#!/usr/bin/env bash
# Runs the slope-sph micro-benchmarks and writes their results into OUT_DIR:
#   OUT_DIR/<binary>.json   Google Benchmark JSON (repetitions and their mean/median/stddev/cv)
#   OUT_DIR/<binary>.txt    the console output, with the summary tables
#   OUT_DIR/meta.txt        commit, date, load average before and after
#
#   benchmarks/run_benchmarks.sh OUT_DIR [--quick] [--build BUILD_DIR] [-- BENCHMARK_ARGS...]
#     --quick     the small sizes only, shorter minimum times (about 30 s instead of ~8 min)
#     --build     the CMake build to use (default: build); the binaries are built if missing
#     after --     passed to every binary, e.g. --benchmark_filter=CellList
# Compare two result folders with: /usr/bin/python3 benchmarks/compare.py OLD_DIR NEW_DIR
# The machines are shared and noisy: compare runs made back to back, and ratios within one run.
set -euo pipefail
src=$(cd "$(dirname "$0")/.." && pwd)
out=""; build="$src/build"; quick=(); extra=()
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) quick=(--quick) ;;
    --build) build=$(cd "$2" && pwd); shift ;;
    --) shift; extra=("$@"); break ;;
    -*) echo "run_benchmarks: unknown option $1" >&2; exit 2 ;;
    *) out=$1 ;;
  esac
  shift
done
[ -n "$out" ] || { sed -n '2,13p' "$0"; exit 2; }
[ -f "$build/CMakeCache.txt" ] || { echo "run_benchmarks: no CMake build in $build" >&2; exit 2; }
mkdir -p "$out"
binaries=(bench_neighbours bench_kernels bench_step)
cmake --build "$build" --target "${binaries[@]}" -j "$(nproc)" > "$out/build.log" 2>&1 || {
  tail -30 "$out/build.log"; exit 1; }
{
  echo "commit: $(git -C "$src" rev-parse --short HEAD 2>/dev/null || echo unknown)"
  echo "date: $(date -u +%Y-%m-%dT%H:%M:%SZ)"
  echo "cores: $(nproc)"
  echo "load before: $(cut -d' ' -f1-3 /proc/loadavg)"
  echo "options: ${quick[*]:-} ${extra[*]:-}"
} > "$out/meta.txt"
for b in "${binaries[@]}"; do
  echo "== $b"
  "$build/bin/$b" "${quick[@]}" --benchmark_out="$out/$b.json" --benchmark_out_format=json \
    --benchmark_color=false "${extra[@]}" | tee "$out/$b.txt"
done
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)" >> "$out/meta.txt"
echo "run_benchmarks: results in $out"
