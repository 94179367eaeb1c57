"""Config validation: bad keys, types and ranges are rejected with the key named."""
import copy
import pathlib

import pytest
import yaml
from snakemake.exceptions import WorkflowError
from snakemake.utils import update_config, validate

import study_params
from conftest import REPO, run_snakemake

SCHEMA = str(REPO / "pipeline" / "schema" / "config.schema.yaml")


def paper_config():
    return yaml.safe_load((REPO / "configs" / "paper.yaml").read_text())


def rejection_message(config):
    with pytest.raises(WorkflowError) as caught:
        validate(config, SCHEMA)
    # WorkflowError keeps the jsonschema error, whose text names the path and key.
    return str(caught.value) + "".join(str(arg) for arg in caught.value.args)


def test_paper_and_quick_configs_are_valid():
    validate(paper_config(), SCHEMA)
    quick = paper_config()
    # key by key, as snakemake --configfile merges it
    update_config(quick, yaml.safe_load((REPO / "configs" / "quick.yaml").read_text()))
    validate(quick, SCHEMA)


def resolved(node, folder):
    """node with its `$ref` (a section file beside the one that names it) read in; the keys
    written beside the `$ref` (its default) are kept. Returns the node and its folder."""
    if "$ref" not in node:
        return node, folder
    target = folder / node["$ref"]
    section = yaml.safe_load(target.read_text())
    assert "$schema" not in section, f"{target.name} has a $schema key (config.schema.yaml's note)"
    merged = {**section, **{k: v for k, v in node.items() if k != "$ref"}}
    return merged, target.parent


# what a key's definition may hold: JSON Schema's words this schema uses, and its own
# documentation words (unit, no_default_reason)
SCHEMA_WORDS = {"description", "type", "default", "minimum", "maximum", "exclusiveMinimum",
                "exclusiveMaximum", "enum", "items", "minItems", "minProperties", "maxItems",
                "uniqueItems", "properties", "patternProperties", "additionalProperties",
                "required", "oneOf", "anyOf", "allOf", "not", "const", "pattern", "minLength",
                "maxLength", "$ref", "unit", "no_default_reason", "examples"}


def test_schema_documents_every_key():
    schema = yaml.safe_load(open(SCHEMA))
    seen = []

    def walk(node, path, folder):
        node, folder = resolved(node, folder)
        for key, sub in node.get("properties", {}).items():
            sub, sub_folder = resolved(sub, folder)
            seen.append(key)
            where = f"{path}.{key}".lstrip(".")
            assert "description" in sub, f"{where} has no description"
            # a key of the definition that no validator reads is a typo or a description
            # broken across lines ("in periods.: null"), which YAML reads as a key
            stray = set(sub) - SCHEMA_WORDS
            assert not stray, f"{where} has keys no validator reads: {sorted(stray)}"
            # a key may go without a default only if the schema says why
            assert "default" in sub or "no_default_reason" in sub, f"{where} has no default"
            if sub.get("type") in ("number", "integer"):
                assert "unit" in sub, f"{where} has no unit"
                assert {"minimum", "exclusiveMinimum"} & set(sub), f"{where} has no lower bound"
                assert "maximum" in sub, f"{where} has no upper bound"
            if sub.get("type") == "object":
                assert sub.get("additionalProperties") is False, f"{where} accepts any key"
            walk(sub, where, sub_folder)
        for sub in node.get("patternProperties", {}).values():
            walk(sub, path + ".<case>", folder)
    walk(schema, "", pathlib.Path(SCHEMA).parent)
    # the walk reached the section files: keys of the joint's cut, compression and transition
    assert {"friction", "stress_max_Pa", "mass_scale_start", "seeds"} <= set(seen)


def reachable_defaults(node, folder, path, inherited, file):
    """(path, value, file) of every key the validator fills in on an empty study: a key with a
    default, below parents that all have one; file: the schema file that defines the key.
    inherited: the nearest parent default that names the key wins, as the validator fills the
    parent first."""
    if "$ref" in node:
        file = node["$ref"]
    node, folder = resolved(node, folder)
    for key, sub in node.get("properties", {}).items():
        sub_file = sub.get("$ref", file)
        sub, sub_folder = resolved(sub, folder)
        if "default" not in sub:
            continue
        value = inherited[key] if isinstance(inherited, dict) and key in inherited else sub["default"]
        yield path + (key,), value, file
        if isinstance(value, dict):
            yield from reachable_defaults(sub, sub_folder, path + (key,), value, sub_file)


def test_every_default_reaches_the_config():
    config = {"name": "paper"}
    validate(config, SCHEMA)
    schema = yaml.safe_load(open(SCHEMA))
    files = set()
    for path, value, file in reachable_defaults(schema, pathlib.Path(SCHEMA).parent, (), None,
                                                "config.schema.yaml"):
        got = config
        for key in path:
            assert key in got, f"{'.'.join(path)}: its default was not filled in"
            got = got[key]
        if not isinstance(value, dict):
            assert got == value, f"{'.'.join(path)}: {got!r}, default {value!r}"
            files.add(file)
    # every section file but packings (its cases are patternProperties) filled in its own keys
    sections = {p.name for p in pathlib.Path(SCHEMA).parent.glob("*.schema.yaml")}
    assert files == sections - {"packings.schema.yaml"}


def test_defaults_fill_missing_keys():
    config = {"name": "paper"}
    validate(config, SCHEMA)
    assert config["waves"]["dt_s"] == 5e-8
    assert config["specimen"]["kn_N_per_m"] == 6.2e10
    assert set(config["packings"]) == {"rectangular", "hexa_kn_ks", "hexa_kn_2.5ks"}


def test_misspelt_key_is_rejected():
    config = paper_config()
    config["specimen"]["widht_m"] = config["specimen"].pop("width_m")
    assert "widht_m" in rejection_message(config)


def test_misspelt_packing_key_is_rejected():
    config = paper_config()
    config["packings"]["hexa_kn_ks"]["rho_kg_m3"] = 2977.0
    assert "rho_kg_m3" in rejection_message(config)


def test_wrong_type_is_rejected():
    config = paper_config()
    config["waves"]["record_every"] = "two"
    message = rejection_message(config)
    assert "record_every" in message and "integer" in message


def test_out_of_range_value_is_rejected():
    config = paper_config()
    config["waves"]["dt_s"] = 1.0
    message = rejection_message(config)
    assert "dt_s" in message and "maximum" in message


def test_unknown_packing_kind_is_rejected():
    config = paper_config()
    config["packings"]["rectangular"]["kind"] = "square"
    assert "kind" in rejection_message(config)


def set_key(config, path, value):
    node = config
    for key in path[:-1]:
        node = node.setdefault(key, {})
    node[path[-1]] = value


def consistency_refusal(path, value):
    """The cross-key check's message for the paper config with `path` set to `value`."""
    config = paper_config()
    set_key(config, path, value)
    with pytest.raises(ValueError) as caught:
        study_params.check_consistency(config)
    return str(caught.value)


# Values named alike would share a state file or a run folder (pipeline/label_check.py).
@pytest.mark.parametrize("path, value, named", [
    (("joint", "stresses_Pa"), [1.0e6, 1.004e6, 5.0e6, 2.5e7, 1.2e8],
     "joint.stresses_Pa = [1000000.0, 1004000.0, 5000000.0, 25000000.0, 120000000.0]: "
     "1e+06 and 1.004e+06 share the name 1MPa"),
    (("joint", "stresses_Pa"), [5.0e6, 5.0e6, 2.5e7, 1.2e8], "5e+06 and 5e+06 share the name 5MPa"),
    (("joint", "compression", "required_Pa"), [2.5004e7],
     "joint.compression.required_Pa (with joint.stresses_Pa)"),
    (("waves", "frequencies_Hz"), [5000, 10000, 10000.001], "share the name 10kHz"),
    (("joint", "frequency_series", "frequencies_Hz"), [8000, 15000, 15000.0001],
     "joint.frequency_series.frequencies_Hz"),
])
def test_values_with_one_file_name_are_refused(path, value, named):
    message = consistency_refusal(path, value)
    assert named in message and "allowed: values whose names differ" in message


# Limits between the joint compression's keys, refused in the config's terms before any rule
# runs (pipeline/joint_compression_check.py); compress would refuse them only in its job.
@pytest.mark.parametrize("path, value, named", [
    (("joint", "compression", "stress_max_Pa"), 4.0e5,
     "joint.compression.stress_max_Pa = 400000 is outside the allowed range "
     "[stress_min_Pa = 500000"),
    (("joint", "stresses_Pa"), [1.0e6, 5.0e6, 1.75e7, 2.5e7, 8.0e7, 1.2e8, 2.0e8],
     "joint.stresses_Pa = 2e+08 is outside the allowed range [compression.stress_min_Pa = 500000, "
     "compression.stress_max_Pa = 1.2e+08]"),
    (("joint", "compression", "probe_stress_Pa"), 4.0e5,
     "half of compression.stress_min_Pa = 250000"),
    (("joint", "compression", "required_equilibrium_ratio"), 1.0e-3,
     "joint.compression.required_equilibrium_ratio = 0.001"),
    (("joint", "compression", "probe_equilibrium_ratio"), 1.0e-4,
     "compression.required_equilibrium_ratio = 1e-05]"),
    (("joint", "compression", "gauge_band_half_width_m"), 0.02,
     "compression.gauge_half_length_m = 0.01]"),
    (("joint", "compression", "probe_depth_m"), 0.015,
     "[twice compression.gauge_half_length_m = 0.02"),
])
def test_joint_compression_limits_are_checked_before_any_job(path, value, named):
    assert named in consistency_refusal(path, value)


def test_a_wave_stress_may_also_be_required():
    config = paper_config()
    set_key(config, ("joint", "compression", "required_Pa"), [config["joint"]["stresses_Pa"][0]])
    study_params.check_consistency(config)


def test_cross_key_checks_name_the_key():
    config = paper_config()
    config["waves"]["speed_sections"] = [1, 7]
    with pytest.raises(ValueError, match="speed_sections"):
        study_params.check_consistency(config)
    config = paper_config()
    config["waves"]["sections_m"] = [0.006, 0.18, 0.30, 0.42, 0.7]
    with pytest.raises(ValueError, match="sections_m"):
        study_params.check_consistency(config)


@pytest.mark.parametrize("override, key", [
    ({"waves": {"frequencys_Hz": [1000]}}, "frequencys_Hz"),
    ({"specimen": {"radius_m": "big"}}, "radius_m"),
    ({"waves": {"probes_per_section": 0}}, "probes_per_section"),
])
def test_snakemake_refuses_bad_config_before_any_job(tmp_path, write_yaml, stub_bin, override,
                                                     key):
    bad = write_yaml("bad.yaml", {"bin_dir": str(stub_bin), **override})
    result = run_snakemake(tmp_path, "-n", "--cores", "1", "--configfile", bad, check=False)
    assert result.returncode != 0
    output = result.stdout + result.stderr
    assert "Error validating config file" in output and key in output
    assert not (tmp_path / "results").exists()


def test_user_override_merges_over_paper_defaults():
    config = paper_config()
    override = {"waves": {"frequencies_Hz": [15000]}}
    from snakemake.utils import update_config
    update_config(config, override)
    validate(config, SCHEMA)
    assert config["waves"]["frequencies_Hz"] == [15000]
    assert config["waves"]["dt_s"] == 5e-8


@pytest.mark.parametrize("genesis, key, other", [("radius_scaling", "initial_porosity", "porosity"),
                                                 ("vessel_servo", "porosity", "initial_porosity")])
def test_bpm_takes_only_its_genesis_methods_porosity(genesis, key, other):
    config = paper_config()
    bpm = config["packings"]["bpm"]
    bpm.pop("initial_porosity")
    bpm.update({"genesis": genesis, key: 0.1})
    validate(config, SCHEMA)
    study_params.check_consistency(config)
    assert study_params.packing_params(config, "bpm")[key] == 0.1
    assert other not in study_params.packing_params(config, "bpm")
    bpm[other] = 0.1  # the other method's key would be ignored: refused by name
    with pytest.raises(ValueError, match=rf"packings\.bpm\.{other} is a key of genesis"):
        study_params.check_consistency(config)
    del bpm[other], bpm[key]  # and the method's own key is required
    with pytest.raises(ValueError, match=rf"packings\.bpm\.{key} is required"):
        study_params.check_consistency(config)
