#!/usr/bin/python3
"""Force chains of an exported state: every contact in compression drawn as a segment between
its two ball centres, its width and shade in proportion to the normal force.

Reads a VTK file written by pipeline/export_vtk.py (docs/vtk_export.md) with meshio, so the
picture shows what ParaView would: the `line` cells and their `normal_force`.

    pipeline/figures/force_chains.py --vtu joint_120MPa.vtu --out force_chains.png \
        --window 0.60 0.72 --title "Joint at 120 MPa"
"""
import argparse
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import meshio  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402

from figure_output import save_png  # noqa: E402


def contact_segments(mesh):
    """(segments, normal forces in N) of the contacts in compression."""
    points = mesh.points[:, :2]
    for k, block in enumerate(mesh.cells):
        if block.type == "line":
            fn = np.asarray(mesh.cell_data["normal_force"][k], dtype=float)
            pairs = block.data
            keep = np.isfinite(fn) & (fn > 0.0)
            return points[pairs[keep]], fn[keep]
    raise SystemExit("force_chains.py: the file has no line cells (contacts); "
                     "export it with pipeline/export_vtk.py")


def draw(mesh, out, window, title):
    seg, fn = contact_segments(mesh)
    y = seg[:, :, 1].mean(axis=1)
    if window:
        inside = (y >= window[0]) & (y <= window[1])
        seg, fn = seg[inside], fn[inside]
    if len(fn) == 0:
        raise SystemExit(f"force_chains.py: no contact in compression inside y = {window} m")
    scale = fn / np.percentile(fn, 99)
    fig, ax = plt.subplots(figsize=(4.8, 5.0), dpi=120)
    lines = LineCollection(seg, linewidths=0.2 + 2.0 * np.clip(scale, 0, 1.5),
                           array=fn / 1e3, cmap="inferno_r")
    ax.add_collection(lines)
    ax.autoscale()
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(title, fontsize=9)
    fig.colorbar(lines, ax=ax, label="normal force (kN)", shrink=0.8)
    fig.tight_layout()
    save_png(fig, out)


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--vtu", required=True, help="a .vtu file from pipeline/export_vtk.py")
    ap.add_argument("--out", required=True, help="the picture to write (.png)")
    ap.add_argument("--window", nargs=2, type=float, metavar=("Y_MIN_M", "Y_MAX_M"),
                    help="draw only the contacts whose midpoints lie in this band of y (m)")
    ap.add_argument("--title", default="", help="title of the picture")
    a = ap.parse_args(argv)
    draw(meshio.read(a.vtu), a.out, a.window, a.title)


if __name__ == "__main__":
    main(sys.argv[1:])
