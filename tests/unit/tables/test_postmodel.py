"""The post-model (format 3): the compiled tree walk against scikit-learn's own ``predict_proba``, the
frames kernel against the per-pose query, the guards (skip, floor, monotone in P), the load checks, and
a real tiny table fitted and served through ``load_table``."""

from __future__ import annotations

import functools
import shutil
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from gmmgrasp.errors import TableError
from gmmgrasp.jobs.recalibrate import recalibrate_table
from gmmgrasp.kinematics import kinematics_for
from gmmgrasp.reachability.prefilter import WristReach, wrist_reach
from gmmgrasp.robots import load_robot
from gmmgrasp.tables import load_table, read_table_file, write_table_file
from gmmgrasp.tables.calibration import (
    AUTO_POST_POSES_PER_VOXEL,
    MAX_AUTO_POST_POSES,
    MIN_AUTO_POST_POSES,
    auto_post_model_poses,
)
from gmmgrasp.tables.postmodel import (
    FEATURES,
    LOW_KEEP,
    MAX_SERVED_DEPTH,
    POST_ARRAYS,
    SKIP_BELOW,
    PostModel,
    check_post_arrays,
    check_post_map,
    features_kernel,
    fit_post_model,
    wrist_from_metadata,
    wrist_metadata,
    wrist_vector,
)
from gmmgrasp.tables.verify import render_report

CENTER = np.array([0.0, 0.0, 0.333])


@functools.cache
def _panda_reach() -> WristReach:
    return wrist_reach(kinematics_for(load_robot("panda")))


def _wrist() -> np.ndarray:
    return wrist_vector(_panda_reach())


def _poses(n: int, rng: np.random.Generator) -> np.ndarray:
    T = np.tile(np.eye(4), (n, 1, 1))
    T[:, :3, :3] = Rotation.random(n, random_state=rng).as_matrix()
    T[:, :3, 3] = rng.uniform([-0.8, -0.8, -0.2], [0.8, 0.8, 1.1], (n, 3))
    return T


@pytest.fixture(scope="module")
def fitted() -> tuple[PostModel, Any, np.ndarray, np.ndarray]:
    """A post-model fitted on a synthetic rule the table's P does not know: reachable when the P says so
    and the approach axis does not point away from the base."""
    rng = np.random.default_rng(5)
    T = _poses(6000, rng)
    p = rng.uniform(0.0, 1.0, size=(T.shape[0],))
    radial = np.einsum("ni,ni->n", T[:, :2, 2], T[:, :2, 3]) / np.linalg.norm(T[:, :2, 3], axis=1)
    y = (rng.uniform(size=p.size) < p) & (radial < 0.5)
    model, est, _ = fit_post_model(T, p, y, CENTER, _wrist(), seed=1)
    return model, est, T, p


#: A map after the trees, as ``fit_table_post_model`` fits one (monotone, over [0, 1]).
MAP_X = np.array([0.0, 0.2, 0.5, 0.9, 1.0])
MAP_Y = np.array([0.0, 0.1, 0.45, 0.8, 0.999])


def _reference(est: Any, T: np.ndarray, p: np.ndarray, mapped: bool = False) -> np.ndarray:
    q = est.predict_proba(features_kernel(T, p, CENTER, _wrist()))[:, 1]
    if mapped:
        q = np.interp(q, MAP_X, MAP_Y)
    return np.where(p < SKIP_BELOW, p, np.maximum(q, np.minimum(p, LOW_KEEP)))


def test_the_kernel_walks_the_trees_as_scikit_learn_does(fitted: tuple[PostModel, Any, Any, Any]) -> None:
    model, est, _, _ = fitted
    rng = np.random.default_rng(9)
    T = _poses(5000, rng)
    p = np.r_[rng.uniform(0.0, 1.0, 4000), np.zeros(500), rng.uniform(0.0, 2 * SKIP_BELOW, 500)]
    got = p.copy()
    model.apply(T, got)
    np.testing.assert_allclose(got, _reference(est, T, p), rtol=0, atol=1e-12)
    assert model.roots.size > 1 and np.ptp(got[p > 0.1]) > 0.5  # a real model, not a constant
    mapped = model.with_map(MAP_X, MAP_Y)
    got = p.copy()
    mapped.apply(T, got)
    np.testing.assert_allclose(got, _reference(est, T, p, mapped=True), rtol=0, atol=1e-12)
    trees = est.predict_proba(features_kernel(T, p, CENTER, _wrist()))[:, 1]
    np.testing.assert_allclose(mapped.tree_probability(T, p), trees, rtol=0, atol=1e-12)


def test_wrist_features_are_the_prefilter_distances() -> None:
    """The kernel's wrist point and elbow circle against ``WristReach`` (numpy, the sound rejection test):
    the margins are its distances less its bounds; the cosines are of unit vectors."""
    reach = _panda_reach()
    assert reach.elbow is not None
    T = _poses(2000, np.random.default_rng(21))
    F = features_kernel(T, np.full(T.shape[0], 0.5), CENTER, _wrist())
    at = {name: i for i, name in enumerate(FEATURES)}
    np.testing.assert_allclose(F[:, at["wrist_margin"]], reach.distance(T) - reach.radius, rtol=0, atol=1e-12)
    np.testing.assert_allclose(
        F[:, at["elbow_margin"]], reach.elbow_distance(T) - reach.elbow.radius, rtol=0, atol=1e-12
    )
    w = T[:, :3, 3] + T[:, :3, :3] @ reach.w_tcp - reach.center
    u = w / np.linalg.norm(w, axis=1)[:, None]
    for k, axis in enumerate("xyz"):
        along = np.einsum("ni,ni->n", T[:, :3, k], u)
        np.testing.assert_allclose(F[:, at[f"{axis}_along_wrist"]], along, rtol=0, atol=1e-12)
    np.testing.assert_allclose(F[:, at["wrist_elevation"]], u[:, 2], atol=1e-12)
    # metadata round trip, and a chain without an elbow circle has a constant elbow feature
    v = _wrist()
    np.testing.assert_array_equal(wrist_from_metadata(wrist_metadata(v)), v)
    flat = v.copy()
    flat[7:] = 0.0
    assert wrist_metadata(flat)["elbow"] is None
    assert np.all(features_kernel(T, np.full(T.shape[0], 0.5), CENTER, flat)[:, at["elbow_margin"]] == 0.0)
    bent = wrist_metadata(v)
    bent["elbow"]["a_tcp"] = [1.0, 1.0, 0.0]
    assert "unit" in str(wrist_from_metadata(bent))
    assert "wrist needs" in str(wrist_from_metadata({"w_tcp": [0.0, 0.0], "center": [0, 0, 0], "radius": 1}))
    assert "wrist needs" in str(wrist_from_metadata(None))


def test_it_learns_what_the_table_p_misses(fitted: tuple[PostModel, Any, Any, Any]) -> None:
    model, _, _, _ = fitted
    rng = np.random.default_rng(11)
    T = _poses(4000, rng)
    p = np.full(T.shape[0], 0.9)
    radial = np.einsum("ni,ni->n", T[:, :2, 2], T[:, :2, 3]) / np.linalg.norm(T[:, :2, 3], axis=1)
    q = p.copy()
    model.apply(T, q)
    assert q[radial < 0.3].mean() > 0.8 and q[radial > 0.7].mean() < 0.2


def test_skip_floor_and_monotone_in_p(fitted: tuple[PostModel, Any, Any, Any]) -> None:
    model, _, _, _ = fitted
    rng = np.random.default_rng(12)
    T = _poses(300, rng)
    grid = np.r_[0.0, np.geomspace(1e-5, 1.0, 60)]
    P = np.empty((T.shape[0], grid.size))
    for j, g in enumerate(grid):
        col = np.full(T.shape[0], g)
        model.apply(T, col)
        P[:, j] = col
    assert np.all(np.diff(P, axis=1) >= -1e-12)  # a higher table P never lowers the answer
    below = grid < SKIP_BELOW
    np.testing.assert_array_equal(P[:, below], np.broadcast_to(grid[below], P[:, below].shape))
    assert np.all(P[:, ~below] >= np.minimum(grid[~below], LOW_KEEP))
    # the floor is the skip's, not the maps' false-zero guard (0.05): poses the trees know to be out of
    # reach go under 0.01 from a table P of 0.01-0.05
    plausible = (grid > 0.01) & (grid < 0.05)
    assert LOW_KEEP == SKIP_BELOW and np.any(P[:, plausible] < 0.01)


def test_frames_kernel_matches_the_pose_kernel(fitted: tuple[PostModel, Any, Any, Any]) -> None:
    model, _, _, _ = fitted
    rng = np.random.default_rng(13)
    Tb, Tt = _poses(7, rng), _poses(40, rng)
    P = rng.uniform(0.0, 1.0, (7, 40))
    P[0, :5] = 0.0
    got = P.copy()
    model.apply_frames(Tb, Tt, got)
    T = np.einsum("nij,kjl->nkil", np.linalg.inv(Tb), Tt).reshape(-1, 4, 4)
    want = P.reshape(-1).copy()
    model.apply(np.ascontiguousarray(T), want)
    np.testing.assert_allclose(got.reshape(-1), want, rtol=0, atol=1e-12)


def test_bad_trees_are_named(fitted: tuple[PostModel, Any, Any, Any]) -> None:
    model, _, _, _ = fitted
    nodes, roots = model.nodes, model.roots
    assert check_post_arrays(nodes, roots) is None
    inner = int(np.flatnonzero(nodes[:, 0] >= 0)[1])
    cycle = nodes.copy()
    cycle[inner, 2] = inner  # a child that is its parent: a walk that never ends
    assert "after their parent" in str(check_post_arrays(cycle, roots))
    escape = nodes.copy()
    escape[0, 3] = roots[1]  # into the next tree
    assert "after their parent" in str(check_post_arrays(escape, roots))
    feature = nodes.copy()
    feature[inner, 0] = 99
    assert "features" in str(check_post_arrays(feature, roots))
    nan = nodes.copy()
    nan[inner, 1] = np.nan
    assert "finite" in str(check_post_arrays(nan, roots))
    deep = np.zeros((2 * MAX_SERVED_DEPTH + 3, 5))  # a caterpillar: inner node 2 j, its leaf 2 j + 1
    deep[:, 0] = -1.0
    for j in range(MAX_SERVED_DEPTH + 1):
        deep[2 * j] = [0.0, 0.5, 2 * j + 1, 2 * j + 2, 0.0]
    assert "at most" in str(check_post_arrays(deep, np.array([0], dtype=np.int32)))
    assert check_post_arrays(deep[2:], np.array([0], dtype=np.int32)) is not None  # children off the array
    assert "post_roots" in str(check_post_arrays(nodes, roots[::-1].copy()))
    assert "post_roots" in str(check_post_arrays(nodes, roots[:0]))
    good = np.c_[MAP_X, MAP_Y]
    assert check_post_map(good) is None
    assert "rise strictly" in str(check_post_map(good[::-1].copy()))
    assert "rise strictly" in str(check_post_map(good[1:]))
    falling = good.copy()
    falling[2, 1] = 0.05
    assert "non-decreasing" in str(check_post_map(falling))
    assert "finite" in str(check_post_map(np.full((3, 2), np.nan)))


def test_a_tiny_table_carries_and_serves_its_post_model(tiny_post_table_path: Path, tmp_path: Path) -> None:
    """The build fits it (format 3); the table serves it; a damaged or mislabelled one does not load."""
    robot = load_robot("panda")
    table = load_table(tiny_post_table_path, robot)
    meta = table.metadata
    assert meta["format_version"] == 3 and table.post_model is not None
    assert meta["post_model"]["fit"]["fit_stream"] != meta["recalibration"]["fit_stream"]
    assert f"post-model  {table.post_model.roots.size} trees" in render_report(table, ["all"])
    arrays, metadata = read_table_file(tiny_post_table_path)
    plain = {k: v for k, v in arrays.items() if k not in POST_ARRAYS}
    meta2 = {k: v for k, v in metadata.items() if k != "post_model"}
    meta2["format_version"] = 2
    write_table_file(tmp_path / "plain.npz", plain, meta2)
    without = load_table(tmp_path / "plain.npz", robot)
    T = _poses(3000, np.random.default_rng(3))
    T[:, :3, 3] = np.random.default_rng(4).uniform([0.25, -0.25, 0.0], [0.75, 0.25, 0.75], (3000, 3))
    p_plain = without.query(T).probability
    want = p_plain.copy()
    table.post_model.apply(T, want)
    got = table.query(T).probability
    np.testing.assert_array_equal(got, want)
    assert np.any(np.abs(got - p_plain) > 1e-3)
    frames = table.query_from_frames(np.eye(4)[None], T)[0]
    np.testing.assert_allclose(frames, got, rtol=0, atol=1e-12)

    bad = dict(arrays)
    nodes = bad["post_nodes"].copy()
    nodes[int(np.flatnonzero(nodes[:, 0] >= 0)[0]), 2] = 0.0
    bad["post_nodes"] = nodes
    write_table_file(tmp_path / "cycle.npz", bad, metadata)
    with pytest.raises(TableError, match="after their parent"):
        load_table(tmp_path / "cycle.npz", robot)
    old = dict(metadata)
    old["format_version"] = 2
    write_table_file(tmp_path / "old.npz", arrays, old)
    with pytest.raises(TableError, match="format version 3"):
        load_table(tmp_path / "old.npz", robot)
    half = {k: v for k, v in arrays.items() if k != "post_roots"}
    write_table_file(tmp_path / "half.npz", half, metadata)
    with pytest.raises(TableError, match="needs post_nodes, post_roots, post_map"):
        load_table(tmp_path / "half.npz", robot)
    # a post-model over other features (an earlier format-3 reader's) is refused, not misread
    other = {**metadata, "post_model": {**metadata["post_model"], "features": list(FEATURES[:13])}}
    write_table_file(tmp_path / "features.npz", arrays, other)
    with pytest.raises(TableError, match="refit the post-model"):
        load_table(tmp_path / "features.npz", robot)
    nowrist = {**metadata, "post_model": {**metadata["post_model"], "wrist": {"radius": 1.0}}}
    write_table_file(tmp_path / "wrist.npz", arrays, nowrist)
    with pytest.raises(TableError, match="wrist needs"):
        load_table(tmp_path / "wrist.npz", robot)


def test_recalibrate_table_fits_and_drops_the_post_model(tiny_table_path: Path, tmp_path: Path) -> None:
    out = tmp_path / tiny_table_path.name
    shutil.copy(tiny_table_path, out)
    meta = recalibrate_table(out, uniform_poses=600, region_poses_per_kind=300, report_poses=400,
                             post_model_poses=2000, command="t")  # fmt: skip
    assert meta["format_version"] == 3 and meta["post_model"]["fit"]["fit_poses"] >= 200
    assert load_table(out).post_model is not None
    # a post-model this reader refuses (an earlier reader's features) does not stop the refit replacing it
    arrays, metadata = read_table_file(out)
    metadata["post_model"]["features"] = list(FEATURES[:13])
    write_table_file(out, arrays, metadata)
    with pytest.raises(TableError, match="refit the post-model"):
        load_table(out)
    meta = recalibrate_table(
        out, uniform_poses=600, region_poses_per_kind=300, report_poses=400, post_model_poses=0, command="t"
    )
    arrays, _ = read_table_file(out)
    assert meta["format_version"] == 2 and "post_model" not in meta and "post_nodes" not in arrays
    assert load_table(out).post_model is None


def test_the_default_fit_size_follows_the_table() -> None:
    """16 uniform poses per modelled voxel, at most 400,000 (every shipped table), none for a table of a
    few dozen voxels (the README's new-robot table: 27)."""
    assert auto_post_model_poses(27) == auto_post_model_poses(12) == auto_post_model_poses(62) == 0
    assert auto_post_model_poses(100) == 1600
    assert auto_post_model_poses(28_526) == auto_post_model_poses(49_556) == 400_000


def test_the_commands_state_the_default_fit_size() -> None:
    """build-table's and recalibrate-table's --post-model-poses help says the defaults the fit uses."""
    from gmmgrasp.cli import _POST_POSES_HELP

    stated = (
        f"{AUTO_POST_POSES_PER_VOXEL} per voxel with a model, at most {MAX_AUTO_POST_POSES:,}, "
        f"none below {MIN_AUTO_POST_POSES}"
    )
    assert stated in _POST_POSES_HELP
