"""The accuracy report's calibration test (``evaluate.calibration_test``): noise passes, a bias does not."""

from __future__ import annotations

import numpy as np

from gmmgrasp.tables.evaluate import BIN_TOLERANCE, MIN_BIN_POSES, calibration_test, set_report


def _calibrated(n: int, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    """P as a table's sets have them (most near 0 or 1, a few in between) and labels drawn from P."""
    p = np.clip(np.r_[rng.beta(0.3, 0.3, size=n)], 0.0, 1.0)
    return p, rng.uniform(size=n) < p


def test_calibrated_probabilities_pass_about_as_often_as_the_level_says() -> None:
    rng = np.random.default_rng(7)
    pv = np.array([calibration_test(*_calibrated(5000, rng))["p_value"] for _ in range(300)])
    # p-values of a right model are uniform: about 5 % below 0.05, about half below 0.5
    assert 0.01 <= np.mean(pv < 0.05) <= 0.10
    assert 0.38 <= np.mean(pv < 0.5) <= 0.62


def test_a_bias_of_a_few_points_fails() -> None:
    rng = np.random.default_rng(8)
    p, _ = _calibrated(20000, rng)
    y = rng.uniform(size=p.size) < np.clip(p + 0.04, 0.0, 1.0)  # the truth a little higher than P
    t = calibration_test(p, y)
    assert t["p_value"] < 1e-6
    assert sum(b["z"] > 0 for b in t["bins"]) >= t["dof"] - 1  # observed above predicted nearly everywhere


def test_bins_under_the_minimum_are_left_out_and_se_is_the_binomial_one() -> None:
    p = np.r_[np.full(100, 0.5), np.full(MIN_BIN_POSES - 1, 0.95)]
    y = np.r_[np.arange(100) < 60, np.ones(MIN_BIN_POSES - 1, dtype=bool)]
    t = calibration_test(p, y)
    assert t["dof"] == 1 and t["bins"][0]["bin_lo"] == 0.5 and t["bins"][0]["count"] == 100
    assert np.isclose(t["bins"][0]["se"], 0.05)  # sqrt(0.25 / 100)
    assert np.isclose(t["bins"][0]["z"], 2.0)  # (60 - 50) / 5
    assert np.isclose(t["chi2"], 4.0)
    assert calibration_test(p[100:], y[100:])["p_value"] is None  # no bin counted: no test


def test_set_report_carries_the_test_and_a_small_calibrated_bin_often_misses_the_tolerance() -> None:
    rng = np.random.default_rng(9)
    rep = set_report(*_calibrated(2000, rng))
    assert rep["calibration_test"]["dof"] >= 2
    # why the report tests rather than trusts one gap: 25 poses at P = 0.5, labels drawn from P
    gaps = np.abs((rng.uniform(size=(2000, 25)) < 0.5).mean(axis=1) - 0.5)
    assert np.mean(gaps > BIN_TOLERANCE) > 0.3
