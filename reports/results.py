"""Reading the step folders that reports/run_comparison.sh writes (RESULTS_DIR/<step>/).

Every step folder holds meta.json (step name, kind, command) and, once it finished, .done;
RESULTS_DIR/exact/ holds the exact solutions of `slope-exact`. The loaders return None (or
leave a result out) when an input is missing, so that the report can say "not available".
Published reference values are not here: reports/report/published.py holds them.
"""
import glob
import json
import os
import re
import sys

import numpy as np

try:
    import tomllib  # Python >= 3.11 (Debian 12)
except ImportError:  # pragma: no cover
    tomllib = None

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FOS_SCHEMA = "slope-fos/1"  # fos.json of slope-sph fos and slope-fem fos (strength_reduction/fos_result.h)
LEFT_OUT = {}  # path: why a result file was left out (said once on stderr)


def load_json(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def step_dirs(results, prefix):
    """Step folders whose name starts with prefix, finished or with a usable output."""
    out = []
    for d in sorted(glob.glob(os.path.join(results, prefix + "*"))):
        if os.path.isdir(d):
            out.append(d)
    return out


def number_suffix(path, key):
    """The number after `key` in a step folder name: column_sph_treated_dx0.04 -> 0.04."""
    m = re.search(re.escape(key) + r"([0-9.]+)$", os.path.basename(path.rstrip("/")))
    return float(m.group(1)) if m else None


def done(d):
    return os.path.isfile(os.path.join(d, ".done"))


def sph_summary(d):
    s = load_json(os.path.join(d, "summary.json"))
    if s is None or s.get("status") not in ("completed",):
        return None
    return s


def fem_summary(d):
    return load_json(os.path.join(d, "summary.json"))


def fos_json(d):
    """fos.json (schema slope-fos/1) of slope-sph fos or slope-fem fos; None while missing or
    still running, or when it has another schema (said on stderr)."""
    path = os.path.join(d, "fos.json")
    j = load_json(path)
    if j is None:
        return None
    if j.get("schema") != FOS_SCHEMA:
        if path not in LEFT_OUT:
            LEFT_OUT[path] = f"schema {j.get('schema')!r}, not {FOS_SCHEMA!r}"
            print(f"results: {path}: {LEFT_OUT[path]}: left out", file=sys.stderr)
        return None
    if j.get("status") == "running" or not j.get("runs"):
        return None
    return j


def lem_json(d):
    return load_json(os.path.join(d, "lem.json"))


def n_slices(lem):
    s = lem.get("slices")
    return len(s) if isinstance(s, list) else s


def meta_sets(d):
    """The --set overrides of a step's command, as {key: TOML value text}."""
    meta = load_json(os.path.join(d, "meta.json")) or {}
    cmd = meta.get("command", [])
    sets = {}
    for i, a in enumerate(cmd):
        if a == "--set" and i + 1 < len(cmd) and "=" in cmd[i + 1]:
            k, v = cmd[i + 1].split("=", 1)
            sets[k.strip()] = v.strip()
    return sets


def meta_option(d, option):
    """The value after `option` (e.g. --threads) in a step's command, as text; None if absent."""
    cmd = (load_json(os.path.join(d, "meta.json")) or {}).get("command", [])
    for i, a in enumerate(cmd[:-1]):
        if a == option:
            return cmd[i + 1]
    return None


def scene(path, sets=None):
    """The scene TOML (path relative to the repository or absolute), with --set overrides."""
    if tomllib is None:
        raise RuntimeError("tomllib needs Python >= 3.11")
    p = path if os.path.isabs(path) else os.path.join(REPO, path)
    with open(p, "rb") as f:
        sc = tomllib.load(f)
    for k, v in (sets or {}).items():
        sec, _, key = k.partition(".")
        sc.setdefault(sec, {})[key] = tomllib.loads("v = " + v)["v"]
    return sc


def scene_file(name):
    return os.path.join(REPO, "verification", "scenes", name + ".toml")


def read_snapshots(h5path, with_dummy=False):
    """[(time, {field: array}), ...] from an SPH fields.h5."""
    import h5py
    snaps = []
    with h5py.File(h5path, "r") as f:
        for name in sorted(k for k in f.keys() if k.startswith("snapshot_")):
            g = f[name]
            fields = {k: np.asarray(g[k]) for k in g.keys() if not isinstance(g[k], h5py.Group)}
            if with_dummy and "dummy" in g:
                fields["dummy"] = {k: np.asarray(g["dummy"][k]) for k in g["dummy"].keys()}
            snaps.append((float(g.attrs["time"]), fields))
    return snaps


def index_by_id(reference_ids, ids):
    """Where each of `ids` sits in `reference_ids` (two snapshots of the same particles, in the
    orders the cell sort left them): reference_field[index_by_id(ref["id"], f["id"])] is aligned
    with f."""
    order = np.argsort(reference_ids)
    return order[np.searchsorted(reference_ids, ids, sorter=order)]


def fem_cells(vtu_path):
    """Cell-mean fields of a slope-fem VTU at the cell centres: (centres (n, 2), {name: (n,)}).

    deal.II writes each cell as a patch of (s+1)^2 points carrying the cell mean, split into s^2
    VTK cells: points/cells = ((s+1)/s)^2 gives s.
    """
    import vtu
    pts, arrays = vtu.read_vtu(vtu_path)
    ncells = arrays.pop("__cells__")
    n = len(pts)
    for s in range(1, 9):
        k = (s + 1) ** 2
        if n % k == 0 and ncells == (n // k) * s * s:
            centres = pts[:, :2].reshape(-1, k, 2).mean(axis=1)
            cells = {key: v.reshape(-1, k)[:, 0] for key, v in arrays.items() if v.ndim == 1}
            return centres, cells
    raise ValueError(f"{vtu_path}: cannot find the patch size")


def exact_solution(results, name):
    """(path, JSON) of RESULTS_DIR/exact/NAME.json (slope-exact's output); JSON None if missing."""
    path = os.path.join(results, "exact", name + ".json")
    return path, load_json(path)


class FosResult:
    """One finished factor-of-safety search (fos.json, schema slope-fos/1), either solver."""

    SIZE_KEYS = {"sph": ("dx", "dx"), "fem": ("element_size", "h")}  # resolution key, label

    def __init__(self, d, j):
        self.dir, self.json = d, j
        self.solver = j["solver"]
        self.scene = j.get("scene")
        self.fos = j.get("fos")                        # None when not bracketed
        br = j.get("bracket") or [None, None]
        self.bracket = (br[0], br[1])                  # (largest stable, smallest failed), None if missing
        self.bracketed = bool(j.get("bracketed")) and self.fos is not None
        self.message = j.get("message", "")
        self.runs = sorted(j["runs"], key=lambda r: r["srf"])
        self.srf_runs = int(j.get("srf_runs", len(self.runs)))
        self.wall_time_s = float(j.get("wall_time_s", sum(r.get("wall_time_s", 0.0) for r in self.runs)))
        self.criterion = j.get("criterion") or {}
        self.resolution = j.get("resolution") or {}
        self.details = j.get("details") or {}
        self.plan = j.get("plan") or {}
        key, self.size_label = self.SIZE_KEYS.get(self.solver, ("dx", "dx"))
        size = self.resolution.get(key)
        self.size = float(size) if size is not None else number_suffix(d, "_" + self.size_label)
        fs = j.get("failure_surface")
        self.failure_surface = None                    # (srf, points (n, 2)) at the smallest failed SRF
        if isinstance(fs, dict) and fs.get("points"):
            self.failure_surface = (float(fs["srf"]), np.asarray(fs["points"], dtype=float).reshape(-1, 2))

    @property
    def resolution_text(self):
        return f"{self.size_label} = {self.size:g} m"

    @property
    def model_size(self):
        """Particles (SPH) or cells (FEM) of the model, as text; None if not stated."""
        if self.solver == "sph":
            n = self.resolution.get("particles", self.details.get("particles"))
            return f"{n} particles" if n is not None else None
        mesh = self.details.get("mesh") or self.resolution
        return f"{mesh['cells']} cells" if "cells" in mesh else None


def fos_results(results, prefix):
    """[FosResult] of the finished FOS steps whose names start with prefix, coarsest first."""
    out = []
    for d in step_dirs(results, prefix):
        j = fos_json(d)
        if j is not None:
            r = FosResult(d, j)
            if r.size is not None:
                out.append(r)
    return sorted(out, key=lambda r: -r.size)


def finest_triple_gci(runs):
    """(the three finest bracketed FosResults, their GCI study by verification/convergence/gci.py
    with each FOS's half bracket as its search uncertainty), or None with fewer than three."""
    done = sorted((r for r in runs if r.bracketed), key=lambda r: r.size)[:3]
    if len(done) < 3:
        return None
    convergence = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "verification", "convergence")
    if convergence not in sys.path:
        sys.path.insert(0, convergence)
    from gci import gci
    return done, gci([r.size for r in done], [r.fos for r in done],
                     u=[0.5 * (r.bracket[1] - r.bracket[0]) for r in done])


def study_fos_results(study_dir, slope, solver):
    """[FosResult] of a grid-convergence study folder of verification/convergence/run_studies.sh
    (ctest gci_studies: STUDY_DIR/work/<slope>_<solver>/<solver>_<spacing>/fos.json), coarsest
    first; [] where it has none."""
    out = []
    for d in glob.glob(os.path.join(study_dir, "work", f"{slope}_{solver}", f"{solver}_*")):
        j = fos_json(d) if os.path.isdir(d) else None
        if j is not None:
            r = FosResult(d, j)
            if r.size is not None:
                out.append(r)
    return sorted(out, key=lambda r: -r.size)


def campaign(results):
    """RESULTS_DIR/campaign.json of run_comparison.sh (level, commit, date), or None."""
    return load_json(os.path.join(results, "campaign.json"))


def campaign_text(results):
    """'level L, commit C, DATE' of a campaign's results folder (plain text), or None."""
    c = campaign(results)
    if not c:
        return None
    return f"level {c.get('level', '?')}, commit {c.get('commit', '?')}, {str(c.get('date', '?'))[:10]}"

