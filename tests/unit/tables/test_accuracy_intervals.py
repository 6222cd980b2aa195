"""Accuracy figures carry 95 % Wilson intervals, and a small test set says so."""

from __future__ import annotations

import numpy as np
import pytest

from gmmgrasp.tables.accuracy import MIN_REACHABLE_POSES, accuracy_report, report_intervals, wilson_interval


def test_wilson_interval_known_values() -> None:
    lo, hi = wilson_interval(27, 30) or (0.0, 0.0)
    # Wilson 95 % for 27/30 (Newcombe 1998's formula): 0.7438 .. 0.9654
    assert lo == pytest.approx(0.7438, abs=1e-3) and hi == pytest.approx(0.9654, abs=1e-3)
    assert wilson_interval(0, 0) is None


@pytest.mark.parametrize("n", [150, 4000])
def test_report_intervals_bracket_the_estimates(n: int) -> None:
    rng = np.random.default_rng(0)
    y = rng.random(n) < 0.3
    p = np.clip(y * 0.7 + rng.normal(0.15, 0.2, n), 0.0, 1.0)
    report = accuracy_report(p, p, y)
    for key in ("precision", "recall", "precision_at_recall_90", "recall_at_recall_90"):
        lo, hi = report[f"{key}_ci95"]
        assert lo <= report[key] <= hi and hi - lo < 0.5
    small = report["n_reachable"] < MIN_REACHABLE_POSES
    assert (report["warning"] is not None) == small
    # the same intervals from the stored numbers alone (tables built before intervals were stored)
    again = report_intervals({k: v for k, v in report.items() if not k.endswith("_ci95")})
    assert again["precision_ci95"] == pytest.approx(report["precision_ci95"])
