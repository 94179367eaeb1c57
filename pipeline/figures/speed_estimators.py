#!/usr/bin/python3
"""Figure: c_p against Ricker frequency by six travel-time estimators, one panel per packing.

Reads only results/<name>/tables/speed_estimators.json and speed_estimators_summary.json
(pipeline/speed_estimator_tables.py). Each panel: one line per estimator
(docs/speed_estimators.md), the packing's analytic long-wave c_p (dotted) and the paper's
c_p (dashed); for a packing whose paper dispersion is given (the BPM's +3 % from 5 to
200 kHz) the paper's trend is drawn through its c_p. The y axis spans the estimators' values
within 5 % of the panel's median: an estimate outside (the BPM's per-ball peaks at the
highest frequencies) is named in the panel, not drawn.
"""
import argparse
import json
import os
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")  # no display on CI machines
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from figure_output import save_png  # noqa: E402

STYLES = ["o-", "s--", "^-", "v-", "D--", "x-"]
SPAN = 0.05  # the y axis holds estimates within this fraction of the panel's median


def load(tables_dir):
    with open(os.path.join(tables_dir, "speed_estimators.json")) as handle:
        runs = json.load(handle)["rows"]
    with open(os.path.join(tables_dir, "speed_estimators_summary.json")) as handle:
        summary = json.load(handle)["rows"]
    packings = defaultdict(lambda: {"estimators": {}, "curves": defaultdict(list)})
    for row in summary:
        p = packings[row["case"]]
        p["estimators"][row["estimator"]] = row["estimator_label"]
        p.update({k: row[k] for k in ("c_p_analytic_m_s", "c_p_paper_m_s", "paper_dispersion",
                                      "f_min_Hz", "f_max_Hz")})
    for row in runs:
        if row["run"] != "study":
            continue
        for name in packings[row["case"]]["estimators"]:
            packings[row["case"]]["curves"][name].append(
                (row["frequency_Hz"], row[f"c_p_{name}_m_s"]))
    if not packings:
        raise SystemExit(f"error: {tables_dir} holds no speed-estimator rows")
    return packings


def reference_lines(ax, p):
    """The analytic long-wave speed and the paper's c_p (with its trend, if it gives one)."""
    if p["c_p_analytic_m_s"]:
        ax.axhline(p["c_p_analytic_m_s"], color="0.3", ls=":", lw=1.2,
                   label=f"analytic long-wave {p['c_p_analytic_m_s']:.0f} m/s")
    paper = p["c_p_paper_m_s"]
    if paper is None:
        return []
    if p["paper_dispersion"] is None:
        ax.axhline(paper, color="k", ls="--", lw=1.0, label=f"paper {paper:.0f} m/s")
        return [paper]
    # the paper's mean c_p, rising by its dispersion from f_min to f_max (linear in log f)
    d = p["paper_dispersion"]
    ends = [paper * (1 - d / 2), paper * (1 + d / 2)]
    ax.plot([p["f_min_Hz"] / 1e3, p["f_max_Hz"] / 1e3], ends, "k--", lw=1.0,
            label=f"paper {paper:.0f} m/s, {100 * d:+g} % over the band")
    return ends


def panel(ax, case, p):
    values = [c for curve in p["curves"].values() for _, c in curve if c is not None]
    median = float(np.median(values))
    inside = lambda c: c is not None and abs(c / median - 1) <= SPAN
    hidden = []
    for k, (name, label) in enumerate(p["estimators"].items()):
        points = sorted(p["curves"][name])
        f = [x / 1e3 for x, c in points if inside(c)]
        ax.plot(f, [c for _, c in points if inside(c)], STYLES[k % len(STYLES)], ms=4,
                mfc="none", label=label)
        hidden += [f"{label} {c:.0f} m/s at {x / 1e3:g} kHz" for x, c in points
                   if c is not None and not inside(c)]
    shown = [c for c in values if inside(c)] + reference_lines(ax, p)
    if p["c_p_analytic_m_s"]:
        shown.append(p["c_p_analytic_m_s"])
    pad = 0.05 * (max(shown) - min(shown))
    ax.set_ylim(min(shown) - pad, max(shown) + pad)
    ax.set_xscale("log")
    frequencies = sorted({x / 1e3 for curve in p["curves"].values() for x, _ in curve})
    ax.set_xticks(frequencies, [f"{x:g}" for x in frequencies])
    ax.minorticks_off()
    # what is off the axis goes under the title, where no legend or curve can hide it
    ax.set_title(case + ("\noff the axis: " + "; ".join(hidden) if hidden else ""), fontsize=9)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=6, loc="best")


def plot(packings, out_path):
    n = len(packings)
    cols = 2 if n > 1 else 1
    rows = (n + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(6.0 * cols, 4.2 * rows), squeeze=False,
                             constrained_layout=True)
    for ax, (case, p) in zip(axes.flat, packings.items()):
        panel(ax, case, p)
    for ax in list(axes.flat)[n:]:
        ax.set_visible(False)
    for ax in axes[-1]:
        ax.set_xlabel("Ricker central frequency (kHz)")
    for ax in axes[:, 0]:
        ax.set_ylabel("$c_p$ between the speed sections (m/s)")
    save_png(fig, out_path, dpi=150, metadata={"Software": None})


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--tables", required=True, help="results/<name>/tables")
    parser.add_argument("--out", required=True, help="PNG to write")
    args = parser.parse_args()
    plot(load(args.tables), args.out)


if __name__ == "__main__":
    main()
