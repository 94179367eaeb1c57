#!/usr/bin/python3
"""Fig. 11: the injected Ricker wavelet, its velocity, displacement and |FFT|.

Computed from the formula (docs/paper.md):
v(t) = A (1 - 2 pi^2 f^2 (t - t0)^2) exp(-pi^2 f^2 (t - t0)^2), t0 = shift_periods / f,
with A and shift_periods read from the study's inject params.json (results/<name>/inject/),
so the figure shows exactly what the runs injected. The displacement is the integral of v;
the spectrum is |FFT| of v, normalised to its peak, with the analytic spectrum
|V(w)| ~ w^2 exp(-w^2 / (4 pi^2 f^2)) for comparison.
"""
import argparse
import glob
import json
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from figure_output import save_png  # noqa: E402


def injected_wavelet(results_dir):
    paths = sorted(glob.glob(os.path.join(results_dir, "inject", "*", "*", "params.json")))
    if not paths:
        raise SystemExit(f"error: {results_dir}/inject holds no params.json")
    with open(paths[0]) as handle:
        p = json.load(handle)
    return p["amplitude_m_s"], p["shift_periods"], p["dt_s"]


def ricker(t, f, amplitude, t0):
    a = (np.pi * f * (t - t0)) ** 2
    return amplitude * (1.0 - 2.0 * a) * np.exp(-a)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--results", required=True, help="results/<name>")
    parser.add_argument("--frequency", type=float, required=True, help="central frequency (Hz)")
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    amplitude, shift, dt = injected_wavelet(args.results)
    f = args.frequency
    t0 = shift / f
    t = np.arange(0.0, 2.0 * t0, dt)
    v = ricker(t, f, amplitude, t0)
    u = np.concatenate([[0.0], np.cumsum(0.5 * (v[1:] + v[:-1]) * dt)])
    # zero-padded spectrum for a smooth |FFT|
    n = 1 << int(np.ceil(np.log2(len(v) * 16)))
    spectrum = np.abs(np.fft.rfft(v, n)) * dt
    freqs = np.fft.rfftfreq(n, dt)
    w = 2 * np.pi * freqs
    analytic = w ** 2 * np.exp(-w ** 2 / (4 * np.pi ** 2 * f ** 2))

    fig, axes = plt.subplots(1, 3, figsize=(12, 3.6), constrained_layout=True)
    axes[0].plot(1e6 * t, 1e3 * v, color="C0")
    axes[0].set_xlabel("time (µs)")
    axes[0].set_ylabel("velocity (mm/s)")
    axes[0].set_title(f"Ricker velocity, f = {f / 1000:g} kHz, t0 = {shift:g}/f")
    axes[1].plot(1e6 * t, 1e6 * u, color="C1")
    axes[1].set_xlabel("time (µs)")
    axes[1].set_ylabel("displacement (µm)")
    axes[1].set_title("displacement (integral of velocity)")
    keep = freqs <= 4 * f
    axes[2].plot(freqs[keep] / 1000, spectrum[keep] / spectrum.max(), color="C2", label="|FFT| of v")
    axes[2].plot(freqs[keep] / 1000, analytic[keep] / analytic[keep].max(), "k:", label="analytic")
    axes[2].axvline(f / 1000, color="0.5", lw=0.8)
    axes[2].set_xlabel("frequency (kHz)")
    axes[2].set_ylabel("|FFT| / max")
    axes[2].set_title("spectrum: peak at f, ≈0 beyond 3f")
    axes[2].legend(fontsize=8)
    for ax in axes:
        ax.grid(True, alpha=0.3)
    save_png(fig, args.out, dpi=150)


if __name__ == "__main__":
    main()
