#!/usr/bin/python3
"""Figure (paper Fig. 3): the BPM packing with its boundary strips coloured.

Reads the packing's state file (BPMSTATE, layout in kernels/include/bpm/core/io.hpp):
positions, radii and group masks are not in the results database.
"""
import argparse
import json
import struct

import matplotlib
import numpy as np

matplotlib.use("Agg")  # no display on CI machines
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.collections import PatchCollection  # noqa: E402
from matplotlib.patches import Circle  # noqa: E402

from figure_output import save_png  # noqa: E402

COLOURS = {"bottom": "tab:blue", "top": "tab:red", "left": "tab:green", "right": "tab:orange"}


def read_state(path):
    with open(path, "rb") as f:
        data = f.read()
    magic, version, header_bytes, n, _nc, _payload, _check = struct.unpack_from("<8sIIQQQQ", data)
    pos = header_bytes
    (meta_len,) = struct.unpack_from("<Q", data, pos)
    pos += 8
    meta = json.loads(data[pos:pos + meta_len])
    pos += meta_len
    arrays = {}
    for name in ("x", "y", "theta", "vx", "vy", "omega", "radius", "mass", "inertia"):
        arrays[name] = np.frombuffer(data, "<f8", n, pos)
        pos += 8 * n
    arrays["groups"] = np.frombuffer(data, "<u4", n, pos)
    return meta, arrays


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--state", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--window-m", type=float, default=0.09,
                    help="height of the bottom and top windows drawn (m)")
    args = ap.parse_args()
    meta, s = read_state(args.state)
    names = meta.get("groups", ["bottom", "top", "left", "right"])
    x, y, r, g = s["x"], s["y"], s["radius"], s["groups"]
    y0, y1 = y.min(), y.max()
    fig, axes = plt.subplots(1, 2, figsize=(8, 5))
    for ax, (lo, hi), title in ((axes[0], (y1 - args.window_m, y1 + 1), "top"),
                                (axes[1], (y0 - 1, y0 + args.window_m), "bottom")):
        sel = (y > lo) & (y < hi)
        colours = []
        for mask in g[sel]:
            c = "0.8"
            for bit, name in enumerate(names):
                if mask & (1 << bit) and name in COLOURS:
                    c = COLOURS[name]
            colours.append(c)
        patches = [Circle((xi, yi), ri) for xi, yi, ri in zip(x[sel], y[sel], r[sel])]
        ax.add_collection(PatchCollection(patches, facecolor=colours, edgecolor="k", lw=0.1))
        ax.set_xlim(x.min() - 1e-3, x.max() + 1e-3)
        ax.set_ylim(max(lo, y0 - 1e-3), min(hi, y1 + 1e-3))
        ax.set_aspect("equal")
        ax.set_title(f"{title} of the specimen")
        ax.set_xlabel("x (m)")
    axes[0].set_ylabel("y (m)")
    fig.tight_layout()
    save_png(fig, args.out, dpi=200)


if __name__ == "__main__":
    main()
