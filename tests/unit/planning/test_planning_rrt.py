"""RRT-Connect on OMPL: paths around obstacles re-validated finely, ends checked, timeouts, no leaks."""

from __future__ import annotations

import itertools
import subprocess
import sys
import textwrap

import numpy as np
import pytest
from wall_scene import wall_problem

from gmmgrasp.collision import CollisionChecker, interpolate
from gmmgrasp.collision.fcl_checker import FclCollisionChecker
from gmmgrasp.errors import InvalidInputError
from gmmgrasp.planning.rrt import RRTConnectOptions, plan_rrt_connect, straight_line_free
from gmmgrasp.planning.trajectory import TimingOptions, time_parameterize
from gmmgrasp.robots import Robot


def test_path_around_a_wall_revalidated(panda: Robot) -> None:
    scene, q0, q1 = wall_problem(panda)
    c = CollisionChecker(panda, scene)
    assert not straight_line_free(lambda q: not c.in_collision(q), q0, q1, 0.02)[0]
    path = plan_rrt_connect(panda.lower, panda.upper, lambda q: not c.in_collision(q), q0, q1, 5.0)
    assert path.success and path.status == "exact"
    W = path.waypoints
    assert np.array_equal(W[0], q0) and np.array_equal(W[-1], q1)
    assert panda.within_limits(W).all()
    # Every segment is free at 4x the planner's resolution for an independent (python-fcl) checker.
    fresh = FclCollisionChecker(panda, scene)
    for a, b in itertools.pairwise(W):
        assert not fresh.in_collision_batch(interpolate(a, b, 0.005)).any()


def test_direct_path_when_free(panda: Robot) -> None:
    q0, q1 = panda.home.copy(), panda.home.copy()
    q1[0] = 0.5
    c = CollisionChecker(panda)
    path = plan_rrt_connect(panda.lower, panda.upper, lambda q: not c.in_collision(q), q0, q1, 1.0)
    assert path.status == "direct" and path.waypoints.shape == (2, 7)
    # Without the shortcut OMPL solves it too
    path = plan_rrt_connect(
        panda.lower,
        panda.upper,
        lambda q: not c.in_collision(q),
        q0,
        q1,
        1.0,
        RRTConnectOptions(try_direct=False),
    )
    assert path.status == "exact"


def test_ends_and_timeout(panda: Robot) -> None:
    scene, q0, q1 = wall_problem(panda)
    c = CollisionChecker(panda, scene)

    def free(q: np.ndarray) -> bool:
        return not c.in_collision(q)

    inside_wall = panda.home.copy()
    assert plan_rrt_connect(panda.lower, panda.upper, free, inside_wall, q1, 1.0).status == "invalid_start"
    assert plan_rrt_connect(panda.lower, panda.upper, free, q0, inside_wall, 1.0).status == "invalid_goal"
    out = q0.copy()
    out[3] = 0.5  # above joint 4's upper limit
    assert plan_rrt_connect(panda.lower, panda.upper, free, out, q1, 1.0).status == "invalid_start"
    with pytest.raises(InvalidInputError):
        plan_rrt_connect(panda.lower, panda.upper, free, q0, q1, 0.0)


def test_timeout_is_reported() -> None:
    """A 2-D corridor problem the planner cannot solve: the goal pocket is sealed off."""
    lo, hi = np.array([-1.0, -1.0]), np.array([1.0, 1.0])

    def free(q: np.ndarray) -> bool:
        return not (0.4 < np.hypot(*(q - 0.7)) < 0.6)  # a ring around the goal

    res = plan_rrt_connect(lo, hi, free, np.array([-0.8, -0.8]), np.array([0.7, 0.7]), 0.1)
    assert not res.success and res.status == "timeout"
    assert 0.09 < res.planning_time < 0.5


def test_trajectory_timing_limits(panda: Robot) -> None:
    W = np.stack([panda.home, panda.home + 0.5, panda.home + np.array([0.1, 0, 0, 0, 0, 0, 0])])
    W = np.clip(W, panda.lower, panda.upper)
    opts = TimingOptions(acceleration_limit=3.0, sample_period=0.02)
    traj = time_parameterize(W, panda.velocity_limits, panda.joint_names, opts)
    assert np.array_equal(traj.positions[0], W[0]) and np.array_equal(traj.positions[-1], W[-1])
    assert np.array_equal(traj.positions[traj.waypoint_indices], W)
    assert np.all(np.diff(traj.time_from_start) > 0) and np.diff(traj.time_from_start).max() <= 0.02 + 1e-12
    assert np.all(np.abs(traj.velocities) <= panda.velocity_limits + 1e-9)
    acc = np.diff(traj.velocities, axis=0) / np.diff(traj.time_from_start)[:, None]
    assert np.abs(acc).max() <= 3.0 * 1.05  # finite differences of an exact trapezoid
    # the slowest joint of each segment hits its velocity limit or the profile is a triangle
    assert traj.velocities[0].tolist() == [0.0] * 7 and np.allclose(traj.velocities[-1], 0.0)
    # points lie on the straight segments between waypoints
    seg = traj.positions[traj.waypoint_indices[0] : traj.waypoint_indices[1] + 1]
    d = W[1] - W[0]
    s = (seg - W[0]) @ d / (d @ d)
    assert np.allclose(seg, W[0] + s[:, None] * d, atol=1e-12)
    assert len(traj.points()) == len(traj)


def test_no_nanobind_leak_warnings_at_exit() -> None:
    code = textwrap.dedent(
        """
        import numpy as np
        from gmmgrasp.planning.rrt import RRTConnectOptions, plan_rrt_connect
        lo, hi = -np.ones(3), np.ones(3)
        free = lambda q: abs(q[0]) > 0.2 or abs(q[1]) > 0.6
        r = plan_rrt_connect(lo, hi, free, np.array([-0.5, 0, 0]), np.array([0.5, 0, 0]), 1.0)
        assert r.success and r.status == "exact", r
        print("ok")
        """
    )
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.strip() == "ok"
    assert "leaked" not in proc.stderr and "nanobind" not in proc.stderr, proc.stderr
    assert "Info:" not in proc.stdout + proc.stderr  # OMPL's logs are quiet
