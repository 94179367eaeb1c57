#!/usr/bin/python3
"""Reproduction report of a bpmwave study: results/<name>/report.md, readable offline.

  report.py --results results/paper --config-json resolved.json --out results/paper/report.md

Reads only what the study wrote under --results (the results database, the summaries and
the figures) and writes one Markdown file beside the figures it shows:
  - every figure, captioned with the paper figure it reproduces;
  - the headline numbers: reproduced value, paper value, tolerance, pass/fail
    (CHECKS below; a number the study did not produce is listed as "not run");
  - provenance: git revision, config hash, machine, wall time per stage.
"""
import argparse
import json
import os
import platform
import sqlite3
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from stage_runner import param_hash, write_text_atomic  # noqa: E402
import verification_params  # noqa: E402
from report_joint import joint_rows  # noqa: E402
from report_joint_shear import shear_rows, shear_table  # noqa: E402
from report_rows import at_most, near, row, text_row, within  # noqa: E402
from report_speed_estimators import speed_estimator_section  # noqa: E402
from resolution_tables import PAPER  # noqa: E402

# (file stem, caption). Figures the study did not make are listed as missing.
FIGURES = [
    ("fig02_ddt_curves", "Fig. 2: DDT transmission and reflection coefficients at normal incidence"),
    ("fig02b_ddt_p_and_s", "Fig. 2b: the DDT's P and S curves against frequency for the BPM joint's "
     "measured K_n, K_s, Z_p and Z_s, with the S runs' measured ratios"),
    ("fig03_packing", "Fig. 3: the BPM packing, top and bottom, boundary strips coloured"),
    ("uniaxial", "Fig. 4a/b: uniaxial test of the BPM, stress-strain and tangent modulus"),
    ("fig06_joint_surface", "Fig. 6: the joint faces after the cut"),
    ("fig08_joint_law", "Fig. 8: the joint law, normal force against overlap (knee at U* = d_radius r_min) "
     "and shear force against shear displacement on each branch"),
    ("fig09_closure", "Fig. 9: joint closure (gauge and whole specimen) with the Bandis fit, static tangent "
     "stiffness (local fit, K_inc, finite differences) and contacts against stress"),
    ("fig10_contact_maps", "Fig. 10a: where the joint faces touch, at each saved stress"),
    ("fig10b_probe_sections", "Fig. 10b: the jointed specimen, the gauge bands and the probe sections"),
    ("fig11_ricker", "Fig. 11: the Ricker input velocity and its spectrum"),
    ("fig12_velocity_along_model", "Fig. 12: velocity records along the model"),
    ("fig13_velocity_change", "Fig. 13: wave speed against frequency, change from the lowest"),
    ("fig14_amplitude_decay", "Fig. 14: peak amplitude decay along the model"),
    ("fig15_amplitude_loss", "Fig. 15: peak-amplitude loss against wavelength / diameter"),
    ("wave_speed_vs_frequency", "Sect. 2.11: c_p against frequency with the analytic speeds"),
    ("speed_estimators", "Sect. 2.12: c_p against frequency by six travel-time estimators, with "
     "the analytic long-wave speeds and the paper's values"),
    ("fig16_velocity_vectors", "Fig. 16: velocity vectors at the joint"),
    ("fig17_waveforms", "Fig. 17: input, reflected and transmitted waveforms"),
    ("fig18_reflected_spectra", "Fig. 18: reflected spectra against stress"),
    ("fig19_transmitted_spectra", "Fig. 19: transmitted spectra against stress"),
    ("fig20_coefficients", "Fig. 20: T, R and √(R²+T²) against stress (path-loss corrected), with "
     "√(R²+T²) of the input section"),
    ("fig21_stiffness", "Fig. 21: dynamic stiffness K_T, K_R (corrected and input section), static K_inc "
     "and tangents, and the paper's 100–1,200 GPa/m"),
    ("fig21b_stiffness_frequency", "Fig. 21b: K_T/K_inc and K_R/K_inc against frequency, with "
     "wavelength / contact spacing"),
    ("fig22_shear_stiffness", "Fig. 22: the joint's shear stiffness K_s (S waves, from T and R, and "
     "the static shear probe) beside K_n, and K_s/K_n against stress"),
]

# the paper's numbers, from its one table (pipeline/resolution_tables.py)
PAPER_C_P = {case: p["c_p_m_s"] for case, p in PAPER.items()}
PAPER_LOD = {case: p["lambda_over_d_5pct"] for case, p in PAPER.items()}


def metrics_of(con, stage):
    """{case: {metric: value}} of one stage."""
    out = {}
    rows = con.execute("SELECT r.case_name, m.name, m.value FROM metrics m JOIN runs r "
                       "USING (run_id) WHERE r.stage = ?", (stage,))
    for case, name, value in rows:
        out.setdefault(case, {})[name] = value
    return out


def wave_rows(res):
    rows = []
    for case in ("bpm", "rectangular", "hexa_kn_ks", "hexa_kn_2.5ks"):
        m = res.get(case, {})
        bpm = case == "bpm"
        c, ref = m.get("c_p_mean"), m.get("c_p_reference", PAPER_C_P[case])
        tol = 0.05 if bpm else 0.015
        basis = "paper" if bpm else f"analytic {ref:.0f}"
        rows.append(row(f"c_p {case} (m/s)", c, f"{PAPER_C_P[case]:.0f}",
                        f"±{100 * tol:g} % of {basis}", within(c, ref, tol), "{:.0f}"))
        d = m.get("dispersion_fmin_fmax")
        band = (f"{m['dispersion_f_min'] / 1e3:g}–{m['dispersion_f_max'] / 1e3:g} kHz"
                if d is not None else "")
        if bpm:
            # the resolution criterion: "changes by a few percent (the paper has about +3 %); report the
            # sign and size": the size is judged, the sign gets a row of its own
            ok = near(d, 0.0, 0.06)
            rows.append(row(f"dispersion {case} ({band})", None if d is None else 100 * d,
                            f"{100 * PAPER[case]['dispersion_5_200kHz']:+g} %",
                            "changes by a few % (|Δ| ≤ 6 %)", ok, "{:+.2f} %"))
            rows.append(text_row(f"dispersion sign {case}",
                                 None if d is None else ("rises" if d > 0 else "falls"),
                                 "rises", "the paper's sign", None if d is None else d > 0))
        else:
            ok = near(d, 0.0, 0.015)
            rows.append(row(f"dispersion {case} ({band})", None if d is None else 100 * d,
                            f"≤ {100 * PAPER[case]['dispersion_at_most']:g} %",
                            "change within ±1.5 %", ok, "{:+.2f} %"))
        lod = m.get("lambda_over_d_5pct")
        rows.append(row(f"λ/d at 5 % loss, {case}", lod, f"{PAPER_LOD[case]:g}", "±25 %",
                        within(lod, PAPER_LOD[case], 0.25), "{:.1f}"))
    lods = {c: res.get(c, {}).get("lambda_over_d_5pct") for c in PAPER_LOD}
    if lods["bpm"] is not None and all(v is not None for v in lods.values()):
        most = max(lods, key=lambda c: lods[c])
        rows.append(text_row("packing needing the most particles per wavelength", most, "BPM",
                             "the BPM", most == "bpm"))
    return rows


def shear_wave_rows(res_s):
    """The S runs of the resolution study (docs/joint_shear.md#s-waves-in-the-resolution-study):
    a lattice's c_s at the lowest frequency against its long-wave value, within 1 %."""
    rows = []
    for case in ("hexa_kn_ks", "hexa_kn_2.5ks", "bpm"):
        m = res_s.get(case)
        if not m:
            continue
        ref = m.get("c_s_reference")
        if ref:
            rows.append(row(f"c_s {case} at the lowest frequency (m/s)",
                            m.get("c_s_lowest_frequency"), "–", f"±1 % of long-wave {ref:.0f}",
                            within(m.get("c_s_lowest_frequency"), ref, 0.01), "{:.0f}"))
        rows.append(row(f"c_s {case}, mean (m/s)", m.get("c_s_mean"), "–", "–", None, "{:.0f}"))
        rows.append(row(f"λ/d at 5 % loss in shear, {case}", m.get("lambda_over_d_5pct_s"), "–",
                        "–", None, "{:.1f}"))
    return rows


def rock_rows(packing, uniaxial, runs):
    p, u = packing.get("bpm", {}), uniaxial.get("bpm", {})
    n, por, inner = p.get("n_particles"), p.get("porosity_vessel"), p.get("porosity_interior")
    e, sd, nu = u.get("E_tangent_mean"), u.get("E_tangent_sd"), u.get("poisson_ratio")
    gen, uni = runs.get(("packing", "bpm")), runs.get(("uniaxial", "bpm"))
    width, height = p.get("vessel_width"), p.get("vessel_height")
    return [
        row("BPM particles N", n, "34,773", "±2 %", within(n, 34773, 0.02), "{:.0f}"),
        # the vessel of genesis step 2: fixed at 90 x 600 mm unless a wall servo moved it
        *[row(f"BPM vessel {side} (mm)", None if v is None else 1e3 * v, paper, "±0.1 %",
              within(v, 1e-3 * float(paper), 0.001), "{:.2f}")
          for side, v, paper in (("width", width, "90"), ("height", height, "600"))],
        row("BPM radius scale factor of genesis step 2", p.get("radius_scale_factor"), "–", "–",
            None, "{:.4f}"),
        text_row("BPM radius range after genesis (mm)",
                 None if "radius_min" not in p
                 else f"{1e3 * p['radius_min']:.3f}–{1e3 * p['radius_max']:.3f}",
                 "0.50–0.83 (nominal)", "–", None),
        # Table 1 gives 14.3 %; Sect. 2.7 says the genesis gives 14-16 %: both are judged
        *[row(f"BPM porosity ({where}, %)", None if v is None else 100 * v, paper, tol,
              None if v is None else ok(100 * v), "{:.2f}")
          for where, v in (("vessel", por), ("interior, 5 mm in", inner))
          for paper, tol, ok in (("14.3 %", "±0.3 %", lambda x: near(x, 14.3, 0.3)),
                                 ("14–16 % (Sect. 2.7)", "in range", lambda x: at_most(14, x) and at_most(x, 16)))],
        row("BPM floaters (%)", None if not p else 100 * p.get("floater_fraction", 0), "–",
            "≤ 1 %", None if not p else at_most(p.get("floater_fraction", 1), 0.01), "{:.2f}"),
        row("E, tangent mean (GPa)", None if e is None else e / 1e9, "43.5", "±10 %",
            within(e, 43.5e9, 0.10), "{:.1f}"),
        row("E spread over 0–120 MPa (sd / mean)", None if e is None else sd / e, "nearly constant",
            "≤ 10 %", None if e is None else at_most(sd / e, 0.10), "{:.3f}"),
        row("ν", nu, "0.2", "±0.05", near(nu, 0.2, 0.05), "{:.3f}"),
        row("genesis wall time (s)", gen, "–", "< 300 s", None if gen is None else gen < 300,
            "{:.0f}"),
        row("uniaxial test wall time (s)", uni, "–", "< 300 s", None if uni is None else uni < 300,
            "{:.0f}"),
    ]


def verification_rows(summary_path):
    if not os.path.exists(summary_path):
        return [row("absorbing efficiency and linear-interface DDT", None, "> 99 %", "–", None)]
    with open(summary_path) as handle:
        s = json.load(handle)
    vp = verification_params
    eff = s["absorbing"]["efficiency"]
    rows = [row("absorbing efficiency, P at normal incidence (%)", 100 * eff, "> 99 %",
                f"> {100 * vp.EFFICIENCY_MIN:g} %", eff > vp.EFFICIENCY_MIN, "{:.3f}")]
    for r in s["interfaces"]:
        tag = f"K = {r['K_over_omega_Z']:g} ωZ"
        for key, name in (("error_T", "K_T"), ("error_R", "K_R")):
            rows.append(row(f"linear interface {tag}: {name} error (%)", 100 * r[key], "–",
                            f"±{100 * vp.K_TOLERANCE:g} %", near(r[key], 0.0, vp.K_TOLERANCE),
                            "{:+.2f}"))
        e = r["max_energy_error_band"]
        rows.append(row(f"linear interface {tag}: max \\|R²+T²−1\\| in band (%)", 100 * e, "–",
                        f"≤ {100 * vp.ENERGY_TOLERANCE:g} %", at_most(e, vp.ENERGY_TOLERANCE), "{:.2f}"))
    return rows


def machine():
    cpu = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo") as handle:
            for line in handle:
                if line.startswith("model name"):
                    cpu = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    return f"{platform.node()}: {cpu}, {os.cpu_count()} cores, {platform.platform()}"


def table(rows):
    lines = ["| quantity | reproduced | paper | tolerance | verdict |", "|---|---|---|---|---|"]
    lines += [f"| {r['name']} | {r['value']} | {r['paper']} | {r['tolerance']} | {r['verdict']} |"
              for r in rows]
    return lines


def build(results, config):
    con = sqlite3.connect(os.path.join(results, "results.sqlite"))
    runs = {(st, case): wall for st, case, wall in
            con.execute("SELECT stage, case_name, wall_time_s FROM runs")}
    res, pack = metrics_of(con, "resolution"), metrics_of(con, "packing")
    uni, comp = metrics_of(con, "uniaxial"), metrics_of(con, "joint_compress")
    revs = sorted({r for (r,) in con.execute("SELECT DISTINCT git_rev FROM runs") if r})
    stages = con.execute("SELECT stage, COUNT(*), SUM(wall_time_s) FROM runs GROUP BY stage "
                         "ORDER BY stage").fetchall()
    config_hash = param_hash(config)[:16]
    out = [f"# bpmwave reproduction report: `{config.get('name', '?')}`", "",
           "Reproduces Resende, Lamas, Lemos & Calçada (2010), *Micromechanical Modelling of "
           "Stress Waves in Rock and Rock Fractures*, Rock Mech Rock Eng 43:741–761. Every "
           "number below is read from this study's results database and summaries.", "",
           "## Headline numbers", "", "### Waves in the four packings (Sect. 2.10–2.13)", ""]
    out += table(wave_rows(res))
    shear_waves = shear_wave_rows(metrics_of(con, "resolution_s"))
    if shear_waves:
        out += ["", "### S waves in the packings (beyond the paper; docs/joint_shear.md)", ""]
        out += table(shear_waves)
    out += ["", "### The BPM rock (Sect. 2.1–2.3)", ""]
    out += table(rock_rows(pack, uni, runs))
    out += ["", "### The joint (Sect. 3–4)", ""]
    out += table(joint_rows(os.path.join(results, "joint", "summary", "summary.json"), comp, runs))
    shear_path = os.path.join(results, "joint", "shear", "summary", "summary.json")
    if os.path.exists(shear_path):
        out += ["", "### Shear waves across the joint (beyond the paper; docs/joint_shear.md)", "",
                "K_s from the S runs (path-loss corrected) beside the static ±shear probe and the "
                "joint's normal stiffness; stiffness in GPa/m.", ""]
        out += shear_table(shear_path) + [""] + table(shear_rows(shear_path))
    out += ["", "### Verification (no paper needed; pipeline/rules/verification.smk)", ""]
    out += table(verification_rows(os.path.join(results, "verification", "summary",
                                                 "summary.json")))
    out += speed_estimator_section(os.path.join(results, "tables"))
    out += ["", "## Figures", ""]
    for stem, caption in FIGURES:
        path = os.path.join(results, "figures", f"{stem}.png")
        if os.path.exists(path):
            out += [f"**{caption}**", "", f"![{caption}](figures/{stem}.png)", ""]
        else:
            out += [f"*{caption}: not made by this study (its stage is disabled in the config).*", ""]
    out += ["## Provenance", "", f"- git revision(s): {', '.join(revs) or 'unknown'}",
            f"- config hash (sha256 of the resolved config, first 16 hex): `{config_hash}`",
            f"- machine: {machine()}", "", "| stage | runs | wall time (s) |", "|---|---|---|"]
    out += [f"| {st} | {n} | {wall or 0:.1f} |" for st, n, wall in stages]
    total = sum(wall or 0 for _, _, wall in stages)
    out += [f"| all | {sum(n for _, n, _ in stages)} | {total:.1f} |", ""]
    return "\n".join(out) + "\n"


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--results", required=True, help="the study's results directory")
    parser.add_argument("--config-json", required=True, help="the resolved config (JSON)")
    parser.add_argument("--out", required=True, help="report to write (Markdown)")
    args = parser.parse_args(argv)
    with open(args.config_json) as handle:
        config = json.load(handle)
    write_text_atomic(args.out, build(args.results, config))


if __name__ == "__main__":
    main()
