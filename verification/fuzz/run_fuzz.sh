#!/usr/bin/env bash
# Builds the scene-reader fuzz target with clang (libFuzzer, ASan, UBSan; toml++ header-only
# and instrumented; NDEBUG as in the product, so toml++'s debug assertions are not compiled in) and runs it for SECONDS on a copy of the seed corpus (the verification scenes
# and verification/fuzz/seeds) with the scene dictionary. ctest fuzz_scene_reader runs it for 30 s
# (label quick); longer: verification/fuzz/run_fuzz.sh build/fuzz 3600.
#   run_fuzz.sh WORK_DIR SECONDS        a campaign of SECONDS (random seed)
#   run_fuzz.sh WORK_DIR --runs N      N inputs from seed 1: the same inputs on every machine with
#                                      the same compiler and corpus (what ctest runs)
# Exit 0 when nothing was found; libFuzzer's exit code (and the crashing input in WORK_DIR) else;
# 77 (skipped) when no clang++ with libFuzzer is installed.
set -uo pipefail
src=$(cd "$(dirname "$0")/../.." && pwd)
work=$(mkdir -p "${1:?usage: run_fuzz.sh WORK_DIR SECONDS}" && cd "$1" && pwd) || exit 2
if [ "${2:-}" = "--runs" ]; then
  limit=(-runs="${3:?usage: run_fuzz.sh WORK_DIR --runs N}" -seed=1); what="${3} inputs from seed 1"
else
  limit=(-max_total_time="${2:?usage: run_fuzz.sh WORK_DIR SECONDS}"); what="${2} s"
fi
cxx=$(command -v clang++ || true)
[ -n "$cxx" ] || { echo "run_fuzz: clang++ not installed: skipped"; exit 77; }
mkdir -p "$work/corpus" "$work/findings"
exe="$work/fuzz_scene_reader"
sources=("$src/verification/fuzz/fuzz_scene_reader.cpp" "$src"/scene/scene_reader.cpp "$src"/scene/scene_rules.cpp
         "$src"/scene/strength.cpp "$src"/scene/toml_precheck.cpp)
newest=$(ls -t "${sources[@]}" "$src"/scene/*.h "$0" | head -1)
if [ ! -x "$exe" ] || [ "$newest" -nt "$exe" ]; then
  echo "run_fuzz: building $exe"
  if ! "$cxx" -std=c++17 -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
      -DNDEBUG -DTOML_HEADER_ONLY=1 -DTOML_EXCEPTIONS=1 -I"$src/scene" "${sources[@]}" -o "$exe" 2> "$work/build.log"; then
    if grep -q "fuzzer" "$work/build.log" && grep -qi "cannot find\|no such file" "$work/build.log"; then
      echo "run_fuzz: clang++ has no libFuzzer runtime (libclang-rt-dev): skipped"; exit 77
    fi
    cat "$work/build.log"; exit 1
  fi
fi
cp -n "$src"/verification/scenes/*.toml "$src"/verification/fuzz/seeds/* "$work/corpus/" 2>/dev/null || true
echo "run_fuzz: $what on $(ls "$work/corpus" | wc -l) corpus inputs"
cd "$work/findings" || exit 2
UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 ASAN_OPTIONS=detect_leaks=1 \
  "$exe" -error_exitcode=1 -timeout_exitcode=1 "${limit[@]}" -dict="$src/verification/fuzz/scene.dict" -max_len=8192 \
  -print_final_stats=1 "$work/corpus" 2>&1 | tail -25
exit "${PIPESTATUS[0]}"
