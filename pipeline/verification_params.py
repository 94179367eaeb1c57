"""Parameters of the verification stage (pipeline/rules/verification.smk).

Two checks that need no paper, run by the study's own executables so that their numbers
land in the results database and the report:

* Absorbing top (Resende et al. 2010, Sect. 2.9: more than 99 % efficiency). A narrow column
  of the study's rectangular packing, 10 balls wide, sides held in x, a 50 kHz Ricker P pulse
  from the bottom strip; the reflection is max |v - v_ref| / max |v_ref| at a probe section
  250 mm below the absorbing top, against a column twice as tall whose own top echo arrives
  after the record ends (the set-up of tests/unit/test_absorbing.cpp).
* DDT on a linear interface. The same column, 1.45 m tall, with the springs across
  the row nearest 1.10 m replaced so that the interface has a known specific stiffness K
  (K / (omega Z) at 15 kHz from verification.stiffness_over_omega_Z); extract-waves and
  fit-ddt must find K within 3 % and |R|^2 + |T|^2 = 1 within 1 % (the set-up and window
  reasoning of tests/unit/test_linear_interface.cpp).

All lengths in m, times in s, frequencies in Hz.
"""
import math

import study_params

COLUMN_BALLS = 10        # balls across the column
AMPLITUDE = 8.8e-3       # m/s, 0.1 MPa (docs/paper.md)
SHIFT_PERIODS = 1.5
INPUT_HEIGHT = 0.006

ABSORB_FREQUENCY = 5e4   # Hz: lambda = 96 mm, 38 balls per wavelength
ABSORB_HEIGHT = 0.4      # the absorbing column; the reference is twice as tall
ABSORB_PROBE = 0.15      # probe section height, 2.6 wavelengths below the top

LI_FREQUENCY = 15e3      # Hz, the paper's joint frequency
LI_HEIGHT = 1.45
LI_JOINT = 1.10          # the interface, rounded to the nearest row boundary
LI_OFFSET = 0.135        # reflected and transmitted sections, below and above the interface
LI_WINDOW_PRE = 100e-6   # the Ricker's full lead (1.5 / f)
LI_WINDOW = 400e-6       # holds the soft interface's tails (time constant Z / 2K = 53 us)

# The verdicts, shared by summary() and the report (pipeline/report.py).
EFFICIENCY_MIN = 0.99    # absorbing efficiency must exceed it (the paper: more than 99 %)
K_TOLERANCE = 0.03       # |K_T / K - 1| and |K_R / K - 1| at most
ENERGY_TOLERANCE = 0.01  # max |R|^2 + |T|^2 - 1 in the band, at most


def stiffness_label(spec):
    """File label of a K / (omega Z) value: 0.1 -> "K0p1"."""
    return "K" + f"{spec:g}".replace(".", "p")


def _lattice(config):
    """The study's rectangular packing, as a narrow column."""
    spec, pack = config["specimen"], config["packings"]["rectangular"]
    r = spec["radius_m"]
    return {"kind": "rectangular", "width_m": COLUMN_BALLS * 2 * r, "radius_m": r,
            "kn_N_per_m": spec["kn_N_per_m"], "ks_N_per_m": 0.0,
            "rho_ball_kg_m3": pack["rho_ball_kg_m3"], "friction": spec["friction"],
            "bond_normal_strength_N": spec["bond_normal_strength_N"],
            "bond_shear_strength_N": spec["bond_shear_strength_N"],
            "strip_depth_m": spec["strip_depth_m"],
            # the packing job refuses a wave timestep above the column's critical step
            "wave_dt_s": config["waves"]["dt_s"]}


def speeds(config):
    """(c_p, rho_continuum) of the column: the rectangular lattice's analytic values."""
    lat = _lattice(config)
    c_p, _ = study_params.analytic_speeds_m_s("rectangular", lat["kn_N_per_m"], 0.0,
                                              lat["rho_ball_kg_m3"])
    return c_p, lat["rho_ball_kg_m3"] * math.pi / 4


def joint_height(config):
    """The interface height: the row boundary nearest LI_JOINT (rows of 2r from the bottom)."""
    row = 2 * config["specimen"]["radius_m"]
    return round(LI_JOINT / row) * row


def cases(config):
    """Every column of the stage: two absorbing columns, the interface reference and one per K."""
    labels = [stiffness_label(s) for s in config["verification"]["stiffness_over_omega_Z"]]
    return ["absorb_short", "absorb_tall", "interface_none"] + [f"interface_{k}" for k in labels]


def interface_K(config, label):
    """Imposed K (Pa/m) of case interface_<label>: K / (omega Z) times omega Z at 15 kHz."""
    c_p, rho = speeds(config)
    spec = next(s for s in config["verification"]["stiffness_over_omega_Z"]
                if stiffness_label(s) == label)
    return spec * 2 * math.pi * LI_FREQUENCY * rho * c_p


def packing_params(config, case):
    p = _lattice(config)
    if case.startswith("absorb"):
        p["height_m"] = ABSORB_HEIGHT * (2 if case == "absorb_tall" else 1)
        return p
    p["height_m"] = LI_HEIGHT
    label = case.split("_", 1)[1]
    if label != "none":
        p["linear_interface"] = {"K_Pa_per_m": interface_K(config, label),
                                 "height_m": joint_height(config)}
    return p


def inject_params(config, case):
    c_p, _ = speeds(config)
    common = {"amplitude_m_s": AMPLITUDE, "shift_periods": SHIFT_PERIODS,
              "dt_s": config["waves"]["dt_s"], "probes_per_section": 5,
              "absorb_cp_m_s": c_p, "absorb_cs_m_s": c_p}  # ks = 0: c_p for the shear dashpot too
    if case.startswith("absorb"):
        f = ABSORB_FREQUENCY
        # the whole pulse reflected at the short column's top reaches the probe (3/f after the
        # source starts, half a period spare); the tall column's echo arrives 100 us later
        duration = 3.5 / f + (2 * ABSORB_HEIGHT - ABSORB_PROBE) / c_p
        return dict(common, frequency_Hz=f, duration_s=duration,
                    sections_m=[INPUT_HEIGHT, ABSORB_PROBE], record_every=1)
    h = joint_height(config)
    # the transmitted window's end, 20 us spare
    duration = (SHIFT_PERIODS / LI_FREQUENCY + (h + LI_OFFSET) / c_p - LI_WINDOW_PRE
                + LI_WINDOW + 20e-6)
    return dict(common, frequency_Hz=LI_FREQUENCY, duration_s=duration,
                sections_m=[INPUT_HEIGHT, h - LI_OFFSET, h + LI_OFFSET], record_every=10)


def reflection_params():
    return {"mode": "reflection", "section": 1}


def extract_params(config):
    c_p, _ = speeds(config)
    return {"mode": "joint", "input_section": 0, "reflected_section": 1, "transmitted_section": 2,
            "joint_height_m": joint_height(config), "c_p_m_s": c_p,
            "window_pre_s": LI_WINDOW_PRE, "window_length_s": LI_WINDOW, "taper": 0.05,
            "pad_factor": 4, "f_max_Hz": 100e3}


def fit_params(config):
    c_p, rho = speeds(config)
    return {"rho_kg_m3": rho, "c_p_m_s": c_p, "band_fraction": 0.1}


def _metric(result, name):
    return next(m["value"] for m in result["metrics"] if m["name"] == name)


def summary(config, reflection, ddts):
    """The verification table: the absorbing top's reflection, and per interface the imposed K,
    the fitted K_T and K_R, their errors and the worst energy error in the band."""
    rows = []
    for spec, ddt in zip(config["verification"]["stiffness_over_omega_Z"], ddts):
        K = interface_K(config, stiffness_label(spec))
        kt, kr = _metric(ddt, "K_T"), _metric(ddt, "K_R")
        rows.append({"K_over_omega_Z": spec, "K_Pa_per_m": K, "K_T_Pa_per_m": kt,
                     "K_R_Pa_per_m": kr, "error_T": kt / K - 1, "error_R": kr / K - 1,
                     "max_energy_error_band": _metric(ddt, "max_energy_error_band")})
    worst_k = max((max(abs(r["error_T"]), abs(r["error_R"])) for r in rows), default=None)
    worst_e = max((r["max_energy_error_band"] for r in rows), default=None)
    metrics = [{"name": "absorbing_efficiency", "value": 1 - reflection["reflection"], "unit": "1"}]
    if rows:
        metrics += [{"name": "interface_K_error_max", "value": worst_k, "unit": "1"},
                    {"name": "interface_energy_error_max", "value": worst_e, "unit": "1"}]
    return {"absorbing": {"reflection": reflection["reflection"],
                          "efficiency": 1 - reflection["reflection"],
                          "frequency_Hz": ABSORB_FREQUENCY,
                          "probe_below_top_m": ABSORB_HEIGHT - ABSORB_PROBE},
            "interfaces": rows, "metrics": metrics,
            "checks": {"absorbing_efficiency_above_99_percent":
                       1 - reflection["reflection"] > EFFICIENCY_MIN,
                       "interface_K_within_3_percent":
                       worst_k is not None and worst_k <= K_TOLERANCE,
                       "interface_energy_within_1_percent":
                       worst_e is not None and worst_e <= ENERGY_TOLERANCE}}
