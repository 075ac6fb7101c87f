"""GCI arithmetic on manufactured sequences f(h) = f0 + C h^p: the study must recover p and f0."""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from gci import gci  # noqa: E402

failures = 0


def check(what, got, want, tol):
    global failures
    ok = abs(got - want) <= tol
    failures += not ok
    print(f"{what:<58} measured {got:.12g}  expected {want:.12g}  tol {tol:g}  {'ok' if ok else 'FAIL'}")


for f0, c, p, hs in [(1.4, 0.3, 2.0, (0.5, 1.0, 2.0)), (3.5, -0.2, 1.0, (0.04, 0.08, 0.16)),
                     (1.35, 0.05, 1.5, (0.5, 0.7071, 1.0)), (2.0, 0.1, 0.7, (0.25, 0.6, 1.3))]:
    r = gci(hs, [f0 + c * h ** p for h in hs])
    tag = f"f0={f0}, C={c}, p={p}, h={hs}"
    check(f"order  {tag}", r["observed_order"], p, 1e-9)
    check(f"f_ext  {tag}", r["extrapolated"], f0, 1e-9)
    # GCI is Fs times the relative error estimate of the fine solution: it must cover it.
    fine = f0 + c * min(hs) ** p
    check(f"GCI/(|f1-f0|/|f1|) = 1.25  {tag}", r["gci_fine"] / (abs(fine - f0) / abs(fine)), 1.25, 1e-9)
# A non-constant ratio whose fixed-point iteration runs away (before: OverflowError): the
# one-crack onset FOS at dx 0.02, 0.025, 2/45 (3.4043, 3.4170, 3.4352; r21 1.25, r32 1.78).
# Any f0 + C h^p with these ratios has e32/e21 >= ln(1.78)/ln(1.25) = 2.58; 1.43 fits no
# positive order, so none is observed and nothing is extrapolated.
r = gci((0.02, 0.025, 0.0444444444444444), (3.4043, 3.4170, 3.4352))
check("no order for a ratio no power fits: observed order", r["observed_order"], 0.0, 0.0)
check("no order for a ratio no power fits: no extrapolation", float(r["extrapolated"] is None), 1.0, 0.0)
# With a non-constant ratio that a power fits, the bisection or iteration recovers it.
for p_true in (0.8, 1.7, 3.0):
    hs = (0.02, 0.025, 0.0444444444444444)
    r = gci(hs, [3.4 + 0.5 * h ** p_true for h in hs])
    check(f"order, ratios 1.25 / 1.78, p = {p_true}", r["observed_order"], p_true, 1e-8)
# An order above P_MAX = 2 (here 4): extrapolated with order 2 and Fs = 3, and the band of the
# fine solution must still cover the exact value.
hs, f0, c = (0.5, 1.0, 2.0), 1.4, 0.3
r = gci(hs, [f0 + c * h ** 4 for h in hs])
f1, f2 = f0 + c * 0.5 ** 4, f0 + c * 1.0 ** 4
check("order 4: observed order", r["observed_order"], 4.0, 1e-9)
check("order 4: order used (capped)", r["order_used"], 2.0, 0)
check("order 4: Fs", r["fs"], 3.0, 0)
check("order 4: f_ext with order 2", r["extrapolated"], (4 * f1 - f2) / 3, 1e-12)
failures += not (r["band"][0] <= f0 <= r["band"][1])
print(f"order 4: band {r['band']} covers f0 = {f0}: {r['band'][0] <= f0 <= r['band'][1]}")
# The search uncertainty of the fine solution widens the band by exactly its half-width.
r0 = gci((0.5, 0.7071, 1.0), [1.35 + 0.05 * h ** 1.5 for h in (0.5, 0.7071, 1.0)])
ru = gci((0.5, 0.7071, 1.0), [1.35 + 0.05 * h ** 1.5 for h in (0.5, 0.7071, 1.0)], u=(0.004, 0.004, 0.004))
check("search half-width 0.004 adds to the uncertainty", ru["uncertainty"] - r0["uncertainty"], 0.004, 1e-12)
# Fine pair equal to the digit: converged, no order observable, the band is the search's.
r = gci((1, 2, 4), [1.3, 1.3, 1.32], u=(0.005, 0.005, 0.005))
check("equal fine pair: extrapolated = f1", r["extrapolated"], 1.3, 0)
check("equal fine pair: uncertainty = u1", r["uncertainty"], 0.005, 1e-15)
osc = gci((1, 2, 4), [1.0, 1.1, 0.95], u=(0.01, 0.01, 0.01))
print(f"oscillatory sequence: {osc['convergence']}, order {osc['observed_order']:.3f}")
failures += osc["convergence"] != "oscillatory" or osc["extrapolated"] is not None
# Its band: Fs 3 times half the range (0.15) plus the search half-width, around the fine value,
# which is the estimate; it covers all three solutions.
check("oscillatory: uncertainty = 3 * 0.15 / 2 + 0.01", osc["uncertainty"], 0.235, 1e-12)
check("oscillatory: estimate = f1", osc["estimate"], 1.0, 0)
failures += not all(osc["band"][0] <= f <= osc["band"][1] for f in (1.0, 1.1, 0.95))
# Differences that grow under refinement (Griffiths & Lane by SPH, creep, dx 0.5, 0.25, 0.125:
# 1.3269, 1.3348, 1.3475): divergent, no extrapolation, at a constant ratio and at a varying one.
for hs in ((0.125, 0.25, 0.5), (0.125, 0.2, 0.5)):
    div = gci(hs, [1.3475, 1.3348, 1.3269])
    print(f"growing differences, h {hs}: {div['convergence']}, order {div['observed_order']:.3f}, "
          f"extrapolated {div['extrapolated']}")
    failures += div["convergence"] != "divergent" or div["extrapolated"] is not None or div["band"] is not None
# Equal differences (the SPH vertical cut, dx 0.25, 0.5, 1: 1.521875, 1.528125, 1.534375, one
# bisection step apart): order about 0, held at P_MIN = 0.5 with Fs 3, a finite band. By hand:
# r^0.5 - 1 = 0.414214, GCI = 3 (0.00625 / 1.521875) / 0.414214 = 0.029744, uncertainty
# 0.029744 * 1.521875 + 0.003125 = 0.048392.
eq = gci((0.25, 0.5, 1.0), [1.521875, 1.528125, 1.534375], u=(0.003125,) * 3)
print(f"equal differences: order {eq['observed_order']:.3g}, order used {eq['order_used']}, band {eq['band']}")
check("equal differences: order held at 0.5", eq["order_used"], 0.5, 0)
check("equal differences: uncertainty by hand", eq["uncertainty"], 0.048392, 1e-6)
# The same with the Tresca cut's SPH ladder of 2026-12-25 (dx 0.25, 0.5, 1: 1.51953125,
# 1.52578125, 1.53203125, four bisection steps of 0.0015625 apart): in floating point the two
# differences differ in their last bits, which made the sequence divergent, without a band.
# Held at P_MIN with Fs 3: GCI = 3 (0.00625 / 1.51953125) / 0.414214 = 0.0297899, uncertainty
# 0.0297899 * 1.51953125 + 0.00078125 = 0.0460478.
eq2 = gci((0.25, 0.5, 1.0), [1.51953125, 1.52578125, 1.53203125], u=(0.00078125,) * 3)
print(f"equal differences in floating point: {eq2['convergence']}, order used {eq2['order_used']}, "
      f"band {eq2['band']}")
failures += eq2["convergence"] != "monotonic"
check("equal differences in floating point: order held at 0.5", eq2["order_used"], 0.5, 0)
check("equal differences in floating point: uncertainty by hand", eq2["uncertainty"], 0.0460478, 1e-6)
# The mirror image (differences shrinking) stays monotonic with a positive order.
conv = gci((0.125, 0.25, 0.5), [1.3475, 1.3348, 1.3127])
print(f"shrinking differences: {conv['convergence']}, order {conv['observed_order']:.3f}")
failures += conv["convergence"] != "monotonic" or not conv["observed_order"] > 0
print(f"{'PASSED' if failures == 0 else 'FAILED'}: {failures} failure(s)")
sys.exit(1 if failures else 0)
