"""The resolution study: summary maths, the BPM's calibration wiring, and the
quick study end to end with the real build, asserting the paper's ordering:
organised packings within 1.5 % of their analytic speed, and the BPM (a small one, in the
quick config) needing the most particles per wavelength."""
import json
import math
import subprocess

import pytest
import yaml

import resolution_tables
import study_params
from conftest import REPO, run_snakemake

QUICK = REPO / "configs" / "quick.yaml"
REAL_BIN = REPO / "build" / "bin"
# Organised packings against the analytic speed of the strip they are: the long-wave speed of
# the lattice times held_strip_factor. What is left is the mean dispersion over the quick
# frequencies (20-300 kHz, down to lambda/d ~ 12: up to -1.6 % at the top, about -0.5 % in the
# mean), the top reflection's bias and the peak picking of a few samples; measured -0.4 to
# -0.5 % for the three lattices. 1.5 % is the report's band for the lattices.
ORGANISED_TOLERANCE = 0.015


def held_strip_factor(kind, width, radius):
    """A hexagonal strip of N disks a row whose side columns are held in x has lost one diagonal
    spring per pair of rows at each wall: its long P wave runs at sqrt((2N - 1) / (2N)) of the
    bulk speed (docs/periodic_boundaries.md#why; -1.1 % for the quick study's 22 disks). The
    rectangular packing's chains are independent of their neighbours: no change."""
    if kind != "hexagonal":
        return 1.0
    n = math.floor((width - 2 * radius) / (2 * radius) + 1e-9) + 1
    return math.sqrt((2 * n - 1) / (2 * n))


def test_threshold_crossing_interpolates_in_log_lambda():
    # loss 0 at lambda/d 100, 10 % at 25: 5 % lies at the geometric mean, 50.
    value, status = resolution_tables.threshold_crossing([100.0, 25.0], [0.0, 0.10], 0.05)
    assert status == "interpolated"
    assert value == pytest.approx(50.0)


def test_threshold_crossing_takes_the_first_crossing_from_long_wavelengths():
    # a noisy dip below the threshold at short wavelengths must not move the answer
    lod = [200.0, 100.0, 50.0, 25.0, 12.0]
    loss = [0.00, 0.02, 0.08, 0.03, 0.20]
    value, _ = resolution_tables.threshold_crossing(lod, loss, 0.05)
    assert 50.0 < value < 100.0


@pytest.mark.parametrize("loss, status", [([0.06, 0.2], "above threshold at the longest wavelength"),
                                          ([0.0, 0.01], "below threshold at every wavelength")])
def test_threshold_crossing_not_bracketed_is_nan(loss, status):
    value, why = resolution_tables.threshold_crossing([100.0, 10.0], loss, 0.05)
    assert math.isnan(value) and why == status


def test_summary_without_a_measurable_speed_is_refused_in_one_line(tmp_path):
    """Both frequencies' correlation and peak speeds disagree by more than 5 %: the summary
    job stops with one line naming the file it would have written, and writes nothing."""
    files = {"params": {"case": "x", "kind": "bpm", "loss_threshold": 0.05},
             "report": {"mean_radius_m": 0.001}}
    for k, f in enumerate((1e4, 2e4)):
        files[f"inject{k}"] = {"frequency_Hz": f, "absorb_cp_m_s": 4000.0}
        files[f"waves{k}"] = {"speed_xcorr_m_s": 3000.0, "speed_peak_m_s": 4000.0,
                              "sections_m": [0.0, 0.1], "segment_speeds_m_s": [3000.0],
                              "peak_amplitude_m_s": [1.0, 0.9], "amplitude_ratio": [1.0, 0.9]}
    for name, content in files.items():
        (tmp_path / f"{name}.json").write_text(json.dumps(content))
    out = tmp_path / "summary.json"
    p = lambda name: str(tmp_path / f"{name}.json")  # noqa: E731
    result = subprocess.run(
        ["/usr/bin/python3", str(REPO / "pipeline" / "resolution_tables.py"), "--params",
         p("params"), "summary", "--report", p("report"), "--inject", p("inject0"), p("inject1"),
         "--waves", p("waves0"), p("waves1"), "--out", str(out)],
        capture_output=True, text=True)
    assert result.returncode == 1
    assert result.stderr == (f"{out}: no frequency gives a c_p speed: at every one of 10000, "
                             "20000 Hz the cross-correlation and the peak arrival speeds differ "
                             "by more than 5%, so there is no mean speed, dispersion or lambda/d "
                             "to report\n")
    assert not out.exists()


def test_summary_names_an_input_that_is_not_json(tmp_path):
    """A truncated input is named, not the summary it was to give; nothing is written."""
    for name, text in (("params", '{"case": "x"}'), ("report", "{}"), ("inject", '{"freq'),
                       ("waves", "{}")):
        (tmp_path / f"{name}.json").write_text(text)
    out = tmp_path / "summary.json"
    p = lambda name: str(tmp_path / f"{name}.json")  # noqa: E731
    result = subprocess.run(
        ["/usr/bin/python3", str(REPO / "pipeline" / "resolution_tables.py"), "--params",
         p("params"), "summary", "--report", p("report"), "--inject", p("inject"),
         "--waves", p("waves"), "--out", str(out)],
        capture_output=True, text=True)
    assert result.returncode == 1
    assert result.stderr.startswith(f"{p('inject')}: not valid JSON (")
    assert result.stderr.count("\n") == 1
    assert not out.exists()


def test_summary_of_a_synthetic_packing():
    sections = [0.0, 0.1, 0.2]
    injects, waves = [], []
    for f, c, loss in ((1e4, 5000.0, 0.0), (2e4, 5050.0, 0.10)):
        injects.append({"frequency_Hz": f, "absorb_cp_m_s": 5000.0})
        waves.append({"speed_xcorr_m_s": c, "speed_peak_m_s": c, "sections_m": sections,
                      "arrival_xcorr_s": [s / c for s in sections],
                      "peak_amplitude_m_s": [1.0, 1.0 - loss / 2, 1.0 - loss],
                      "amplitude_ratio": [1.0, 1.0 - loss / 2, 1.0 - loss]})
    params = {"case": "x", "kind": "hexagonal", "loss_threshold": 0.05,
              "c_p_paper_m_s": 5000.0, "lambda_over_d_paper": 42.0}
    s = resolution_tables.summarise(params, {"mean_radius_m": 0.001, "c_p_analytic_m_s": 5000.0},
                                    injects, waves)
    metrics = {m["name"]: m["value"] for m in s["metrics"]}
    assert metrics["c_p_mean"] == pytest.approx(5025.0)
    assert metrics["dispersion_fmin_fmax"] == pytest.approx(0.01)
    # lambda/d = 5025 / f / 0.002: 251.25 at 10 kHz, 125.6 at 20 kHz; 5 % halfway in log
    assert metrics["lambda_over_d_5pct"] == pytest.approx(math.sqrt(251.25 * 125.625))
    assert s["runs"][0]["segment_speeds_m_s"] == pytest.approx([5000.0, 5000.0])


def bpm_enabled():
    return {"packings": {"bpm": {"enabled": True}}}


FIGURES = ("fig11_ricker", "fig12_velocity_along_model", "fig13_velocity_change",
           "fig14_amplitude_decay", "fig15_amplitude_loss")
# The study's own outputs. With a kind bpm packing enabled, `all` (and the database) also
# wait for the rock stages of rock.smk (uniaxial compression), which are not this study.
TARGETS = ["results/quick/tables/resolution.json", "results/quick/tables/table1_packings.json",
           *(f"results/quick/figures/{name}.png" for name in FIGURES)]


def resolution_metrics(results):
    """{case: {metric: value}} from the resolution stage's run.json records."""
    out = {}
    for path in (results / "resolution").glob("*/run.json"):
        run = json.loads(path.read_text())
        assert run["stage"] == "resolution" and run["status"] == "ok"
        out[run["case"]] = {m["name"]: m["value"] for m in run["metrics"]}
    return out


def test_bpm_calibration_feeds_every_bpm_run(tmp_path, stub_bin, write_yaml):
    """With stand-in executables: the BPM's study runs absorb with its calibration c_p."""
    stub = write_yaml("stub.yaml", {"bin_dir": str(stub_bin)})
    small = write_yaml("small.yaml", {"waves": {"frequencies_Hz": [20000, 80000]}})
    bpm = write_yaml("bpm.yaml", bpm_enabled())
    run_snakemake(tmp_path, *TARGETS, "--cores", "2", "--configfile", QUICK, stub, small, bpm)
    results = tmp_path / "results" / "quick"
    speeds = json.loads((results / "calibration" / "bpm" / "speeds.json").read_text())
    measured = json.loads((results / "calibration" / "bpm" / "waves" / "waves.json").read_text())
    assert speeds["absorb_cp_m_s"] == measured["speed_xcorr_m_s"]
    for freq in ("20kHz", "80kHz"):
        p = json.loads((results / "inject" / "bpm" / freq / "params.json").read_text())
        assert p["absorb_cp_m_s"] == speeds["absorb_cp_m_s"]
    metrics = resolution_metrics(results)
    assert set(metrics) == {"bpm", "rectangular", "hexa_kn_ks", "hexa_kn_2.5ks"}
    for case_metrics in metrics.values():
        assert {"c_p_mean", "dispersion_fmin_fmax", "lambda_over_d_5pct"} <= set(case_metrics)
    for stage in ("inject", "waves"):
        run = json.loads((results / "calibration" / "bpm" / stage / "run.json").read_text())
        assert run["stage"] == f"calibration_{stage}" and run["status"] == "ok"
    # the database rule ingests the summaries and the calibration runs
    with open(REPO / "pipeline" / "rules" / "resolution.smk") as handle:
        assert "def resolution_run_files" in handle.read()
    table = json.loads((results / "tables" / "resolution.json").read_text())
    assert {row["case"] for row in table["rows"]} == {"bpm", "rectangular", "hexa_kn_ks",
                                                      "hexa_kn_2.5ks"}
    for name in FIGURES:
        assert (results / "figures" / f"{name}.png").read_bytes()[:4] == b"\x89PNG"


@pytest.mark.skipif(not (REAL_BIN / "packing").exists(),
                    reason="build/bin is absent: build the C++ executables first "
                           "(pipeline/bootstrap.sh)")
def test_quick_resolution_study_keeps_the_papers_ordering(tmp_path):
    paper = yaml.safe_load((REPO / "configs" / "paper.yaml").read_text())
    quick = yaml.safe_load(QUICK.read_text())
    # the BPM's branch is part of the quick study, so that it runs in every test run
    assert quick.get("packings", {}).get("bpm", {}).get("enabled",
                                                       paper["packings"]["bpm"]["enabled"])
    # targets first: --configfile takes every argument after it
    run_snakemake(tmp_path, *TARGETS, "--cores", "2", "--configfile", QUICK, timeout=1800)
    metrics = resolution_metrics(tmp_path / "results" / "quick")
    expected = {"rectangular", "hexa_kn_ks", "hexa_kn_2.5ks", "bpm"}
    assert set(metrics) == expected
    report = []
    specimen = {**paper["specimen"], **quick.get("specimen", {})}
    for case in sorted(expected - {"bpm"}):
        m = metrics[case]
        kind = paper["packings"][case]["kind"]
        strip = m["c_p_reference"] * held_strip_factor(kind, specimen["width_m"],
                                                       specimen["radius_m"])
        deviation = m["c_p_mean"] / strip - 1.0
        report.append(f"{case}: c_p {m['c_p_mean']:.0f} vs the held strip's {strip:.0f} "
                      f"({100 * deviation:+.2f} %; bulk {m['c_p_reference']:.0f}), lambda/d "
                      f"{m.get('lambda_over_d_5pct', float('nan')):.1f}")
        assert abs(deviation) < ORGANISED_TOLERANCE, "\n".join(report)
        # the quick frequencies are chosen so that the 5 % loss is bracketed
        assert "lambda_over_d_5pct" in m, "\n".join(report)
    # the paper's ordering: the unorganised BPM needs the most particles per wavelength; the
    # quick frequencies bracket its 5 % loss too (lambda/d 62 measured, against 19-28)
    organised = max(metrics[c]["lambda_over_d_5pct"] for c in expected - {"bpm"})
    bpm = metrics["bpm"].get("lambda_over_d_5pct")
    assert bpm is not None, "the BPM's 5 % loss is not bracketed by the quick frequencies"
    assert bpm > organised, f"BPM lambda/d {bpm:.1f} <= organised {organised:.1f}"
