#!/usr/bin/python3
"""Roughness study: K_T / K_inc against wavelength over contact spacing, every joint and stress.

The test of the contact-spacing hypothesis (Pyrak-Nolte & Nolte 1992; docs/roughness_study.md):
the displacement-discontinuity model sees the joint as one spring of stiffness K only when the
wavelength spans many contacts, so K_T / K_inc should tend to 1 as lambda / s grows and fall
below it where the wavelength is a few contact spacings. Each point is one joint at one wave
stress and frequency (the active contacts' mean spacing s = width / contacts at that state):
the main frequency at every wave stress, and the frequency series at its stresses, where the
spacing is fixed and only the wavelength changes. Colour is the frequency, marker the upper
offset, open markers the flat cut. The line is the median over each
decade's third of lambda / s, with the band between its quartiles: the spread over seeds and
joints.
"""
import math

from roughness_data import OFFSET_MARKERS, groups, offsets, refuse, summaries_args
from joint_compress_data import plain_ticks, run, save

import matplotlib.pyplot as plt  # noqa: E402


def points(summaries):
    """(lambda / s, K_T / K_inc, frequency, joint) of every wave run: the six stresses at the
    main frequency and the frequency series."""
    out = []
    for s in summaries:
        for r in s["stresses"] + s.get("series", []):
            x, y = r["wavelength_over_spacing"], r["K_T_over_K_inc"]
            if x and y and x > 0 and y > 0:
                out.append((x, y, r["frequency_Hz"], s["joint"]))
    return out


def binned(pts, per_decade=3):
    bins = {}
    for x, y, *_ in pts:
        bins.setdefault(math.floor(math.log10(x) * per_decade), []).append(y)
    rows = []
    for b, ys in sorted(bins.items()):
        ys = sorted(ys)
        q = lambda f: ys[min(len(ys) - 1, int(f * len(ys)))]
        rows.append((10 ** ((b + 0.5) / per_decade), q(0.25), q(0.5), q(0.75)))
    return rows


def main():
    summaries, a = summaries_args(__doc__)
    pts = points(summaries)
    if not pts:
        refuse("no joint and stress with both K_T / K_inc and a contact spacing: nothing to draw")
    grouped, _ = groups(summaries)
    os_ = offsets(grouped) or [0.0]
    freqs = sorted({p[2] for p in pts})
    fig, ax = plt.subplots(figsize=(7, 4.6))
    for x, y, f, j in pts:
        marker = OFFSET_MARKERS[os_.index(j["upper_offset_m"]) % len(OFFSET_MARKERS)] \
            if j["upper_offset_m"] in os_ else "o"
        colour = f"C{freqs.index(f)}"
        ax.plot([x], [y], marker, color=colour, ms=5, alpha=0.7,
                mfc="none" if j["kind"] == "flat" else colour)
    rows = binned(pts)
    ax.plot([r[0] for r in rows], [r[2] for r in rows], "k-", lw=1.2, label="median")
    ax.fill_between([r[0] for r in rows], [r[1] for r in rows], [r[3] for r in rows],
                    color="k", alpha=0.12, label="quartiles")
    for k, f in enumerate(freqs):
        ax.plot([], [], "o", color=f"C{k}", label=f"{f / 1e3:g} kHz")
    for k, o in enumerate(os_):
        ax.plot([], [], OFFSET_MARKERS[k % len(OFFSET_MARKERS)], color="grey",
                label=f"offset {o * 1e3:g} mm")
    ax.axhline(1.0, color="k", lw=0.7, ls=":")
    ax.set_xscale("log")
    plain_ticks(ax.xaxis, [v for v in (2, 3, 5, 10, 20, 30, 50, 100, 200, 300, 500)
                           if min(p[0] for p in pts) / 1.5 <= v <= max(p[0] for p in pts) * 1.5])
    ax.set_xlabel("wavelength / mean spacing of active joint contacts")
    ax.set_ylabel("K_T / K_inc")
    ax.set_title("Dynamic over static stiffness against contact spacing (all joints)")
    ax.legend(fontsize=7, ncol=2)
    ax.grid(alpha=0.3, which="both")
    fig.tight_layout()
    save(fig, a.out)


if __name__ == "__main__":
    run(main)
