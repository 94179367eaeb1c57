"""Every verdict rule of the report (pipeline/report.py, report_joint.py, report_rows.py),
table-driven: the judged quantity at its band's edge, just inside and just outside."""
import json

import pytest

import report
import report_joint
import verification_params as vp

E_PAPER, N_PAPER = 43.5e9, 34773


def waves(case, **metrics):
    return report.wave_rows({case: metrics})


def rock(packing=None, uniaxial=None, runs=None):
    return report.rock_rows({"bpm": packing or {}}, {"bpm": uniaxial or {}}, runs or {})


def verification(tmp_path, efficiency=0.999, error_T=0.0, error_R=0.0, energy=0.0):
    path = tmp_path / "summary.json"
    path.write_text(json.dumps({"absorbing": {"efficiency": efficiency}, "interfaces": [
        {"K_over_omega_Z": 1.0, "error_T": error_T, "error_R": error_R,
         "max_energy_error_band": energy}]}))
    return report.verification_rows(str(path))


def stress(**over):
    r = {"stress_Pa": 25e6, "paper_K_Pa_per_m": 600e9, "K_T_Pa_per_m": 600e9,
         "K_R_Pa_per_m": 600e9, "K_T_input_section_Pa_per_m": 600e9,
         "K_R_input_section_Pa_per_m": 600e9, "K_R_over_K_T": 1.0, "energy_norm_band": 1.0,
         "energy_norm_band_input_section": 1.0, "K_inc_Pa_per_m": 500e9,
         "K_T_over_static": 1.2, "K_R_over_static": 1.2}
    r.update(over)
    return report_joint.stress_rows(r)


def series(q, at_peak=1.0):
    return report_joint.series_rows({"frequency_series": [
        {"stress_Pa": 25e6, "frequency_Hz": f, "K_T_over_K_inc": q if f == 8e3 else 3.0,
         "K_R_over_K_inc": 1.0, "K_T_at_peak_over_K_inc": at_peak if f == 8e3 else 3.0,
         "K_T_at_peak_sensitivity": 26.0} for f in (8e3, 30e3)]})


def joint(tmp_path, compress=None, runs=None, wall=100.0, energy_sum=1.0):
    summary = tmp_path / "joint" / "summary" / "summary.json"
    summary.parent.mkdir(parents=True, exist_ok=True)
    summary.write_text(json.dumps({"rows": [], "checks": {}, "wave_series_wall_time_s": wall}))
    energy = tmp_path / "joint" / "energy" / "energy.json"
    energy.parent.mkdir(parents=True, exist_ok=True)
    energy.write_text(json.dumps({"rows": [{"stress_Pa": 80e6, "total": {
        "plane": 0.9, "non_planar": 0.05, "horizontal": 0.04, "sum": energy_sum}}]}))
    return report_joint.joint_rows(str(summary), {"bpm": compress or {}}, runs or {})


# (rule, rows of the judged quantity x, the row's name prefix, lower edge, upper edge,
#  edge included); None: no edge on that side
RULES = [
    ("c_p BPM ±5 % of the paper", lambda x, _: waves("bpm", c_p_mean=x), "c_p bpm",
     4191 * 0.95, 4191 * 1.05, True),
    ("c_p lattice ±1.5 % of analytic", lambda x, _: waves("rectangular", c_p_mean=x,
                                                           c_p_reference=4792.0),
     "c_p rectangular", 4792 * 0.985, 4792 * 1.015, True),
    ("BPM dispersion |d| <= 6 %", lambda x, _: waves("bpm", dispersion_fmin_fmax=x,
                                                      dispersion_f_min=5e3, dispersion_f_max=2e5),
     "dispersion bpm (", -0.06, 0.06, True),
    ("BPM dispersion sign: rises", lambda x, _: waves("bpm", dispersion_fmin_fmax=x,
                                                       dispersion_f_min=5e3, dispersion_f_max=2e5),
     "dispersion sign bpm", 0.0, None, False),
    ("lattice dispersion |d| <= 1.5 %", lambda x, _: waves(
        "hexa_kn_ks", dispersion_fmin_fmax=x, dispersion_f_min=5e3, dispersion_f_max=2e5),
     "dispersion hexa_kn_ks", -0.015, 0.015, True),
    ("λ/d ±25 %", lambda x, _: waves("hexa_kn_2.5ks", lambda_over_d_5pct=x),
     "λ/d at 5 % loss, hexa_kn_2.5ks", 42 * 0.75, 42 * 1.25, True),
    ("N ±2 %", lambda x, _: rock(packing={"n_particles": x}), "BPM particles N",
     N_PAPER * 0.98, N_PAPER * 1.02, True),
    ("vessel width ±0.1 %", lambda x, _: rock(packing={"vessel_width": x}),
     "BPM vessel width", 0.09 * 0.999, 0.09 * 1.001, True),
    ("vessel height ±0.1 %", lambda x, _: rock(packing={"vessel_height": x}),
     "BPM vessel height", 0.6 * 0.999, 0.6 * 1.001, True),
    ("porosity 14.3 ± 0.3 %", lambda x, _: rock(packing={"porosity_vessel": x}),
     "BPM porosity (vessel, %) | 15.9", None, None, True),  # placeholder, replaced below
    ("floaters <= 1 %", lambda x, _: rock(packing={"floater_fraction": x}), "BPM floaters",
     None, 0.01, True),
    ("E ±10 %", lambda x, _: rock(uniaxial={"E_tangent_mean": x, "E_tangent_sd": 0.0}),
     "E, tangent mean", E_PAPER * 0.9, E_PAPER * 1.1, True),
    ("E spread sd/mean <= 10 %", lambda x, _: rock(uniaxial={"E_tangent_mean": E_PAPER,
                                                             "E_tangent_sd": x * E_PAPER}),
     "E spread", None, 0.10, True),
    ("ν 0.2 ± 0.05", lambda x, _: rock(uniaxial={"poisson_ratio": x}), "ν", 0.15, 0.25, True),
    ("genesis wall time < 300 s", lambda x, _: rock(runs={("packing", "bpm"): x}),
     "genesis wall time", None, 300.0, False),
    ("uniaxial wall time < 300 s", lambda x, _: rock(runs={("uniaxial", "bpm"): x}),
     "uniaxial test wall time", None, 300.0, False),
    ("absorbing efficiency > 99 %", lambda x, t: verification(t, efficiency=x),
     "absorbing efficiency", vp.EFFICIENCY_MIN, None, False),
    ("interface K_T error", lambda x, t: verification(t, error_T=x), "linear interface K = 1 ωZ: K_T",
     -vp.K_TOLERANCE, vp.K_TOLERANCE, True),
    ("interface K_R error", lambda x, t: verification(t, error_R=x), "linear interface K = 1 ωZ: K_R",
     -vp.K_TOLERANCE, vp.K_TOLERANCE, True),
    ("interface energy error", lambda x, t: verification(t, energy=x),
     "linear interface K = 1 ωZ: max", None, vp.ENERGY_TOLERANCE, True),
    ("K_T same order as the paper", lambda x, _: stress(K_T_Pa_per_m=x),
     "K_T at 25 MPa, corrected", 200e9, 1800e9, True),
    ("K_R same order as the paper", lambda x, _: stress(K_R_Pa_per_m=x),
     "K_R at 25 MPa, corrected", 200e9, 1800e9, True),
    ("K_R / K_T ±10 %", lambda x, _: stress(K_R_over_K_T=x), "K_R / K_T at", 0.9, 1.1, True),
    ("√(R²+T²) ±2 %", lambda x, _: stress(energy_norm_band=x), "√(R²+T²) at 25 MPa, corrected",
     0.98, 1.02, True),
    ("dynamic / static > 1", lambda x, _: stress(K_T_over_static=x),
     "dynamic / static (K_T", 1.0, None, False),
    ("K_T / K_inc at the lowest frequency ±15 %", lambda x, _: series(x),
     "K_T / K_inc at the lowest", 0.85, 1.15, True),
    ("K_T at the peak bin / K_inc at the lowest frequency ±15 %",
     lambda x, _: series(1.0, at_peak=x), "K_T at the input's spectral peak alone", 0.85, 1.15,
     True),
    ("energy budget sum ±2 %", lambda x, t: joint(t, energy_sum=x), "energy budget at",
     0.98, 1.02, True),
    ("stiffness rise >= 10×", lambda x, t: joint(t, compress={"stiffness_rise_1_120MPa": x}),
     "static tangent stiffness rise", 10.0, None, True),
    ("compression points >= 30", lambda x, t: joint(t, compress={"compression_points": x}),
     "compression points", 30.0, None, True),
    ("joint compression wall time < 600 s",
     lambda x, t: joint(t, runs={("joint_compress", "bpm"): x}), "joint compression wall time",
     None, 600.0, False),
    ("wave series wall time < 300 s", lambda x, t: joint(t, wall=x), "six-stress wave series",
     None, 300.0, False),
]
# porosity in %: two rules on the same value, each with its own row
RULES[9] = ("porosity 14.3 ± 0.3 %", lambda x, _: [r for r in rock(packing={"porosity_vessel": x})
                                                    if r["paper"] == "14.3 %"],
            "BPM porosity (vessel, %)", 0.140, 0.146, True)
RULES.append(("porosity in 14–16 %", lambda x, _: [r for r in rock(packing={"porosity_vessel": x})
                                                    if r["paper"].startswith("14–16")],
              "BPM porosity (vessel, %)", 0.14, 0.16, True))


def verdict(rows, prefix):
    found = [r for r in rows if r["name"].startswith(prefix)]
    assert len(found) == 1, (prefix, [r["name"] for r in rows])
    return found[0]["verdict"]


def cases():
    for rule, make, prefix, lo, hi, inclusive in RULES:
        for edge, inward in ((lo, 1.0), (hi, -1.0)):
            if edge is None:
                continue
            # a step well above round-off and well below any band's width
            step = 1e-6 * max(abs(edge), 1e-3)
            yield pytest.param(make, prefix, edge, "pass" if inclusive else "FAIL",
                               id=f"{rule}: at {edge:g}")
            yield pytest.param(make, prefix, edge + inward * step, "pass",
                               id=f"{rule}: just inside {edge:g}")
            yield pytest.param(make, prefix, edge - inward * step, "FAIL",
                               id=f"{rule}: just outside {edge:g}")


@pytest.mark.parametrize("make, prefix, value, expected", list(cases()))
def test_verdict_at_the_edges(tmp_path, make, prefix, value, expected):
    assert verdict(make(value, tmp_path), prefix) == expected


def test_every_rule_has_an_edge():
    assert all(lo is not None or hi is not None for _, _, _, lo, hi, _ in RULES)
    assert len(list(cases())) >= 3 * len(RULES)


def test_rules_not_judged_below_5_MPa_or_when_not_run():
    # K_R/K_T and the energy norm are judged only from 5 MPa; a missing value is "–"
    assert verdict(stress(stress_Pa=1e6, K_R_over_K_T=2.0), "K_R / K_T at") == "–"
    assert verdict(stress(stress_Pa=1e6, energy_norm_band=0.5), "√(R²+T²) at 1 MPa, corr") == "–"
    assert verdict(stress(energy_norm_band_input_section=0.5), "√(R²+T²) at 25 MPa, input") == "–"
    assert verdict(rock(), "E, tangent mean") == "–"
    assert verdict(waves("bpm"), "c_p bpm") == "–"


def test_the_packing_needing_most_particles_must_be_the_bpm():
    lods = {"bpm": 82.0, "rectangular": 24.0, "hexa_kn_ks": 31.0, "hexa_kn_2.5ks": 42.0}
    res = {case: {"lambda_over_d_5pct": v} for case, v in lods.items()}
    assert verdict(report.wave_rows(res), "packing needing the most") == "pass"
    res["hexa_kn_ks"]["lambda_over_d_5pct"] = 83.0
    assert verdict(report.wave_rows(res), "packing needing the most") == "FAIL"
