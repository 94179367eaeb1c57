"""The roughness study's keys at the config stage (docs/roughness_study.md#bad-input): the
schema's range of H, and the width-dependent checks of pipeline/joint_profile_check.py, each
refusal one line naming its key; and the joints the study expands to."""
import copy

import pytest
import yaml
from snakemake.exceptions import WorkflowError
from snakemake.utils import validate

import roughness_params
import study_params
from conftest import REPO

SCHEMA = str(REPO / "pipeline" / "schema" / "config.schema.yaml")


def paper():
    return yaml.safe_load((REPO / "configs" / "paper.yaml").read_text())


def config_with(keys):
    config = paper()
    config["roughness"].update(copy.deepcopy(keys))
    validate(config, SCHEMA)
    return config


def test_paper_study_passes_and_expands_to_every_combination():
    config = config_with({})
    study_params.check_consistency(config)
    r = config["roughness"]
    labels = roughness_params.joint_labels(config)
    assert labels[0] == roughness_params.FLAT
    assert len(labels) == 1 + len(r["hurst"]) * len(r["upper_offsets_m"]) * len(r["seeds"])
    assert len(set(labels)) == len(labels)


@pytest.mark.parametrize("hurst", [0.0, 1.0, -0.2, 1.5])
def test_schema_refuses_hurst_outside_0_1(hurst):
    config = paper()
    config["roughness"]["hurst"] = [0.5, hurst]
    with pytest.raises(WorkflowError) as caught:
        validate(config, SCHEMA)
    assert "hurst" in str(caught.value) + "".join(str(a) for a in caught.value.args)


@pytest.mark.parametrize("keys, fragment", [
    ({"longest_wavelength_m": 0.2},
     "roughness.longest_wavelength_m = 0.2 is outside the allowed range ((0, joint.width_m = 0.09])"),
    ({"shortest_wavelength_m": 0.05, "longest_wavelength_m": 0.04},
     "roughness.shortest_wavelength_m = 0.05 is outside the allowed range (at most longest_wavelength_m = 0.04)"),
    ({"upper_offsets_m": [0.0, 0.1]},
     "roughness.upper_offsets_m = 0.1 is outside the allowed range (each in [-0.09, 0.09]"),
    ({"upper_offsets_m": [-0.095]}, "roughness.upper_offsets_m = -0.095"),
])
def test_width_dependent_limits_name_the_key(keys, fragment):
    with pytest.raises(ValueError) as caught:
        study_params.check_consistency(config_with(keys))
    assert fragment in str(caught.value)
    assert "\n" not in str(caught.value)


@pytest.mark.parametrize("keys, key", [
    ({"hurst": [0.5, 0.5]}, "roughness.hurst"),
    ({"upper_offsets_m": [0.002, 0.0020000001]}, "roughness.upper_offsets_m"),
    ({"seeds": [1, 2, 1]}, "roughness.seeds"),
])
def test_two_joints_with_one_label_are_refused(keys, key):
    with pytest.raises(ValueError) as caught:
        study_params.check_consistency(config_with(keys))
    assert str(caught.value).startswith(key) and "share the name" in str(caught.value)


def test_each_joint_gets_its_own_profile_and_the_shared_schedule():
    config = config_with({})
    flat = roughness_params.compress_params(config, roughness_params.FLAT)
    assert flat["joint"]["profile"] == {"kind": "flat"}
    assert "upper_offset_m" not in flat["joint"]
    label, h, o, s = roughness_params.rough_joints(config)[-1]
    rough = roughness_params.compress_params(config, label)
    assert rough["joint"]["profile"]["hurst"] == h and rough["joint"]["profile"]["seed"] == s
    assert rough["joint"]["upper_offset_m"] == o
    # one intact run serves every joint: the schedule must not depend on the joint
    assert rough["compression"] == flat["compression"]
    assert flat["compression"]["n_increments"] == config["roughness"]["n_increments"]


def test_the_study_balances_its_states_and_shortens_only_its_own_transitions():
    config = config_with({"required_balance_Pa": 500.0, "transition_steps_per_stage": 123,
                          "transition_decay_steps": 456})
    for label in roughness_params.joint_labels(config)[:2]:
        assert roughness_params.compress_params(config, label)["compression"][
            "required_balance_Pa"] == 500.0
    joint_chain = study_params.joint_inject_static(config, "25")
    for frequency in (None, 8000):
        study = roughness_params.inject_static(config, "25", frequency)
        expected = dict(joint_chain["transition"], steps_per_stage=123, decay_steps=456)
        assert study["transition"] == expected
        assert {k: v for k, v in study.items() if k not in ("transition", "frequency_Hz")} == \
            {k: v for k, v in joint_chain.items() if k not in ("transition", "frequency_Hz")}
    # the joint chain's own runs and compression keep their settings
    assert config["joint"]["transition"]["decay_steps"] != 456
    assert "required_balance_Pa" not in study_params.joint_compress_params(config)["compression"]
