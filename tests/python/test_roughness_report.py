"""The roughness study's numbers that the report and summary compute themselves
(pipeline/report_roughness.py, pipeline/roughness_summary.py), against independent formulas."""
import random

import numpy as np
import pytest

import report_roughness
import roughness_summary


def test_spearman_matches_the_rank_difference_formula_without_ties():
    rng = random.Random(4)
    xs = rng.sample(range(1000), 40)
    ys = [x + rng.gauss(0, 300) for x in xs]
    rx, ry = np.argsort(np.argsort(xs)), np.argsort(np.argsort(ys))
    n = len(xs)
    expected = 1 - 6 * float(np.sum((rx - ry) ** 2)) / (n * (n * n - 1))
    assert report_roughness.spearman(xs, ys) == pytest.approx(expected, abs=1e-12)


def test_spearman_with_ties_does_not_depend_on_the_order_of_the_points():
    rng = random.Random(7)
    pts = [(rng.choice([3.0, 9.0, 18.0, 27.0]), rng.random()) for _ in range(60)]
    values = set()
    for _ in range(5):
        rng.shuffle(pts)
        values.add(round(report_roughness.spearman([p[0] for p in pts], [p[1] for p in pts]), 12))
    assert len(values) == 1
    assert report_roughness.ranks([5, 1, 5, 2]) == [2.5, 0.0, 2.5, 1.0]


def test_apertures_are_the_upper_wall_minus_the_lower():
    rng = np.random.default_rng(3)
    lower = rng.normal(0, 1e-4, 200)
    upper = lower + rng.uniform(2e-4, 1e-3, 200)
    cut = {"profile": {"x_m": list(range(200)), "lower_m": list(lower), "upper_m": list(upper)}}
    a = roughness_summary.apertures_of(cut)
    gap = upper - lower
    assert a["mean_m"] == pytest.approx(gap.mean(), rel=1e-12)
    assert a["std_m"] == pytest.approx(gap.std(), rel=1e-9)
    assert a["min_m"] == pytest.approx(gap.min()) and a["max_m"] == pytest.approx(gap.max())
