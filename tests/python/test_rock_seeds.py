"""The rock's realization scatter (`snakemake rock_seeds`, docs/genesis.md#realization-scatter):
the summary's statistics against numpy's, its refusals, and the target end to end on the quick
config, where the rebuilt rock must differ from the study's and its row must be the files' own
numbers."""
import json
import sqlite3

import numpy as np
import pytest

import yaml

import rock_seeds
import study_params
from conftest import NOTHING_TO_DO, REPO, run_snakemake

QUICK = REPO / "configs" / "quick.yaml"


def quick_frequencies():
    return yaml.safe_load(QUICK.read_text())["waves"]["frequencies_Hz"]


RADIUS = 6.4e-4  # m, the packings' mean radius here


def write_rock(folder, seed, e, nu, bonds, runs):
    """A packing report, a uniaxial result, and inject parameters and waves per (frequency,
    c_p xcorr, loss), with the keys the summaries read."""
    folder.mkdir(parents=True)
    report = {"kind": "bpm", "n_particles": 3900 + seed, "n_bonds": bonds,
              "coordination_number": 2.0 * bonds / (3900 + seed),
              "porosity_vessel": 0.15 + 0.001 * seed, "mean_radius_m": RADIUS, "metrics": []}
    result = {"metrics": [{"name": "E_secant_mean", "value": e, "unit": "Pa"},
                          {"name": "E_tangent_mean", "value": 1.01 * e, "unit": "Pa"},
                          {"name": "poisson_ratio", "value": nu, "unit": "1"}]}
    (folder / "report.json").write_text(json.dumps(report))
    (folder / "result.json").write_text(json.dumps(result))
    injects, waves_paths = [], []
    for f, c_p, loss in runs:
        inject = {"frequency_Hz": f, "absorb_cp_m_s": 4100.0}
        waves = {"frequency_Hz": f, "speed_xcorr_m_s": c_p, "speed_peak_m_s": c_p - 3.0,
                 "amplitude_ratio": [1.0, 0.99, 1.0 - loss], "peak_amplitude_m_s": [1.0, 0.99, 1.0 - loss],
                 "sections_m": [0.0, 0.1, 0.2], "segment_speeds_m_s": [c_p, c_p]}
        for kind, data, paths in (("inject", inject, injects), ("waves", waves, waves_paths)):
            path = folder / f"{kind}_{f:g}.json"
            path.write_text(json.dumps(data))
            paths.append(str(path))
    return [str(folder / "report.json"), str(folder / "result.json"), *injects, *waves_paths]


def crossing(c_mean, frequencies, losses, threshold):
    """lambda/d where the loss reaches the threshold, written out here: the first frequency
    above it and the one before, interpolated in (log lambda/d, loss)."""
    x = [c_mean / f / (2 * RADIUS) for f in frequencies]
    k = next(i for i, y in enumerate(losses) if y > threshold)
    w = (threshold - losses[k - 1]) / (losses[k] - losses[k - 1])
    return float(np.exp(np.log(x[k - 1]) + w * (np.log(x[k]) - np.log(x[k - 1]))))


def test_summary_gives_numpy_mean_and_sample_sd(tmp_path):
    # (seed, E, nu, bonds, c_p at 5, 20 and 200 kHz); losses 1, 3 and 9 %
    rocks = [(3, 42.0e9, 0.219, 7900, (4156.0, 4140.0, 4117.5)),
             (1, 41.0e9, 0.217, 7800, (4028.3, 4010.0, 3990.4)),
             (2, 43.5e9, 0.221, 8000, (4174.7, 4150.0, 4118.6))]
    frequencies, losses = (5000.0, 20000.0, 200000.0), (0.01, 0.03, 0.09)
    args = ["0.05", "3"]
    for seed, e, nu, bonds, c in rocks:
        runs = list(zip(frequencies, c, losses))[::-1]  # in any order
        args += ["bpm", str(seed), *write_rock(tmp_path / f"s{seed}", seed, e, nu, bonds, runs)]
    out_json, out_md = tmp_path / "summary.json", tmp_path / "summary.md"
    rock_seeds.main([str(out_json), str(out_md), *args])
    summary = json.loads(out_json.read_text())["bpm"]
    assert [r["seed"] for r in summary["rocks"]] == [1, 2, 3]
    assert summary["frequencies_Hz"] == list(frequencies)
    by_seed = sorted(rocks)
    expected = {"E_secant_Pa": [r[1] for r in by_seed], "poisson_ratio": [r[2] for r in by_seed],
                "n_bonds": [r[3] for r in by_seed],
                "c_p_xcorr_20kHz_m_s": [r[4][1] for r in by_seed],
                "c_p_mean_m_s": [np.mean(r[4]) for r in by_seed],
                "dispersion": [r[4][2] / r[4][0] - 1.0 for r in by_seed],
                "lambda_over_d_at_threshold": [crossing(np.mean(r[4]), frequencies, losses, 0.05)
                                               for r in by_seed]}
    for key, values in expected.items():
        assert [r[key] for r in summary["rocks"]] == pytest.approx(values, rel=1e-12)
        stats = summary["stats"][key]
        assert stats["mean"] == pytest.approx(np.mean(values), rel=1e-12)
        assert stats["sd"] == pytest.approx(np.std(values, ddof=1), rel=1e-10)
    text = out_md.read_text()
    assert "| 2 | 3902 | 8000 |" in text and "| -1.34 |" in text and "λ/d at 5 % loss" in text
    assert f"{np.mean([41.0, 42.0, 43.5]):.2f} ± {np.std([41.0, 42.0, 43.5], ddof=1):.2f}" in text


@pytest.mark.parametrize("breakage, needle", [
    ("no_poisson", "'poisson_ratio' = None (allowed: a finite number)"),
    ("nan_modulus", "'E_secant_mean' = nan (allowed: a finite number)"),
    ("one_rock", "case bpm: one rock (seed 1) has no scatter; give at least two seeds"),
    ("seed_twice", "case bpm: seed given twice in [1, 1]"),
    ("other_frequency", "case bpm: the rocks' waves are at the frequencies [[10000.0, 20000.0], "
                        "[10000.0, 40000.0]] Hz (allowed: one set, each once)"),
    ("no_crossing", "bpm seed 2 ("),
    ("waves_key_missing", "bpm seed 2: its P runs cannot be summarised (KeyError 'speed_xcorr_m_s'; "),
    ("nan_speed", "bpm seed 2, waves at 20kHz: 'c_p_xcorr_m_s' = nan (allowed: a finite number)"),
], ids=["no_poisson", "nan_modulus", "one_rock", "seed_twice", "other_frequency", "no_crossing",
        "waves_key_missing", "nan_speed"])
def test_summary_refuses_naming_the_file_and_writes_nothing(tmp_path, breakage, needle):
    first = write_rock(tmp_path / "s1", 1, 41.0e9, 0.217, 7800,
                       [(10000.0, 4066.0, 0.01), (20000.0, 4050.0, 0.2)])
    high = 40000.0 if breakage == "other_frequency" else 20000.0
    loss = 0.04 if breakage == "no_crossing" else 0.2
    second = write_rock(tmp_path / "s2", 2, 42.0e9, 0.219, 7900,
                        [(10000.0, 4173.0, 0.01), (high, 4150.0, loss)])
    result = json.loads(open(second[1]).read())
    if breakage == "no_poisson":
        result["metrics"] = result["metrics"][:2]
    if breakage == "nan_modulus":
        result["metrics"][0]["value"] = float("nan")
    open(second[1], "w").write(json.dumps(result))
    waves = json.loads(open(second[-1]).read())  # the highest frequency's
    if breakage == "waves_key_missing":
        del waves["speed_xcorr_m_s"]
    if breakage == "nan_speed":
        waves["speed_xcorr_m_s"] = waves["speed_peak_m_s"] = float("nan")
    open(second[-1], "w").write(json.dumps(waves))
    rows = {"one_rock": ["bpm", "1", *first],
            "seed_twice": ["bpm", "1", *first, "bpm", "1", *second]}.get(
        breakage, ["bpm", "1", *first, "bpm", "2", *second])
    out_json, out_md = tmp_path / "summary.json", tmp_path / "summary.md"
    with pytest.raises(SystemExit) as err:
        rock_seeds.main([str(out_json), str(out_md), "0.05", "2", *rows])
    message = str(err.value)
    assert "\n" not in message and needle in message
    if breakage in ("no_poisson", "nan_modulus"):
        assert message.startswith(f"rock_seeds: {second[1]}: ")
    if breakage == "no_crossing":
        assert ("lambda_over_d_at_threshold at the loss 0.05 is not defined: below threshold at "
                "every wavelength") in message
    assert not out_json.exists() and not out_md.exists()


@pytest.mark.parametrize("override, needle", [
    ({"rock_seeds": {"seeds": [1, 2]}},
     "rock_seeds.seeds = [1, 2]: holds 1, the seed of packings.bpm itself "
     "(allowed: seeds other than 1)"),
], ids=["own_seed"])
def test_cross_key_refusal_stops_the_target_only(tmp_path, write_yaml, override, needle):
    """Refused, in one line, before any job of `rock_seeds`; the main job, which does not read
    the key, still plans."""
    bad = write_yaml("bad.json", override)
    target = run_snakemake(tmp_path, "rock_seeds", "-n", "--cores", "1", "--configfile", QUICK,
                           bad, check=False)
    assert target.returncode == 1
    assert needle in target.stdout + target.stderr
    assert not (tmp_path / "results").exists()
    main = run_snakemake(tmp_path, "-n", "--cores", "1", "--configfile", QUICK, bad)
    assert "rule packing:" in main.stdout


def test_default_target_does_not_plan_the_rebuilt_rocks(tmp_path):
    plan = run_snakemake(tmp_path, "-n", "--cores", "2", "--configfile", QUICK)
    assert "rock_seed_packing" not in plan.stdout


def test_quick_rock_seeds_with_real_executables(tmp_path):
    run_snakemake(tmp_path, "rock_seeds", "--cores", "2", "--configfile", QUICK, timeout=900)
    root = tmp_path / "results" / "quick"
    summary = json.loads((root / "rock_seeds" / "summary.json").read_text())["bpm"]
    assert [r["seed"] for r in summary["rocks"]] == [1, 2]
    frequencies = [study_params.frequency_label(f) for f in quick_frequencies()]
    assert [study_params.frequency_label(f) for f in summary["frequencies_Hz"]] == frequencies
    # each row is its own files' numbers, read here without the summary's code
    seed2 = root / "rock_seeds" / "bpm" / "seed2"
    files = [(root / "packing" / "bpm", root / "uniaxial" / "bpm", root / "waves" / "bpm"),
             (seed2 / "packing", seed2 / "uniaxial", seed2 / "waves")]
    for row, (packing, uniaxial, waves_dir) in zip(summary["rocks"], files):
        report = json.loads((packing / "report.json").read_text())
        metrics = {m["name"]: m["value"]
                   for m in json.loads((uniaxial / "result.json").read_text())["metrics"]}
        assert row["n_bonds"] == report["n_bonds"]
        assert row["porosity_vessel"] == report["porosity_vessel"]
        assert row["E_secant_Pa"] == metrics["E_secant_mean"]
        assert row["poisson_ratio"] == metrics["poisson_ratio"]
        for f in frequencies:
            waves = json.loads((waves_dir / f / "waves.json").read_text())
            assert row[f"c_p_xcorr_{f}_m_s"] == waves["speed_xcorr_m_s"]
    # the study's own rock: the resolution study's summary of the same runs (its one job)
    run_snakemake(tmp_path, "results/quick/resolution/bpm/summary.json", "--cores", "1",
                  "--configfile", QUICK)
    own = json.loads((root / "resolution" / "bpm" / "summary.json").read_text())
    for key in ("c_p_mean_m_s", "dispersion", "lambda_over_d_at_threshold"):
        assert summary["rocks"][0][key] == own[key]
    # the rebuilt rock's P runs are the study's own runs, on the other rock
    for f in frequencies:
        own_inject = json.loads((root / "inject" / "bpm" / f / "params.json").read_text())
        assert json.loads((seed2 / "inject" / f / "params.json").read_text()) == own_inject
    params = json.loads((seed2 / "packing" / "params.json").read_text())
    own_params = json.loads((root / "packing" / "bpm" / "params.json").read_text())
    assert params == dict(own_params, seed=2)
    # another seed is another rock: other disks, so other bytes and another E
    own_state = (root / "packing" / "bpm" / "state.bin").read_bytes()
    assert (seed2 / "packing" / "state.bin").read_bytes() != own_state
    assert summary["rocks"][0]["E_secant_Pa"] != summary["rocks"][1]["E_secant_Pa"]
    assert summary["stats"]["E_secant_Pa"]["sd"] > 0.0
    con = sqlite3.connect(root / "rock_seeds" / "results.sqlite")
    runs = sorted(con.execute("SELECT stage, case_name FROM runs"))
    expected = [("packing", "bpm"), ("packing", "bpm/seed2"),
                ("uniaxial", "bpm"), ("uniaxial", "bpm/seed2")]
    expected += [(stage, case) for stage in ("inject", "waves") for f in frequencies
                 for case in (f"bpm/{f}", f"bpm/seed2/{f}")]
    assert runs == sorted(expected)
    again = run_snakemake(tmp_path, "rock_seeds", "-n", "--cores", "2", "--configfile", QUICK)
    assert NOTHING_TO_DO in again.stdout
