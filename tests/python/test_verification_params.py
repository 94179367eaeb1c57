"""The verification stage's parameters: imposed stiffness, windows and summary verdicts."""
import math

import pytest
import yaml

import verification_params as vp
from conftest import REPO


@pytest.fixture
def config():
    return yaml.safe_load((REPO / "configs" / "paper.yaml").read_text())


def test_imposed_stiffness_is_the_fraction_of_omega_z(config):
    c_p, rho = vp.speeds(config)
    spec = config["specimen"]
    # rectangular lattice: c = sqrt(4 kn / (pi rho)), continuum density rho pi / 4
    rho_ball = config["packings"]["rectangular"]["rho_ball_kg_m3"]
    assert c_p == pytest.approx(math.sqrt(4 * spec["kn_N_per_m"] / (math.pi * rho_ball)))
    assert rho == pytest.approx(rho_ball * math.pi / 4)
    omega_z = 2 * math.pi * vp.LI_FREQUENCY * rho * c_p
    for s in config["verification"]["stiffness_over_omega_Z"]:
        assert vp.interface_K(config, vp.stiffness_label(s)) == pytest.approx(s * omega_z)
    packing = vp.packing_params(config, "interface_K0p1")
    assert packing["linear_interface"]["K_Pa_per_m"] == pytest.approx(0.1 * omega_z)
    assert "linear_interface" not in vp.packing_params(config, "interface_none")


def test_interface_sits_on_a_row_boundary(config):
    row = 2 * config["specimen"]["radius_m"]
    h = vp.joint_height(config)
    assert abs(h - vp.LI_JOINT) <= row / 2
    assert h / row == pytest.approx(round(h / row))


def test_absorbing_record_ends_before_the_tall_columns_echo(config):
    c_p, _ = vp.speeds(config)
    short = vp.inject_params(config, "absorb_short")
    assert short == vp.inject_params(config, "absorb_tall")  # the same record, two columns
    tall_echo = (2 * (2 * vp.ABSORB_HEIGHT) - vp.ABSORB_PROBE) / c_p
    top_echo_end = 3.0 / vp.ABSORB_FREQUENCY + (2 * vp.ABSORB_HEIGHT - vp.ABSORB_PROBE) / c_p
    assert top_echo_end < short["duration_s"] < tall_echo
    assert vp.packing_params(config, "absorb_tall")["height_m"] == 2 * vp.ABSORB_HEIGHT


def test_summary_verdicts_follow_the_tolerances(config):
    def ddt(kt, kr, energy):
        return {"metrics": [{"name": "K_T", "value": kt}, {"name": "K_R", "value": kr},
                            {"name": "max_energy_error_band", "value": energy}]}
    ks = [vp.interface_K(config, vp.stiffness_label(s))
          for s in config["verification"]["stiffness_over_omega_Z"]]
    good = vp.summary(config, {"reflection": 0.002}, [ddt(k * 1.01, k * 0.98, 0.004) for k in ks])
    assert all(good["checks"].values())
    assert good["interfaces"][1]["error_R"] == pytest.approx(-0.02)
    bad = vp.summary(config, {"reflection": 0.02}, [ddt(k * 1.05, k, 0.02) for k in ks])
    assert not any(bad["checks"].values())
