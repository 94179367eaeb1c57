#!/usr/bin/python3
"""Figure 10a: where the joint faces touch, at each saved stress.

From compress mode joint's result.json: the joint's wall profiles and, per saved stress, the
wall balls in a joint contact in compression (circles) and those past the hardening overlap
(filled), one row per stress.
"""
from joint_compress_data import parse  # sets the Agg backend first
from figure_output import save_png

import matplotlib.pyplot as plt  # noqa: E402


def main():
    result, out = parse(__doc__)
    joint, maps = result["joint"], result["contact_maps"]
    prof, y0 = joint["profile"], joint["joint_y_m"]
    x = [v * 1e3 for v in prof["x_m"]]
    fig, axes = plt.subplots(len(maps), 1, figsize=(8, 0.9 * len(maps) + 1), sharex=True,
                             squeeze=False)
    for ax, entry in zip(axes[:, 0], maps):
        ax.plot(x, [(v - y0) * 1e3 for v in prof["lower_m"]], color="0.6", lw=0.8)
        ax.plot(x, [(v - y0) * 1e3 for v in prof["upper_m"]], color="0.6", lw=0.8)
        touch, hard = entry["map"]["contact_balls"], entry["map"]["second_branch_balls"]
        ax.scatter([b[0] * 1e3 for b in touch], [(b[1] - y0) * 1e3 for b in touch], s=14,
                   facecolors="none", edgecolors="tab:blue")
        ax.scatter([b[0] * 1e3 for b in hard], [(b[1] - y0) * 1e3 for b in hard], s=14,
                   color="tab:red")
        ax.set_ylabel(f"{entry['stress_Pa'] / 1e6:g} MPa", rotation=0, ha="right", fontsize=8)
        ax.set_yticks([])
    axes[-1, 0].set_xlabel("x (mm)")
    axes[0, 0].set_title("joint contacts: open circles in compression, filled past d_radius r_min")
    fig.tight_layout()
    save_png(fig, out, dpi=150)


if __name__ == "__main__":
    main()
