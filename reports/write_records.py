#!/usr/bin/python3
"""The comparison report's own verification records, from the results of run_comparison.sh.

    /usr/bin/python3 reports/write_records.py RESULTS_DIR

Writes RESULTS_DIR/records/report/<case>__<metric>.json in the format of
verification/cases/record.h (case, metric, value, tolerance {kind, lower, upper}, reference,
verdict, resolution, wall_time_s) and prints one line per record. A record whose inputs are
missing is not written. Exit status 0 (the verdicts are for the report, not for this script).
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import results as R  # noqa: E402
from report import published as P  # noqa: E402


def passed(value, kind, lower, upper):
    if kind == "max":
        return value <= upper
    if kind == "min":
        return value >= lower
    return lower <= value <= upper


def write(outdir, case, metric, value, kind, lower, upper, reference, resolution, wall):
    import json
    ok = passed(value, kind, lower, upper)
    rec = {"case": case, "metric": metric, "value": float(value),
           "tolerance": {"kind": kind, "lower": float(lower), "upper": float(upper)},
           "reference": reference, "verdict": "pass" if ok else "fail",
           "resolution": resolution, "wall_time_s": float(wall)}
    os.makedirs(outdir, exist_ok=True)
    with open(os.path.join(outdir, f"{case}__{metric}.json"), "w") as f:
        json.dump(rec, f, indent=2)
        f.write("\n")
    print(f"[record] {case:34s} {metric:28s} {value:12.6g}  {'PASS' if ok else 'FAIL'}  [{resolution}]")


def main(results):
    out = os.path.join(results, "records", "report")
    if os.path.isdir(out):
        for f in os.listdir(out):
            os.remove(os.path.join(out, f))

    # Gravity column, finest SPH (treated) and FEM; boundary-treatment contrast. The reference
    # names the exact solution as slope-exact states it (RESULTS_DIR/exact/gravity_column.json).
    _, exact = R.exact_solution(results, "gravity_column")
    exact_ref = "exact (slope-exact column): " + (exact["formula"].split(",")[0] if exact else "sigma_yy")
    sph = [(R.number_suffix(d, "_dx"), R.sph_summary(d)) for d in
           R.step_dirs(results, "column_sph_treated_dx")]
    sph = sorted([t for t in sph if t[1] and t[0]], key=lambda t: t[0])
    if sph:
        dx, s = sph[0]
        v = s["verification"]
        write(out, "report_column_sph", "sigma_yy_rel_l2", v["sigma_yy_rel_l2"], "max", 0, 0.02,
              exact_ref, f"dx = {dx:g} m", s["wall_time_s"])
        unt = R.step_dirs(results, f"column_sph_untreated_dx{dx:g}")
        su = R.sph_summary(unt[0]) if unt else None
        if su:
            ratio = (su["verification"]["bottom_rows_max_rel_dev"] /
                     max(v["bottom_rows_max_rel_dev"], 1e-300))
            write(out, "report_column_boundary", "untreated_over_treated", ratio, "min", 3.0, 0,
                  "paper Fig. 4A vs 4B: treatment removes the base error", f"dx = {dx:g} m",
                  su["wall_time_s"])
    fem = [(R.number_suffix(d, "_h"), R.fem_summary(d)) for d in R.step_dirs(results, "column_fem_h")]
    fem = sorted([t for t in fem if t[1] and t[0]], key=lambda t: t[0])
    if fem:
        h, s = fem[0]
        write(out, "report_column_fem", "sigma_yy_rel_l2", s["verification"]["sigma_yy_rel_l2"],
              "max", 0, 0.005, exact_ref, f"h = {h:g} m",
              s["run"]["wall_time_s"])

    # Griffiths & Lane Example 1: FEM at each h, LEM; SPH against FEM when available.
    chart = P.load(results).get(P.GL_CHART)  # None without RESULTS_DIR/exact/published.json
    gl_fem = R.fos_results(results, "gl_fem_fos_h")
    for r in gl_fem:
        if r.fos is None or chart is None:
            continue
        write(out, f"report_gl_fem_h{r.size:g}", "fos_rel_dev_from_chart", abs(r.fos / chart.value - 1),
              "max", 0, 0.05, f"published: {chart.source}: {chart.text}; FOS {r.fos:.4f}",
              r.resolution_text, r.wall_time_s)
    lem_dirs = R.step_dirs(results, "gl_lem")
    lem = R.lem_json(lem_dirs[0]) if lem_dirs else None
    if lem and chart is not None:
        write(out, "report_gl_lem", "fos_rel_dev_from_chart", abs(lem["fos"] / chart.value - 1),
              "max", 0, 0.03, f"published: {chart.source}: {chart.text}; FOS {lem['fos']:.4f}",
              f"{R.n_slices(lem)} slices", 0)
    gl_sph = R.fos_results(results, "gl_sph_fos_dx")
    if gl_sph and gl_fem and gl_fem[-1].fos is not None:
        ref = gl_fem[-1]
        for r in gl_sph:
            if r.fos is None:
                continue
            write(out, f"report_gl_sph_dx{r.size:g}", "fos_rel_dev_from_fem", abs(r.fos / ref.fos - 1),
                  "max", 0, 0.10, f"other solver: FEM FOS {ref.fos:.4f} ({ref.resolution_text}); SPH {r.fos:.4f}",
                  r.resolution_text, r.wall_time_s)

    # One-crack slope: FEM and SPH against the LEM.
    one_lem_dirs = R.step_dirs(results, "one_crack_lem")
    one_lem = R.lem_json(one_lem_dirs[0]) if one_lem_dirs else None
    for prefix in ("one_crack_fem_fos_h", "one_crack_sph_fos_dx"):
        for r in R.fos_results(results, prefix):
            if one_lem is None or r.fos is None:
                continue
            write(out, f"report_one_crack_{r.solver}_{r.size_label}{r.size:g}", "fos_rel_dev_from_lem",
                  abs(r.fos / one_lem["fos"] - 1), "max", 0, 0.10,
                  f"other method: Bishop LEM {one_lem['fos']:.3f}; {r.solver.upper()} {r.fos:.3f}",
                  r.resolution_text, r.wall_time_s)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        print(__doc__)
        sys.exit(2)
    main(sys.argv[1])
