"""Shared by Figs. 18 and 19: measured spectral ratio over the fit band with the DDT curve.

From fit-ddt (<joint-dir>/ddt/<stress>/ddt.json): the measured ratio (dots) and the DDT
|T| = 1/sqrt(1 + (wZ/2K)^2), |R| = (wZ/2K)|T| at the fitted K (lines), one colour per stress.
"""
import argparse
import json
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from figure_output import save_png  # noqa: E402


def model(which, omega, K, Z):
    x = omega * Z / (2 * K)
    t = 1 / math.sqrt(1 + x * x)
    return x * t if which == "R" else t


def main(which, title):
    """Draws |which|/|I| against frequency with the DDT curve at the fitted K."""
    key, ratio = f"K_{which}_Pa_per_m", f"{which}_ratio"
    ap = argparse.ArgumentParser(description=title)
    ap.add_argument("--joint-dir", required=True)
    ap.add_argument("--summary", required=True)
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    rows = json.load(open(a.summary))["rows"]
    fig, ax = plt.subplots(figsize=(6, 4))
    for r in rows:
        d = json.load(open(os.path.join(a.joint_dir, "ddt", r["label"], "ddt.json")))
        f = d["band_frequency_Hz"]
        line = ax.plot([x / 1e3 for x in f], d[ratio], "o", ms=3,
                       label=f"{r['stress_Pa'] / 1e6:g} MPa, K = {d[key] / 1e9:.0f} GPa/m")
        ax.plot([x / 1e3 for x in f],
                [model(which, 2 * math.pi * x, d[key], d["Z_Pa_s_per_m"]) for x in f], "-",
                color=line[0].get_color(), lw=0.9)
    ax.set_xlabel("frequency (kHz)")
    ax.set_ylabel(f"|{which}| / |I|")
    ax.legend(fontsize=7)
    fig.tight_layout()
    save_png(fig, a.out, dpi=130)

