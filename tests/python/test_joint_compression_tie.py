"""The config check of joint.compression (pipeline/joint_compression_check.py) and compress's own
parsing of the same limits (JointCompressParams::from_json) are two codes of one rule. Each case
here takes one limit to just beyond it and (but for one, see CASES) to exactly on it: the config
check must refuse the first and pass the second, and `compress`, given the parameters the
pipeline generates from the same config, must refuse the first naming its own key and pass the
second. So a limit changed in one code and not in the other fails here.

compress parses the compression before the joint: a joint section holding only an unknown key
stops every run right after the compression was accepted, so no run goes further, and a tiny
state file suffices.
"""
import copy
import json
import subprocess

import pytest
import yaml

import bpm_state
import study_params
from conftest import REPO

COMPRESS = REPO / "build" / "bin" / "compress"
PAPER = yaml.safe_load((REPO / "configs" / "paper.yaml").read_text())
MARKER = "key_that_stops_the_joint_section"
C = "compression."

# (config changes beyond the limit, config changes on it, compress's name of the key). On the
# limit stress_max = stress_min the study's wave stresses (1 to 120 MPa) would be refused first,
# so that case has no "on" side (None); the one above 1e10 has.
CASES = {
    "stress_max below stress_min": ({C + "stress_max_Pa": 4.0e5}, None, "stress_max_Pa"),
    "stress_max above 1e10": ({C + "stress_max_Pa": 1.1e10}, {C + "stress_max_Pa": 1.0e10},
                              "stress_max_Pa"),
    "a wave stress above stress_max": (
        {"stresses_Pa": [1e6, 5e6, 1.75e7, 2.5e7, 8e7, 1.2e8, 1.3e8]},
        {"stresses_Pa": [5e5, 1e6, 5e6, 1.75e7, 2.5e7, 8e7, 1.2e8]}, "required_Pa"),
    "a wave stress below stress_min": (
        {"stresses_Pa": [4e5, 1e6, 5e6, 1.75e7, 2.5e7, 8e7, 1.2e8]},
        {"stresses_Pa": [5e5, 1e6, 5e6, 1.75e7, 2.5e7, 8e7, 1.2e8]}, "required_Pa"),
    "probe stress above half stress_min": ({C + "probe_stress_Pa": 2.6e5},
                                           {C + "probe_stress_Pa": 2.5e5}, "probe_stress_Pa"),
    "required ratio above the ratio": ({C + "required_equilibrium_ratio": 1.1e-4},
                                       {C + "required_equilibrium_ratio": 1e-4},
                                       "required_equilibrium_ratio"),
    "required ratio below 1e-9": (
        {C + "required_equilibrium_ratio": 9e-10, C + "probe_equilibrium_ratio": 1e-10},
        {C + "required_equilibrium_ratio": 1e-9, C + "probe_equilibrium_ratio": 1e-10},
        "required_equilibrium_ratio"),
    "probe ratio above the required one": ({C + "probe_equilibrium_ratio": 1.1e-5},
                                           {C + "probe_equilibrium_ratio": 1e-5},
                                           "probe_equilibrium_ratio"),
    "probe ratio below 1e-10": ({C + "probe_equilibrium_ratio": 9e-11},
                                {C + "probe_equilibrium_ratio": 1e-10}, "probe_equilibrium_ratio"),
    "required balance above stress_max": ({C + "required_balance_Pa": 1.3e8},
                                          {C + "required_balance_Pa": 1.2e8},
                                          "required_balance_Pa"),
    "gauge band wider than the gauge": ({C + "gauge_band_half_width_m": 0.011},
                                        {C + "gauge_band_half_width_m": 0.01},
                                        "gauge_band_half_width_m"),
    "probe depth inside the gauge": ({C + "probe_depth_m": 0.019}, {C + "probe_depth_m": 0.02},
                                     "probe_depth_m"),
    "probe depth above 100 m": ({C + "probe_depth_m": 100.5}, {C + "probe_depth_m": 100.0},
                                "probe_depth_m"),
}


def joint_config(changes):
    config = copy.deepcopy(PAPER)
    for dotted, value in changes.items():
        node = config["joint"]
        *parents, last = dotted.split(".")
        for part in parents:
            node = node[part]
        node[last] = value
    return config


@pytest.fixture(scope="module")
def tiny_state(tmp_path_factory):
    """Two touching balls of the paper's rock: a state compress can load."""
    path = tmp_path_factory.mktemp("state") / "two_balls.bin"
    rock = {"law": "linear_bonded", "kn_N_per_m": 6.2e10, "ks_N_per_m": 2.48e10, "friction": 0.5,
            "bond_normal_strength_N": 1e30, "bond_shear_strength_N": 1e30}
    meta = {"groups": [], "laws": [rock], "model": {"kind": "test"}, "pair_rules": []}
    r, mass = 5e-4, 2.5e-3
    balls = {"x": [r, 3 * r], "y": [r, r], "theta": [0.0, 0.0], "vx": [0.0, 0.0],
             "vy": [0.0, 0.0], "omega": [0.0, 0.0], "radius": [r, r], "mass": [mass, mass],
             "inertia": [0.5 * mass * r * r] * 2, "groups": [0, 0], "id": [0, 1]}
    contacts = {"i": [0], "j": [1], "shear_force": [0.0], "bonded": [1], "law": [0]}
    bpm_state.write_state(path, meta, balls, contacts)
    return path


def run_compress(config, state, tmp_path):
    params = study_params.joint_compress_params(config)
    params["joint"] = {MARKER: 1}
    path = tmp_path / "params.json"
    path.write_text(json.dumps(params))
    result = subprocess.run([COMPRESS, "--params", path, "--state", state, "--out-dir",
                             tmp_path / "out"], capture_output=True, text=True, timeout=60)
    assert result.returncode != 0, "the joint section's unknown key must stop every run"
    return result.stderr


@pytest.mark.skipif(not COMPRESS.exists(), reason="build/bin/compress is absent")
@pytest.mark.parametrize("case", CASES)
def test_config_check_and_compress_draw_each_limit_alike(case, tiny_state, tmp_path):
    beyond, on, cpp_key = CASES[case]
    with pytest.raises(ValueError):
        study_params.check_consistency(joint_config(beyond))
    refusal = run_compress(joint_config(beyond), tiny_state, tmp_path)
    assert f"parameter '{cpp_key}" in refusal and MARKER not in refusal, refusal
    if on is None:
        return
    study_params.check_consistency(joint_config(on))
    passed = run_compress(joint_config(on), tiny_state, tmp_path)
    assert MARKER in passed, passed
