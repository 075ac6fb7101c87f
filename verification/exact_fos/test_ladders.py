"""The spacings exact_fos.py runs for each case and level: the full level's SPH ladder of a
verified case is the scene's dx, its double and its half.

Checks exact_fos.level_spacings, the function main() takes each configuration's spacings from,
against the ladders written out by hand from the scenes' dx (the Tresca cut and the 60 deg slope
ship 0.5, the phi = 30 cut 0.25), so that a change of a scene's dx, or of the rule, shows here
as a changed study before a full run is spent on it; and the quick level's regression entries
and --spacing, which the rule must leave alone.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import exact_fos  # noqa: E402

failures = 0


def check(what, got, want):
    global failures
    ok = got == want
    failures += not ok
    print(f"{what:<58} {got}  expected {want}  {'ok' if ok else 'FAIL'}")


def spacings(name, level, config, spacing=None):
    case = exact_fos.CASES[name]
    return exact_fos.level_spacings(case, level, case[level][config], spacing)


check("tresca_vertical_cut full sph", spacings("tresca_vertical_cut", "full", "sph"), ([1.0, 0.5, 0.25], None))
check("associated_vertical_cut_phi30 full sph", spacings("associated_vertical_cut_phi30", "full", "sph"),
      ([0.5, 0.25, 0.125], None))
check("taylor_undrained_slope_60 full sph", spacings("taylor_undrained_slope_60", "full", "sph"), ([1.0, 0.5, 0.25], None))
# Example 4 is compared, not verified, and keeps its own list: at dx 2 it fails at every SRF
check("griffiths_lane_ex4_undrained full sph", spacings("griffiths_lane_ex4_undrained", "full", "sph"),
      ([1.0, 0.5, 0.25], None))
check("tresca_vertical_cut standard sph", spacings("tresca_vertical_cut", "standard", "sph"), ([2.0, 1.0, 0.5], None))
check("tresca_vertical_cut quick sph (regression bound)", spacings("tresca_vertical_cut", "quick", "sph"), ([1.0], 0.035))
check("associated_vertical_cut_phi30 full sph --spacing 0.5",
      spacings("associated_vertical_cut_phi30", "full", "sph", 0.5), ([0.5], None))
# every verified (not published) case's full SPH ladder is built around its shipped dx
for name, case in exact_fos.CASES.items():
    if case.get("kind") != "published":
        check(f"{name} uses the shipped-dx ladder", case["full"]["sph"] is exact_fos.SHIPPED_LADDER, True)
print(f"{failures} failure(s)")
sys.exit(1 if failures else 0)
