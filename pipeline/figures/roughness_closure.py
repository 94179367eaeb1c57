#!/usr/bin/python3
"""Roughness study: every joint's closure curve with its Bandis fit, one panel per upper offset.

Closure over the gauge across the joint, from the first stress of the schedule (solid, points
at the schedule's stresses), and the Bandis hyperbola fitted to it, delta(s) - delta(s0) with
delta = V_m s / (K_ni V_m + s) (dashed, same colour); colour is the Hurst exponent, black the
flat cut, drawn in every panel (docs/roughness_study.md, docs/joint_static.md).
"""
from roughness_data import groups, hursts, offsets, refuse, summaries_args
from joint_compress_data import run, save

import matplotlib.pyplot as plt  # noqa: E402


def bandis(b, s, s0):
    k, v = b["K_ni_Pa_per_m"], b["V_m_m"]
    d = lambda x: v * x / (k * v + x)
    return d(s) - d(s0)


def curve(ax, summary, colour, label, lw=1.0):
    c = summary["curve"]
    s = [p["stress_Pa"] for p in c]
    ax.plot([x / 1e6 for x in s], [p["closure_gauge_m"] * 1e3 for p in c], ".-", color=colour,
            lw=lw, ms=3, label=label)
    b = summary["bandis"]
    if b.get("K_ni_Pa_per_m") and b.get("V_m_m"):
        ax.plot([x / 1e6 for x in s], [bandis(b, x, s[0]) * 1e3 for x in s], "--", color=colour,
                lw=0.7)


def main():
    summaries, a = summaries_args(__doc__)
    grouped, flat = groups(summaries)
    if not grouped:
        refuse("no rough joint among the summaries: no closure curve to draw")
    hs, os_ = hursts(grouped), offsets(grouped)
    fig, axes = plt.subplots(1, len(os_), figsize=(5 * len(os_), 4.2), squeeze=False)
    for ax, o in zip(axes[0], os_):
        for h in hs:
            for k, s in enumerate(grouped.get((h, o), [])):
                curve(ax, s, f"C{hs.index(h)}", f"H {h:g}" if k == 0 else None)
        if flat is not None:
            curve(ax, flat, "k", "flat cut", lw=1.4)
        ax.set_title(f"upper offset {o * 1e3:g} mm (dashed: Bandis fits)")
        ax.set_xlabel("normal stress (MPa)")
        ax.set_ylabel("gauge closure (mm)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    fig.tight_layout()
    save(fig, a.out)


if __name__ == "__main__":
    run(main)
