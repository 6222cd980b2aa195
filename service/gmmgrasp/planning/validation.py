"""Independent re-validation of a planned grasp trajectory (for tests, benchmarks and cautious callers).

Nothing here reuses the planner's checker or kinematics: collisions are tested by a freshly built
``FclCollisionChecker`` (python-fcl narrow phase, placements from pinocchio, no padding) on the
trajectory's own points, interpolated at ``resolution`` (default 0.005 rad, 4x finer than the
planner's 0.02 rad); the final TCP pose comes from pinocchio's forward kinematics. Checks:

* the trajectory's joint names are the robot's; positions finite and within the joint limits;
* the first point equals the start configuration; times strictly increase; velocities within limits;
* no collision anywhere along the trajectory (the target is a full obstacle up to the final approach,
  then only the hand may touch it, the planner's documented rule);
* the final TCP pose lies inside one TSR of the set within ``position_tolerance`` [m] and
  ``angle_tolerance`` [rad] per dimension (IK converges to 1 mm and 0.01 rad by default).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import numpy.typing as npt
import pinocchio as pin

from gmmgrasp.collision.checker import CollisionOptions, interpolate
from gmmgrasp.collision.fcl_checker import FclCollisionChecker
from gmmgrasp.collision.scene import Obstacle, Scene
from gmmgrasp.grasps import TSRSet
from gmmgrasp.planning.pipeline import PlanResult
from gmmgrasp.robots.model import Robot

FloatArray = npt.NDArray[np.float64]


@dataclass(frozen=True)
class PlanValidation:
    """``valid`` iff ``problems`` is empty; ``states_checked`` counts collision checks made."""

    valid: bool
    problems: tuple[str, ...]
    states_checked: int


def tcp_pose_pinocchio(robot: Robot, q: FloatArray) -> FloatArray:
    """``T_base_tcp`` (4, 4) from pinocchio's frame placement (not the package's own kinematics)."""
    data = robot.model.createData()
    pin.framesForwardKinematics(robot.model, data, np.asarray(q, dtype=np.float64))
    return np.asarray(np.linalg.inv(robot.T_world_base) @ data.oMf[robot.tcp_frame_id].homogeneous)


def validate_plan(
    robot: Robot,
    scene: Scene,
    start_q: FloatArray,
    T_base_object: FloatArray,
    tsr_set: TSRSet,
    result: PlanResult,
    *,
    target: Obstacle | None = None,
    resolution: float = 0.005,
    position_tolerance: float = 2e-3,
    angle_tolerance: float = 2e-2,
    collision: CollisionOptions | None = None,
) -> PlanValidation:
    """Re-check ``result``'s trajectory from scratch; see the module docstring for the checks."""
    problems: list[str] = []
    traj = result.trajectory
    if not result.success or traj is None or result.approach_index is None:
        return PlanValidation(False, ("no trajectory to validate",), 0)
    P = traj.positions
    if traj.joint_names != robot.joint_names:
        problems.append(f"joint names {traj.joint_names} are not the robot's {robot.joint_names}")
    if not np.all(np.isfinite(P)):
        problems.append("non-finite positions")
        return PlanValidation(False, tuple(problems), 0)
    out = np.flatnonzero(~robot.within_limits(P, tol=1e-9))
    if out.size:
        problems.append(f"{out.size} points outside the joint limits (first: point {int(out[0])})")
    if not np.allclose(P[0], np.asarray(start_q, dtype=np.float64), rtol=0.0, atol=1e-9):
        problems.append("the first point is not the start configuration")
    dt = np.diff(traj.time_from_start)
    if np.any(dt <= 0.0):
        problems.append("time_from_start does not strictly increase")
    if np.any(np.abs(traj.velocities) > robot.velocity_limits * (1.0 + 1e-6)):
        problems.append("a velocity exceeds its joint's limit")

    opts = (collision or CollisionOptions()).model_copy(update={"padding": 0.0, "self_padding": 0.0})
    transit = FclCollisionChecker(robot, scene, target=target, options=opts)
    approach = FclCollisionChecker(robot, scene, target=target, allow_hand_target_contact=True, options=opts)
    split = int(traj.waypoint_indices[result.approach_index])
    checks = 0
    for checker, lo, hi in ((transit, 0, split), (approach, split, P.shape[0] - 1)):
        for i in range(lo, hi):
            Q = interpolate(P[i], P[i + 1], resolution)
            hit = checker.in_collision_batch(Q)
            checks += Q.shape[0]
            if hit.any():
                problems.append(
                    f"collision between points {i} and {i + 1} (at {np.round(Q[np.argmax(hit)], 4).tolist()})"
                )
                break
    if split == P.shape[0] - 1:  # no approach segment: the final point was checked with the target rule
        checks += 1
        if approach.in_collision(P[-1]):
            problems.append("the final configuration is in collision")

    T_base_tcp = tcp_pose_pinocchio(robot, P[-1])
    T_obj_tcp = np.linalg.inv(np.asarray(T_base_object, dtype=np.float64)) @ T_base_tcp
    inside = False
    for tsr in tsr_set.tsrs:
        e = np.abs(tsr.excess(T_obj_tcp))[0]
        if e[:3].max() <= position_tolerance and e[3:].max() <= angle_tolerance:
            inside = True
            break
    if not inside:
        problems.append("the final TCP pose is not inside any TSR of the set within tolerance")
    return PlanValidation(not problems, tuple(problems), checks)
