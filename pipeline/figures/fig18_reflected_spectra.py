#!/usr/bin/python3
"""Figure 18: reflected spectra |R(w)|/|I(w)| over the fit band, with the DDT fit at K_R.

From fit-ddt (<joint-dir>/ddt/<stress>/ddt.json): the measured ratio (dots) and
|R| = (wZ/2K)/sqrt(1 + (wZ/2K)^2) at the fitted K_R (lines), one colour per stress.
"""
import argparse
import json
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

WHICH, KEY, RATIO = "R", "K_R_Pa_per_m", "R_ratio"


def model(omega, K, Z):
    x = omega * Z / (2 * K)
    t = 1 / math.sqrt(1 + x * x)
    return x * t if WHICH == "R" else t


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--joint-dir", required=True)
    ap.add_argument("--summary", required=True)
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    rows = json.load(open(a.summary))["rows"]
    fig, ax = plt.subplots(figsize=(6, 4))
    for r in rows:
        d = json.load(open(os.path.join(a.joint_dir, "ddt", r["label"], "ddt.json")))
        f = d["band_frequency_Hz"]
        line = ax.plot([x / 1e3 for x in f], d[RATIO], "o", ms=3,
                       label=f"{r['stress_Pa'] / 1e6:g} MPa, K = {d[KEY] / 1e9:.0f} GPa/m")
        ax.plot([x / 1e3 for x in f],
                [model(2 * math.pi * x, d[KEY], d["Z_Pa_s_per_m"]) for x in f], "-",
                color=line[0].get_color(), lw=0.9)
    ax.set_xlabel("frequency (kHz)")
    ax.set_ylabel(f"|{WHICH}| / |I|")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(a.out, dpi=130)


if __name__ == "__main__":
    main()
