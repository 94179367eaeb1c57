#!/usr/bin/python3
"""Fig. 13: relative change of the mid-model P-wave velocity against frequency, four packings.

c_p(f) / c_p(f_min) - 1 in %, c_p(f) the cross-correlation speed between the speed
sections (mid-model). Reads results/<name>/resolution/*/summary.json.
"""
import argparse

import matplotlib.pyplot as plt

from figure_output import save_png
from resolution_data import label, load_summaries


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--results", required=True)
    parser.add_argument("--frequency", type=float, help="unused (common figure interface)")
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    summaries = load_summaries(args.results)
    fig, ax = plt.subplots(figsize=(7, 4.4), constrained_layout=True)
    for k, (case, s) in enumerate(summaries.items()):
        f = [r["frequency_Hz"] / 1000 for r in s["runs"]]
        c = [r["c_p_xcorr_m_s"] for r in s["runs"]]
        ax.plot(f, [100 * (x / c[0] - 1) for x in c], "o-", color=f"C{k}",
                label=f"{label(case)} ({100 * s['dispersion']:+.2f} %)")
    ax.axhline(0, color="0.4", lw=0.8)
    ax.set_xscale("log")
    ticks = sorted({r["frequency_Hz"] / 1000 for s in summaries.values() for r in s["runs"]})
    ax.set_xticks(ticks, [f"{x:g}" for x in ticks])
    ax.minorticks_off()
    ax.set_xlabel("Ricker central frequency (kHz)")
    ax.set_ylabel("c_p(f) / c_p(f_min) − 1 (%)")
    ax.set_title("Relative change of the mid-model P-wave velocity")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    save_png(fig, args.out, dpi=150)


if __name__ == "__main__":
    main()
