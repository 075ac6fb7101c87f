"""Comparing two fos.json files field by field, for the tests that must reproduce a search
(MPI ranks, resume): numbers compared as parsed doubles (bit for bit), the fields that measure
the machine (wall times, the threads a run ended with) or the launch (MPI ranks) left out."""
import os
import shutil

MACHINE_KEYS = {"wall_time_s", "mpi_ranks", "threads_at_end", "early_stop_wall_time_s_estimate",
                "geostatic_reuse_wall_time_s", "srf_runs_wall_time_s"}


def strip(v):
    """`v` without the machine's fields, at any depth."""
    if isinstance(v, dict):
        return {k: strip(x) for k, x in v.items() if k not in MACHINE_KEYS}
    if isinstance(v, list):
        return [strip(x) for x in v]
    return v


def differences(a, b, path="fos.json"):
    """Every place where a and b differ, as 'path: a != b' lines."""
    if type(a) is not type(b):
        return [f"{path}: {a!r} != {b!r}"]
    if isinstance(a, dict):
        out = [f"{path}.{k}: only in one" for k in set(a) ^ set(b)]
        for k in sorted(set(a) & set(b)):
            out += differences(a[k], b[k], f"{path}.{k}")
        return out
    if isinstance(a, list):
        if len(a) != len(b):
            return [f"{path}: length {len(a)} != {len(b)}"]
        return [e for i, (x, y) in enumerate(zip(a, b)) for e in differences(x, y, f"{path}[{i}]")]
    return [] if a == b else [f"{path}: {a!r} != {b!r}"]


def case_arguments(argv):
    """(SLOPE_SPH, SCENE, WORK_DIR, extra arguments) of a case's command line
    `SCRIPT SLOPE_SPH SCENE WORK_DIR [--set KEY=VALUE ...]`, with WORK_DIR made anew."""
    exe, scene, work = argv[1:4]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    return exe, scene, work, argv[4:]
