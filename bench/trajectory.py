"""Trajectory benchmark: rest to rest vs ``finish_trajectory`` (shortcut + TOPP-RA) on the same paths.

Paths from three sources, all on the Panda:

* ``plan``: ``plan_grasp`` of the paper's can (default options, the shipped panda table) on
  ``bench/plan.py``'s scenes (a table plus 0, 3 or 8 boxes around the can, random placements), from
  home and from random collision-free starts (which make RRT-Connect detours more likely);
* ``mbm-grasp``: ``plan_grasp`` on MotionBenchMaker dev problems (``--problems`` of each scenario):
  the object nearest the goal's hand is the target, the rest obstacles, the request's start the start
  (``bench/mbm.py``'s grasp mode, here in-process);
* ``mbm-motion``: RRT-Connect from the MBM start to its goal configuration (a ``/motion`` joint goal),
  the held object a target the hand may touch over the whole motion (``planning.motion``'s rule).

Each path is timed three ways, side by side:

* ``shipped``: ``time_parameterize`` as ``/plan`` returned it before this work (rest to rest, the
  scalar ``TimingOptions().acceleration_limit`` for every joint);
* ``rest``: rest to rest with the robot's acceleration limits (the same limits as the smoother);
* ``smooth``: ``planning.smoothing.finish_trajectory`` with default options (its own time limit
  ``TimingOptions().time_limit``, no outer deadline), with the planner's padded checker and rule; the
  final approach (pre-grasp to grasp) is kept straight and rest to rest.

Every trajectory is re-validated independently: grasp plans by ``planning.validate_plan`` (python-fcl
without padding on the controller's quintic through the points sampled every 1 ms, velocities and
accelerations within limits with 1 % tolerance, final TCP in the TSR); motions by the same checks
written here from ``validation.interpolate_points`` and ``FclCollisionChecker`` (the hand may touch
the held object). A limit violation is any problem about a velocity or acceleration.

Smoothing time is the wall time of ``finish_trajectory`` (one core, kernels warmed; ``cpu``: the
thread's CPU time, what it costs without other processes on the core). The deadline
check runs ``finish_trajectory`` on every RRT path again with ``deadline = now + d`` for a few ``d``
and records how far past the deadline it returned and what it returned (every result validated).

    python bench/trajectory.py [--quick] [--placements 10] [--problems 1-20] [--json PATH]
"""

from __future__ import annotations

import argparse
import dataclasses
import sys
import time
from collections import Counter
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from common import default_json_path, machine_info, percentiles_ms, pin_to_one_core, print_table, write_json
from gmmgrasp.collision import Box, CollisionChecker, Cylinder, Obstacle, Scene
from gmmgrasp.collision.fcl_checker import FclCollisionChecker
from gmmgrasp.grasps import PAPER_CAN, ObjectTemplate, TSRSet, template_tsr_set
from gmmgrasp.grasps import Box as BoxTemplate
from gmmgrasp.grasps import Cylinder as CylinderTemplate
from gmmgrasp.kinematics import kinematics_for
from gmmgrasp.planning import fast_rrt
from gmmgrasp.planning.fast_rrt import FINE_CHECK_BELOW, FINE_RESOLUTION, plan_with_margin_ladder
from gmmgrasp.planning.pipeline import PlanOptions, PlanResult, plan_grasp, target_from_template
from gmmgrasp.planning.smoothing import finish_trajectory, warm_up
from gmmgrasp.planning.trajectory import JointTrajectory, TimingOptions, time_parameterize
from gmmgrasp.planning.validation import interpolate_points, validate_plan
from gmmgrasp.robots import Robot, load_robot
from gmmgrasp.tables import ReachabilityTable, load_table
from mbm import DEFAULT_PROBLEMS, SCENARIOS, Problem, load_problems, parse_range
from plan import SCENES, SETUPS, TABLES_DIR, build_scene, random_placement, scene_layout

METHODS = ("shipped", "rest", "smooth")
DEADLINES = (0.002, 0.005, 0.010)  # [s] from the call, for the deadline check


@dataclasses.dataclass
class Path_:
    """One planned path and what is needed to time and re-validate it."""

    source: str
    group: str
    waypoints: np.ndarray
    keep_from: int
    status: str
    checker: CollisionChecker  # the checker the transit was verified with (the margin it kept)
    resolution: float  # the resolution it was verified at, [rad]
    hand_target_contact: bool  # the transit's target rule
    validate: Callable[[JointTrajectory], tuple[str, ...]]


def _is_limit_problem(p: str) -> bool:
    return "velocity" in p or "acceleration" in p


# ----------------------------------------------------------------------------------- paths


def random_start(robot: Robot, checker: CollisionChecker, rng: np.random.Generator) -> np.ndarray:
    """A collision-free configuration (coal, the planner's padding)."""
    while True:
        q = robot.random_configurations(1, rng)[0]
        if not checker.in_collision(q):
            return q


def grasp_path(
    source: str,
    group: str,
    robot: Robot,
    scene: Scene,
    start: np.ndarray,
    T_obj: np.ndarray,
    template: ObjectTemplate,
    res: PlanResult,
    opts: PlanOptions,
) -> Path_:
    """A successful plan's waypoints with the pipeline's transit checker and ``validate_plan``: the
    margin the path kept (``statistics.padding``); one below ``fast_rrt.FINE_CHECK_BELOW`` was
    verified at ``fast_rrt.FINE_RESOLUTION``."""
    assert res.waypoints is not None and res.grasp is not None and res.approach_index is not None
    target = target_from_template(template, T_obj)
    padding = res.statistics.padding
    update = {"padding": padding, "self_padding": min(padding, opts.collision.self_padding)}
    checker = CollisionChecker(robot, scene, target=target, options=opts.collision.model_copy(update=update))
    with_pregrasp = res.grasp.pregrasp_offset > 0.0
    tsr_set: TSRSet = template_tsr_set(template, robot.spec.gripper)

    def validate(traj: JointTrajectory) -> tuple[str, ...]:
        check = validate_plan(
            robot, scene, start, T_obj, tsr_set, dataclasses.replace(res, trajectory=traj), target=target
        )
        return check.problems

    return Path_(
        source,
        group,
        res.waypoints,
        # the approach stays straight; without a pre-grasp the path ends at the object, and its rule
        # (the hand may touch the target) holds throughout, as the planner used it
        res.approach_index if with_pregrasp else res.waypoints.shape[0] - 1,
        res.statistics.path_status or "?",
        checker,
        opts.rrt.resolution if padding >= FINE_CHECK_BELOW else FINE_RESOLUTION,
        not with_pregrasp,
        validate,
    )


def plan_paths(robot: Robot, table: ReachabilityTable, n_place: int, seed: int) -> tuple[list[Path_], int]:
    """``bench/plan.py``'s scenes, from home and from random starts; and the failures."""
    setup = SETUPS[robot.name]
    opts = PlanOptions()
    out: list[Path_] = []
    failures = 0
    for si, (scene_name, n_boxes) in enumerate(SCENES.items()):
        layout = scene_layout(n_boxes, seed=1000 + n_boxes)
        for start_kind in ("home", "random"):
            rng = np.random.default_rng([seed, si, start_kind == "random"])
            got = drawn = 0
            while got < n_place and drawn < 5 * n_place:
                drawn += 1
                xy, yaw = random_placement(setup, rng)
                scene, T_obj = build_scene(setup, layout, xy, yaw)
                start = robot.home
                if start_kind == "random":
                    target = target_from_template(PAPER_CAN, T_obj)
                    start = random_start(robot, CollisionChecker(robot, scene, target=target), rng)
                res = plan_grasp(robot, table, scene, start, T_obj, PAPER_CAN, PlanOptions(seed=seed + drawn))
                if not res.success:
                    failures += 1
                    continue
                got += 1
                group = f"plan/{scene_name}/{start_kind}"
                out.append(grasp_path("plan", group, robot, scene, start, T_obj, PAPER_CAN, res, opts))
    return out, failures


def held_object(robot: Robot, problem: Problem) -> int:
    """Index of the obstacle nearest the goal's TCP (the one the MBM goal holds)."""
    p_tcp = kinematics_for(robot).fk(problem.goal)[:3, 3]
    return int(np.argmin([np.linalg.norm(ob.T_base_obj[:3, 3] - p_tcp) for ob in problem.obstacles]))


def _template(ob: Obstacle) -> ObjectTemplate:
    if isinstance(ob, Cylinder):
        return CylinderTemplate(radius=ob.radius, height=ob.length)
    assert isinstance(ob, Box), ob
    return BoxTemplate(size_x=float(ob.size[0]), size_y=float(ob.size[1]), size_z=float(ob.size[2]))


def motion_validator(
    robot: Robot, scene: Scene, target: Obstacle, start: np.ndarray, goal: np.ndarray
) -> Callable[[JointTrajectory], tuple[str, ...]]:
    """``validate_plan``'s checks for a motion: limits of the controller's quintic every 1 ms (1 %),
    joint limits, python-fcl without padding every 0.005 rad (hand may touch the held object), ends."""
    fcl = FclCollisionChecker(robot, scene, target=target, allow_hand_target_contact=True)
    vmax, amax = robot.velocity_limits, robot.acceleration_limits

    def validate(traj: JointTrajectory) -> tuple[str, ...]:
        problems = []
        if not np.allclose(traj.positions[0], start, atol=1e-9) or not np.allclose(
            traj.positions[-1], goal, atol=1e-9
        ):
            problems.append("the ends are not the start and the goal")
        if np.any(np.diff(traj.time_from_start) <= 0.0):
            return (*problems, "time_from_start does not strictly increase")
        if np.any(np.abs(traj.velocities) > vmax * (1 + 1e-6)):
            problems.append("a velocity exceeds its joint's limit")
        assert traj.accelerations is not None
        if np.any(np.abs(traj.accelerations) > amax * (1 + 1e-6)):
            problems.append("an acceleration exceeds its joint's limit")
        _, Q, dQ, ddQ = interpolate_points(
            traj.time_from_start, traj.positions, traj.velocities, traj.accelerations, 1e-3
        )
        if np.max(np.abs(dQ) / vmax) > 1.01:
            problems.append(f"interpolated velocity {np.max(np.abs(dQ) / vmax):.3f} x its limit")
        if np.max(np.abs(ddQ) / amax) > 1.01:
            problems.append(f"interpolated acceleration {np.max(np.abs(ddQ) / amax):.3f} x its limit")
        if not np.all(robot.within_limits(Q, tol=1e-6)):
            problems.append("the interpolated motion leaves the joint limits")
        step = float(np.max(np.abs(np.diff(Q, axis=0)))) if Q.shape[0] > 1 else 0.0
        stride = max(int(0.005 // step), 1) if step > 0.0 else Q.shape[0]
        rows = np.union1d(np.arange(0, Q.shape[0], stride), [Q.shape[0] - 1])
        if fcl.in_collision_batch(Q[rows]).any():
            problems.append("collision on the interpolated motion")
        return tuple(problems)

    return validate


def mbm_paths(robot: Robot, table: ReachabilityTable, indices: set[int] | None) -> tuple[list[Path_], int]:
    """MBM dev problems as grasp plans and as joint-goal motions; and the failures."""
    opts = PlanOptions(time_budget=1.0)
    coll = opts.collision
    out: list[Path_] = []
    failures = 0
    for problem in load_problems(DEFAULT_PROBLEMS, SCENARIOS, indices):
        k = held_object(robot, problem)
        target, template = problem.obstacles[k], _template(problem.obstacles[k])
        scene = Scene(tuple(ob for i, ob in enumerate(problem.obstacles) if i != k))
        start = np.clip(problem.start, robot.lower, robot.upper)
        res = plan_grasp(robot, table, scene, start, target.T_base_obj, template, opts)
        if res.success:
            group = f"mbm-grasp/{problem.scenario}"
            out.append(
                grasp_path("mbm-grasp", group, robot, scene, start, target.T_base_obj, template, res, opts)
            )
        else:
            failures += 1
        # the motion to the goal configuration (joint goal), the held object touched by the hand only,
        # planned as planning.motion plans it (margin ladder)
        goal = np.clip(problem.goal, robot.lower, robot.upper)
        no_pad = coll.model_copy(update={"padding": 0.0, "self_padding": 0.0})
        checker = CollisionChecker(robot, scene, target=target, allow_hand_target_contact=True, options=coll)
        if checker.in_collision(start) or checker.in_collision(goal):
            checker = CollisionChecker(
                robot, scene, target=target, allow_hand_target_contact=True, options=no_pad
            )
            if checker.in_collision(start) or checker.in_collision(goal):
                failures += 1
                continue
        path, margin = plan_with_margin_ladder(
            checker, start, goal[None], 1.0, options=opts.rrt, seed=problem.index
        )
        if not path.success:
            failures += 1
            continue
        if margin < checker.options.padding:  # the path kept no margin: it was checked unpadded, finely
            checker = CollisionChecker(
                robot, scene, target=target, allow_hand_target_contact=True, options=no_pad
            )
        out.append(
            Path_(
                "mbm-motion",
                f"mbm-motion/{problem.scenario}",
                path.waypoints,
                path.waypoints.shape[0] - 1,
                path.status,
                checker,
                opts.rrt.resolution if margin >= FINE_CHECK_BELOW else FINE_RESOLUTION,
                True,
                motion_validator(robot, scene, target, start, goal),
            )
        )
    return out, failures


# ----------------------------------------------------------------------------------- timing


def time_path(robot: Robot, p: Path_, deadline_check: bool) -> dict[str, Any]:
    """The three timings of one path, each re-validated; one record."""
    W = p.waypoints
    trajectories = {
        "shipped": time_parameterize(W, robot.velocity_limits, robot.joint_names, TimingOptions()),
        "rest": time_parameterize(
            W, robot.velocity_limits, robot.joint_names, acceleration_limits=robot.acceleration_limits
        ),
    }
    rec: dict[str, Any] = {
        "source": p.source,
        "group": p.group,
        "path_status": p.status,
        "resolution": p.resolution,
        "padding": p.checker.options.padding,
        "waypoints": int(W.shape[0]),
        "transit_waypoints": int(p.keep_from + 1),
    }
    t0, c0 = time.perf_counter(), time.thread_time()
    traj, report = finish_trajectory(
        W,
        robot,
        p.checker,
        keep_from=p.keep_from,
        resolution=p.resolution,
        deadline=None,
        hand_target_contact=p.hand_target_contact,
    )
    rec["smooth_time_s"] = time.perf_counter() - t0
    rec["smooth_cpu_s"] = time.thread_time() - c0
    trajectories["smooth"] = traj
    rec.update(
        fallback=report.fallback,
        refinements=report.refinements,
        rescales=report.rescales,
        spline_checks=report.spline_checks,
        shortcut_s=report.shortcut_time,
        toppra_s=report.toppra_time,
        check_s=report.check_time,
        sample_s=report.sample_time,
        shortcuts_accepted=report.shortcut.accepted,
        shortcut_used=report.shortcut_used,
        transit_length_before=report.shortcut.length_before,
        transit_length_after=report.shortcut.length_after,
    )
    for name, tr in trajectories.items():
        problems = p.validate(tr)
        rec[f"{name}_duration_s"] = tr.duration
        rec[f"{name}_points"] = len(tr)
        rec[f"{name}_valid"] = not problems
        rec[f"{name}_limit_violations"] = sum(1 for q in problems if _is_limit_problem(q))
        rec[f"{name}_problems"] = list(problems)
    if deadline_check and p.status != "direct":
        rec["deadline_check"] = []
        for d in DEADLINES:
            t0, c0 = time.perf_counter(), time.thread_time()
            traj, report = finish_trajectory(
                W,
                robot,
                p.checker,
                keep_from=p.keep_from,
                resolution=p.resolution,
                deadline=t0 + d,
                hand_target_contact=p.hand_target_contact,
            )
            late = time.perf_counter() - (t0 + d)
            cpu = time.thread_time() - c0
            problems = p.validate(traj)
            rec["deadline_check"].append(
                {
                    "deadline_s": d,
                    "late_s": late,
                    "cpu_late_s": cpu - d,  # as late had the call had the core to itself
                    "fallback": report.fallback,
                    "valid": not problems,
                }
            )
    return rec


def summarise(records: list[dict[str, Any]]) -> dict[str, Any]:
    out: dict[str, Any] = {"paths": len(records)}
    if not records:
        return out
    for m in METHODS:
        d = np.array([r[f"{m}_duration_s"] for r in records])
        out[m] = {
            "duration_s_median": float(np.median(d)),
            "duration_s_mean": float(np.mean(d)),
            "points_median": float(np.median([r[f"{m}_points"] for r in records])),
            "invalid": sum(1 for r in records if not r[f"{m}_valid"]),
            "limit_violations": sum(r[f"{m}_limit_violations"] for r in records),
        }
    out["smooth"].update(percentiles_ms([r["smooth_time_s"] for r in records], (50, 95, 100)))
    cpu = percentiles_ms([r["smooth_cpu_s"] for r in records], (50, 95))
    out["smooth"].update({f"cpu_{k}": v for k, v in cpu.items()})
    out["smooth"]["fallbacks"] = dict(Counter(r["fallback"] for r in records))
    for part in ("shortcut_s", "toppra_s", "check_s", "sample_s"):
        out["smooth"][f"{part[:-2]}_ms_median"] = 1e3 * float(np.median([r[part] for r in records]))
    smooth = np.array([r["smooth_duration_s"] for r in records])
    for base in ("shipped", "rest"):
        b = np.array([r[f"{base}_duration_s"] for r in records])
        out[f"smooth_vs_{base}_ratio_median"] = float(np.median(smooth / b))
        out[f"smooth_shorter_than_{base}_median_pct"] = 100.0 * (
            1.0 - float(np.median(smooth)) / float(np.median(b))
        )
    before = np.array([r["transit_length_before"] for r in records])
    after = np.array([r["transit_length_after"] for r in records])
    out["transit_length_ratio_median"] = float(np.median(after / np.maximum(before, 1e-12)))
    out["paths_with_accepted_shortcuts"] = sum(1 for r in records if r["shortcuts_accepted"] > 0)
    out["paths_where_the_shortcut_path_was_used"] = sum(1 for r in records if r["shortcut_used"])
    checks = [c for r in records for c in r.get("deadline_check", [])]
    for d in DEADLINES:
        cs = [c for c in checks if c["deadline_s"] == d]
        if cs:
            late = np.array([c["late_s"] for c in cs])
            cpu_late = np.array([c["cpu_late_s"] for c in cs])
            out[f"deadline_{d * 1e3:g}ms"] = {
                "runs": len(cs),
                "late_ms_p50": 1e3 * float(np.percentile(late, 50)),
                "late_ms_p99": 1e3 * float(np.percentile(late, 99)),
                "late_ms_max": 1e3 * float(late.max()),
                "cpu_late_ms_p99": 1e3 * float(np.percentile(cpu_late, 99)),
                "cpu_late_ms_max": 1e3 * float(cpu_late.max()),
                "fallbacks": dict(Counter(c["fallback"] for c in cs)),
                "invalid": sum(1 for c in cs if not c["valid"]),
            }
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=(__doc__ or "").splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="3 plans per scene and start, MBM problems 1-4")
    ap.add_argument("--placements", type=int, default=None, help="plans per plan.py scene and start (10)")
    ap.add_argument("--problems", default=None, help="MBM problems of each scenario, e.g. 1-20 (default)")
    ap.add_argument("--no-deadline-check", action="store_true", help="skip the runs with a deadline")
    ap.add_argument("--json", type=Path, default=default_json_path("trajectory"))
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args(argv)
    cpu = pin_to_one_core()
    n_place = args.placements or (3 if args.quick else 10)
    problems = parse_range(args.problems or ("1-4" if args.quick else "1-20"))
    t0 = time.perf_counter()
    robot = load_robot("panda")
    table = load_table(TABLES_DIR / "panda.npz", robot)
    kinematics_for(robot).warmup()
    fast_rrt.warm_up(robot)
    warm_up(robot)
    paths, plan_failures = plan_paths(robot, table, n_place, args.seed)
    more, mbm_failures = mbm_paths(robot, table, problems)
    paths += more
    resolution = PlanOptions().rrt.resolution
    records = [time_path(robot, p, not args.no_deadline_check) for p in paths]
    rrt = [r for r in records if r["path_status"] != "direct"]
    summary: dict[str, Any] = {
        "all": summarise(records),
        "rrt_paths": summarise(rrt),
        "rrt_paths_3_to_10_transit_waypoints": summarise(
            [r for r in rrt if 3 <= r["transit_waypoints"] <= 10]
        ),
        "direct_paths": summarise([r for r in records if r["path_status"] == "direct"]),
    }
    for source in ("plan", "mbm-grasp", "mbm-motion"):
        summary[f"{source}/rrt"] = summarise([r for r in rrt if r["source"] == source])
    for group in sorted({r["group"] for r in records}):
        summary[group] = summarise([r for r in records if r["group"] == group])
    result: dict[str, Any] = {
        "benchmark": "trajectory",
        "machine": {**machine_info(), "pinned_cpu": cpu},
        "settings": {
            "robot": robot.name,
            "plans_per_scene_and_start": n_place,
            "mbm_problems": args.problems or ("1-4" if args.quick else "1-20"),
            "seed": args.seed,
            "velocity_limits": robot.velocity_limits.tolist(),
            "acceleration_limits": robot.acceleration_limits.tolist(),
            "shipped_acceleration_limit": TimingOptions().acceleration_limit,
            "timing_options": TimingOptions().model_dump(mode="json"),
            "rrt_resolution": resolution,
            "fine_resolution": FINE_RESOLUTION,
            "deadlines_s": list(DEADLINES),
            "validation": "validate_plan (motions: the same checks here): quintic through the points every "
            "1 ms, limits +1 %, python-fcl unpadded on the interpolated motion at 0.005 rad",
        },
        "summary": summary,
        "failures": {"plan": plan_failures, "mbm": mbm_failures},
        "records": records,
    }
    rows = []
    for name, s in summary.items():
        if s["paths"] == 0 or (name.count("/") >= 1 and not name.endswith("/rrt") and s["paths"] < 3):
            continue
        rows.append(
            [
                name, s["paths"],
                s["shipped"]["duration_s_median"], s["rest"]["duration_s_median"],
                s["smooth"]["duration_s_median"],
                f"{s['smooth_shorter_than_shipped_median_pct']:.1f}",
                f"{s['smooth_shorter_than_rest_median_pct']:.1f}",
                f"{s['smooth_vs_rest_ratio_median']:.3f}",
                s["smooth"]["p50_ms"], s["smooth"]["p95_ms"], s["smooth"]["p100_ms"],
                s["smooth"]["cpu_p50_ms"], s["smooth"]["cpu_p95_ms"],
                sum(v for k, v in s["smooth"]["fallbacks"].items() if k not in ("none",)),
                sum(s[m]["limit_violations"] for m in METHODS), sum(s[m]["invalid"] for m in METHODS),
            ]
        )  # fmt: skip
    result["elapsed_s"] = time.perf_counter() - t0
    print_table(
        [
            "paths", "n", "shipped s", "rest s", "smooth s", "vs shipped %", "vs rest %", "ratio/rest",
            "p50 ms", "p95 ms", "max ms", "cpu p50", "cpu p95", "rest-to-rest", "limit viol.", "invalid",
        ],
        rows,
        title="trajectory duration (median) on the same paths; finish_trajectory time (shortcut + TOPP-RA "
        "+ re-checks); rest-to-rest: paths it timed rest to rest (fallbacks and straight transits)",
    )  # fmt: skip
    r = summary["rrt_paths"]
    if r["paths"]:
        print(
            f"\nRRT paths: fallbacks {r['smooth']['fallbacks']}; median ms: shortcut "
            f"{r['smooth']['shortcut_ms_median']:.2f}, TOPP-RA {r['smooth']['toppra_ms_median']:.2f}, "
            f"re-check {r['smooth']['check_ms_median']:.2f}, sampling + controller check "
            f"{r['smooth']['sample_ms_median']:.2f}; "
            f"shortcut path used on {r['paths_where_the_shortcut_path_was_used']}"
        )
        drows = [
            [
                f"{d * 1e3:g} ms", x["runs"], x["late_ms_p50"], x["late_ms_p99"], x["late_ms_max"],
                x["cpu_late_ms_p99"], x["cpu_late_ms_max"], x["fallbacks"].get("none", 0), x["invalid"],
            ]
            for d in DEADLINES
            if (x := r.get(f"deadline_{d * 1e3:g}ms"))
        ]  # fmt: skip
        if drows:
            print_table(
                [
                    "deadline",
                    "runs",
                    "late p50 ms",
                    "p99 ms",
                    "max ms",
                    "cpu p99 ms",
                    "cpu max ms",
                    "smoothed",
                    "invalid",
                ],
                drows,
                title="RRT paths with deadline = call + d: time past it (negative: early); cpu: the "
                "call's CPU time past d (what is left when other processes take the core away)",
            )
    out = write_json(args.json, result)
    print(f"wrote {out} in {result['elapsed_s']:.1f} s (load {result['machine']['loadavg_1_5_15']})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
