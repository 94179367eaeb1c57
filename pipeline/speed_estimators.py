#!/usr/bin/python3
"""Six estimates of the P-wave speed between the two speed sections of one wave run.

  speed_estimators.py --params P --traces traces.bin [--waves waves.json] --out estimates.json

c_p = (h_b - h_a) / travel time between the speed sections a and b (params speed_sections),
h their nominal heights as extract-waves takes them. The travel time comes from
  peak           the peak of each section's mean v_y record, refined by a parabola
                 (extract-waves' speed_peak_m_s);
  peak_per_ball  the mean of the probes' own peak times, each refined the same way;
  onset_<q>pct   the first crossing of q times the peak of the section's mean record,
                 interpolated linearly between the two samples around it;
  xcorr          the cross-correlation lags of the mean records against the reference
                 section's (extract-waves' speed_xcorr_m_s);
  phase          the phase of the two mean records' cross-spectrum at the central frequency.
Definitions and known biases: docs/speed_estimators.md. The result's "metrics" list
(c_p_by_<estimator>, ...) goes into run.json (stage "speed_estimators") and the results
database. A bad input stops the script with one line naming the file and what is wrong,
before anything is written.
"""
import argparse
import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from bpm_traces import load_traces, probes  # noqa: E402
from stage_runner import write_json_atomic  # noqa: E402

PROG = "speed_estimators.py"
# Zero padding of the cross-spectrum: bins 8x finer than the record's own, so that the
# linear interpolation to the central frequency is exact for a smooth residual phase
# (docs/speed_estimators.md#phase-velocity-at-the-central-frequency).
FFT_PADDING = 8


class InputProblem(Exception):
    """A bad input: the file it is in and what is wrong, in one line."""

    def __init__(self, path, message):
        super().__init__(f"{path}: {message}")


class ShortRecord(Exception):
    """A record that does not hold the whole pulse; the caller names the file and section."""


def parabola_vertex(left, centre, right):
    """Offset (samples) and value of the parabola's vertex through three equally spaced values."""
    den = left - 2.0 * centre + right
    if den == 0.0:
        return 0.0, centre
    offset = 0.5 * (left - right) / den
    return offset, centre - 0.25 * (left - right) * offset


def peak(v):
    """Fractional sample index and value of the maximum (extract-waves' find_peak;
    docs/speed_estimators.md#peak-of-the-mean-trace).

    A maximum on the first or last sample means the pulse is cut off by the record.
    """
    k = int(np.argmax(v))
    if k == 0 or k == len(v) - 1:
        raise ShortRecord(f"peaks at sample {k} of {len(v)}, the edge of the record")
    offset, value = parabola_vertex(v[k - 1], v[k], v[k + 1])
    return k + offset, value


def onset(v, fraction):
    """Fractional sample index where v first reaches `fraction` of its peak
    (docs/speed_estimators.md#onset-picking)."""
    _, top = peak(v)
    level = fraction * top
    k = int(np.flatnonzero(v >= level)[0])  # the peak itself qualifies: never empty
    if k == 0:
        raise ShortRecord(f"is above {100 * fraction:g} % of its peak from the first sample")
    return k - 1 + (level - v[k - 1]) / (v[k] - v[k - 1])


def xcorr_lag(a, b):
    """Lag (samples) of b behind a at their cross-correlation's maximum, refined by a
    parabola; zero-padded FFTs so that nothing wraps around (extract-waves' xcorr_lag;
    docs/speed_estimators.md#cross-correlation)."""
    m = 1
    while m < 2 * max(len(a), len(b)):
        m <<= 1
    r = np.fft.irfft(np.conj(np.fft.rfft(a, m)) * np.fft.rfft(b, m), m)
    best = int(np.argmax(r))
    offset, _ = parabola_vertex(r[(best - 1) % m], r[best], r[(best + 1) % m])
    return (best if best < m // 2 else best - m) + offset


def phase_travel_time(a, b, frequency, dt, guess):
    """Travel time of b behind a from the phase of their cross-spectrum at `frequency`.

    The phase is known only modulo 2 pi; it is unwrapped with the delay `guess`, removed
    before the angle is taken, so the result is right while it lies within half a period of
    the guess. Returns (travel time s, unwrapped phase difference rad, residual rad)
    (docs/speed_estimators.md#phase-velocity-at-the-central-frequency).
    """
    m = 1
    while m < FFT_PADDING * max(len(a), len(b)):
        m <<= 1
    bins = np.fft.rfftfreq(m, dt)
    x = frequency / bins[1]
    k = int(x)
    if k + 1 >= len(bins):
        raise ShortRecord(f"is sampled too coarsely for {frequency:g} Hz (dt = {dt:g} s)")
    residual = (np.fft.rfft(b, m) * np.conj(np.fft.rfft(a, m))
                * np.exp(2j * np.pi * bins * guess))
    psi = float(np.angle((1.0 - (x - k)) * residual[k] + (x - k) * residual[k + 1]))
    omega = 2.0 * np.pi * frequency
    return guess - psi / omega, psi - omega * guess, psi


def read_json(path):
    try:
        with open(path) as handle:
            return json.load(handle)
    except OSError as err:
        raise InputProblem(path, f"cannot read: {err.strerror}") from None
    except ValueError as err:
        raise InputProblem(path, f"not valid JSON ({err})") from None


def check_params(path, params):
    """speed_sections, reference_section and onset_fractions, as the stage writes them."""
    for key in ("speed_sections", "reference_section", "onset_fractions"):
        if key not in params:
            raise InputProblem(path, f"lacks '{key}'")
    a_b = params["speed_sections"]
    if not (isinstance(a_b, list) and len(a_b) == 2 and a_b[0] != a_b[1]):
        raise InputProblem(path, "'speed_sections' must be two different section indices")
    if not all(0.0 < q < 1.0 for q in params["onset_fractions"]):
        raise InputProblem(path, "'onset_fractions' must lie between 0 and 1")


def section_records(path, meta, data, section):
    """probes x samples v_y records of one section, or InputProblem naming what is missing."""
    sections = meta.get("meta", {}).get("sections", [])
    if not 0 <= section < len(sections):
        raise InputProblem(path, f"has no section {section} (it records {len(sections)}; "
                                 "see the params' speed_sections and reference_section)")
    if "height_m" not in sections[section]:
        raise InputProblem(path, f"section {section} lacks 'height_m'")
    names = set(meta.get("names", []))
    for k in range(len(sections[section].get("ball_ids", []))):
        if f"s{section}p{k}_vy" not in names:
            raise InputProblem(path, f"has no channel s{section}p{k}_vy")
    records = probes(meta, data, section, "vy")
    if records.shape[0] == 0 or records.shape[1] < 3:
        raise InputProblem(path, f"section {section}'s record is too short "
                                 f"({records.shape[1]} samples of {records.shape[0]} probes)")
    return records


def in_section(section, pick, *args):
    """pick(*args), a ShortRecord from it naming the section."""
    try:
        return pick(*args)
    except ShortRecord as err:
        raise ShortRecord(f"section {section}'s record {err}") from None


def travel_times(sections, records, reference, fractions, frequency, dt):
    """{estimator: travel time (s)} between the records (probes x samples) of the two
    `sections`, and the phase's diagnostics; `reference` is the reference section's
    (index, mean record)."""
    means = [r.mean(axis=0) for r in records]
    arrival = lambda pick, *args: [in_section(s, pick, v, *args) for s, v in zip(sections, means)]
    times = {"peak": np.diff([k for k, _ in arrival(peak)])[0] * dt}
    # per ball: each probe's own peak (docs/speed_estimators.md#mean-of-the-per-ball-peaks)
    per_ball = [np.mean([in_section(s, peak, v)[0] for v in r]) for s, r in zip(sections, records)]
    times["peak_per_ball"] = (per_ball[1] - per_ball[0]) * dt
    for q in fractions:
        times[f"onset_{100 * q:.0f}pct"] = np.diff(arrival(onset, q))[0] * dt
    # as extract-waves: both arrivals anchored at the reference section's peak
    anchor = in_section(reference[0], peak, reference[1])[0] * dt
    lags = [xcorr_lag(reference[1], v) for v in means]
    times["xcorr"] = (anchor + lags[1] * dt) - (anchor + lags[0] * dt)
    times["phase"], phase_difference, residual = phase_travel_time(
        means[0], means[1], frequency, dt, times["xcorr"])
    return ({k: float(t) for k, t in times.items()},
            {"phase_difference_rad": phase_difference, "phase_residual_rad": residual})


def geometry(meta, a, b):
    """Nominal distance between the sections, and that between their probe balls if the record
    knows it: the divisor, as in extract-waves (docs/speed_estimators.md#section-distance)."""
    sections = meta["meta"]["sections"]
    distance = sections[b]["height_m"] - sections[a]["height_m"]
    probe = [sections[k].get("probe_height_m") for k in (a, b)]
    probe_distance = probe[1] - probe[0] if None not in probe else None
    return distance, probe_distance


def metric(name, value, unit):
    return {"name": name, "value": value, "unit": unit}


def read_traces(path):
    """(metadata, channels) of a record, with the two numbers the estimators need checked."""
    try:
        meta, data = load_traces(path)
    except OSError as err:
        raise InputProblem(path, f"cannot read: {err.strerror}") from None
    except ValueError as err:
        raise InputProblem(path, str(err).removeprefix(f"{path}: ")) from None
    for where, key in ((meta.get("meta", {}), "frequency_Hz"), (meta, "dt_s")):
        if not isinstance(where.get(key), (int, float)) or where[key] <= 0:
            raise InputProblem(path, f"metadata lacks a positive '{key}'")
    return meta, data


def estimate(params_path, traces_path, waves_path=None):
    """The whole result of one run: travel times, speeds, phase diagnostics and metrics."""
    params = read_json(params_path)
    check_params(params_path, params)
    meta, data = read_traces(traces_path)
    (a, b), ref = params["speed_sections"], params["reference_section"]
    records = [section_records(traces_path, meta, data, k) for k in (a, b)]
    reference = (ref, section_records(traces_path, meta, data, ref).mean(axis=0))
    try:
        times, phase = travel_times((a, b), records, reference, params["onset_fractions"],
                                    meta["meta"]["frequency_Hz"], meta["dt_s"])
    except ShortRecord as err:
        raise InputProblem(traces_path, f"{err}: it does not hold the whole pulse") from None
    distance, probe_distance = geometry(meta, a, b)
    travelled = probe_distance if probe_distance is not None else distance
    speeds = {name: travelled / t if t > 0 else None for name, t in times.items()}
    result = {
        "frequency_Hz": float(meta["meta"]["frequency_Hz"]), "speed_sections": [a, b],
        "reference_section": ref, "distance_m": distance, "probe_distance_m": probe_distance,
        "estimators": {name: {"travel_time_s": times[name], "c_p_m_s": speeds[name]}
                       for name in times},
        "estimator_order": list(times),  # the keys above are sorted on writing
        **phase,
    }
    if waves_path:
        result["extract_waves"] = agreement(waves_path, speeds)
    result["metrics"] = metrics_of(result)
    return result


def metrics_of(result):
    """The run's metrics. "c_p_by_" keeps them apart from the waves stage's c_p_peak and
    c_p_xcorr, which two of them repeat; a travel time <= 0 gives no speed and no metric."""
    speeds = {name: result["estimators"][name]["c_p_m_s"] for name in result["estimator_order"]}
    metrics = [metric(f"c_p_by_{name}", c, "m/s") for name, c in speeds.items() if c is not None]
    metrics.append(metric("phase_residual", result["phase_residual_rad"], "rad"))
    if result["probe_distance_m"] is not None:
        metrics.append(metric("probe_distance_ratio",
                              result["probe_distance_m"] / result["distance_m"], "1"))
    metrics += [metric(f"c_p_by_{name}_minus_waves", d, "m/s")
                for name, d in result.get("extract_waves", {}).items()]
    return metrics


def agreement(waves_path, speeds):
    """Today's two estimators against extract-waves' own numbers (m/s; 0 up to rounding)."""
    waves = read_json(waves_path)
    out = {}
    for name, key in (("peak", "speed_peak_m_s"), ("xcorr", "speed_xcorr_m_s")):
        if not isinstance(waves.get(key), (int, float)):
            raise InputProblem(waves_path, f"lacks a number '{key}'")
        out[name] = speeds[name] - waves[key] if speeds[name] is not None else None
    return {k: v for k, v in out.items() if v is not None}


def main(argv=None):
    parser = argparse.ArgumentParser(prog=PROG, description=__doc__.split("\n\n")[0])
    parser.add_argument("--params", required=True, help="speed_sections, reference_section, "
                                                        "onset_fractions (JSON)")
    parser.add_argument("--traces", required=True, help="the run's probe records (BPMTRACE)")
    parser.add_argument("--waves", help="extract-waves' waves.json of the same run, to compare")
    parser.add_argument("--out", required=True, help="result to write (JSON)")
    args = parser.parse_args(argv)
    try:
        result = estimate(args.params, args.traces, args.waves)
    except InputProblem as err:
        sys.exit(f"{PROG}: error: {err}")
    write_json_atomic(args.out, result)  # whole or not at all


if __name__ == "__main__":
    main()
