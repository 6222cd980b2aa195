"""A table's accuracy where it matters: the uniform set, the grasp-region set and the false-zero sets.

``region_report`` is what ``build-table`` and ``recalibrate-table`` store as ``accuracy.regions`` and
``bench/table_accuracy.py`` prints: per set the precision at 90 % recall, Brier (and the base-rate
predictor's), AUC, reliability bins, near-certain misses (unreachable among P >= 0.9) and low-P hits
(reachable among P < 0.05); the grasp-region set also per grasp kind (top, side); and on FK-generated
reachable grasp-region poses (``regions.fk_region_poses``) the false-zero rate, P < 0.05.
Every set is fresh: drawn from its own seed stream, never the poses a calibration was fitted on.
"""

from __future__ import annotations

import itertools
from typing import Any

import numpy as np
import numpy.typing as npt

from gmmgrasp.kinematics import ArmKinematics, IKOptions
from gmmgrasp.reachability.sampling import random_poses_in_boxes
from gmmgrasp.robots import Robot
from gmmgrasp.tables import regions
from gmmgrasp.tables.accuracy import (
    _json_clean,
    _pr_at,
    bin_index,
    calibration_table,
    roc_auc,
    threshold_for_recall,
)
from gmmgrasp.tables.table import ReachabilityTable

FloatArray = npt.NDArray[np.float64]
BoolArray = npt.NDArray[np.bool_]

LOW_P = 0.05
HIGH_P = 0.9
#: Reliability bins with at least this many poses must lie within ``BIN_TOLERANCE`` of the diagonal.
MIN_BIN_POSES = 20
BIN_TOLERANCE = 0.08
#: Seed offset of a table's stored grasp-region report (``seed`` + this; never the fit poses' seed).
REPORT_SEED_OFFSET = 1_000_003


def set_report(p: FloatArray, y: BoolArray) -> dict[str, Any]:
    """The figures of one labelled set (JSON-ready)."""
    p = np.asarray(p, dtype=np.float64)
    y = np.asarray(y, dtype=bool)
    base = float(y.mean()) if y.size else float("nan")
    t90 = threshold_for_recall(p, y, 0.9)
    prec90, rec90 = _pr_at(p, y, t90)
    bins = calibration_table(p, y)
    counted = [b for b in bins if b["count"] >= MIN_BIN_POSES]
    worst_bin = max(counted, key=lambda b: abs(b["mean_predicted"] - b["observed"]), default=None)
    worst = abs(worst_bin["mean_predicted"] - worst_bin["observed"]) if worst_bin else float("nan")
    # that gap in binomial standard errors: a bin of 20-40 poses is off by 0.08-0.11 at one error (P
    # near 0.5) from sampling alone, so a gap is a bias only where it is large in errors too
    worst_z = _bin_z(worst_bin) if worst_bin else float("nan")
    test = calibration_test(p, y)
    high, low = p >= HIGH_P, p < LOW_P
    out: dict[str, Any] = _json_clean(
        {
            "n_poses": int(y.size),
            "n_reachable": int(y.sum()),
            "base_rate": base,
            "precision_at_recall_90": prec90,
            "recall_at_recall_90": rec90,
            "threshold_at_recall_90": t90,
            "brier": float(np.mean((p - y) ** 2)) if y.size else float("nan"),
            "brier_base_rate": float(np.mean((base - y) ** 2)) if y.size else float("nan"),
            "auc": roc_auc(p, y),
            "calibration": bins,
            "worst_bin_gap": worst,
            "worst_bin_gap_z": worst_z,
            "calibration_test": test,
            "near_certain": {"count": int(high.sum()), "unreachable": int((high & ~y).sum())},
            "near_certain_miss_rate": float((high & ~y).sum() / high.sum()) if high.any() else None,
            "low_p": {"count": int(low.sum()), "reachable": int((low & y).sum())},
        }
    )
    return out


def calibration_test(p: FloatArray, y: BoolArray, bins: int = 10) -> dict[str, Any]:
    """Are the reliability bins (``calibration_table``'s) off the diagonal by more than sampling explains?

    A Hosmer-Lemeshow test on fresh poses: in each bin of at least ``MIN_BIN_POSES`` poses the reachable
    count against its expectation were every P right, ``z = (sum y - sum P) / sqrt(sum P (1 - P))``;
    ``chi2 = sum z^2`` over those bins with as many degrees of freedom (nothing was fitted on these
    poses), and its upper-tail ``p_value``. ``se`` is each bin's standard error of the observed rate
    (``sqrt(sum P (1 - P)) / n``): at 20-40 poses and P near 0.5 it is 0.08-0.11, so a calibrated table
    misses ``BIN_TOLERANCE`` in such a bin about every other time, and the test, not one gap, tells a
    bias from noise. ``bins`` lists ``bin_lo``, ``count``, ``z`` and ``se`` of the counted bins."""
    from scipy.stats import chi2

    p = np.asarray(p, dtype=np.float64)
    yf = np.asarray(y, dtype=np.float64)
    idx = bin_index(p, bins)
    rows, stat = [], 0.0
    for b in range(bins):
        sel = idx == b
        n = int(np.count_nonzero(sel))
        if n < MIN_BIN_POSES:
            continue
        # half a pose of variance at least: a bin whose every P is 0 or 1 gives a finite z
        var = max(float(np.sum(p[sel] * (1.0 - p[sel]))), 0.25)
        z = float((yf[sel].sum() - p[sel].sum()) / np.sqrt(var))
        stat += z * z
        rows.append({"bin_lo": b / bins, "count": n, "z": z, "se": float(np.sqrt(var) / n)})
    dof = len(rows)
    return {
        "chi2": stat,
        "dof": dof,
        "p_value": float(chi2.sf(stat, dof)) if dof else None,
        "bins": rows,
    }


def _bin_z(b: dict[str, Any]) -> float:
    """A reliability bin's gap in standard errors of its observed rate were P right (``mean_predicted``
    kept off 0 and 1 by half a pose, so an exact bin at 0 or 1 is not an infinite z)."""
    n = b["count"]
    p = min(max(b["mean_predicted"], 0.5 / n), 1.0 - 0.5 / n)
    return float(abs(b["observed"] - b["mean_predicted"]) / np.sqrt(p * (1.0 - p) / n))


def false_zero_report(p: FloatArray) -> dict[str, Any]:
    """How many of these reachable poses get P < ``LOW_P`` (and exactly 0)."""
    p = np.asarray(p, dtype=np.float64)
    n = int(p.size)
    low = int(np.count_nonzero(p < LOW_P))
    return {
        "n_poses": n,
        "p_below_0.05": low,
        "rate": low / n if n else None,
        "p_zero": int(np.count_nonzero(p == 0.0)),
        "p_quantiles": [float(x) for x in np.quantile(p, [0.01, 0.05, 0.5])] if n else None,
    }


def uniform_poses(table: ReachabilityTable, n: int, rng: np.random.Generator) -> FloatArray:
    """The build's accuracy-set sampling: a voxel uniform among those meeting the reach ball (the FK
    pre-pass's skipped ones included, as the build's report), a position uniform in it, a Haar-uniform
    orientation. Tables without the ball in their metadata: the IK-sampled voxels."""
    grid = table.metadata.get("grid") or {}
    region = (table.metadata.get("build") or {}).get("region")
    if "reach_center" in grid and "reach_radius" in grid:
        ball = table.grid.voxels_meeting_ball(
            np.asarray(grid["reach_center"], dtype=np.float64), float(grid["reach_radius"]), region
        )
        sampled = np.flatnonzero(ball | (table.voxel_attempts > 0))
    else:
        sampled = np.flatnonzero(table.voxel_attempts > 0)
    return random_poses_in_boxes(table.grid.lower_corner(rng.choice(sampled, size=n)), table.resolution, rng)


def labelled_sets(
    robot: Robot,
    table: ReachabilityTable,
    kin: ArmKinematics,
    oracle: IKOptions,
    n_uniform: int,
    n_region_per_kind: int,
    rng: np.random.Generator,
) -> dict[str, tuple[FloatArray, BoolArray]]:
    """Fresh oracle-labelled sets: ``uniform``, ``region_top``, ``region_side`` -> (poses, labels)."""
    region = regions.grasp_region(robot)
    out: dict[str, tuple[FloatArray, BoolArray]] = {}
    T = uniform_poses(table, n_uniform, rng)
    out["uniform"] = (T, kin.ik_batch(T, options=oracle, rng=int(rng.integers(2**62))).success)
    for kind in regions.KINDS:
        T = regions.region_poses(region, n_region_per_kind, kind, rng)
        out[f"region_{kind}"] = (T, kin.ik_batch(T, options=oracle, rng=int(rng.integers(2**62))).success)
    return out


#: ``side_by_approach`` bins: the approach's azimuth from the radial direction (from the first joint's
#: axis through the grasp point), its absolute value in [deg], and the approach's elevation in [deg].
SIDE_AZIMUTH_BINS = (0.0, 10.0, 20.0, 40.0, 60.0)
SIDE_ELEVATION_BINS = (-15.0, -5.0, 5.0, 15.0)


def side_by_approach(
    region: regions.GraspRegion, T: FloatArray, p: FloatArray, y: BoolArray
) -> list[dict[str, Any]]:
    """Side grasps by approach direction: per (relative azimuth, elevation) bin the pose count, the
    oracle's reachable fraction and the mean P. Where the table's voxel models are too smooth in
    orientation the two part in some bins (panda: a hand pointing straight out from the base, level or
    a little up, is unreachable about a quarter of the time, its neighbours nearly never)."""
    d = T[:, :2, 3] - region.center[:2]
    a = T[:, :3, 2]
    rel = np.rad2deg(np.abs(regions.wrap_angle(np.arctan2(a[:, 1], a[:, 0]) - np.arctan2(d[:, 1], d[:, 0]))))
    elev = np.rad2deg(np.arcsin(np.clip(a[:, 2], -1.0, 1.0)))
    rows: list[dict[str, Any]] = []
    for a0, a1 in itertools.pairwise(SIDE_AZIMUTH_BINS):
        for e0, e1 in itertools.pairwise(SIDE_ELEVATION_BINS):
            sel = (rel >= a0) & (rel < a1) & (elev >= e0) & (elev < e1)
            n = int(sel.sum())
            rows.append(
                {
                    "azimuth_deg": [a0, a1],
                    "elevation_deg": [e0, e1],
                    "n_poses": n,
                    "observed": float(y[sel].mean()) if n else None,
                    "mean_predicted": float(p[sel].mean()) if n else None,
                }
            )
    return rows


def region_report(
    robot: Robot,
    table: ReachabilityTable,
    kin: ArmKinematics,
    oracle: IKOptions,
    *,
    n_uniform: int = 5000,
    n_region_per_kind: int = 2500,
    n_fk_per_kind: int = 1000,
    seed: int = 0,
    extra_reachable: dict[str, FloatArray] | None = None,
) -> dict[str, Any]:
    """The report of the module docstring, on sets drawn from ``seed``; ``extra_reachable`` adds named
    sets of known-reachable poses to the false-zero block (e.g. a benchmark's goal hand poses)."""
    rng = np.random.default_rng(np.random.SeedSequence(seed, spawn_key=(0xE7A1,)))
    sets = labelled_sets(robot, table, kin, oracle, n_uniform, n_region_per_kind, rng)
    probs = {k: table.query(T).probability for k, (T, _) in sets.items()}
    report: dict[str, Any] = {"seed": seed, "region": regions.grasp_region(robot).describe()}
    report["uniform"] = set_report(probs["uniform"], sets["uniform"][1])
    p_reg = np.concatenate([probs["region_top"], probs["region_side"]])
    y_reg = np.concatenate([sets["region_top"][1], sets["region_side"][1]])
    report["grasp_region"] = set_report(p_reg, y_reg)
    report["grasp_region"]["by_kind"] = {
        kind: set_report(probs[f"region_{kind}"], sets[f"region_{kind}"][1]) for kind in regions.KINDS
    }
    report["grasp_region"]["side_by_approach"] = side_by_approach(
        regions.grasp_region(robot), sets["region_side"][0], probs["region_side"], sets["region_side"][1]
    )
    fk = regions.fk_region_poses(robot, kin, regions.grasp_region(robot), n_fk_per_kind, rng)
    fz: dict[str, Any] = {k: false_zero_report(table.query(T).probability) for k, T in fk.items()}
    allp = np.concatenate([table.query(T).probability for T in fk.values()])
    fz["all"] = false_zero_report(allp)
    for name, T in (extra_reachable or {}).items():
        fz[name] = false_zero_report(table.query(T).probability)
    report["false_zeros_fk_region"] = fz
    report["oracle"] = oracle.model_dump(mode="json")
    out: dict[str, Any] = _json_clean(report)
    return out
