"""Turn the validated study config into the fully resolved parameters of each stage.

The executables take every value explicitly (no defaults on the C++ side), so
this module is the single place where config keys map onto executable keys and
where derived quantities (shear stiffness, analytic speeds, run duration) are
computed.
"""
import math


def frequency_label(frequency_Hz):
    """Directory name of one frequency, e.g. 10000 -> '10kHz', 2500 -> '2.5kHz'."""
    return f"{frequency_Hz / 1000:g}kHz"


def frequency_from_label(config, label):
    for f in config["waves"]["frequencies_Hz"]:
        if frequency_label(f) == label:
            return f
    raise KeyError(f"waves.frequencies_Hz has no frequency labelled {label!r}")


def packing_params(config, case):
    spec = config["specimen"]
    pack = config["packings"][case]
    kn = spec["kn_N_per_m"]
    return {
        "kind": pack["kind"],
        "width_m": spec["width_m"],
        "height_m": spec["height_m"],
        "radius_m": spec["radius_m"],
        "kn_N_per_m": kn,
        "ks_N_per_m": kn * pack["ks_over_kn"],
        "rho_ball_kg_m3": pack["rho_ball_kg_m3"],
        "friction": spec["friction"],
        "bond_normal_strength_N": spec["bond_normal_strength_N"],
        "bond_shear_strength_N": spec["bond_shear_strength_N"],
        "strip_depth_m": spec["strip_depth_m"],
    }


def analytic_speeds_m_s(kind, kn, ks, rho_ball):
    """Long-wave P and S speeds of a regular lattice of unit-thickness disks under affine strain.

    Rectangular (spacing 2r, continuum density rho*pi/4): C11 = kn, C66 = ks.
    Hexagonal (continuum density rho*pi/(2*sqrt(3))): lambda = sqrt(3)(kn-ks)/4 and
    mu = sqrt(3)(kn+ks)/4, hence c_p^2 = (9kn+3ks)/(2 pi rho) and
    c_s^2 = 3(kn+ks)/(2 pi rho).
    A rectangular lattice with ks = 0 has no shear stiffness at all (c_s = 0);
    the absorbing boundary then uses c_p for its shear dashpot too, so that the
    dashpot still removes any horizontal motion reaching the top strip.
    """
    if kind == "rectangular":
        c_p = math.sqrt(4 * kn / (math.pi * rho_ball))
        c_s = math.sqrt(4 * ks / (math.pi * rho_ball))
    elif kind == "hexagonal":
        c_p = math.sqrt((9 * kn + 3 * ks) / (2 * math.pi * rho_ball))
        c_s = math.sqrt(3 * (kn + ks) / (2 * math.pi * rho_ball))
    else:
        raise ValueError(f"unknown packing kind {kind!r}")
    return c_p, (c_s if c_s > 0 else c_p)


def inject_static_params(config, case, frequency_Hz):
    """Injection parameters known from the config alone (the Snakemake `params:` of the job)."""
    w = config["waves"]
    return {
        "frequency_Hz": frequency_Hz,
        "amplitude_m_s": w["amplitude_m_s"],
        "shift_periods": w["shift_periods"],
        "dt_s": w["dt_s"],
        "sections_m": list(w["sections_m"]),
        "probes_per_section": w["probes_per_section"],
        "record_every": w["record_every"],
        "duration_height_factor": w["duration_height_factor"],
        "height_m": config["specimen"]["height_m"],
        "packing": packing_params(config, case),
    }


def inject_params(static, packing_report):
    """Resolved dynamic-inject parameters: the static part plus what the packing reported.

    The absorbing P speed is the packing's own analytic c_p so that the
    boundary and the lattice agree on the impedance; the duration lets the
    whole wavelet pass the top section once (2 t0 + factor * transit time).
    """
    pack = static["packing"]
    c_p = float(packing_report["c_p_analytic_m_s"])
    _, c_s = analytic_speeds_m_s(pack["kind"], pack["kn_N_per_m"], pack["ks_N_per_m"],
                                 pack["rho_ball_kg_m3"])
    f = static["frequency_Hz"]
    duration_s = (2 * static["shift_periods"] / f
                  + static["duration_height_factor"] * static["height_m"] / c_p)
    return {
        "frequency_Hz": f,
        "amplitude_m_s": static["amplitude_m_s"],
        "shift_periods": static["shift_periods"],
        "dt_s": static["dt_s"],
        "duration_s": duration_s,
        "sections_m": static["sections_m"],
        "probes_per_section": static["probes_per_section"],
        "absorb_cp_m_s": c_p,
        "absorb_cs_m_s": c_s,
        "record_every": static["record_every"],
    }


def extract_params(config):
    w = config["waves"]
    return {
        "mode": "speed",
        "speed_sections": list(w["speed_sections"]),
        "reference_section": w["reference_section"],
    }


def check_consistency(config):
    """Cross-key checks a JSON schema cannot express; raise naming the offending key."""
    spec, w = config["specimen"], config["waves"]
    sections = w["sections_m"]
    if list(sections) != sorted(sections):
        raise ValueError("waves.sections_m must be ascending")
    if sections[-1] >= spec["height_m"] - spec["strip_depth_m"]:
        raise ValueError("waves.sections_m: top section must lie below the top strip "
                         f"(height_m - strip_depth_m = {spec['height_m'] - spec['strip_depth_m']})")
    for key in ("speed_sections", "reference_section"):
        value = w[key]
        for index in (value if isinstance(value, list) else [value]):
            if index >= len(sections):
                raise ValueError(f"waves.{key}: section index {index} out of range "
                                 f"({len(sections)} sections)")
    if w["speed_sections"][0] == w["speed_sections"][1]:
        raise ValueError("waves.speed_sections must name two different sections")
    if 2 * spec["radius_m"] > spec["width_m"]:
        raise ValueError("specimen.radius_m: disk is wider than specimen.width_m")
