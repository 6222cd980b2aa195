"""Per-class score calibration (table format 2): no clipped Bayes estimate, no hard floor.

Format-1 tables pass a clipped Bayes probability through one isotonic map. In mostly reachable voxels
the complement form ``1 - clip((1 - r_v) p_u / (Z_u h), 0, 1)`` is 0 wherever the unreachable
mixture's density exceeds the voxel's mass, so the map's first knot (0.0122 on panda) became a floor
on which reachable poses sat. Format 2 scores each pose by an unclipped log-odds
(``_kernels.class_score``: the reachable mixture's Bayes log-ratio in voxels with one model, the
two-class log-odds of the reachable and the unreachable mixtures where both exist) and maps it to P
by one monotone map per voxel class (``_kernels.SCORE_SPAN`` lays them out in ``calib_x`` /
``calib_y``). The maps are fitted on fresh oracle-labelled poses (uniform and grasp-region), never the
poses a report is measured on: for an interpolating table through the interpolation, so that the P
served (a weighted mean of up to 4 voxels' mapped scores) has the least squared error
(``fit_interpolated_maps``); else isotonic on each pose's own voxel. The GMMs are not refitted, so a
shipped table is recalibrated in seconds (``gmmgrasp recalibrate-table``; ``build-table`` fits the same
maps the same way).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np
import numpy.typing as npt

from gmmgrasp.kinematics import ArmKinematics, IKOptions
from gmmgrasp.reachability import _kernels as K  # noqa: N812  # K reads as the kernels' namespace
from gmmgrasp.reachability.prefilter import wrist_reach
from gmmgrasp.robots import Robot
from gmmgrasp.tables import regions
from gmmgrasp.tables.evaluate import labelled_sets
from gmmgrasp.tables.postmodel import POST_ARRAYS, SKIP_BELOW, fit_post_model, wrist_vector
from gmmgrasp.tables.table import ReachabilityTable

FloatArray = npt.NDArray[np.float64]
BoolArray = npt.NDArray[np.bool_]
IntArray = npt.NDArray[np.int64]

#: Fewer fit poses of a class than this (or only one label among them): its map is the model's own
#: probability (``sigmoid`` of the two-class log-odds; ``min(e^score, 1)`` for the one-model class).
MIN_CLASS_POSES = 50
#: Fewer post-model fit poses than this (with P >= ``postmodel.SKIP_BELOW``): no post-model.
MIN_POST_POSES = 200
#: ``auto_post_model_poses``: uniform fit poses per voxel with a model, at most ``MAX_AUTO_POST_POSES``
#: (none below ``MIN_AUTO_POST_POSES``: under 63 voxels). baxter_left, 160,000 fresh uniform poses, the
#: same trees: 200,000 -> 400,000 uniform fit poses took the uniform Brier 0.0086 -> 0.0077 (panda and
#: ur5 0.0029 -> 0.0023, 0.0033 -> 0.0030 on 20,000); the unreachable share of P >= 0.9 stayed near 1 %.
#: Labelling them costs a few more minutes per table.
AUTO_POST_POSES_PER_VOXEL = 16
MAX_AUTO_POST_POSES = 400_000
MIN_AUTO_POST_POSES = 1000
#: The share of the post-model's fit poses kept out of the trees to fit the map after them, and its knots.
MAP_HOLDOUT = 0.2
MAP_KNOTS = 24
#: Knots of a fallback map.
FALLBACK_KNOTS = 81
#: A post-interpolation map keeps ``P >= min(P_interpolated, LOW_KEEP)``.
LOW_KEEP = 0.05
#: Knots (score quantiles) of a map fitted through the interpolation (``fit_interpolated_maps``).
INTERPOLATED_KNOTS = 32
#: Seed stream of the fit poses (next to ``gmmgrasp.jobs.chunk``'s streams 0-3): never a report's poses.
FIT_STREAM = 4
#: Seed stream of the post-model's fit poses (``fit_table_post_model``): neither the maps' nor a report's.
POST_FIT_STREAM = 5


def class_scores(table: ReachabilityTable, T: FloatArray) -> tuple[IntArray, FloatArray]:
    """(class, score) per pose ``(N, 4, 4)``: class ``-1`` outside the model (P = 0), else the voxel
    class of ``_kernels.SCORE_SPAN`` and its unclipped score (``-inf`` outside the chart's domain)."""
    q = table.query(T)
    n = T.shape[0]
    cls = np.full(n, -1, dtype=np.int64)
    score = np.full(n, -np.inf)
    ws = np.flatnonzero(q.in_workspace)
    if ws.size == 0:
        return cls, score
    s = table.voxel_slot[q.voxel[ws]].astype(np.int64)
    R = np.ascontiguousarray(T[ws, :3, :3])
    x = K.coords_batch(R, table.rep.code, table.slot_ref_quat[s], table.rep.dim)
    lh = K.log_haar_batch(x, table.rep.code)
    lr = K.mixture_logpdf_batch(x, s, table._log_coef, table._kmeans, table._prec)
    lr = np.where(table._uniform[s], lh, lr)
    cm = table.slot_c_n_components[s]
    lu = K.mixture_logpdf_batch(x, np.where(cm > 0, s, -1), table._c_log_coef, table._c_kmeans, table._c_prec)
    lu = np.where(cm == 0, lh, lu)
    with np.errstate(invalid="ignore"):
        one = lr - lh + table._log_scale[s]
        a = lr + table._log_scale[s]
        b = lu + table._c_log_scale[s]
        two = np.where(a == -np.inf, -np.inf, np.where(b == -np.inf, np.inf, a - b))
    sc = np.where(cm >= 0, two, one)
    sc = np.where(np.isfinite(lh), sc, -np.inf)
    cls[ws] = (cm >= 0).astype(np.int64)
    score[ws] = sc
    return cls, score


def _fallback_p(c: int, z: FloatArray) -> FloatArray:
    """The models' own probability at class-``c`` scores ``z``: the two-class log-odds' sigmoid, or
    ``min(e^z, 1)`` for the one-model class."""
    with np.errstate(over="ignore"):
        return 1.0 / (1.0 + np.exp(-z)) if c == 1 else np.minimum(np.exp(z), 1.0)


def _fallback(c: int) -> tuple[FloatArray, FloatArray]:
    z = np.linspace(-K.SCORE_SPAN, K.SCORE_SPAN, FALLBACK_KNOTS)
    return z, _fallback_p(c, z)


def _class_map(
    z: FloatArray, y: BoolArray, lo: float = -K.SCORE_SPAN, hi: float = K.SCORE_SPAN
) -> tuple[FloatArray, FloatArray, dict[str, Any]]:
    """Isotonic map of clamped scores ``z`` to labels ``y``, extended to the band edges, strictly
    increasing (a 1e-3 slope keeps the ranking of the scores), kept off 0 and 1 by half a pose."""
    from sklearn.isotonic import IsotonicRegression

    iso = IsotonicRegression(y_min=0.0, y_max=1.0, increasing=True, out_of_bounds="clip")
    iso.fit(z, y.astype(np.float64))
    xs, first = np.unique(np.asarray(iso.X_thresholds_, dtype=np.float64), return_index=True)
    ys = np.asarray(iso.y_thresholds_, dtype=np.float64)[first]
    edge = 0.5 / z.size
    ys = np.clip(np.maximum.accumulate(ys), edge, 1.0 - edge)
    if xs[0] > lo:
        xs, ys = np.r_[lo, xs], np.r_[ys[0], ys]
    if xs[-1] < hi:
        xs, ys = np.r_[xs, hi], np.r_[ys, ys[-1]]
    ys = (ys + 1e-3 * (xs - lo) / (hi - lo)) / (1.0 + 1e-3)
    return xs, ys, {"poses": int(z.size), "reachable": int(y.sum()), "knots": int(xs.size)}


def simplex_corners(table: ReachabilityTable, T: FloatArray) -> tuple[FloatArray, IntArray, FloatArray]:
    """What an interpolating query (``_kernels.interpolated_probability``) reads for each pose ``(N, 4, 4)``:
    the weights ``(N, 4)`` of the 4 voxel centres of the Kuhn simplex around its position, and each
    corner's class (``-1``: no model there, P = 0) and clamped class score for the pose's orientation
    (``class_scores`` of the pose moved to that centre), so that the served P is
    ``sum_k w_k map_class_k(score_k)``."""
    n = T.shape[0]
    f = (T[:, :3, 3] - table.grid.origin) / table.resolution - 0.5
    i0 = np.floor(f)
    frac = f - i0
    order = np.argsort(-frac, axis=1, kind="stable")  # the kernel's walk: decreasing fraction, ties by axis
    fs = np.take_along_axis(frac, order, axis=1)
    w = np.c_[1.0 - fs[:, 0], fs[:, 0] - fs[:, 1], fs[:, 1] - fs[:, 2], fs[:, 2]]
    cls = np.full((n, 4), -1, dtype=np.int64)
    z = np.full((n, 4), -K.SCORE_SPAN)
    corner = i0.copy()
    rows = np.arange(n)
    for k in range(4):
        if k > 0:
            corner[rows, order[:, k - 1]] += 1
        T2 = T.copy()
        T2[:, :3, 3] = table.grid.origin + (corner + 0.5) * table.resolution
        c, sc = class_scores(table, T2)
        cls[:, k] = np.where(w[:, k] > 0.0, c, -1)
        z[:, k] = np.clip(sc, -K.SCORE_SPAN, K.SCORE_SPAN)
    return w, cls, z


def _hat_columns(z: FloatArray, xs: FloatArray) -> tuple[IntArray, FloatArray]:
    """Left knot index and the right knot's share of each value's piecewise-linear interpolation."""
    j = np.clip(np.searchsorted(xs, z, side="right") - 1, 0, xs.size - 2)
    t = np.clip((z - xs[j]) / (xs[j + 1] - xs[j]), 0.0, 1.0)
    return j, t


def fit_interpolated_maps(
    w: FloatArray, cls: IntArray, z: FloatArray, y: BoolArray, knots: int = INTERPOLATED_KNOTS
) -> tuple[list[tuple[FloatArray, FloatArray]], dict[str, Any]]:
    """One monotone piecewise-linear map per class, fitted so that the *interpolated* P (the weighted sum
    of the corners' mapped scores, ``simplex_corners``) has the least squared error to the labels ``y``
    (the Brier score of what is served). The interpolation averages up to 4 voxels' answers, which pulls
    sharp reachability edges towards the middle: maps fitted on each pose's own voxel (isotonic) are then
    too high where P is low and too low where it is high. Knots at quantiles of the class's scores;
    monotone by construction (non-negative increments, non-negative least squares); kept in
    ``[edge, 1 - edge]`` (half a pose), never below ``min(model probability, LOW_KEEP)``, and strictly
    increasing by a 1e-3 slope, as ``_class_map``."""
    from scipy.optimize import nnls

    n = y.size
    lo, hi = -K.SCORE_SPAN, K.SCORE_SPAN
    maps: list[tuple[FloatArray, FloatArray]] = []
    blocks: list[FloatArray] = []
    fixed = np.zeros(n)
    info: dict[str, Any] = {}
    fitted: list[int] = []
    for c in range(K.SCORE_CLASSES):
        sel = (cls == c) & (w > 0.0)
        name = ("reachable model only", "with complement model")[c]
        owner = sel.any(axis=1)
        if owner.sum() < MIN_CLASS_POSES or y[owner].all() or not y[owner].any():
            xs, ys = _fallback(c)
            j, t = _hat_columns(z[sel], xs)
            np.add.at(fixed, np.nonzero(sel)[0], w[sel] * ((1.0 - t) * ys[j] + t * ys[j + 1]))
            maps.append((xs, ys))
            info[name] = {"poses": int(owner.sum()), "fallback": "model probability"}
            continue
        inner = np.unique(np.quantile(z[sel], np.linspace(0.0, 1.0, knots)))
        xs = np.unique(np.r_[lo, inner, hi])
        A = np.zeros((n, xs.size))
        j, t = _hat_columns(z[sel], xs)
        r = np.nonzero(sel)[0]
        np.add.at(A, (r, j), w[sel] * (1.0 - t))
        np.add.at(A, (r, j + 1), w[sel] * t)
        # y_c = cumsum(d), d >= 0: column m of the increments' design is the sum of A's columns >= m
        blocks.append(np.cumsum(A[:, ::-1], axis=1)[:, ::-1])
        maps.append((xs, np.zeros(xs.size)))
        fitted.append(c)
        info[name] = {"poses": int(owner.sum()), "reachable": int(y[owner].sum()), "knots": int(xs.size)}
    if blocks:
        d, _ = nnls(
            np.hstack(blocks), y.astype(np.float64) - fixed, maxiter=50 * sum(b.shape[1] for b in blocks)
        )
        at = 0
        edge = 0.5 / max(n, 1)
        for c in fitted:
            xs = maps[c][0]
            ys = np.clip(np.cumsum(d[at : at + xs.size]), edge, 1.0 - edge)
            at += xs.size
            # never below min(the models' own probability, LOW_KEEP): least squares may push a whole
            # low-score stretch to ~0 where most fit poses are unreachable, and the reachable poses
            # there became near-zeros (panda, FK-generated grasp-region poses: 0/2000 -> 5/2000 < 0.05)
            grid = np.union1d(xs, np.arange(lo, 0.0, 0.25))
            floor = np.minimum(_fallback_p(c, grid), LOW_KEEP)
            xs, ys = grid, np.maximum(np.interp(grid, xs, ys), floor)
            ys = (ys + 1e-3 * (xs - lo) / (hi - lo)) / (1.0 + 1e-3)
            maps[c] = (xs, ys)
    return maps, info


def _smooth_map(
    p: FloatArray, y: BoolArray, knots: int = 12
) -> tuple[FloatArray, FloatArray, dict[str, Any]]:
    """Monotone piecewise-linear least-squares map of ``p`` in [0, 1] to labels ``y`` (knots at quantiles
    of ``p``): an isotonic fit's steps without its overfitting to the fit poses."""
    from scipy.optimize import nnls

    xs = np.unique(np.r_[0.0, np.quantile(p, np.linspace(0.0, 1.0, knots)), 1.0])
    A = np.zeros((p.size, xs.size))
    j, t = _hat_columns(p, xs)
    r = np.arange(p.size)
    np.add.at(A, (r, j), 1.0 - t)
    np.add.at(A, (r, j + 1), t)
    d, _ = nnls(np.cumsum(A[:, ::-1], axis=1)[:, ::-1], y.astype(np.float64))
    ys = np.clip(np.cumsum(d), 0.0, 1.0)
    ys = (ys + 1e-3 * xs) / (1.0 + 1e-3)
    return xs, ys, {"poses": int(p.size), "reachable": int(y.sum()), "knots": int(xs.size)}


def uncalibrated(arrays: Mapping[str, npt.NDArray[Any]], metadata: dict[str, Any]) -> ReachabilityTable:
    """The table of ``arrays`` without its recalibration, interpolation and post-model (the models' own
    answer)."""
    a, meta = without_post_model(arrays, metadata)
    a["calib_x"] = np.zeros(0, np.float32)
    a["calib_y"] = np.zeros(0, np.float32)
    meta.pop("query", None)
    return ReachabilityTable(a, meta, None)


def without_post_model(
    arrays: Mapping[str, npt.NDArray[Any]], metadata: dict[str, Any]
) -> tuple[dict[str, npt.NDArray[Any]], dict[str, Any]]:
    """Copies of a table's arrays and metadata without its post-model (format 2 at most)."""
    a = {k: v for k, v in arrays.items() if k not in POST_ARRAYS}
    meta = {k: v for k, v in metadata.items() if k != "post_model"}
    if "post_model" in metadata:
        meta["format_version"] = 2
    return a, meta


def fit_score_calibration(
    arrays: Mapping[str, npt.NDArray[Any]],
    metadata: dict[str, Any],
    T: FloatArray,
    y: BoolArray,
    interpolate: bool = True,
    post_maps: bool = False,
) -> tuple[npt.NDArray[np.float32], npt.NDArray[np.float32], dict[str, Any]]:
    """The score-mode ``calib_x`` / ``calib_y`` for the table of ``arrays`` / ``metadata``, fitted on
    poses ``T`` with oracle labels ``y``: with ``interpolate``, one monotone map per class fitted through
    the interpolation (``fit_interpolated_maps``: least squares of the served P); without, one isotonic
    map per class on each pose's own voxel. ``post_maps`` (with ``interpolate``): plus one monotone
    least-squares map per approach direction after the interpolation (``_kernels.POST_OFFSET``), kept at
    or above ``min(P, LOW_KEEP)`` (without that bound they pushed 0.5 % of panda's FK-generated reachable
    grasp-region poses under 0.05). Measured (bench/table_accuracy.py, README "Tables"): the post maps
    lower the grasp-region Brier further but put more unreachable poses at P >= 0.9 (panda uniform
    8/1294 -> 15/1395, baxter_left grasp region 3/1652 -> 12/1842), so they are off by default."""
    bayes = uncalibrated(arrays, metadata)
    xs_all, ys_all = [], []
    info: dict[str, Any]
    if interpolate:
        maps, classes = fit_interpolated_maps(*simplex_corners(bayes, T), y)
        info = {"method": "class-score least squares through the interpolation", "classes": classes}
        for c, (xs, ys) in enumerate(maps):
            xs_all.append(xs + c * K.SCORE_BAND)
            ys_all.append(ys)
    else:
        cls, score = class_scores(bayes, T)
        z = np.clip(score, -K.SCORE_SPAN, K.SCORE_SPAN)
        info = {"method": "class-score isotonic", "classes": {}}
        for c in range(K.SCORE_CLASSES):
            sel = cls == c
            name = ("reachable model only", "with complement model")[c]
            if sel.sum() < MIN_CLASS_POSES or y[sel].all() or not y[sel].any():
                xs, ys = _fallback(c)
                info["classes"][name] = {"poses": int(sel.sum()), "fallback": "model probability"}
            else:
                xs, ys, info["classes"][name] = _class_map(z[sel], y[sel])
            xs_all.append(xs + c * K.SCORE_BAND)
            ys_all.append(ys)
    # float32 rounding keeps the knots ascending (the consistency check) and the first one negative
    cx = np.maximum.accumulate(np.concatenate(xs_all).astype(np.float32))
    cy = np.concatenate(ys_all).astype(np.float32)
    if interpolate and post_maps:
        # one map per approach direction on the interpolated P, fitted on the same poses
        a, meta = without_post_model(arrays, metadata)
        a["calib_x"], a["calib_y"] = cx, cy
        meta["format_version"] = max(int(meta.get("format_version", 1)), 2)
        meta["query"] = {"position": "simplex"}
        p = ReachabilityTable(a, meta, None).query(T).probability
        az = T[:, 2, 2]
        b = np.where(az < -K.APPROACH_Z, 0, np.where(az > K.APPROACH_Z, 2, 1))
        info["post_interpolation"] = {}
        for k, name in enumerate(("approach down", "approach sideways", "approach up")):
            sel = (p > 0.0) & (b == k)
            if sel.sum() >= MIN_CLASS_POSES and y[sel].any() and not y[sel].all():
                xs, ys, info["post_interpolation"][name] = _smooth_map(p[sel], y[sel])
                # never below LOW_KEEP where the interpolation is at or above it: a reachable pose the
                # models rate >= LOW_KEEP is not made a near-zero (costs <= LOW_KEEP in the lowest bin)
                grid = np.union1d(xs, np.linspace(0.0, 1.0, 201))
                ys = np.maximum(np.interp(grid, xs, ys), np.minimum(grid, LOW_KEEP))
                xs = grid
            else:
                xs, ys = np.array([0.0, 1.0]), np.array([0.0, 1.0])
                info["post_interpolation"][name] = {"poses": int(sel.sum()), "fallback": "identity"}
            cx = np.r_[cx, (xs + K.POST_OFFSET + k * K.SCORE_BAND).astype(np.float32)]
            cy = np.r_[cy, ys.astype(np.float32)]
    info["knots"] = int(cx.size)
    return cx, cy, info


def _fit_poses(
    robot: Robot, table: ReachabilityTable, kin: ArmKinematics, oracle: IKOptions, n_uniform: int,
    n_region_per_kind: int, rng: np.random.Generator,
) -> tuple[dict[str, tuple[FloatArray, BoolArray]], FloatArray, BoolArray]:  # fmt: skip
    """``evaluate.labelled_sets`` and all their poses and labels, concatenated (a fit's poses)."""
    sets = labelled_sets(robot, table, kin, oracle, n_uniform, n_region_per_kind, rng)
    T = np.concatenate([T for T, _ in sets.values()])
    y = np.concatenate([y for _, y in sets.values()])
    return sets, T, y


def calibrate_table_arrays(
    robot: Robot,
    kin: ArmKinematics,
    oracle: IKOptions,
    arrays: Mapping[str, npt.NDArray[Any]],
    metadata: dict[str, Any],
    *,
    seed: int,
    uniform_poses: int,
    region_poses_per_kind: int,
    interpolate: bool = True,
    post_maps: bool = False,
) -> tuple[npt.NDArray[np.float32], npt.NDArray[np.float32], dict[str, Any]]:
    """The format-2 calibration of a table's models, as ``build-table`` and ``recalibrate-table`` fit it:
    fresh fit poses from ``SeedSequence(seed, (FIT_STREAM,))`` (``uniform_poses`` as the build's accuracy
    set draws them, ``region_poses_per_kind`` grasp-region top and side grasps), labelled by ``oracle``,
    then ``fit_score_calibration``. Returns ``calib_x``, ``calib_y`` and the fit's record (method, per
    class poses and knots, fit pose counts)."""
    bayes = uncalibrated(arrays, metadata)
    rng = np.random.default_rng(np.random.SeedSequence(seed, spawn_key=(FIT_STREAM,)))
    sets, T_fit, y_fit = _fit_poses(robot, bayes, kin, oracle, uniform_poses, region_poses_per_kind, rng)
    cx, cy, info = fit_score_calibration(arrays, metadata, T_fit, y_fit, interpolate, post_maps)
    info.update(
        {
            "fit_poses": {k: int(y.size) for k, (_, y) in sets.items()},
            "fit_reachable": {k: int(y.sum()) for k, (_, y) in sets.items()},
            "fit_seed": seed,
            "fit_stream": FIT_STREAM,
        }
    )
    return cx, cy, info


def auto_post_model_poses(n_slots: int) -> int:
    """The default post-model fit size of a table with ``n_slots`` modelled voxels: 16 uniform poses per
    voxel, at most 400,000 (every shipped table), 0 below 1000 (a table of a few dozen voxels, like
    the README's new-robot one, has too little to fit trees on, and labelling would cost it minutes)."""
    n = min(AUTO_POST_POSES_PER_VOXEL * n_slots, MAX_AUTO_POST_POSES)
    return n if n >= MIN_AUTO_POST_POSES else 0


def fit_table_post_model(
    robot: Robot,
    kin: ArmKinematics,
    oracle: IKOptions,
    arrays: Mapping[str, npt.NDArray[Any]],
    metadata: dict[str, Any],
    *,
    seed: int,
    uniform_poses: int | None = None,
) -> tuple[dict[str, npt.NDArray[Any]], dict[str, Any]] | None:
    """The post-model (``gmmgrasp.tables.postmodel``) of an interpolating format-2 table (``arrays``
    with its score maps, ``metadata``; any post-model of it is ignored). Fresh fit poses from
    ``SeedSequence(seed, (POST_FIT_STREAM,))``: ``uniform_poses`` as the build's accuracy set draws them
    (None: ``auto_post_model_poses``) and half as many grasp-region top and side grasps each, labelled
    by ``oracle``, with the table's served P. The trees are fitted on ``1 - MAP_HOLDOUT`` of them, the
    monotone map after the trees on the rest. Returns the arrays (``postmodel.POST_ARRAYS``) and
    ``metadata["post_model"]``; None when the count is 0, or either part has fewer than
    ``MIN_POST_POSES`` poses with P >= ``postmodel.SKIP_BELOW`` or only one label among them (a tiny
    table: nothing to learn)."""
    a, meta = without_post_model(arrays, metadata)
    meta["format_version"] = max(int(meta.get("format_version", 1)), 2)
    meta["query"] = {"position": "simplex"}
    table = ReachabilityTable(a, meta, None)
    if uniform_poses is None:
        uniform_poses = auto_post_model_poses(table.n_slots)
    if uniform_poses == 0:
        return None
    rng = np.random.default_rng(np.random.SeedSequence(seed, spawn_key=(POST_FIT_STREAM,)))
    sets, T, y = _fit_poses(robot, table, kin, oracle, uniform_poses, uniform_poses // 2, rng)
    p = table.query(T).probability
    # the trees on most poses, their map on the rest: boosting fits its own poses closer than fresh ones
    # (baxter_left, fresh uniform poses: P >= 0.9 served 0.989 on average, 0.972-0.981 reachable)
    hold = rng.uniform(size=y.size) < MAP_HOLDOUT
    fit = p >= SKIP_BELOW
    for part in (fit & ~hold, fit & hold):
        if part.sum() < MIN_POST_POSES or y[part].all() or not y[part].any():
            return None
    center = regions.grasp_region(robot).center
    wrist = wrist_vector(wrist_reach(kin))
    model, _, info = fit_post_model(T[~hold], p[~hold], y[~hold], center, wrist, seed=seed)
    sel = hold & fit
    xs, ys, info["map"] = _smooth_map(model.tree_probability(T[sel], p[sel]), y[sel], knots=MAP_KNOTS)
    model = model.with_map(xs, ys)
    info.update(
        {
            "fit_sets": {k: int(y.size) for k, (_, y) in sets.items()},
            "map_holdout": MAP_HOLDOUT,
            "fit_seed": seed,
            "fit_stream": POST_FIT_STREAM,
        }
    )
    return model.arrays(), {**model.describe(), "fit": info}
