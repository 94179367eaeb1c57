#!/usr/bin/python3
"""Figure 20: transmission T, reflection R and the energy balance sqrt(R^2+T^2) against stress.

Band-energy coefficients of fit-ddt, from the joint summary (<joint-dir>/summary/summary.json).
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
    ax.plot(s, [r["T_band"] for r in rows], "o-", label="T")
    ax.plot(s, [r["R_band"] for r in rows], "s-", label="R")
    ax.plot(s, [r["energy_norm_band"] for r in rows], "^-", label="sqrt(R^2+T^2)")
    ax.axhspan(0.97, 1.03, color="0.9", label="1 +- 3 %")
    ax.set_xlabel("normal stress (MPa)")
    ax.set_ylabel("coefficient")
    ax.set_ylim(0, 1.15)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(a.out, dpi=130)


if __name__ == "__main__":
    main()
