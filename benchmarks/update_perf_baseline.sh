#!/usr/bin/env bash
# Records the instruction count of perf_probe as the new baseline of the perf check
# (benchmarks/perf_baseline.json), on purpose: after a change that is meant to cost more (or
# that made the code faster), say why in the commit that carries the new baseline.
#   benchmarks/update_perf_baseline.sh [BUILD_DIR]     default BUILD_DIR: build
# The build must be a Release build (the baseline records compiler and build type; CI compares
# only like with like). Needs valgrind.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
[ -f "$build/CMakeCache.txt" ] || { echo "update_perf_baseline: no CMake build in $build" >&2; exit 2; }
cmake --build "$build" --target perf_probe -j "$(nproc)"
sh "$build/benchmarks/perf_check.sh" --update
# Confirm: the check passes against what was just recorded.
sh "$build/benchmarks/perf_check.sh"
