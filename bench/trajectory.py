"""Trajectory benchmark: rest-to-rest vs shortcut + TOPP-RA on the same planned paths.

Plans grasps of the paper's can with ``plan_grasp`` (default options, the shipped panda table) on
``bench/plan.py``'s scenes (a table plus 0, 3 or 8 boxes around the can, random placements), from the
home configuration and from random collision-free start configurations (which make RRT-Connect
detours, not only straight segments, more likely). Each successful plan's waypoints are then timed
four ways, on the same path:

* ``shipped``: the pipeline's trajectory as it is returned today (rest to rest, the old scalar
  acceleration limit ``TimingOptions().acceleration_limit`` for every joint);
* ``rest``: rest to rest with the robot's own acceleration limits (the same limits as TOPP-RA);
* ``toppra``: ``planning.smoothing.smooth_path`` without shortcutting (OMPL's simplification only);
* ``smooth``: ``smooth_path`` with its default shortcutting, then TOPP-RA (the new default; when a
  shortcut was accepted it times both paths and keeps the faster).

The transit (start -> pre-grasp) is smoothed with the planner's collision rule (the same padded coal
checker, the target a full obstacle); the approach is kept straight. Every trajectory is
re-validated by ``planning.validation.validate_plan`` (python-fcl without padding on the controller's
quintic through the points sampled every 1 ms, velocities and accelerations within limits with 1 %
tolerance, final TCP in the TSR); a limit violation is any problem about a velocity or acceleration.
Smoothing time is the wall time of ``smooth_path`` (one core).

    python bench/trajectory.py [--quick] [--placements 20] [--json PATH]
"""

from __future__ import annotations

import argparse
import dataclasses
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np

from common import default_json_path, machine_info, percentiles_ms, pin_to_one_core, print_table, write_json
from gmmgrasp.collision import CollisionChecker, Scene
from gmmgrasp.grasps import PAPER_CAN, template_tsr_set
from gmmgrasp.kinematics import kinematics_for
from gmmgrasp.planning.pipeline import PlanOptions, PlanResult, plan_grasp, target_from_template
from gmmgrasp.planning.smoothing import smooth_path
from gmmgrasp.planning.trajectory import JointTrajectory, ShortcutOptions, TimingOptions, time_parameterize
from gmmgrasp.planning.validation import validate_plan
from gmmgrasp.robots import Robot, load_robot
from gmmgrasp.tables import ReachabilityTable, load_table
from plan import SCENES, SETUPS, TABLES_DIR, build_scene, random_placement, scene_layout

METHODS = ("shipped", "rest", "toppra", "smooth")


def _is_limit_problem(p: str) -> bool:
    return "velocity" in p or "acceleration" in p


def random_start(robot: Robot, checker: CollisionChecker, rng: np.random.Generator) -> np.ndarray:
    """A collision-free configuration with the TCP above the table (coal, the planner's padding)."""
    while True:
        q = robot.random_configurations(1, rng)[0]
        if not checker.in_collision(q):
            return q


def time_four_ways(
    robot: Robot, scene: Scene, T_obj: np.ndarray, start: np.ndarray, res: PlanResult, opts: PlanOptions
) -> dict[str, Any]:
    """The four timings of one plan's waypoints, each re-validated; one record."""
    assert res.waypoints is not None and res.trajectory is not None and res.approach_index is not None
    target = target_from_template(PAPER_CAN, T_obj)
    coll = opts.collision.model_copy(update={"padding": res.statistics.padding})
    checker = CollisionChecker(robot, scene, target=target, options=coll)
    checker.set_hand_target_contact(False)

    def free(q: np.ndarray) -> bool:
        return not checker.in_collision(q)

    keep_from = res.approach_index if opts.pregrasp_offset > 0.0 else res.waypoints.shape[0] - 1
    trajectories: dict[str, JointTrajectory] = {"shipped": res.trajectory}
    trajectories["rest"] = time_parameterize(
        res.waypoints, robot.velocity_limits, robot.joint_names, acceleration_limits=robot.acceleration_limits
    )
    rec: dict[str, Any] = {
        "path_status": res.statistics.path_status,
        "waypoints": int(res.waypoints.shape[0]),
    }
    no_shortcut = TimingOptions(shortcut=ShortcutOptions(enabled=False))
    for name, timing in (("toppra", no_shortcut), ("smooth", TimingOptions())):
        t = time.perf_counter()
        out = smooth_path(
            res.waypoints, robot, free, timing, keep_from=keep_from, resolution=opts.rrt.resolution
        )
        rec[f"{name}_time_s"] = time.perf_counter() - t
        rec[f"{name}_fallback"] = out.report.fallback
        rec[f"{name}_rescales"] = out.report.rescales
        rec[f"{name}_refinements"] = out.report.refinements
        rec[f"{name}_shortcut_s"] = out.report.shortcut_time
        rec[f"{name}_toppra_s"] = out.report.toppra_time
        rec[f"{name}_check_s"] = out.report.check_time
        if name == "smooth":
            rec["transit_length_before"] = out.report.shortcut.length_before
            rec["transit_length_after"] = out.report.shortcut.length_after
            rec["shortcuts_accepted"] = out.report.shortcut.accepted
            rec["shortcut_used"] = out.report.shortcut_used
        trajectories[name] = out.trajectory
    tsr_set = template_tsr_set(PAPER_CAN, robot.spec.gripper)
    for name, traj in trajectories.items():
        check = validate_plan(
            robot, scene, start, T_obj, tsr_set, dataclasses.replace(res, trajectory=traj), target=target
        )
        rec[f"{name}_duration_s"] = traj.duration
        rec[f"{name}_points"] = len(traj)
        rec[f"{name}_valid"] = check.valid
        rec[f"{name}_limit_violations"] = sum(1 for p in check.problems if _is_limit_problem(p))
        rec[f"{name}_problems"] = list(check.problems)
    return rec


def summarise(records: list[dict[str, Any]]) -> dict[str, Any]:
    out: dict[str, Any] = {"plans": len(records)}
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
    for m in ("toppra", "smooth"):
        out[m].update(percentiles_ms([r[f"{m}_time_s"] for r in records], (50, 95)))
        fb: dict[str, int] = {}
        for r in records:
            fb[r[f"{m}_fallback"]] = fb.get(r[f"{m}_fallback"], 0) + 1
        out[m]["fallbacks"] = fb
    smooth = np.array([r["smooth_duration_s"] for r in records])
    for base in ("shipped", "rest", "toppra"):
        ratio = smooth / np.array([r[f"{base}_duration_s"] for r in records])
        out[f"smooth_vs_{base}_ratio_median"] = float(np.median(ratio))
        base_median = float(np.median([r[f"{base}_duration_s"] for r in records]))
        out[f"smooth_shorter_than_{base}_median_pct"] = 100.0 * (1.0 - float(np.median(smooth)) / base_median)
    before = np.array([r["transit_length_before"] for r in records])
    after = np.array([r["transit_length_after"] for r in records])
    out["transit_length_ratio_median"] = float(np.median(after / np.maximum(before, 1e-12)))
    out["plans_with_accepted_shortcuts"] = sum(1 for r in records if r["shortcuts_accepted"] > 0)
    out["plans_where_the_shortcut_path_was_faster"] = sum(1 for r in records if r["shortcut_used"])
    return out


def bench(
    robot: Robot, table: ReachabilityTable, n_place: int, seed: int
) -> tuple[dict[str, list[dict[str, Any]]], dict[str, int]]:
    setup = SETUPS[robot.name]
    opts = PlanOptions()
    kinematics_for(robot).warmup()
    groups: dict[str, list[dict[str, Any]]] = {}
    failures: dict[str, int] = {}
    for si, (scene_name, n_boxes) in enumerate(SCENES.items()):
        layout = scene_layout(n_boxes, seed=1000 + n_boxes)
        for start_kind in ("home", "random"):
            key = f"{scene_name}/{start_kind}"
            rng = np.random.default_rng([seed, si, start_kind == "random"])
            records: list[dict[str, Any]] = []
            drawn = 0
            while len(records) < n_place and drawn < 5 * n_place:
                drawn += 1
                xy, yaw = random_placement(setup, rng)
                scene, T_obj = build_scene(setup, layout, xy, yaw)
                start = robot.home
                if start_kind == "random":
                    target = target_from_template(PAPER_CAN, T_obj)
                    start = random_start(robot, CollisionChecker(robot, scene, target=target), rng)
                res = plan_grasp(robot, table, scene, start, T_obj, PAPER_CAN, PlanOptions(seed=seed + drawn))
                if not res.success:
                    failures[key] = failures.get(key, 0) + 1
                    continue
                rec = time_four_ways(robot, scene, T_obj, start, res, opts)
                rec.update(scene=scene_name, start=start_kind)
                records.append(rec)
            groups[key] = records
    return groups, failures


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=(__doc__ or "").splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="4 plans per scene and start (about a minute)")
    ap.add_argument("--placements", type=int, default=None, help="plans per scene and start (default 20)")
    ap.add_argument("--json", type=Path, default=default_json_path("trajectory"))
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args(argv)
    cpu = pin_to_one_core()
    n_place = args.placements or (4 if args.quick else 20)
    t0 = time.perf_counter()
    robot = load_robot("panda")
    table = load_table(TABLES_DIR / "panda.npz", robot)
    groups, failures = bench(robot, table, n_place, args.seed)
    every = [r for rs in groups.values() for r in rs]
    exact = [r for r in every if r["path_status"] != "direct"]
    summary = {
        "all": summarise(every),
        "rrt_paths": summarise(exact),
        "direct_paths": summarise([r for r in every if r["path_status"] == "direct"]),
        **{k: summarise(v) for k, v in groups.items()},
    }
    result: dict[str, Any] = {
        "benchmark": "trajectory",
        "machine": {**machine_info(), "pinned_cpu": cpu},
        "settings": {
            "robot": robot.name,
            "plans_per_scene_and_start": n_place,
            "seed": args.seed,
            "velocity_limits": robot.velocity_limits.tolist(),
            "acceleration_limits": robot.acceleration_limits.tolist(),
            "shipped_acceleration_limit": TimingOptions().acceleration_limit,
            "timing_options": TimingOptions().model_dump(mode="json"),
            "validation": "validate_plan: quintic through the points every 1 ms, limits +1 %, python-fcl "
            "unpadded on the interpolated motion at 0.005 rad",
        },
        "summary": summary,
        "plan_failures": failures,
        "records": every,
    }
    rows = []
    for name, s in summary.items():
        if s["plans"] == 0:
            continue
        rows.append(
            [
                name, s["plans"],
                s["shipped"]["duration_s_median"], s["rest"]["duration_s_median"],
                s["toppra"]["duration_s_median"], s["smooth"]["duration_s_median"],
                f"{s['smooth_shorter_than_shipped_median_pct']:.1f}",
                f"{s['smooth_shorter_than_rest_median_pct']:.1f}",
                s["smooth"]["p50_ms"], s["smooth"]["p95_ms"],
                sum(s[m]["limit_violations"] for m in METHODS),
                sum(s[m]["invalid"] for m in METHODS),
            ]
        )  # fmt: skip
    result["elapsed_s"] = time.perf_counter() - t0
    print_table(
        [
            "paths", "n", "shipped s", "rest s", "toppra s", "smooth s", "vs shipped %", "vs rest %",
            "smooth p50 ms", "p95 ms", "limit viol.", "invalid",
        ],
        rows,
        title="trajectory duration (median) on the same paths; smoothing time (shortcut + TOPP-RA + checks)",
    )  # fmt: skip
    a = summary["all"]
    if a["plans"]:
        print(
            f"\nshortcutting: median transit length ratio {a['transit_length_ratio_median']:.3f}, "
            f"{a['plans_with_accepted_shortcuts']} of {a['plans']} plans shortened, "
            f"{a['plans_where_the_shortcut_path_was_faster']} timed faster for it; "
            f"fallbacks {a['smooth']['fallbacks']}"
        )
    out = write_json(args.json, result)
    print(f"wrote {out} in {result['elapsed_s']:.1f} s (load {result['machine']['loadavg_1_5_15']})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
