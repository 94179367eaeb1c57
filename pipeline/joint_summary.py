"""The joint summary: per wave stress, the DDT stiffness in both bases beside the static ones,
and the frequency series (pipeline/rules/joint.smk, rule joint_summary).

Dynamic stiffness (fit-ddt, docs/ddt.md): K_T, K_R corrected for the rock's path loss
(headline), and the same from the input section (the paper's method). Static stiffness
(compress, docs/joint_static.md): K_inc probed at the state, the local-fit tangent of the gauge
closure and the finite-difference tangent of the whole-specimen closure. Checks are reported,
never enforced.
"""
import math

from study_params import stress_label

# the paper's "from 100 to 1,200 GPa/m for 1-120 MPa", read as a power law between the ends
PAPER_K_1MPA, PAPER_K_120MPA = 100e9, 1200e9
SAME_ORDER = 3.0  # "same order": within a factor 3


def paper_stiffness(stress_Pa):
    """The paper's K at a stress, interpolated log-log between its two ends."""
    slope = math.log(PAPER_K_120MPA / PAPER_K_1MPA) / math.log(120.0)
    return PAPER_K_1MPA * (stress_Pa / 1e6) ** slope


def _metric(ddt, name):
    return next((m["value"] for m in ddt["metrics"] if m["name"] == name), None)


def _ratio(a, b):
    return a / b if a is not None and b else None


def _nearest(items, stress, key="stress_Pa"):
    return min(items, key=lambda q: abs(q[key] - stress)) if items else None


def static_at(compress, stress):
    """The static stiffnesses at a wave stress: K_inc (probe), and both tangents at the
    nearest schedule point."""
    p = _nearest(compress["points"], stress)
    # the wave stresses are required points of the compression: one missing is a
    # mismatch of the two runs, and another stress's tangent would pass for this one's
    if p is None or abs(p["stress_Pa"] - stress) > 1e-3 * stress:
        nearest = "none" if p is None else f"{p['stress_Pa']:g} Pa"
        raise ValueError(f"the compression has no point at the wave stress {stress:g} Pa "
                         f"(nearest {nearest}): the static and the wave runs come from "
                         "different schedules")
    inc = _nearest(compress.get("incremental", []), stress)
    if inc is not None and abs(inc["stress_Pa"] - stress) > 1e-3 * stress:
        inc = None
    return {"static_stress_Pa": p["stress_Pa"],
            "static_tangent_Pa_per_m": p["tangent_stiffness_Pa_per_m"],
            "static_tangent_fit_Pa_per_m": p.get("tangent_stiffness_fit_Pa_per_m"),
            "K_inc_Pa_per_m": None if inc is None else inc["K_inc_Pa_per_m"],
            "K_inc_noise_change": None if inc is None else inc["noise_change"]}


def dynamic_of(d):
    row = {}
    for suffix, tag in (("", ""), ("_input_section", "_input_section")):
        for name in ("K_T", "K_R", "K_T_literal_eq1", "K_R_literal_eq1"):
            row[f"{name}{tag}_Pa_per_m"] = _metric(d, name + suffix)
        for name in ("T_band", "R_band", "energy_norm_band", "T_peak", "R_peak",
                     "energy_norm_peak", "residual_rms_T", "residual_rms_R"):
            row[name + tag] = _metric(d, name + suffix)
    row["band_f_lo_Hz"], row["band_f_hi_Hz"] = _metric(d, "band_f_lo"), _metric(d, "band_f_hi")
    # the DDT inverted at the input's spectral peak alone, and d ln K / d ratio there
    for side in ("T", "R"):
        row[f"K_{side}_at_peak_Pa_per_m"] = _metric(d, f"K_{side}_at_peak")
        row[f"K_{side}_at_peak_sensitivity"] = _metric(d, f"K_{side}_at_peak_sensitivity")
    return row


def contact_spacing(compress, stress, width_m):
    """Mean spacing of the active joint contacts at the schedule point nearest the stress."""
    n = _nearest(compress["points"], stress)["joint_contacts"]
    return width_m / n if n else None


def stress_row(s, compress, d, inj, run, w):
    row = {"stress_Pa": s, "label": stress_label(s), **dynamic_of(d), **static_at(compress, s)}
    for name, static in (("", "K_inc_Pa_per_m"), ("_tangent_fit", "static_tangent_fit_Pa_per_m"),
                         ("_tangent_fd", "static_tangent_Pa_per_m")):
        row[f"K_T_over_static{name}"] = _ratio(row["K_T_Pa_per_m"], row[static])
        row[f"K_R_over_static{name}"] = _ratio(row["K_R_Pa_per_m"], row[static])
    row["K_R_over_K_T"] = _ratio(row["K_R_Pa_per_m"], row["K_T_Pa_per_m"])
    row["paper_K_Pa_per_m"] = paper_stiffness(s)
    row.update({"quiet_rms_velocity_m_s": inj["transition"]["rms_velocity_m_s"],
                "quiet_limit_m_s": inj["transition"]["limit_m_s"],
                "inject_wall_time_s": run["wall_time_s"],
                "extraction_warnings": w.get("diagnostics", {}).get("warnings", [])})
    return row


def series_row(s, f, compress, d, run, w, c_p, width_m):
    row = {"stress_Pa": s, "frequency_Hz": f, **dynamic_of(d), **static_at(compress, s)}
    row["K_T_over_K_inc"] = _ratio(row["K_T_Pa_per_m"], row["K_inc_Pa_per_m"])
    row["K_R_over_K_inc"] = _ratio(row["K_R_Pa_per_m"], row["K_inc_Pa_per_m"])
    for side in ("T", "R"):
        row[f"K_{side}_at_peak_over_K_inc"] = _ratio(row[f"K_{side}_at_peak_Pa_per_m"],
                                                     row["K_inc_Pa_per_m"])
    row["wavelength_m"] = c_p / f
    row["contact_spacing_m"] = contact_spacing(compress, s, width_m)
    row["inject_wall_time_s"] = run["wall_time_s"]
    row["extraction_warnings"] = w.get("diagnostics", {}).get("warnings", [])
    return row


STATIC_DEFINITIONS = {"K_inc": "", "local-fit tangent": "_tangent_fit",
                      "finite-difference tangent": "_tangent_fd"}


def checks_of(rows):
    high = [r for r in rows if r["stress_Pa"] >= 5e6]

    def above(r, tag):
        t, q = r[f"K_T_over_static{tag}"], r[f"K_R_over_static{tag}"]
        return t is not None and q is not None and t > 1 and q > 1

    return {
        "K_rises_with_stress": all(b["K_T_Pa_per_m"] > a["K_T_Pa_per_m"]
                                   for a, b in zip(rows, rows[1:])),
        "K_R_within_10pct_of_K_T_ge_5MPa": all(abs(r["K_R_over_K_T"] - 1) <= 0.10 for r in high),
        "energy_norm_within_2pct_ge_5MPa": all(abs(r["energy_norm_band"] - 1) <= 0.02
                                               for r in high),
        "dynamic_above_K_inc_everywhere": all(above(r, "") for r in rows),
        "no_extraction_warnings": all(not r["extraction_warnings"] for r in rows),
    }, [name for name, tag in STATIC_DEFINITIONS.items() if all(above(r, tag) for r in rows)]


def joint_summary(stresses, compress, ddts, injects, inject_runs, waves, series=(),
                  c_p=None, width_m=None):
    """`series`: (stress, frequency, ddt, run, waves) of the frequency series."""
    rows = [stress_row(s, compress, d, i, r, w)
            for s, d, i, r, w in zip(stresses, ddts, injects, inject_runs, waves)]
    srows = [series_row(s, f, compress, d, r, w, c_p, width_m) for s, f, d, r, w in series]
    metrics = []
    for row in rows:
        tag = row["label"] + "MPa"
        for key, name, unit in (
                ("K_T_Pa_per_m", "K_T", "Pa/m"), ("K_R_Pa_per_m", "K_R", "Pa/m"),
                ("K_T_input_section_Pa_per_m", "K_T_input_section", "Pa/m"),
                ("K_R_input_section_Pa_per_m", "K_R_input_section", "Pa/m"),
                ("T_band", "T", "1"), ("R_band", "R", "1"),
                ("energy_norm_band", "energy_norm", "1"),
                ("energy_norm_band_input_section", "energy_norm_input_section", "1"),
                ("K_inc_Pa_per_m", "K_inc", "Pa/m"),
                ("static_tangent_Pa_per_m", "static_stiffness", "Pa/m"),
                ("static_tangent_fit_Pa_per_m", "static_stiffness_fit", "Pa/m"),
                ("K_T_over_static", "K_T_over_K_inc", "1"),
                ("K_R_over_static", "K_R_over_K_inc", "1"),
                ("K_R_over_K_T", "K_R_over_K_T", "1"),
                ("quiet_rms_velocity_m_s", "quiet_rms_velocity", "m/s")):
            if row[key] is not None:
                metrics.append({"name": f"{name}_{tag}", "value": row[key], "unit": unit})
    for row in srows:
        tag = f"{stress_label(row['stress_Pa'])}MPa_{row['frequency_Hz'] / 1e3:g}kHz"
        for key in ("K_T_Pa_per_m", "K_R_Pa_per_m", "K_T_over_K_inc", "K_R_over_K_inc",
                    "K_T_at_peak_over_K_inc", "K_R_at_peak_over_K_inc"):
            if row[key] is not None:
                name = key.replace("_Pa_per_m", "")
                metrics.append({"name": f"{name}_{tag}", "value": row[key],
                                "unit": "Pa/m" if key.endswith("Pa_per_m") else "1"})
    checks, reproducing = checks_of(rows)
    wall = sum(r["inject_wall_time_s"] for r in rows)
    series_wall = sum(r["inject_wall_time_s"] for r in srows)
    metrics.append({"name": "wave_series_wall_time", "value": wall, "unit": "s"})
    metrics.append({"name": "frequency_series_wall_time", "value": series_wall, "unit": "s"})
    for k, v in checks.items():
        metrics.append({"name": f"check_{k}", "value": 1 if v else 0, "unit": "1"})
    return {"rows": rows, "frequency_series": srows, "checks": checks,
            "static_definitions_with_dynamic_above": reproducing,
            "wave_series_wall_time_s": wall, "frequency_series_wall_time_s": series_wall,
            "metrics": metrics}
