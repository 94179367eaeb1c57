"""One joint of the roughness study (pipeline/rules/roughness.smk, rule roughness_joint;
docs/roughness_study.md): its roughness measures, initial apertures, closure curve with the Bandis
fit, active contacts and their spacing against stress, K_inc, and K_T, K_R at the wave stresses,
with the wavelength over the contact spacing that the contact-spacing hypothesis is about."""
import math

from joint_summary import _metric, _nearest, _ratio, contact_spacing
from study_params import stress_label

# The ball-surface and profile measures the study plots against: the sampling interval of one
# mean ball diameter, the nearest of the cut's spacings to the millimetre or so at which Tse &
# Cruden (1979) digitised Barton's profiles (docs/joint_profiles.md#jrc).
JRC_SPACING_DIAMETERS = 1


def roughness_of(cut):
    """Rms height, Z2 and JRC of the ball surface and of the line cut along, per half and
    spacing, and the study's own (the mean of both halves at JRC_SPACING_DIAMETERS)."""
    surface = cut["surface"]
    rows = []
    for s in surface["by_spacing"]:
        row = {"diameters": s["diameters"], "sample_spacing_m": s["sample_spacing_m"]}
        for half in ("lower", "upper"):
            for source in ("balls", "input"):
                for key in ("rms_height_m", "z2", "jrc"):
                    row[f"{half}_{source}_{key}"] = s[half][source][key]
        rows.append(row)
    chosen = next(r for r in rows if r["diameters"] == JRC_SPACING_DIAMETERS)
    out = {"by_spacing": rows, "spacing_diameters": JRC_SPACING_DIAMETERS,
           "upper_lift_m": surface["upper_lift_m"], "ball_diameter_m": surface["ball_diameter_m"]}
    for source in ("balls", "input"):
        for key in ("rms_height_m", "z2"):
            out[f"{key}_{source}"] = 0.5 * (chosen[f"lower_{source}_{key}"] +
                                            chosen[f"upper_{source}_{key}"])
        z2 = out[f"z2_{source}"]
        out[f"jrc_{source}"] = 32.2 + 32.47 * math.log10(z2) if z2 > 0 else None
    return out


def apertures_of(cut):
    """The initial aperture (upper wall minus lower wall) along the joint: its distribution."""
    p = cut["profile"]
    a = sorted(u - l for u, l in zip(p["upper_m"], p["lower_m"]))
    n = len(a)
    mean = sum(a) / n
    quantile = lambda q: a[min(n - 1, int(q * n))]
    return {"mean_m": mean, "std_m": math.sqrt(sum((v - mean) ** 2 for v in a) / n),
            "min_m": a[0], "max_m": a[-1], "p10_m": quantile(0.1), "p50_m": quantile(0.5),
            "p90_m": quantile(0.9), "samples": n, "sorted_m": a}


def curve_of(compress, width_m):
    return [{"stress_Pa": p["stress_Pa"], "closure_gauge_m": p["closure_gauge_m"],
             "closure_m": p["closure_m"], "joint_contacts": p["joint_contacts"],
             "contact_spacing_m": width_m / p["joint_contacts"] if p["joint_contacts"] else None}
            for p in compress["points"]]


def stress_row(s, compress, d, w, c_p, f, width_m):
    inc = _nearest(compress.get("incremental", []), s)
    k_inc = inc["K_inc_Pa_per_m"] if inc and abs(inc["stress_Pa"] - s) <= 1e-3 * s else None
    spacing = contact_spacing(compress, s, width_m)
    row = {"stress_Pa": s, "frequency_Hz": f, "K_inc_Pa_per_m": k_inc or None,
           "K_inc_noise_change": inc["noise_change"] if inc else None,
           "K_T_Pa_per_m": _metric(d, "K_T"), "K_R_Pa_per_m": _metric(d, "K_R"),
           "T_band": _metric(d, "T_band"), "R_band": _metric(d, "R_band"),
           "energy_norm_band": _metric(d, "energy_norm_band"),
           "joint_contacts": _nearest(compress["points"], s)["joint_contacts"],
           "contact_spacing_m": spacing, "wavelength_m": c_p / f,
           "extraction_warnings": w.get("diagnostics", {}).get("warnings", [])}
    row["K_T_over_K_inc"] = _ratio(row["K_T_Pa_per_m"], row["K_inc_Pa_per_m"])
    row["K_R_over_K_inc"] = _ratio(row["K_R_Pa_per_m"], row["K_inc_Pa_per_m"])
    row["wavelength_over_spacing"] = _ratio(row["wavelength_m"], spacing)
    return row


def joint_summary(joint, stresses, compress, ddts, waves, c_p, frequency_Hz, width_m, series=()):
    """series: (stress, frequency, ddt, waves) of the frequency series' runs."""
    cut = compress["joint"]
    rough, aperture = roughness_of(cut), apertures_of(cut)
    rows = [stress_row(s, compress, d, w, c_p, frequency_Hz, width_m)
            for s, d, w in zip(stresses, ddts, waves)]
    series_rows = [stress_row(s, compress, d, w, c_p, f, width_m) for s, f, d, w in series]
    bandis = compress.get("bandis", {})
    metrics = []

    def add(name, value, unit):
        if value is not None:
            metrics.append({"name": name, "value": value, "unit": unit})

    for key in ("hurst", "upper_offset_m", "seed"):
        add(key.replace("_m", ""), joint[key], "m" if key.endswith("_m") else "1")
    for source in ("balls", "input"):
        add(f"z2_{source}", rough[f"z2_{source}"], "1")
        add(f"jrc_{source}", rough[f"jrc_{source}"], "1")
        add(f"rms_height_{source}", rough[f"rms_height_m_{source}"], "m")
    add("aperture_mean", aperture["mean_m"], "m")
    add("aperture_std", aperture["std_m"], "m")
    add("bandis_K_ni", bandis.get("K_ni_Pa_per_m"), "Pa/m")
    add("bandis_V_m", bandis.get("V_m_m"), "m")
    add("bandis_rms_relative", bandis.get("rms_relative"), "1")
    for r in rows:
        tag = stress_label(r["stress_Pa"]) + "MPa"
        for name, unit in (("K_inc", "Pa/m"), ("K_T", "Pa/m"), ("K_R", "Pa/m")):
            add(f"{name}_{tag}", r[f"{name}_Pa_per_m"], unit)
        add(f"K_T_over_K_inc_{tag}", r["K_T_over_K_inc"], "1")
        add(f"joint_contacts_{tag}", r["joint_contacts"], "1")
        add(f"contact_spacing_{tag}", r["contact_spacing_m"], "m")
    for r in series_rows:
        tag = f"{stress_label(r['stress_Pa'])}MPa_{r['frequency_Hz'] / 1e3:g}kHz"
        add(f"K_T_{tag}", r["K_T_Pa_per_m"], "Pa/m")
        add(f"K_T_over_K_inc_{tag}", r["K_T_over_K_inc"], "1")
    return {"joint": joint, "roughness": rough, "aperture": aperture, "bandis": bandis,
            "curve": curve_of(compress, width_m), "stresses": rows, "series": series_rows, "c_p_m_s": c_p,
            "width_m": width_m, "metrics": metrics}
