"""Compiled RRT-Connect: paths re-validated by python-fcl, many goals, resumed searches, seeds, ends."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from wall_scene import wall_problem

from gmmgrasp.collision import Box, CollisionChecker, CollisionOptions, Scene, Sphere, interpolate
from gmmgrasp.collision.checker import path_states
from gmmgrasp.collision.fcl_checker import FclCollisionChecker
from gmmgrasp.collision.scene import pose_matrix
from gmmgrasp.errors import InvalidInputError
from gmmgrasp.planning.fast_rrt import CompiledRRTConnect, MarginLadder, plan_with_margin_ladder
from gmmgrasp.planning.rrt import RRTConnectOptions
from gmmgrasp.planning.validation import tcp_pose_pinocchio
from gmmgrasp.robots import Robot


def _assert_free_finely(robot: Robot, scene: Scene, W: np.ndarray) -> None:
    """Every segment free at 4x the planner's resolution for python-fcl (no shared code with coal)."""
    fresh = FclCollisionChecker(robot, scene)
    for a, b in itertools.pairwise(W):
        assert not fresh.in_collision_batch(interpolate(a, b, 0.005)).any()


def test_path_around_a_wall_revalidated(panda: Robot) -> None:
    scene, q0, q1 = wall_problem(panda)
    checker = CollisionChecker(panda, scene)
    assert not checker.motion_free(q0, q1, 0.02)
    session = CompiledRRTConnect(checker, q0, q1[None], seed=3)
    path = session.solve(5.0)
    assert path.success and path.status == "exact" and session.goal_index == 0
    W = path.waypoints
    assert np.array_equal(W[0], q0) and np.array_equal(W[-1], q1)
    assert panda.within_limits(W).all()
    _assert_free_finely(panda, scene, W)
    # the kernel's checks are counted on the checker (plan statistics read it) and most never
    # reached coal
    assert checker.n_checks >= path.validity_checks > 0
    assert 0 < session.coal_checks < session.checks
    assert session.verify_time > 0.0
    # no zero-length segment (where the trees met), simplified or not
    assert np.all(np.linalg.norm(np.diff(W, axis=0), axis=1) > 0.0)
    raw = CompiledRRTConnect(checker, q0, q1[None], seed=3, options=RRTConnectOptions(simplify=False))
    W = raw.solve(5.0).waypoints
    assert W.shape[0] > 2 and np.all(np.linalg.norm(np.diff(W, axis=0), axis=1) > 0.0)


def test_the_re_check_meets_the_states_the_planner_checked(panda: Robot) -> None:
    """The re-check of a returned path visits the planner's own states bit for bit, goal-tree edges
    (walked backwards) included, so every coal verdict it needs was computed during the search."""
    scene, q0, q1 = wall_problem(panda)
    checker = CollisionChecker(panda, scene)
    session = CompiledRRTConnect(checker, q0, q1[None], seed=3, options=RRTConnectOptions(simplify=False))
    re_check = checker.first_collision_on_path
    coal_calls: list[int] = []

    def counted(waypoints: np.ndarray, max_step: float) -> int:
        before = checker.n_coal_checks
        try:
            return re_check(waypoints, max_step)
        finally:
            coal_calls.append(checker.n_coal_checks - before)

    checker.first_collision_on_path = counted  # type: ignore[method-assign]  # count the re-check's calls
    path = session.solve(5.0)
    assert path.success and path.waypoints.shape[0] > 3
    Q, _ = path_states(path.waypoints, session.opts.resolution)
    assert (checker._classify(Q) == 2).sum() > 0  # states the spheres cannot clear are on the path
    # the re-check at the planner's resolution asked coal nothing (a fine check at a finer
    # resolution, for a checker without margin, visits other states)
    assert coal_calls[0] == 0


def test_path_states_are_the_same_either_way() -> None:
    rng = np.random.default_rng(1)
    W = rng.uniform(-2.0, 2.0, (6, 7))
    W[3, 0] = W[2, 0]  # a segment whose first joint does not move
    Q, seg = path_states(W, 0.05)
    R, _ = path_states(W[::-1].copy(), 0.05)
    assert np.array_equal(Q, R[::-1])
    for k in range(W.shape[0] - 1):  # the states of interpolate, to rounding; a shared vertex once
        rows = np.flatnonzero(seg == k)
        expected = interpolate(W[k], W[k + 1], 0.05)[(1 if k else 0) :]
        np.testing.assert_allclose(Q[rows], expected, atol=1e-12)
    assert np.array_equal(Q[0], W[0]) and np.array_equal(Q[-1], W[-1])


def test_same_seed_same_path_other_seed_other_path(panda: Robot) -> None:
    scene, q0, q1 = wall_problem(panda)
    paths = [
        CompiledRRTConnect(CollisionChecker(panda, scene), q0, q1[None], seed=s).solve(5.0).waypoints
        for s in (7, 7, 8)
    ]
    assert np.array_equal(paths[0], paths[1])
    assert paths[0].shape != paths[2].shape or not np.array_equal(paths[0], paths[2])


def test_direct_segment_and_simplification(panda: Robot) -> None:
    checker = CollisionChecker(panda)
    q0, q1 = panda.home.copy(), panda.home.copy()
    q1[0] = 0.5
    path = CompiledRRTConnect(checker, q0, q1[None]).solve(1.0)
    assert path.status == "direct" and path.waypoints.shape == (2, 7)
    # without the direct check the trees solve it, and simplification brings the free segment back
    opts = RRTConnectOptions(try_direct=False)
    path = CompiledRRTConnect(checker, q0, q1[None], options=opts).solve(1.0)
    assert path.status == "exact" and path.waypoints.shape == (2, 7)


def test_many_goals_blocked_ones_refused(panda: Robot) -> None:
    scene, q0, q1 = wall_problem(panda)
    checker = CollisionChecker(panda, scene)
    inside_wall = panda.home.copy()  # the hand in the wall
    beyond = q1.copy()
    beyond[6] += 10.0
    session = CompiledRRTConnect(checker, q0, np.empty((0, 7)))
    assert session.solve(0.1).status == "invalid_goal"  # no goal yet: not final
    assert session.add_goal(inside_wall) == -1
    assert session.add_goal(beyond) == -1  # out of the joint limits
    assert session.add_goal(q1) == 2
    path = session.solve(5.0)
    assert path.success and session.goal_index == 2 and np.array_equal(path.waypoints[-1], q1)
    _assert_free_finely(panda, scene, path.waypoints)


def test_a_search_resumes_where_it_stopped(panda: Robot) -> None:
    """A tiny limit times out; later tries grow the same trees until they connect."""
    slot, q0, q1 = wall_problem(panda)
    checker = CollisionChecker(panda, slot)
    session = CompiledRRTConnect(checker, q0, q1[None], seed=1)
    first = session.solve(1e-4)
    assert not first.success and first.status == "timeout"
    grown = int(session.counts.sum())
    path = first
    for _ in range(200):
        path = session.solve(0.02)
        if path.success:
            break
        assert int(session.counts.sum()) >= grown
        grown = int(session.counts.sum())
    assert path.success and session.tries > 1
    _assert_free_finely(panda, slot, path.waypoints)
    assert session.solve(1.0) is path  # a solved session answers at once


def test_invalid_start_and_bad_arguments(panda: Robot) -> None:
    scene, q0, q1 = wall_problem(panda)
    checker = CollisionChecker(panda, scene)
    path = CompiledRRTConnect(checker, panda.home, q1[None]).solve(1.0)  # home: hand in the wall
    assert path.status == "invalid_start" and not path.success
    with pytest.raises(InvalidInputError):
        CompiledRRTConnect(checker, q0, q1[None]).solve(0.0)
    with pytest.raises(InvalidInputError):
        CompiledRRTConnect(checker, q0[:5], q1[None])


def test_hand_may_touch_the_target_only_under_that_rule(panda: Robot) -> None:
    """A target around the hand at the goal: a goal under the contact rule, refused without it."""
    scene, q0, q1 = wall_problem(panda)
    p = tcp_pose_pinocchio(panda, q1)[:3, 3]
    target = Sphere(0.06, pose_matrix(p))  # through both fingers
    checker = CollisionChecker(panda, scene, target=target)
    assert CompiledRRTConnect(checker, q0, q1[None]).add_goal(q1) == -1
    session = CompiledRRTConnect(checker, q0, q1[None], hand_target_contact=True)
    path = session.solve(5.0)
    assert path.success
    checker.set_hand_target_contact(False)
    assert not checker.is_free(path.waypoints[-1])  # the rule was the session's, not the checker's


def test_margin_ladder_keeps_the_margin_when_it_can_and_drops_it_when_it_must(panda: Robot) -> None:
    scene, q0, q1 = wall_problem(panda)
    padded = CollisionChecker(panda, scene, options=CollisionOptions(padding=0.01))
    path, margin = plan_with_margin_ladder(padded, q0, q1[None], 5.0)
    assert path.success and margin == 0.01
    _assert_free_finely(panda, scene, path.waypoints)
    # a plate a few mm below the fingertips at the goal: free, but inside a 1 cm margin; only the
    # low-margin (1 mm) search can reach it
    T = tcp_pose_pinocchio(panda, q1)
    plate = Box(np.array([0.2, 0.2, 0.01]), pose_matrix(T[:3, 3] + 0.02 * T[:3, 2]))
    near = Scene((*scene.obstacles, plate))
    padded = CollisionChecker(panda, near, options=CollisionOptions(padding=0.01))
    bare = CollisionChecker(panda, near)
    assert bare.is_free(q1) and not padded.is_free(q1)
    ladder = MarginLadder(padded, q0, q1[None], hand_target_contact=False)
    path = ladder.solve(5.0)
    assert path.success and ladder.margin == 0.001 and ladder.goal_index == 0
    assert ladder.bare is not None and ladder.bare.fine_resolution == 0.005  # unpadded: checked finely
    _assert_free_finely(panda, near, path.waypoints)
