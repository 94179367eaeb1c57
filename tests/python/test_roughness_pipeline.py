"""The roughness study end to end on the quick config (`snakemake roughness`,
docs/roughness_study.md): every joint is a run in its own database, the two figures and the
report are written, the shared intact run is the flat joint's, and the study is not part of
the default target."""
import json
import sqlite3

import yaml

import numpy as np

import bpm_traces
import roughness_params
from conftest import NOTHING_TO_DO, REPO, run_snakemake

QUICK = REPO / "configs" / "quick.yaml"


def quick_config():
    paper = yaml.safe_load((REPO / "configs" / "paper.yaml").read_text())
    quick = yaml.safe_load(QUICK.read_text())
    for key, value in quick.items():
        if isinstance(value, dict) and isinstance(paper.get(key), dict):
            paper[key].update(value)
        else:
            paper[key] = value
    return paper


def metric(summary, name):
    return next(m["value"] for m in summary["metrics"] if m["name"] == name)


def test_default_target_does_not_plan_the_roughness_study(tmp_path):
    plan = run_snakemake(tmp_path, "-n", "--cores", "2", "--configfile", QUICK)
    assert "roughness_compress" not in plan.stdout


def test_quick_roughness_study_with_real_executables(tmp_path):
    run_snakemake(tmp_path, "roughness", "--cores", "2", "--configfile", QUICK, timeout=900)
    root = tmp_path / "results" / "quick" / "roughness"
    labels = roughness_params.joint_labels(quick_config())
    con = sqlite3.connect(root / "results.sqlite")
    cases = sorted(c for (c,) in con.execute("SELECT case_name FROM runs WHERE stage = 'roughness_joint'"))
    assert cases == sorted(labels)
    for name in ("roughness_bandis_vs_jrc", "roughness_stiffness_vs_spacing",
                 "roughness_contacts_vs_stress", "roughness_closure"):
        assert (root / "figures" / f"{name}.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    report = (root / "report.md").read_text()
    assert "Contact-spacing test" in report and "Spread over seeds" in report
    # one intact run: only the flat joint keeps intact states and intact.json
    assert (root / "compress" / "flat" / "intact.json").exists()
    for label in labels[1:]:
        assert not (root / "compress" / label / "intact.json").exists()
        s = json.loads((root / "joints" / label / "summary.json").read_text())
        # the ball surface's Z2 beside the profile's, at every sampling interval
        for row in s["roughness"]["by_spacing"]:
            assert row["lower_balls_z2"] > 0 and row["lower_input_z2"] > 0
        assert s["bandis"]["K_ni_Pa_per_m"] > 0 and s["bandis"]["V_m_m"] > 0
        # the intact reference starts from the flat joint's settled state; the joint's own
        # state goes through its transition
        for stress in quick_config()["joint"]["stresses_Pa"]:
            run = root / "inject" / label / f"{stress / 1e6:g}"
            inject = json.loads((run / "summary.json").read_text())
            assert inject["reference_transition"]["reused"] is True
            assert not inject["transition"].get("reused")
            # at the flat joint's probe balls, with the flat run's intact record as its own
            # (docs/roughness_study.md#one-intact-run): no intact run of its own
            flat = root / "inject" / "flat" / f"{stress / 1e6:g}"
            (own_meta, own), (_, shared) = (bpm_traces.load_traces(d / "reference.bin")
                                            for d in (run, flat))
            assert np.array_equal(own, shared)
            assert own_meta["meta"]["joint_height_m"] == inject["joint_height_m"]
            assert metric(inject, "wall_time_reference") == 0.0
        # the study reports no K_s: its compressions leave the shear probe out
        compress = json.loads((root / "compress" / label / "result.json").read_text())
        assert all("shear" not in row for row in compress["incremental"])
        # the frequency series: every joint at the series' other frequencies, from settled states
        series = quick_config()["joint"]["frequency_series"]
        others = [f for f in series["frequencies_Hz"] if f != quick_config()["joint"]["frequency_Hz"]]
        assert sorted(r["frequency_Hz"] for r in s["series"]) == sorted(
            others * len(series["stresses_Pa"]))
        assert all(r["K_T_Pa_per_m"] > 0 for r in s["series"])
    again = run_snakemake(tmp_path, "roughness", "-n", "--cores", "2", "--configfile", QUICK)
    assert NOTHING_TO_DO in again.stdout + again.stderr
