"""Shortcutting, TOPP-RA timing, the deadline and the fallbacks, re-checked with independent code.

The limit checks use ``planning.validation.interpolate_points`` (the controller's quintic between the
points, its own code); collisions are re-checked with python-fcl at a finer resolution; the compiled
TOPP-RA and spline are compared with the ``toppra`` package and scipy. No timing assertions: the
deadline tests run on a fake clock.
"""

from __future__ import annotations

import itertools

import numpy as np
import pytest
import toppra
import toppra.algorithm
import toppra.constraint
from scipy.interpolate import CubicSpline
from wall_scene import wall_problem

from gmmgrasp.collision import CollisionChecker, CollisionOptions, Scene, interpolate
from gmmgrasp.collision.fcl_checker import FclCollisionChecker
from gmmgrasp.errors import InvalidInputError
from gmmgrasp.grasps import TSR, TSRSet
from gmmgrasp.planning import smoothing
from gmmgrasp.planning.pipeline import PlanResult, PlanStatistics
from gmmgrasp.planning.rrt import RRTConnectOptions, plan_rrt_connect, straight_line_free
from gmmgrasp.planning.smoothing import (
    MAX_REFINEMENTS,
    _piece_bounds,
    _Spline,
    _time_spline,
    finish_trajectory,
    first_collision_of,
    path_length,
    quintic_peaks,
    shortcut_path,
    smooth_path,
    smooth_trajectory,
)
from gmmgrasp.planning.trajectory import (
    JointTrajectory,
    ShortcutOptions,
    TimingOptions,
    rest_to_rest_duration,
    time_parameterize,
)
from gmmgrasp.planning.validation import interpolate_points, tcp_pose_pinocchio, validate_plan
from gmmgrasp.robots import Robot, build_robot, load_robot

#: No time limit: what the tests check must not depend on the machine's speed.
UNHURRIED = TimingOptions(
    time_limit=10.0, shortcut=ShortcutOptions(enabled=True, time_limit=10.0, max_iterations=30)
)
NO_SHORTCUT = TimingOptions(time_limit=10.0, shortcut=ShortcutOptions(enabled=False))

#: Relative slack of the limit checks below: validate_plan's limit_tolerance (the smoother checks the
#: quintic's exact peaks against 1.0; these tests sample it every 1 ms, as the validator does).
TOL = 1e-2


@pytest.fixture(scope="module", autouse=True)
def _compiled(panda: Robot) -> None:
    """The kernels compiled before any test runs them against a time limit (a cold numba cache takes
    longer to compile them than the limits allow; the service warms them at start-up the same way)."""
    smoothing.warm_up(panda)


#: The wall scene, an RRT-Connect path around the wall ``(K, dof)``, and the checker that found it.
WallPath = tuple[Scene, np.ndarray, CollisionChecker]


@pytest.fixture(scope="module")
def wall_path(panda: Robot) -> WallPath:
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


def test_shortcuts_never_cut_through_the_wall(panda: Robot, wall_path: WallPath) -> None:
    scene, W, checker = wall_path
    assert not straight_line_free(lambda q: not checker.in_collision(q), W[0], W[-1], 0.02)[0]
    short, report = shortcut_path(W, checker.first_collision, 0.02, max_iterations=300, rng=1)
    assert np.array_equal(short[0], W[0]) and np.array_equal(short[-1], W[-1])
    assert report.accepted >= 1 and report.length_after < report.length_before
    assert report.length_after == pytest.approx(path_length(short))
    assert short.shape[0] >= 3  # the straight line collides: a detour must remain
    # every segment re-checked with python-fcl, 4x finer than the planner's resolution
    fcl = FclCollisionChecker(panda, scene)
    for a, b in itertools.pairwise(short):
        assert not fcl.in_collision_batch(interpolate(a, b, 0.005)).any()


def test_shortcut_is_deterministic_for_a_seed(panda: Robot, wall_path: WallPath) -> None:
    _, W, checker = wall_path
    a, _ = shortcut_path(W, checker.first_collision, 0.02, max_iterations=50, rng=3)
    b, _ = shortcut_path(
        W, first_collision_of(lambda q: not checker.in_collision(q)), 0.02, max_iterations=50, rng=3
    )
    assert np.array_equal(a, b)  # the checker's batch test and a per-state one agree


def test_toppra_trajectory_within_limits_and_collision_free(panda: Robot, wall_path: WallPath) -> None:
    scene, W, checker = wall_path
    # no shortcutting: the RRT path differs from run to run (OMPL's process-wide seed follows the test
    # order), and a path that shortcuts to one straight segment is rightly timed rest to rest instead
    traj, report = finish_trajectory(
        W, panda, checker, keep_from=None, resolution=0.02, deadline=None, options=NO_SHORTCUT
    )
    assert report.fallback == "none", report
    assert report.spline_checks > 0 and report.gridpoints >= smoothing.MIN_GRID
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


def test_a_repeated_waypoint_is_smoothed_like_the_path_without_it(panda: Robot, wall_path: WallPath) -> None:
    """RRT-Connect's trees meet at one state, once a node of each: a zero-length segment made the
    spline NaN, every re-check collide and the trajectory fall back to rest to rest."""
    _, W, checker = wall_path
    k = W.shape[0] // 2
    repeated = np.insert(W, k, W[k], axis=0)
    traj, report = finish_trajectory(
        repeated, panda, checker, keep_from=None, resolution=0.02, deadline=None, options=NO_SHORTCUT
    )
    plain, _ = finish_trajectory(
        W, panda, checker, keep_from=None, resolution=0.02, deadline=None, options=NO_SHORTCUT
    )
    assert report.fallback == "none", report
    assert np.all(np.isfinite(traj.positions))
    assert traj.duration == pytest.approx(plain.duration)
    assert len(traj.waypoint_indices) == repeated.shape[0]  # every waypoint, the repeat too, reached


def test_rest_to_rest_option_is_the_old_timing(panda: Robot, wall_path: WallPath) -> None:
    _, W, checker = wall_path
    opts = TimingOptions(method="rest_to_rest")
    traj, report = finish_trajectory(
        W, panda, checker, keep_from=None, resolution=0.02, deadline=None, options=opts
    )
    assert report.fallback == "rest_to_rest_requested"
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


def test_keep_from_keeps_the_approach_straight(panda: Robot, wall_path: WallPath) -> None:
    _, W, checker = wall_path
    # an "approach" of three waypoints appended after the transit's end, as the pipeline builds it
    approach = W[-1] + np.array([[0.0, 0.05, 0, 0.05, 0, 0, 0], [0.0, 0.1, 0, 0.08, 0, 0, 0]])
    full = np.concatenate([W, approach])
    kf = W.shape[0] - 1
    traj, _ = finish_trajectory(
        full, panda, checker, keep_from=kf, resolution=0.02, deadline=None, options=UNHURRIED
    )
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
    rest = smooth_path(full, panda, lambda Q: -1, keep_from=0)
    assert np.array_equal(rest.trajectory.positions[rest.trajectory.waypoint_indices], full)


def test_spline_that_collides_is_refined(panda: Robot) -> None:
    """A joint-space obstacle where the spline bulges but the polyline does not: midpoints fix it."""
    W = panda.home + np.array([[0.0] * 7, [0.8, 0, 0, 0, 0, 0, 0], [0.8, 0.6, 0, 0, 0, 0, 0]])
    path = _Spline(W)
    s = np.linspace(0.0, path.ss[-1], 2001)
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
    res = smooth_path(W, panda, first_collision_of(free), NO_SHORTCUT, resolution=0.01)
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

    # (no shortcuts: one shorter than the resolution near the corner is checked at its ends only; a
    # fine resolution, for the same reason: spline pieces shorter than it are checked at their knots)
    res = smooth_path(W, panda, first_collision_of(free), NO_SHORTCUT, resolution=0.002)
    assert res.report.fallback == "spline_in_collision" and res.report.refinements == MAX_REFINEMENTS
    traj = res.trajectory
    assert np.array_equal(traj.positions[traj.waypoint_indices], W)
    assert all(free(q) for q in traj.positions)
    peak_v, peak_a = _limits_ok(panda, traj)
    assert peak_v <= 1.0 + TOL and peak_a <= 1.0 + TOL


def test_bad_input(panda: Robot) -> None:
    W = np.stack([panda.home, panda.home + 0.1])
    with pytest.raises(InvalidInputError):
        smooth_path(W, panda, lambda Q: -1, keep_from=2)
    with pytest.raises(InvalidInputError):
        smooth_path(W[:, :3], panda, lambda Q: -1)
    with pytest.raises(InvalidInputError):
        smooth_path(W, panda, lambda Q: -1, resolution=0.0)
    one = smooth_trajectory(W[:1], panda, lambda q: True)
    assert len(one) == 1 and one.duration == 0.0


def test_acceleration_limits_from_the_spec_are_not_in_the_model_hash(panda: Robot) -> None:
    assert panda.acceleration_limits.tolist() == [15.0, 7.5, 10.0, 12.5, 15.0, 20.0, 20.0]
    other = build_robot(panda.spec.model_copy(update={"acceleration_limits": [1.0] * 7}), panda.spec_path)
    assert other.acceleration_limits.tolist() == [1.0] * 7 and other.model_hash == panda.model_hash
    ur5 = load_robot("ur5")
    assert ur5.spec.acceleration_limits is None and np.all(ur5.acceleration_limits == 5.0)


def test_validate_plan_checks_the_interpolated_motion(panda: Robot, wall_path: WallPath) -> None:
    scene, W, checker = wall_path
    traj, _ = finish_trajectory(
        W, panda, checker, keep_from=None, resolution=0.02, deadline=None, options=UNHURRIED
    )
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


def _random_path(robot: Robot, seed: int, k: int = 6) -> np.ndarray:
    rng = np.random.default_rng(seed)
    return np.clip(robot.home + np.cumsum(rng.uniform(-0.6, 0.6, (k, 7)), axis=0), robot.lower, robot.upper)


def test_spline_is_scipys_clamped_cubic_spline(panda: Robot) -> None:
    for seed, k in ((0, 3), (1, 6), (2, 12)):
        W = _random_path(panda, seed, k)
        sp = _Spline(W)
        ref = CubicSpline(sp.ss, W, bc_type="clamped", axis=0)
        s = np.linspace(0.0, sp.ss[-1], 777)
        assert np.allclose(sp.c, ref.c, rtol=0.0, atol=1e-9)
        for nu in (0, 1, 2):
            assert np.allclose(sp(s, nu), ref(s, nu), rtol=0.0, atol=1e-9)


def test_piece_bounds_are_exact(panda: Robot) -> None:
    """The joint range and the largest |dq/ds| of each piece: never below a dense sampling's, and
    equal to it up to the sampling's own error (the re-check's resolution rests on the bound)."""
    sp = _Spline(_random_path(panda, 3, 8))
    h = np.diff(sp.ss)
    qmin, qmax, dmax = _piece_bounds(sp.c, h)
    for k in range(h.shape[0]):
        s = np.linspace(sp.ss[k], sp.ss[k + 1], 20001)
        Q, D = sp(s), sp(s, 1)
        assert np.all(qmin[k] <= Q.min(axis=0) + 1e-12) and np.all(qmax[k] >= Q.max(axis=0) - 1e-12)
        assert np.allclose(qmin[k], Q.min(axis=0), atol=1e-7) and np.allclose(
            qmax[k], Q.max(axis=0), atol=1e-7
        )
        assert dmax[k] >= np.abs(D).max() - 1e-12 and dmax[k] == pytest.approx(np.abs(D).max(), abs=1e-6)


def test_collision_states_are_resolution_apart(panda: Robot) -> None:
    """The spline's re-check states with its knots: no joint moves more than the resolution between
    consecutive ones (checked on a dense sampling of each gap), and each piece's lie inside it."""
    sp = _Spline(_random_path(panda, 4, 7))
    s, start = smoothing._check_states(sp.c, sp.ss, 0.02, smoothing.CHECK_STRETCHES)
    for k in range(sp.ss.shape[0] - 1):
        assert np.all((s[start[k] : start[k + 1]] > sp.ss[k]) & (s[start[k] : start[k + 1]] < sp.ss[k + 1]))
    every = np.union1d(s, sp.ss)
    assert every.shape[0] == s.shape[0] + sp.ss.shape[0]
    for a, b in itertools.pairwise(every):
        Q = sp(np.linspace(a, b, 50))
        assert np.max(Q.max(axis=0) - Q.min(axis=0)) <= 0.02 + 1e-12


def test_topp_ra_is_the_toppra_packages_solution(panda: Robot, wall_path: WallPath) -> None:
    """The compiled TOPP-RA against ``toppra`` 0.6 (seidel solver) on the same spline and grid, with
    the same constraints (joint velocity; joint acceleration, interpolation scheme, toppra's default):
    the same squared path velocities, so the same time-optimal duration."""
    _, W, _ = wall_path
    vmax, amax = panda.velocity_limits, panda.acceleration_limits
    constraints = [
        toppra.constraint.JointVelocityConstraint(np.stack([-vmax, vmax], axis=1)),
        toppra.constraint.JointAccelerationConstraint(np.stack([-amax, amax], axis=1)),
    ]
    for path in (W, _random_path(panda, 5)):
        sp = _Spline(path)
        timed = _time_spline(sp, vmax, amax)
        assert timed is not None
        ref = toppra.algorithm.TOPPRA(
            constraints,
            toppra.SplineInterpolator(sp.ss, path, bc_type="clamped"),
            gridpoints=timed.s,
            solver_wrapper="seidel",
        )
        _, sd, _, _ = ref.compute_parameterization(0.0, 0.0, return_data=True)
        assert np.allclose(timed.x, sd**2, rtol=1e-6, atol=1e-6 * float(np.max(sd**2)))
        t_ref = float(np.sum(2.0 * np.diff(timed.s) / (sd[:-1] + sd[1:])))
        assert timed.duration == pytest.approx(t_ref, rel=1e-6)


def test_controller_check_matches_a_fine_sampling(panda: Robot) -> None:
    """``quintic_peaks`` (exact) against ``validation``'s own interpolation sampled every 10 us."""
    sp = _Spline(_random_path(panda, 7))
    timed = _time_spline(sp, panda.velocity_limits, panda.acceleration_limits)
    assert timed is not None
    T, P, V, A = smoothing._sample(timed, 0.01)
    vmax, amax = panda.velocity_limits, panda.acceleration_limits
    over_v, over_a, out_q = quintic_peaks(T, P, V, A, vmax, amax, panda.lower, panda.upper)
    _, Q, dQ, ddQ = interpolate_points(T, P, V, A, 1e-5)
    fine_v = float(np.max(np.abs(dQ) / panda.velocity_limits))
    fine_a = float(np.max(np.abs(ddQ) / panda.acceleration_limits))
    assert over_a >= fine_a - 1e-9 and over_a == pytest.approx(fine_a, rel=1e-5)
    assert over_v >= fine_v - 1e-9 and over_v == pytest.approx(fine_v, rel=1e-5)
    assert over_a > 1.0  # TOPP-RA's samples do overshoot a little: what the rescale removes
    beyond = max(float(np.max(panda.lower - Q.min(axis=0))), float(np.max(Q.max(axis=0) - panda.upper)), 0.0)
    assert out_q == pytest.approx(beyond, abs=1e-8)  # (a random spline may well leave the limits)
    # limits 1 mrad inside the motion's range: found, to the fine sampling's precision
    lower, upper = Q.min(axis=0) + 1e-3, Q.max(axis=0) - 1e-3
    _, _, out_q = quintic_peaks(T, P, V, A, vmax, amax, lower, upper)
    assert out_q == pytest.approx(1e-3, abs=1e-8)


def test_rest_to_rest_duration_without_sampling(panda: Robot) -> None:
    W = _random_path(panda, 8)
    W[3] = W[2]  # a segment that does not move
    traj = time_parameterize(
        W, panda.velocity_limits, panda.joint_names, acceleration_limits=panda.acceleration_limits
    )
    assert rest_to_rest_duration(W, panda.velocity_limits, panda.acceleration_limits) == pytest.approx(
        traj.duration, abs=1e-12
    )
    assert traj.waypoint_indices[2] == traj.waypoint_indices[3]


class _FakeTime:
    """``smoothing.time`` on a clock that only the test advances."""

    def __init__(self) -> None:
        self.now = 100.0

    def perf_counter(self) -> float:
        return self.now


def test_deadline_is_kept_on_a_fake_clock(panda: Robot, monkeypatch: pytest.MonkeyPatch) -> None:
    """Every collision batch costs 1 ms of fake time: no batch starts once less than the reserve is
    left, and the result is the rest-to-rest trajectory of the path (``"deadline"``)."""
    clock = _FakeTime()
    monkeypatch.setattr(smoothing, "time", clock)
    starts: list[float] = []

    def first_collision(Q: np.ndarray) -> int:
        starts.append(clock.now)
        clock.now += 1e-3
        return -1

    W = _random_path(panda, 9)
    deadline = clock.now + 0.006
    res = smooth_path(W, panda, first_collision, NO_SHORTCUT, resolution=0.02, deadline=deadline)
    assert res.report.fallback == "deadline"
    assert starts and all(t <= deadline - smoothing.FALLBACK_RESERVE for t in starts)
    rest = time_parameterize(
        W, panda.velocity_limits, panda.joint_names, acceleration_limits=panda.acceleration_limits
    )
    assert np.array_equal(res.trajectory.positions, rest.positions)
    assert np.array_equal(res.trajectory.waypoint_indices, rest.waypoint_indices)
    # the shortcut stops the same way, keeping only what it checked to the end
    starts.clear()
    sc_deadline = clock.now + 0.004
    short, report = shortcut_path(W, first_collision, 0.02, max_iterations=1000, deadline=sc_deadline)
    assert starts and all(t < sc_deadline for t in starts) and report.attempts < 1000
    assert np.array_equal(short[0], W[0]) and np.array_equal(short[-1], W[-1])
    # with less than MIN_SMOOTHING_TIME left at the call: rest to rest without a single check
    starts.clear()
    late = smooth_path(W, panda, first_collision, resolution=0.02, deadline=clock.now + 1e-3)
    assert late.report.fallback == "deadline" and not starts
    assert np.array_equal(late.trajectory.positions, rest.positions)
    # and options.time_limit caps a far deadline the same way
    capped = smooth_path(
        W, panda, first_collision, NO_SHORTCUT.model_copy(update={"time_limit": 1e-3}), deadline=None
    )
    assert capped.report.fallback == "deadline"


def test_finish_trajectory_checks_under_the_transit_rule(panda: Robot) -> None:
    """The re-checks run with the hand-target rule asked for; the checker's rule is restored."""
    scene, _, _ = wall_problem(panda)
    target = scene.obstacles[0]
    checker = CollisionChecker(
        panda, Scene(scene.obstacles[1:]), target=target, allow_hand_target_contact=True
    )
    rules: list[bool] = []
    batch = checker.first_collision

    def recording(Q: np.ndarray) -> int:
        rules.append(checker.hand_target_contact)
        return batch(Q)

    checker.first_collision = recording  # type: ignore[method-assign]  # records the rule of each call
    W = _random_path(panda, 10, 4)
    finish_trajectory(W, panda, checker, keep_from=None, resolution=0.05, deadline=None, options=NO_SHORTCUT)
    assert rules and not any(rules) and checker.hand_target_contact
    rules.clear()
    finish_trajectory(
        W, panda, checker, keep_from=None, resolution=0.05, deadline=None, options=NO_SHORTCUT,
        hand_target_contact=True,
    )  # fmt: skip
    assert rules and all(rules) and checker.hand_target_contact
