#!/usr/bin/env bash
# The main job: installs what is missing, builds, and runs the default scene.
#   ./run.sh [SCENE] [OUT]      defaults: the gravity column, results/gravity_column
set -euo pipefail
cd "$(dirname "$0")"
scripts/install-deps.sh
scripts/build.sh > build.log 2>&1 || { tail -50 build.log; exit 1; }
scene=${1:-verification/scenes/gravity_column.toml}
out=${2:-results/$(basename "$scene" .toml)}
build/bin/slope-sph run "$scene" --out "$out"
echo "run.sh: fields in $out/fields.h5 (open $out/fields.xdmf in ParaView), summary in $out/summary.json"
