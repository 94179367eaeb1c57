#!/usr/bin/python3
"""Resolution study (Resende et al. 2010, Sect. 2.10-2.13): per-packing summary and tables.

Two commands:

  resolution_tables.py --params P summary --report R --inject I1 I2 .. --waves W1 W2 .. --out S
      One packing: mean mid-model c_p over the frequencies, its dispersion from the lowest
      to the highest frequency, the relative peak-amplitude loss between the reference and
      the last section against lambda/d, and lambda/d at the loss threshold (5 %) by
      interpolation. Writes a JSON whose "metrics" list goes into run.json (stage
      "resolution") and the results database, like the executables' results.

  resolution_tables.py tables --results results/<name> --out-dir results/<name>/tables
      Table 1 regenerated from the packings' report.json, and the c_p / lambda/d table
      beside the paper's values; Markdown, CSV and JSON each.

The definitions of the summary are in pipeline/resolution_summary.py.
"""
import argparse
import csv
import glob
import io
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from stage_runner import write_json_atomic, write_text_atomic  # noqa: E402
# the summary's analysis, re-exported for the tests and the figure scripts
from resolution_summary import (SPEED_AGREEMENT, measurable, segment_speeds,  # noqa: E402,F401
                                summarise, threshold_crossing)
import shear_resolution  # noqa: E402

# Paper values (Resende et al. 2010, Table 1 and Sect. 2.11-2.13; docs/paper.md), the one
# table the report, the tables and the summaries take them from. Dispersion: the change of
# c_p from 5 to 200 kHz, "around 3 %" for the BPM and "topping at about 1 %" for the others.
PAPER = {
    "bpm": {"label": "BPM (unorganised)", "c_p_m_s": 4191.0, "lambda_over_d_5pct": 82.0,
            "n_particles": 34773, "porosity": 0.143, "radius_mm": "0.50-0.83",
            "rho_ball_kg_m3": 3150.0, "dispersion_5_200kHz": 0.03},
    "rectangular": {"label": "Rectangular", "c_p_m_s": 4819.0, "lambda_over_d_5pct": 24.0,
                    "porosity": 0.215, "radius_mm": "0.665", "rho_ball_kg_m3": 3438.0,
                    "dispersion_at_most": 0.01},
    "hexa_kn_ks": {"label": "Hexa kn=ks", "c_p_m_s": 6279.0, "lambda_over_d_5pct": 31.0,
                   "porosity": 0.0931, "radius_mm": "0.665", "rho_ball_kg_m3": 2977.0,
                   "dispersion_at_most": 0.01},
    "hexa_kn_2.5ks": {"label": "Hexa kn=2.5ks", "c_p_m_s": 5750.0, "lambda_over_d_5pct": 42.0,
                      "porosity": 0.0931, "radius_mm": "0.665", "rho_ball_kg_m3": 2977.0,
                      "dispersion_at_most": 0.01},
}


def paper_key(kind, ks_over_kn):
    """Which of the paper's four packings a config packing is (None if it is none of them)."""
    if kind == "bpm":
        return "bpm"
    if kind == "rectangular":
        return "rectangular"
    if kind == "hexagonal" and math.isclose(ks_over_kn, 1.0):
        return "hexa_kn_ks"
    if kind == "hexagonal" and math.isclose(ks_over_kn, 0.4):
        return "hexa_kn_2.5ks"
    return None


ORDER = ["bpm", "rectangular", "hexa_kn_ks", "hexa_kn_2.5ks"]


def ordered(mapping):
    """The paper's packing order first, then any other case by name."""
    rank = {c: k for k, c in enumerate(ORDER)}
    return dict(sorted(mapping.items(), key=lambda kv: (rank.get(kv[0], len(ORDER)), kv[0])))


def read_json(path):
    """A results file, or an InputFault naming it."""
    try:
        with open(path) as handle:
            return json.load(handle)
    except OSError as err:
        raise InputFault(f"{path}: cannot read: {err.strerror}") from None
    except ValueError as err:
        raise InputFault(f"{path}: not valid JSON ({err})") from None


class InputFault(Exception):
    """An input file that cannot be read: its message names it."""


def fmt(value, digits=0, percent=False):
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return "–"
    if percent:
        return f"{100 * value:+.2f} %"
    return f"{value:.{digits}f}"


def write_table(out_dir, stem, columns, rows, note):
    """rows: list of dicts keyed by column; writes stem.md, stem.csv, stem.json."""
    os.makedirs(out_dir, exist_ok=True)
    text = io.StringIO(newline="")
    writer = csv.DictWriter(text, fieldnames=[c for c, _ in columns])
    writer.writeheader()
    for row in rows:
        writer.writerow({c: row["raw"].get(c) for c, _ in columns})
    write_text_atomic(os.path.join(out_dir, stem + ".csv"), text.getvalue())
    write_json_atomic(os.path.join(out_dir, stem + ".json"),
                      {"note": note, "rows": [row["raw"] for row in rows]})
    lines = [note, "", "| " + " | ".join(h for _, h in columns) + " |",
             "|" + "---|" * len(columns)]
    for row in rows:
        lines.append("| " + " | ".join(str(row["text"].get(c, "")) for c, _ in columns) + " |")
    write_text_atomic(os.path.join(out_dir, stem + ".md"), "\n".join(lines) + "\n")


def tables(results_dir, out_dir):
    reports = ordered({os.path.basename(os.path.dirname(p)): read_json(p)
                       for p in glob.glob(os.path.join(results_dir, "packing", "*", "report.json"))})
    packing_params = {case: read_json(os.path.join(results_dir, "packing", case, "params.json"))
                      for case in reports}
    summaries = ordered({os.path.basename(os.path.dirname(p)): read_json(p)
                         for p in glob.glob(os.path.join(results_dir, "resolution", "*",
                                                         "summary.json"))})
    if not reports:
        raise SystemExit(f"error: {results_dir} holds no packing reports")
    shear = ordered({os.path.basename(os.path.dirname(p)): read_json(p)
                     for p in glob.glob(os.path.join(results_dir, "resolution_s", "*",
                                                     "summary.json"))})

    # Table 1: the packings as built.
    columns = [("case", "packing"), ("n_particles", "N"), ("paper_n_particles", "N paper"),
               ("radius_mm", "radius (mm)"), ("paper_radius_mm", "radius paper (mm)"),
               ("kn_N_per_m", "kn (N/m)"), ("ks_N_per_m", "ks (N/m)"),
               ("rho_ball_kg_m3", "ρ_ball (kg/m³)"), ("porosity", "porosity"),
               ("paper_porosity", "porosity paper"), ("rho_continuum_kg_m3", "ρ_continuum (kg/m³)"),
               ("coordination_number", "bonds per disk"), ("n_contacts", "contacts"),
               ("c_s_analytic_m_s", "c_s long-wave (m/s)"), ("c_s_mean_m_s", "c_s measured (m/s)")]
    rows = []
    for case, rep in reports.items():
        p = packing_params[case]
        key = paper_key(p["kind"], p["ks_N_per_m"] / p["kn_N_per_m"])
        paper = PAPER.get(key, {})
        hist = rep.get("radius_histogram")
        if hist:
            radius = f"{1e3 * hist['min_m']:.3f}–{1e3 * hist['max_m']:.3f} (mean {1e3 * rep['mean_radius_m']:.3f})"
        else:
            radius = f"{1e3 * rep['mean_radius_m']:.3f}"
        porosity = rep.get("porosity_vessel", rep.get("porosity"))
        raw = {"case": case, "n_particles": rep.get("n_particles"),
               "paper_n_particles": paper.get("n_particles"),
               "radius_mm": radius, "paper_radius_mm": paper.get("radius_mm"),
               "kn_N_per_m": p["kn_N_per_m"], "ks_N_per_m": p["ks_N_per_m"],
               "rho_ball_kg_m3": p["rho_ball_kg_m3"], "porosity": porosity,
               "paper_porosity": paper.get("porosity"),
               "rho_continuum_kg_m3": rep.get("rho_continuum_kg_m3"),
               "coordination_number": rep.get("coordination_number"),
               "n_contacts": rep.get("n_contacts"),
               "c_s_analytic_m_s": rep.get("c_s_analytic_m_s") or None,
               "c_s_mean_m_s": shear[case]["c_s_mean_m_s"] if case in shear else None}
        text = dict(raw)
        text.update({"kn_N_per_m": f"{p['kn_N_per_m']:.3g}", "ks_N_per_m": f"{p['ks_N_per_m']:.3g}",
                     "rho_ball_kg_m3": fmt(p["rho_ball_kg_m3"]),
                     "porosity": fmt(100 * porosity, 2) + " %" if porosity is not None else "–",
                     "paper_porosity": fmt(100 * paper["porosity"], 2) + " %" if paper else "–",
                     "paper_n_particles": paper.get("n_particles", "–"),
                     "rho_continuum_kg_m3": fmt(rep.get("rho_continuum_kg_m3"), 1),
                     "coordination_number": fmt(rep.get("coordination_number"), 2),
                     "c_s_analytic_m_s": fmt(raw["c_s_analytic_m_s"]),
                     "c_s_mean_m_s": fmt(raw["c_s_mean_m_s"])})
        rows.append({"raw": raw, "text": text})
    write_table(out_dir, "table1_packings", columns, rows,
                "Table 1 regenerated from results/<name>/packing/*/report.json. Porosity: "
                "1 − (sum of disk areas) / (bounding box area) for the lattices (their edges "
                "add void beyond the infinite lattice's value), / (vessel area W H) for the "
                "BPM; ρ_continuum: the lattice's infinite-packing value, or mass / box area. "
                "c_s measured: the S runs' mean (resolution_shear); – where a packing has no "
                "shear springs or its S runs are off.")

    # c_p and lambda/d at the loss threshold beside the paper.
    columns = [("case", "packing"), ("c_p_mean_m_s", "c_p mean (m/s)"),
               ("c_p_reference_m_s", "c_p reference (m/s)"), ("c_p_reference_is", "reference"),
               ("c_p_deviation", "c_p vs reference"), ("c_p_paper_m_s", "c_p paper (m/s)"),
               ("dispersion", "dispersion f_min→f_max"), ("dispersion_band_kHz", "band (kHz)"),
               ("lambda_over_d_at_threshold", "λ/d at threshold"),
               ("lambda_over_d_paper", "λ/d paper (5 %)"), ("lambda_over_d_vs_paper", "vs paper")]
    rows = []
    for case, s in summaries.items():
        lod, lod_paper = s["lambda_over_d_at_threshold"], s.get("lambda_over_d_paper")
        dev = s["c_p_mean_m_s"] / s["c_p_reference_m_s"] - 1 if s["c_p_reference_m_s"] else None
        vs = lod / lod_paper - 1 if (lod is not None and lod_paper) else None
        band = "–".join(f"{f / 1000:g}" for f in s["dispersion_frequencies_Hz"])
        raw = {"case": case, "c_p_mean_m_s": s["c_p_mean_m_s"],
               "c_p_reference_m_s": s["c_p_reference_m_s"],
               "c_p_reference_is": s["c_p_reference_is"], "c_p_deviation": dev,
               "c_p_paper_m_s": s.get("c_p_paper_m_s"), "dispersion": s["dispersion"],
               "dispersion_band_kHz": band, "loss_threshold": s["loss_threshold"],
               "lambda_over_d_at_threshold": lod,
               "lambda_over_d_status": s["lambda_over_d_status"],
               "lambda_over_d_paper": lod_paper, "lambda_over_d_vs_paper": vs}
        text = {"case": case, "c_p_mean_m_s": fmt(s["c_p_mean_m_s"]),
                "c_p_reference_m_s": fmt(s["c_p_reference_m_s"]),
                "c_p_reference_is": s["c_p_reference_is"], "c_p_deviation": fmt(dev, percent=True),
                "c_p_paper_m_s": fmt(s.get("c_p_paper_m_s")),
                "dispersion": fmt(s["dispersion"], percent=True), "dispersion_band_kHz": band,
                "lambda_over_d_at_threshold": fmt(lod, 1) if lod is not None
                else s["lambda_over_d_status"],
                "lambda_over_d_paper": fmt(lod_paper), "lambda_over_d_vs_paper": fmt(vs, percent=True)}
        rows.append({"raw": raw, "text": text})
    if shear:
        write_table(out_dir, "resolution_shear", shear_resolution.COLUMNS,
                    shear_resolution.table_rows(shear, fmt),
                    "S waves (motion along x, the top's shear dashpot): mid-model c_s averaged "
                    "over the frequencies where it is measurable, against the lattice's long-wave "
                    "c_s = sqrt(3 (kn + ks) / (2 pi rho)); λ/d at the same loss threshold with "
                    "λ = c_s mean / f (pipeline/shear_resolution.py).")
    threshold = next(iter(summaries.values()))["loss_threshold"] if summaries else 0.05
    write_table(out_dir, "resolution", columns, rows,
                "Mid-model c_p averaged over the frequencies where it is measurable (the peak and "
                "cross-correlation arrivals agree within 5 %; the band column gives them); "
                f"λ/d at {100 * threshold:g} % "
                "peak-amplitude loss between the reference and the last section (λ = c_p mean / f, "
                "d = 2 × mean radius). Paper: Resende et al. (2010), Sect. 2.11–2.13.")


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--params", help="summary: resolved parameters (JSON)")
    sub = parser.add_subparsers(dest="command", required=True)
    s = sub.add_parser("summary", help="one packing's summary")
    s.add_argument("--report", required=True)
    s.add_argument("--inject", nargs="+", required=True, help="inject params.json per frequency")
    s.add_argument("--waves", nargs="+", required=True, help="waves.json per frequency, same order")
    s.add_argument("--out", required=True)
    t = sub.add_parser("tables", help="Table 1 and the c_p / lambda/d table")
    t.add_argument("--results", required=True)
    t.add_argument("--out-dir", required=True)
    args = parser.parse_args(argv)
    if args.command == "summary":
        if not args.params:
            parser.error("summary needs --params")
        if len(args.inject) != len(args.waves):
            parser.error("--inject and --waves need one file per frequency each")
        try:
            inputs = (read_json(args.params), read_json(args.report),
                      [read_json(p) for p in args.inject], [read_json(p) for p in args.waves])
        except InputFault as fault:  # one line, naming the input
            sys.exit(str(fault))
        try:
            summary = summarise(*inputs)
        except ValueError as refused:  # one line, naming the summary it would have written
            sys.exit(f"{args.out}: {refused}")
        except KeyError as missing:
            sys.exit(f"{args.out}: an input file lacks the key {missing}")
        write_json_atomic(args.out, summary)
    else:
        tables(args.results, args.out_dir)


if __name__ == "__main__":
    main()
