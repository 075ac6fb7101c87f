"""Solution verification of a factor of safety by Roache's grid convergence index (GCI).

Three solutions f1, f2, f3 on spacings h1 < h2 < h3 (fine to coarse), ratios r21 = h2/h1 and
r32 = h3/h2 (Celik et al. 2008, "Procedure for estimation and reporting of uncertainty due to
discretization in CFD applications", J. Fluids Eng. 130):
    e21 = f2 - f1,  e32 = f3 - f2,  s = sign(e32 / e21)
    observed order p:  p = |ln|e32/e21| + q(p)| / ln r21,  q(p) = ln((r21^p - s) / (r32^p - s))
                       (fixed-point iteration; q = 0 for a constant ratio)
    extrapolated:      f_ext = (r21^p f1 - f2) / (r21^p - 1)
    GCI (fine):        GCI21 = Fs |(f1 - f2) / f1| / (r21^p - 1),  Fs = 1.25 for three grids
s < 0 is oscillatory convergence: the order is reported, but there is no extrapolation and no
GCI (the three-grid estimate assumes the asymptotic, monotonic range); e21 = 0 or e32 = 0 means
two solutions agree to the digit, and no order can be observed.
"""
import math


def observed_order(f1, f2, f3, r21, r32, iterations=200):
    e21, e32 = f2 - f1, f3 - f2
    if e21 == 0 or e32 == 0:
        return math.nan, 0
    s = 1 if e32 / e21 > 0 else -1
    p = abs(math.log(abs(e32 / e21))) / math.log(r21)
    for _ in range(iterations):
        q = math.log((r21 ** p - s) / (r32 ** p - s)) if p > 0 else 0.0
        p_new = abs(math.log(abs(e32 / e21)) + q) / math.log(r21)
        if abs(p_new - p) < 1e-12:
            p = p_new
            break
        p = p_new
    return p, s


def gci(h, f, fs=1.25):
    """h, f: three spacings and values in any order. Returns a dict of the study's figures."""
    (h1, f1), (h2, f2), (h3, f3) = sorted(zip(h, f))
    r21, r32 = h2 / h1, h3 / h2
    p, s = observed_order(f1, f2, f3, r21, r32)
    out = {"h": [h1, h2, h3], "f": [f1, f2, f3], "r21": r21, "r32": r32, "observed_order": p,
           "convergence": "none" if math.isnan(p) else ("monotonic" if s > 0 else "oscillatory")}
    if math.isnan(p) or p <= 0 or s < 0:
        out.update(extrapolated=None, gci_fine=None, band=None)
        return out
    rp = r21 ** p
    ext = (rp * f1 - f2) / (rp - 1)
    g = fs * abs((f1 - f2) / f1) / (rp - 1)
    out.update(extrapolated=ext, gci_fine=g, band=[f1 * (1 - g), f1 * (1 + g)])
    return out
