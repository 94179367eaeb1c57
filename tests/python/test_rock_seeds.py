"""The rock's realization scatter (`snakemake rock_seeds`, docs/genesis.md#realization-scatter):
the summary's statistics against numpy's, its refusals, and the target end to end on the quick
config, where the rebuilt rock must differ from the study's and its row must be the files' own
numbers."""
import json
import sqlite3

import numpy as np
import pytest

import rock_seeds
from conftest import NOTHING_TO_DO, REPO, run_snakemake

QUICK = REPO / "configs" / "quick.yaml"


def write_rock(folder, seed, e, nu, bonds):
    """A packing report and a uniaxial result with the numbers the summary reads."""
    folder.mkdir(parents=True)
    report = {"kind": "bpm", "n_particles": 3900 + seed, "n_bonds": bonds,
              "coordination_number": 2.0 * bonds / (3900 + seed),
              "porosity_vessel": 0.15 + 0.001 * seed, "metrics": []}
    result = {"metrics": [{"name": "E_secant_mean", "value": e, "unit": "Pa"},
                          {"name": "E_tangent_mean", "value": 1.01 * e, "unit": "Pa"},
                          {"name": "poisson_ratio", "value": nu, "unit": "1"}]}
    (folder / "report.json").write_text(json.dumps(report))
    (folder / "result.json").write_text(json.dumps(result))
    return [str(folder / "report.json"), str(folder / "result.json")]


def test_summary_gives_numpy_mean_and_sample_sd(tmp_path):
    rocks = [(3, 42.0e9, 0.219, 7900), (1, 41.0e9, 0.217, 7800), (2, 43.5e9, 0.221, 8000)]
    args = []
    for seed, e, nu, bonds in rocks:
        args += ["bpm", str(seed), *write_rock(tmp_path / f"s{seed}", seed, e, nu, bonds)]
    out_json, out_md = tmp_path / "summary.json", tmp_path / "summary.md"
    rock_seeds.main([str(out_json), str(out_md), *args])
    summary = json.loads(out_json.read_text())["bpm"]
    assert [r["seed"] for r in summary["rocks"]] == [1, 2, 3]
    for key, values in (("E_secant_Pa", [e for _, e, _, _ in rocks]),
                        ("poisson_ratio", [nu for _, _, nu, _ in rocks]),
                        ("n_bonds", [b for _, _, _, b in rocks])):
        stats = summary["stats"][key]
        assert stats["mean"] == pytest.approx(np.mean(values), rel=1e-14)
        assert stats["sd"] == pytest.approx(np.std(values, ddof=1), rel=1e-12)
    text = out_md.read_text()
    assert "| 2 | 3902 | 8000 |" in text
    assert f"{np.mean([41.0, 42.0, 43.5]):.2f} ± {np.std([41.0, 42.0, 43.5], ddof=1):.2f}" in text


@pytest.mark.parametrize("breakage, needle", [
    ("no_poisson", "'poisson_ratio' = None (allowed: a finite number)"),
    ("nan_modulus", "'E_secant_mean' = nan (allowed: a finite number)"),
    ("one_rock", "case bpm: one rock (seed 1) has no scatter; give at least two seeds"),
    ("seed_twice", "case bpm: seed given twice in [1, 1]"),
], ids=["no_poisson", "nan_modulus", "one_rock", "seed_twice"])
def test_summary_refuses_naming_the_file_and_writes_nothing(tmp_path, breakage, needle):
    first = write_rock(tmp_path / "s1", 1, 41.0e9, 0.217, 7800)
    second = write_rock(tmp_path / "s2", 2, 42.0e9, 0.219, 7900)
    result = json.loads(open(second[1]).read())
    if breakage == "no_poisson":
        result["metrics"] = result["metrics"][:2]
    if breakage == "nan_modulus":
        result["metrics"][0]["value"] = float("nan")
    open(second[1], "w").write(json.dumps(result))
    rows = {"one_rock": ["bpm", "1", *first],
            "seed_twice": ["bpm", "1", *first, "bpm", "1", *second]}.get(
        breakage, ["bpm", "1", *first, "bpm", "2", *second])
    out_json, out_md = tmp_path / "summary.json", tmp_path / "summary.md"
    with pytest.raises(SystemExit) as err:
        rock_seeds.main([str(out_json), str(out_md), *rows])
    message = str(err.value)
    assert "\n" not in message and needle in message
    if breakage in ("no_poisson", "nan_modulus"):
        assert message.startswith(f"rock_seeds: {second[1]}: ")
    assert not out_json.exists() and not out_md.exists()


def test_default_target_does_not_plan_the_rebuilt_rocks(tmp_path):
    plan = run_snakemake(tmp_path, "-n", "--cores", "2", "--configfile", QUICK)
    assert "rock_seed_packing" not in plan.stdout


def test_quick_rock_seeds_with_real_executables(tmp_path):
    run_snakemake(tmp_path, "rock_seeds", "--cores", "2", "--configfile", QUICK, timeout=900)
    root = tmp_path / "results" / "quick"
    summary = json.loads((root / "rock_seeds" / "summary.json").read_text())["bpm"]
    assert [r["seed"] for r in summary["rocks"]] == [1, 2]
    # each row is its own files' numbers, read here without the summary's code
    seed2 = root / "rock_seeds" / "bpm" / "seed2"
    files = [(root / "packing" / "bpm" / "report.json", root / "uniaxial" / "bpm" / "result.json"),
             (seed2 / "packing" / "report.json", seed2 / "uniaxial" / "result.json")]
    for row, (report_path, result_path) in zip(summary["rocks"], files):
        report = json.loads(report_path.read_text())
        metrics = {m["name"]: m["value"] for m in json.loads(result_path.read_text())["metrics"]}
        assert row["n_bonds"] == report["n_bonds"]
        assert row["porosity_vessel"] == report["porosity_vessel"]
        assert row["E_secant_Pa"] == metrics["E_secant_mean"]
        assert row["poisson_ratio"] == metrics["poisson_ratio"]
    params = json.loads((seed2 / "packing" / "params.json").read_text())
    own = json.loads((root / "packing" / "bpm" / "params.json").read_text())
    assert params == dict(own, seed=2)
    # another seed is another rock: other disks, so other bytes and another E
    own_state = (root / "packing" / "bpm" / "state.bin").read_bytes()
    assert (seed2 / "packing" / "state.bin").read_bytes() != own_state
    assert summary["rocks"][0]["E_secant_Pa"] != summary["rocks"][1]["E_secant_Pa"]
    assert summary["stats"]["E_secant_Pa"]["sd"] > 0.0
    con = sqlite3.connect(root / "rock_seeds" / "results.sqlite")
    runs = sorted(con.execute("SELECT stage, case_name FROM runs"))
    assert runs == [("packing", "bpm"), ("packing", "bpm/seed2"),
                    ("uniaxial", "bpm"), ("uniaxial", "bpm/seed2")]
    again = run_snakemake(tmp_path, "rock_seeds", "-n", "--cores", "2", "--configfile", QUICK)
    assert NOTHING_TO_DO in again.stdout
