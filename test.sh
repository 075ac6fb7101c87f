#!/usr/bin/env bash
# Installs what is missing, builds, and runs the quick test suite (what CI runs).
#   ./test.sh [LABEL]     default: "quick|perf" (the quick suite and the instruction-count
#                        regression check; others: full, bench)
set -euo pipefail
cd "$(dirname "$0")"
label=${1:-quick|perf}
scripts/install-deps.sh
scripts/build.sh > build.log 2>&1 || { tail -50 build.log; exit 1; }
cd build
ctest -L "$label" --output-on-failure --timeout 1800 -j 1
