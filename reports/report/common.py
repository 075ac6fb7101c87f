"""Inputs and drawing helpers that several sections share."""
import os

import numpy as np

import results as R
from . import published as P
from .core import NotAvailable, ref

# The slopes with a factor of safety: (key of the step names, title, scene).
SLOPES = (("gl", "Griffiths & Lane Example 1", "griffiths_lane_ex1"),
          ("one_crack", "slope with one pre-crack", "slope_one_crack"))


def column_runs(ctx, kind):
    """[(dx, dir, summary)] of the SPH column steps of one treatment, finest last."""
    out = []
    for d in R.step_dirs(ctx.results, f"column_sph_{kind}_dx"):
        s = R.sph_summary(d)
        dx = R.number_suffix(d, "_dx")
        if s and dx:
            out.append((dx, d, s))
    return sorted(out, key=lambda t: -t[0])


def fem_element(summary):
    """The FEM element of a slope-fem summary.json, as the docs name it: Q9/P1, Q8, Q8/P1, ..."""
    mesh = summary.get("mesh", {})
    e, vol = mesh.get("element", ""), mesh.get("volumetric_strain", "")
    name = "Q9" if "9-node" in e else "Q8" if "8-node" in e else "Q4" if "4-node" in e or "bilinear" in e else "FE"
    if vol.startswith("cell linear"):
        name += "/P1"
    elif vol.startswith("cell mean"):
        name += "/P0"
    return name


def fem_column_runs(ctx):
    out = []
    for d in R.step_dirs(ctx.results, "column_fem_h"):
        s = R.fem_summary(d)
        h = R.number_suffix(d, "_h")
        if s and h and "verification" in s:
            out.append((h, d, s))
    return sorted(out, key=lambda t: -t[0])


def last_snapshot(d, with_dummy=False):
    h5 = os.path.join(d, "fields.h5")
    if not os.path.isfile(h5):
        return None
    snaps = R.read_snapshots(h5, with_dummy)
    return snaps[-1] if snaps else None


def scene_of(d, summary):
    return R.scene(summary["scene_file"], R.meta_sets(d))


def draw_outline(ax, sc, color="k", lw=1.0, ls="--", label="initial slope"):
    poly = np.array(sc["geometry"]["polygon"] + [sc["geometry"]["polygon"][0]])
    ref(ax.plot(poly[:, 0], poly[:, 1], ls, color=color, lw=lw, label=label))
    for k, cr in enumerate(sc.get("crack", [])):
        a, b = cr["from"], cr["to"]
        ref(ax.plot([a[0], b[0]], [a[1], b[1]], "-", color="m", lw=2.5,
                    label="pre-crack" if k == 0 else None))


def collapse_dir(ctx, name):
    dirs = [d for d in R.step_dirs(ctx.results, f"{name}_sph_dx")
            if R.sph_summary(d) and os.path.isfile(os.path.join(d, "fields.h5"))]
    if not dirs:
        raise NotAvailable(f"no finished SPH collapse run (step {name}_sph_dx*)")
    return sorted(dirs, key=lambda d: R.number_suffix(d, "_dx"))[0]


class ExactColumn:
    """The exact gravity column of `slope-exact column` (stresses in Pa, tension positive)."""

    def __init__(self, j, path):
        self.path = path
        self.unit_weight, self.top, self.base = float(j["unit_weight"]), float(j["top"]), float(j["base"])
        self.k0, self.plane, self.formula = float(j["k0"]), j["plane"], j["formula"]
        self.poisson_ratio = float(j["poisson_ratio"])
        p = j["profile"]
        order = np.argsort(p["y"])
        self.y = np.asarray(p["y"], dtype=float)[order]
        self.syy = np.asarray(p["sigma_yy"], dtype=float)[order]
        self.sxx = np.asarray(p["sigma_xx"], dtype=float)[order]
        self.szz = np.asarray(p["sigma_zz"], dtype=float)[order]
        self.base_stress = self.unit_weight * (self.top - self.base)  # |sigma_yy| at the base

    def sigma_yy(self, y):
        """sigma_yy at reference heights y: the profile is linear, so interpolation is exact."""
        return np.interp(y, self.y, self.syy)


def exact_column(ctx, name="gravity_column"):
    path, j = R.exact_solution(ctx.results, name)
    if j is None:
        raise NotAvailable(f"{os.path.relpath(path, ctx.results)} missing (run_comparison.sh writes it with "
                           "slope-exact column)")
    if j.get("case") != "gravity_column":
        raise NotAvailable(f"{path}: case {j.get('case')!r}, not gravity_column")
    return ExactColumn(j, path)


def fos_inputs(ctx, key):
    """(FEM, SPH, LEM) results of one slope: [FosResult] of each solver, coarsest first, and
    the LEM's lem.json or None."""
    cache = ctx.cache.setdefault("fos_inputs", {})
    if key not in cache:
        fem = R.fos_results(ctx.results, f"{key}_fem_fos_h")
        sph = R.fos_results(ctx.results, f"{key}_sph_fos_dx")
        lem_dirs = R.step_dirs(ctx.results, f"{key}_lem")
        lem = R.lem_json(lem_dirs[0]) if lem_dirs else None
        cache[key] = (fem, sph, lem)
    return cache[key]


def left_out_note(ctx):
    """' (left out: ...)' naming result files of the wrong schema, or ''."""
    items = [f"{os.path.relpath(p, ctx.results)}: {why}" for p, why in sorted(R.LEFT_OUT.items())
             if p.startswith(ctx.results + os.sep)]
    return f" (left out: {'; '.join(items)})" if items else ""


def reference_fos(ctx, key):
    """The factor of safety the prose compares with on slope `key`: (value, HTML naming where it
    comes from) of the finest bracketed SPH search, else the finest FEM one, else the LEM; None."""
    fem, sph, lem = fos_inputs(ctx, key)
    for name, runs in (("SPH", sph), ("FEM", fem)):
        done = [r for r in runs if r.bracketed]
        if done:
            r = done[-1]
            return r.fos, f"{name} at {r.resolution_text}"
    if lem and lem.get("fos") is not None:
        return lem["fos"], "Bishop's method (LEM)"
    return None


def runs_at_srf(ctx, key, srf, tol=1e-9):
    """[(solver, verdict)] of every FOS run of slope `key` at that SRF."""
    fem, sph, _ = fos_inputs(ctx, key)
    return [(res.solver.upper(), r.get("verdict", "failed" if r.get("failed") else "stable"))
            for res in fem + sph for r in res.runs if abs(r["srf"] - srf) <= tol]


def published(ctx):
    """The published values (published.Published of RESULTS_DIR/exact/published.json), read once."""
    if "published" not in ctx.cache:
        ctx.cache["published"] = P.load(ctx.results)
    return ctx.cache["published"]
