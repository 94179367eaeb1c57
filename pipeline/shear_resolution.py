"""The resolution study in shear (docs/joint_shear.md#s-waves-in-the-resolution-study): per
packing with shear springs, an S wave at each study frequency (pipeline/rules/
shear_resolution.smk), and c_s, its dispersion and lambda/d at the loss threshold, defined as
the P summary defines them (pipeline/resolution_summary.py) with c_s in place of c_p:

  c_s(f)     = speed_xcorr_m_s of the S run's waves.json (vx, the same speed sections);
  measurable = the cross-correlation and peak arrivals agree within 5 %;
  c_s_mean   = mean of c_s(f) over the measurable frequencies;
  loss(f)    = 1 - peak vx at the last section / peak at the reference section;
  lambda     = c_s_mean / f, d = 2 x mean radius; lambda/d at the threshold by the same
               interpolation as for P.
The reference is the lattice's long-wave c_s (the packing report's c_s_analytic_m_s); a BPM
has none.
"""
import math

from resolution_summary import speed_and_loss_crossing


def summarise_shear(case, report, injects, waves_list, threshold):
    runs = []
    for inject, waves in zip(injects, waves_list):
        runs.append({"frequency_Hz": float(inject["frequency_Hz"]),
                     "c_s_xcorr_m_s": float(waves["speed_xcorr_m_s"]),
                     "c_s_peak_m_s": float(waves["speed_peak_m_s"]),
                     "loss": 1.0 - float(waves["amplitude_ratio"][-1])})
    speed_runs, c_s_mean, d, lod, status = speed_and_loss_crossing(
        runs, "c_s", float(report["mean_radius_m"]), threshold)
    c_s = [r["c_s_xcorr_m_s"] for r in speed_runs]
    analytic = report.get("c_s_analytic_m_s")
    c_ref = float(analytic) if analytic else None
    summary = {"case": case, "runs": runs, "mean_diameter_m": d, "c_s_mean_m_s": c_s_mean,
               "c_s_reference_m_s": c_ref, "dispersion": c_s[-1] / c_s[0] - 1.0,
               "dispersion_frequencies_Hz": [speed_runs[0]["frequency_Hz"],
                                             speed_runs[-1]["frequency_Hz"]],
               "loss_threshold": threshold,
               "lambda_over_d_at_threshold": None if math.isnan(lod) else lod,
               "lambda_over_d_status": status}
    lowest = speed_runs[0]  # the long-wave limit the lattice's c_s is
    summary["c_s_lowest_frequency_m_s"] = lowest["c_s_xcorr_m_s"]
    summary["lowest_frequency_Hz"] = lowest["frequency_Hz"]
    metrics = [("c_s_mean", c_s_mean, "m/s"), ("c_s_reference", c_ref, "m/s"),
               ("c_s_lowest_frequency", lowest["c_s_xcorr_m_s"], "m/s"),
               ("c_s_lowest_deviation", lowest["c_s_xcorr_m_s"] / c_ref - 1.0 if c_ref else None,
                "1"),
               ("c_s_deviation", c_s_mean / c_ref - 1.0 if c_ref else None, "1"),
               ("dispersion_s_fmin_fmax", summary["dispersion"], "1"),
               ("lambda_over_d_5pct_s", summary["lambda_over_d_at_threshold"], "1"),
               ("loss_max_s", max(r["loss"] for r in runs), "1")]
    summary["metrics"] = [{"name": n, "value": v, "unit": u} for n, v, u in metrics
                          if v is not None]
    return summary


def table_rows(summaries, fmt):
    """(raw, text) rows of the S resolution table, `fmt` the tables' number format."""
    rows = []
    for case, s in summaries.items():
        dev = s["c_s_mean_m_s"] / s["c_s_reference_m_s"] - 1 if s["c_s_reference_m_s"] else None
        lod = s["lambda_over_d_at_threshold"]
        band = "–".join(f"{f / 1000:g}" for f in s["dispersion_frequencies_Hz"])
        raw = {"case": case, "c_s_mean_m_s": s["c_s_mean_m_s"],
               "c_s_reference_m_s": s["c_s_reference_m_s"], "c_s_deviation": dev,
               "dispersion": s["dispersion"], "dispersion_band_kHz": band,
               "lambda_over_d_at_threshold": lod, "lambda_over_d_status": s["lambda_over_d_status"]}
        text = {"case": case, "c_s_mean_m_s": fmt(s["c_s_mean_m_s"]),
                "c_s_reference_m_s": fmt(s["c_s_reference_m_s"]),
                "c_s_deviation": fmt(dev, percent=True),
                "dispersion": fmt(s["dispersion"], percent=True), "dispersion_band_kHz": band,
                "lambda_over_d_at_threshold": fmt(lod, 1) if lod is not None
                else s["lambda_over_d_status"]}
        rows.append({"raw": raw, "text": text})
    return rows


COLUMNS = [("case", "packing"), ("c_s_mean_m_s", "c_s mean (m/s)"),
           ("c_s_reference_m_s", "c_s long-wave (m/s)"), ("c_s_deviation", "c_s vs long-wave"),
           ("dispersion", "dispersion f_min→f_max"), ("dispersion_band_kHz", "band (kHz)"),
           ("lambda_over_d_at_threshold", "λ/d at threshold (S)")]
