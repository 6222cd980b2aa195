"""The fast scoring (the table's orientation lookup) against the exact query, and the exact ranking."""

from __future__ import annotations

import math

import numpy as np
from placement_scene import CAN
from scipy.spatial.transform import Rotation

from gmmgrasp import grasps, placement
from gmmgrasp.collision import Box
from gmmgrasp.collision.scene import pose_matrix
from gmmgrasp.placement import PlacementOptions, place_base
from gmmgrasp.reachability import _kernels as K  # noqa: N812  # K reads as the kernels' namespace
from gmmgrasp.robots import Robot
from gmmgrasp.tables import ReachabilityTable
from gmmgrasp.tables.lookup import OrientationLookup

#: What the lookup promises on random base x grasp pairs, absolute error (measured on the shipped panda
#: table, bases 0.2-0.9 m from the can, nearly every pair in a modelled voxel: mean 0.026 / 0.029 per
#: pair upright / tilted, p95 0.14 / 0.15; mean 0.002 / 0.013 on a base's max over 64 grasps).
MEAN_PAIR_TOLERANCE = 0.04
P95_PAIR_TOLERANCE = 0.2
MEAN_BASE_TOLERANCE = 0.03


def _build_rows_hit(table: ReachabilityTable, T_map_base: np.ndarray, T_map_tcp: np.ndarray) -> None:
    """Build the lookup rows of the voxels these pairs land in (the whole table takes ~30 s)."""
    T_base_tcp = (np.linalg.inv(T_map_base)[:, None] @ T_map_tcp[None]).reshape(-1, 4, 4)
    v = table.query(T_base_tcp).voxel
    slots = table.voxel_slot[v[v >= 0]]
    lookup = table.orientation_lookup()
    todo = np.unique(slots[slots >= 0]).astype(np.int64)
    lookup.build(todo[~lookup.built[todo]])


def _problem(panda: Robot, rng: np.random.Generator, n: int, upright: bool) -> tuple[np.ndarray, np.ndarray]:
    """``n`` bases within reach of a can at 0.75 m, arm frames ``(n, 4, 4)``, and 64 of its grasps."""
    base = panda.spec.mobile_base
    assert base is not None
    T_obj = pose_matrix([0.0, 0.0, 0.75 + CAN.height / 2])
    r, a = rng.uniform(0.2, 0.9, n), rng.uniform(-math.pi, math.pi, n)
    xy = np.stack([r * np.cos(a), r * np.sin(a)], axis=1)
    T_map_base = placement.mobile_poses(xy, rng.uniform(-math.pi, math.pi, n))
    T_map_base = T_map_base @ placement.mount_transform(base, base.mount_height)
    if not upright:  # a tilted arm frame takes the lookup's general path
        T_map_base[:, :3, :3] = T_map_base[:, :3, :3] @ Rotation.random(n, random_state=2).as_matrix()
    tsrs = grasps.template_tsr_set(CAN, panda.spec.gripper)
    idx, d = tsrs.sample_displacements(64, rng)
    return T_map_base, tsrs.displacements_to_transforms(idx, d, T_obj)


def test_zyz_angles_rebuild_the_rotation() -> None:
    R = Rotation.random(500, random_state=0).as_matrix()
    poles = Rotation.from_euler("ZYZ", [[0.3, 0.0, 0.4], [1.0, math.pi, 2.0], [-2.0, math.pi, 0.5]])
    for r in np.concatenate([R, poles.as_matrix()]):
        a, b, g = K.zyz_one(np.ascontiguousarray(r))
        np.testing.assert_allclose(Rotation.from_euler("ZYZ", [a, b, g]).as_matrix(), r, atol=1e-9)


def test_fast_score_agrees_with_the_exact_query(panda: Robot, panda_table: ReachabilityTable) -> None:
    rng = np.random.default_rng(3)
    lookup = panda_table.orientation_lookup()
    for upright in (True, False):
        T_map_base, T_map_tcp = _problem(panda, rng, 300, upright)
        exact = panda_table.query_from_frames(T_map_base, T_map_tcp, corrected=False)
        _build_rows_hit(panda_table, T_map_base, T_map_tcp)
        fast, n_exact = lookup.query_from_frames(T_map_base, T_map_tcp)
        # every row built: all pairs from the lookup, but those in voxels without a row (no model),
        # which an interpolating table (format 2) answers exactly from the modelled voxels around
        T_base_tcp = (np.linalg.inv(T_map_base)[:, None] @ T_map_tcp[None]).reshape(-1, 4, 4)
        q = panda_table.query(T_base_tcp)
        no_row = int(np.count_nonzero((q.voxel >= 0) & ~q.in_workspace))
        assert n_exact == (no_row if panda_table.interpolate else 0)
        in_reach = exact > 0.0
        assert in_reach.mean() > 0.2  # enough pairs in modelled voxels for the test to mean something
        err = np.abs(fast - exact)
        assert err.mean() <= MEAN_PAIR_TOLERANCE, err.mean()
        assert np.percentile(err, 95) <= P95_PAIR_TOLERANCE
        assert np.abs(fast.max(axis=1) - exact.max(axis=1)).mean() <= MEAN_BASE_TOLERANCE
        assert np.all((fast >= 0.0) & (fast <= 1.0))


def test_rows_not_built_are_exact(panda: Robot, panda_table: ReachabilityTable) -> None:
    T_map_base, T_map_tcp = _problem(panda, np.random.default_rng(4), 50, True)
    empty = OrientationLookup(panda_table)  # a fresh lookup: nothing built
    fast, n_exact = empty.query_from_frames(T_map_base, T_map_tcp)
    exact = panda_table.query_from_frames(T_map_base, T_map_tcp, corrected=False)  # what the lookup holds
    assert n_exact >= int((exact > 0).sum())  # every pair in a modelled voxel
    np.testing.assert_allclose(fast, exact, rtol=0, atol=1e-12)
    assert empty.nbytes == panda_table.n_slots * (empty.nodes + 1)


def test_the_ranking_uses_exact_probabilities(
    panda: Robot, panda_table: ReachabilityTable, table_box: Box, can_on_table: np.ndarray, room: np.ndarray
) -> None:
    tsrs = grasps.template_tsr_set(CAN, panda.spec.gripper)
    opts = PlacementOptions(verify=False, n_results=5)
    floor = (table_box,)
    first = place_base(panda, panda_table, can_on_table, tsrs, room, floor_obstacles=floor, options=opts)
    assert first.success and first.placements
    # the lookup built for every voxel the coarse bases (the call's grid) reach, then the same call again
    xs = np.arange(-1.5 + 0.075, 1.5, 0.15)
    gx, gy = np.meshgrid(xs, xs)
    yaws = np.repeat(np.linspace(-math.pi, math.pi, 12, endpoint=False), gx.size)
    base = panda.spec.mobile_base
    assert base is not None
    T_all = placement.mobile_poses(np.tile(np.stack([gx.ravel(), gy.ravel()], axis=1), (12, 1)), yaws)
    T_all = T_all @ placement.mount_transform(base, base.mount_height)
    _build_rows_hit(panda_table, T_all, first.grasps_in_map)
    result = place_base(panda, panda_table, can_on_table, tsrs, room, floor_obstacles=floor, options=opts)
    assert result.success and len(result.placements) == 5
    for p in result.placements:
        exact = panda_table.query_from_frames(p.T_map_base[None], result.grasps_in_map)[0]
        assert p.score == exact.max()  # the exact query's probabilities, not the lookup's
        np.testing.assert_array_equal(p.probabilities, exact[p.grasps])
    assert result.placements[0].score >= first.placements[0].score - 0.05
