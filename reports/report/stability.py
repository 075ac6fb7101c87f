"""Section: the stress test of numerical stability (verification/stability/stability_suite.py).

Reads RESULTS_DIR/stability/stability.json (schema slope-sph-stability/1): per case the
suite's assertions (wall crossings, energy drift in m g H, kinetic energy at the end, the
deposit on 1 and 2 threads), the deposit's run-out and height at the wall, and its outcome; the
figure reads the final snapshot of each case's 1-thread run, RESULTS_DIR/stability/<tag>_t1/
fields.h5, and the scene (initial outline, walls) from verification/stability/scenes."""
import os

import matplotlib.pyplot as plt
import numpy as np

import results as R
from .core import NotAvailable, esc, ref

SCHEMA = "slope-sph-stability/1"
STEP = "stability"
SCENES = os.path.join(R.REPO, "verification", "stability", "scenes")


def load(ctx):
    path = os.path.join(ctx.results, STEP, "stability.json")
    j = R.load_json(path)
    if not j or j.get("schema") != SCHEMA:
        if j is not None:
            why = f"has schema {j.get('schema')!r}, not {SCHEMA!r}"
        elif os.path.isfile(os.path.join(ctx.results, STEP, "log")):
            why = f"missing: the step stopped before writing it, see RESULTS_DIR/{STEP}/log"
        else:
            why = "missing"
        raise NotAvailable(f"RESULTS_DIR/{STEP}/stability.json {why} (run_comparison.sh runs "
                           "verification/stability/stability_suite.py --level quick)")
    return j


def case_dir(ctx, case, threads=1):
    """The run folder of one case: the suite names it {tag}_t{threads} (stability_suite.py)."""
    tag = case["case"].replace(" ", "_").replace("=", "").replace(".", "")
    return os.path.join(ctx.results, STEP, f"{tag}_t{threads}")


def final_particles(d):
    """(time, x, y) of the real particles of the last snapshot of d/fields.h5, or None."""
    import h5py
    path = os.path.join(d, "fields.h5")
    if not os.path.isfile(path):
        return None
    with h5py.File(path, "r") as f:
        names = sorted(k for k in f.keys() if k.startswith("snapshot_"))
        if not names:
            return None
        g = f[names[-1]]
        return float(g.attrs["time"]), np.asarray(g["x"], dtype=float), np.asarray(g["y"], dtype=float)


def case_scene(case):
    """The scene of a case as it ran (with its --set overrides), or None when not found."""
    path = os.path.join(SCENES, case["scene"])
    if not os.path.isfile(path):
        return None
    sets = {}
    for s in case.get("set", []):
        k, _, v = s.partition("=")
        sets[k.strip()] = v.strip()
    return R.scene(path, sets)


def upper_envelope(x, y, width):
    """The free surface of a deposit: the highest particle of each bin of `width` along x, at
    its own position, in the order of x (ends at the foremost particle, the run-out)."""
    k = np.floor((x - x.min()) / width).astype(int)
    order = np.lexsort((-y, k))            # by bin, highest first
    first = order[np.r_[True, np.diff(k[order]) != 0]]
    top = first[np.argsort(x[first])]
    last = int(np.argmax(x))
    if last not in top:
        top = np.r_[top, last]
    return x[top], y[top]


def draw_walls(ax, sc):
    for w in sc.get("wall", []):
        a, b = np.asarray(w["from"], dtype=float), np.asarray(w["to"], dtype=float)
        u = (b - a) / max(np.linalg.norm(b - a), 1e-300)
        before, after = w.get("extend", [0.0, 0.0])
        p, q = a - before * u, b + after * u
        ref(ax.plot([p[0], q[0]], [p[1], q[1]], "-", color="0.35", lw=3, solid_capstyle="butt"))


def fig_deposits(ctx, j):
    """One panel per scene: the final particles of its first case, every case's upper envelope
    and run-out, the initial outline and the walls."""
    panels, left_out = {}, []
    for c in j["cases"]:
        d = case_dir(ctx, c)
        snap = final_particles(d) if c.get("status") == "completed" else None
        sc = case_scene(c)
        if snap is None or sc is None:
            left_out.append(f"{c['case']} ({c.get('status') or 'no run'}"
                            + ("" if snap is not None or c.get("status") != "completed"
                               else f", no {os.path.basename(d)}/fields.h5") + ")")
            continue
        panels.setdefault(c["scene"], []).append((c, sc, snap))
    if not panels:
        raise NotAvailable("no case of stability.json completed with a fields.h5 "
                           f"(RESULTS_DIR/{STEP}/<case>_t1/)")
    # Each panel as wide as the figure at equal aspect: heights follow the deposits' extents
    # (the initial outline and every case's final particles).
    extents = []
    for runs in panels.values():
        poly = np.asarray(runs[0][1]["geometry"]["polygon"], dtype=float)
        xs = np.concatenate([poly[:, 0]] + [r[2][1] for r in runs])
        ys = np.concatenate([poly[:, 1]] + [r[2][2] for r in runs])
        span = max(np.ptp(xs), np.ptp(ys), 1e-12)
        extents.append((xs.min() - 0.02 * span, xs.max() + 0.06 * span,
                        ys.min() - 0.03 * span, ys.max() + 0.04 * span))
    width = 11.0
    ratios = [max((y1 - y0) / (x1 - x0), 0.18) for x0, x1, y0, y1 in extents]
    fig, axes = plt.subplots(len(panels), 1, figsize=(width, 1.2 + sum(width * 0.92 * r + 0.9 for r in ratios)),
                             squeeze=False, gridspec_kw={"height_ratios": ratios}, constrained_layout=True)
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for ax, (scene, runs), (x0, x1, y0, y1) in zip(axes[:, 0], panels.items(), extents):
        c0, sc, (t, x, y) = runs[0]
        draw_walls(ax, sc)
        outline = np.asarray(sc["geometry"]["polygon"] + [sc["geometry"]["polygon"][0]], dtype=float)
        floor = float(outline[:, 1].min())
        ref(ax.plot(outline[:, 0], outline[:, 1], "--", color="k", lw=1.0, label="initial outline"))
        # Dots about half a particle spacing across (the axes are about 0.9 of the figure wide).
        size = np.clip(0.5 * c0["dx"] * 0.9 * width * 72.0 / (x1 - x0), 1.5, 8.0) ** 2
        ax.scatter(x, y, s=size, color="0.7", lw=0, label=f"particles at t = {t:.2f} s ({c0['case']})")
        for k, (c, _, (_, xc, yc)) in enumerate(runs):
            col = colours[k % len(colours)]
            ex, ey = upper_envelope(xc, yc, 2.0 * c["dx"])
            run_out = c.get("run_out_m", float(xc.max()))
            ax.plot(ex, ey, "-", color=col, lw=1.6, label=f"{c['case']}: run-out {run_out:.3g} m"
                    + ("" if c.get("outcome") == "PASS" else " (FAIL)"))
            ax.plot([run_out], [floor], "v", color=col, ms=8, clip_on=False)
        ax.set_xlim(x0, x1)
        ax.set_ylim(y0, y1)
        ax.set_aspect("equal")
        ax.set_xlabel("x (m)", fontsize=11)
        ax.set_ylabel("y (m)", fontsize=11)
        ax.tick_params(labelsize=10)
        ax.set_title(f"{sc['scene'].get('description', scene)}: dx = {c0['dx']:g} m, "
                     f"{len(x)} particles", fontsize=11)
        ax.grid(alpha=0.3)
        ax.legend(loc="best", fontsize=9, framealpha=0.9)
    cap = ("Final deposits of the stress-test cases, one panel per scene, in metres at equal scales: grey dots, the "
           "real particles of the panel's first case (1 thread) in its last snapshot; lines, the free surface of "
           "each case's deposit (through the highest particle centre of each bin 2 dx wide, and the foremost "
           "particle); triangles, the run-out (largest x of a particle); dashed, the initial outline; thick grey, "
           "the walls, with the floor's run-out extension.")
    if left_out:
        cap += " Left out (did not complete or no snapshot): " + esc("; ".join(left_out)) + "."
    return fig, cap


def fmt(v, spec, missing="-"):
    return missing if v is None else format(v, spec)


def build(ctx, sec):
    try:
        j = load(ctx)
    except NotAvailable as e:
        sec.intro("The stress test of numerical stability (<code>verification/stability/stability_suite.py</code>) "
                  "runs large-deformation scenes to their end and asserts no particle beyond a wall, no divergence, "
                  "an energy E<sub>kin</sub> + E<sub>pot</sub> + E<sub>el</sub> never above its start by more than "
                  "the suite's tolerance, rest at the end and the same deposit on 1 and 2 threads.")

        def unavailable(err=e):
            raise err
        sec.figure("stability_deposits", "Final deposits of the stress-test cases", unavailable)
        return
    tol, rest = j.get("energy_tolerance"), j.get("rest_tolerance")
    ctx.quote("stability_energy_tolerance", tol)
    sec.intro(f"The stress-test suite (<code>verification/stability/stability_suite.py --level "
              f"{esc(j.get('level', '?'))}</code>) runs large-deformation scenes of "
              "<code>verification/stability/scenes</code> to their end and asserts for every case: no real "
              "particle beyond a wall, no divergence nor non-finite value, the energy E<sub>kin</sub> + "
              f"E<sub>pot</sub> + E<sub>el</sub> never above its start by more than {tol:g} of m g H, the deposit "
              f"at rest at the end (E<sub>kin</sub> below {rest:g} of m g H) and, where a case runs on 1 and 2 "
              "threads, the same deposit bit for bit.")
    rows = []
    for c in j["cases"]:
        ok = c.get("outcome") == "PASS"
        diff = c.get("deposit_difference_2_threads_m")
        rows.append([c["case"], ", ".join(str(t) for t in c.get("threads", [])),
                     fmt(c.get("steps"), "d"), fmt(c.get("run_out_m"), ".4f"), fmt(c.get("height_at_wall_m"), ".4f"),
                     fmt(c.get("max_energy_drift"), ".3g"), fmt(c.get("final_energy_drift"), ".3f"),
                     fmt(c.get("wall_contacts"), "d"), fmt(c.get("max_contact_depth_dx"), ".2g"),
                     fmt(c.get("wall_crossings"), "d"), "-" if diff is None else f"{diff:.3g}",
                     fmt(c.get("wall_time_s"), ".1f"), (c.get("outcome", "?"), "pass" if ok else "fail")])
    sec.table(["case", "threads", "steps", "run-out (m)", "height at wall (m)", "max energy drift (m g H)",
               "final energy drift (m g H)", "wall contacts", "deepest contact (dx)", "crossings",
               "deposit 1 vs 2 threads (m)", "wall (s)", "outcome"], rows)
    npass = sum(1 for c in j["cases"] if c.get("outcome") == "PASS")
    ctx.quote("stability", {"level": j.get("level"), "verdict": j.get("verdict"), "cases": len(j["cases"]),
                            "pass": npass})
    done = R.done(os.path.join(ctx.results, STEP))
    sec.para(f"{npass} of {len(j['cases'])} cases pass; the suite's verdict: {esc(j.get('verdict', '?'))}."
             + ("" if done else f" The step did not finish cleanly (see <code>{STEP}/log</code>).")
             + " Energy drifts are (E(t) - E(0)) / (m g H): the maximum over the run (0 when the energy never rises "
               "above its start) and at the end (negative: dissipated). Run-out: the largest x of a particle; height "
               "at the wall: the highest particle within dx of x = 0; wall contacts: the times, summed over all "
               "steps, that the kinematic wall contact put a particle back at dx/4 from a wall, and the deepest "
               "of them in units of dx (docs/sph_method.md, Wall contact); crossings: real particles beyond a wall "
               "at the end; wall time of the 1-thread run.")
    sec.figure("stability_deposits", "Final deposits of the stress-test cases", lambda: fig_deposits(ctx, j))
