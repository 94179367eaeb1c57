#!/usr/bin/python3
"""Figure (paper Fig. 4a/b): uniaxial test of the BPM.

(a) vertical stress against vertical strain; (b) tangent and secant Young's
modulus against stress, with the paper's 43.5 GPa. Reads the result.json
files of compress (mode uniaxial): the curve is not in the results database,
only its summary metrics are.
"""
import argparse
import json
import os

import matplotlib

matplotlib.use("Agg")  # no display on CI machines
import matplotlib.pyplot as plt  # noqa: E402

from figure_output import save_png  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--out", required=True)
    ap.add_argument("results", nargs="+", help="uniaxial result.json files")
    args = ap.parse_args()
    fig, (a, b) = plt.subplots(1, 2, figsize=(10, 4))
    for path in args.results:
        with open(path) as f:
            r = json.load(f)
        case = os.path.basename(os.path.dirname(path))
        c = r["curve"]
        s = [0.0] + [row["stress_Pa"] / 1e6 for row in c]
        e = [0.0] + [row["strain_y"] * 1e3 for row in c]
        a.plot(e, s, "o-", label=case)
        b.plot([row["stress_Pa"] / 1e6 for row in c if "tangent_E_Pa" in row],
               [row["tangent_E_Pa"] / 1e9 for row in c if "tangent_E_Pa" in row], "o-",
               label=f"{case} tangent")
        b.plot([row["stress_Pa"] / 1e6 for row in c if "secant_E_Pa" in row],
               [row["secant_E_Pa"] / 1e9 for row in c if "secant_E_Pa" in row], "s--",
               label=f"{case} secant, nu = {r['nu_mean']:.3f}")
    b.axhline(43.5, color="k", ls=":", label="paper 43.5 GPa")
    a.set_xlabel("vertical strain (1e-3)")
    a.set_ylabel("vertical stress (MPa)")
    a.set_title("(a) stress-strain")
    b.set_xlabel("vertical stress (MPa)")
    b.set_ylabel("Young's modulus (GPa)")
    b.set_title("(b) E against stress")
    b.set_ylim(0, 60)
    for ax in (a, b):
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    save_png(fig, args.out, dpi=150)


if __name__ == "__main__":
    main()
