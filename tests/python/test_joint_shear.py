"""The shear summary (pipeline/joint_shear_summary.py), its report rows and its figures, on
inputs in the layout of compress mode joint, fit-ddt, extract-waves mode speed and the P joint
summary. Every expected value is computed here from the inputs, not copied from an output."""
import json
import subprocess
import sys

import pytest

import joint_shear_summary
from conftest import REPO
from report_joint_shear import shear_rows, shear_table

STRESSES = [1e6, 25e6, 120e6]
RHO, C_P = 2650.0, 4050.0


def compress(with_shear=True):
    inc = []
    for k, s in enumerate(STRESSES):
        entry = {"stress_Pa": s, "K_inc_Pa_per_m": 1e11 * (k + 1), "noise_change": 1e-3}
        if with_shear:
            entry["shear"] = {"K_s_inc_Pa_per_m": 4e10 * (k + 1), "noise_change": -2e-3}
        inc.append(entry)
    return {"incremental": inc}


def normal():
    return {"rows": [{"stress_Pa": s, "K_T_Pa_per_m": 2e11 * (k + 1), "K_R_Pa_per_m": 2.2e11 * (k + 1),
                      "K_inc_Pa_per_m": 1e11 * (k + 1)} for k, s in enumerate(STRESSES)]}


def ddt(k, c_s):
    metrics = {"K_T": 9e10 * (k + 1), "K_R": 1e11 * (k + 1), "K_T_at_peak": 9.5e10 * (k + 1),
               "K_R_at_peak": 1.02e11 * (k + 1), "T_peak": 0.9, "R_peak": 0.4,
               "energy_norm_peak": 0.99, "energy_norm_band": 0.985}
    return {"metrics": [{"name": n, "value": v} for n, v in metrics.items()],
            "Z_Pa_s_per_m": RHO * c_s, "rho_kg_m3": RHO, "peak_frequency_Hz": 15e3,
            "band_frequency_Hz": [5e3, 10e3, 15e3], "T_ratio": [0.99, 0.97, 0.95],
            "R_ratio": [0.1, 0.2, 0.3]}


def summary(with_shear=True):
    c_s = [2480.0 + k for k in range(len(STRESSES))]
    return joint_shear_summary.shear_summary(
        STRESSES, compress(with_shear), normal(), [ddt(k, c) for k, c in enumerate(c_s)],
        [{"speed_xcorr_m_s": c, "speed_peak_m_s": c - 3} for c in c_s],
        [{"transition": {"rms_velocity_m_s": 1e-5}} for _ in STRESSES], c_p=C_P)


def test_rows_carry_the_inputs_and_their_ratios():
    s = summary()
    for k, r in enumerate(s["rows"]):
        kst, ksr, ksi = 9e10 * (k + 1), 1e11 * (k + 1), 4e10 * (k + 1)
        assert r["c_s_m_s"] == 2480.0 + k
        assert r["K_s_T_Pa_per_m"] == kst and r["K_s_inc_Pa_per_m"] == ksi
        assert r["K_s_R_over_K_s_T"] == pytest.approx(ksr / kst)
        assert r["K_s_T_over_K_s_inc"] == pytest.approx(kst / ksi)
        assert r["K_s_over_K_n_T"] == pytest.approx(kst / (2e11 * (k + 1)))
        assert r["K_s_over_K_n_inc"] == pytest.approx(ksi / (1e11 * (k + 1)))
        assert r["Z_p_Pa_s_per_m"] == pytest.approx(RHO * C_P)
    names = {m["name"] for m in s["metrics"]}
    assert {"K_s_T_1MPa", "K_s_inc_120MPa", "c_s_25MPa", "K_s_over_K_n_T_120MPa"} <= names


def test_a_compression_without_the_shear_probe_leaves_its_columns_empty():
    s = summary(with_shear=False)
    assert all(r["K_s_inc_Pa_per_m"] is None and r["K_s_T_over_K_s_inc"] is None
               for r in s["rows"])
    assert not any(m["name"].startswith("K_s_inc_") for m in s["metrics"])


def test_report_rows_judge_only_from_5_MPa(tmp_path):
    path = tmp_path / "summary.json"
    path.write_text(json.dumps(summary()))
    rows = {r["name"]: r for r in shear_rows(str(path))}
    # K_s from R over T is 1.111: outside 10 % at 25 and 120 MPa, not judged at 1 MPa
    assert len(rows) == 2 * len(STRESSES)
    assert rows["K_s from R / from T at 1 MPa"]["verdict"] == "–"
    assert rows["K_s from R / from T at 25 MPa"]["verdict"] == "FAIL"
    assert rows["S √(R²+T²) at 120 MPa"]["verdict"] == "pass"  # 0.985, within 2 %
    assert shear_rows(str(tmp_path / "absent.json")) == []
    table = shear_table(str(path))
    assert len(table) == 2 + len(STRESSES)
    assert table[2].startswith("| 1 | 2480 | 90 | 100 | 40 |")  # GPa/m, from the inputs above


@pytest.mark.parametrize("name", ["fig22_shear_stiffness", "fig02b_ddt_p_and_s"])
def test_figure_is_drawn(name, tmp_path):
    joint = tmp_path / "joint"
    (joint / "shear" / "summary").mkdir(parents=True)
    path = joint / "shear" / "summary" / "summary.json"
    path.write_text(json.dumps(summary()))
    out = tmp_path / f"{name}.png"
    subprocess.run([sys.executable, REPO / "pipeline" / "figures" / f"{name}.py", "--joint-dir",
                    joint, "--summary", path, "--out", out], check=True)
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_an_s_speed_whose_two_arrivals_disagree_is_refused():
    import joint_params
    assert joint_params.measured_shear_speed(
        {"speed_xcorr_m_s": 2490.0, "speed_peak_m_s": 2480.0}, "s.json") == 2490.0
    with pytest.raises(ValueError, match=r"s\.json: speed_xcorr_m_s = 1600 m/s .* within 5 %"):
        joint_params.measured_shear_speed({"speed_xcorr_m_s": 1600.0, "speed_peak_m_s": 2480.0},
                                          "s.json")
