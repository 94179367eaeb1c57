#!/usr/bin/python3
"""Roughness study: the Bandis fit's K_ni and V_m against JRC, one point per joint.

JRC is the profile's, by Tse & Cruden (1979) from its Z2 at one ball diameter
(docs/roughness_study.md#what-each-joint-gives). Each Hurst exponent has one colour, each upper offset one
marker; the seeds of a (H, offset) pair are its spread, drawn as the bar from their least to
their greatest value through their mean. The flat cut is the dashed line.
"""
from roughness_data import OFFSET_MARKERS, groups, hursts, offsets, refuse, summaries_args
from joint_compress_data import run, save

import matplotlib.pyplot as plt  # noqa: E402

PANELS = (("K_ni_Pa_per_m", 1e-9, "K_ni (GPa/m)"), ("V_m_m", 1e3, "V_m (mm)"))


def draw(ax, grouped, flat, key, scale, label):
    hs, os_ = hursts(grouped), offsets(grouped)
    for (h, o), joints in grouped.items():
        xs = [j["roughness"]["jrc_input"] for j in joints]
        ys = [j["bandis"][key] * scale for j in joints]
        colour, marker = f"C{hs.index(h)}", OFFSET_MARKERS[os_.index(o) % len(OFFSET_MARKERS)]
        ax.plot(xs, ys, marker, color=colour, alpha=0.45, ms=5)
        mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
        ax.errorbar([mx], [my], yerr=[[my - min(ys)], [max(ys) - my]],
                    xerr=[[mx - min(xs)], [max(xs) - mx]], fmt=marker, color=colour, ms=8,
                    mfc="white", capsize=3, label=f"H {h:g}, offset {o * 1e3:g} mm")
    if flat is not None and key in flat["bandis"]:
        ax.axhline(flat["bandis"][key] * scale, color="k", ls="--", lw=0.9, label="flat cut")
    ax.set_xlabel("JRC of the profile (Tse & Cruden, Z2 at one ball diameter)")
    ax.set_ylabel(label)
    ax.grid(alpha=0.3)


def main():
    summaries, a = summaries_args(__doc__)
    grouped, flat = groups(summaries)
    if not grouped:
        refuse("no rough joint among the summaries: nothing to draw against JRC")
    fig, axes = plt.subplots(1, 2, figsize=(10, 4.2))
    for ax, (key, scale, label) in zip(axes, PANELS):
        draw(ax, grouped, flat, key, scale, label)
    axes[0].legend(fontsize=7)
    fig.suptitle("Roughness study: Bandis K_ni and V_m against JRC (bars: spread over seeds)")
    fig.tight_layout()
    save(fig, a.out)


if __name__ == "__main__":
    run(main)
