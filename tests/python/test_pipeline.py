"""The Snakemake pipeline end to end: with stand-in executables, then with the real build."""
import json
import re
import sqlite3

import pytest
import yaml

import study_params
from conftest import NOTHING_TO_DO, REPO, run_snakemake
from stage_runner import param_hash

QUICK = REPO / "configs" / "quick.yaml"
REAL_BIN = REPO / "build" / "bin"
QUICK_FREQS = yaml.safe_load(QUICK.read_text())["waves"]["frequencies_Hz"]


def planned_jobs(dry_run_output):
    """{rule: count} from the 'Job stats' table of a dry run."""
    table = dry_run_output.split("Job stats:", 1)[-1]
    return {m[1]: int(m[2]) for m in re.finditer(r"^(\w+)\s+(\d+)\s+\d+\s+\d+$", table, re.M)
            if m[1] != "total"}


# the rock stages a kind bpm packing adds: its calibration run (whose speed estimators count
# among the wave runs') and its uniaxial test (rock.smk)
BPM_STAGES = {"calibration_inject": 1, "calibration_waves": 1, "uniaxial": 1}


def check_study(workdir, n_cases=3, n_freqs=len(QUICK_FREQS), with_bpm=False, n_shear=2):
    """n_shear: the packings with shear springs, which the S runs of shear_resolution.smk add."""
    results = workdir / "results" / "quick"
    con = sqlite3.connect(results / "results.sqlite")
    stages = dict(con.execute("SELECT stage, COUNT(*) FROM runs GROUP BY stage"))
    # the joint chain (joint.smk) has its own joint_* stages, checked by the real-build test
    # and so has the verification (verification.smk)
    stages = {k: v for k, v in stages.items()
              if not k.startswith(("joint_", "verif"))}
    # plus one "resolution" summary per packing (resolution.smk) and the six speed estimators
    # of every wave run (speed_estimators.smk)
    expected = {"packing": n_cases, "inject": n_cases * n_freqs, "waves": n_cases * n_freqs,
                "resolution": n_cases, "speed_estimators": n_cases * n_freqs + with_bpm}
    if n_shear:
        expected.update({"inject_s": n_shear * n_freqs, "waves_s": n_shear * n_freqs,
                         "resolution_s": n_shear})
    assert stages == {**expected, **(BPM_STAGES if with_bpm else {})}
    assert con.execute("SELECT COUNT(*) FROM runs WHERE status != 'ok'").fetchone() == (0,)
    # one P speed per P run and the BPM's calibration run (the stand-ins name their S runs'
    # speeds c_p too, the real extract-waves c_s)
    speeds = con.execute("SELECT COUNT(*) FROM metrics JOIN runs USING (run_id) WHERE "
                         "name = 'c_p_peak' AND stage IN ('waves', 'calibration_waves')").fetchone()[0]
    assert speeds == n_cases * n_freqs + with_bpm
    figure = results / "figures" / "wave_speed_vs_frequency.png"
    assert figure.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"

    run_dir = results / "inject" / "hexa_kn_2.5ks" / study_params.frequency_label(QUICK_FREQS[0])
    run = json.loads((run_dir / "run.json").read_text())
    assert run["params"] == json.loads((run_dir / "params.json").read_text())
    assert run["param_hash"] == param_hash(run["params"])
    assert {"stage", "case", "git_rev", "wall_time_s", "status", "metrics"} <= set(run)
    assert (run_dir / "log").exists()
    return con


def test_quick_pipeline_with_stub_executables(tmp_path, stub_bin, write_yaml):
    # the stand-ins cover the lattice slice only: no compress, so no joint stages and no BPM
    # (its uniaxial test), and no verification (extract-waves modes joint and reflection, fit-ddt)
    stub = write_yaml("stub.yaml", {"bin_dir": str(stub_bin), "joint": {"enabled": False},
                                    "verification": {"enabled": False},
                                    "packings": {"bpm": {"enabled": False}}})
    run_snakemake(tmp_path, "--cores", "2", "--configfile", QUICK, stub)
    check_study(tmp_path)

    again = run_snakemake(tmp_path, "-n", "--cores", "2", "--configfile", QUICK, stub)
    assert NOTHING_TO_DO in again.stdout + again.stderr

    # Changing an extraction setting must re-run only extraction and what depends on it.
    changed = write_yaml("changed.yaml", {"waves": {"speed_sections": [1, 2]}})
    plan = run_snakemake(tmp_path, "-n", "--cores", "2", "--configfile", QUICK, stub, changed)
    assert planned_jobs(plan.stdout) == {"all": 1, "database": 1, "extract": 3 * len(QUICK_FREQS),
                                         "figure_wave_speed_vs_frequency": 1,
                                         "resolution_summary": 3, "resolution_tables": 1,
                                         "resolution_figure": 5, "report": 1,
                                         "speed_estimators": 3 * len(QUICK_FREQS),
                                         "speed_estimator_tables": 1,
                                         "figure_speed_estimators": 1,
                                         # the S runs' extraction reads the same settings
                                         "extract_s": 2 * len(QUICK_FREQS), "resolution_s": 2}

    # A specimen change re-runs everything downstream of the packings.
    taller = write_yaml("taller.yaml", {"specimen": {"height_m": 0.25}})
    plan = run_snakemake(tmp_path, "-n", "--cores", "2", "--configfile", QUICK, stub, taller)
    assert planned_jobs(plan.stdout)["packing"] == 3


def test_failing_executable_fails_the_job_and_keeps_its_log(tmp_path, stub_bin, write_yaml):
    (stub_bin / "packing").write_text("#!/bin/sh\necho 'error: params field kind' >&2\nexit 2\n")
    # the stand-ins cover the lattice slice only: no compress, so no joint stages and no BPM
    # (its uniaxial test), and no verification (extract-waves modes joint and reflection, fit-ddt)
    stub = write_yaml("stub.yaml", {"bin_dir": str(stub_bin), "joint": {"enabled": False},
                                    "verification": {"enabled": False},
                                    "packings": {"bpm": {"enabled": False}}})
    result = run_snakemake(tmp_path, "--cores", "1", "--configfile", QUICK, stub, check=False)
    assert result.returncode != 0
    logs = list((tmp_path / "results" / "quick" / "packing").glob("*/log"))
    assert logs and all("error: params field kind" in log.read_text() for log in logs)
    assert not list((tmp_path / "results").rglob("report.json"))
    assert not list((tmp_path / "results").rglob("run.json"))


@pytest.mark.skipif(not (REAL_BIN / "packing").exists(),
                    reason="build/bin/packing is absent: build the C++ executables first "
                           "(pipeline/bootstrap.sh)")
def test_quick_pipeline_with_real_executables(tmp_path):
    run_snakemake(tmp_path, "--cores", "2", "--configfile", QUICK, timeout=900)
    # the quick config runs the BPM's branch: four packings
    con = check_study(tmp_path, n_cases=4, with_bpm=True, n_shear=3)
    for (value,) in con.execute(
            "SELECT value FROM metrics WHERE name IN ('c_p_peak', 'c_p_xcorr', 'c_p_mean')"):
        assert 1000.0 < value < 10000.0, "implausible P-wave speed"
    # the quick config runs the joint chain too: one DDT fit per wave stress
    joint = yaml.safe_load(QUICK.read_text())["joint"]
    fits = con.execute("SELECT COUNT(*) FROM runs WHERE stage = 'joint_ddt'").fetchone()[0]
    assert fits == len(joint["stresses_Pa"])
    # and the S waves across it (joint_shear.smk): one K_s per wave stress, beside the probe's
    shear_dir = tmp_path / "results" / "quick" / "joint" / "shear"
    shear = json.loads((shear_dir / "summary" / "summary.json").read_text())
    assert [r["stress_Pa"] for r in shear["rows"]] == joint["stresses_Pa"]
    for r in shear["rows"]:
        assert r["K_s_T_Pa_per_m"] > 0 and r["K_s_inc_Pa_per_m"] > 0, r
        # the fit's shear impedance is rho times the c_s measured on that stress's intact run
        rho = json.loads((shear_dir / "inject" / r["label"] / "summary.json").read_text())[
            "rho_continuum_kg_m3"]
        assert r["Z_s_Pa_s_per_m"] == pytest.approx(rho * r["c_s_m_s"], rel=1e-12)
    # the verification stage: absorbing top and the DDT on linear interfaces pass
    summary = json.loads((tmp_path / "results" / "quick" / "verification" / "summary" /
                          "summary.json").read_text())
    assert summary["checks"] and all(summary["checks"].values()), summary["checks"]
    assert len(summary["interfaces"]) == 3
    again = run_snakemake(tmp_path, "-n", "--cores", "2", "--configfile", QUICK)
    assert NOTHING_TO_DO in again.stdout + again.stderr

    # A joint parameter re-runs only the joint stages from the one it feeds on, and what
    # reads the database: nothing of the packings, the resolution study or the verification.
    after_db = {"all", "database", "report", "figure_wave_speed_vs_frequency", "figure_joint",
                "figure_joint_static", "figure_joint_sections", "figure_joint_shear"}
    n = len(joint["stresses_Pa"])
    chain = ["joint_compress", "joint_inject", "joint_extract", "joint_fit"]
    for change, first in (({"cut": {"d_ki": 0.02}}, "joint_compress"),
                          ({"duration_height_factor": 1.0}, "joint_inject"),
                          ({"band_fraction": 0.2}, "joint_fit")):
        user = tmp_path / "change.yaml"
        user.write_text(yaml.safe_dump({"joint": change}))
        plan = planned_jobs(run_snakemake(tmp_path, "-n", "--cores", "2", "--configfile", QUICK,
                                          user).stdout)
        expected = {rule: 1 if rule == "joint_compress" else n for rule in chain[chain.index(first):]}
        # the frequency series' own runs (those not at the main frequency) follow the same chain
        series = joint["frequency_series"]
        m = len(series["stresses_Pa"]) * sum(f != joint["frequency_Hz"]
                                               for f in series["frequencies_Hz"])
        for rule in chain[max(1, chain.index(first)):]:
            expected[rule.replace("joint_", "joint_series_")] = m
        expected["joint_summary"] = 1
        # the S runs (joint_shear.smk) follow the P chain from the same states; their c_s
        # comes from their own intact run
        for rule in chain[max(1, chain.index(first)):]:
            expected[rule.replace("joint_", "joint_shear_")] = n
        if chain.index(first) <= chain.index("joint_inject"):
            expected["joint_shear_speed"] = n
        expected["joint_shear_summary"] = 1
        if chain.index(first) <= chain.index("joint_inject"):
            expected["joint_energy"] = 1  # the energy budget reads the wave records
        assert {k: v for k, v in plan.items() if k not in after_db} == expected, (change, plan)
