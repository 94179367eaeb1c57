#!/usr/bin/python3
"""Figure 22: the joint's shear stiffness K_s beside its normal stiffness K_n, and K_s/K_n.

From the shear summary (<joint-dir>/shear/summary/summary.json), per wave stress: K_s of fit-ddt
on the S runs from T and from R (corrected for the rock's path loss), the static K_s,inc of the
+-shear probe; and K_n: the P runs' K_T, K_R and the static K_inc (docs/joint_shear.md).
(b) K_s/K_n by each measure: dynamic over dynamic (T over T, R over R), static over static.
"""
from joint_compress_data import pairs, plain_ticks, positive, run, save, wave_args  # Agg first

import matplotlib.pyplot as plt  # noqa: E402

GPA = 1e-9  # Pa/m -> GPa/m

STIFFNESS = [
    ("K_s_T_Pa_per_m", dict(marker="o", lw=2.0, color="tab:purple"), "K_s from T (S waves)"),
    ("K_s_R_Pa_per_m", dict(marker="s", lw=2.0, color="tab:pink"), "K_s from R (S waves)"),
    ("K_s_inc_Pa_per_m", dict(marker="D", ls="--", color="tab:red"), "static K_s,inc (+-shear probe)"),
    ("K_n_T_Pa_per_m", dict(marker="o", lw=0.9, ms=3, mfc="none", color="tab:blue"),
     "K_n from T (P waves)"),
    ("K_n_R_Pa_per_m", dict(marker="s", lw=0.9, ms=3, mfc="none", color="tab:orange"),
     "K_n from R (P waves)"),
    ("K_n_inc_Pa_per_m", dict(marker="D", lw=0.9, ms=3, mfc="none", ls="--", color="tab:green"),
     "static K_inc (+-normal probe)"),
]
RATIOS = [
    ("K_s_over_K_n_T", dict(marker="o", color="tab:purple"), "from T"),
    ("K_s_over_K_n_R", dict(marker="s", color="tab:pink"), "from R"),
    ("K_s_over_K_n_inc", dict(marker="D", ls="--", color="tab:red"), "static probes"),
]


def column(rows, key, scale=1.0):
    xs, ys = pairs([r["stress_Pa"] / 1e6 for r in rows], [positive(r[key]) for r in rows])
    return xs, [v * scale for v in ys]


def main():
    summary, a = wave_args(__doc__)
    rows = summary["rows"]
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(10, 4.4))
    for key, style, label in STIFFNESS:
        ax.plot(*column(rows, key, GPA), label=label, **style)
    ax.set_yscale("log")
    ax.set_ylabel("joint stiffness (GPa/m)")
    ax.set_title("(a) shear and normal stiffness", fontsize=9)
    ax.legend(fontsize=6.5, loc="upper left")
    for key, style, label in RATIOS:
        bx.plot(*column(rows, key), label=label, **style)
    bx.set_ylabel("K_s / K_n")
    bx.set_ylim(bottom=0)
    bx.set_title("(b) K_s / K_n", fontsize=9)
    bx.legend(fontsize=7)
    for axis in (ax, bx):
        axis.set_xscale("log")
        plain_ticks(axis.xaxis)
        axis.set_xlabel("normal stress (MPa)")
        axis.grid(True, alpha=0.3)
    fig.tight_layout()
    save(fig, a.out, dpi=130)


if __name__ == "__main__":
    run(main)
