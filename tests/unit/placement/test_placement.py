"""Base placement on the shipped panda and baxter_left tables: ranked, verified, honest reasons."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
from placement_scene import CAN

from gmmgrasp import grasps
from gmmgrasp.collision import Box
from gmmgrasp.collision.fcl_checker import FclCollisionChecker
from gmmgrasp.collision.scene import pose_matrix
from gmmgrasp.errors import InvalidInputError, LimitExceededError
from gmmgrasp.kinematics import kinematics_for
from gmmgrasp.placement import (
    RESCORE_BASES,
    PlacementOptions,
    combine_scores,
    place_base,
    verification_scene,
)
from gmmgrasp.placement.floor import box_outline, footprint_collides, points_in_polygon
from gmmgrasp.planning.pipeline import target_from_template
from gmmgrasp.robots import Robot
from gmmgrasp.robots.spec import FootprintSpec, MobileBaseSpec
from gmmgrasp.tables import ReachabilityTable


def _can_tsrs(robot: Robot) -> grasps.TSRSet:
    return grasps.template_tsr_set(CAN, robot.spec.gripper)


def test_query_from_frames_matches_the_pose_by_pose_query(panda_table: ReachabilityTable) -> None:
    rng = np.random.default_rng(0)
    yaw = rng.uniform(-math.pi, math.pi, 50)
    T_map_base = np.tile(np.eye(4), (50, 1, 1))
    T_map_base[:, 0, 0], T_map_base[:, 0, 1] = np.cos(yaw), -np.sin(yaw)
    T_map_base[:, 1, 0], T_map_base[:, 1, 1] = np.sin(yaw), np.cos(yaw)
    T_map_base[:, :2, 3] = rng.uniform(-0.8, 0.8, (50, 2))
    T_map_base[:, 2, 3] = 0.45
    tsrs = grasps.template_tsr_set(CAN)
    idx, d = tsrs.sample_displacements(40, rng)
    T_map_tcp = tsrs.displacements_to_transforms(idx, d, pose_matrix([0.0, 0.0, 0.8]))
    P = panda_table.query_from_frames(T_map_base, T_map_tcp)
    T_base_tcp = np.linalg.inv(T_map_base)[:, None] @ T_map_tcp[None]
    expected = panda_table.query(T_base_tcp.reshape(-1, 4, 4)).probability.reshape(50, 40)
    np.testing.assert_allclose(P, expected, rtol=0, atol=1e-12)
    assert (P > 0).any() and (P == 0).any()  # some pairs in reach, some not: the test can fail


def test_combine_max_and_any() -> None:
    P = np.array([[0.9, 0.0, 0.0], [0.1, 0.1, 0.1], [0.0, 0.0, 0.0]])
    np.testing.assert_allclose(combine_scores(P, "max"), [0.9, 0.1, 0.0])
    np.testing.assert_allclose(combine_scores(P, "any"), [0.9, 1 - 0.9**3, 0.0])


def test_floor_geometry() -> None:
    square = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]])
    pts = np.array([[0.5, 0.5], [1.5, 0.5], [1.0, 0.5], [-0.01, 0.2]])
    assert points_in_polygon(pts, square).tolist() == [True, False, True, False]
    l_shape = np.array([[0, 0], [2, 0], [2, 1], [1, 1], [1, 2], [0, 2]], dtype=float)
    assert points_in_polygon(np.array([[1.5, 1.5], [0.5, 1.5]]), l_shape).tolist() == [False, True]
    circle = FootprintSpec(type="circle", radius=0.3)
    xy = np.array([[1.2, 0.5], [1.4, 0.5], [0.5, 0.5], [1.25, 1.25]])
    assert footprint_collides(circle, xy, np.zeros(4), square, 0.0).tolist() == [True, False, True, False]
    # (1.25, 1.25) is 0.354 m from the corner: inside a 0.3 m circle grown by 0.06 m
    assert footprint_collides(circle, xy[3:], np.zeros(1), square, 0.06).tolist() == [True]
    box = FootprintSpec(type="box", size_x=1.0, size_y=0.2)
    at = np.array([[1.45, 0.5], [1.45, 0.5], [0.5, 1.15], [0.5, 1.15]])
    # along x it reaches 0.5 m past its centre, across only 0.1 m
    turned = np.array([0.0, math.pi / 2, 0.0, math.pi / 2])
    assert footprint_collides(box, at, turned, square, 0.0).tolist() == [True, False, False, True]
    # a corner-on diamond against the square: separating axes of both shapes are needed
    diamond_at = np.array([[1.0 + 0.5 * math.sqrt(2) * 0.2 + 0.01 + 0.5, 1.6]])
    assert footprint_collides(box, diamond_at, np.array([math.pi / 4]), square, 0.0).tolist() == [False]


def test_a_box_too_thin_for_qhull_still_has_a_shadow() -> None:
    outline = box_outline(Box(np.full(3, 1e-300), pose_matrix([1.0, 2.0, 0.0])))
    np.testing.assert_allclose(outline.mean(axis=0), [1.0, 2.0])
    assert outline.shape == (4, 2)


def test_shipped_specs_have_a_mobile_base(panda: Robot, baxter: Robot) -> None:
    assert panda.spec.mobile_base is not None and panda.spec.mobile_base.footprint.type == "box"
    assert baxter.spec.mobile_base is not None and baxter.spec.mobile_base.footprint.type == "circle"
    with pytest.raises(ValueError, match="circle footprint takes radius"):
        FootprintSpec(type="circle", size_x=1.0)


def _independently_feasible(
    robot: Robot, placement: object, obstacles: tuple[Box, ...], T_map_tcp: np.ndarray, mount: float
) -> bool:
    """The verified goal re-checked without the service's code: FK at the grasp, python-fcl collision."""
    from gmmgrasp.placement import Placement

    assert isinstance(placement, Placement) and placement.verification is not None
    base = robot.spec.mobile_base
    assert base is not None
    v = placement.verification
    T_base_tcp = np.linalg.inv(placement.T_map_base) @ T_map_tcp[v.grasp_index]
    reached = kinematics_for(robot).fk(v.q_goal)
    if np.linalg.norm(reached[:3, 3] - T_base_tcp[:3, 3]) > 2e-3:
        return False
    scene = verification_scene(base, placement.T_map_mobile, placement.T_map_base, mount, obstacles)
    return not FclCollisionChecker(robot, scene).in_collision(v.q_goal)


def test_panda_beside_a_table_gets_a_verified_placement(
    panda: Robot, panda_table: ReachabilityTable, table_box: Box, can_on_table: np.ndarray, room: np.ndarray
) -> None:
    target = target_from_template(CAN, can_on_table)
    result = place_base(
        panda, panda_table, can_on_table, _can_tsrs(panda), room,
        floor_obstacles=(table_box,), target=target, options=PlacementOptions(grid=True),
    )  # fmt: skip
    assert result.success, result.message
    assert len(result.placements) == 5
    best = result.placements[0]
    assert best.verified is True
    assert _independently_feasible(panda, best, (table_box,), result.grasps_in_map, result.mount_height)
    # the base stands beside the table, not inside it, and within the arm's reach of the can
    base = panda.spec.mobile_base
    assert base is not None
    table_outline = np.array([[-0.1, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.1, 0.5]])
    at = np.array([[best.x, best.y]])
    assert not footprint_collides(base.footprint, at, np.array([best.yaw]), table_outline, 0.0)[0]
    assert math.hypot(best.T_map_base[0, 3], best.T_map_base[1, 3]) < panda.reach_radius()
    scores = [p.score for p in result.placements[1:]]
    assert scores == sorted(scores, reverse=True)
    for a in result.placements:
        for b in result.placements:
            if a is not b:
                far = math.hypot(a.x - b.x, a.y - b.y) >= 0.25
                turned = abs((a.yaw - b.yaw + math.pi) % (2 * math.pi) - math.pi) >= math.pi / 4 - 1e-9
                assert far or turned
    grid = result.grid
    assert grid is not None and grid.score.shape == (grid.nx * grid.ny,)
    assert grid.free.any() and (~grid.free).any()  # the table's cells are blocked
    assert float(grid.score.max()) == pytest.approx(max(p.score for p in result.placements), abs=0.2)
    st = result.statistics
    # every free base by the lookup, the RESCORE_BASES best again exactly, the fine bases exactly
    assert st.pairs_scored == (st.free_bases + min(st.free_bases, RESCORE_BASES) + st.fine_bases) * st.grasps
    assert st.verified_bases >= 1 and st.ik_calls >= 1


def test_baxter_placement_and_a_partial_yaw_range(
    baxter: Robot, baxter_table: ReachabilityTable, table_box: Box, can_on_table: np.ndarray, room: np.ndarray
) -> None:
    result = place_base(
        baxter, baxter_table, can_on_table, _can_tsrs(baxter), room, (0.0, math.pi / 2),
        floor_obstacles=(table_box,), target=target_from_template(CAN, can_on_table),
    )  # fmt: skip
    assert result.success, result.message
    assert all(0.0 <= p.yaw <= math.pi / 2 + 1e-9 for p in result.placements)
    assert result.placements[0].verified is True
    assert result.mount_height == pytest.approx(0.93)


def test_reasons(
    panda: Robot, panda_table: ReachabilityTable, table_box: Box, can_on_table: np.ndarray
) -> None:
    tsrs = _can_tsrs(panda)
    line = np.array([[0.0, -1.0], [1.0, -1.0], [2.0, -1.0]])
    r = place_base(panda, panda_table, can_on_table, tsrs, line)
    assert (r.success, r.reason) == (False, "empty_region")
    under = np.array([[0.0, -0.3], [0.4, -0.3], [0.4, 0.3], [0.0, 0.3]])  # wholly under the table
    r = place_base(panda, panda_table, can_on_table, tsrs, under, floor_obstacles=(table_box,))
    assert (r.success, r.reason) == (False, "region_blocked")
    assert r.statistics.free_bases == 0
    far = np.array([[5.0, 5.0], [6.0, 5.0], [6.0, 6.0], [5.0, 6.0]])
    r = place_base(panda, panda_table, can_on_table, tsrs, far, options=PlacementOptions(grid=True))
    assert (r.success, r.reason) == (False, "out_of_reach")
    assert r.grid is not None and float(r.grid.score.max()) == 0.0
    # a table top the base fits under does not block it: the floor shadow only counts below the mount
    top = Box(np.array([0.6, 1.0, 0.04]), pose_matrix([0.2, 0.0, 0.73]), name="top")
    r = place_base(panda, panda_table, can_on_table, tsrs, under, floor_obstacles=(top,),
                   options=PlacementOptions(verify=False))  # fmt: skip
    assert r.statistics.free_bases == r.statistics.coarse_bases > 0


def test_unverifiable_bases_say_so(
    panda: Robot, panda_table: ReachabilityTable, can_on_table: np.ndarray, room: np.ndarray
) -> None:
    # a wall of boxes all around the can: the table says reachable, the collision checks say no
    walls = [
        Box(np.array([0.02, 0.3, 0.3]) if axis == 0 else np.array([0.3, 0.02, 0.3]),
            pose_matrix([0.06 * s if axis == 0 else 0.0, 0.06 * s if axis == 1 else 0.0, 0.9]))
        for axis in (0, 1) for s in (-1, 1)
    ]  # fmt: skip
    cage = (*walls, Box(np.array([0.3, 0.3, 0.02]), pose_matrix([0.0, 0.0, 0.9 + 0.15])))
    r = place_base(panda, panda_table, can_on_table, _can_tsrs(panda), room, obstacles=cage,
                   options=PlacementOptions(verify_candidates=2, time_budget=5.0))  # fmt: skip
    assert (r.success, r.reason) == (False, "not_verified")
    assert [p.verified for p in r.placements[:2]] == [False, False]
    assert r.placements[0].score > 0.0


def test_bad_input_and_bounds(panda: Robot, panda_table: ReachabilityTable, can_on_table: np.ndarray) -> None:
    tsrs = _can_tsrs(panda)
    big = np.array([[-50.0, -50.0], [50.0, -50.0], [50.0, 50.0], [-50.0, 50.0]])
    with pytest.raises(LimitExceededError) as exc:
        place_base(panda, panda_table, can_on_table, tsrs, big)
    assert exc.value.bound == "max_placement_bases"
    square = big / 50.0
    fine = PlacementOptions(coarse_resolution=5.0, fine_resolution=0.005, refine=100)
    with pytest.raises(LimitExceededError) as exc:  # counted before the fine grid is allocated
        place_base(panda, panda_table, can_on_table, tsrs, square, options=fine)
    assert exc.value.bound == "max_placement_bases" and exc.value.got == 1000**2 * 3 * 100
    with pytest.raises(InvalidInputError, match="yaw"):
        place_base(panda, panda_table, can_on_table, tsrs, square, (1.0, 0.0))
    fixed = dataclasses.replace(panda, spec=panda.spec.model_copy(update={"mobile_base": None}))
    with pytest.raises(InvalidInputError, match="no mobile_base"):
        place_base(fixed, panda_table, can_on_table, tsrs, square)
    other = MobileBaseSpec(frame="cart", mount_height=0.2, footprint=FootprintSpec(type="circle", radius=0.2))
    r = place_base(panda, panda_table, can_on_table, tsrs, square, mobile_base=other,
                   options=PlacementOptions(verify=False))  # fmt: skip
    assert r.mount_height == pytest.approx(0.2)


def test_a_spent_budget_or_a_cancel_ends_the_scoring(
    panda: Robot, panda_table: ReachabilityTable, can_on_table: np.ndarray, room: np.ndarray
) -> None:
    import threading
    import time

    tsrs = _can_tsrs(panda)
    queued = time.perf_counter() - 3.0  # the request waited 3 s for a worker: a 2 s budget is gone
    r = place_base(panda, panda_table, can_on_table, tsrs, room, received_at=queued)
    assert (r.success, r.reason) == (False, "time_budget_exceeded")
    assert r.statistics.budget_exhausted and r.statistics.pairs_scored == 0
    assert r.statistics.queue_time >= 3.0 and "queued" in r.message
    cancel = threading.Event()
    cancel.set()
    r = place_base(panda, panda_table, can_on_table, tsrs, room, cancel=cancel)
    assert r.reason == "time_budget_exceeded"


def test_the_score_grid_keeps_each_cells_best_yaw() -> None:
    from gmmgrasp.placement.search import _score_grid

    axis = np.array([0.0, 1.0])
    cells = np.array([0, 0, 0, 3, 3, 4])  # 4: the centroid stand-in of a thin region, not a cell
    scores = np.array([0.2, 0.9, 0.5, 0.1, 0.3, 0.7])
    yaws = np.array([1.0, 2.0, 3.0, 0.5, 0.6, 0.0])
    grid = _score_grid(axis, axis, 1.0, cells, scores, yaws)
    assert grid.score.tolist() == [0.9, 0.0, 0.0, 0.3]
    np.testing.assert_allclose(grid.yaw, [2.0, 0.0, 0.0, 0.6])  # wrapped to [-pi, pi)
    assert grid.free.tolist() == [True, False, False, True]
