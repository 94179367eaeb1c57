"""Bad-input catalogue, Python side: the config stage and the results-database tool.

Config: each row is refused by the checks the Snakefile runs before any job (the schema, then
study_params.check_consistency) with a message naming the key and the value; Snakemake turns
any such refusal into exit 1, which two rows check end to end. Sweeps: a study name that would
become a path outside results/ is refused by sweep.py with exit 2. Query tool: every statement
that would write is refused with exit 6, every export that would clobber a file with exit 8,
and the database's bytes stay as they were.
"""
import copy
import math
import os
import re
import subprocess
import sys

import pytest
import yaml
from snakemake.exceptions import WorkflowError
from snakemake.utils import validate

import bpmwave_db
import study_params
from conftest import REPO, run_snakemake
from test_bpmwave_db import build_db

SCHEMA = str(REPO / "pipeline" / "schema" / "config.schema.yaml")
PAPER = yaml.safe_load((REPO / "configs" / "paper.yaml").read_text())
HEXA = {"kind": "hexagonal", "ks_over_kn": 1.0, "rho_ball_kg_m3": 2977.0}


def top_row_critical_timestep(packing, top_row_springs):
    """The wave runs' critical step of a lattice of the paper config, by hand: its top row's
    balls run at half mass with top_row_springs springs each (hexagonal 4, rectangular 3: the
    rows below and beside), the stiffest per unit mass, dt = sqrt((m / 2) / (n (kn + ks)))
    with m = rho pi r^2 per metre. The second row lies below the 1 mm strip (rows are
    sqrt(3) r and 2 r apart), so it keeps its mass."""
    spec, pack = PAPER["specimen"], PAPER["packings"][packing]
    mass = pack["rho_ball_kg_m3"] * math.pi * spec["radius_m"] ** 2
    kn = spec["kn_N_per_m"]
    return math.sqrt(0.5 * mass / (top_row_springs * kn * (1.0 + pack["ks_over_kn"])))


def setting(dotted, value):
    """A change to the paper config: `dotted` set to value."""
    def change(config):
        *parents, last = dotted.split(".")
        node = config
        for part in parents:
            node = node[part]
        node[last] = value
    return change


def extra_case(name):
    return lambda config: config["packings"].update({name: dict(HEXA)})


def lattices_off_and_dt(dt):
    """Only the BPM runs waves, but the verification columns still do."""
    def change(config):
        for pack in config["packings"].values():
            if pack["kind"] != "bpm":
                pack["enabled"] = False
        config["waves"]["dt_s"] = dt
    return change


def refusal(change):
    """The one-line reason the Snakefile's checks give for the changed paper config."""
    config = copy.deepcopy(PAPER)
    change(config)
    try:
        validate(config, SCHEMA)
        study_params.check_consistency(config)
    except WorkflowError as err:
        # jsonschema's text: the reason on its second line, the key in "On instance['a']['b']:"
        text = str(err.args[0])
        where = re.search(r"^On instance(.*):$", text, re.M).group(1)
        key = ".".join(re.findall(r"\['([^']*)'\]", where))
        return f"{key}: {text.splitlines()[1].removeprefix('ValidationError: ')}"
    except ValueError as err:
        return str(err)
    raise AssertionError("the config was accepted")


CONFIG_CASES = [
    ("width_above_maximum", setting("specimen.width_m", 2.0),
     ["specimen.width_m: 2.0 is greater than the maximum of 1.0"]),
    ("dt_above_maximum", setting("waves.dt_s", 1.0), ["waves.dt_s: 1.0 is greater than the maximum of 1e-05"]),
    ("probes_below_minimum", setting("waves.probes_per_section", 0),
     ["waves.probes_per_section: 0 is less than the minimum of 1"]),
    ("negative_friction", setting("specimen.friction", -0.1), ["specimen.friction: -0.1 is less than the minimum of 0"]),
    ("wrong_type", setting("waves.record_every", "two"), ["waves.record_every: 'two' is not of type 'integer'"]),
    ("predictor_not_boolean", setting("uniaxial.load_predictor", "yes"),
     ["uniaxial.load_predictor: 'yes' is not of type 'boolean'"]),
    ("infinite_amplitude", setting("waves.amplitude_m_s", math.inf),
     ["waves.amplitude_m_s: inf is greater than the maximum of 10"]),
    ("minus_infinite_stiffness", setting("specimen.kn_N_per_m", -math.inf),
     ["specimen.kn_N_per_m: -inf is less than or equal to the minimum of 0"]),
    ("nan_timestep", setting("waves.dt_s", math.nan), ["waves.dt_s = nan is not a finite number"]),
    ("nan_in_a_list", setting("waves.sections_m", [0.004, math.nan, 0.3]),
     ["waves.sections_m[1] = nan is not a finite number"]),
    ("section_repeated", setting("waves.sections_m", [0.006, 0.18, 0.18, 0.42]),
     ["waves.sections_m = [0.006, 0.18, 0.18, 0.42] must be strictly ascending"]),
    ("nan_in_a_packing", setting("packings.hexa_kn_ks.rho_ball_kg_m3", math.nan),
     ["packings.hexa_kn_ks.rho_ball_kg_m3 = nan is not a finite number"]),
    ("name_with_separator", setting("name", "a/b"), ["name: 'a/b' does not match '^[A-Za-z0-9_-]+$'"]),
    ("name_dot_dot", setting("name", ".."), ["name: '..' does not match"]),
    ("name_climbing_out", setting("name", "../../tmp"), ["name: '../../tmp' does not match"]),
    ("case_name_with_separator", extra_case("a/b"), ["packings: 'a/b' does not match any of the regexes"]),
    ("case_name_dot_dot", extra_case(".."),
     ["packings: case name '..' is not allowed: it names a folder outside the study's"]),
    ("case_name_dot", extra_case("."), ["packings: case name '.' is not allowed"]),
    # the realization scatter's seeds (the schema; the cross-key checks: test_rock_seeds.py)
    ("rock_seed_negative", setting("rock_seeds.seeds", [-1]),
     ["rock_seeds.seeds: -1 is less than the minimum of 0"]),
    ("rock_seed_twice", setting("rock_seeds.seeds", [2, 2]),
     ["rock_seeds.seeds: [2, 2] has non-unique elements"]),
    ("rock_seeds_empty", setting("rock_seeds.seeds", []), ["rock_seeds.seeds: [] is too short"]),
    # a step the wave jobs would refuse, refused before they are scheduled (timestep_check.py)
    ("dt_above_lattice_critical", setting("waves.dt_s", 7e-8),
     ["waves.dt_s = 7e-08 s exceeds the critical wave timestep of packings.hexa_kn_ks "
      "(hexagonal)", f"(allowed range (0, {top_row_critical_timestep('hexa_kn_ks', 4):g}] s)"]),
    ("dt_above_verification_critical", lattices_off_and_dt(1.2e-7),
     ["waves.dt_s = 1.2e-07 s exceeds the critical wave timestep of the verification columns",
      f"(allowed range (0, {top_row_critical_timestep('rectangular', 3):g}] s)"]),
]


@pytest.mark.parametrize("change, needles", [c[1:] for c in CONFIG_CASES],
                         ids=[c[0] for c in CONFIG_CASES])
def test_config_is_refused_naming_key_and_value(change, needles):
    message = refusal(change)
    assert "\n" not in message
    for needle in needles:
        assert needle in message


@pytest.mark.parametrize("override, needle", [
    ({"waves": {"dt_s": math.nan}}, "waves.dt_s = nan is not a finite number"),
    ({"packings": {"..": HEXA}}, "packings: case name '..' is not allowed"),
    ({"waves": {"dt_s": 7e-8}}, "exceeds the critical wave timestep of packings.hexa_kn_ks"),
], ids=["nan", "case_dot_dot", "dt_above_critical"])
def test_snakemake_exits_1_before_any_job(tmp_path, stub_bin, override, needle):
    config = tmp_path / "bad.yaml"
    config.write_text(yaml.safe_dump({"bin_dir": str(stub_bin), **override}))
    result = run_snakemake(tmp_path, "-n", "--cores", "1", "--configfile", config, check=False)
    assert result.returncode == 1
    assert needle in result.stdout + result.stderr
    assert not (tmp_path / "results").exists()


@pytest.mark.parametrize("name", ["../escape", "a/b", "..", 5], ids=["climb", "slash", "dots", "int"])
def test_sweep_refuses_a_name_that_leaves_results(tmp_path, name):
    user = tmp_path / "sweep.yaml"
    user.write_text(yaml.safe_dump({"name": name, "sweep": {"waves.amplitude_m_s": [0.01]}}))
    result = subprocess.run([sys.executable, str(REPO / "pipeline" / "sweep.py"), str(user),
                             "-d", str(tmp_path / "work"), "-n"],
                            capture_output=True, text=True, timeout=120)
    assert result.returncode == 2
    assert result.stderr == (f"sweep: name {name!r} is not a study name "
                             "(allowed: [A-Za-z0-9_-]+, the schema's pattern)\n")
    assert not (tmp_path / "work").exists() and not (tmp_path / "escape").exists()


# ------------------------------------------------------------------- query tool

WRITES = [
    ("insert", "INSERT INTO runs (stage, case_name, params_json, param_hash, status)"
               " VALUES ('a', 'b', '{}', 'h', 'ok')", "INSERT runs"),
    ("update", "UPDATE metrics SET value = 0", "UPDATE metrics"),
    ("delete", "DELETE FROM runs", "DELETE runs"),
    ("attach", "ATTACH DATABASE 'other.sqlite' AS x", "ATTACH 'other.sqlite'"),
    ("vacuum", "VACUUM", "VACUUM"),
    ("vacuum_into", "VACUUM INTO 'copy.sqlite'", "ATTACH 'copy.sqlite'"),
    ("writing_pragma", "PRAGMA user_version = 3", "PRAGMA user_version = 3"),
    ("journal_pragma", "PRAGMA journal_mode = DELETE", "PRAGMA journal_mode = DELETE"),
    ("create_table", "CREATE TABLE t (x)", "changing the schema"),
    ("drop_table", "DROP TABLE metrics", "changing the schema"),
    ("alter_table", "ALTER TABLE runs ADD COLUMN y", "ALTER_TABLE main"),
    ("reindex", "REINDEX", "REINDEX metrics_by_name"),
    ("transaction", "BEGIN", "TRANSACTION BEGIN"),
]


@pytest.fixture
def db(tmp_path):
    return build_db(tmp_path)


def tool(capsys, *args):
    """Exit code and stderr of one in-process run of the tool."""
    with pytest.raises(SystemExit) as caught:
        bpmwave_db.main([*map(str, args)])
    return caught.value.code, capsys.readouterr().err


@pytest.mark.parametrize("sql, what", [w[1:] for w in WRITES], ids=[w[0] for w in WRITES])
def test_query_tool_refuses_writes(db, capsys, monkeypatch, sql, what):
    monkeypatch.chdir(db.parent)
    before = db.read_bytes()
    code, err = tool(capsys, "sql", "--db", db, sql)
    assert code == 6
    assert err == (f"bpmwave_db.py: error: {db}: statement refused: {what} is not allowed,"
                   " queries are read-only\n")
    assert db.read_bytes() == before
    assert sorted(os.listdir(db.parent)) == ["results.sqlite", "runs"]


def test_query_tool_exports_when_nothing_is_in_the_way(db, capsys):
    # the control of the rows below: the same export to a new file is written
    target = db.parent / "new.csv"
    bpmwave_db.main(["export", "--db", str(db), "--metric", "c_p_peak", "--csv", str(target)])
    assert capsys.readouterr().err == f"wrote 2 rows to {target}\n"
    assert len(target.read_text().splitlines()) == 3


EXPORTS = [
    ("existing_file", lambda db: db.parent / "old.csv", [], 8,
     "already exists; pass --force to replace it"),
    ("the_database", lambda db: db, [], 8, "is the database itself; refusing to write it"),
    ("the_database_forced", lambda db: db, ["--force"], 8, "is the database itself; refusing to write it"),
    ("a_link_to_the_database", lambda db: db.parent / "link.sqlite", ["--force"], 8,
     "is the database itself; refusing to write it"),
    ("a_directory", lambda db: db.parent / "runs", [], 4, "is a directory, not a file to write"),
]


@pytest.mark.parametrize("target, extra, code, reason", [e[1:] for e in EXPORTS],
                         ids=[e[0] for e in EXPORTS])
def test_query_tool_export_does_not_clobber(db, capsys, target, extra, code, reason):
    (db.parent / "old.csv").write_text("keep me\n")
    os.symlink(db, db.parent / "link.sqlite")
    before = {p.name: p.read_bytes() for p in db.parent.iterdir() if p.is_file()}
    path = target(db)
    got, err = tool(capsys, "export", "--db", db, "--metric", "c_p_peak", "--csv", path, *extra)
    assert got == code
    assert err == f"bpmwave_db.py: error: {path}: {reason}\n"
    assert {p.name: p.read_bytes() for p in db.parent.iterdir() if p.is_file()} == before
