#!/usr/bin/python3
"""Figure 2: DDT transmission and reflection coefficients at normal incidence.

|T| = [1 + (wZ/2K)^2]^(-1/2) and |R| = (wZ/2K)|T| (docs/ddt.md, standard form)
against the nondimensional frequency wZ/K. The printed Eq. 1 of the paper,
|T| = [4 (wZ/K)^2 + 1]^(-1/2), is drawn thin and dashed for the same K: it is the
standard curve shifted left by a factor of 4 (it reads a K four times larger).

Optionally overlays measured ratios from fit-ddt results (--fit ddt.json ...):
each file's |T|/|I| and |R|/|I| over its band, at wZ/K_T of that file, so the
linear-interface verification lands on the curves. Writes the figure and,
with --numbers, a JSON of the plotted curve values for the results database.
"""
import argparse
import json
import math

import matplotlib

matplotlib.use("Agg")  # no display on CI machines
import matplotlib.pyplot as plt  # noqa: E402

from figure_output import save_png, write_text_atomic  # noqa: E402


def standard(x):
    """(|T|, |R|) at x = wZ/K."""
    h = x / 2.0
    t = 1.0 / math.sqrt(1.0 + h * h)
    return t, h * t


def literal_eq1(x):
    """(|T|, |R|) of the printed Eq. 1 at x = wZ/K."""
    t = 1.0 / math.sqrt(4.0 * x * x + 1.0)
    return t, 2.0 * x * t


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", required=True, help="figure to write (PNG)")
    parser.add_argument("--fit", nargs="*", default=[], help="fit-ddt result files to overlay")
    parser.add_argument("--numbers", help="JSON of the curve values to write")
    args = parser.parse_args()

    xs = [10 ** (-2 + 4 * k / 400) for k in range(401)]
    std = [standard(x) for x in xs]
    lit = [literal_eq1(x) for x in xs]
    fig, ax = plt.subplots(figsize=(6.8, 4.4), constrained_layout=True)
    ax.plot(xs, [t for t, _ in std], "C0-", label="|T| (standard DDT)")
    ax.plot(xs, [r for _, r in std], "C3-", label="|R| (standard DDT)")
    ax.plot(xs, [t for t, _ in lit], "C0--", lw=0.8, label="|T| (printed Eq. 1, same K)")
    ax.plot(xs, [r for _, r in lit], "C3--", lw=0.8, label="|R| (printed Eq. 1, same K)")
    ax.plot(xs, [math.hypot(t, r) for t, r in std], color="0.5", lw=0.8, ls=":",
            label="$\\sqrt{|R|^2+|T|^2}$")
    markers = "osd^v"
    for i, path in enumerate(args.fit):
        with open(path) as handle:
            fit = json.load(handle)
        K, Z = fit["K_T_Pa_per_m"], fit["Z_Pa_s_per_m"]
        x = [2 * math.pi * f * Z / K for f in fit["band_frequency_Hz"]]
        step = max(1, len(x) // 25)
        label = f"measured, K = {K / 1e9:.0f} GPa/m"
        ax.plot(x[::step], fit["T_ratio"][::step], markers[i % 5], color="C0", mfc="none", ms=4,
                label=label + " (T)")
        ax.plot(x[::step], fit["R_ratio"][::step], markers[i % 5], color="C3", mfc="none", ms=4,
                label=label + " (R)")
    ax.set_xscale("log")
    ax.set_xlabel("nondimensional frequency $\\omega Z / K$")
    ax.set_ylabel("amplitude ratio")
    ax.set_ylim(0, 1.05)
    ax.set_title("Displacement discontinuity theory, normal incidence")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7, loc="center left")
    save_png(fig, args.out, dpi=150)
    if args.numbers:
        # json.dumps with json.dump's defaults: the same bytes as before, now written atomically
        numbers = {"omega_Z_over_K": xs, "T": [t for t, _ in std], "R": [r for _, r in std],
                   "T_literal_eq1": [t for t, _ in lit], "R_literal_eq1": [r for _, r in lit],
                   "metrics": [{"name": "crossover_omega_Z_over_K", "value": 2.0, "unit": "1"}]}
        write_text_atomic(args.numbers, json.dumps(numbers))


if __name__ == "__main__":
    main()
