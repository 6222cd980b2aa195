"""``cancel=``: a set event ends ``plan_grasp`` and ``plan_motion`` at their next clock check."""

from __future__ import annotations

import threading

import numpy as np

from gmmgrasp.collision import Box, Scene
from gmmgrasp.collision.scene import pose_matrix
from gmmgrasp.grasps import Cylinder
from gmmgrasp.kinematics import kinematics_for
from gmmgrasp.planning import JointGoal, MotionOptions, PlanOptions, plan_grasp, plan_motion
from gmmgrasp.robots import Robot

GOAL_Q = np.array([0.3, 0.2, 0.0, -2.0, 0.0, 2.2, 1.1])


def _cancelled() -> threading.Event:
    event = threading.Event()
    event.set()
    return event


def test_a_cancelled_motion_stops_as_if_its_budget_were_spent(panda: Robot) -> None:
    res = plan_motion(
        panda, panda.home, JointGoal(GOAL_Q), Scene(), MotionOptions(time_budget=30.0), cancel=_cancelled()
    )
    assert res.reason == "time_budget_exceeded" and res.statistics.budget_exhausted
    assert res.statistics.planning_time == 0.0


def test_a_cancelled_plan_stops_as_if_its_budget_were_spent(panda: Robot) -> None:
    kinematics_for(panda).warmup()
    options = PlanOptions(time_budget=30.0, sampler="uniform")
    res = plan_grasp(
        panda, None, Scene(), panda.home, pose_matrix([0.5, 0.0, 0.3]), Cylinder(0.033, 0.115), options,
        cancel=_cancelled(),
    )  # fmt: skip
    assert res.reason == "time_budget_exceeded" and res.statistics.budget_exhausted
    assert res.statistics.planner_calls == 0


def test_an_unset_event_changes_nothing(panda: Robot) -> None:
    options = MotionOptions(time_budget=30.0, seed=1)
    a = plan_motion(panda, panda.home, JointGoal(GOAL_Q), Scene(), options)
    b = plan_motion(panda, panda.home, JointGoal(GOAL_Q), Scene(), options, cancel=threading.Event())
    assert a.success and b.success
    np.testing.assert_array_equal(a.waypoints, b.waypoints)


def test_a_motion_cancelled_inside_rrt_connect_stops_within_a_slice(panda: Robot) -> None:
    """Walls leave no path: without the event the search would run its whole 20 s budget."""
    walls = Scene(
        (
            Box(np.array([1.9, 0.02, 3.0]), pose_matrix([1.05, 0.0, 0.5])),
            Box(np.array([1.83, 0.02, 3.0]), pose_matrix([-1.085, 0.0, 0.5])),
            Box(np.array([0.27, 0.02, 1.4]), pose_matrix([-0.035, 0.0, 1.3])),
        )
    )
    q0 = np.array([-2.5, 0.6, 0.0, -1.8, 0.0, 2.0, 0.8])
    q1 = q0.copy()
    q1[0] = 2.5
    event = threading.Event()
    timer = threading.Timer(0.3, event.set)
    timer.start()
    try:
        res = plan_motion(panda, q0, JointGoal(q1), walls, MotionOptions(time_budget=20.0), cancel=event)
    finally:
        timer.cancel()
    assert res.reason == "planning_timeout" and res.statistics.planning_time > 0.0
    assert res.statistics.total_time < 5.0  # generous on a shared machine: slices are 50 ms
