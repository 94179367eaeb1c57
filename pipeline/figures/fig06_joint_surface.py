#!/usr/bin/python3
"""Figure 6: the joint faces after the cut.

From compress mode joint's result.json: the lower and upper wall profiles (the top of the
lower face's balls and the bottom of the upper face's, along x) and the aperture between them.
"""
import argparse
import json

import matplotlib

matplotlib.use("Agg")  # no display on CI machines
import matplotlib.pyplot as plt  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--compress", required=True, help="compress mode joint result.json")
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    joint = json.load(open(a.compress))["joint"]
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
    fig.savefig(a.out, dpi=150)


if __name__ == "__main__":
    main()
