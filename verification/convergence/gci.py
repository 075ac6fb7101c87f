"""Solution verification of a factor of safety by Roache's grid convergence index (GCI).

Three solutions f1, f2, f3 on spacings h1 < h2 < h3 (fine to coarse), ratios r21 = h2/h1 and
r32 = h3/h2 (Celik et al. 2008, "Procedure for estimation and reporting of uncertainty due to
discretization in CFD applications", J. Fluids Eng. 130):
    e21 = f2 - f1,  e32 = f3 - f2,  s = sign(e32 / e21)
    observed order p:  p = |ln|e32/e21| + q(p)| / ln r21,  q(p) = ln((r21^p - s) / (r32^p - s))
                       (fixed-point iteration; q = 0 for a constant ratio)
    extrapolated:      f_ext = (r21^q f1 - f2) / (r21^q - 1),  q = min(p, P_MAX)
    GCI (fine):        GCI21 = Fs |(f1 - f2) / f1| / (r21^q - 1)
Fs = 1.25 when the observed order is plausible (0.5 <= p <= P_MAX + 0.05), else 3 with the
order held at P_MIN = 0.5 from below (a monotonic sequence whose differences barely shrink, as
equal steps of a bisection grid give, would otherwise extrapolate with r^p - 1 -> 0 to an
unbounded band that contains every answer) and capped at P_MAX = 2 (Roache's factor of safety for a study whose order is not the
expected one: a fine pair that agrees far better than the coarse pair, as when the coarsest
grid is outside the asymptotic range or the fine difference is search noise, does not earn the
extrapolation of a seventh-order method).
A factor of safety also carries the uncertainty of its search: the half-width u_i of its
bisection bracket. It is added to the discretisation band of the fine solution:
    band = f1 -/+ (GCI21 |f1| + u1),   uncertainty = GCI21 |f1| + u1.
s < 0 is oscillatory convergence: the order is reported, but there is no extrapolation and no
GCI (the three-grid estimate assumes the asymptotic, monotonic range). The error is then bounded
by the oscillation instead (Stern, Wilson, Coleman & Paterson 2001, J. Fluids Eng. 123: half the
range of the solutions), with Roache's Fs = 3 for a study outside the monotonic range:
    uncertainty = 3 (f_max - f_min) / 2 + u1,   band = f1 -/+ uncertainty,
and the fine solution f1 is the study's estimate ("estimate"; "extrapolated" stays None).
e21 = 0 or e32 = 0 means two solutions agree to the digit, and no order can be observed (then
q = P_MAX, Fs = 3).
Equal differences (|e21| = |e32| to a relative 1e-9, s > 0: equal steps of a bisection grid,
whose values differ in the last bits by round-off) are that boundary case, order 0, held at
P_MIN with Fs = 3 as above, whichever way the round-off falls.
s > 0 with differences that grow under refinement (|e21| > |e32| at a constant ratio: no
f0 + C h^p with p > 0 fits) is divergence, "divergent": the outer absolute value of Celik's
formula would turn ln|e32/e21| < 0 into a positive order and extrapolate a sequence that has
not entered its asymptotic range, so for s > 0 the order is solved without it and p = 0 (no
extrapolation) when it is not positive.
"""
import math

P_MAX = 2.0
P_MIN = 0.5
FS_OSCILLATORY = 3.0


def observed_order(f1, f2, f3, r21, r32, iterations=200, p_high=30.0):
    """The observed order p and the sign s of e32 / e21. With a non-constant ratio the order
    solves F(p) = p ln r21 - |ln|e32/e21| + q(p)| = 0: by the fixed-point iteration, and where
    that does not settle (it can run away, r21^p overflowing) by bisection on (0, p_high].
    Where no positive p solves it (e.g. r21 = 1.25, r32 = 1.78: any f0 + C h^p has
    e32/e21 >= ln r32 / ln r21 = 2.58, a ratio of 1.43 fits none) p = 0: no order is observed."""
    e21, e32 = f2 - f1, f3 - f2
    if e21 == 0 or e32 == 0:
        return math.nan, 0
    s = 1 if e32 / e21 > 0 else -1
    ln_ratio = math.log(abs(e32 / e21))
    # Monotonic (s > 0): the signed formula, whose root is negative for a divergent sequence;
    # oscillatory: Celik's absolute value (its order is only reported).
    signed = (lambda x: x) if s > 0 else abs
    p = signed(ln_ratio) / math.log(r21)
    if r21 == r32:
        return max(p, 0.0), s

    def q(p):
        return math.log((r21 ** p - s) / (r32 ** p - s)) if p > 0 else 0.0

    try:
        for _ in range(iterations):
            p_new = signed(ln_ratio + q(p)) / math.log(r21)
            if p_new <= 0:
                break
            if abs(p_new - p) < 1e-12:
                return p_new, s
            p = p_new
    except (OverflowError, ValueError, ZeroDivisionError):
        pass

    def F(p):
        try:
            return p * math.log(r21) - signed(ln_ratio + q(p))
        except (OverflowError, ValueError, ZeroDivisionError):
            return math.nan

    # Bisection over a grid of starting intervals (F may be undefined near p = 0 for s < 0).
    grid = [p_high * k / 300 for k in range(1, 301)]
    for a, b in zip(grid, grid[1:]):
        fa, fb = F(a), F(b)
        if math.isnan(fa) or math.isnan(fb) or fa * fb > 0:
            continue
        for _ in range(200):
            m = 0.5 * (a + b)
            fm = F(m)
            if math.isnan(fm):
                break
            if fa * fm <= 0:
                b = m
            else:
                a, fa = m, fm
            if b - a < 1e-13:
                break
        return 0.5 * (a + b), s
    return 0.0, s


def gci(h, f, u=None, p_max=P_MAX):
    """h, f: three spacings and values in any order; u: the search half-width of each value
    (same order; None: 0). Returns a dict of the study's figures."""
    u = [0.0] * 3 if u is None else list(u)
    (h1, f1, u1), (h2, f2, _), (h3, f3, _) = sorted(zip(h, f, u))
    r21, r32 = h2 / h1, h3 / h2
    p, s = observed_order(f1, f2, f3, r21, r32)
    exact_pair = f1 == f2 or f2 == f3
    # Equal steps (see the module's text): round-off must not make them divergent.
    equal_steps = not exact_pair and s > 0 and math.isclose(abs(f2 - f1), abs(f3 - f2), rel_tol=1e-9)
    if equal_steps:
        p = max(p, 0.0)
    out = {"h": [h1, h2, h3], "f": [f1, f2, f3], "r21": r21, "r32": r32, "observed_order": p,
           "convergence": "none" if exact_pair else ("oscillatory" if s < 0 else
                                                    ("monotonic" if p > 0 or equal_steps else "divergent")),
           "search_uncertainty": u1}
    if not exact_pair and s < 0:
        unc = FS_OSCILLATORY * 0.5 * (max(f1, f2, f3) - min(f1, f2, f3)) + u1
        out.update(order_used=None, fs=FS_OSCILLATORY, extrapolated=None, gci_fine=None, estimate=f1,
                   uncertainty_basis="oscillation range", uncertainty=unc, band=[f1 - unc, f1 + unc])
        return out
    if (not exact_pair and p <= 0 and not equal_steps) or (exact_pair and f1 != f2 and f2 == f3):
        out.update(order_used=None, fs=None, extrapolated=None, gci_fine=None, estimate=None, uncertainty=None,
                   band=None)
        return out
    plausible = not math.isnan(p) and 0.5 <= p <= p_max + 0.05
    q = p if plausible else (p_max if math.isnan(p) or p > p_max else P_MIN)
    fs = 1.25 if plausible else 3.0
    rq = r21 ** q
    ext = (rq * f1 - f2) / (rq - 1)
    g = fs * abs((f1 - f2) / f1) / (rq - 1)
    unc = g * abs(f1) + u1
    out.update(order_used=q, fs=fs, extrapolated=ext, gci_fine=g, estimate=ext, uncertainty_basis="gci",
               uncertainty=unc, band=[f1 - unc, f1 + unc])
    return out
