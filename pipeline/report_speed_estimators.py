"""The report's section on how the resolution study's c_p depends on its travel-time estimator.

Reads results/<name>/tables/speed_estimators{,_summary}.{json,md} (speed_estimator_tables.py)
and asks of each estimator (docs/speed_estimators.md) whether it gives the paper's numbers:
  - a packing's c_p: the estimator's mean over the study's frequencies (the paper averages
    over its frequencies) is nearer the paper's c_p than the analytic long-wave speed;
  - the BPM's dispersion: its change from the lowest to the highest frequency is nearer the
    paper's +3 % than no change at all.
"Nearer the paper than the null" asks for at least half of the reported effect.
"""
import json
import os

from resolution_tables import fmt


def gives_paper_c_p(r):
    if None in (r["c_p_mean_m_s"], r["c_p_analytic_m_s"], r["c_p_paper_m_s"]):
        return None
    return abs(r["c_p_mean_m_s"] - r["c_p_paper_m_s"]) < abs(r["c_p_mean_m_s"]
                                                               - r["c_p_analytic_m_s"])


def gives_paper_dispersion(r):
    if r["paper_dispersion"] is None or r["dispersion"] is None:
        return None
    return abs(r["dispersion"] - r["paper_dispersion"]) < abs(r["dispersion"])


def yes_no(ok):
    return "–" if ok is None else ("yes" if ok else "no")


def judged_rows(rows):
    """| packing | estimator | quantity | reproduced | paper | gives the paper's? | lines."""
    lines = ["| packing | estimator | quantity | reproduced | paper | gives the paper's? |",
             "|---|---|---|---|---|---|"]
    for r in rows:
        if gives_paper_c_p(r) is not None:
            lines.append(f"| {r['case']} | {r['estimator_label']} | mean c_p {r['band_kHz']} kHz "
                         f"(m/s; analytic {fmt(r['c_p_analytic_m_s'])}) | "
                         f"{fmt(r['c_p_mean_m_s'])} | {fmt(r['c_p_paper_m_s'])} | "
                         f"{yes_no(gives_paper_c_p(r))} |")
        if gives_paper_dispersion(r) is not None:
            lines.append(f"| {r['case']} | {r['estimator_label']} | change {r['band_kHz']} kHz | "
                         f"{fmt(r['dispersion'], percent=True)} | "
                         f"{fmt(r['paper_dispersion'], percent=True)} | "
                         f"{yes_no(gives_paper_dispersion(r))} |")
    return lines


def span(values, digits=0):
    """'a–b' of the smallest and largest value, or one number when they print the same."""
    lo, hi = fmt(min(values), digits), fmt(max(values), digits)
    return lo if lo == hi else f"{lo}–{hi}"


def names(rows):
    return ", ".join(r["estimator_label"] for r in rows) or "none"


def c_p_verdict(case, rows):
    """One sentence on whether any estimator gives the packing's paper c_p, and why not."""
    judged = [r for r in rows if gives_paper_c_p(r) is not None]
    if not judged:
        return []
    r0 = judged[0]
    means = [r["c_p_mean_m_s"] for r in judged]
    lowest = [r["c_p_f_min_m_s"] for r in judged]
    probe = [r["c_p_f_min_m_s"] * r["probe_distance_ratio"] for r in judged
             if r["probe_distance_ratio"]]
    worst = r0["c_p_analytic_m_s"] * r0["distance_m"] / (r0["distance_m"] - r0["mean_diameter_m"])
    paper_vs_limit = fmt(r0["c_p_paper_m_s"] / r0["c_p_analytic_m_s"] - 1, percent=True)
    text = (f"**{case}:** estimators giving the paper's {fmt(r0['c_p_paper_m_s'])} m/s: "
            f"{names([r for r in judged if gives_paper_c_p(r)])}. Their means span "
            f"{span(means)} m/s; at the lowest frequency, {r0['band_kHz'].split('–')[0]} kHz, "
            f"they read {span(lowest, 1)} m/s, against the long-wave limit "
            f"{fmt(r0['c_p_analytic_m_s'])} m/s (the paper's value is {paper_vs_limit} from it).")
    if probe:
        text += (f" Over the distance between the probe balls' own heights, those read "
                 f"{span(probe, 1)} m/s.")
    if r0["c_p_paper_m_s"] > r0["c_p_analytic_m_s"]:
        # the probe ball nearest a nominal height sits up to a radius off it when the rows
        # are a diameter apart (the rectangular lattice): the distance errs by up to 2 r
        text += (f" Probe balls up to a radius off the nominal heights misstate the distance by "
                 f"up to one mean diameter, which alone would read the limit as up to "
                 f"{fmt(worst)} m/s.")
    return [text, ""]


def dispersion_verdict(case, rows):
    judged = [r for r in rows if gives_paper_dispersion(r) is not None]
    if not judged:
        return []
    changes = "; ".join(f"{r['estimator_label']} {fmt(r['dispersion'], percent=True)}"
                        for r in judged)
    return [f"**{case}:** estimators giving the paper's "
            f"{fmt(judged[0]['paper_dispersion'], percent=True)} from "
            f"{judged[0]['band_kHz']} kHz: "
            f"{names([r for r in judged if gives_paper_dispersion(r)])}. Changes: {changes}.", ""]


def embedded_table(path):
    """A table file's Markdown, its note as a paragraph."""
    with open(path) as handle:
        return handle.read().rstrip("\n").split("\n")


def speed_estimator_section(tables_dir):
    title = ["", "### Wave speed by travel-time estimator (Sect. 2.12; docs/speed_estimators.md)",
             ""]
    summary_path = os.path.join(tables_dir, "speed_estimators_summary.json")
    if not os.path.exists(summary_path):
        return title + ["*Not run: the study made no speed-estimator tables.*"]
    with open(summary_path) as handle:
        rows = json.load(handle)["rows"]
    by_case = {}
    for r in rows:
        by_case.setdefault(r["case"], []).append(r)
    out = title + ["Does the way the travel time is measured give the paper's c_p, or its "
                   "BPM dispersion? An estimator gives the paper's number when it is nearer "
                   "it than the null (the long-wave limit; no change with frequency).", ""]
    out += judged_rows(rows) + ["", "Verdict:", ""]
    for case, case_rows in by_case.items():
        if case_rows[0]["c_p_analytic_m_s"] and case_rows[0]["c_p_paper_m_s"]:
            out += c_p_verdict(case, case_rows)
        out += dispersion_verdict(case, case_rows)
    for stem in ("speed_estimators_summary", "speed_estimators"):
        out += embedded_table(os.path.join(tables_dir, f"{stem}.md")) + [""]
    return out
