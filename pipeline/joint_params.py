"""Parameters of the joint stages (pipeline/rules/joint.smk, joint_series.smk): what each
executable of the joint chain is given, from the config and the upstream results."""
import math

from resolution_summary import SPEED_AGREEMENT, measurable
from study_params import packing_params


def stress_label(stress_Pa):
    """File label of a compression state, as `compress` mode joint writes it: 17.5 MPa -> "17.5".
    To 0.01 MPa, halves away from zero as C++'s std::round (Python's round() would take them to
    the even neighbour: 1.005 MPa would be "1" here and "1.01" in compress's file name)."""
    return f"{math.floor(stress_Pa / 1e4 + 0.5) / 100:g}"


def joint_packing_params(config):
    """The jointed specimen's packing: joint.case's packing at the joint's specimen size."""
    j = config["joint"]
    params = packing_params(config, j["case"])
    params["width_m"] = j["width_m"]
    params["height_m"] = j["height_m"]
    return params


def joint_compress_params(config):
    j = config["joint"]
    c = dict(j["compression"])
    c["required_Pa"] = sorted(set(list(c.get("required_Pa", [])) + list(j["stresses_Pa"])))
    return {"mode": "joint", "joint": dict(j["cut"]), "compression": c}


def joint_stress(stresses, label):
    return next(s for s in stresses if stress_label(s) == label)


def joint_inject_static(config, label, frequency_Hz=None, stresses=None, polarization="P"):
    """The config's share of a joint wave run's parameters (a Snakemake `params:`, so that a
    change to any of them re-runs the run); joint_inject_params adds what the inputs give.
    The frequency series passes its own frequency and stresses, the shear runs polarization
    "S" (P runs leave the key out, so their parameters keep their bytes)."""
    j = config["joint"]
    shear = {"polarization": "S"} if polarization == "S" else {}
    return shear | {
        "mode": "joint", "stress_Pa": joint_stress(stresses or j["stresses_Pa"], label),
        "frequency_Hz": frequency_Hz or j["frequency_Hz"], "amplitude_m_s": j["amplitude_m_s"],
        "shift_periods": j["shift_periods"], "dt_s": config["waves"]["dt_s"],
        "input_height_m": j["input_height_m"], "reflected_offset_m": j["reflected_offset_m"],
        "top_offset_m": j["top_offset_m"],
        "probes_per_section": config["waves"]["probes_per_section"],
        "record_every": j["record_every"], "snapshot_half_band_m": j["snapshot_half_band_m"],
        "transition": dict(j["transition"]),
        # for the duration, with the measured c_p
        "duration_height_factor": j["duration_height_factor"], "height_m": j["height_m"],
    }


def joint_inject_params(static, c_p, c_s):
    """dynamic-inject mode joint parameters: the static part plus the BPM's measured speeds,
    which set the absorbing top and the duration (the pulse passes the top section once, at
    c_s for an S wave)."""
    p = {k: v for k, v in static.items() if k not in ("duration_height_factor", "height_m")}
    f = static["frequency_Hz"]
    c = c_s if static.get("polarization") == "S" else c_p
    p["duration_s"] = (2 * static["shift_periods"] / f
                       + static["duration_height_factor"] * static["height_m"] / c)
    p["absorb_cp_m_s"], p["absorb_cs_m_s"] = c_p, c_s
    return p


def joint_extract_static(config, frequency_Hz=None):
    """The config's share of the joint extraction parameters (a Snakemake `params:`). Windows
    are in periods of the pulse; the spectra's upper limit f_max_Hz is given for the main
    frequency and scales with the pulse's, so every run keeps the same band in periods."""
    j = config["joint"]
    f = frequency_Hz or j["frequency_Hz"]
    return {"mode": "joint", "input_section": 0, "reflected_section": 1, "transmitted_section": 2,
            "window_pre_s": j["window_pre_periods"] / f,
            "window_length_s": j["window_length_periods"] / f,
            "taper": j["taper"], "pad_factor": j["pad_factor"],
            "f_max_Hz": j["f_max_Hz"] * f / j["frequency_Hz"],
            "allow_window_overlap": j["allow_window_overlap"]}


def joint_extract_params(static, joint_height_m, c_p):
    return dict(static, joint_height_m=joint_height_m, c_p_m_s=c_p)


def measured_shear_speed(speed, path):
    """c_s (m/s) of an intact S run's speed estimate (extract-waves mode speed), which gives the
    fit its Z_s = rho c_s: refused, naming the file, when its cross-correlation and peak
    arrivals disagree by more than the resolution study allows (SPEED_AGREEMENT), as they do
    when the correlation locks on a coda instead of the pulse."""
    c_xcorr, c_peak = float(speed["speed_xcorr_m_s"]), float(speed["speed_peak_m_s"])
    if not measurable(c_xcorr, c_peak):
        raise ValueError(f"{path}: speed_xcorr_m_s = {c_xcorr:.6g} m/s and speed_peak_m_s = "
                         f"{c_peak:.6g} m/s disagree; allowed: within {100 * SPEED_AGREEMENT:g} %"
                         " of each other, or the S speed behind Z_s is not defined")
    return c_xcorr


def joint_shear_extract_params(static, joint_height_m, c_s):
    """The S runs' extraction: the windows are timed at the measured c_s."""
    return dict(static, joint_height_m=joint_height_m, c_s_m_s=c_s)
