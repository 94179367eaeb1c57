#!/usr/bin/python3
"""Tables of the resolution study's c_p by six travel-time estimators (speed_estimators.py).

  speed_estimator_tables.py --results results/<name> --out-dir results/<name>/tables

Reads results/<name>/speed_estimators/<case>/<f>kHz/estimates.json (and <case>/calibration/,
the BPM's calibration run), the packings' report.json and params.json, and writes
  speed_estimators.{md,csv,json}          c_p per packing, frequency and estimator;
  speed_estimators_summary.{md,csv,json}  per packing and estimator: c_p at the lowest and
      the highest frequency, their change, the mean over the frequencies, the mean at the
      probe balls' own heights, against the analytic long-wave speed and the paper's values
      (resolution_tables.PAPER). Definitions: docs/speed_estimators.md.
"""
import argparse
import glob
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from resolution_tables import (PAPER, fmt, ordered, paper_key, read_json,  # noqa: E402
                               write_table)

LABELS = {"peak": "peak (mean trace)", "peak_per_ball": "peak (per ball)",
          "xcorr": "cross-correlation", "phase": "phase at f"}


def label(name):
    """Readable name of an estimator: onset_10pct -> 'onset 10 %'."""
    if name.startswith("onset_"):
        return f"onset {name[len('onset_'):-len('pct')]} %"
    return LABELS.get(name, name)


def collect(results_dir):
    """{case: {"runs": [estimates by rising frequency], "calibration": estimates or None}}."""
    found = {}
    for path in sorted(glob.glob(os.path.join(results_dir, "speed_estimators", "*", "*",
                                              "estimates.json"))):
        case, run = path.split(os.sep)[-3:-1]
        entry = found.setdefault(case, {"runs": [], "calibration": None})
        if run == "calibration":
            entry["calibration"] = read_json(path)
        else:
            entry["runs"].append(read_json(path))
    if not found:
        raise SystemExit(f"error: {results_dir} holds no speed_estimators/*/*/estimates.json")
    for entry in found.values():
        entry["runs"].sort(key=lambda e: e["frequency_Hz"])
    return ordered(found)


def estimator_names(estimates):
    """The estimators in the run's own order (peak first, phase last)."""
    return list(estimates["estimator_order"])


def references(results_dir, case):
    """(the packing's report.json, the paper's values for this packing or {})."""
    report = read_json(os.path.join(results_dir, "packing", case, "report.json"))
    params = read_json(os.path.join(results_dir, "packing", case, "params.json"))
    key = paper_key(params["kind"], params["ks_N_per_m"] / params["kn_N_per_m"])
    return report, PAPER.get(key, {})


def speed(estimates, name):
    return estimates["estimators"].get(name, {}).get("c_p_m_s")


def run_rows(collected, names):
    rows = []
    for case, entry in collected.items():
        runs = [("study", e) for e in entry["runs"]]
        if entry["calibration"]:
            runs.append(("calibration", entry["calibration"]))
        for run, e in runs:
            raw = {"case": case, "run": run, "frequency_Hz": e["frequency_Hz"],
                   "phase_residual_rad": e["phase_residual_rad"],
                   "probe_distance_ratio": ratio(e)}
            raw.update({f"c_p_{n}_m_s": speed(e, n) for n in names})
            text = {**raw, "frequency_Hz": f"{e['frequency_Hz'] / 1e3:g}",
                    "phase_residual_rad": fmt(e["phase_residual_rad"], 3),
                    "probe_distance_ratio": fmt(raw["probe_distance_ratio"], 5)}
            text.update({f"c_p_{n}_m_s": fmt(speed(e, n), 1) for n in names})
            rows.append({"raw": raw, "text": text})
    return rows


def ratio(estimates):
    probe = estimates.get("probe_distance_m")
    return probe / estimates["distance_m"] if probe is not None else None


def summary_row(case, name, entry, packing, paper):
    """One packing and estimator over the study's frequencies (see the module docstring)."""
    runs = [e for e in entry["runs"] if speed(e, name) is not None]
    c = [speed(e, name) for e in runs]
    mean = sum(c) / len(c) if c else None
    probe = ratio(runs[0]) if runs else None
    calibration, analytic = entry["calibration"], packing.get("c_p_analytic_m_s")
    raw = {"case": case, "estimator": name, "estimator_label": label(name),
           "f_min_Hz": runs[0]["frequency_Hz"] if runs else None,
           "f_max_Hz": runs[-1]["frequency_Hz"] if runs else None,
           "c_p_f_min_m_s": c[0] if c else None, "c_p_f_max_m_s": c[-1] if c else None,
           "dispersion": c[-1] / c[0] - 1 if c else None, "c_p_mean_m_s": mean,
           "c_p_mean_at_probe_heights_m_s": mean * probe if mean and probe else None,
           "c_p_calibration_m_s": speed(calibration, name) if calibration else None,
           "c_p_analytic_m_s": analytic,
           "mean_vs_analytic": mean / analytic - 1 if mean and analytic else None,
           "c_p_paper_m_s": paper.get("c_p_m_s"),
           "paper_dispersion": paper.get("dispersion_5_200kHz"),
           "paper_dispersion_at_most": paper.get("dispersion_at_most"),
           "max_abs_minus_waves_m_s": disagreement(entry["runs"], name),
           "distance_m": runs[0]["distance_m"] if runs else None, "probe_distance_ratio": probe,
           "mean_diameter_m": 2 * packing["mean_radius_m"]}
    raw["band_kHz"] = "–".join(f"{raw[k] / 1e3:g}" for k in ("f_min_Hz", "f_max_Hz")
                               if raw[k] is not None)
    text = {k: fmt(v, 1) if k.startswith("c_p_") and k.endswith("_m_s") else v
            for k, v in raw.items()}
    text.update({"case": case, "estimator": label(name),
                 "dispersion": fmt(raw["dispersion"], percent=True),
                 "mean_vs_analytic": fmt(raw["mean_vs_analytic"], percent=True),
                 "paper_dispersion": paper_dispersion_text(raw),
                 "max_abs_minus_waves_m_s": ("–" if raw["max_abs_minus_waves_m_s"] is None
                                             else f"{raw['max_abs_minus_waves_m_s']:.1e}")})
    return {"raw": raw, "text": text}


def paper_dispersion_text(raw):
    if raw["paper_dispersion"] is not None:
        return fmt(raw["paper_dispersion"], percent=True)
    at_most = raw["paper_dispersion_at_most"]
    return f"≤ {100 * at_most:g} %" if at_most is not None else "–"


def disagreement(runs, name):
    """Largest |c_p - extract-waves' c_p| over the runs, for the two estimators it has."""
    values = [abs(e["extract_waves"][name]) for e in runs
              if name in e.get("extract_waves", {})]
    return max(values) if values else None


def tables(results_dir, out_dir):
    collected = collect(results_dir)
    names = estimator_names(next(iter(collected.values()))["runs"][0])
    columns = ([("case", "packing"), ("run", "run"), ("frequency_Hz", "f (kHz)")]
               + [(f"c_p_{n}_m_s", f"{label(n)} (m/s)") for n in names]
               + [("phase_residual_rad", "phase residual (rad)"),
                  ("probe_distance_ratio", "probe / nominal distance")])
    write_table(out_dir, "speed_estimators", columns, run_rows(collected, names),
                "c_p = (h_b − h_a) / travel time between the speed sections (nominal heights, "
                "as extract-waves), by six estimators (docs/speed_estimators.md). Phase "
                "residual: the cross-spectrum's phase at f left after the cross-correlation "
                "delay is removed; beyond ±π/2 the phase estimate may be a cycle off. Run "
                "'calibration': the BPM's calibration run, absorbing at the first-guess c_p.")
    rows = []
    for case, entry in collected.items():
        packing, paper = references(results_dir, case)
        rows += [summary_row(case, n, entry, packing, paper) for n in names]
    columns = [("case", "packing"), ("estimator", "estimator"), ("band_kHz", "band (kHz)"),
               ("c_p_f_min_m_s", "c_p f_min"), ("c_p_f_max_m_s", "c_p f_max"),
               ("dispersion", "f_min→f_max"), ("c_p_mean_m_s", "mean"),
               ("c_p_mean_at_probe_heights_m_s", "mean, probe heights"),
               ("c_p_analytic_m_s", "analytic"), ("mean_vs_analytic", "mean vs analytic"),
               ("c_p_calibration_m_s", "calibration run"), ("c_p_paper_m_s", "paper c_p"),
               ("paper_dispersion", "paper f_min→f_max"),
               ("max_abs_minus_waves_m_s", "vs extract-waves (m/s)")]
    write_table(out_dir, "speed_estimators_summary", columns, rows,
                "Per packing and estimator, c_p in m/s over the study's frequencies: at the "
                "lowest and highest, their change, the mean, the mean with the distance between "
                "the probe balls' own heights, the analytic long-wave speed, the BPM's "
                "calibration run, the paper's values (Resende et al. 2010, Sect. 2.12) and the "
                "largest difference from extract-waves' own c_p_peak and c_p_xcorr.")


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--results", required=True, help="the study's results directory")
    parser.add_argument("--out-dir", required=True, help="where the tables go")
    args = parser.parse_args(argv)
    tables(args.results, args.out_dir)


if __name__ == "__main__":
    main()
