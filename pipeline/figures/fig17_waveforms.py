#!/usr/bin/python3
"""Figure 17: input, reflected and transmitted waveforms at each stress.

The windowed (tapered) series of extract-waves mode joint (<joint-dir>/waves/<stress>/waves.json),
each against time from its own window start.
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
    fig, axes = plt.subplots(1, 3, figsize=(12, 3.6), sharey=True)
    for r in rows:
        w = json.load(open(os.path.join(a.joint_dir, "waves", r["label"], "waves.json")))
        for ax, key in zip(axes, ("input", "reflected", "transmitted")):
            v = w["waves_m_s"][key]
            t = [1e6 * k * w["dt_s"] for k in range(len(v))]
            ax.plot(t, [1e3 * x for x in v], lw=0.9, label=f"{r['stress_Pa'] / 1e6:g} MPa")
            ax.set_title(key)
            ax.set_xlabel("time in window (us)")
    axes[0].set_ylabel("vy (mm/s)")
    axes[2].legend(fontsize=7)
    fig.tight_layout()
    save_png(fig, a.out, dpi=130)


if __name__ == "__main__":
    main()
