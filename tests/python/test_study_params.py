"""Derived stage parameters: analytic lattice speeds, duration, labels."""
import math

import pytest
import yaml

import study_params
from conftest import REPO
from stage_runner import param_hash


@pytest.fixture
def config():
    return yaml.safe_load((REPO / "configs" / "paper.yaml").read_text())


@pytest.mark.parametrize("case, c_p_paper", [
    # Analytic long-wave speeds quoted in the reference notes (Sect. 2.10-2.13).
    ("rectangular", 4792.0), ("hexa_kn_ks", 6307.0), ("hexa_kn_2.5ks", 5815.0),
])
def test_analytic_p_speed_matches_paper(config, case, c_p_paper):
    p = study_params.packing_params(config, case)
    c_p, _ = study_params.analytic_speeds_m_s(p["kind"], p["kn_N_per_m"], p["ks_N_per_m"],
                                              p["rho_ball_kg_m3"])
    # the quoted speeds are rounded to whole m/s (+-0.5); 1 m/s allows that and
    # the densities' rounding in the config, and fails a formula 0.02 % off
    assert c_p == pytest.approx(c_p_paper, abs=1.0)


def test_shear_speed_of_hexagonal_lattice():
    # mu = sqrt(3)(kn+ks)/4 and lambda = sqrt(3)(kn-ks)/4: with ks = kn, lambda = 0 and c_s = c_p/sqrt(2).
    c_p, c_s = study_params.analytic_speeds_m_s("hexagonal", 6.2e10, 6.2e10, 2977.0)
    assert c_s == pytest.approx(c_p / math.sqrt(2))


def test_rectangular_without_shear_stiffness_absorbs_shear_at_c_p():
    c_p, c_s = study_params.analytic_speeds_m_s("rectangular", 6.2e10, 0.0, 3438.0)
    assert c_s == c_p


def test_packing_params_hold_every_executable_field(config):
    p = study_params.packing_params(config, "hexa_kn_2.5ks")
    assert p["ks_N_per_m"] == pytest.approx(6.2e10 / 2.5)
    assert set(p) == {"kind", "width_m", "height_m", "radius_m", "kn_N_per_m", "ks_N_per_m",
                      "rho_ball_kg_m3", "friction", "bond_normal_strength_N",
                      "bond_shear_strength_N", "strip_depth_m", "wave_dt_s"}
    assert p["wave_dt_s"] == config["waves"]["dt_s"]  # checked by the packing job


def test_inject_params_use_reported_speed_for_duration_and_boundary(config):
    static = study_params.inject_static_params(config, "hexa_kn_ks", 10000)
    p = study_params.inject_params(static, {"c_p_analytic_m_s": 6000.0})
    assert p["absorb_cp_m_s"] == 6000.0
    assert p["duration_s"] == pytest.approx(2 * 1.5 / 1e4 + 1.3 * 0.6 / 6000.0)
    assert p["sections_m"] == [0.006, 0.18, 0.30, 0.42, 0.45]
    assert (p["dt_s"], p["record_every"], p["amplitude_m_s"]) == (5e-8, 2, 8.8e-3)


def test_frequency_labels_round_trip(config):
    assert study_params.frequency_label(10000) == "10kHz"
    assert study_params.frequency_label(2500.0) == "2.5kHz"
    assert study_params.frequency_from_label(config, "40kHz") == 40000


def test_param_hash_ignores_key_order():
    assert param_hash({"a": 1, "b": [1, 2]}) == param_hash({"b": [1, 2], "a": 1})
    assert param_hash({"a": 1}) != param_hash({"a": 2})
