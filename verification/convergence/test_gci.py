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
osc = gci((1, 2, 4), [1.0, 1.1, 0.95])
print(f"oscillatory sequence: {osc['convergence']}, order {osc['observed_order']:.3f}")
failures += osc["convergence"] != "oscillatory" or osc["extrapolated"] is not None
print(f"{'PASSED' if failures == 0 else 'FAILED'}: {failures} failure(s)")
sys.exit(1 if failures else 0)
