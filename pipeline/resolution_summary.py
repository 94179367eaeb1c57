"""One packing's resolution summary (Resende et al. 2010, Sect. 2.10-2.13), the analysis
behind `resolution_tables.py summary`.

Definitions (also in the JSON output):
  c_p(f)      = speed_xcorr_m_s of waves.json: cross-correlation delay between the two
                speed_sections (mid-model, 180 -> 420 mm in the paper study);
  measurable  = a frequency whose two arrival estimates agree: |c_p(f) / c_p_peak(f) - 1|
                <= 5 %, with c_p_peak from the peak arrival times. Where the coherent pulse
                has been scattered away (the BPM at short wavelengths) the correlation locks
                on the coda and the two disagree; such a frequency keeps its loss but gives
                no speed;
  c_p_mean    = mean of c_p(f) over the measurable frequencies;
  dispersion  = c_p(f_max) / c_p(f_min) - 1, over the lowest and highest measurable f;
  loss(f)     = 1 - peak amplitude at the last section / peak at the reference section;
  d           = 2 x mean radius (packing report), lambda = c_p_mean / f;
  lambda/d at the threshold: scanning from the longest wavelength down, the first
                frequency whose loss exceeds the threshold and the one before it are
                interpolated linearly in (log lambda/d, loss).
"""
import math

def segment_speeds(waves):
    """Speed between consecutive sections; waves.json has it, else from the xcorr arrivals."""
    if "segment_speeds_m_s" in waves:
        return list(waves["segment_speeds_m_s"])
    h, t = waves["sections_m"], waves["arrival_xcorr_s"]
    return [(h[k + 1] - h[k]) / (t[k + 1] - t[k]) for k in range(len(h) - 1)]


def threshold_crossing(lambda_over_d, loss, threshold):
    """lambda/d at which the loss reaches `threshold`, and how it was found.

    Points are taken from the longest wavelength down; the first one whose loss exceeds
    the threshold and its predecessor are interpolated linearly in (log lambda/d, loss).
    Returns (value, status); value is NaN when the threshold is not bracketed.
    """
    points = sorted(zip(lambda_over_d, loss), reverse=True)
    for k, (x, y) in enumerate(points):
        if y > threshold:
            if k == 0:
                return float("nan"), "above threshold at the longest wavelength"
            x0, y0 = points[k - 1]
            w = (threshold - y0) / (y - y0)
            return math.exp(math.log(x0) + w * (math.log(x) - math.log(x0))), "interpolated"
    return float("nan"), "below threshold at every wavelength"


SPEED_AGREEMENT = 0.05  # the two arrival estimates must agree this well (docstring)


def measurable(c_xcorr, c_peak):
    """Whether a run's speed is defined: both arrival estimates agree (docstring)."""
    return c_peak > 0 and c_xcorr > 0 and abs(c_xcorr / c_peak - 1.0) <= SPEED_AGREEMENT


def speed_and_loss_crossing(runs, wave, mean_radius_m, threshold):
    """What the P and the S summaries share (docstring; `wave` is "c_p" or "c_s"): sorts `runs`
    by frequency, marks each run's speed measurable and gives it lambda_over_d; returns the
    measurable runs, their mean speed, d and lambda/d at the threshold with its status."""
    runs.sort(key=lambda r: r["frequency_Hz"])
    for r in runs:
        r["speed_measurable"] = measurable(r[f"{wave}_xcorr_m_s"], r[f"{wave}_peak_m_s"])
    speed_runs = [r for r in runs if r["speed_measurable"]]
    if not speed_runs:  # a mean of speeds that are not speeds would pass for one
        frequencies = ", ".join(f"{r['frequency_Hz']:g}" for r in runs)
        raise ValueError(
            f"no frequency gives a {wave} speed: at every one of {frequencies} Hz the "
            f"cross-correlation and the peak arrival speeds differ by more than "
            f"{SPEED_AGREEMENT:.0%}, so there is no mean speed, dispersion or lambda/d to report")
    speeds = [r[f"{wave}_xcorr_m_s"] for r in speed_runs]
    mean = sum(speeds) / len(speeds)
    d = 2.0 * mean_radius_m
    for r in runs:
        r["lambda_over_d"] = mean / r["frequency_Hz"] / d
    lod, status = threshold_crossing([r["lambda_over_d"] for r in runs],
                                     [r["loss"] for r in runs], threshold)
    return speed_runs, mean, d, lod, status


def summarise(params, report, injects, waves_list):
    """Per-packing summary of one packing's runs (see the module docstring)."""
    runs = []
    for inject, waves in zip(injects, waves_list):
        runs.append({
            "frequency_Hz": float(inject["frequency_Hz"]),
            "absorb_cp_m_s": float(inject["absorb_cp_m_s"]),
            "c_p_xcorr_m_s": float(waves["speed_xcorr_m_s"]),
            "c_p_peak_m_s": float(waves["speed_peak_m_s"]),
            "loss": 1.0 - float(waves["amplitude_ratio"][-1]),
            "segment_speeds_m_s": segment_speeds(waves),
            "peak_amplitude_m_s": list(waves["peak_amplitude_m_s"]),
            "sections_m": list(waves["sections_m"]),
        })
    threshold = params["loss_threshold"]
    speed_runs, c_p_mean, d, lod, status = speed_and_loss_crossing(
        runs, "c_p", float(report["mean_radius_m"]), threshold)
    c_p = [r["c_p_xcorr_m_s"] for r in speed_runs]
    c_p_mean_peak = sum(r["c_p_peak_m_s"] for r in speed_runs) / len(speed_runs)
    dispersion = c_p[-1] / c_p[0] - 1.0
    analytic = report.get("c_p_analytic_m_s")
    c_ref = float(analytic) if analytic is not None else params.get("c_p_paper_m_s")
    summary = {
        "case": params["case"],
        "kind": params["kind"],
        "runs": runs,
        "mean_diameter_m": d,
        "c_p_mean_m_s": c_p_mean,
        "c_p_mean_peak_m_s": c_p_mean_peak,
        "c_p_reference_m_s": c_ref,
        "c_p_reference_is": "analytic" if analytic is not None else "paper",
        "dispersion": dispersion,
        "dispersion_frequencies_Hz": [speed_runs[0]["frequency_Hz"],
                                      speed_runs[-1]["frequency_Hz"]],
        "speed_unmeasurable_frequencies_Hz": [r["frequency_Hz"] for r in runs
                                              if not r["speed_measurable"]],
        "loss_threshold": threshold,
        "lambda_over_d_at_threshold": lod,
        "lambda_over_d_status": status,
        "c_p_paper_m_s": params.get("c_p_paper_m_s"),
        "lambda_over_d_paper": params.get("lambda_over_d_paper"),
        "definitions": __doc__.split("Definitions (also in the JSON output):", 1)[1].strip(),
    }
    metrics = [
        ("c_p_mean", c_p_mean, "m/s"),
        ("c_p_mean_peak", c_p_mean_peak, "m/s"),
        ("c_p_reference", c_ref, "m/s"),
        ("c_p_deviation", c_p_mean / c_ref - 1.0 if c_ref else None, "1"),
        ("c_p_absorb", runs[0]["absorb_cp_m_s"], "m/s"),
        ("dispersion_fmin_fmax", dispersion, "1"),
        ("dispersion_f_min", speed_runs[0]["frequency_Hz"], "Hz"),
        ("dispersion_f_max", speed_runs[-1]["frequency_Hz"], "Hz"),
        ("speed_frequencies", len(speed_runs), "1"),
        ("mean_diameter", d, "m"),
        ("loss_threshold", threshold, "1"),
        ("lambda_over_d_5pct", lod, "1"),
        ("loss_max", max(r["loss"] for r in runs), "1"),
        ("c_p_paper", params.get("c_p_paper_m_s"), "m/s"),
        ("lambda_over_d_paper", params.get("lambda_over_d_paper"), "1"),
    ]
    if summary["lambda_over_d_paper"] and not math.isnan(lod):
        metrics.append(("lambda_over_d_vs_paper", lod / summary["lambda_over_d_paper"] - 1, "1"))
    # NaN is not JSON: a value that could not be determined is left out of the metrics.
    summary["metrics"] = [{"name": n, "value": v, "unit": u} for n, v, u in metrics
                          if v is not None and not (isinstance(v, float) and math.isnan(v))]
    if math.isnan(lod):
        summary["lambda_over_d_at_threshold"] = None
    return summary
