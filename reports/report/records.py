"""Section: every verification record (ctest's and the report's own, reports/write_records.py)."""
import glob
import os

import results as R


def records(ctx):
    dirs = [os.path.join(ctx.results, "records")] + ctx.record_dirs
    recs, seen = [], set()
    for d in dirs:
        for fpath in sorted(glob.glob(os.path.join(d, "**", "*.json"), recursive=True)):
            j = R.load_json(fpath)
            if not isinstance(j, dict) or "case" not in j or "metric" not in j:
                continue
            src = os.path.basename(os.path.dirname(fpath))
            key = (j["case"], j["metric"])
            if key in seen:
                continue
            seen.add(key)
            recs.append((src, j))
    return recs


def fmt_tol(t):
    k = t.get("kind", "max")
    if k == "max":
        return f"<= {t.get('upper'):.4g}"
    if k == "min":
        return f">= {t.get('lower'):.4g}"
    return f"in [{t.get('lower'):.4g}, {t.get('upper'):.4g}]"


def build(ctx, sec):
    sec.intro("Every record the ctest cases wrote (copied by run_comparison.sh from the build's records "
              "folder) and the report's own comparison records (reports/write_records.py).")
    recs = records(ctx)
    if not recs:
        sec.not_available("no verification records (run ctest, then run_comparison.sh, which copies them).")
        return
    rows = [(src, j["case"], j["metric"], f"{j['value']:.5g}", fmt_tol(j.get("tolerance", {})),
             (j.get("verdict", "?"), "pass" if j.get("verdict") == "pass" else "fail"),
             j.get("reference", ""), j.get("resolution", ""), f"{j.get('wall_time_s', 0):.1f}")
            for src, j in recs]
    sec.table(["source", "case", "metric", "value", "tolerance", "verdict", "reference", "resolution",
               "wall (s)"], rows, "records")
    npass = sum(1 for _, j in recs if j.get("verdict") == "pass")
    sec.para(f"{npass} of {len(recs)} records pass.")
    ctx.quote("records", {"total": len(recs), "pass": npass})
