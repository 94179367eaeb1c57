#!/usr/bin/python3
"""Fig. 12: P-wave velocity along the model, for each frequency and packing.

One panel per packing; each line is one Ricker frequency: the speed between consecutive
probe sections (segment_speeds_m_s of waves.json, from cross-correlation delays) drawn at
the segment's mid-height. Dotted: the packing's reference speed (analytic for the lattices,
the paper's 4191 m/s for the BPM). Reads results/<name>/resolution/*/summary.json.
"""
import argparse

import matplotlib.pyplot as plt
import numpy as np

from figure_output import save_png
from resolution_data import label, load_summaries


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--results", required=True)
    parser.add_argument("--frequency", type=float, help="unused (common figure interface)")
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    summaries = load_summaries(args.results)
    n = len(summaries)
    fig, axes = plt.subplots(1, n, figsize=(3.6 * n, 4.2), sharey=False, squeeze=False,
                             constrained_layout=True)
    cmap = plt.get_cmap("viridis")
    for ax, (case, s) in zip(axes[0], summaries.items()):
        runs = s["runs"]
        for k, r in enumerate(runs):
            h = np.asarray(r["sections_m"])
            mid = 0.5 * (h[1:] + h[:-1])
            ax.plot(1e3 * mid, r["segment_speeds_m_s"], "o-", ms=3,
                    color=cmap(k / max(1, len(runs) - 1)), label=f"{r['frequency_Hz'] / 1000:g} kHz")
        ax.axhline(s["c_p_reference_m_s"], color="k", ls=":", lw=1,
                   label=f"{s['c_p_reference_is']} {s['c_p_reference_m_s']:.0f} m/s")
        ax.set_title(label(case))
        ax.set_xlabel("height of segment mid-point (mm)")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=6, ncol=2)
    axes[0][0].set_ylabel("P-wave velocity between sections (m/s)")
    save_png(fig, args.out, dpi=150)


if __name__ == "__main__":
    main()
