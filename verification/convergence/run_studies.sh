#!/usr/bin/env bash
# Grid-convergence studies of the factor of safety (ctest gci_studies, label full): Griffiths &
# Lane Example 1 and the one-crack slope, SPH and FEM at three resolutions each, GCI per study
# and the two solvers compared (gci_study.py); the SPH studies with the defaults (the onset
# criterion, the kernel correction and the SRF runs' relative artificial stress, solver name
# sph), with the kernel correction off (sph_onset_none) and with the creep criterion
# uncorrected, the defaults before 2026-12-20 (sph_creep_none). Writes OUT/<slope>_<solver>.json and
# OUT/<slope>_<sph variant>_comparison.json; reruns reuse finished runs in OUT/work.
#   run_studies.sh BUILD_DIR OUT_DIR [defaults|variants]
# defaults (ctest gci_studies, label full): the defaults' SPH and the FEM on both slopes;
# variants (ctest gci_studies_variants, label study): the two former SPH variants, compared with
# the FEM studies of the same OUT_DIR (reused when the defaults ran there, run otherwise).
# Exit 1 when a run fails or when, on a slope, the estimates of the default SPH and FEM (the
# extrapolated FOS, or the fine one of an oscillatory sequence, gci.py) differ by more than
# 0.02 or by more than their combined uncertainty, or the SPH band check at a finer resolution
# fails; the two former variants' comparisons are printed and written, not judged.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
scenes=$(cd "$here/../scenes" && pwd)
build=$(cd "${1:?usage: run_studies.sh BUILD_DIR OUT_DIR}" && pwd)
out=${2:?usage: run_studies.sh BUILD_DIR OUT_DIR [defaults|variants]}
set_name=${3:-defaults}
case $set_name in defaults|variants) ;; *) echo "run_studies.sh: unknown set '$set_name' (defaults or variants)" >&2; exit 2 ;; esac
mkdir -p "$out/work"
py=/usr/bin/python3
study() {  # slope scene solver values...   (sph_onset_none: SPH with sph.kernel_correction = "none";
            # sph_creep_none: the same with --criterion creep)
  local slope=$1 scene=$2 solver=$3; shift 3
  local t0=$SECONDS opt=()
  local exe=$solver
  case $solver in
    sph_onset_none) exe=sph; opt=(--set 'sph.kernel_correction = "none"') ;;
    sph_creep_none) exe=sph; opt=(--option=--criterion=creep --set 'sph.kernel_correction = "none"') ;;
  esac
  "$py" "$here/gci_study.py" --build "$build" --scene "$scenes/$scene" --solver "$exe" "${opt[@]}" --values "$@" \
    --work "$out/work/${slope}_$solver" --out "$out/${slope}_$solver.json" > /dev/null
  echo "gci_studies: $slope $solver ($*) in $((SECONDS - t0)) s"
}
# Spacings that divide the domain's bounding box, so that every resolution carries the same
# slope (docs/verification.md, Resolution studies): G&L 32 m x 10 m, one-crack 4 m x 2 m.
# Griffiths & Lane: SPH at dx 0.5, 0.25, 0.125 m (20 to 80 particle rows over H; dx 1.0 lies
# outside the asymptotic range, and the earlier triple 1.0, 0.5, 0.25 extrapolated to a value
# that dx 0.125 contradicts, LOG.md), searched to tolerance 0.0025 so that the
# differences between resolutions (0.003-0.012) stand above the bisection's half-width. The
# FEM at h 2, 1, 0.5: below 0.5 its iteration ceiling decides the verdict
# (docs/fem_reference.md).
gl_sph_tol=(--set "strength_reduction.tolerance = 0.0025")
# The FEM studies keep the 8-node displacement element, not the default Q9/P1: on these
# non-associated slopes Q8 converges from above at first order, Q9/P1 at an observed order of
# about 0.4, whose three-grid extrapolation cannot referee the SPH's (docs/fem_reference.md).
q8=(--set 'fem.quadratic = "serendipity"' --set 'fem.volumetric_strain = "gauss_point"')
oc_tol=(--set "strength_reduction.tolerance = 0.0025")
gl_fem() { study gl griffiths_lane_ex1.toml fem 2.0 1.0 0.5 "${q8[@]}"; }
# One crack: refinement ratio 2 from dx 0.1 m (0.1, 0.05, 0.025), searched to tolerance 0.0025
# (at 0.01 the three land within one bracket of each other, 3.4722, 3.4660, 3.4722, and gci.py
# can only call them oscillatory); the FEM at h 0.1, 0.05, 0.025 (tolerance 0.01: its
# differences are 0.02-0.05). SPH tests its band at dx 0.0125 with two SRF runs at the band's
# ends (gci_study.py --check).
oc_fem() { study one_crack slope_one_crack.toml fem 0.1 0.05 0.025 --set "strength_reduction.tolerance = 0.01" "${q8[@]}"; }
if [ "$set_name" = defaults ]; then
study gl griffiths_lane_ex1.toml sph 0.5 0.25 0.125 "${gl_sph_tol[@]}"
gl_fem
study one_crack slope_one_crack.toml sph 0.1 0.05 0.025 "${oc_tol[@]}" --check 0.0125
oc_fem
pairs="gl:sph one_crack:sph"
else
# The FEM studies the comparisons need (reused from the defaults' runs where they are done).
gl_fem
oc_fem
# The same SPH studies without the kernel correction, under the onset and under the creep
# criterion (docs/fos.md, The onset criterion; Smoothing ratio and kernel correction). They are
# reported, not judged, so without the band check (the two SRF runs at dx 0.0125 would cost
# the most of each).
for v in sph_onset_none sph_creep_none; do
  study gl griffiths_lane_ex1.toml $v 0.5 0.25 0.125 "${gl_sph_tol[@]}"
  study one_crack slope_one_crack.toml $v 0.1 0.05 0.025 "${oc_tol[@]}"
done
pairs="gl:sph_onset_none one_crack:sph_onset_none gl:sph_creep_none one_crack:sph_creep_none"
fi
status=0
for pair in $pairs; do
  slope=${pair%%:*} sph=${pair#*:}
  "$py" "$here/gci_study.py" --compare "$out/${slope}_$sph.json" "$out/${slope}_fem.json" \
    --out "$out/${slope}_${sph}_comparison.json" > /dev/null
  # The defaults (sph) decide the exit status; the two former variants are reported beside
  # them (docs/fos.md: on the one-crack slope they are not expected to converge).
  verdict=0
  "$py" - "$out" "$slope" "$sph" <<'PY' || verdict=1
import json, os, sys
out, slope, sph = sys.argv[1:4]
c = json.load(open(os.path.join(out, f"{slope}_{sph}_comparison.json")))
slope = f"{slope} ({sph})"
for s in ("sph", "fem"):
    g = c[s]
    print(f"{slope} {s.upper()}: h {g['h']} FOS {[round(f, 4) for f in g['f']]} order {g['observed_order']:.2f} "
          f"({g['convergence']}; used {g['order_used']}, Fs {g['fs']}), extrapolated {g['extrapolated']}, "
          f"GCI {g['gci_fine']}, estimate {g.get('estimate')} +- {g['uncertainty']} ({g.get('uncertainty_basis')} + search)")
if "estimate_difference" not in c:
    print(f"{slope}: FAIL: {c['verdict']}")
    sys.exit(1)
ok = c["within_0_02"] and c["within_combined_uncertainty"]
for s in ("sph", "fem"):
    if f"{s}_check" in c:
        k = c[f"{s}_check"]
        ok = ok and k["within_band"]
        print(f"{slope} {s.upper()} check at {k['value']}: band {k['band']}, runs {k.get('runs')}: "
              f"FOS {k.get('fos_relative_to_band', k.get('verdict'))} the band of the three")
print(f"{slope}: |SPH - FEM| estimates = {c['estimate_difference']:.4f} (<= 0.02: {c['within_0_02']}; "
      f"combined uncertainty {c['combined_uncertainty']:.4f}: within {c['within_combined_uncertainty']})  {'PASS' if ok else 'FAIL'}")
sys.exit(0 if ok else 1)
PY
  if [ $verdict -ne 0 ]; then
    if [ "$sph" = sph ]; then status=1; else echo "($slope $sph: reported, not part of the verdict)"; fi
  fi
done
exit $status
