"""Accuracy of a reachability classifier against IK labels: precision/recall, Brier, calibration."""

from __future__ import annotations

from typing import Any

import numpy as np
import numpy.typing as npt

FloatArray = npt.NDArray[np.float64]
BoolArray = npt.NDArray[np.bool_]

#: Below this many IK-reachable test poses the report warns: a precision near 0.9 measured on 200
#: reachable poses is uncertain by about +-0.04 (95 % Wilson interval), on 30 by about +-0.12.
MIN_REACHABLE_POSES = 200

#: Confidence level of every interval in the report.
CONFIDENCE = 0.95


def wilson_interval(successes: int, trials: int) -> list[float] | None:
    """The 95 % Wilson score interval of a proportion ``successes / trials`` (None without trials).

    Wilson's interval keeps its coverage near 0 and 1 and on small samples, where the normal
    approximation fails; scipy computes it."""
    if trials <= 0:
        return None
    from scipy.stats import binomtest  # build and verify time only; scipy.stats takes ~0.3 s to import

    ci = binomtest(int(successes), int(trials)).proportion_ci(confidence_level=CONFIDENCE, method="wilson")
    return [float(ci.low), float(ci.high)]


def _counts_at(score: FloatArray, label: BoolArray, threshold: float) -> tuple[int, int, int]:
    """(true positives, predicted positives, positives) of ``score >= threshold``."""
    pred = score >= threshold
    return int(np.count_nonzero(pred & label)), int(np.count_nonzero(pred)), int(np.count_nonzero(label))


def report_intervals(acc: dict[str, Any]) -> dict[str, Any]:
    """95 % intervals for a stored report's precision and recall figures, and the small-sample warning.

    Works from the report's own numbers (recall x reachable = true positives, true positives /
    precision = predicted positives), so tables built before the intervals were stored get them too.
    """
    n_pos = int(acc.get("n_reachable") or 0)
    out: dict[str, Any] = {"confidence": CONFIDENCE}
    for suffix in ("", "_at_recall_90"):
        precision, recall = acc.get(f"precision{suffix}"), acc.get(f"recall{suffix}")
        if not isinstance(precision, float | int) or not isinstance(recall, float | int):
            continue
        tp = round(recall * n_pos)
        pp = round(tp / precision) if precision > 0 else 0
        out[f"precision{suffix}_ci95"] = wilson_interval(tp, pp)
        out[f"recall{suffix}_ci95"] = wilson_interval(tp, n_pos)
    out["warning"] = (
        f"only {n_pos} IK-reachable test poses (< {MIN_REACHABLE_POSES}): precision and recall are "
        "uncertain (see the intervals); build with more --accuracy-poses for a firmer report"
        if n_pos < MIN_REACHABLE_POSES
        else None
    )
    return out


def _pr_at(score: FloatArray, label: BoolArray, threshold: float) -> tuple[float, float]:
    pred = score >= threshold
    tp = int(np.count_nonzero(pred & label))
    pp = int(np.count_nonzero(pred))
    pos = int(np.count_nonzero(label))
    precision = tp / pp if pp else 1.0
    recall = tp / pos if pos else 1.0
    return precision, recall


def threshold_for_recall(score: FloatArray, label: BoolArray, recall: float) -> float:
    """The largest threshold ``t`` with recall(score >= t) >= ``recall`` (ties kept together)."""
    pos = int(np.count_nonzero(label))
    if pos == 0:
        return float(np.inf)
    order = np.argsort(-score, kind="stable")
    s = score[order]
    tp = np.cumsum(label[order])
    # only the last index of each group of equal scores is a realisable cut
    last = np.r_[s[1:] != s[:-1], True]
    ok = np.flatnonzero(last & (tp >= recall * pos - 1e-9))
    return float(s[ok[0]])


def roc_auc(score: FloatArray, label: BoolArray) -> float:
    """Area under the ROC curve (Mann-Whitney, ties counted half)."""
    pos = int(np.count_nonzero(label))
    neg = label.size - pos
    if pos == 0 or neg == 0:
        return float("nan")
    order = np.argsort(score, kind="stable")
    s = score[order]
    ranks = np.empty(score.size)
    # average ranks over ties
    _, first, counts = np.unique(s, return_index=True, return_counts=True)
    avg = first + (counts - 1) / 2.0 + 1.0
    ranks[order] = np.repeat(avg, counts)
    return float((ranks[label].sum() - pos * (pos + 1) / 2.0) / (pos * neg))


def bin_index(probability: FloatArray, bins: int = 10) -> npt.NDArray[np.int64]:
    """Each probability's reliability bin, ``[i/bins, (i+1)/bins)`` (the last bin closed)."""
    return np.minimum((probability * bins).astype(np.int64), bins - 1)


def calibration_table(probability: FloatArray, label: BoolArray, bins: int = 10) -> list[dict[str, float]]:
    """Predicted vs observed per probability bin ``[i/bins, (i+1)/bins)`` (last bin closed)."""
    idx = bin_index(probability, bins)
    rows = []
    for b in range(bins):
        sel = idx == b
        n = int(np.count_nonzero(sel))
        rows.append(
            {
                "bin_lo": b / bins,
                "bin_hi": (b + 1) / bins,
                "count": n,
                "mean_predicted": float(probability[sel].mean()) if n else float("nan"),
                "observed": float(label[sel].mean()) if n else float("nan"),
            }
        )
    return rows


def accuracy_report(
    probability: FloatArray,
    density: FloatArray,
    reachable: BoolArray,
    threshold: float = 0.5,
    target_recall: float = 0.9,
) -> dict[str, Any]:
    """The report stored in a table's metadata (JSON-ready; NaN replaced by None).

    ``probability`` is the calibrated P(reachable | pose), ``density`` the raw mixture density (the
    paper's classifier), ``reachable`` the IK oracle's labels, all ``(N,)``.
    """
    p = np.asarray(probability, dtype=np.float64)
    d = np.asarray(density, dtype=np.float64)
    y = np.asarray(reachable, dtype=bool)
    prec, rec = _pr_at(p, y, threshold)
    t90 = threshold_for_recall(p, y, target_recall)
    prec90, rec90 = _pr_at(p, y, t90)
    td90 = threshold_for_recall(d, y, target_recall)
    dprec90, drec90 = _pr_at(d, y, td90)
    base = float(y.mean()) if y.size else float("nan")
    report: dict[str, Any] = {
        "n_poses": int(y.size),
        "n_reachable": int(np.count_nonzero(y)),
        "base_rate": base,
        "threshold": threshold,
        "precision": prec,
        "recall": rec,
        "target_recall": target_recall,
        "threshold_at_recall_90": t90,
        "precision_at_recall_90": prec90,
        "recall_at_recall_90": rec90,
        "density_threshold_at_recall_90": td90,
        "density_precision_at_recall_90": dprec90,
        "density_recall_at_recall_90": drec90,
        "brier": float(np.mean((p - y) ** 2)) if y.size else float("nan"),
        "brier_base_rate": float(np.mean((base - y) ** 2)) if y.size else float("nan"),
        "auc": roc_auc(p, y),
        "calibration": calibration_table(p, y),
    }
    report.update(report_intervals(report))
    clean: dict[str, Any] = _json_clean(report)
    return clean


def group_report(
    probability: FloatArray, reachable: BoolArray, groups: dict[str, BoolArray], threshold: float
) -> dict[str, Any]:
    """Per group of poses (masks ``(N,)``): count, base rate, Brier, AUC, precision/recall at ``threshold``.

    For the accuracy report's split by how a voxel was sampled: one global threshold (the report's
    90 %-recall one), so a weaker group shows as lower precision or recall at the same operating point.
    """
    p = np.asarray(probability, dtype=np.float64)
    y = np.asarray(reachable, dtype=bool)
    out: dict[str, Any] = {}
    for name, mask in groups.items():
        pg, yg = p[mask], y[mask]
        prec, rec = _pr_at(pg, yg, threshold)
        out[name] = {
            "n_poses": int(yg.size),
            "n_reachable": int(np.count_nonzero(yg)),
            "base_rate": float(yg.mean()) if yg.size else float("nan"),
            "brier": float(np.mean((pg - yg) ** 2)) if yg.size else float("nan"),
            "auc": roc_auc(pg, yg),
            "precision_at_threshold": prec,
            "recall_at_threshold": rec,
        }
    clean: dict[str, Any] = _json_clean({"threshold": threshold, "groups": out})
    return clean


def _json_clean(value: Any) -> Any:
    if isinstance(value, float):
        return value if np.isfinite(value) else None
    if isinstance(value, dict):
        return {k: _json_clean(v) for k, v in value.items()}
    if isinstance(value, list):
        return [_json_clean(v) for v in value]
    return value
