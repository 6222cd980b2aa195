"""plan_motion on the real panda: joint, pose and TSR goals, every trajectory re-validated independently
(python-fcl, pinocchio FK, the controller's interpolation); every bad goal a reason code."""

from __future__ import annotations

import time

import numpy as np
import pinocchio as pin
import pytest
from wall_scene import wall_problem

from gmmgrasp.collision import Box, CollisionChecker, Scene, Sphere
from gmmgrasp.collision.scene import pose_matrix
from gmmgrasp.errors import InvalidInputError
from gmmgrasp.grasps import TSR, TSRSet
from gmmgrasp.kinematics import kinematics_for
from gmmgrasp.planning import (
    JointGoal,
    JointTrajectory,
    MotionGoal,
    MotionOptions,
    MotionResult,
    PoseGoal,
    TSRGoal,
    plan_motion,
    tcp_pose_pinocchio,
    validate_motion,
)
from gmmgrasp.planning.motion import _joint_path
from gmmgrasp.robots import Robot

#: A goal in front of the robot, hand pointing down (free of the wall problem's wall).
GOAL_Q = np.array([0.3, 0.2, 0.0, -2.0, 0.0, 2.2, 1.1])
DOWN = np.diag([1.0, -1.0, -1.0])


@pytest.fixture(scope="module", autouse=True)
def _warm(panda: Robot) -> None:
    """Compile (or load) the IK, TSR sampling, collision and RRT kernels once, with a budget a fresh clone's
    compilation fits in, so the timed calls below measure planning."""
    kinematics_for(panda).warmup()
    slow = MotionOptions(time_budget=30.0)
    T = tcp_pose_pinocchio(panda, GOAL_Q)
    tsr_set = TSRSet.from_tsrs([TSR.from_arrays(np.eye(4), np.eye(4), np.zeros((6, 2)))])
    for goal in (JointGoal(GOAL_Q), PoseGoal(T), TSRGoal(tsr_set, T)):
        assert plan_motion(panda, panda.home, goal, Scene(), slow).success


def _valid(
    robot: Robot,
    scene: Scene,
    start: np.ndarray,
    goal: MotionGoal,
    res: MotionResult,
    target: Sphere | None = None,
    min_states: int = 10,
) -> JointTrajectory:
    """Checks a successful result independently and returns its trajectory."""
    assert res.success and res.reason is None, res.message
    assert res.trajectory is not None and res.goal_q is not None and res.goals is not None
    np.testing.assert_array_equal(res.trajectory.positions[0], start)
    np.testing.assert_allclose(res.trajectory.positions[-1], res.goal_q, atol=1e-12)
    report = validate_motion(robot, scene, start, res.trajectory, goal, target=target)
    assert report.valid, report.problems
    assert report.states_checked >= min_states
    return res.trajectory


def test_joint_goal_around_a_wall(panda: Robot) -> None:
    scene, q0, q1 = wall_problem(panda)
    goal = JointGoal(q1)
    res = plan_motion(panda, q0, goal, scene)
    traj = _valid(panda, scene, q0, goal, res)
    assert res.statistics.path_status == "exact"  # the straight segment crosses the wall
    assert res.statistics.goals == 1 and res.statistics.padding == 0.01
    assert res.statistics.collision_checks > 0 and res.statistics.planning_time > 0.0
    # the independent check is not vacuous: the same trajectory in a scene with a box on its way fails
    mid = tcp_pose_pinocchio(panda, traj.positions[len(traj) // 2])
    blocked = Scene((*scene.obstacles, Sphere(0.05, pose_matrix(mid[:3, 3]))))
    assert not validate_motion(panda, blocked, q0, traj, goal).valid


def test_pose_goal_reached_within_tolerance_by_pinocchio_fk(panda: Robot) -> None:
    wall, q0, q1 = wall_problem(panda)
    T_goal = tcp_pose_pinocchio(panda, q1)
    # around the wall with the default tolerances, then straight from home with looser ones
    for scene, start, pos_tol, ang_tol in ((wall, q0, 1e-3, 1e-2), (Scene(), panda.home, 5e-3, 5e-2)):
        goal = PoseGoal(T_goal, position_tolerance=pos_tol, orientation_tolerance=ang_tol)
        res = plan_motion(panda, start, goal, scene)
        traj = _valid(panda, scene, start, goal, res)
        T = tcp_pose_pinocchio(panda, traj.positions[-1])
        assert np.linalg.norm(T[:3, 3] - T_goal[:3, 3]) <= pos_tol
        cos = 0.5 * (np.trace(T_goal[:3, :3].T @ T[:3, :3]) - 1.0)
        assert np.arccos(np.clip(cos, -1.0, 1.0)) <= ang_tol
        st = res.statistics
        assert st.ik_calls >= 1 and st.ik_solutions >= 1 and st.goal_candidates >= 1
        assert 1 <= st.goals <= 4 and st.time_to_first_goal is not None
    # a goal pose elsewhere is not met by this trajectory
    far = PoseGoal(tcp_pose_pinocchio(panda, q0))
    assert not validate_motion(panda, Scene(), panda.home, traj, far).valid


def test_tsr_goal_inside_the_set(panda: Robot) -> None:
    """Hand down anywhere on a 10 cm line, any turn about the vertical, above a table."""
    table = Box(np.array([0.6, 1.0, 0.05]), pose_matrix([0.5, 0.0, -0.026]), name="table")
    scene = Scene((table,))
    Tw_e = np.eye(4)
    Tw_e[:3, :3] = DOWN
    Bw = np.array([[-0.05, 0.05], [0, 0], [0, 0], [0, 0], [0, 0], [-np.pi, np.pi]])
    tsr_set = TSRSet.from_tsrs([TSR.from_arrays(np.eye(4), Tw_e, Bw)])
    goal = TSRGoal(tsr_set, pose_matrix([0.5, 0.1, 0.25]))
    res = plan_motion(panda, panda.home, goal, scene)
    traj = _valid(panda, scene, panda.home, goal, res)
    T = tcp_pose_pinocchio(panda, traj.positions[-1])
    T_obj_tcp = np.linalg.inv(goal.T_base_object) @ T
    assert tsr_set.distance(T_obj_tcp[None])[0] < 5e-3


def test_goal_in_collision(panda: Robot) -> None:
    T = tcp_pose_pinocchio(panda, GOAL_Q)
    block = Scene((Box(np.array([0.15, 0.15, 0.15]), pose_matrix(T[:3, 3]), name="block"),))
    res = plan_motion(panda, panda.home, JointGoal(GOAL_Q), block)
    assert res.reason == "goal_in_collision" and "block" in res.message and "panda_hand" in res.message
    assert res.trajectory is None and res.statistics.goals_in_collision == 1
    res = plan_motion(panda, panda.home, PoseGoal(T), block)
    assert res.reason == "goal_in_collision", res.message
    assert res.statistics.goal_candidates >= 1
    assert res.statistics.goals_in_collision == res.statistics.goal_candidates


def test_goal_out_of_limits_and_its_tolerance(panda: Robot) -> None:
    q = GOAL_Q.copy()
    q[3] = panda.upper[3] + 0.01
    res = plan_motion(panda, panda.home, JointGoal(q), Scene())
    assert res.reason == "goal_out_of_limits" and "panda_joint4" in res.message
    goal = JointGoal(q, tolerance=0.02)  # within its tolerance: moved onto the limit
    res = plan_motion(panda, panda.home, goal, Scene())
    _valid(panda, Scene(), panda.home, goal, res)
    assert res.goal_q is not None and res.goal_q[3] == panda.upper[3]


def test_unreachable_goals_are_ik_failed(panda: Robot) -> None:
    res = plan_motion(panda, panda.home, PoseGoal(pose_matrix([1.5, 0.0, 0.3])), Scene())
    assert res.reason == "ik_failed" and res.statistics.ik_solutions == 0
    assert res.statistics.goal_rounds == 1  # a pose that no IK problem of a round solves: one round
    tsr_set = TSRSet.from_tsrs([TSR.from_arrays(np.eye(4), np.eye(4), np.zeros((6, 2)))])
    res = plan_motion(panda, panda.home, TSRGoal(tsr_set, pose_matrix([0.0, 2.0, 0.3])), Scene())
    assert res.reason == "ik_failed" and res.statistics.goal_rounds == 4


def test_start_in_collision_and_outside_limits(panda: Robot) -> None:
    at_hand = Scene((Sphere(0.1, pose_matrix(tcp_pose_pinocchio(panda, panda.home)[:3, 3])),))
    res = plan_motion(panda, panda.home, JointGoal(GOAL_Q), at_hand)
    assert res.reason == "start_in_collision" and "panda_hand" in res.message
    q = panda.home.copy()
    q[3] = 0.5
    res = plan_motion(panda, q, JointGoal(GOAL_Q), Scene())
    assert res.reason == "invalid_start" and "panda_joint4" in res.message


def test_held_object_may_touch_the_hand_only(panda: Robot) -> None:
    T = tcp_pose_pinocchio(panda, GOAL_Q)
    can = Sphere(0.045, pose_matrix(T[:3, 3]), name="can")  # touches both fingers and the hand at the goal
    res = plan_motion(panda, panda.home, JointGoal(GOAL_Q), Scene((can,)))
    assert res.reason == "goal_in_collision" and "can" in res.message  # as an obstacle
    res = plan_motion(panda, panda.home, JointGoal(GOAL_Q), Scene(), target=can)
    traj = _valid(panda, Scene(), panda.home, JointGoal(GOAL_Q), res, target=can)
    # the re-validator applies the same rule: the hand touches the can at the end
    as_obstacle = validate_motion(panda, Scene((can,)), panda.home, traj, JointGoal(GOAL_Q))
    assert not as_obstacle.valid
    # no other link may touch it: the same object at the elbow blocks the goal
    data = panda.model.createData()
    pin.framesForwardKinematics(panda.model, data, GOAL_Q)
    T_world_elbow = data.oMf[panda.frame_id("panda_link4")].homogeneous
    p_elbow = (np.linalg.inv(panda.T_world_base) @ T_world_elbow)[:3, 3]
    at_elbow = Sphere(0.05, pose_matrix(p_elbow), name="can")
    away = panda.home.copy()
    away[0] = -1.2  # home's forearm passes the elbow's place
    res = plan_motion(panda, away, JointGoal(GOAL_Q), Scene(), target=at_elbow)
    assert res.reason == "goal_in_collision" and "panda_link4" in res.message


def test_no_path_is_planning_timeout(panda: Robot) -> None:
    """Joint 1 from -2.5 to 2.5 must pass 0, where walls in the plane y = 0 leave no room for the arm."""
    walls = Scene(
        (
            Box(np.array([1.9, 0.02, 3.0]), pose_matrix([1.05, 0.0, 0.5]), name="front"),
            Box(np.array([1.83, 0.02, 3.0]), pose_matrix([-1.085, 0.0, 0.5]), name="back"),
            Box(np.array([0.27, 0.02, 1.4]), pose_matrix([-0.035, 0.0, 1.3]), name="lintel"),
        )
    )
    q0 = np.array([-2.5, 0.6, 0.0, -1.8, 0.0, 2.0, 0.8])
    q1 = q0.copy()
    q1[0] = 2.5
    res = plan_motion(panda, q0, JointGoal(q1), walls, MotionOptions(time_budget=0.2))
    assert res.reason == "planning_timeout", res.message
    assert res.statistics.budget_exhausted and res.statistics.goals == 1
    assert 0.15 <= res.statistics.total_time <= 0.3


def test_time_budget_counts_from_arrival(panda: Robot) -> None:
    res = plan_motion(
        panda, panda.home, JointGoal(GOAL_Q), Scene(), MotionOptions(time_budget=0.1),
        received_at=time.perf_counter() - 0.2,
    )  # fmt: skip
    assert res.reason == "time_budget_exceeded" and res.statistics.budget_exhausted
    assert res.statistics.queue_time >= 0.2


def test_deterministic_goal_for_a_seed(panda: Robot) -> None:
    goal = PoseGoal(tcp_pose_pinocchio(panda, GOAL_Q))
    a = plan_motion(panda, panda.home, goal, Scene(), MotionOptions(seed=3))
    b = plan_motion(panda, panda.home, goal, Scene(), MotionOptions(seed=3))
    assert a.success and b.success
    np.testing.assert_array_equal(a.goals, b.goals)
    np.testing.assert_array_equal(a.goal_q, b.goal_q)


def test_start_equal_to_goal_is_one_point_at_rest(panda: Robot) -> None:
    res = plan_motion(panda, panda.home, JointGoal(panda.home), Scene())
    _valid(panda, Scene(), panda.home, JointGoal(panda.home), res, min_states=1)
    assert res.trajectory is not None and len(res.trajectory) == 1


def test_bad_input_raises(panda: Robot) -> None:
    with pytest.raises(InvalidInputError):
        plan_motion(panda, panda.home[:3], JointGoal(GOAL_Q), Scene())
    with pytest.raises(InvalidInputError):
        plan_motion(panda, panda.home, JointGoal(GOAL_Q[:6]), Scene())
    with pytest.raises(InvalidInputError):
        plan_motion(panda, panda.home, PoseGoal(np.full((4, 4), np.nan)), Scene())
    with pytest.raises(InvalidInputError):
        plan_motion(panda, panda.home, PoseGoal(np.eye(4), position_tolerance=0.0), Scene())


def test_joint_path_seam_reaches_any_goal_or_times_out(panda: Robot) -> None:
    """The seam's contract: a path to one of the goals, ends exact; a timeout within the limit."""
    scene, q0, q1 = wall_problem(panda)
    checker = CollisionChecker(panda, scene)
    goals = np.stack([q1, GOAL_Q])
    path, margin = _joint_path(checker, panda.lower, panda.upper, q0, goals, 1.0, MotionOptions())
    assert path.success and path.status in ("direct", "exact") and margin == checker.options.padding
    np.testing.assert_array_equal(path.waypoints[0], q0)
    assert any(np.array_equal(path.waypoints[-1], g) for g in goals)
    t = time.perf_counter()
    path, _ = _joint_path(checker, panda.lower, panda.upper, q0, q1[None], 1e-4, MotionOptions())
    # bounded, not timed: a search that ignored its limit would run for seconds (60 ms seen at load 9)
    assert not path.success and path.status == "timeout" and time.perf_counter() - t < 0.5
