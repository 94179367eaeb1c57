"""The resolution study's S summary (pipeline/shear_resolution.py) on inputs in the layout of
dynamic-inject's params and extract-waves mode speed; expected values computed here."""
import math

import pytest

from shear_resolution import summarise_shear, table_rows
from resolution_tables import fmt

RADIUS = 0.665e-3
C_S = 3700.0


def inputs(losses, xcorr=None):
    freqs = [5e3, 20e3, 80e3, 200e3][:len(losses)]
    xcorr = xcorr or [C_S * (1 - 0.001 * k) for k in range(len(freqs))]
    injects = [{"frequency_Hz": f} for f in freqs]
    waves = [{"speed_xcorr_m_s": c, "speed_peak_m_s": c * 1.001, "amplitude_ratio": [1.0, 1 - q]}
             for c, q in zip(xcorr, losses)]
    return injects, waves


def test_speed_dispersion_and_the_loss_threshold():
    injects, waves = inputs([0.01, 0.03, 0.07, 0.2])
    s = summarise_shear("hex", {"mean_radius_m": RADIUS, "c_s_analytic_m_s": C_S}, injects,
                        waves, 0.05)
    c = [w["speed_xcorr_m_s"] for w in waves]
    assert s["c_s_mean_m_s"] == pytest.approx(sum(c) / 4)
    assert s["dispersion"] == pytest.approx(c[-1] / c[0] - 1)
    # the crossing between 20 and 80 kHz, linear in (log lambda/d, loss)
    lod = [s["c_s_mean_m_s"] / f / (2 * RADIUS) for f in (20e3, 80e3)]
    w = (0.05 - 0.03) / (0.07 - 0.03)
    assert s["lambda_over_d_at_threshold"] == pytest.approx(
        math.exp(math.log(lod[0]) + w * (math.log(lod[1]) - math.log(lod[0]))))
    names = {m["name"]: m["value"] for m in s["metrics"]}
    assert names["c_s_deviation"] == pytest.approx(s["c_s_mean_m_s"] / C_S - 1)
    assert names["c_s_lowest_deviation"] == pytest.approx(c[0] / C_S - 1)
    rows = table_rows({"hex": s}, fmt)
    assert rows[0]["text"]["c_s_reference_m_s"] == "3700"


def test_a_bpm_has_no_reference_and_an_unbracketed_loss_says_so():
    injects, waves = inputs([0.001, 0.002])
    s = summarise_shear("bpm", {"mean_radius_m": 0.7e-3}, injects, waves, 0.05)
    assert s["c_s_reference_m_s"] is None and s["lambda_over_d_at_threshold"] is None
    assert s["lambda_over_d_status"] == "below threshold at every wavelength"
    assert not any(m["name"] in ("c_s_deviation", "lambda_over_d_5pct_s") for m in s["metrics"])
    assert table_rows({"bpm": s}, fmt)[0]["text"]["c_s_deviation"] == "–"


def test_a_frequency_whose_two_arrivals_disagree_gives_no_speed():
    injects, waves = inputs([0.01, 0.03, 0.07], xcorr=[3700.0, 3690.0, 2000.0])
    waves[2]["speed_peak_m_s"] = 3600.0  # 80 kHz: the correlation locked on the coda
    s = summarise_shear("hex", {"mean_radius_m": RADIUS, "c_s_analytic_m_s": C_S}, injects,
                        waves, 0.05)
    assert s["c_s_mean_m_s"] == pytest.approx(3695.0)
    assert [r["speed_measurable"] for r in s["runs"]] == [True, True, False]


def test_no_measurable_frequency_stops_the_summary():
    """Every frequency's two arrival speeds disagree: there is no speed to average, and the
    summary says so instead of averaging the correlation's lock on the coda."""
    injects, waves = inputs([0.01, 0.03], xcorr=[2000.0, 2100.0])
    for w in waves:
        w["speed_peak_m_s"] = 3600.0
    with pytest.raises(ValueError, match=r"no frequency gives a c_s speed: .*5000, 20000 Hz"):
        summarise_shear("hex", {"mean_radius_m": RADIUS, "c_s_analytic_m_s": C_S}, injects,
                        waves, 0.05)
