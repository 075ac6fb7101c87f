#!/usr/bin/env bash
# The main job: installs what is missing, builds, and runs the comparison of SPH, FEM and the
# limit-equilibrium check on the paper's scenes, ending with the HTML report.
#   ./run.sh                   the comparison (about 1.5 hours on 2 cores, docs/reports.md), report in
#                              results/report; a rerun skips the steps that finished
#   ./run.sh SCENE [OUT]       one scene with slope-sph (default OUT: results/<scene name>)
set -euo pipefail
cd "$(dirname "$0")"
scripts/install-deps.sh
scripts/build.sh > build.log 2>&1 || { tail -50 build.log; exit 1; }
if [ $# -ge 1 ]; then
  scene=$1
  out=${2:-results/$(basename "$scene" .toml)}
  build/bin/slope-sph run "$scene" --out "$out"
  echo "run.sh: fields in $out/fields.h5 (open $out/fields.xdmf in ParaView), summary in $out/summary.json"
  exit 0
fi
status=0
reports/run_comparison.sh results/comparison --jobs "$(nproc)" || status=$?
/usr/bin/python3 reports/make_report.py results/comparison results/report
reports/check_report.sh results/report
echo "run.sh: report in results/report/index.html (runs in results/comparison/)"
[ $status -eq 0 ] || echo "run.sh: some comparison steps failed; see results/comparison/*/log" >&2
exit $status
