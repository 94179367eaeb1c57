#!/usr/bin/python3
"""Figure 2b: the DDT's P and S transmission and reflection against frequency, as the paper's
Fig. 2 draws them, for the BPM joint's measured stiffnesses.

|T| = [1 + (wZ/2K)^2]^(-1/2), |R| = (wZ/2K)|T| (docs/ddt.md): P with K_n (K_T of the P runs) and
Z_p = rho c_p, S with K_s (K_T of the S runs) and Z_s = rho c_s (c_s measured on the intact run),
at the lowest and the highest wave stress of the shear summary; the S runs' measured |T| and |R|
over their band as points (docs/joint_shear.md).
"""
import math

from joint_compress_data import run, save, wave_args  # Agg first

import matplotlib.pyplot as plt  # noqa: E402


def ddt(f, K, Z):
    h = 2 * math.pi * f * Z / (2 * K)
    t = 1 / math.sqrt(1 + h * h)
    return t, h * t


def main():
    summary, a = wave_args(__doc__)
    rows = sorted(summary["rows"], key=lambda r: r["stress_Pa"])
    chosen = [rows[0], rows[-1]] if len(rows) > 1 else rows
    fs = [1e3 * 10 ** (k / 100) for k in range(0, 201)]  # 1 kHz - 100 kHz
    fig, axes = plt.subplots(1, len(chosen), figsize=(5.2 * len(chosen), 4.2), squeeze=False)
    for ax, r in zip(axes[0], chosen):
        for wave, K, Z, ls in (("P", r["K_n_T_Pa_per_m"], r["Z_p_Pa_s_per_m"], "-"),
                               ("S", r["K_s_T_Pa_per_m"], r["Z_s_Pa_s_per_m"], "--")):
            if not K or K <= 0:
                continue
            tr = [ddt(f, K, Z) for f in fs]
            label = f"{wave}: K = {K / 1e9:.0f} GPa/m"
            ax.plot([f / 1e3 for f in fs], [t for t, _ in tr], ls, color="C0", label=f"|T| {label}")
            ax.plot([f / 1e3 for f in fs], [q for _, q in tr], ls, color="C3", label=f"|R| {label}")
        step = max(1, len(r["band_frequency_Hz"]) // 20)
        f_band = [f / 1e3 for f in r["band_frequency_Hz"][::step]]
        ax.plot(f_band, r["T_ratio"][::step], "o", color="C0", mfc="none", ms=4, label="S measured |T|")
        ax.plot(f_band, r["R_ratio"][::step], "s", color="C3", mfc="none", ms=4, label="S measured |R|")
        ax.set_xscale("log")
        ax.set_ylim(0, 1.05)
        ax.set_xlabel("frequency (kHz)")
        ax.set_ylabel("amplitude ratio")
        ax.set_title(f"{r['stress_Pa'] / 1e6:g} MPa", fontsize=9)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=6.5, loc="center left")
    fig.tight_layout()
    save(fig, a.out, dpi=130)


if __name__ == "__main__":
    run(main)
