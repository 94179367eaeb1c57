#!/usr/bin/python3
"""Fig. 14: peak amplitude against distance / mean diameter, for each frequency and packing.

One panel per packing; each line is one frequency: the peak of the section-averaged
vertical velocity at each probe section, relative to the reference section, against the
section's height divided by the packing's mean diameter. Reads
results/<name>/resolution/*/summary.json.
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
    fig, axes = plt.subplots(1, n, figsize=(3.6 * n, 4.2), sharey=True, squeeze=False,
                             constrained_layout=True)
    cmap = plt.get_cmap("viridis")
    for ax, (case, s) in zip(axes[0], summaries.items()):
        runs, d = s["runs"], s["mean_diameter_m"]
        for k, r in enumerate(runs):
            a = np.asarray(r["peak_amplitude_m_s"])
            ax.plot(np.asarray(r["sections_m"]) / d, a / a[0], "o-", ms=3,
                    color=cmap(k / max(1, len(runs) - 1)), label=f"{r['frequency_Hz'] / 1000:g} kHz")
        ax.axhline(1 - s["loss_threshold"], color="r", ls="--", lw=0.8)
        ax.set_title(label(case))
        ax.set_xlabel("distance / mean diameter")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=6, ncol=2)
    axes[0][0].set_ylabel("peak amplitude / peak at reference section")
    save_png(fig, args.out, dpi=150)


if __name__ == "__main__":
    main()
