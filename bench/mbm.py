"""MotionBenchMaker (MBM) panda benchmark: grasp plans in shelves, boxes, cages and cluttered tables.

Problems come from an MBM tarball (default: ``../shared/benchmarks/mbm-panda/problems-dev.tar.bz2``,
``problems/<scenario>_panda/sceneNNNN.yaml`` + ``requestNNNN.yaml``, MoveIt YAML, base frame
``panda_link0``). Each scene is read by the library's MoveIt reader
(``gmmgrasp.collision.read_planning_scene``).

**Grasp mode** (default). Every MBM goal configuration holds one object of the scene in the hand: the
target is the object whose centre is nearest the goal's TCP (pinocchio FK); a cylinder becomes a
``cylinder`` template, a box a ``box`` template, with the object's own pose; every other object is an
obstacle; the request's start (the arm joints; the finger values are dropped) is the start. The
problem becomes a JSON ``/plan`` body with default options, parsed by the wire model
(``PlanRequest.model_validate_json``) and answered by ``operations.plan``, the function both the HTTP
and the Zenoh adapters call. Time is the server side ``statistics.total_time`` of one plan at a time
(warm: a few plans run first). Every returned trajectory is re-validated independently
(``planning.validate_plan``: python-fcl at 0.005 rad without padding, joint and velocity limits, the
first point is the start, the final TCP inside the object's TSR set by pinocchio FK); an invalid
trajectory counts as a failure.

**Motion mode** (``--mode motion``). The same problems as start -> goal configuration motions: a JSON
``/motion`` body (``goal`` of type ``joints`` = the MBM goal, read as MoveIt reads it: a goal up to
``plan_command.MOVEIT_BOUNDS_CLAMP`` outside the joint limits is moved onto them; ``strict`` counts
those as failures), answered by ``operations.motion``. The
held object is in the scene as the request's ``target``: an obstacle for every link except the hand's
(palm and fingers), which may touch it, as they do at the goal (MBM goals grasp it); every other
object is a plain obstacle. Every trajectory is re-validated by ``planning.validate_motion``
(python-fcl at 0.005 rad without padding, the same hand-target rule, joint, velocity and acceleration
limits sampled at 1 ms, the goal reached). A profile pass then runs the joint-space search alone on
each problem, side by side: the compiled RRT-Connect (sphere checks, coal checks, re-check of the
path, kernel time) and OMPL's RRT-Connect with Python callbacks, on the same checker and time limit;
with ``--peer mplib`` also mplib's planner (``bench/peers/mplib_peer.py``), its paths validated by the
same python-fcl rule.

    python bench/mbm.py [--quick] [--json PATH] [--scenarios box cage] [--problems 1-50]
    python bench/mbm.py --mode motion [--peer mplib] [--quick] [--json PATH]
"""

from __future__ import annotations

import argparse
import dataclasses
import io
import itertools
import json
import sys
import tarfile
import time
from collections import Counter
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from common import default_json_path, machine_info, print_table, write_json
from gmmgrasp import operations
from gmmgrasp.collision import (
    Box,
    CollisionChecker,
    Cylinder,
    Mesh,
    Obstacle,
    Scene,
    Sphere,
    interpolate,
    obstacles_from_planning_scene,
)
from gmmgrasp.collision.fcl_checker import FclCollisionChecker
from gmmgrasp.conversions import matrix_to_wire_pose
from gmmgrasp.plan_command import MOVEIT_BOUNDS_CLAMP, moveit_joint_goal
from gmmgrasp.planning import PlanResult, fast_rrt, validate_motion, validate_plan
from gmmgrasp.planning.fast_rrt import CompiledRRTConnect
from gmmgrasp.planning.rrt import RRTConnectSession
from gmmgrasp.planning.trajectory import JointTrajectory
from gmmgrasp.registry import LoadedRobot, load_registry
from gmmgrasp.schemas import GraspsRequest, MotionRequest, PlanRequest, PlanResponse
from gmmgrasp.settings import Limits

ROOT = Path(__file__).resolve().parent.parent
DEFAULT_PROBLEMS = ROOT.parent / "shared" / "benchmarks" / "mbm-panda" / "problems-dev.tar.bz2"
SCENARIOS = (
    "bookshelf_small",
    "bookshelf_tall",
    "bookshelf_thin",
    "box",
    "cage",
    "table_pick",
    "table_under_pick",
)


@dataclass(frozen=True)
class Problem:
    """One MBM problem: the scene's obstacles, the arm's start and goal joints [rad]."""

    scenario: str
    index: int
    obstacles: tuple[Obstacle, ...]
    start: np.ndarray
    goal: np.ndarray

    @property
    def id(self) -> str:
        return f"{self.scenario}/{self.index:04d}"


def load_problems(path: Path, scenarios: Iterable[str], indices: set[int] | None) -> list[Problem]:
    """Read scene and request YAML straight from the tarball (nothing is extracted to disk)."""
    wanted = set(scenarios)
    scenes: dict[tuple[str, int], Any] = {}
    requests: dict[tuple[str, int], Any] = {}
    with tarfile.open(path) as tar:
        for member in tar:
            parts = Path(member.name).parts
            if not member.isfile() or len(parts) < 2 or not parts[-1].endswith(".yaml"):
                continue
            scenario = parts[-2].removesuffix("_panda")
            stem = parts[-1].removesuffix(".yaml")
            kind, num = stem.rstrip("0123456789"), stem[len(stem.rstrip("0123456789")) :]
            if scenario not in wanted or not num or (indices is not None and int(num) not in indices):
                continue
            f = tar.extractfile(member)
            assert f is not None
            data = yaml.safe_load(io.TextIOWrapper(f, encoding="utf-8"))
            (scenes if kind == "scene" else requests)[(scenario, int(num))] = data
    out = []
    for key in sorted(scenes.keys() & requests.keys(), key=lambda k: (SCENARIOS.index(k[0]), k[1])):
        req = requests[key]
        start = np.asarray(req["start_state"]["joint_state"]["position"][:7], dtype=np.float64)
        joints = {c["joint_name"]: c["position"] for c in req["goal_constraints"][0]["joint_constraints"]}
        goal = np.array([joints[f"panda_joint{i}"] for i in range(1, 8)], dtype=np.float64)
        obstacles = tuple(obstacles_from_planning_scene(scenes[key]))
        out.append(Problem(key[0], key[1], obstacles, start, goal))
    return out


def obstacle_to_wire(ob: Obstacle) -> dict[str, Any]:
    """An obstacle as the JSON the HTTP API takes (what a MoveIt user's client would send)."""
    pose = matrix_to_wire_pose(ob.T_base_obj)
    if isinstance(ob, Box):
        return {
            "type": "box",
            "name": ob.name,
            "pose": pose,
            "size": dict(zip("xyz", ob.size.tolist(), strict=True)),
        }
    if isinstance(ob, Sphere):
        return {"type": "sphere", "name": ob.name, "pose": pose, "radius": ob.radius}
    if isinstance(ob, Cylinder):
        return {"type": "cylinder", "name": ob.name, "pose": pose, "radius": ob.radius, "length": ob.length}
    assert isinstance(ob, Mesh)
    return {
        "type": "mesh",
        "name": ob.name,
        "pose": pose,
        "vertices": [dict(zip("xyz", v, strict=True)) for v in ob.vertices.tolist()],
        "triangles": [{"vertex_indices": f} for f in ob.faces.tolist()],
    }


def held_object(loaded: LoadedRobot, problem: Problem) -> int:
    """Index of the object nearest the goal's TCP (the one the MBM goal holds)."""
    p_tcp = loaded.kinematics.fk(problem.goal)[:3, 3]
    d = [np.linalg.norm(ob.T_base_obj[:3, 3] - p_tcp) for ob in problem.obstacles]
    return int(np.argmin(d))


def plan_body(loaded: LoadedRobot, problem: Problem, options: dict[str, Any] | None) -> dict[str, Any]:
    """The ``/plan`` JSON body of a problem (see the module docstring)."""
    k = held_object(loaded, problem)
    target = problem.obstacles[k]
    if isinstance(target, Cylinder):
        obj: dict[str, Any] = {"type": "cylinder", "radius": target.radius, "height": target.length}
    elif isinstance(target, Box):
        obj = {"type": "box", **dict(zip(("size_x", "size_y", "size_z"), target.size.tolist(), strict=True))}
    else:
        raise ValueError(f"{problem.id}: held object {target.name!r} is a {type(target).__name__}")
    body: dict[str, Any] = {
        "start": problem.start.tolist(),
        "object_pose": matrix_to_wire_pose(target.T_base_obj),
        "object": obj,
        "obstacles": [obstacle_to_wire(ob) for i, ob in enumerate(problem.obstacles) if i != k],
    }
    if options:
        body["options"] = options
    return body


def validate_response(
    loaded: LoadedRobot, limits: Limits, request: PlanRequest, response: PlanResponse
) -> tuple[bool, tuple[str, ...]]:
    """Re-validate a wire response with ``planning.validate_plan`` (independent checker and FK)."""
    traj = response.trajectory
    assert traj is not None and response.approach_start is not None
    P = np.array([p.positions for p in traj.points])
    domain = JointTrajectory(
        joint_names=tuple(traj.joint_names),
        positions=P,
        velocities=np.array([p.velocities for p in traj.points]),
        time_from_start=np.array([p.time_from_start for p in traj.points]),
        waypoint_indices=np.array([0, response.approach_start], dtype=np.int64),
        accelerations=np.array([p.accelerations for p in traj.points]),
    )
    result = PlanResult(
        success=True,
        reason=None,
        message="",
        statistics=None,
        trajectory=domain,
        approach_index=1,  # type: ignore[arg-type]  # validate_plan reads only the trajectory
    )
    T_obj = operations.pose_to_matrix(request.object_pose)
    grasp_request = GraspsRequest(object_pose=request.object_pose, object=request.object)
    tsr_set = operations.grasp_tsr_set(loaded, grasp_request, limits)
    scene = operations.scene_from_wire(request.obstacles, limits)
    assert request.object is not None
    target = operations.planning.target_from_template(operations._template(request.object), T_obj)
    check = validate_plan(loaded.robot, scene, np.array(request.start), T_obj, tsr_set, result, target=target)
    return check.valid, check.problems


def run_problem(
    loaded: LoadedRobot, limits: Limits, problem: Problem, options: dict[str, Any] | None
) -> dict[str, Any]:
    body = json.dumps(plan_body(loaded, problem, options))
    request = PlanRequest.model_validate_json(body)
    t = time.perf_counter()
    response = operations.plan(loaded, request, limits)
    wall = time.perf_counter() - t
    st = response.statistics
    rec: dict[str, Any] = {
        "id": problem.id,
        "success": response.success,
        "reason": response.reason,
        "plan_s": st.total_time,
        "wall_s": wall,
        "candidates_tried": st.candidates_tried,
        "ik_calls": st.ik_calls,
        "planner_calls": st.planner_calls,
        "collision_checks": st.collision_checks,
        "valid": None,
        "path_length": None,
        "duration": None,
    }
    if response.success and response.trajectory is not None:
        valid, problems = validate_response(loaded, limits, request, response)
        rec["valid"] = valid
        if not valid:
            rec["problems"] = list(problems)
        P = np.array([p.positions for p in response.trajectory.points])
        rec["path_length"] = float(np.linalg.norm(np.diff(P, axis=0), axis=1).sum())
        rec["duration"] = response.trajectory.points[-1].time_from_start
    return rec


def moveit_goal(loaded: LoadedRobot, q: np.ndarray) -> np.ndarray:
    """The goal ``/motion`` plans to for the MBM goal ``q``: moved onto the joint limits when at most
    ``MOVEIT_BOUNDS_CLAMP`` outside them (as ``moveit_joint_goal`` asks), else ``q`` as it is."""
    lo, hi = loaded.robot.lower, loaded.robot.upper
    outside = float(np.max(np.maximum(lo - q, q - hi)))
    return np.clip(q, lo, hi) if outside <= MOVEIT_BOUNDS_CLAMP else q


def motion_body(loaded: LoadedRobot, problem: Problem, options: dict[str, Any] | None) -> dict[str, Any]:
    """The ``/motion`` JSON body of a problem: start -> MBM goal, the held object the ``target``."""
    k = held_object(loaded, problem)
    body: dict[str, Any] = {
        "start": problem.start.tolist(),
        # read as MoveIt reads the MBM request: a goal a little outside the joint limits is moved
        # onto them (plan_command.moveit_joint_goal; MBM's panda model allows a little more)
        "goal": moveit_joint_goal(problem.goal.tolist()).model_dump(mode="json"),
        "target": obstacle_to_wire(problem.obstacles[k]),
        "obstacles": [obstacle_to_wire(ob) for i, ob in enumerate(problem.obstacles) if i != k],
    }
    if options:
        body["options"] = options
    return body


def run_motion(
    loaded: LoadedRobot, limits: Limits, problem: Problem, options: dict[str, Any] | None
) -> dict[str, Any]:
    """One ``/motion`` call through ``operations.motion``, its trajectory re-validated independently."""
    request = MotionRequest.model_validate_json(json.dumps(motion_body(loaded, problem, options)))
    t, cpu = time.perf_counter(), time.thread_time()
    response = operations.motion(loaded, request, limits)
    wall, cpu = time.perf_counter() - t, time.thread_time() - cpu
    st = response.statistics
    rec: dict[str, Any] = {
        "id": problem.id,
        "success": response.success,
        "reason": response.reason,
        "plan_s": st.total_time,
        "planning_s": st.planning_time,
        "wall_s": wall,
        # the call runs on this thread: its CPU time is about what it takes on an idle core
        "cpu_s": cpu,
        "collision_checks": st.collision_checks,
        "path_status": st.path_status,
        # how far the MBM goal lies outside our URDF's joint limits, [rad] (0: inside)
        "goal_outside_limits": float(
            np.max(np.maximum(loaded.robot.lower - problem.goal, problem.goal - loaded.robot.upper).clip(0.0))
        ),
        "valid": None,
        "path_length": None,
        "duration": None,
    }
    if response.success and response.trajectory is not None:
        traj = response.trajectory
        domain = JointTrajectory(
            joint_names=tuple(traj.joint_names),
            positions=np.array([p.positions for p in traj.points]),
            velocities=np.array([p.velocities for p in traj.points]),
            time_from_start=np.array([p.time_from_start for p in traj.points]),
            waypoint_indices=np.array([0, len(traj.points) - 1], dtype=np.int64),
            accelerations=np.array([p.accelerations for p in traj.points]),
        )
        assert request.target is not None
        scene = operations.scene_from_wire(request.obstacles, limits, request.target)
        target = operations._obstacle_from_wire(request.target, "/target")
        goal = operations.motion_goal_from_wire(request.goal, loaded.robot.dof, limits)
        check = validate_motion(loaded.robot, scene, problem.start, domain, goal, target=target)
        rec["valid"] = check.valid
        if not check.valid:
            rec["problems"] = list(check.problems)
        P = domain.positions
        rec["path_length"] = float(np.linalg.norm(np.diff(P, axis=0), axis=1).sum())
        rec["duration"] = float(domain.time_from_start[-1])
    return rec


def profile_motion(loaded: LoadedRobot, problem: Problem, time_limit: float) -> dict[str, Any]:
    """The joint-space search alone, compiled vs OMPL, on one checker (hand may touch the held object).

    Where the time goes: sphere-kernel checks, coal checks (states the spheres could not clear), the
    re-check of the returned path (spheres, coal for the rest); and OMPL's total with its Python
    validity callbacks.
    """
    robot = loaded.robot
    k = held_object(loaded, problem)
    others = [ob for i, ob in enumerate(problem.obstacles) if i != k]
    out: dict[str, Any] = {"id": problem.id}
    for planner in ("compiled", "ompl"):
        checker = CollisionChecker(
            robot, Scene(tuple(others)), target=problem.obstacles[k], allow_hand_target_contact=True
        )
        t = time.perf_counter()
        if planner == "compiled":
            session = CompiledRRTConnect(
                checker, problem.start, problem.goal[None], hand_target_contact=True, seed=problem.index
            )
            path = session.solve(time_limit)
            out["compiled"] = {
                "success": path.success,
                "time_s": time.perf_counter() - t,
                "checks": session.checks,
                "coal_checks": session.coal_checks,
                "verify_s": session.verify_time,
                "simplify_s": path.simplify_time - session.verify_time,
            }
        else:
            path = RRTConnectSession(
                robot.lower, robot.upper, checker.is_free, problem.start, problem.goal
            ).solve(time_limit)
            out["ompl"] = {
                "success": path.success,
                "time_s": time.perf_counter() - t,
                "checks": path.validity_checks,
                "coal_checks": checker.n_coal_checks,
                "simplify_s": path.simplify_time,
            }
    return out


def summarise_profile(profiles: list[dict[str, Any]]) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for planner in ("compiled", "ompl", "mplib"):
        rows = [p[planner] for p in profiles if planner in p]
        if not rows:
            continue
        t = np.array([r["time_s"] for r in rows]) * 1e3
        checks = np.array([r.get("checks", 0) for r in rows], dtype=float)
        coal = np.array([r.get("coal_checks", 0) for r in rows], dtype=float)
        out[planner] = {
            "problems": len(rows),
            "success_rate": float(np.mean([r["success"] for r in rows])),
            "invalid_paths": int(sum(1 for r in rows if r.get("valid") is False)),
            "time_ms_p50": float(np.percentile(t, 50)),
            "time_ms_p95": float(np.percentile(t, 95)),
            "checks_p50": float(np.median(checks)),
            "coal_share": float(coal.sum() / max(checks.sum(), 1.0)),
        }
        if planner == "compiled":  # shares of the total time: re-check, simplification
            total = float(sum(r["time_s"] for r in rows))
            out[planner]["verify_share"] = float(sum(r["verify_s"] for r in rows) / max(total, 1e-12))
            out[planner]["simplify_share"] = float(sum(r["simplify_s"] for r in rows) / max(total, 1e-12))
    if "compiled" in out and "ompl" in out:
        out["ompl_over_compiled_p50"] = out["ompl"]["time_ms_p50"] / max(out["compiled"]["time_ms_p50"], 1e-9)
    return out


def summarise_motion(records: list[dict[str, Any]]) -> dict[str, Any]:
    """``summarise`` plus trajectory durations, the goals moved onto the joint limits (MoveIt's reading of
    a goal outside them, up to ``MOVEIT_BOUNDS_CLAMP``; further out ``goal_out_of_limits``) and success
    counting those as failures (``success_rate_strict``: the goal taken exactly as written)."""
    base = summarise(records)
    ok = [r for r in records if r["success"] and r["valid"]]
    durations = [r["duration"] for r in ok]
    base["trajectory_s_p50"] = float(np.median(durations)) if durations else None
    for key, field in (("search", "planning_s"), ("cpu", "cpu_s")):
        ms = np.array([r[field] for r in records]) * 1e3
        base[f"{key}_ms_p50"] = float(np.percentile(ms, 50)) if ms.size else float("nan")
        base[f"{key}_ms_p95"] = float(np.percentile(ms, 95)) if ms.size else float("nan")
    outside = [r["goal_outside_limits"] for r in records if r["goal_outside_limits"] > 0.0]
    base["goals_moved_onto_limits"] = sum(1 for v in outside if v <= MOVEIT_BOUNDS_CLAMP)
    base["goals_out_of_limits"] = sum(1 for v in outside if v > MOVEIT_BOUNDS_CLAMP)
    base["goal_outside_limits_rad"] = sorted(outside)
    strict = [r for r in ok if r["goal_outside_limits"] == 0.0]
    base["success_rate_strict"] = len(strict) / len(records) if records else float("nan")
    return base


def summarise(records: list[dict[str, Any]]) -> dict[str, Any]:
    n = len(records)
    ok = [r for r in records if r["success"] and r["valid"]]
    invalid = sum(1 for r in records if r["success"] and not r["valid"])
    times = np.array([r["plan_s"] for r in records]) * 1e3
    lengths = [r["path_length"] for r in ok]
    return {
        "problems": n,
        "solved": len(ok),
        "success_rate": len(ok) / n if n else float("nan"),
        "plan_ms_p50": float(np.percentile(times, 50)) if n else float("nan"),
        "plan_ms_p95": float(np.percentile(times, 95)) if n else float("nan"),
        "invalid_trajectories": invalid,
        "path_length_p50": float(np.median(lengths)) if lengths else None,
        "reasons": dict(Counter(r["reason"] for r in records if not r["success"])),
    }


def budget_check(
    loaded: LoadedRobot, limits: Limits, problems: list[Problem], n: int, budget: float
) -> dict[str, Any]:
    """``n`` plans with ``time_budget = budget``: wall time of ``operations.plan`` past the budget."""
    over = []
    for i in range(n):
        p = problems[i % len(problems)]
        request = PlanRequest.model_validate_json(json.dumps(plan_body(loaded, p, {"time_budget": budget})))
        t = time.perf_counter()
        operations.plan(loaded, request, limits, received_at=t)
        over.append(time.perf_counter() - t - budget)
    ms = np.array(over) * 1e3
    res = {
        "budget_ms": budget * 1e3,
        "calls": n,
        "overrun_ms_p50": float(np.percentile(ms, 50)),
        "overrun_ms_p99": float(np.percentile(ms, 99)),
        "overrun_ms_max": float(ms.max()),
        "over_2ms": int((ms > 2.0).sum()),
    }
    print_table(
        ["budget ms", "calls", "overrun p50 ms", "p99 ms", "max ms", "> 2 ms"],
        [
            [
                res["budget_ms"],
                n,
                res["overrun_ms_p50"],
                res["overrun_ms_p99"],
                res["overrun_ms_max"],
                res["over_2ms"],
            ]
        ],
        title="A 10 ms time budget: wall time of operations.plan past it (negative: finished early)",
    )
    return res


def run_all(
    run: Any, problems: list[Problem], args: argparse.Namespace, detail: Any
) -> tuple[dict[str, list[dict[str, Any]]], float]:
    """``run`` on a few problems to warm up (kernels, coal models, OMPL), then on every problem, one at
    a time; records per scenario and the wall time. ``--verbose``: a line each, ``detail(rec)`` last."""
    for p in problems[:3]:
        run(p)
    records: dict[str, list[dict[str, Any]]] = {s: [] for s in args.scenarios}
    t0 = time.perf_counter()
    for p in problems:
        rec = run(p)
        records[p.scenario].append(rec)
        if args.verbose:
            print(
                f"{rec['id']}: {'ok' if rec['success'] else rec['reason']}"
                f"{'' if rec['valid'] in (None, True) else ' INVALID ' + str(rec.get('problems'))}"
                f" {rec['plan_s'] * 1e3:.1f} ms, {detail(rec)}",
                flush=True,
            )
    return records, time.perf_counter() - t0


def parse_range(text: str | None) -> set[int] | None:
    if not text:
        return None
    out: set[int] = set()
    for part in text.split(","):
        lo, _, hi = part.partition("-")
        out.update(range(int(lo), int(hi or lo) + 1))
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=(__doc__ or "").splitlines()[0])
    ap.add_argument("--problems-file", type=Path, default=DEFAULT_PROBLEMS, help="MBM tarball")
    ap.add_argument("--quick", action="store_true", help="problems 1-4 of each scenario (< 60 s)")
    ap.add_argument("--scenarios", nargs="+", default=list(SCENARIOS), choices=SCENARIOS)
    ap.add_argument("--problems", default=None, help="problem numbers, e.g. 1-10,17")
    ap.add_argument("--time-budget", type=float, default=None, help="plan options.time_budget [s]")
    ap.add_argument("--tables-dir", type=Path, default=ROOT / "tables")
    ap.add_argument("--json", type=Path, default=default_json_path("mbm"))
    ap.add_argument("--verbose", action="store_true", help="one line per problem")
    ap.add_argument("--mode", choices=("grasp", "motion"), default="grasp", help="/plan or /motion")
    ap.add_argument("--peer", choices=("mplib",), default=None, help="motion mode: also run this planner")
    ap.add_argument(
        "--profile-time", type=float, default=5.0, help="motion mode: time limit of the profile pass [s]"
    )
    ap.add_argument(
        "--budget-check",
        type=int,
        default=0,
        metavar="N",
        help="also time N plans with a 10 ms budget (cycling the problems): how far past it they run",
    )
    args = ap.parse_args(argv)
    if not args.problems_file.is_file():
        print(f"no MBM problems at {args.problems_file}", file=sys.stderr)
        return 2
    indices = parse_range(args.problems) or (set(range(1, 5)) if args.quick else None)
    registry = load_registry(args.tables_dir, ["panda"])
    loaded = registry.get("panda")
    limits = Limits()
    problems = load_problems(args.problems_file, args.scenarios, indices)
    options = {"time_budget": args.time_budget} if args.time_budget else None
    if args.mode == "motion":
        return motion_main(args, loaded, limits, problems, options)
    records, wall = run_all(
        lambda p: run_problem(loaded, limits, p, options),
        problems,
        args,
        lambda rec: f"{rec['candidates_tried']} tried, {rec['planner_calls']} rrt",
    )
    grasp = {s: summarise(r) for s, r in records.items() if r}
    grasp["overall"] = summarise([x for r in records.values() for x in r])
    rows = [
        [
            s,
            f"{g['solved']}/{g['problems']}",
            f"{100 * g['success_rate']:.1f} %",
            g["plan_ms_p50"],
            g["plan_ms_p95"],
            g["invalid_trajectories"],
            g["path_length_p50"],
            ", ".join(f"{k} {v}" for k, v in sorted(g["reasons"].items())),
        ]
        for s, g in grasp.items()
    ]
    budget = f", time_budget {args.time_budget:g} s" if options else ""
    print_table(
        ["scenario", "solved", "success", "p50 ms", "p95 ms", "invalid", "path rad", "failures"],
        rows,
        title=f"MBM grasp plans (panda, default /plan options{budget})",
    )
    out = {
        "benchmark": "mbm",
        "mode": "grasp",
        "quick": bool(args.quick),
        "problems_file": args.problems_file.name,
        "options": options or {},
        "wall_s": wall,
        "machine": machine_info(),
        "grasp": grasp,
        "records": records,
    }
    if args.budget_check:
        out["budget_check"] = budget_check(loaded, limits, problems, args.budget_check, 0.010)
    path = write_json(args.json, out)
    print(f"wrote {path}")
    return 0


def motion_main(
    args: argparse.Namespace,
    loaded: LoadedRobot,
    limits: Limits,
    problems: list[Problem],
    options: dict[str, Any] | None,
) -> int:
    """``--mode motion``: every problem through ``operations.motion``, then the profile pass."""
    fast_rrt.warm_up(loaded.robot)
    records, wall = run_all(
        lambda p: run_motion(loaded, limits, p, options),
        problems,
        args,
        lambda rec: f"{rec['collision_checks']} checks, {rec['path_status']}",
    )
    motion = {s: summarise_motion(r) for s, r in records.items() if r}
    motion["overall"] = summarise_motion([x for r in records.values() for x in r])
    print_table(
        [
            "scenario",
            "solved",
            "success",
            "strict",
            "p50 ms",
            "p95 ms",
            "search p50/p95",
            "cpu p50/p95",
            "invalid",
            "path rad",
            "traj s",
            "failures",
        ],
        [
            [
                s,
                f"{g['solved']}/{g['problems']}",
                f"{100 * g['success_rate']:.1f} %",
                f"{100 * g['success_rate_strict']:.1f} %",
                g["plan_ms_p50"],
                g["plan_ms_p95"],
                f"{g['search_ms_p50']:.1f} / {g['search_ms_p95']:.0f}",
                f"{g['cpu_ms_p50']:.1f} / {g['cpu_ms_p95']:.0f}",
                g["invalid_trajectories"],
                g["path_length_p50"],
                g["trajectory_s_p50"],
                ", ".join(f"{k} {v}" for k, v in sorted(g["reasons"].items())),
            ]
            for s, g in motion.items()
        ],
        title="MBM motions (panda, start -> goal configuration, default /motion options"
        + (f", time_budget {args.time_budget:g} s" if options else "")
        + "; p50/p95: whole call server-side, search: joint-space search with its re-check, cpu: the "
        "call's CPU time)",
    )
    # the profile pass: the joint-space search alone, side by side
    profiles = []
    peer = None
    if args.peer == "mplib":
        from peers import mplib_peer

        peer = mplib_peer
    for p in problems:
        # the goal the /motion call planned to (moved onto the limits as MoveIt would), for every planner
        p = dataclasses.replace(p, goal=moveit_goal(loaded, p.goal))
        prof = profile_motion(loaded, p, args.profile_time)
        if peer is not None:
            prof["mplib"] = run_peer(loaded, peer, p, args.profile_time)
        profiles.append(prof)
    summary = {
        s: summarise_profile([x for x in profiles if x["id"].startswith(s + "/")]) for s in args.scenarios
    }
    summary["overall"] = summarise_profile(profiles)
    rows = []
    for s, by in summary.items():
        for planner in ("compiled", "ompl", "mplib"):
            if planner in by:
                g = by[planner]
                rows.append(
                    [
                        s,
                        planner,
                        f"{100 * g['success_rate']:.1f} %",
                        g["time_ms_p50"],
                        g["time_ms_p95"],
                        g["invalid_paths"],
                        g["checks_p50"],
                        f"{100 * g['coal_share']:.1f} %",
                        f"{100 * g.get('verify_share', float('nan')):.1f} %",
                    ]
                )
    print_table(
        ["scenario", "planner", "success", "p50 ms", "p95 ms", "invalid", "checks p50", "coal", "re-check"],
        rows,
        title=f"Joint-space search alone, {args.profile_time:g} s limit, same checker (coal: share of "
        "checks that went to coal; re-check: share of time in the final re-check of the path)",
    )
    out = {
        "benchmark": "mbm",
        "mode": "motion",
        "quick": bool(args.quick),
        "problems_file": args.problems_file.name,
        "options": options or {},
        "wall_s": wall,
        "machine": machine_info(),
        "motion": motion,
        "search": summary,
        "records": records,
        "profiles": profiles,
    }
    path = write_json(args.json, out)
    print(f"wrote {path}")
    return 0


def run_peer(loaded: LoadedRobot, peer: Any, problem: Problem, time_limit: float) -> dict[str, Any]:
    """The peer planner on one problem; its path re-checked by python-fcl under our rule."""
    k = held_object(loaded, problem)
    others = [ob for i, ob in enumerate(problem.obstacles) if i != k]
    res = peer.solve(
        peer.PeerProblem.panda(
            problem.start, problem.goal, tuple(others), held=problem.obstacles[k], name=problem.id
        ),
        time_limit,
        problem.index,
    )
    rec: dict[str, Any] = {"success": bool(res.success), "time_s": float(res.planning_time), "valid": None}
    if res.success:
        fresh = FclCollisionChecker(
            loaded.robot, Scene(tuple(others)), target=problem.obstacles[k], allow_hand_target_contact=True
        )
        W = np.asarray(res.waypoints, dtype=np.float64)
        hits = (fresh.in_collision_batch(interpolate(a, b, 0.005)).any() for a, b in itertools.pairwise(W))
        rec["valid"] = not any(hits)
        rec["success"] = rec["valid"]
    return rec


if __name__ == "__main__":
    sys.exit(main())
