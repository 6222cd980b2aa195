"""Independent re-validation of a planned grasp trajectory (for tests, benchmarks and cautious callers).

Nothing here reuses the planner's checker, kinematics or timing code (in particular not toppra):
collisions are tested by a freshly built ``FclCollisionChecker`` (python-fcl narrow phase, placements
from pinocchio, no padding); the final TCP pose comes from pinocchio's forward kinematics; the motion
between the points is this module's own interpolation. Checks:

* the trajectory's joint names are the robot's; positions finite and within the joint limits;
* the first point equals the start configuration; times strictly increase; velocities and
  accelerations at the points within the robot's limits (``velocity_limits``, ``acceleration_limits``);
* **the motion a controller runs**: every interval between two points interpolated as a controller
  given positions, velocities and accelerations does (the quintic matching all three at both ends;
  ros_control's joint_trajectory_controller does this), sampled every ``sample_period`` (1 ms): every
  sampled velocity and acceleration within its limit times ``1 + limit_tolerance`` (1 %). A
  trajectory without accelerations (built from an old wire response) is interpolated by the cubic
  matching positions and velocities, and only its velocities are checked;
* no collision anywhere along that interpolated motion, sampled so that consecutive checked states
  are at most ``resolution`` apart in every joint (default 0.005 rad, 4x finer than the planner's
  0.02 rad); the target is a full obstacle up to the final approach, then only the hand may touch
  it, the planner's documented rule;
* the final TCP pose lies inside one TSR of the set within ``position_tolerance`` [m] and
  ``angle_tolerance`` [rad] per dimension (IK converges to 1 mm and 0.01 rad by default).

``validate_motion`` checks a ``planning.motion`` trajectory the same way, with the motion's target rule
(the hand may touch the held object all along, no other link may) and its goal: a joint goal within its
tolerance, a pose goal by pinocchio FK within its position and orientation tolerances, a TSR goal inside
one TSR within ``position_tolerance`` / ``angle_tolerance``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import numpy.typing as npt
import pinocchio as pin

from gmmgrasp.collision.checker import CollisionOptions
from gmmgrasp.collision.scene import Obstacle, Scene
from gmmgrasp.grasps import TSRSet
from gmmgrasp.planning.motion import JointGoal, MotionGoal, PoseGoal
from gmmgrasp.planning.pipeline import PlanResult
from gmmgrasp.planning.trajectory import JointTrajectory
from gmmgrasp.robots.model import Robot

FloatArray = npt.NDArray[np.float64]


def interpolate_points(
    times: FloatArray,
    positions: FloatArray,
    velocities: FloatArray,
    accelerations: FloatArray | None,
    sample_period: float,
) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
    """Sample the controller's interpolation of trajectory points every ``sample_period`` [s] (and at
    every point): times ``(S,)``, positions, velocities, accelerations ``(S, dof)``.

    Per interval the quintic Hermite polynomial matching positions, velocities and accelerations at
    both ends, in Hermite-basis form; with ``accelerations=None`` the cubic matching positions and
    velocities.
    """
    T = np.asarray(times, dtype=np.float64)
    grid = np.union1d(np.arange(0.0, T[-1], sample_period) + T[0], T)
    k = np.clip(np.searchsorted(T, grid, side="right") - 1, 0, T.shape[0] - 2)
    h = (T[k + 1] - T[k])[:, None]
    u = ((grid - T[k])[:, None]) / h
    p0, p1 = positions[k], positions[k + 1]
    v0, v1 = velocities[k] * h, velocities[k + 1] * h
    H: tuple[FloatArray, ...]
    dH: tuple[FloatArray, ...]
    ddH: tuple[FloatArray, ...]
    coef: tuple[FloatArray, ...]
    if accelerations is None:
        # cubic Hermite basis and its derivatives in u
        H = (2 * u**3 - 3 * u**2 + 1, u**3 - 2 * u**2 + u, -2 * u**3 + 3 * u**2, u**3 - u**2)
        dH = (6 * u**2 - 6 * u, 3 * u**2 - 4 * u + 1, -6 * u**2 + 6 * u, 3 * u**2 - 2 * u)
        ddH = (12 * u - 6, 6 * u - 4, -12 * u + 6, 6 * u - 2)
        coef = (p0, v0, p1, v1)
    else:
        a0, a1 = accelerations[k] * h**2, accelerations[k + 1] * h**2
        H = (
            1 - 10 * u**3 + 15 * u**4 - 6 * u**5,
            u - 6 * u**3 + 8 * u**4 - 3 * u**5,
            0.5 * u**2 - 1.5 * u**3 + 1.5 * u**4 - 0.5 * u**5,
            0.5 * u**3 - u**4 + 0.5 * u**5,
            -4 * u**3 + 7 * u**4 - 3 * u**5,
            10 * u**3 - 15 * u**4 + 6 * u**5,
        )
        dH = (
            -30 * u**2 + 60 * u**3 - 30 * u**4,
            1 - 18 * u**2 + 32 * u**3 - 15 * u**4,
            u - 4.5 * u**2 + 6 * u**3 - 2.5 * u**4,
            1.5 * u**2 - 4 * u**3 + 2.5 * u**4,
            -12 * u**2 + 28 * u**3 - 15 * u**4,
            30 * u**2 - 60 * u**3 + 30 * u**4,
        )
        ddH = (
            -60 * u + 180 * u**2 - 120 * u**3,
            -36 * u + 96 * u**2 - 60 * u**3,
            1 - 9 * u + 18 * u**2 - 10 * u**3,
            3 * u - 12 * u**2 + 10 * u**3,
            -24 * u + 84 * u**2 - 60 * u**3,
            60 * u - 180 * u**2 + 120 * u**3,
        )
        coef = (p0, v0, a0, a1, v1, p1)
    Q = sum(b * c for b, c in zip(H, coef, strict=True))
    dQ = sum(b * c for b, c in zip(dH, coef, strict=True)) / h
    ddQ = sum(b * c for b, c in zip(ddH, coef, strict=True)) / h**2
    return grid, np.asarray(Q), np.asarray(dQ), np.asarray(ddQ)


def _thin(Q: FloatArray, resolution: float) -> npt.NDArray[np.int64]:
    """Every ``stride``-th sample and the last, consecutive kept samples at most ``resolution`` apart in
    every joint (``stride`` from the largest step between samples; 1 when the samples are coarser)."""
    if Q.shape[0] < 2:
        return np.arange(Q.shape[0], dtype=np.int64)
    step = float(np.max(np.abs(np.diff(Q, axis=0))))
    stride = max(int(resolution // step), 1) if step > 0.0 else Q.shape[0]
    return np.union1d(np.arange(0, Q.shape[0], stride), [Q.shape[0] - 1]).astype(np.int64)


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


def _check_timing(
    robot: Robot, traj: JointTrajectory, start_q: FloatArray, sample_period: float, limit_tolerance: float
) -> tuple[list[str], tuple[FloatArray, FloatArray] | None]:
    """The checks of the points and of the controller's motion between them (module docstring); the
    problems found and the sampled motion ``(t, Q)`` (``None`` when it cannot be sampled)."""
    problems: list[str] = []
    P = traj.positions
    if traj.joint_names != robot.joint_names:
        problems.append(f"joint names {traj.joint_names} are not the robot's {robot.joint_names}")
    if not np.all(np.isfinite(P)):
        problems.append("non-finite positions")
        return problems, None
    out = np.flatnonzero(~robot.within_limits(P, tol=1e-9))
    if out.size:
        problems.append(f"{out.size} points outside the joint limits (first: point {int(out[0])})")
    if not np.allclose(P[0], np.asarray(start_q, dtype=np.float64), rtol=0.0, atol=1e-9):
        problems.append("the first point is not the start configuration")
    dt = np.diff(traj.time_from_start)
    if np.any(dt <= 0.0):
        problems.append("time_from_start does not strictly increase")
    vmax, amax = robot.velocity_limits, robot.acceleration_limits
    if np.any(np.abs(traj.velocities) > vmax * (1.0 + 1e-6)):
        problems.append("a velocity exceeds its joint's limit")
    A = traj.accelerations
    if A is not None and (A.shape != P.shape or not np.all(np.isfinite(A))):
        problems.append("accelerations must be finite, one per joint and point")
        A = None
    if A is not None and np.any(np.abs(A) > amax * (1.0 + 1e-6)):
        problems.append("an acceleration exceeds its joint's limit")
    if np.any(dt <= 0.0):
        return problems, None
    if P.shape[0] == 1:  # at rest at the start: nothing moves
        if np.any(traj.velocities != 0.0):
            problems.append("a single-point trajectory must be at rest")
        return problems, (traj.time_from_start.copy(), P.copy())

    # the motion a controller runs between the points, every sample_period
    t, Q, dQ, ddQ = interpolate_points(traj.time_from_start, P, traj.velocities, A, sample_period)
    for name, X, limit in (("velocity", dQ, vmax), ("acceleration", ddQ if A is not None else None, amax)):
        if X is None:
            continue
        ratio = np.abs(X) / limit
        i, j = np.unravel_index(int(np.argmax(ratio)), ratio.shape)
        if ratio[i, j] > 1.0 + limit_tolerance:
            n_over = int(np.sum(np.any(ratio > 1.0 + limit_tolerance, axis=1)))
            problems.append(
                f"interpolated {name} of {robot.joint_names[j]} at t = {t[i]:.3f} s is "
                f"{ratio[i, j]:.3f} x its limit ({n_over} samples over by > {limit_tolerance:.0%})"
            )
    out = np.flatnonzero(~robot.within_limits(Q, tol=1e-6))
    if out.size:
        problems.append(f"the interpolated motion leaves the joint limits (first at t = {t[out[0]]:.3f} s)")
    return problems, (t, Q)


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
    sample_period: float = 1e-3,
    limit_tolerance: float = 0.01,
    position_tolerance: float = 2e-3,
    angle_tolerance: float = 2e-2,
    collision: CollisionOptions | None = None,
) -> PlanValidation:
    """Re-check ``result``'s trajectory from scratch; see the module docstring for the checks."""
    traj = result.trajectory
    if not result.success or traj is None or result.approach_index is None:
        return PlanValidation(False, ("no trajectory to validate",), 0)
    problems, motion = _check_timing(robot, traj, start_q, sample_period, limit_tolerance)
    if motion is None:
        return PlanValidation(False, tuple(problems), 0)
    t, Q = motion
    P = traj.positions

    from gmmgrasp.collision.fcl_checker import FclCollisionChecker  # python-fcl: not for serving

    opts = (collision or CollisionOptions()).model_copy(update={"padding": 0.0, "self_padding": 0.0})
    transit = FclCollisionChecker(robot, scene, target=target, options=opts)
    approach = FclCollisionChecker(robot, scene, target=target, allow_hand_target_contact=True, options=opts)
    split = int(traj.waypoint_indices[result.approach_index])
    t_split = float(traj.time_from_start[split])
    checks = 0
    for checker, part in ((transit, t <= t_split), (approach, t >= t_split)):
        if split == P.shape[0] - 1 and checker is approach:
            break  # no approach segment: the final point is checked below with the target rule
        idx = np.flatnonzero(part)
        Qp = Q[idx][_thin(Q[idx], resolution)]
        hit = checker.in_collision_batch(Qp)
        checks += Qp.shape[0]
        if hit.any():
            first = int(np.argmax(hit))
            problems.append(f"collision on the interpolated motion (at {np.round(Qp[first], 4).tolist()})")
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


def validate_motion(
    robot: Robot,
    scene: Scene,
    start_q: FloatArray,
    trajectory: JointTrajectory,
    goal: MotionGoal,
    *,
    target: Obstacle | None = None,
    resolution: float = 0.005,
    sample_period: float = 1e-3,
    limit_tolerance: float = 0.01,
    position_tolerance: float = 2e-3,
    angle_tolerance: float = 2e-2,
    collision: CollisionOptions | None = None,
) -> PlanValidation:
    """Re-check a motion trajectory from scratch (module docstring): limits, timing, collisions, goal."""
    problems, motion = _check_timing(robot, trajectory, start_q, sample_period, limit_tolerance)
    if motion is None:
        return PlanValidation(False, tuple(problems), 0)
    _, Q = motion
    from gmmgrasp.collision.fcl_checker import FclCollisionChecker  # python-fcl: not for serving

    opts = (collision or CollisionOptions()).model_copy(update={"padding": 0.0, "self_padding": 0.0})
    checker = FclCollisionChecker(robot, scene, target=target, allow_hand_target_contact=True, options=opts)
    Qc = Q[_thin(Q, resolution)]
    hit = checker.in_collision_batch(Qc)
    if hit.any():
        first = int(np.argmax(hit))
        problems.append(f"collision on the interpolated motion (at {np.round(Qc[first], 4).tolist()})")
    q_end = trajectory.positions[-1]
    if isinstance(goal, JointGoal):
        # the goal itself, or where it lies outside the limits (by at most its tolerance) the nearest
        # configuration on them: the path must end exactly there
        q_goal = np.asarray(goal.q, dtype=np.float64)
        expected = np.clip(q_goal, robot.lower, robot.upper)
        err = float(np.abs(q_end - expected).max())
        if float(np.abs(expected - q_goal).max()) > goal.tolerance + 1e-9:
            problems.append("the joint goal lies outside the joint limits by more than its tolerance")
        elif err > 1e-9:
            problems.append(f"the final configuration is {err:.3g} rad from the joint goal")
    else:
        T_base_tcp = tcp_pose_pinocchio(robot, q_end)
        if isinstance(goal, PoseGoal):
            T_goal = np.asarray(goal.T_base_tcp, dtype=np.float64)
            dp = float(np.linalg.norm(T_base_tcp[:3, 3] - T_goal[:3, 3]))
            cos = 0.5 * (np.trace(T_goal[:3, :3].T @ T_base_tcp[:3, :3]) - 1.0)
            angle = float(np.arccos(np.clip(cos, -1.0, 1.0)))
            if dp > goal.position_tolerance + 1e-9 or angle > goal.orientation_tolerance + 1e-9:
                problems.append(
                    f"the final TCP pose is {dp * 1e3:.3f} mm and {angle:.4f} rad from the goal pose "
                    f"(tolerances {goal.position_tolerance * 1e3:g} mm, {goal.orientation_tolerance:g} rad)"
                )
        else:
            T_obj_tcp = np.linalg.inv(np.asarray(goal.T_base_object, dtype=np.float64)) @ T_base_tcp
            inside = any(
                np.abs(e[:3]).max() <= position_tolerance and np.abs(e[3:]).max() <= angle_tolerance
                for e in (tsr.excess(T_obj_tcp)[0] for tsr in goal.tsr_set.tsrs)
            )
            if not inside:
                problems.append("the final TCP pose is not inside any TSR of the goal within tolerance")
    return PlanValidation(not problems, tuple(problems), int(Qc.shape[0]))
