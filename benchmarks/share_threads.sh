#!/usr/bin/env bash
# Wall time of a factor-of-safety search with and without the handing on of threads within a
# batch (docs/fos.md, SPH: procedure): a run that finishes gives its threads to the runs of its
# batch still going. Runs the same search with SLOPE_SHARE_THREADS=0 (each run keeps the team it
# started with) and =1, alternately, REPEAT times each, `--parallel 2`, and prints the medians
# and their ratio. The two searches must write the same fos.json but for wall times and the
# threads a run ended with (verification/cases/fos_compare.py); the script fails otherwise.
#
#   benchmarks/share_threads.sh OUT_DIR [--build BUILD_DIR] [--repeat N] [--set KEY=VALUE ...]
#
# Default search: the one-crack slope at dx 0.05 m, its scene's tolerance. Writes
# OUT_DIR/share_threads.json (every wall time, the medians, the ratio, the commit).
set -euo pipefail
src=$(cd "$(dirname "$0")/.." && pwd)
out=""; build="$src/build"; repeat=1; sets=()
while [ $# -gt 0 ]; do
  case "$1" in
    --build) build=$(cd "$2" && pwd); shift ;;
    --repeat) repeat=$2; shift ;;
    --set) sets+=(--set "$2"); shift ;;
    *) out=$1 ;;
  esac
  shift
done
[ -n "$out" ] || { echo "usage: share_threads.sh OUT_DIR [--build DIR] [--repeat N] [--set KEY=VALUE ...]" >&2; exit 2; }
[[ "$repeat" =~ ^[1-9][0-9]*$ ]] || { echo "share_threads.sh: --repeat: expected a positive integer, got '$repeat'" >&2; exit 2; }
[ ${#sets[@]} -gt 0 ] || sets=(--set "sph.dx = 0.05")
mkdir -p "$out"
scene="$src/verification/scenes/slope_one_crack.toml"
for ((k = 0; k < repeat; k++)); do
  for share in 0 1; do
    d="$out/share_${share}_$k"
    rm -rf "$d"
    SLOPE_SHARE_THREADS=$share "$build/bin/slope-sph" fos "$scene" --out "$d" --parallel 2 --quiet "${sets[@]}" \
      > "$d.log" 2>&1 || { cat "$d.log"; exit 1; }
  done
done
/usr/bin/python3 - "$out" "$repeat" "$src" <<'PY'
import json, os, statistics, subprocess, sys
out, repeat, src = sys.argv[1], int(sys.argv[2]), sys.argv[3]
sys.path.insert(0, os.path.join(src, "verification", "cases"))
from fos_compare import differences, strip
walls = {s: [] for s in ("0", "1")}
first = {}
for k in range(repeat):
    for s in walls:
        j = json.load(open(os.path.join(out, f"share_{s}_{k}", "fos.json")))
        walls[s].append(j["wall_time_s"])
        first.setdefault(s, j)
d = differences(strip(first["0"]), strip(first["1"]))
if d:
    print("FAIL: the searches differ: " + "; ".join(d[:5]))
    sys.exit(1)
m0, m1 = statistics.median(walls["0"]), statistics.median(walls["1"])
commit = subprocess.run(["git", "-C", src, "rev-parse", "--short", "HEAD"], capture_output=True, text=True).stdout.strip()
rec = {"commit": commit, "fos": first["1"]["fos"], "srf_runs": first["1"]["srf_runs"], "wall_s": walls,
       "median_kept_teams_s": m0, "median_shared_s": m1, "ratio_shared_over_kept": m1 / m0,
       "load_average": os.getloadavg()}
json.dump(rec, open(os.path.join(out, "share_threads.json"), "w"), indent=2)
print(f"FOS {rec['fos']:.4f} ({rec['srf_runs']} runs), the same both ways; wall: kept teams {m0:.1f} s, "
      f"shared {m1:.1f} s, ratio {m1 / m0:.3f} (medians of {repeat})")
PY
