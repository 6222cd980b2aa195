"""Shortcutting, TOPP-RA timing and its fallbacks, re-checked with independent code.

The limit checks use ``planning.validation.interpolate_points`` (the controller's quintic between the
points, its own code, no toppra); collisions are re-checked with python-fcl at a finer resolution.
"""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from wall_scene import wall_problem

from gmmgrasp.collision import CollisionChecker, CollisionOptions, Scene, interpolate
from gmmgrasp.collision.fcl_checker import FclCollisionChecker
from gmmgrasp.errors import InvalidInputError
from gmmgrasp.grasps import TSR, TSRSet
from gmmgrasp.planning.pipeline import PlanResult, PlanStatistics
from gmmgrasp.planning.rrt import RRTConnectOptions, plan_rrt_connect, straight_line_free
from gmmgrasp.planning.smoothing import (
    MAX_REFINEMENTS,
    _spline,
    path_length,
    shortcut_path,
    smooth_path,
    smooth_trajectory,
)
from gmmgrasp.planning.trajectory import JointTrajectory, ShortcutOptions, TimingOptions, time_parameterize
from gmmgrasp.planning.validation import interpolate_points, tcp_pose_pinocchio, validate_plan
from gmmgrasp.robots import Robot, build_robot, load_robot

TOL = 1e-2  # relative slack of the limit checks below: validate_plan's limit_tolerance (the spline's quintic
# interpolation peaks measured up to 0.8 % over on some RRT paths; the code aims at <= 1.0)


@pytest.fixture(scope="module")
def wall_path(panda: Robot) -> tuple[Scene, np.ndarray, CollisionChecker]:
    """An unsimplified RRT-Connect path around the wall (many waypoints to shortcut), checked as the
    pipeline checks: 1 cm padding at 0.02 rad, so that a finer unpadded re-check passes."""
    scene, q0, q1 = wall_problem(panda)
    checker = CollisionChecker(panda, scene, options=CollisionOptions(padding=0.01))
    path = plan_rrt_connect(
        panda.lower,
        panda.upper,
        lambda q: not checker.in_collision(q),
        q0,
        q1,
        5.0,
        RRTConnectOptions(simplify=False, range=0.3),
    )
    assert path.success and path.status == "exact" and path.waypoints.shape[0] >= 4
    return scene, path.waypoints, checker


def _limits_ok(robot: Robot, traj: JointTrajectory) -> tuple[float, float]:
    """Peak |v| / limit and |a| / limit of the controller's quintic through the points, every 1 ms."""
    assert traj.accelerations is not None
    _, _, dQ, ddQ = interpolate_points(
        traj.time_from_start, traj.positions, traj.velocities, traj.accelerations, 1e-3
    )
    return float(np.max(np.abs(dQ) / robot.velocity_limits)), float(
        np.max(np.abs(ddQ) / robot.acceleration_limits)
    )


def test_shortcuts_never_cut_through_the_wall(panda: Robot, wall_path) -> None:  # type: ignore[no-untyped-def]
    scene, W, checker = wall_path
    assert not straight_line_free(lambda q: not checker.in_collision(q), W[0], W[-1], 0.02)[0]
    short, report = shortcut_path(
        W, lambda q: not checker.in_collision(q), 0.02, max_iterations=500, time_limit=5.0, rng=1
    )
    assert np.array_equal(short[0], W[0]) and np.array_equal(short[-1], W[-1])
    assert report.accepted >= 1 and report.length_after < report.length_before
    assert report.length_after == pytest.approx(path_length(short))
    assert short.shape[0] >= 3  # the straight line collides: a detour must remain
    # every segment re-checked with python-fcl, 4x finer than the planner's resolution
    fcl = FclCollisionChecker(panda, scene)
    for a, b in itertools.pairwise(short):
        assert not fcl.in_collision_batch(interpolate(a, b, 0.005)).any()


def test_shortcut_is_deterministic_for_a_seed(panda: Robot, wall_path) -> None:  # type: ignore[no-untyped-def]
    _, W, checker = wall_path

    def free(q: np.ndarray) -> bool:
        return not checker.in_collision(q)

    a, _ = shortcut_path(W, free, 0.02, max_iterations=50, time_limit=10.0, rng=3)
    b, _ = shortcut_path(W, free, 0.02, max_iterations=50, time_limit=10.0, rng=3)
    assert np.array_equal(a, b)


def test_toppra_trajectory_within_limits_and_collision_free(panda: Robot, wall_path) -> None:  # type: ignore[no-untyped-def]
    scene, W, checker = wall_path
    # no shortcutting: the RRT path differs from run to run (OMPL's process-wide seed follows the test
    # order), and a path that shortcuts to one straight segment is rightly timed rest to rest instead
    no_shortcut = TimingOptions(shortcut=ShortcutOptions(enabled=False))
    res = smooth_path(W, panda, lambda q: not checker.in_collision(q), no_shortcut, resolution=0.02)
    traj = res.trajectory
    assert res.report.fallback == "none", res.report
    assert traj.accelerations is not None and traj.accelerations.shape == traj.positions.shape
    assert np.any(np.abs(traj.accelerations) > 0.1)  # really filled in
    # ends at rest, exactly at the path's ends
    assert np.array_equal(traj.positions[0], W[0]) and np.array_equal(traj.positions[-1], W[-1])
    assert not np.any(traj.velocities[0]) and not np.any(traj.velocities[-1])
    assert np.all(np.diff(traj.time_from_start) > 0.0)
    peak_v, peak_a = _limits_ok(panda, traj)
    assert peak_v <= 1.0 + TOL and peak_a <= 1.0 + TOL
    assert peak_v > 0.5  # it does use the limits
    # dense re-check of the interpolated motion with python-fcl (the planner's padding is 0 here, so
    # the spline's own re-check used the same geometry)
    _, Q, _, _ = interpolate_points(
        traj.time_from_start, traj.positions, traj.velocities, traj.accelerations, 1e-3
    )
    assert not FclCollisionChecker(panda, scene).in_collision_batch(Q[::2]).any()
    # faster than stopping at every waypoint of the same path
    rest = time_parameterize(
        W, panda.velocity_limits, panda.joint_names, acceleration_limits=panda.acceleration_limits
    )
    assert traj.duration < rest.duration
    assert traj.waypoint_indices[0] == 0 and traj.waypoint_indices[-1] == len(traj) - 1
    assert np.all(np.diff(traj.waypoint_indices) >= 0)


def test_rest_to_rest_option_is_the_old_timing(panda: Robot, wall_path) -> None:  # type: ignore[no-untyped-def]
    _, W, checker = wall_path
    opts = TimingOptions(method="rest_to_rest")
    traj = smooth_trajectory(W, panda, lambda q: not checker.in_collision(q), opts)
    old = time_parameterize(
        W, panda.velocity_limits, panda.joint_names, opts, acceleration_limits=panda.acceleration_limits
    )
    assert np.array_equal(traj.positions, old.positions) and np.array_equal(
        traj.waypoint_indices, old.waypoint_indices
    )
    assert np.array_equal(traj.positions[traj.waypoint_indices], W)


@pytest.mark.parametrize("accel", [None, "robot"])
def test_rest_to_rest_points_interpolate_within_limits(panda: Robot, accel: str | None) -> None:
    """The trapezoids' points (switch points, dwells) keep the controller's quintic within limits."""
    rng = np.random.default_rng(4)
    W = np.clip(panda.home + np.cumsum(rng.uniform(-0.5, 0.5, (6, 7)), axis=0), panda.lower, panda.upper)
    W[3] = W[2] + 1e-3  # a tiny segment: a triangle profile
    limits = panda.acceleration_limits if accel == "robot" else None
    traj = time_parameterize(W, panda.velocity_limits, panda.joint_names, acceleration_limits=limits)
    assert traj.accelerations is not None
    amax = panda.acceleration_limits if limits is not None else np.full(7, TimingOptions().acceleration_limit)
    _, _, dQ, ddQ = interpolate_points(
        traj.time_from_start, traj.positions, traj.velocities, traj.accelerations, 1e-4
    )
    assert np.max(np.abs(dQ) / panda.velocity_limits) <= 1.0 + TOL
    assert np.max(np.abs(ddQ) / amax) <= 1.0 + TOL
    assert np.max(np.abs(ddQ) / amax) > 0.99  # the limit is reached
    assert np.array_equal(traj.positions[traj.waypoint_indices], W)


def test_keep_from_keeps_the_approach_straight(panda: Robot, wall_path) -> None:  # type: ignore[no-untyped-def]
    _, W, checker = wall_path
    # an "approach" of three waypoints appended after the transit's end, as the pipeline builds it
    approach = W[-1] + np.array([[0.0, 0.05, 0, 0.05, 0, 0, 0], [0.0, 0.1, 0, 0.08, 0, 0, 0]])
    full = np.concatenate([W, approach])
    kf = W.shape[0] - 1
    traj = smooth_trajectory(full, panda, lambda q: not checker.in_collision(q), keep_from=kf)
    idx = traj.waypoint_indices
    assert idx.shape == (full.shape[0],)
    assert np.array_equal(traj.positions[idx[kf:]], full[kf:])
    assert not np.any(traj.velocities[idx[kf]])  # at rest at the start of the approach
    for k in range(kf, full.shape[0] - 1):
        seg = traj.positions[idx[k] : idx[k + 1] + 1]
        d = full[k + 1] - full[k]
        s = (seg - full[k]) @ d / (d @ d)
        assert np.all((s >= -1e-12) & (s <= 1.0 + 1e-12))
        assert np.allclose(seg, full[k] + s[:, None] * d, atol=1e-12)  # on the straight segment
    # keep_from = 0: nothing is smoothed, it is rest to rest throughout
    rest = smooth_path(full, panda, lambda q: True, keep_from=0)
    assert np.array_equal(rest.trajectory.positions[rest.trajectory.waypoint_indices], full)


def test_spline_that_collides_is_refined(panda: Robot) -> None:
    """A joint-space obstacle where the spline bulges but the polyline does not: midpoints fix it."""
    W = panda.home + np.array([[0.0] * 7, [0.8, 0, 0, 0, 0, 0, 0], [0.8, 0.6, 0, 0, 0, 0, 0]])
    path, ss = _spline(W)
    s = np.linspace(0.0, ss[-1], 2001)
    Q = np.asarray(path(s))
    # distance of each spline sample to the polyline
    dist = []
    for a, b in itertools.pairwise(W):
        t = np.clip((Q - a) @ (b - a) / ((b - a) @ (b - a)), 0.0, 1.0)
        dist.append(np.linalg.norm(Q - a - t[:, None] * (b - a), axis=1))
    d = np.min(dist, axis=0)
    bump = Q[int(np.argmax(d))]
    radius = 0.5 * float(d.max())

    def free(q: np.ndarray) -> bool:
        return bool(np.linalg.norm(q - bump) > radius)

    assert straight_line_free(free, W[0], W[1], 0.01)[0] and straight_line_free(free, W[1], W[2], 0.01)[0]
    assert not all(free(q) for q in Q)  # the plain spline collides
    res = smooth_path(W, panda, free, TimingOptions(shortcut=ShortcutOptions(enabled=False)), resolution=0.01)
    assert res.report.refinements >= 1 and res.report.fallback == "none"
    assert res.transit_waypoints.shape[0] > W.shape[0]
    traj = res.trajectory
    assert traj.accelerations is not None
    _, Qi, _, _ = interpolate_points(
        traj.time_from_start, traj.positions, traj.velocities, traj.accelerations, 1e-3
    )
    assert all(free(q) for q in Qi)


def test_falls_back_to_rest_to_rest_when_only_the_polyline_is_free(panda: Robot) -> None:
    W = panda.home + np.array([[0.0] * 7, [0.8, 0, 0, 0, 0, 0, 0], [0.8, 0.6, 0, 0, 0, 0, 0]])

    def free(q: np.ndarray) -> bool:  # only the two segments themselves are free
        d = q - panda.home
        return bool(np.all(np.abs(d[2:]) < 1e-9) and (abs(d[1]) < 1e-9 or abs(d[0] - 0.8) < 1e-9))

    # (no shortcuts: one shorter than the resolution near the corner is checked at its ends only)
    res = smooth_path(W, panda, free, TimingOptions(shortcut=ShortcutOptions(enabled=False)), resolution=0.02)
    assert res.report.fallback == "spline_in_collision" and res.report.refinements == MAX_REFINEMENTS
    traj = res.trajectory
    assert np.array_equal(traj.positions[traj.waypoint_indices], W)
    assert all(free(q) for q in traj.positions)
    peak_v, peak_a = _limits_ok(panda, traj)
    assert peak_v <= 1.0 + TOL and peak_a <= 1.0 + TOL


def test_bad_input(panda: Robot) -> None:
    W = np.stack([panda.home, panda.home + 0.1])
    with pytest.raises(InvalidInputError):
        smooth_trajectory(W, panda, lambda q: True, keep_from=2)
    with pytest.raises(InvalidInputError):
        smooth_trajectory(W[:, :3], panda, lambda q: True)
    one = smooth_trajectory(W[:1], panda, lambda q: True)
    assert len(one) == 1 and one.duration == 0.0


def test_acceleration_limits_from_the_spec_are_not_in_the_model_hash(panda: Robot) -> None:
    assert panda.acceleration_limits.tolist() == [15.0, 7.5, 10.0, 12.5, 15.0, 20.0, 20.0]
    other = build_robot(panda.spec.model_copy(update={"acceleration_limits": [1.0] * 7}), panda.spec_path)
    assert other.acceleration_limits.tolist() == [1.0] * 7 and other.model_hash == panda.model_hash
    ur5 = load_robot("ur5")
    assert ur5.spec.acceleration_limits is None and np.all(ur5.acceleration_limits == 5.0)


def test_validate_plan_checks_the_interpolated_motion(panda: Robot, wall_path) -> None:  # type: ignore[no-untyped-def]
    scene, W, checker = wall_path
    traj = smooth_trajectory(W, panda, lambda q: not checker.in_collision(q))
    assert traj.accelerations is not None
    tsr_set = TSRSet.from_tsrs(
        [TSR.from_arrays(tcp_pose_pinocchio(panda, W[-1]), np.eye(4), np.zeros((6, 2)))]
    )

    def check(t: JointTrajectory, scene: Scene = scene) -> tuple[str, ...]:
        res = PlanResult(
            success=True,
            reason=None,
            message="",
            statistics=PlanStatistics(),
            trajectory=t,
            approach_index=W.shape[0] - 1,
        )
        return validate_plan(panda, scene, W[0], np.eye(4), tsr_set, res).problems

    assert check(traj) == ()
    # the same points twice as fast: velocities x 2, accelerations x 4
    fast = JointTrajectory(
        traj.joint_names,
        traj.positions,
        2.0 * traj.velocities,
        0.5 * traj.time_from_start,
        traj.waypoint_indices,
        4.0 * traj.accelerations,
    )
    problems = " ".join(check(fast))
    assert "a velocity exceeds" in problems and "interpolated velocity" in problems
    assert "interpolated acceleration" in problems
    # only the accelerations of the points too large (the interpolation follows them)
    jerky = JointTrajectory(
        traj.joint_names, traj.positions, traj.velocities, traj.time_from_start, traj.waypoint_indices,
        1.5 * traj.accelerations,
    )  # fmt: skip
    assert any("acceleration" in p for p in check(jerky))
    # two points on either side of the wall: free points, but the motion between them is not
    _, q0, q1 = wall_problem(panda)
    jump = time_parameterize(np.stack([q0, q1]), panda.velocity_limits, panda.joint_names)
    jump_res = PlanResult(
        success=True, reason=None, message="", statistics=PlanStatistics(), trajectory=jump, approach_index=1
    )
    tsr_jump = TSRSet.from_tsrs([TSR.from_arrays(tcp_pose_pinocchio(panda, q1), np.eye(4), np.zeros((6, 2)))])
    report = validate_plan(panda, scene, q0, np.eye(4), tsr_jump, jump_res)
    assert any("collision on the interpolated motion" in p for p in report.problems)
