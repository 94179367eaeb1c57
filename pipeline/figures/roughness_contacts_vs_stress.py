#!/usr/bin/python3
"""Roughness study: the active joint contacts and their mean spacing against normal stress.

One line per joint through every point of its compression schedule (joint-law contacts in
compression); colour is the Hurst exponent, the line style the upper offset, black the flat
cut. A count n is a mean spacing s = width / n, the length the contact-spacing hypothesis
compares with the wavelength (docs/roughness_study.md).
"""
from roughness_data import groups, hursts, offsets, refuse, summaries_args
from joint_compress_data import run, save

import matplotlib.pyplot as plt  # noqa: E402

STYLES = ["-", "--", ":", "-."]


def main():
    summaries, a = summaries_args(__doc__)
    grouped, flat = groups(summaries)
    if not grouped and flat is None:
        refuse("no joint among the summaries: nothing to draw")
    hs, os_ = hursts(grouped), offsets(grouped)
    fig, ax = plt.subplots(figsize=(7, 4.6))
    for (h, o), joints in grouped.items():
        for k, s in enumerate(joints):
            c = s["curve"]
            ax.plot([p["stress_Pa"] / 1e6 for p in c], [p["joint_contacts"] for p in c],
                    STYLES[os_.index(o) % len(STYLES)], color=f"C{hs.index(h)}", lw=1, alpha=0.8,
                    label=f"H {h:g}, offset {o * 1e3:g} mm" if k == 0 else None)
    if flat is not None:
        c = flat["curve"]
        ax.plot([p["stress_Pa"] / 1e6 for p in c], [p["joint_contacts"] for p in c], "k-",
                lw=1.6, label="flat cut")
    width = summaries[0]["width_m"]
    ax.set_xscale("log")
    ax.set_xlabel("normal stress (MPa)")
    ax.set_ylabel("active joint contacts")
    ax.set_title(f"Active contacts against stress (spacing = {width * 1e3:g} mm / contacts)")
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3, which="both")
    fig.tight_layout()
    save(fig, a.out)


if __name__ == "__main__":
    run(main)
