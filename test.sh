#!/usr/bin/env bash
# Installs what is missing, builds, and runs the quick test suite (what CI runs).
#   ./test.sh [LABEL]     default: "quick|perf" (the quick suite and the instruction-count
#                        regression check; others: full, bench)
#   ./test.sh sanitize [LABEL]
#                        builds every target with AddressSanitizer and UndefinedBehaviorSanitizer
#                        in build-sanitize/ (Release with -g) and runs LABEL there (default:
#                        quick); any finding aborts its test (docs/verification.md, Sanitizers)
set -euo pipefail
cd "$(dirname "$0")"
scripts/install-deps.sh
if [ "${1:-}" = sanitize ]; then
  label=${2:-quick}
  cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=Release -DSLOPE_SANITIZE=ON \
    -DSLOPE_BUILD_BENCHMARKS=OFF > build-sanitize.configure.log 2>&1 || {
    cat build-sanitize.configure.log; exit 1; }
  cmake --build build-sanitize -j "$(nproc)" > build-sanitize.log 2>&1 || { tail -50 build-sanitize.log; exit 1; }
  # Leaks are findings too; the suppressions name only libraries outside this project.
  export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1"
  export LSAN_OPTIONS="suppressions=$PWD/scripts/sanitizer/lsan.supp:print_suppressions=0"
  export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
  cd build-sanitize
  ctest -L "$label" --output-on-failure --timeout 3600 -j 1
  exit
fi
label=${1:-quick|perf}
scripts/build.sh > build.log 2>&1 || { tail -50 build.log; exit 1; }
cd build
ctest -L "$label" --output-on-failure --timeout 1800 -j 1
