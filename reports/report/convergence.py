"""Section: solution verification of the factor of safety (grid convergence index).

For each slope with three bracketed searches of one solver, the observed order, the
Richardson-extrapolated FOS and the GCI band of the finest solution, computed by
verification/convergence/gci.py (Roache's GCI, Celik et al. 2008) from the campaign's fos.json
or, where finer, from an earlier long run (make_report.py --reuse: `./run.sh full`, or
`./test.sh full`'s ctest gci_studies); and the two solvers' extrapolated values against each
other."""
import datetime
import os

import matplotlib.pyplot as plt

import results as R
from .common import fos_inputs
from .core import NotAvailable, esc

SLOPES = (("gl", "Griffiths & Lane Example 1"), ("one_crack", "one-crack slope"))


def campaign_label(results, own):
    what = "this campaign" if own else os.path.basename(results)
    return f"{what} ({R.campaign_text(results) or 'no campaign.json'})"


def sources(ctx):
    """[(label, runs(slope, solver))]: this campaign first, then the --reuse folders."""
    own = (campaign_label(ctx.results, True),
           lambda key, solver: fos_inputs(ctx, key)[0 if solver == "FEM" else 1])
    out = [own]
    for d in ctx.reuse:
        if os.path.isfile(os.path.join(d, "campaign.json")):
            out.append((campaign_label(d, False),
                        lambda key, solver, d=d: R.fos_results(
                            d, f"{key}_{solver.lower()}_fos_{'h' if solver == 'FEM' else 'dx'}")))
        elif os.path.isdir(os.path.join(d, "work")):
            when = datetime.datetime.fromtimestamp(os.path.getmtime(os.path.join(d, "work")),
                                                   datetime.timezone.utc)
            out.append((f"ctest gci_studies (./test.sh full), {when:%Y-%m-%d}",
                        lambda key, solver, d=d: R.study_fos_results(d, key, solver.lower())))
    return out


def studies(ctx):
    """{(slope, solver): (runs, gci dict, source label)} for every slope and solver with three
    bracketed runs in one source: of the sources, the one whose triple is finest."""
    out = {}
    for key, _ in SLOPES:
        for solver in ("SPH", "FEM"):
            best = None
            for label, runs_of in sources(ctx):
                found = R.finest_triple_gci(runs_of(key, solver))
                if found and (best is None or found[0][0].size < best[0][0][0].size):
                    best = (found, label)
            if best:
                (done, g), label = best
                out[(key, solver)] = (done, g, label)
    return out


def estimate_kind(g):
    """What a study's estimate is (gci.py): extrapolated, or the finest FOS of an oscillatory sequence."""
    return "extrapolated" if g["extrapolated"] is not None else "oscillatory, finest"


def fmt(v, spec=".4f"):
    return "-" if v is None else format(v, spec)


def fig_convergence(ctx, found):
    if not found:
        raise NotAvailable("no slope has three bracketed searches of one solver")
    keys = [k for k, _ in SLOPES if any((k, s) in found for s in ("SPH", "FEM"))]
    fig, axes = plt.subplots(1, len(keys), figsize=(7.5 * len(keys), 5), squeeze=False)
    cap = ["FOS against the resolution (SPH dx, FEM element size h), with the Richardson-extrapolated "
           "FOS (dashed) and the GCI band of the finest solution (shaded); for an oscillatory sequence the "
           "finest FOS (dotted) and the band of the oscillation's range."]
    for ax, key in zip(axes[0], keys):
        for solver, mk, col in (("SPH", "o-", "tab:blue"), ("FEM", "^-", "tab:green")):
            if (key, solver) not in found:
                continue
            runs, g, _ = found[(key, solver)]
            h = [r.size for r in runs]
            ax.plot(h, [r.fos for r in runs], mk, color=col, label=f"{solver} (order {fmt(g['observed_order'], '.2f')})")
            for r in runs:
                lo, hi = r.bracket
                ax.plot([r.size, r.size], [lo, hi], "-", color=col, lw=3, alpha=0.35)
            if g["estimate"] is not None:
                ax.axhline(g["estimate"], color=col, ls="--" if g["extrapolated"] is not None else ":", lw=1)
                ax.axhspan(g["band"][0], g["band"][1], color=col, alpha=0.12)
        ax.set_xscale("log")
        ax.set_xlabel("spacing (m): SPH dx, FEM h")
        ax.set_ylabel("factor of safety")
        ax.set_title(dict(SLOPES)[key])
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=8)
    cap.append("The bars are the bisection brackets: a FOS is known to half its bracket, which bounds how "
               "well the order can be observed.")
    return fig, " ".join(cap)


def build(ctx, sec):
    found = studies(ctx)
    sec.intro("Solution verification of the factor of safety by Roache's grid convergence index: three "
              "resolutions per solver, the observed order p, the extrapolated FOS "
              "(r<sup>q</sup> f<sub>1</sub> &minus; f<sub>2</sub>) / (r<sup>q</sup> &minus; 1) and "
              "GCI = F<sub>s</sub> |f<sub>1</sub> &minus; f<sub>2</sub>| / |f<sub>1</sub>| / (r<sup>q</sup> &minus; 1), "
              "with q = p and F<sub>s</sub> = 1.25 where 0.5 &le; p &le; 2, else q = min(p, 2) and F<sub>s</sub> = 3; "
              "the uncertainty of the finest FOS adds its bisection half-width to the GCI. An oscillatory "
              "sequence is not extrapolated: its estimate is the finest FOS and its uncertainty "
              "F<sub>s</sub> = 3 times half the range of the three, plus the half-width "
              "(verification/convergence/gci.py).")
    if not found:
        sec.not_available("no slope has three bracketed searches of one solver")
    rows = []
    for (key, solver), (runs, g, label) in sorted(found.items()):
        rows.append([dict(SLOPES)[key], solver, label, ", ".join(f"{r.size:g}" for r in runs),
                     ", ".join(f"{r.fos:.4f}" for r in runs), fmt(g["observed_order"], ".2f"), g["convergence"],
                     fmt(g["order_used"], ".2f"), fmt(g["extrapolated"]) if g["extrapolated"] is not None
                     else (f"{fmt(g['estimate'])} (finest)" if g["estimate"] is not None else "-"),
                     fmt(None if g["gci_fine"] is None else 100 * g["gci_fine"], ".2f"), fmt(g["uncertainty"])])
        ctx.quote(f"gci_{key}_{solver.lower()}", g)
    if rows:
        sec.table(["slope", "solver", "from", "spacings (m)", "FOS", "order", "convergence", "order used", "extrapolated FOS",
                   "GCI (%)", "\u00b1 (GCI or range, + search)"],
                  rows)
    if any("level standard" in label for _, _, label in found.values()):
        sec.para("The triples from level standard (<code>./run.sh</code>) are the coarse ones, chosen to "
                 "run in minutes; Griffiths &amp; Lane at SPH dx 2 and 1 m lies outside the asymptotic "
                 "range, so their order and band say little. <code>./run.sh full</code> or "
                 "<code>./test.sh full</code> runs the study resolutions, and this section then takes "
                 "those triples.")
    for key, name in SLOPES:
        a, b = found.get((key, "SPH")), found.get((key, "FEM"))
        if a and b and a[1]["estimate"] is not None and b[1]["estimate"] is not None:
            d = abs(a[1]["estimate"] - b[1]["estimate"])
            comb = a[1]["uncertainty"] + b[1]["uncertainty"]
            ctx.quote(f"gci_{key}_difference", d)
            sec.para(f"{esc(name)}: SPH {a[1]['estimate']:.4f} ({estimate_kind(a[1])}) and FEM "
                     f"{b[1]['estimate']:.4f} ({estimate_kind(b[1])}) differ by {d:.4f}, {'within' if d <= comb else 'outside'} their combined "
                     f"uncertainty {comb:.4f}.")
    sec.figure("convergence", "Factor of safety against resolution", lambda: fig_convergence(ctx, found))
