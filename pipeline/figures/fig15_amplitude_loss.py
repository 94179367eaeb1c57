#!/usr/bin/python3
"""Fig. 15: relative amplitude loss between sections 1 and 5 against wavelength / diameter.

loss = 1 - peak(last section) / peak(reference section); lambda = c_p mean / f,
d = 2 x mean radius. The dashed line is the loss threshold (5 %); the marker on it is the
interpolated lambda/d at the threshold, and the open marker the paper's value.
Reads results/<name>/resolution/*/summary.json.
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
    fig, ax = plt.subplots(figsize=(7.5, 4.6), constrained_layout=True)
    threshold = 0.05
    for k, (case, s) in enumerate(summaries.items()):
        threshold = s["loss_threshold"]
        x = [r["lambda_over_d"] for r in s["runs"]]
        y = [100 * r["loss"] for r in s["runs"]]
        lod = s["lambda_over_d_at_threshold"]
        text = f"{lod:.1f}" if lod is not None else "n/a"
        ax.plot(x, y, "o-", color=f"C{k}", label=f"{label(case)}: λ/d = {text}")
        if lod is not None:
            ax.plot([lod], [100 * threshold], "D", color=f"C{k}", ms=7)
        if s.get("lambda_over_d_paper"):
            ax.plot([s["lambda_over_d_paper"]], [100 * threshold], "o", mfc="none",
                    color=f"C{k}", ms=10)
    ax.axhline(100 * threshold, color="r", ls="--", lw=1,
               label=f"{100 * threshold:g} % loss (open: paper)")
    ax.set_xscale("log")
    ax.set_xlabel("wavelength / mean diameter  (λ / d)")
    ax.set_ylabel("amplitude loss, section 1 → 5 (%)")
    ax.set_title("Relative peak-amplitude loss against particles per wavelength")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    save_png(fig, args.out, dpi=150)


if __name__ == "__main__":
    main()
