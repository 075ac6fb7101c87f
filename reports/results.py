"""Reading the step folders that reports/run_comparison.sh writes (RESULTS_DIR/<step>/).

Every step folder holds meta.json (step name, kind, command) and, once it finished, .done.
The loaders return None when an input is missing, so that the report can say "not available".
"""
import glob
import json
import os
import re

import numpy as np

try:
    import tomllib  # Python >= 3.11 (Debian 12)
except ImportError:  # pragma: no cover
    tomllib = None

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# Published and reference numbers (DESIGN.md section 5, docs/lem.md).
GL_FE_PUBLISHED = 1.4        # Griffiths & Lane (1999), Example 1, FE
GL_BISHOP_PUBLISHED = 1.380  # Bishop & Morgenstern chart, quoted by Griffiths & Lane
PAPER_ONE_CRACK_FOS = 1.1    # the paper, section 4.2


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
    """fos.json of slope-fem or slope-sph fos; None while missing or still running."""
    j = load_json(os.path.join(d, "fos.json"))
    if j is None or j.get("status") == "running" or not j.get("runs"):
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


def finished_fem_fos(results, prefix):
    """[(h, dir, fos.json)] of the FEM FOS steps with the given prefix, by element size."""
    out = []
    for d in step_dirs(results, prefix):
        j = fos_json(d)
        h = number_suffix(d, "_h")
        if j is not None and h is not None:
            out.append((h, d, j))
    return sorted(out, key=lambda t: -t[0])


def finished_sph_fos(results, prefix):
    out = []
    for d in step_dirs(results, prefix):
        j = fos_json(d)
        dx = number_suffix(d, "_dx")
        if j is not None and dx is not None:
            out.append((dx, d, j))
    return sorted(out, key=lambda t: -t[0])


def fos_wall(j):
    if "total_wall_time_s" in j:
        return float(j["total_wall_time_s"])
    if "wall_time_s" in j:
        return float(j["wall_time_s"])
    return float(sum(r.get("wall_time_s", 0.0) for r in j.get("runs", [])))
