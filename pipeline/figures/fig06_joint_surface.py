#!/usr/bin/python3
"""Figure 6: the joint faces after the cut.

From compress mode joint's result.json: the lower and upper wall profiles (the top of the
lower face's balls and the bottom of the upper face's, along x) and the aperture between them.
"""
from joint_compress_data import parse  # sets the Agg backend first
from figure_output import save_png

import matplotlib.pyplot as plt  # noqa: E402


def main():
    result, out = parse(__doc__)
    joint = result["joint"]
    prof = joint["profile"]
    x = [v * 1e3 for v in prof["x_m"]]
    y0 = joint["joint_y_m"]
    fig, ax = plt.subplots(figsize=(7, 3))
    ax.plot(x, [(v - y0) * 1e3 for v in prof["lower_m"]], "-", label="lower face (top of its balls)")
    ax.plot(x, [(v - y0) * 1e3 for v in prof["upper_m"]], "-", label="upper face (bottom of its balls)")
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("height above the cut line (mm)")
    ax.set_title(f"joint faces: {joint['balls_deleted']} balls deleted, mean aperture "
                 f"{joint['aperture_mean_m'] * 1e3:.2f} mm")
    ax.legend(fontsize=8)
    fig.tight_layout()
    save_png(fig, out, dpi=150)


if __name__ == "__main__":
    main()
