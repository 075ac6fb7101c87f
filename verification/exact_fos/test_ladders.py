"""The full level's SPH ladders of the verified cases: the scene's dx, its double and its half.

Checks exact_fos.resolve_spacings against the ladders written out by hand from the scenes' dx
(the Tresca cut and the 60 deg slope ship 0.5, the phi = 30 cut 0.25), so that a change of a
scene's dx, or of the rule, shows here as a changed study before a full run is spent on it.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import exact_fos  # noqa: E402

WANT = {
    "tresca_vertical_cut": [1.0, 0.5, 0.25],
    "associated_vertical_cut_phi30": [0.5, 0.25, 0.125],
    "taylor_undrained_slope_60": [1.0, 0.5, 0.25],
    "griffiths_lane_ex4_undrained": [1.0, 0.5, 0.25],  # compared, its own list: dx 2 fails every SRF
}
failures = 0
for name, want in WANT.items():
    case = exact_fos.CASES[name]
    got = exact_fos.resolve_spacings(case, case["full"]["sph"])
    ok = got == want
    failures += not ok
    print(f"{name:<32} full SPH ladder {got}  expected {want}  {'ok' if ok else 'FAIL'}")
# every judged (not published) case's ladder is built around its shipped dx
for name, case in exact_fos.CASES.items():
    if case.get("kind") == "published":
        continue
    ok = case["full"]["sph"] == exact_fos.SHIPPED_LADDER
    failures += not ok
    print(f"{name:<32} uses the shipped-dx ladder: {'ok' if ok else 'FAIL'}")
print(f"{failures} failure(s)")
sys.exit(1 if failures else 0)
