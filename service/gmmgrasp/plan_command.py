"""``gmmgrasp motion`` and ``gmmgrasp plan``: MoveIt YAML in, the service's operations, a trajectory out.

A MoveIt user keeps a problem as a ``moveit_msgs/PlanningScene`` YAML (collision objects: box, cylinder,
sphere, mesh; read by ``collision.read_planning_scene``) and often a ``moveit_msgs/MotionPlanRequest``
YAML (``start_state.joint_state``, ``goal_constraints[0].joint_constraints``), as MotionBenchMaker writes
them. These commands turn them into the same wire requests HTTP and Zenoh clients send
(``MotionRequest`` / ``PlanRequest``) and answer them with ``operations.motion`` / ``operations.plan``, so
the command line, HTTP and Zenoh cannot drift apart.

* start: ``--start q1,...,qn`` [rad], else the request's start state (joints matched by name; other
  joints, e.g. fingers, ignored), else the robot's home;
* motion goal: ``--goal-joints q1,...,qn``, ``--goal-pose x,y,z,qx,qy,qz,qw`` (TCP in the base frame,
  quaternion (x, y, z, w)) with ``--position-tolerance`` / ``--orientation-tolerance``, else the
  request's joint constraints read as MoveIt reads them (``moveit_joint_goal``: a constraint outside
  the joint limits is moved onto them, here up to ``MOVEIT_BOUNDS_CLAMP``); pose and orientation
  constraints in a request are not read (give ``--goal-pose``);
* ``--target ID``: a collision object of the scene taken out of the obstacles: for ``motion`` the held
  object the hand may touch, for ``plan`` the object to grasp (a cylinder or box becomes the grasp
  template, at its pose).

The summary goes to stdout (``--json``: the whole response instead), the trajectory
(``trajectory_msgs/JointTrajectory`` as JSON) to ``--out``. Exit code 0: planned; 1: no plan (the reason
is printed); 2: bad input.
"""

from __future__ import annotations

import json
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
import typer
import yaml  # type: ignore[import-untyped]  # PyYAML ships no type stubs
from pydantic import ValidationError

from gmmgrasp import collision, operations
from gmmgrasp.conversions import matrix_to_wire_pose
from gmmgrasp.errors import GmmGraspError, InvalidInputError
from gmmgrasp.kinematics import kinematics_for
from gmmgrasp.planning import fast_rrt
from gmmgrasp.registry import LoadedRobot, load_robot_table
from gmmgrasp.robots import Robot, load_robot
from gmmgrasp.schemas import (
    BoxObject,
    CylinderObject,
    JointGoal,
    JointTrajectory,
    MotionOptionsWire,
    MotionRequest,
    MotionResponse,
    PlanOptionsWire,
    PlanRequest,
    PlanResponse,
    PoseGoal,
    Sampler,
    make_pose,
)
from gmmgrasp.settings import DEFAULT_TABLES_DIR, Limits


class CommandError(Exception):
    """Bad command-line input; the message says what to fix."""


# ----------------------------------------------------------------------------------- reading input


def parse_floats(text: str, n: int, what: str) -> list[float]:
    """``n`` finite numbers from ``"a,b,c"`` (spaces allowed)."""
    parts = [p for p in text.replace(" ", ",").split(",") if p]
    try:
        values = [float(p) for p in parts]
    except ValueError:
        raise CommandError(f"{what}: expected {n} numbers separated by commas, got {text!r}") from None
    if len(values) != n or not all(np.isfinite(values)):
        raise CommandError(f"{what}: expected {n} finite numbers, got {text!r}")
    return values


def read_yaml(path: Path, what: str) -> Mapping[str, Any]:
    try:
        with path.open(encoding="utf-8") as f:
            data = yaml.safe_load(f)
    except (OSError, yaml.YAMLError) as exc:
        raise CommandError(f"{what} {path}: {exc}") from None
    if not isinstance(data, Mapping):
        raise CommandError(f"{what} {path}: not a YAML mapping")
    return data


def _by_name(robot: Robot, names: Sequence[Any], positions: Sequence[Any], where: str) -> list[float]:
    values = dict(zip((str(n) for n in names), positions, strict=False))
    missing = [j for j in robot.joint_names if j not in values]
    if missing:
        raise CommandError(f"{where}: no value for {', '.join(missing)}")
    return [float(values[j]) for j in robot.joint_names]


def request_start(robot: Robot, request: Mapping[str, Any]) -> list[float] | None:
    """The arm joints of a MoveIt request's ``start_state.joint_state`` (by name; else the first ``dof``)."""
    state = (request.get("start_state") or {}).get("joint_state") or {}
    positions = state.get("position") or []
    if not positions:
        return None
    names = state.get("name") or []
    if names:
        return _by_name(robot, names, positions, "start_state.joint_state")
    if len(positions) < robot.dof:
        raise CommandError(f"start_state.joint_state: {len(positions)} positions for {robot.dof} joints")
    return [float(v) for v in positions[: robot.dof]]


#: How far outside the joint limits [rad] a MoveIt joint constraint may lie and be moved onto them
#: (``JointGoal.tolerance``; the wire's bound on it). MoveIt's ``JointConstraint::configure`` moves a
#: constraint that lies outside the bounds onto the bound ("Assuming maximum bounds instead") however
#: far out it is; the service keeps a bound so that a goal for another robot's model is refused
#: (``goal_out_of_limits``) rather than silently changed.
MOVEIT_BOUNDS_CLAMP = 0.1


def moveit_joint_goal(positions: Sequence[float]) -> JointGoal:
    """A MoveIt joint goal as the service's ``JointGoal``: positions in ``joint_names`` order, moved onto
    the joint limits when outside them by at most ``MOVEIT_BOUNDS_CLAMP`` (MoveIt's reading of a joint
    constraint outside the bounds). The path ends exactly at those positions, which lie inside any goal
    region the constraints' ``tolerance_above`` / ``tolerance_below`` give, so those are not read."""
    return JointGoal(type="joints", positions=[float(v) for v in positions], tolerance=MOVEIT_BOUNDS_CLAMP)


def request_joint_goal(robot: Robot, request: Mapping[str, Any]) -> JointGoal | None:
    """The first goal constraint's joint constraints as a joint goal (None without any), read as MoveIt
    reads them (``moveit_joint_goal``)."""
    goals = request.get("goal_constraints") or []
    if not goals:
        return None
    joints = goals[0].get("joint_constraints") or []
    if not joints:
        if goals[0].get("position_constraints") or goals[0].get("orientation_constraints"):
            raise CommandError("the request's goal is a pose constraint, which is not read: give --goal-pose")
        return None
    names = [c.get("joint_name") for c in joints]
    positions = _by_name(robot, names, [c.get("position") for c in joints], "goal_constraints[0]")
    return moveit_joint_goal(positions)


def split_target(
    obstacles: list[collision.Obstacle], target: str | None
) -> tuple[list[collision.Obstacle], collision.Obstacle | None]:
    """The obstacles without ``target`` (a collision object id), and the target."""
    if target is None:
        return obstacles, None
    picked = [ob for ob in obstacles if ob.name == target]
    if len(picked) != 1:
        names = sorted({ob.name for ob in obstacles})
        how = "no" if not picked else f"{len(picked)}"
        raise CommandError(
            f"{how} collision object named {target!r} in the scene; objects: {', '.join(names)}"
        )
    return [ob for ob in obstacles if ob.name != target], picked[0]


def read_problem(
    robot: Robot, scene: Path, request: Path | None, start: str | None
) -> tuple[list[collision.Obstacle], Mapping[str, Any], list[float] | None]:
    """Scene obstacles (base frame), the parsed request (empty without one) and the start."""
    try:
        obstacles = collision.read_planning_scene(scene, base_frames=(robot.spec.base_frame,))
    except OSError as exc:
        raise CommandError(f"scene {scene}: {exc}") from None
    except InvalidInputError as exc:
        raise CommandError(f"scene {scene}: {exc}") from None
    req = read_yaml(request, "request") if request is not None else {}
    if start is not None:
        q0: list[float] | None = parse_floats(start, robot.dof, "--start")
    else:
        q0 = request_start(robot, req)
    return obstacles, req, q0


def _wire_obstacles(obstacles: list[collision.Obstacle]) -> list[Any]:
    return [operations.obstacle_to_wire(ob) for ob in obstacles]


# ----------------------------------------------------------------------------------- output


def _summary(response: MotionResponse | PlanResponse, robot: Robot) -> list[str]:
    st = response.statistics
    lines = [f"{'planned' if response.success else 'no plan'}: {response.message}"]
    if not response.success:
        lines.append(f"reason: {response.reason}")
    traj = response.trajectory
    if traj is not None and traj.points:
        P = np.array([p.positions for p in traj.points])
        length = float(np.abs(np.diff(P, axis=0)).sum(axis=1).sum()) if len(P) > 1 else 0.0
        lines.append(
            f"trajectory: {len(traj.points)} points, {traj.points[-1].time_from_start:.3f} s, "
            f"joint path {length:.3f} rad (sum over joints)"
        )
        goal = np.round(P[-1], 4).tolist()
        lines.append(f"goal ({', '.join(robot.joint_names)}): {goal}")
    lines.append(
        f"time: {st.total_time * 1e3:.1f} ms total, {st.planning_time * 1e3:.1f} ms RRT-Connect, "
        f"{st.ik_calls} IK calls, {st.collision_checks} collision checks, padding {st.padding:g} m"
    )
    return lines


def _finish(response: MotionResponse | PlanResponse, robot: Robot, out: Path | None, as_json: bool) -> None:
    if as_json:
        typer.echo(response.model_dump_json(indent=2))
    else:
        for line in _summary(response, robot):
            typer.echo(line)
    if out is not None and response.trajectory is not None:
        _write_trajectory(out, response.trajectory)
        if not as_json:
            typer.echo(f"wrote {out}")
    if not response.success:
        raise typer.Exit(code=1)


def _write_trajectory(path: Path, trajectory: JointTrajectory) -> None:
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(json.dumps(trajectory.model_dump(), indent=2) + "\n", encoding="utf-8")
    tmp.replace(path)


def _fail(message: str) -> typer.Exit:
    typer.echo(f"error: {message}", err=True)
    return typer.Exit(code=2)


def _loaded(robot: Robot, tables_dir: Path | None) -> LoadedRobot:
    """``robot`` with its kinematics, and its table from ``tables_dir`` when given, with the compiled
    kernels loaded: the time budget is for planning, not for a fresh process's start-up (as a served
    request's is, after ``gmmgrasp serve`` warmed up)."""
    table, path = None, None
    if tables_dir is not None:
        path = tables_dir / f"{robot.name}.npz"
        table = load_robot_table(robot, path)
    kinematics = kinematics_for(robot)
    kinematics.warmup()
    fast_rrt.warm_up(robot)
    return LoadedRobot(robot, kinematics, table, path if table is not None else None, None)


# ----------------------------------------------------------------------------------- commands


def motion_command(
    *,
    robot: str,
    scene: Path,
    request: Path | None,
    start: str | None,
    goal_joints: str | None,
    goal_pose: str | None,
    position_tolerance: float,
    orientation_tolerance: float,
    target: str | None,
    time_budget: float,
    seed: int | None,
    out: Path | None,
    as_json: bool,
) -> None:
    """``gmmgrasp motion``: see the module docstring."""
    try:
        arm = load_robot(robot)
        obstacles, req, q0 = read_problem(arm, scene, request, start)
        if goal_joints is not None and goal_pose is not None:
            raise CommandError("give one goal: --goal-joints or --goal-pose")
        goal: JointGoal | PoseGoal | None
        if goal_joints is not None:
            goal = JointGoal(type="joints", positions=parse_floats(goal_joints, arm.dof, "--goal-joints"))
        elif goal_pose is not None:
            x, y, z, qx, qy, qz, qw = parse_floats(goal_pose, 7, "--goal-pose")
            goal = PoseGoal(
                type="pose",
                pose=make_pose(x, y, z, {"x": qx, "y": qy, "z": qz, "w": qw}),
                position_tolerance=position_tolerance,
                orientation_tolerance=orientation_tolerance,
            )
        else:
            goal = request_joint_goal(arm, req)
            if goal is None:
                raise CommandError(
                    "no goal: give --goal-joints, --goal-pose or a --request with joint constraints"
                )
        rest, held = split_target(obstacles, target)
        body = MotionRequest(
            start=q0,
            goal=goal,
            target=None if held is None else operations.obstacle_to_wire(held),
            obstacles=_wire_obstacles(rest),
            seed=seed,
            options=MotionOptionsWire(time_budget=time_budget),
        )
        response = operations.motion(_loaded(arm, None), body, Limits())
    except (CommandError, GmmGraspError) as exc:
        raise _fail(str(exc)) from None
    except ValidationError as exc:
        raise _fail(_validation_message(exc)) from None
    _finish(response, arm, out, as_json)


def plan_command(
    *,
    robot: str,
    scene: Path,
    request: Path | None,
    start: str | None,
    target: str,
    sampler: Sampler,
    tables_dir: Path | None,
    time_budget: float,
    seed: int | None,
    out: Path | None,
    as_json: bool,
) -> None:
    """``gmmgrasp plan``: see the module docstring."""
    try:
        arm = load_robot(robot)
        obstacles, _, q0 = read_problem(arm, scene, request, start)
        rest, obj = split_target(obstacles, target)
        assert obj is not None
        template: CylinderObject | BoxObject
        if isinstance(obj, collision.Cylinder):
            template = CylinderObject(type="cylinder", radius=obj.radius, height=obj.length)
        elif isinstance(obj, collision.Box):
            template = BoxObject(
                type="box",
                size_x=float(obj.size[0]), size_y=float(obj.size[1]), size_z=float(obj.size[2])
            )
        else:
            raise CommandError(
                f"{target!r} is a {type(obj).__name__.lower()}: grasp templates are cylinders and boxes"
            )
        body = PlanRequest(
            start=q0,
            object_pose=matrix_to_wire_pose(obj.T_base_obj),
            object=template,
            obstacles=_wire_obstacles(rest),
            sampler=sampler,
            seed=seed,
            options=PlanOptionsWire(time_budget=time_budget),
        )
        tables = None if sampler == "uniform" else (tables_dir or DEFAULT_TABLES_DIR)
        response = operations.plan(_loaded(arm, tables), body, Limits())
    except (CommandError, GmmGraspError) as exc:
        raise _fail(str(exc)) from None
    except ValidationError as exc:
        raise _fail(_validation_message(exc)) from None
    _finish(response, arm, out, as_json)


def _validation_message(exc: ValidationError) -> str:
    first = exc.errors(include_url=False)[0]
    where = "/".join(str(p) for p in first["loc"])
    return f"{where}: {first['msg']}" + (
        f" (and {exc.error_count() - 1} more)" if exc.error_count() > 1 else ""
    )
