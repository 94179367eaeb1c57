"""The joint's shear stiffness: per wave stress, K_s from the S waves beside the static K_s,inc
and the joint's normal stiffness (pipeline/rules/joint_shear.smk, rule joint_shear_summary).

Dynamic (fit-ddt on the S runs, docs/joint_shear.md): K_s from T and from R, each record over the
intact run's at the same section (corrected for path loss, as for P), and inverted at the
input's spectral peak alone. Z_s = rho c_s with c_s measured on the intact run at that stress.
Static (compress's shear probe, docs/joint_shear.md#the-static-shear-probe): K_s,inc =
2 dtau / (joint's slip step - intact's). K_n: the P summary's K_T, K_R and K_inc at the same
stress. Ratios are reported, never enforced.
"""
from joint_summary import _metric, _nearest, _ratio
from study_params import stress_label


def static_shear_at(compress, stress):
    """(K_s,inc, its change at half the probe's ratio) of the probe at `stress`, or Nones."""
    inc = _nearest(compress.get("incremental", []), stress)
    if inc is None or abs(inc["stress_Pa"] - stress) > 1e-3 * stress or "shear" not in inc:
        return None, None
    return inc["shear"]["K_s_inc_Pa_per_m"] or None, inc["shear"]["noise_change"]


def shear_row(stress, compress, normal_row, ddt, speed, inject, c_p):
    k_inc, noise = static_shear_at(compress, stress)
    row = {"stress_Pa": stress, "label": stress_label(stress),
           "c_s_m_s": speed["speed_xcorr_m_s"], "c_s_peak_m_s": speed["speed_peak_m_s"],
           "Z_s_Pa_s_per_m": ddt["Z_Pa_s_per_m"],
           "K_s_T_Pa_per_m": _metric(ddt, "K_T"), "K_s_R_Pa_per_m": _metric(ddt, "K_R"),
           "K_s_T_at_peak_Pa_per_m": _metric(ddt, "K_T_at_peak"),
           "K_s_R_at_peak_Pa_per_m": _metric(ddt, "K_R_at_peak"),
           "T_peak": _metric(ddt, "T_peak"), "R_peak": _metric(ddt, "R_peak"),
           "energy_norm_peak": _metric(ddt, "energy_norm_peak"),
           "energy_norm_band": _metric(ddt, "energy_norm_band"),
           "peak_frequency_Hz": ddt.get("peak_frequency_Hz"),
           "K_s_inc_Pa_per_m": k_inc, "K_s_inc_noise_change": noise,
           "K_n_T_Pa_per_m": normal_row["K_T_Pa_per_m"],
           "K_n_R_Pa_per_m": normal_row["K_R_Pa_per_m"],
           "K_n_inc_Pa_per_m": normal_row["K_inc_Pa_per_m"],
           "Z_p_Pa_s_per_m": ddt["rho_kg_m3"] * c_p,
           "quiet_rms_velocity_m_s": inject.get("transition", {}).get("rms_velocity_m_s"),
           # the measured ratios, for Fig. 2's S points
           "band_frequency_Hz": ddt["band_frequency_Hz"], "T_ratio": ddt["T_ratio"],
           "R_ratio": ddt["R_ratio"]}
    row["K_s_R_over_K_s_T"] = _ratio(row["K_s_R_Pa_per_m"], row["K_s_T_Pa_per_m"])
    row["K_s_T_over_K_s_inc"] = _ratio(row["K_s_T_Pa_per_m"], k_inc)
    row["K_s_R_over_K_s_inc"] = _ratio(row["K_s_R_Pa_per_m"], k_inc)
    row["K_s_over_K_n_T"] = _ratio(row["K_s_T_Pa_per_m"], row["K_n_T_Pa_per_m"])
    row["K_s_over_K_n_R"] = _ratio(row["K_s_R_Pa_per_m"], row["K_n_R_Pa_per_m"])
    row["K_s_over_K_n_inc"] = _ratio(k_inc, row["K_n_inc_Pa_per_m"])
    return row


METRICS = (("c_s_m_s", "c_s", "m/s"), ("K_s_T_Pa_per_m", "K_s_T", "Pa/m"),
           ("K_s_R_Pa_per_m", "K_s_R", "Pa/m"), ("K_s_T_at_peak_Pa_per_m", "K_s_T_at_peak", "Pa/m"),
           ("K_s_R_at_peak_Pa_per_m", "K_s_R_at_peak", "Pa/m"),
           ("K_s_inc_Pa_per_m", "K_s_inc", "Pa/m"), ("energy_norm_peak", "energy_norm_s", "1"),
           ("K_s_R_over_K_s_T", "K_s_R_over_K_s_T", "1"),
           ("K_s_T_over_K_s_inc", "K_s_T_over_K_s_inc", "1"),
           ("K_s_R_over_K_s_inc", "K_s_R_over_K_s_inc", "1"),
           ("K_s_over_K_n_T", "K_s_over_K_n_T", "1"), ("K_s_over_K_n_R", "K_s_over_K_n_R", "1"),
           ("K_s_over_K_n_inc", "K_s_over_K_n_inc", "1"))


def shear_summary(stresses, compress, normal, ddts, speeds, injects, c_p):
    """`normal`: the P joint summary, whose rows are at the same stresses; c_p (m/s): the P
    runs' speed, for Z_p = rho c_p."""
    rows = []
    for s, d, v, i in zip(stresses, ddts, speeds, injects):
        normal_row = _nearest(normal["rows"], s)
        rows.append(shear_row(s, compress, normal_row, d, v, i, c_p))
    metrics = []
    for row in rows:
        for key, name, unit in METRICS:
            if row[key] is not None:
                metrics.append({"name": f"{name}_{row['label']}MPa", "value": row[key],
                                "unit": unit})
    return {"rows": rows, "metrics": metrics}
