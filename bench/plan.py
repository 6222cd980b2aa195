"""Grasp-planning benchmark: plan_grasp success and latency per robot and scene, gmm vs uniform.

Per robot with a shipped table (``tables/<robot>.npz``) and per scene (a table plus 0, 3 or 8 boxes
around the paper's can), ``--placements`` random **feasible** object placements. A placement is the
can upright on the table at a random position in the robot's bench region with a random yaw; the
scene's boxes are fixed relative to the can (one layout per scene, drawn once from the scene's seed)
and move and turn with it. **Feasible** means a thorough run of the same pipeline finds a plan:
uniform sampler, 200 grasps, IK with 20 restarts, 2 s per RRT goal, 20 s budget, a seed of its own
(an infeasible start, e.g. a box on the robot at home, makes the placement infeasible). The bench
draws placements until it has enough feasible ones (or gives up after ``10 x`` as many).

Each feasible placement is then planned with the default options (``gmm``) and again with the
``uniform`` sampler (same everything else, same seed), timed end to end (wall clock, one core, after
warm-up plans). The start is always the robot's home configuration. Every returned
trajectory is re-validated independently (``planning.validation``: joint limits, first point ==
start, python-fcl collision check at 4x the planner's resolution without padding, final TCP inside
the TSR within 2 mm / 0.02 rad by pinocchio FK); an invalid trajectory counts as a failure.

Also measured: collision state checks per second (coal broad phase vs python-fcl managers, URDF
meshes vs fitted capsules) on random configurations in the densest scene.

    python bench/plan.py [--quick] [--json PATH] [--robots panda baxter_left] [--placements 50]
"""

from __future__ import annotations

import argparse
import sys
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from common import default_json_path, machine_info, percentiles_ms, pin_to_one_core, print_table, write_json
from gmmgrasp.collision import Box, CollisionChecker, CollisionOptions, Scene
from gmmgrasp.collision.fcl_checker import FclCollisionChecker
from gmmgrasp.collision.scene import pose_matrix
from gmmgrasp.errors import GmmGraspError
from gmmgrasp.grasps import PAPER_CAN, template_tsr_set
from gmmgrasp.kinematics import IKOptions, kinematics_for
from gmmgrasp.planning.pipeline import PlanOptions, PlanResult, plan_grasp, target_from_template
from gmmgrasp.planning.validation import validate_plan
from gmmgrasp.robots import Robot, load_robot
from gmmgrasp.tables import ReachabilityTable, load_table

TABLES_DIR = Path(__file__).resolve().parent.parent / "tables"
SCENES = {"table": 0, "table+3": 3, "table+8": 8}


@dataclass(frozen=True)
class BenchSetup:
    """Where a robot's table stands and where the can may be placed on it (base frame, [m], [rad])."""

    table_top_z: float  # height of the table top
    table_center: tuple[float, float]
    table_size: tuple[float, float]
    region_center: tuple[float, float]  # placements: an annular sector around this point
    radius: tuple[float, float]
    angle: tuple[float, float]


SETUPS = {
    # The Panda stands on the table (its base plane is the table top); placements in front of it.
    "panda": BenchSetup(0.0, (0.35, 0.0), (1.4, 1.9), (0.0, 0.0), (0.3, 0.8), (-1.75, 1.75)),
    # Baxter's torso frame is at its waist; the table top 20 cm below, in front and to the left.
    "baxter_left": BenchSetup(-0.2, (0.75, 0.3), (1.0, 1.6), (0.064, 0.259), (0.45, 0.95), (-0.7, 1.4)),
}


def scene_layout(n_boxes: int, seed: int) -> list[tuple[np.ndarray, float, float, float]]:
    """Boxes around the can, in the can's frame: (size (3,), distance, angle, yaw) per box."""
    rng = np.random.default_rng(seed)
    out = []
    for i in range(n_boxes):
        size = np.array([rng.uniform(0.04, 0.06), rng.uniform(0.04, 0.06), rng.uniform(0.06, 0.16)])
        angle = 2.0 * np.pi * i / n_boxes + rng.uniform(-0.25, 0.25)
        out.append((size, float(rng.uniform(0.13, 0.2)), float(angle), float(rng.uniform(0, np.pi))))
    return out


def yaw_matrix(a: float) -> np.ndarray:
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def build_scene(setup: BenchSetup, layout: list[Any], xy: np.ndarray, yaw: float) -> tuple[Scene, np.ndarray]:
    """The scene (table + boxes) and the can pose ``T_base_object`` for one placement."""
    z = setup.table_top_z
    table = Box(
        [*setup.table_size, 0.05], pose_matrix([*setup.table_center, z - 0.001 - 0.025]), name="table"
    )
    T_obj = pose_matrix([xy[0], xy[1], z + PAPER_CAN.height / 2], yaw_matrix(yaw))
    boxes = []
    for size, dist, angle, box_yaw in layout:
        a = yaw + angle
        p = [xy[0] + dist * np.cos(a), xy[1] + dist * np.sin(a), z + size[2] / 2]
        boxes.append(Box(size, pose_matrix(p, yaw_matrix(yaw + box_yaw))))
    return Scene((table, *boxes)), T_obj


def random_placement(setup: BenchSetup, rng: np.random.Generator) -> tuple[np.ndarray, float]:
    r = np.sqrt(rng.uniform(setup.radius[0] ** 2, setup.radius[1] ** 2))
    a = rng.uniform(*setup.angle)
    xy = np.array(setup.region_center) + r * np.array([np.cos(a), np.sin(a)])
    return xy, float(rng.uniform(-np.pi, np.pi))


def thorough_options(seed: int) -> PlanOptions:
    return PlanOptions(
        sampler="uniform",
        n_grasps=200,
        seed=seed,
        ik=IKOptions.planning(max_restarts=20, max_total_iterations=1500),
        planning_time_per_goal=2.0,
        time_budget=20.0,
    )


def run_one(
    robot: Robot, table: ReachabilityTable, scene: Scene, T_obj: np.ndarray, options: PlanOptions
) -> dict[str, Any]:
    """Plan, time, re-validate; one record."""
    t = time.perf_counter()
    res: PlanResult = plan_grasp(robot, table, scene, robot.home, T_obj, PAPER_CAN, options)
    wall = time.perf_counter() - t
    rec: dict[str, Any] = {
        "success": res.success,
        "reason": res.reason,
        "wall_s": wall,
        "first_ik_s": res.statistics.time_to_first_ik,
        "candidates_tried": res.statistics.candidates_tried,
        "ik_calls": res.statistics.ik_calls,
        "planning_s": res.statistics.planning_time,
        "path_status": res.statistics.path_status,
        "collision_checks": res.statistics.collision_checks,
        "valid": None,
    }
    if res.success:
        tsr_set = template_tsr_set(PAPER_CAN, robot.spec.gripper)
        report = validate_plan(
            robot, scene, robot.home, T_obj, tsr_set, res, target=target_from_template(PAPER_CAN, T_obj)
        )
        rec["valid"] = report.valid
        rec["problems"] = list(report.problems)
        rec["duration_s"] = res.trajectory.duration if res.trajectory is not None else None
    return rec


def summarise(records: list[dict[str, Any]]) -> dict[str, Any]:
    n = len(records)
    ok = [r for r in records if r["success"] and r["valid"]]
    invalid = sum(1 for r in records if r["success"] and not r["valid"])
    times = [r["wall_s"] for r in records]
    first = [r["first_ik_s"] for r in records if r["first_ik_s"] is not None]
    reasons: dict[str, int] = {}
    for r in records:
        if not (r["success"] and r["valid"]):
            key = r["reason"] or "invalid_trajectory"
            reasons[key] = reasons.get(key, 0) + 1
    pt = percentiles_ms(times, (50, 95))
    pf = percentiles_ms(first, (50, 95))
    return {
        "placements": n,
        "success_rate": len(ok) / n if n else float("nan"),
        "plan_ms_p50": pt["p50_ms"],
        "plan_ms_p95": pt["p95_ms"],
        "first_ik_ms_p50": pf["p50_ms"],
        "first_ik_ms_p95": pf["p95_ms"],
        "invalid_trajectories": invalid,
        "candidates_tried_mean": float(np.mean([r["candidates_tried"] for r in records])) if n else 0.0,
        "ik_calls_mean": float(np.mean([r["ik_calls"] for r in records])) if n else 0.0,
        "direct_paths": sum(1 for r in records if r["path_status"] == "direct"),
        "failures": reasons,
    }


def collision_rates(robot: Robot, scene: Scene, n: int, seed: int) -> dict[str, Any]:
    """State checks per second on random configurations; agreement of the two implementations."""
    Q = robot.random_configurations(n, np.random.default_rng(seed))
    out: dict[str, Any] = {"states": n}
    results = {}
    for name, make in (
        ("coal_mesh", lambda: CollisionChecker(robot, scene)),
        (
            "coal_capsules",
            lambda: CollisionChecker(robot, scene, options=CollisionOptions(robot_geometry="capsules")),
        ),
        ("fcl_mesh", lambda: FclCollisionChecker(robot, scene)),
        (
            "fcl_capsules",
            lambda: FclCollisionChecker(robot, scene, options=CollisionOptions(robot_geometry="capsules")),
        ),
    ):
        t = time.perf_counter()
        checker = make()
        build = time.perf_counter() - t
        checker.in_collision_batch(Q[:50])  # warm
        t = time.perf_counter()
        hit = checker.in_collision_batch(Q)
        dt = time.perf_counter() - t
        results[name] = hit
        out[name] = {
            "us_per_check": dt / n * 1e6,
            "checks_per_s": n / dt,
            "build_ms": build * 1e3,
            "colliding_fraction": float(hit.mean()),
        }
    out["coal_fcl_mesh_agreement"] = float(np.mean(results["coal_mesh"] == results["fcl_mesh"]))
    out["capsules_conservative"] = bool(np.all(results["coal_capsules"][results["coal_mesh"]]))
    return out


def bench_robot(
    robot: Robot, table: ReachabilityTable, setup: BenchSetup, n_place: int, seed: int
) -> dict[str, Any]:
    out: dict[str, Any] = {}
    kinematics_for(robot).warmup()
    for si, (scene_name, n_boxes) in enumerate(SCENES.items()):
        layout = scene_layout(n_boxes, seed=1000 + n_boxes)
        rng = np.random.default_rng([seed, si])
        # warm-up (numba caches, OMPL, coal): a few plans not counted
        for _ in range(2):
            xy, yaw = random_placement(setup, rng)
            scene, T_obj = build_scene(setup, layout, xy, yaw)
            plan_grasp(robot, table, scene, robot.home, T_obj, PAPER_CAN)
        gmm, uni = [], []
        drawn = 0
        feasible_time = 0.0
        while len(gmm) < n_place and drawn < 10 * n_place:
            drawn += 1
            xy, yaw = random_placement(setup, rng)
            scene, T_obj = build_scene(setup, layout, xy, yaw)
            t = time.perf_counter()
            feas = plan_grasp(
                robot, table, scene, robot.home, T_obj, PAPER_CAN, thorough_options(seed + drawn)
            )
            feasible_time += time.perf_counter() - t
            if not feas.success:
                continue
            gmm.append(run_one(robot, table, scene, T_obj, PlanOptions(seed=seed + drawn)))
            uni.append(run_one(robot, table, scene, T_obj, PlanOptions(sampler="uniform", seed=seed + drawn)))
        s_gmm, s_uni = summarise(gmm), summarise(uni)
        out[scene_name] = {
            **s_gmm,
            "placements_drawn": drawn,
            "feasible_fraction": len(gmm) / drawn if drawn else float("nan"),
            "feasibility_search_s": feasible_time,
            "uniform": s_uni,
        }
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=(__doc__ or "").splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="a few placements, panda only (< 60 s)")
    ap.add_argument("--json", type=Path, default=default_json_path("plan"))
    ap.add_argument("--robots", nargs="+", default=None, help="robots to run (default: those with a table)")
    ap.add_argument("--placements", type=int, default=None, help="feasible placements per scene (default 50)")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--tables-dir", type=Path, default=TABLES_DIR, help="folder of <robot>.npz (tables/)")
    args = ap.parse_args(argv)
    cpu = pin_to_one_core()
    n_place = args.placements or (6 if args.quick else 50)
    names = args.robots or (["panda"] if args.quick else list(SETUPS))
    t_start = time.perf_counter()
    result: dict[str, Any] = {
        "benchmark": "plan",
        "machine": {**machine_info(), "pinned_cpu": cpu},
        "settings": {
            "placements_per_scene": n_place,
            "seed": args.seed,
            "tables_dir": str(args.tables_dir),
            "plan_options": PlanOptions().model_dump(mode="json"),
            "feasibility": "thorough uniform run: 200 grasps, IK 20 restarts, 2 s per RRT goal, 20 s",
            "revalidation": "python-fcl, 0.005 rad (4x finer), no padding; TSR tolerance 2 mm / 0.02 rad",
        },
        "robots": {},
        "collision": {},
        "skipped": {},
    }
    rows = []
    for name in names:
        path = args.tables_dir / f"{name}.npz"
        if name not in SETUPS or not path.is_file():
            result["skipped"][name] = "no bench setup" if name not in SETUPS else f"no table at {path}"
            continue
        robot = load_robot(name)
        try:
            table = load_table(path, robot)
        except GmmGraspError as exc:  # e.g. a table built for another model hash
            result["skipped"][name] = str(exc)
            continue
        setup = SETUPS[name]
        res = bench_robot(robot, table, setup, n_place, args.seed)
        result["robots"][name] = res
        dense_scene, _ = build_scene(
            setup, scene_layout(8, 1008), *random_placement(setup, np.random.default_rng(9))
        )
        result["collision"][name] = collision_rates(
            robot, dense_scene, 500 if args.quick else 3000, args.seed
        )
        for scene_name, s in res.items():
            u = s["uniform"]
            rows.append(
                [
                    name, scene_name, s["placements"], f"{s['feasible_fraction']:.2f}",
                    f"{s['success_rate']:.3f}", f"{u['success_rate']:.3f}",
                    s["plan_ms_p50"], u["plan_ms_p50"], s["plan_ms_p95"], u["plan_ms_p95"],
                    s["first_ik_ms_p50"], u["first_ik_ms_p50"],
                    s["invalid_trajectories"] + u["invalid_trajectories"],
                ]
            )  # fmt: skip
    result["elapsed_s"] = time.perf_counter() - t_start
    print_table(
        [
            "robot", "scene", "n", "feasible", "ok gmm", "ok uni", "p50 gmm", "p50 uni", "p95 gmm",
            "p95 uni", "1st IK gmm", "1st IK uni", "invalid",
        ],
        rows,
        title="plan_grasp: success rate and total plan time [ms] (gmm vs uniform), same placements",
    )  # fmt: skip
    crow = []
    for name, c in result["collision"].items():
        for k in ("coal_mesh", "coal_capsules", "fcl_mesh", "fcl_capsules"):
            crow.append([name, k, c[k]["us_per_check"], c[k]["checks_per_s"], c[k]["colliding_fraction"]])
    print_table(
        ["robot", "checker", "us/check", "checks/s", "colliding"], crow, title="collision state checks"
    )
    for name in result["skipped"]:
        print(f"skipped {name}: {result['skipped'][name]}")
    out = write_json(args.json, result)
    print(f"\nwrote {out} in {result['elapsed_s']:.1f} s (load {result['machine']['loadavg_1_5_15']})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
