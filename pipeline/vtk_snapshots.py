"""The joint wave runs' velocity snapshots as VTK point sets (export_vtk.py --snapshots).

dynamic-inject mode joint writes <joint>/inject/<stress>/snapshots.json: the balls within
snapshot_half_band_m of the joint line, at a few times of the run, as
{..., "snapshots": [{t_s, x_m, y_m, radius_m, vx_m_s, vy_m_s}, ...]} with positions from the
specimen's lower-left corner. No contacts are stored there, so each snapshot is points only
(docs/vtk_export.md).
"""
import json
import math

import numpy as np

EXIT_SNAPSHOTS = 7  # the snapshots file is unreadable or malformed
FIELDS = ("x_m", "y_m", "radius_m", "vx_m_s", "vy_m_s")


class SnapshotError(Exception):
    code = EXIT_SNAPSHOTS


def _check_snapshot(path, k, snap):
    if not isinstance(snap, dict) or not all(key in snap for key in ("t_s",) + FIELDS):
        raise SnapshotError(f"{path}: snapshots[{k}] lacks a key, allowed an object with "
                            f"t_s, {', '.join(FIELDS)}")
    t = snap["t_s"]
    if not isinstance(t, (int, float)) or not math.isfinite(t):
        raise SnapshotError(f"{path}: snapshots[{k}].t_s = {t!r}, allowed a finite number")
    n = len(snap["x_m"]) if isinstance(snap["x_m"], list) else -1
    arrays = {}
    for key in FIELDS:
        values = snap[key]
        if not isinstance(values, list) or len(values) != n:
            raise SnapshotError(f"{path}: snapshots[{k}].{key} has "
                                f"{len(values) if isinstance(values, list) else 'no'} values, "
                                f"allowed a list as long as x_m ({n})")
        try:
            arrays[key] = np.asarray(values, dtype=float)
        except (TypeError, ValueError):
            raise SnapshotError(f"{path}: snapshots[{k}].{key} holds a non-number, allowed "
                                "finite numbers") from None
        bad = np.flatnonzero(~np.isfinite(arrays[key]))
        if bad.size:
            raise SnapshotError(f"{path}: snapshots[{k}].{key}[{bad[0]}] = "
                                f"{values[bad[0]]!r}, allowed a finite number")
    bad = np.flatnonzero(arrays["radius_m"] <= 0)
    if bad.size:
        raise SnapshotError(f"{path}: snapshots[{k}].radius_m[{bad[0]}] = "
                            f"{arrays['radius_m'][bad[0]]}, allowed (0, inf)")
    return float(t), arrays


def read_snapshots(path):
    """[(t_s, {field: array}), ...] in file order."""
    try:
        with open(path) as handle:
            doc = json.load(handle)
    except OSError as e:
        raise SnapshotError(f"{path}: cannot read: {e.strerror}") from None
    except ValueError as e:
        raise SnapshotError(f"{path}: not valid JSON: {e}") from None
    snaps = doc.get("snapshots") if isinstance(doc, dict) else None
    if not isinstance(snaps, list) or not snaps:
        raise SnapshotError(f"{path}: snapshots = {snaps!r:.40}, allowed a non-empty list")
    return [_check_snapshot(path, k, snap) for k, snap in enumerate(snaps)]


def snapshot_mesh(meshio, arrays):
    n = len(arrays["x_m"])
    zeros = np.zeros(n)
    points = np.column_stack([arrays["x_m"], arrays["y_m"], zeros])
    cells = [("vertex", np.arange(n, dtype=np.int64).reshape(-1, 1))]
    velocity = np.column_stack([arrays["vx_m_s"], arrays["vy_m_s"], zeros])
    return meshio.Mesh(points, cells, point_data={"radius": arrays["radius_m"],
                                                  "velocity": velocity})
