#!/usr/bin/python3
"""Figure 21: dynamic stiffness K_R and K_T (DDT, standard form) and the static tangent stiffness
against stress.

From the joint summary: K_T, K_R of fit-ddt, and the tangent stiffness of compress mode joint at
the nearest point of its schedule.
"""
import argparse
import json

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--joint-dir", required=True)
    ap.add_argument("--summary", required=True)
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    rows = json.load(open(a.summary))["rows"]
    s = [r["stress_Pa"] / 1e6 for r in rows]
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(s, [r["K_T_Pa_per_m"] / 1e9 for r in rows], "o-", label="K_T (transmitted)")
    ax.plot(s, [r["K_R_Pa_per_m"] / 1e9 for r in rows], "s-", label="K_R (reflected)")
    ax.plot(s, [r["static_tangent_Pa_per_m"] / 1e9 for r in rows], "^--", label="static tangent")
    ax.set_xlabel("normal stress (MPa)")
    ax.set_ylabel("stiffness (GPa/m)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(a.out, dpi=130)


if __name__ == "__main__":
    main()
