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


# Keys of a kind "bpm" packing that go to `packing` as they are (kernels/include/bpm/build/genesis.hpp).
BPM_GENESIS_KEYS = ("genesis", "radius_min_m", "radius_max_m", "isotropic_stress_Pa",
                    "bond_gap_m", "floater_contacts", "equilibrium_ratio", "seed")
# Each genesis method sets N from its own porosity (docs/genesis.md): the initial one, which
# counts overlaps, for radius_scaling; the final one for vessel_servo.
BPM_POROSITY_KEY = {"radius_scaling": "initial_porosity", "vessel_servo": "porosity"}


def bpm_genesis_keys(pack):
    """The genesis keys a kind bpm packing hands to `packing`, its method's porosity among them."""
    return BPM_GENESIS_KEYS + (BPM_POROSITY_KEY[pack["genesis"]],)


def check_bpm_porosity(case, pack):
    """One porosity key, the one the packing's genesis method uses, so none is ignored."""
    used = BPM_POROSITY_KEY[pack["genesis"]]
    for method, key in BPM_POROSITY_KEY.items():
        if key != used and key in pack:
            raise ValueError(f"packings.{case}.{key} is a key of genesis {method}; this packing's "
                             f"genesis is {pack['genesis']}, which takes {used}")


def enabled_cases(config):
    """Packing case names the study runs: every packing whose `enabled` is not false."""
    return [case for case, pack in config["packings"].items() if pack.get("enabled", True)]


def is_bpm(config, case):
    return config["packings"][case]["kind"] == "bpm"


def packing_params(config, case):
    spec = config["specimen"]
    pack = config["packings"][case]
    kn = spec["kn_N_per_m"]
    params = {
        "kind": pack["kind"],
        "width_m": spec["width_m"],
        "height_m": spec["height_m"],
        "kn_N_per_m": kn,
        "ks_N_per_m": kn * pack["ks_over_kn"],
        "rho_ball_kg_m3": pack["rho_ball_kg_m3"],
        "friction": spec["friction"],
        "bond_normal_strength_N": spec["bond_normal_strength_N"],
        "bond_shear_strength_N": spec["bond_shear_strength_N"],
        "strip_depth_m": spec["strip_depth_m"],
        # the packing job refuses a wave timestep above its critical step (timestep_check.py)
        "wave_dt_s": config["waves"]["dt_s"],
    }
    if pack["kind"] != "bpm":
        params["radius_m"] = spec["radius_m"]
        return params
    missing = [k for k in bpm_genesis_keys(pack) if k not in pack]
    if missing:
        raise ValueError(f"packings.{case}: kind bpm needs {', '.join(missing)}")
    params.update({k: pack[k] for k in bpm_genesis_keys(pack)})
    if "static_solver" in pack:  # optional: the kernel's default otherwise (fire)
        params["static_solver"] = pack["static_solver"]
    return params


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


def inject_params(static, packing_report, polarization="P"):
    """Resolved dynamic-inject parameters: the static part plus what the packing reported.

    The absorbing P speed is the packing's own analytic c_p so that the
    boundary and the lattice agree on the impedance; the duration lets the
    whole wavelet pass the top section once (2 t0 + factor * transit time), at c_s for an
    S wave (polarization "S", shear_resolution.smk; a P run's parameters have no such key).
    """
    pack = static["packing"]
    if "absorb_cp_m_s" in packing_report:
        # Speeds measured in an earlier pass (the BPM's calibration run, calibration_speeds).
        c_p = float(packing_report["absorb_cp_m_s"])
        c_s = float(packing_report["absorb_cs_m_s"])
    else:
        c_p = float(packing_report["c_p_analytic_m_s"])
        _, c_s = analytic_speeds_m_s(pack["kind"], pack["kn_N_per_m"], pack["ks_N_per_m"],
                                     pack["rho_ball_kg_m3"])
    f = static["frequency_Hz"]
    c = c_s if polarization == "S" else c_p
    duration_s = (2 * static["shift_periods"] / f
                  + static["duration_height_factor"] * static["height_m"] / c)
    params = {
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
    if polarization == "S":
        params["polarization"] = "S"
    return params


def calibration_static_params(config, case):
    """The BPM's calibration injection: one frequency, absorbing with the first-guess speeds."""
    pack = config["packings"][case]
    static = inject_static_params(config, case, config["resolution"]["calibration_frequency_Hz"])
    guess = {"absorb_cp_m_s": pack["c_p_guess_m_s"], "absorb_cs_m_s": pack["c_s_guess_m_s"]}
    return static, guess


def calibration_speeds(config, case, calibration_waves):
    """Absorbing speeds of every study run of a measured packing, from its calibration run.

    c_p is the mid-model cross-correlation speed of the calibration run. A P-wave test
    cannot measure c_s, so c_s keeps the first guess's ratio c_s/c_p.
    """
    pack = config["packings"][case]
    c_p = calibration_waves.get("speed_xcorr_m_s")
    if c_p is None:
        raise ValueError(f"{case}: the calibration run measured no c_p (speed_xcorr_m_s is null: "
                         "the speed sections recorded the same arrival; are the probes inside "
                         "the bottom strip? see the packing report's strip_sizes)")
    c_p = float(c_p)
    if not 0.2 * pack["c_p_guess_m_s"] < c_p < 5.0 * pack["c_p_guess_m_s"]:
        raise ValueError(f"{case}: calibration c_p = {c_p} m/s is implausible "
                         f"(first guess {pack['c_p_guess_m_s']} m/s)")
    return {
        "absorb_cp_m_s": c_p,
        "absorb_cs_m_s": c_p * pack["c_s_guess_m_s"] / pack["c_p_guess_m_s"],
        "c_p_guess_m_s": pack["c_p_guess_m_s"],
        "c_s_guess_m_s": pack["c_s_guess_m_s"],
        "calibration_frequency_Hz": config["resolution"]["calibration_frequency_Hz"],
        "source": "c_p: speed_xcorr_m_s of the calibration run; c_s: c_p x (c_s/c_p of the guess)",
        "metrics": [
            {"name": "c_p_calibrated", "value": c_p, "unit": "m/s"},
            {"name": "c_p_guess", "value": pack["c_p_guess_m_s"], "unit": "m/s"},
        ],
    }


def extract_params(config):
    w = config["waves"]
    return {
        "mode": "speed",
        "speed_sections": list(w["speed_sections"]),
        "reference_section": w["reference_section"],
    }


# Onset picking at these fractions of the section's peak (docs/speed_estimators.md#onset-picking).
ONSET_FRACTIONS = [0.1, 0.2]


def speed_estimator_params(config):
    """speed_estimators.py: the extraction's two speed sections and reference, and the onsets."""
    return {**{k: v for k, v in extract_params(config).items() if k != "mode"},
            "onset_fractions": list(ONSET_FRACTIONS)}


def check_finite(node, where=""):
    """A NaN passes the schema's bounds (every comparison with it is false): refuse it here."""
    if isinstance(node, dict):
        for key, value in node.items():
            check_finite(value, f"{where}.{key}" if where else str(key))
    elif isinstance(node, list):
        for index, value in enumerate(node):
            check_finite(value, f"{where}[{index}]")
    elif isinstance(node, float) and not math.isfinite(node):
        raise ValueError(f"{where} = {node} is not a finite number")


def check_case_names(config):
    """Case names become folders (results/<name>/<case>/): '.' or '..' would leave the study's."""
    for case in config["packings"]:
        if set(case) <= {"."}:
            raise ValueError(f"packings: case name {case!r} is not allowed: it names a folder "
                             "outside the study's (allowed: [A-Za-z0-9_.-]+, not only dots)")


def check_consistency(config):
    """Cross-key checks a JSON schema cannot express; raise naming the offending key."""
    check_finite(config)
    check_case_names(config)
    spec, w = config["specimen"], config["waves"]
    sections = w["sections_m"]
    if any(not b > a for a, b in zip(sections, sections[1:])):  # a repeat has no travel time
        raise ValueError(f"waves.sections_m = {list(sections)} must be strictly ascending")
    if sections[-1] >= spec["height_m"] - spec["strip_depth_m"]:
        raise ValueError(f"waves.sections_m: the top section {sections[-1]} m must lie below the "
                         "top strip: allowed below specimen.height_m - specimen.strip_depth_m = "
                         f"{spec['height_m'] - spec['strip_depth_m']:g} m")
    for key in ("speed_sections", "reference_section"):
        value = w[key]
        for index in (value if isinstance(value, list) else [value]):
            if index >= len(sections):
                raise ValueError(f"waves.{key} = {value}: section index {index} is out of range "
                                 f"[0, {len(sections) - 1}] (waves.sections_m has {len(sections)})")
    if w["speed_sections"][0] == w["speed_sections"][1]:
        raise ValueError(f"waves.speed_sections = {w['speed_sections']} must name two different "
                         "sections")
    for case, pack in config["packings"].items():
        if pack["kind"] == "bpm":
            for key in bpm_genesis_keys(pack) + ("c_p_guess_m_s", "c_s_guess_m_s"):
                if key not in pack:
                    raise ValueError(f"packings.{case}.{key} is required for kind bpm "
                                     f"(genesis {pack['genesis']})")
            check_bpm_porosity(case, pack)
    series = config["joint"]["frequency_series"]
    waves = [stress_label(x) for x in config["joint"]["stresses_Pa"]]
    for x in series["stresses_Pa"]:
        if stress_label(x) not in waves:
            raise ValueError(f"joint.frequency_series.stresses_Pa: {x} Pa is not one of "
                             f"joint.stresses_Pa (only their states are saved)")
    if not enabled_cases(config):
        raise ValueError("packings: every packing is disabled (enabled: false)")
    if 2 * spec["radius_m"] > spec["width_m"]:
        raise ValueError(f"specimen.radius_m = {spec['radius_m']} m: a disk is wider than "
                         f"specimen.width_m = {spec['width_m']} m; allowed: at most half of it")
    check_distinct_labels(config, stress_label, frequency_label)
    check_joint_compression(config)
    check_joint_profile(config)
    check_roughness(config)
    check_wave_timestep(config)


from joint_profile_check import check_joint_profile, check_roughness  # noqa: E402
from joint_compression_check import check_joint_compression  # noqa: E402
from label_check import check_distinct_labels  # noqa: E402
from timestep_check import check_wave_timestep  # noqa: E402

# The joint stages' parameters live in joint_params.py, which reads packing_params above; they
# are re-exported so that the rules keep one module to ask, and stress_label serves here too.
from joint_params import (joint_compress_params, joint_extract_params,  # noqa: E402,F401
                          joint_extract_static, joint_inject_params, joint_inject_static,
                          joint_packing_params, joint_shear_extract_params, joint_stress,
                          stress_label)
