#!/usr/bin/python3
"""Figure 16: ball velocity vectors near the joint while the 15 kHz wave crosses it.

Reads the joint-mode dynamic-inject snapshots (<joint-dir>/inject/<stress>/snapshots.json:
balls within snapshot_half_band_m of the joint line, at the incident peak's arrival at the
joint and half a period before and after) for the highest and the lowest wave stress.
"""
import argparse
import json
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from figure_output import save_png  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--joint-dir", required=True)
    ap.add_argument("--summary", required=True)
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    rows = json.load(open(a.summary))["rows"]
    picks = [rows[0], rows[-1]] if len(rows) > 1 else rows
    snaps = [json.load(open(os.path.join(a.joint_dir, "inject", r["label"], "snapshots.json")))
             for r in picks]
    n_t = max(len(s["snapshots"]) for s in snaps)
    fig, axes = plt.subplots(len(snaps), n_t, figsize=(3.2 * n_t, 3.0 * len(snaps)),
                             squeeze=False)
    for row, (r, s) in enumerate(zip(picks, snaps)):
        for col, snap in enumerate(s["snapshots"]):
            ax = axes[row][col]
            x = [1e3 * v for v in snap["x_m"]]
            y = [1e3 * v for v in snap["y_m"]]
            ax.quiver(x, y, snap["vx_m_s"], snap["vy_m_s"], scale=20 * s["amplitude_m_s"],
                      width=0.004)
            ax.axhline(1e3 * s["joint_height_m"], color="r", lw=0.6)
            ax.set_aspect("equal")
            ax.set_title(f"{r['stress_Pa'] / 1e6:g} MPa, t = {1e6 * snap['t_s']:.0f} us",
                         fontsize=8)
            ax.set_xlabel("x (mm)")
            ax.set_ylabel("y (mm)")
    fig.tight_layout()
    save_png(fig, a.out, dpi=130)


if __name__ == "__main__":
    main()
