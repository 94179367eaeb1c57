"""The joint profile keys at the config stage: the schema's ranges and the width-dependent
checks of pipeline/joint_profile_check.py, each refusal naming its key."""
import copy

import pytest
import yaml
from snakemake.exceptions import WorkflowError
from snakemake.utils import validate

import study_params
from conftest import REPO

SCHEMA = str(REPO / "pipeline" / "schema" / "config.schema.yaml")
SINES = {"kind": "sines", "wavelengths_m": [0.045, 0.01], "amplitudes_m": [1e-3, 2e-4]}
SELF_AFFINE = {"kind": "self_affine", "hurst": 0.7, "rms_height_m": 5e-4,
               "longest_wavelength_m": 0.09, "shortest_wavelength_m": 0.002, "seed": 3}


def config_with(cut_keys):
    config = yaml.safe_load((REPO / "configs" / "paper.yaml").read_text())
    config["joint"]["cut"].update(copy.deepcopy(cut_keys))
    validate(config, SCHEMA)
    return config


@pytest.mark.parametrize("cut", [
    {"profile": SINES}, {"profile": SELF_AFFINE}, {"profile": {"kind": "flat"}},
    {"profile": SINES, "upper_offset_m": 0.005},
])
def test_valid_profiles_pass(cut):
    study_params.check_consistency(config_with(cut))


@pytest.mark.parametrize("profile, key", [
    ({**SELF_AFFINE, "hurst": 1.0}, "hurst"),
    ({**SELF_AFFINE, "hurst": 0.0}, "hurst"),
    ({**SINES, "amplitudes_m": [-1e-3, 0.0]}, "amplitudes_m"),
    ({"kind": "fractal"}, "kind"),
    ({**SINES, "wavelength_m": [0.01]}, "wavelength_m"),
])
def test_schema_refuses_bad_profile_values(profile, key):
    config = yaml.safe_load((REPO / "configs" / "paper.yaml").read_text())
    config["joint"]["cut"]["profile"] = profile
    with pytest.raises(WorkflowError) as caught:
        validate(config, SCHEMA)
    assert key in str(caught.value) + "".join(str(a) for a in caught.value.args)


def write_profile(tmp_path, rows):
    path = tmp_path / "profile.txt"
    path.write_text("# x_m z_m\n" + "".join(f"{x} {z}\n" for x, z in rows))
    return str(path)


@pytest.mark.parametrize("cut, fragment", [
    ({"profile": {**SINES, "wavelengths_m": [0.2, 0.01]}},
     "joint.cut.profile.wavelengths_m = 0.2 is outside the allowed range (each in (0, joint.width_m = 0.09]"),
    ({"profile": {**SELF_AFFINE, "longest_wavelength_m": 0.1}},
     "joint.cut.profile.longest_wavelength_m = 0.1"),
    ({"profile": {**SELF_AFFINE, "shortest_wavelength_m": 0.095, "longest_wavelength_m": 0.09}},
     "joint.cut.profile.shortest_wavelength_m = 0.095"),
    ({"profile": {**SINES, "amplitudes_m": [1e-3]}}, "joint.cut.profile.amplitudes_m has 1 values"),
    ({"profile": SINES, "upper_offset_m": 0.1}, "joint.cut.upper_offset_m = 0.1"),
    ({"upper_offset_m": 0.01}, "joint.cut.upper_offset_m shifts a joint.cut.profile"),
    ({"profile": {"kind": "self_affine", "hurst": 0.5}}, "joint.cut.profile.rms_height_m is required"),
])
def test_width_dependent_limits_name_the_key(cut, fragment):
    with pytest.raises(ValueError) as caught:
        study_params.check_consistency(config_with(cut))
    assert fragment in str(caught.value)


def test_profile_file_with_non_increasing_x_names_the_line(tmp_path):
    path = write_profile(tmp_path, [(0.0, 0.0), (0.03, 1e-4), (0.03, 2e-4), (0.09, 0.0)])
    with pytest.raises(ValueError, match=r"profile.txt:4: x = 0.03 does not increase strictly"):
        study_params.check_consistency(config_with({"profile": {"kind": "file", "path": path}}))


def test_profile_file_must_cover_the_width(tmp_path):
    path = write_profile(tmp_path, [(0.0, 0.0), (0.05, 1e-4)])
    with pytest.raises(ValueError, match=r"not the joint's width \[0, 0.09\]"):
        study_params.check_consistency(config_with({"profile": {"kind": "file", "path": path}}))


def test_a_good_profile_file_passes(tmp_path):
    path = write_profile(tmp_path, [(0.0, 0.0), (0.045, 1e-4), (0.09, 0.0)])
    study_params.check_consistency(config_with({"profile": {"kind": "file", "path": path}}))
