"""``cancel=``: a set event ends ``plan_grasp`` and ``plan_motion`` at their next clock check."""

from __future__ import annotations

import threading

import numpy as np

from gmmgrasp.collision import Scene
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
