"""pipeline/speed_estimators.py on records built from formulas, and on bad input."""
import json
import struct
import subprocess
import sys

import numpy as np
import pytest

import speed_estimators as se
from conftest import REPO

SCRIPT = REPO / "pipeline" / "speed_estimators.py"
DT = 1e-7  # s, the study's recording interval (dt 5e-8 s, every second step)
PROBES = 5
PARAMS = {"speed_sections": [1, 2], "reference_section": 0, "onset_fractions": [0.1, 0.2]}


def ricker(t, f, t0):
    a = (np.pi * f * (t - t0)) ** 2
    return (1 - 2 * a) * np.exp(-a)


def write_traces(path, heights, records, frequency, t0=0.5 * DT):
    """A BPMTRACE file: one entry of `records` per section, PROBES identical records each
    (scaled differently: a probe's amplitude moves no arrival time)."""
    names, channels, sections = [], [], []
    for s, (h, v) in enumerate(zip(heights, records)):
        for p in range(PROBES):
            names += [f"s{s}p{p}_vy", f"s{s}p{p}_vx"]
            channels += [(0.8 + 0.1 * p) * v, 0 * v]
        sections.append({"height_m": h, "probe_height_m": h, "ball_ids": list(range(PROBES))})
    meta = {"names": names, "t0_s": t0, "dt_s": DT,
            "meta": {"sections": sections, "frequency_Hz": frequency}}
    text = json.dumps(meta).encode()
    payload = struct.pack("<Q", len(text)) + text + b"".join(
        np.asarray(c, dtype="<f8").tobytes() for c in channels)
    header = struct.pack("<8sIIQQQQ", b"BPMTRACE", 1, 48, len(names), len(channels[0]),
                         len(payload), 0)
    path.write_bytes(header + payload)


def write_params(path, params=PARAMS):
    path.write_text(json.dumps(params))
    return path


def onset_bound(fraction, h):
    """Bound (samples) on one interpolated crossing of `fraction` of a Ricker's peak.

    Linear interpolation between samples misplaces the crossing by at most
    dt^2 max|v''| / (8 |v'|); in the Ricker's own variable a = pi f t one sample is h = pi f dt,
    so in samples the bound is h max|v_aa| / (8 min|v_a|) over the sample interval around
    the crossing. The level itself, a fraction of the parabola-refined peak, is off by at most
    2.5 h^4 / 4 (the quartic term of the Ricker, next paragraph), which moves the crossing by
    that over |v_a|, in units of h.
    """
    lo, hi = -1 / np.sqrt(2), 0.0  # the main lobe's rising flank: v from 0 to 1
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if (1 - 2 * mid ** 2) * np.exp(-mid ** 2) < fraction else (lo, mid)
    a = np.linspace(lo - h, lo + h, 101)
    v_a = np.abs((4 * a ** 3 - 6 * a) * np.exp(-a ** 2))
    v_aa = np.abs((-8 * a ** 4 + 24 * a ** 2 - 6) * np.exp(-a ** 2))
    return h * v_aa.max() / (8 * v_a.min()) + fraction * 2.5 * h ** 4 / 4 / (h * v_a.min())


@pytest.mark.parametrize("f", [20e3, 200e3])
@pytest.mark.parametrize("fraction_of_sample", [0.0, 0.37, 0.81])
def test_every_estimator_recovers_a_pure_delay(tmp_path, f, fraction_of_sample):
    # A Ricker delayed by non-integer numbers of samples: 517.3 + x samples between the
    # speed sections, 0.24 m apart.
    t_ref = 3.0 / f
    t_a = t_ref + (211.6 + fraction_of_sample) * DT
    t_b = t_a + (517.3 + fraction_of_sample) * DT
    n = int((t_b + 3.0 / f) / DT)  # the pulse is whole: e^(-a^2) < 1e-30 at the ends
    t = 0.5 * DT + np.arange(n) * DT
    write_traces(tmp_path / "t.bin", [0.006, 0.18, 0.42],
                 [ricker(t, f, t0) for t0 in (t_ref, t_a, t_b)], f)
    out = se.estimate(write_params(tmp_path / "p.json"), tmp_path / "t.bin")
    tau = t_b - t_a
    h = np.pi * f * DT  # the Ricker's phase a = pi f t advances by h per sample
    # Peak (and correlation) by a parabola through three samples: with v = 1 - 3 a^2 + 2.5 a^4,
    # the vertex is off by p (1 - 4 p^2) (2.5 / 3) h^2 samples for a sample offset p, at
    # most 0.16 h^2; 0.2 h^2 covers the O(h^4) terms. The autocorrelation that the
    # cross-correlation peaks on has the smaller ratio 7/12 in place of 5/6. Two arrivals each.
    peak_tol = 2 * 0.2 * h ** 2 * DT
    tolerance = {"peak": peak_tol, "peak_per_ball": peak_tol, "xcorr": peak_tol,
                 "onset_10pct": 2 * onset_bound(0.1, h) * DT,
                 "onset_20pct": 2 * onset_bound(0.2, h) * DT,
                 # the cross-spectrum's residual phase, after the correlation delay is taken
                 # off, changes by (its error) x 2 pi df between bins: the interpolation to f
                 # errs by at most that, df / f times the correlation's error in time
                 "phase": peak_tol * (1.0 / (FFT_BINS(n) * DT)) / f}
    assert set(out["estimators"]) == set(tolerance)
    for name, tol in tolerance.items():
        got = out["estimators"][name]["travel_time_s"]
        assert abs(got - tau) <= tol, (name, (got - tau) / DT, tol / DT)
        assert out["estimators"][name]["c_p_m_s"] == pytest.approx(0.24 / got, rel=1e-12)


def FFT_BINS(n):
    """The estimator's padded FFT length for records of n samples."""
    m = 1
    while m < se.FFT_PADDING * n:
        m <<= 1
    return m


# A 1-D chain of disks 1.33 mm apart at the rectangular packing's long-wave speed:
# omega = omega_max sin(q a / 2), so k(omega) = (2 / a) arcsin(omega / omega_max).
C0, SPACING = 4791.8, 1.33e-3
OMEGA_MAX = 2 * C0 / SPACING


def chain_k(omega):
    return (2 / SPACING) * np.arcsin(np.clip(omega / OMEGA_MAX, 0.0, 1.0))


def test_dispersive_chain_phase_velocity_and_peak_group_velocity(tmp_path):
    # One period of a 2^14-sample record: the dispersed records are exact on this FFT grid,
    # and f sits on one of its bins (164 bins, 100.1 kHz; u = omega / omega_max = 0.087).
    m = 2 ** 14
    f = 164 / (m * DT)
    t = np.arange(m) * DT
    source = np.fft.rfft(ricker(t, f, 2.5 / f))
    omega = 2 * np.pi * np.fft.rfftfreq(m, DT)
    heights = [0.0, 0.05, 0.15]
    records = [np.fft.irfft(source * np.exp(-1j * chain_k(omega) * x), m) for x in heights]
    write_traces(tmp_path / "t.bin", heights, records, f, t0=0.0)
    out = se.estimate(write_params(tmp_path / "p.json"), tmp_path / "t.bin")["estimators"]
    w0, length = 2 * np.pi * f, heights[2] - heights[1]
    c_phase = w0 / chain_k(w0)
    c_group = C0 * np.sqrt(1 - (w0 / OMEGA_MAX) ** 2)  # d omega / dk
    # Phase: the estimator's 8x finer grid holds f and every bin of the record's own grid,
    # where its spectrum is exactly source x exp(-i k L): only the FFTs' rounding remains
    # (relative 1e-15 per operation); 1e-9 is far above it and far below any wrong k or f.
    assert out["phase"]["c_p_m_s"] == pytest.approx(c_phase, rel=1e-9)
    # Peak: to first order in the dispersive phase phi(omega) = (k - omega / C0) L, the
    # peak of a pulse of spectrum A(omega), even in time, moves by
    #   dt = integral(A omega phi) / integral(A omega^2)
    # (docs/speed_estimators.md#peak-of-the-mean-trace)
    # which for k = omega / C0 + beta omega^3 and a Ricker is 2.5 beta omega0^2 L: the group
    # delay at sqrt(5/6) f. The terms left out are smaller by about phi at the far section
    # (0.025 here); allow that fraction of the shift, plus the parabola's sampling error.
    spectrum = np.abs(source)
    shift = lambda x: (np.sum(spectrum * omega * (chain_k(omega) - omega / C0)) * x
                       / np.sum(spectrum * omega ** 2))
    expected = length / C0 + shift(heights[2]) - shift(heights[1])
    phi_far = (chain_k(w0) - w0 / C0) * heights[2]
    tol = phi_far * (expected - length / C0) + 2 * 0.2 * (np.pi * f * DT) ** 2 * DT
    assert abs(out["peak"]["travel_time_s"] - expected) <= tol
    # so peak picking returns (nearly) a group velocity, not the phase velocity: at first
    # order its distance to c_group is a third of its distance to c_phase
    c_peak = out["peak"]["c_p_m_s"]
    assert c_group < c_peak < c_phase
    assert abs(c_peak - c_group) < 0.5 * abs(c_peak - c_phase)
    assert abs(c_peak - c_phase) > 1e3 * c_phase * 1e-9  # the two tests above are distinct


def run_script(tmp_path, params, traces, *extra):
    out = tmp_path / "out" / "estimates.json"
    out.parent.mkdir(exist_ok=True)
    result = subprocess.run([sys.executable, str(SCRIPT), "--params", str(params),
                             "--traces", str(traces), "--out", str(out), *map(str, extra)],
                            capture_output=True, text=True)
    return result, out


def good_record(tmp_path, n=3000, f=40e3):
    t = 0.5 * DT + np.arange(n) * DT
    write_traces(tmp_path / "t.bin", [0.006, 0.18, 0.42],
                 [ricker(t, f, 1.5 / f + d) for d in (0.0, 3.6e-5, 8.6e-5)], f)
    return tmp_path / "t.bin"


def test_script_writes_the_same_bytes_twice_and_compares_with_extract_waves(tmp_path):
    traces = good_record(tmp_path)
    waves = tmp_path / "waves.json"
    waves.write_text(json.dumps({"speed_peak_m_s": 4800.0, "speed_xcorr_m_s": 4800.0}))
    first, out = run_script(tmp_path, write_params(tmp_path / "p.json"), traces, "--waves", waves)
    assert first.returncode == 0, first.stderr
    text = out.read_bytes()
    again, _ = run_script(tmp_path, tmp_path / "p.json", traces, "--waves", waves)
    assert again.returncode == 0 and out.read_bytes() == text
    result = json.loads(text)
    names = {m["name"] for m in result["metrics"]}
    assert {"c_p_by_peak", "c_p_by_xcorr", "c_p_by_phase", "c_p_by_onset_10pct",
            "c_p_by_peak_minus_waves", "probe_distance_ratio"} <= names
    c_peak = result["estimators"]["peak"]["c_p_m_s"]
    assert result["extract_waves"]["peak"] == pytest.approx(c_peak - 4800.0)


def bad_inputs(tmp_path):
    """(what, params file, traces file, extra arguments, words the message must hold)"""
    traces = good_record(tmp_path)
    missing = write_params(tmp_path / "missing.json", {**PARAMS, "speed_sections": [1, 3]})
    no_key = write_params(tmp_path / "no_key.json", {"speed_sections": [1, 2]})
    params = write_params(tmp_path / "p.json")
    short = tmp_path / "short.bin"
    write_traces(short, [0.006, 0.18, 0.42], [np.zeros(2)] * 3, 40e3)
    (tmp_path / "cut").mkdir()
    cut = good_record(tmp_path / "cut", n=800)  # section 2's pulse would peak at sample 1235
    waves = tmp_path / "waves.json"
    waves.write_text(json.dumps({"speed_peak_m_s": 4800.0}))
    return [("missing section", missing, traces, [], [str(traces), "no section 3"]),
            ("missing key", no_key, traces, [], [str(no_key), "reference_section"]),
            ("two samples", params, short, [], [str(short), "too short"]),
            ("pulse cut off", params, cut, [], [str(cut), "whole pulse"]),
            ("no such file", params, tmp_path / "nope.bin", [], ["nope.bin", "cannot read"]),
            ("waves key", params, traces, ["--waves", waves], [str(waves), "speed_xcorr_m_s"])]


@pytest.mark.parametrize("case", range(6))
def test_bad_input_is_refused_in_one_line_and_writes_nothing(tmp_path, case):
    what, params, traces, extra, words = bad_inputs(tmp_path)[case]
    result, out = run_script(tmp_path, params, traces, *extra)
    assert result.returncode != 0, what
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("speed_estimators.py: error: "), result.stderr
    assert all(word in lines[0] for word in words), (what, lines[0])
    assert not list(out.parent.iterdir()), what  # neither the result nor a temporary file
