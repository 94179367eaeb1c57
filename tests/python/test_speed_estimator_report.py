"""The speed-estimator tables, figure and report section on estimates whose verdicts are known."""
import json
import subprocess
import sys

from conftest import REPO
from report_speed_estimators import speed_estimator_section
from speed_estimator_tables import tables

# c_p (m/s) at 5 and 200 kHz: the rectangular packing's onset averages 4817.5, nearer the
# paper's 4819 than the 4792 limit; its peak averages 4795, nearer the limit. The BPM's onset
# rises 2.5 %, nearer the paper's +3 % than no change; its peak falls.
SPEEDS = {"rectangular": {"peak": (4800.0, 4790.0), "onset_10pct": (4815.0, 4820.0)},
          "bpm": {"peak": (4000.0, 3990.0), "onset_10pct": (4000.0, 4100.0)}}
PACKINGS = {"rectangular": {"kind": "rectangular", "ks_N_per_m": 0.0},
            "bpm": {"kind": "bpm", "ks_N_per_m": 2.48e10}}


def write(path, obj):
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(obj))


def study(tmp_path):
    results = tmp_path / "results"
    for case, speeds in SPEEDS.items():
        report = {"mean_radius_m": 0.000665}
        if case == "rectangular":
            report["c_p_analytic_m_s"] = 4792.0
        write(results / "packing" / case / "report.json", report)
        write(results / "packing" / case / "params.json",
              {**PACKINGS[case], "kn_N_per_m": 6.2e10})
        for k, f in enumerate((5000.0, 200000.0)):
            write(results / "speed_estimators" / case / f"{f / 1e3:g}kHz" / "estimates.json", {
                "frequency_Hz": f, "distance_m": 0.24, "probe_distance_m": 0.2394,
                "phase_residual_rad": 0.0, "estimator_order": list(speeds),
                "extract_waves": {"peak": 1e-12},
                "estimators": {n: {"c_p_m_s": c[k], "travel_time_s": 0.24 / c[k]}
                               for n, c in speeds.items()}})
    tables(str(results), str(results / "tables"))
    return results


def test_verdicts_name_the_estimators_that_give_the_papers_numbers(tmp_path):
    results = study(tmp_path)
    lines = speed_estimator_section(str(results / "tables"))
    judged = [line for line in lines if line.startswith("| rectangular |")
              or line.startswith("| bpm |")]
    verdict = {tuple(c.strip() for c in line.split("|")[1:3]): line.split("|")[-2].strip()
               for line in judged[:4]}
    assert verdict == {("bpm", "peak (mean trace)"): "no", ("bpm", "onset 10 %"): "yes",
                       ("rectangular", "peak (mean trace)"): "no",
                       ("rectangular", "onset 10 %"): "yes"}
    text = "\n".join(lines)
    assert "estimators giving the paper's 4819 m/s: onset 10 %." in text
    assert "estimators giving the paper's +3.00 % from 5–200 kHz: onset 10 %." in text
    # the probe balls' distance (0.9975 of the nominal) scales the lowest-frequency speeds
    assert "those read 4788.0–4803.0 m/s" in text
    # the figure script draws from the tables alone
    png = tmp_path / "f.png"
    subprocess.run([sys.executable, str(REPO / "pipeline" / "figures" / "speed_estimators.py"),
                    "--tables", str(results / "tables"), "--out", str(png)], check=True)
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_a_study_without_the_tables_is_listed_as_not_run(tmp_path):
    lines = speed_estimator_section(str(tmp_path / "tables"))
    assert any(line.startswith("*Not run") for line in lines)
