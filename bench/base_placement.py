"""Base placement benchmark: the service's ranked answer against brute force on the same problems.

Problems (seeded): a table of random size (0.5-1.0 x 0.6-1.2 m), height and yaw in the middle of a
free 3 x 3 m floor region, a can (the paper's, r 0.033 m, h 0.115 m) at a random spot on the top
near an edge. The table is a floor obstacle (it blocks the base's footprint and the arm).

* **service**: ``placement.place_base`` with its defaults (coarse-to-fine table scoring, then IK and
  collision checks of the best bases), timed server-side (the call itself, no HTTP).
* **brute force**: every base of a fine grid (``--grid`` m x ``--yaws`` yaws) whose footprint is clear
  and whose arm base lies within the arm's reach (plus the can's size) of the can: ``--brute-grasps``
  uniform grasps of the can go through the same IK + goal collision + approach checks
  (``planning.pipeline.reach_grasp``, no table anywhere), first feasible grasp per base. A problem is
  feasible when any base is.

Reported per robot: brute force's feasible problems (the reference); among them the share where the
service's top-1 is feasible (its verification, re-checked on python-fcl) and where one of its top-5
is (the others checked like brute force's bases); p50/p95 of the service call; brute force time;
the speed-up; and the scoring alone on 10,000 bases x 64 grasps: the fast scoring (the table's
orientation lookup, built before the problems), the exact re-scoring of the ``RESCORE_BASES`` best, the
exact query of all pairs for reference, and the lookup's error against it.

    python bench/base_placement.py [--quick] [--robots panda baxter_left] [--problems 12] [--merge]
"""

from __future__ import annotations

import argparse
import json
import math
import time
from pathlib import Path
from typing import Any

import numpy as np

from common import default_json_path, machine_info, percentiles_ms, print_table, write_json
from gmmgrasp import grasps, placement
from gmmgrasp.collision import Box, CollisionChecker, Scene
from gmmgrasp.collision.fcl_checker import FclCollisionChecker
from gmmgrasp.collision.gripper import GripperChecker
from gmmgrasp.collision.scene import pose_matrix
from gmmgrasp.kinematics import kinematics_for
from gmmgrasp.placement.floor import box_bottom, box_outline, footprint_collides
from gmmgrasp.planning.clock import CallClock
from gmmgrasp.planning.pipeline import PlanOptions, reach_grasp, target_from_template
from gmmgrasp.robots import Robot, load_robot
from gmmgrasp.settings import DEFAULT_TABLES_DIR
from gmmgrasp.tables import ReachabilityTable, load_table

CAN = grasps.Cylinder(radius=0.033, height=0.115)
REGION = np.array([[-1.5, -1.5], [1.5, -1.5], [1.5, 1.5], [-1.5, 1.5]])
#: Table heights per robot, [m]: around each arm's mount (panda 0.45 m, baxter's torso 0.93 m).
HEIGHTS = {"panda": (0.4, 0.9), "baxter_left": (0.6, 1.0)}


def make_problem(robot: Robot, rng: np.random.Generator) -> dict[str, Any]:
    """A table (a floor box) in the middle of the region and a can on its top near an edge."""
    lo, hi = HEIGHTS.get(robot.name, (0.5, 0.9))
    h = float(rng.uniform(lo, hi))
    sx, sy = float(rng.uniform(0.5, 1.0)), float(rng.uniform(0.6, 1.2))
    yaw = float(rng.uniform(-math.pi, math.pi))
    c, s = math.cos(yaw), math.sin(yaw)
    R = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    table = Box(np.array([sx, sy, h]), pose_matrix([0.0, 0.0, h / 2], R), name="table")
    # near one edge: within 0.15 m of it, at least 0.05 m in
    u = rng.uniform(-0.5, 0.5, 2) * np.array([sx - 0.1, sy - 0.1])
    edge = int(rng.integers(4))
    axis, sign = edge % 2, 1.0 if edge < 2 else -1.0
    half = (sx, sy)[axis] / 2
    u[axis] = sign * (half - float(rng.uniform(0.05, 0.15)))
    p = R[:2, :2] @ u
    T_obj = pose_matrix([p[0], p[1], h + CAN.height / 2 + 0.001])
    return {"table": table, "T_obj": T_obj, "height": h, "size": (sx, sy), "yaw": yaw}


def run_service(robot: Robot, table: ReachabilityTable, prob: dict[str, Any]) -> placement.PlacementResult:
    tsrs = grasps.template_tsr_set(CAN, robot.spec.gripper)
    return placement.place_base(
        robot, table, prob["T_obj"], tsrs, REGION,
        floor_obstacles=(prob["table"],), target=target_from_template(CAN, prob["T_obj"]),
    )  # fmt: skip


def base_feasible(
    robot: Robot, prob: dict[str, Any], T_map_mobile: np.ndarray, T_map_tcp: np.ndarray
) -> tuple[bool, int]:
    """IK + goal collision + approach for grasps ``T_map_tcp`` from one base, no table: (ok, IK calls)."""
    base = robot.spec.mobile_base
    assert base is not None
    T_map_base = T_map_mobile @ placement.mount_transform(base, base.mount_height)
    scene = placement.verification_scene(base, T_map_mobile, T_map_base, base.mount_height, (prob["table"],))
    T_base_map = np.linalg.inv(T_map_base)
    target = target_from_template(CAN, T_base_map @ prob["T_obj"])
    reached, st = reach_grasp(
        robot, scene, T_base_map[None] @ T_map_tcp, robot.home, PlanOptions(), target=target,
        clock=CallClock(60.0),
    )  # fmt: skip
    return reached is not None, st.ik_calls


def brute_force(robot: Robot, prob: dict[str, Any], args: argparse.Namespace, seed: int) -> dict[str, Any]:
    base = robot.spec.mobile_base
    assert base is not None
    t0 = time.perf_counter()
    xs = np.arange(-1.5 + args.grid / 2, 1.5, args.grid)
    gx, gy = np.meshgrid(xs, xs)
    yaws = np.arange(args.yaws) * 2 * math.pi / args.yaws
    xy = np.repeat(np.stack([gx.ravel(), gy.ravel()], axis=1), yaws.size, axis=0)
    yaw = np.tile(yaws, gx.size)
    table = prob["table"]
    free = np.ones(xy.shape[0], dtype=bool)
    if box_bottom(table) < base.mount_height:
        free = ~footprint_collides(base.footprint, xy, yaw, box_outline(table), 0.05)
    T_map_mobile = placement.mobile_poses(xy, yaw)
    T_map_base = T_map_mobile @ placement.mount_transform(base, base.mount_height)
    # a necessary condition that needs no table: the can within the arm's reach of the arm's base
    near = np.linalg.norm(T_map_base[:, :3, 3] - prob["T_obj"][:3, 3], axis=1) < robot.reach_radius() + 0.1
    todo = np.flatnonzero(free & near)
    tsrs = grasps.template_tsr_set(CAN, robot.spec.gripper)
    rng = np.random.default_rng(seed)
    idx, d = tsrs.sample_displacements(args.brute_grasps, rng)
    T_map_tcp = tsrs.displacements_to_transforms(idx, d, prob["T_obj"])
    feasible = np.zeros(xy.shape[0], dtype=bool)
    ik_calls = 0
    for i in todo.tolist():
        ok, n = base_feasible(robot, prob, T_map_mobile[i], T_map_tcp)
        feasible[i] = ok
        ik_calls += n
    return {
        "bases": int(xy.shape[0]),
        "checked": int(todo.size),
        "feasible_bases": int(feasible.sum()),
        "feasible": bool(feasible.any()),
        "ik_calls": ik_calls,
        "time_s": time.perf_counter() - t0,
    }


def recheck_top1(robot: Robot, prob: dict[str, Any], result: placement.PlacementResult) -> bool:
    """The top placement's verified goal and approach re-checked on python-fcl (an independent checker)."""
    if not result.placements or result.placements[0].verified is not True:
        return False
    best = result.placements[0]
    v = best.verification
    assert v is not None and robot.spec.mobile_base is not None
    base = robot.spec.mobile_base
    scene = placement.verification_scene(
        base, best.T_map_mobile, best.T_map_base, result.mount_height, (prob["table"],)
    )
    T_base_map = np.linalg.inv(best.T_map_base)
    reached = kinematics_for(robot).fk(v.q_goal)
    target_grasp = T_base_map @ result.grasps_in_map[v.grasp_index]
    if np.linalg.norm(reached[:3, 3] - target_grasp[:3, 3]) > 2e-3:
        return False
    fcl = FclCollisionChecker(robot, scene)
    states = [v.q_goal] if v.q_pregrasp is None else [v.q_pregrasp, v.q_goal]
    return not any(fcl.in_collision(q) for q in states)


def warm(robot: Robot, table: ReachabilityTable) -> None:
    kinematics_for(robot).warmup()
    placement.warm_up(table, build_lookup=False)
    table.orientation_lookup().build()  # what a served table has ~30-50 s after start-up
    CollisionChecker(robot, Scene((Box(np.ones(3), pose_matrix([3.0, 0.0, 0.0])),)))
    GripperChecker(robot, Scene())
    run_service(robot, table, make_problem(robot, np.random.default_rng(12345)))


def scoring_kernel(table: ReachabilityTable, robot: Robot, repeats: int = 5) -> dict[str, Any]:
    """10,000 base poses x 64 grasps, bases over a 2.5 m square: the fast scoring (the orientation
    lookup), the exact re-scoring of ``RESCORE_BASES`` of them, and the exact query of all (reference)."""
    prob = make_problem(robot, np.random.default_rng(7))
    tsrs = grasps.template_tsr_set(CAN, robot.spec.gripper)
    idx, d = tsrs.sample_displacements(64, np.random.default_rng(0))
    T_map_tcp = tsrs.displacements_to_transforms(idx, d, prob["T_obj"])
    xs = np.linspace(-1.25, 1.25, 100)
    gx, gy = np.meshgrid(xs, xs)
    yaw = np.random.default_rng(1).uniform(-math.pi, math.pi, gx.size)
    base = robot.spec.mobile_base
    assert base is not None
    T = placement.mobile_poses(np.stack([gx.ravel(), gy.ravel()], axis=1), yaw) @ placement.mount_transform(
        base, base.mount_height
    )
    lookup = table.orientation_lookup()

    def timed(fn: Any) -> tuple[list[float], Any]:
        times, out = [], None
        for _ in range(repeats):
            t = time.perf_counter()
            out = fn()
            times.append(time.perf_counter() - t)
        return times, out

    fast_t, (F, exact_pairs) = timed(lambda: lookup.query_from_frames(T, T_map_tcp))
    top = np.argsort(-F.max(axis=1), kind="stable")[: placement.RESCORE_BASES]
    rescore_t, _ = timed(lambda: table.query_from_frames(T[top], T_map_tcp))
    exact_t, P = timed(lambda: table.query_from_frames(T, T_map_tcp))
    err = np.abs(F - P)
    ms = lambda ts: {"min_ms": 1e3 * min(ts), "median_ms": 1e3 * float(np.median(ts))}  # noqa: E731  # a one-line helper inside the report printer
    return {
        "bases": 10_000,
        "grasps": 64,
        "fast": ms(fast_t),
        "rescore": {"bases": int(top.size), **ms(rescore_t)},
        "exact_all": ms(exact_t),
        "fast_plus_rescore_median_ms": 1e3 * float(np.median(fast_t) + np.median(rescore_t)),
        "lookup_exact_pairs": exact_pairs,
        "lookup_mb": lookup.nbytes / 1e6,
        "lookup_build_s": lookup.build_time,
        "pair_abs_error": {
            "mean": float(err.mean()),
            "p95": float(np.percentile(err, 95)),
            "p99": float(np.percentile(err, 99)),
        },
        "base_score_abs_error_mean": float(np.abs(F.max(axis=1) - P.max(axis=1)).mean()),
        "nonzero_share": float((P > 0).mean()),
    }


def run_robot(name: str, args: argparse.Namespace) -> dict[str, Any]:
    robot = load_robot(name)
    table = load_table(args.tables_dir / f"{name}.npz", robot)
    warm(robot, table)
    rng = np.random.default_rng(args.seed)
    records = []
    for k in range(args.problems):
        prob = make_problem(robot, rng)
        t = time.perf_counter()
        res = run_service(robot, table, prob)
        wall = time.perf_counter() - t
        top1 = recheck_top1(robot, prob, res)
        top5 = top1
        if not top5:
            for p in res.placements[1:5]:
                ok, _ = base_feasible(robot, prob, p.T_map_mobile, res.grasps_in_map[p.grasps[:16]])
                if ok:
                    top5 = True
                    break
        brute = brute_force(robot, prob, args, seed=args.seed + k)
        rec = {
            "problem": k,
            "table_height": prob["height"],
            "table_size": prob["size"],
            "service_success": res.success,
            "service_reason": res.reason,
            "service_time_s": res.statistics.total_time,
            "service_wall_s": wall,
            "scoring_time_s": res.statistics.scoring_time,
            "verification_time_s": res.statistics.verification_time,
            "pairs_scored": res.statistics.pairs_scored,
            "verified_bases": res.statistics.verified_bases,
            "top1_feasible": top1,
            "top5_feasible": top5,
            "brute": brute,
        }
        records.append(rec)
        if args.verbose:
            print(
                f"{name} #{k}: h={prob['height']:.2f} service {res.reason or 'ok'} {1e3 * wall:.0f} ms "
                f"top1={top1} top5={top5}; brute {brute['feasible_bases']}/{brute['checked']} feasible "
                f"{brute['time_s']:.1f} s",
                flush=True,
            )
    ref = [r for r in records if r["brute"]["feasible"]]
    service_times = [r["service_time_s"] for r in records]
    brute_times = [r["brute"]["time_s"] for r in records]
    return {
        "robot": name,
        "problems": len(records),
        "brute_feasible_problems": len(ref),
        "service_success_problems": sum(r["service_success"] for r in records),
        "top1_feasible_share": (sum(r["top1_feasible"] for r in ref) / len(ref)) if ref else None,
        "top5_feasible_share": (sum(r["top5_feasible"] for r in ref) / len(ref)) if ref else None,
        "service_ms": percentiles_ms(service_times, (50, 95)),
        "scoring_ms": percentiles_ms([r["scoring_time_s"] for r in records], (50, 95)),
        "brute_force_s_mean": float(np.mean(brute_times)),
        "speedup_mean_time": float(np.mean(brute_times) / np.mean(service_times)),
        "scoring_kernel_10k_x_64": scoring_kernel(table, robot),
        "records": records,
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--robots", nargs="+", default=["panda", "baxter_left"])
    ap.add_argument("--problems", type=int, default=12)
    ap.add_argument("--grid", type=float, default=0.15, help="brute force grid step, [m]")
    ap.add_argument("--yaws", type=int, default=8, help="brute force yaws over a turn")
    ap.add_argument("--brute-grasps", type=int, default=16, help="grasps brute force tries per base")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--tables-dir", type=Path, default=DEFAULT_TABLES_DIR, help="folder of <robot>.npz")
    ap.add_argument("--quick", action="store_true", help="3 problems, panda only, coarser brute force")
    ap.add_argument("--verbose", action="store_true")
    ap.add_argument("--json", type=str, default=None)
    ap.add_argument("--merge", action="store_true", help="keep the other robots' results in the JSON file")
    args = ap.parse_args()
    if args.quick:
        args.robots, args.problems, args.grid, args.yaws = ["panda"], 3, 0.2, 4
    out: dict[str, Any] = {
        "benchmark": "base_placement",
        "machine": machine_info(),
        "settings": {
            "problems": args.problems,
            "brute_grid_m": args.grid,
            "brute_yaws": args.yaws,
            "brute_grasps": args.brute_grasps,
            "service_options": placement.PlacementOptions().model_dump(exclude={"plan"}),
            "seed": args.seed,
        },
        "robots": [run_robot(name, args) for name in args.robots],
    }
    path = Path(args.json) if args.json else default_json_path("base_placement")
    if args.merge and path.exists():
        kept = [r for r in json.loads(path.read_text())["robots"] if r["robot"] not in args.robots]
        out["robots"] = kept + out["robots"]
    rows = []
    for r in out["robots"]:
        k = r["scoring_kernel_10k_x_64"]
        rows.append([
            r["robot"], r["problems"], r["brute_feasible_problems"],
            "-" if r["top1_feasible_share"] is None else f"{100 * r['top1_feasible_share']:.0f} %",
            "-" if r["top5_feasible_share"] is None else f"{100 * r['top5_feasible_share']:.0f} %",
            f"{r['service_ms']['p50_ms']:.0f}", f"{r['service_ms']['p95_ms']:.0f}",
            f"{r['brute_force_s_mean']:.1f}", f"{r['speedup_mean_time']:.0f}x",
            f"{k['fast']['median_ms']:.0f} + {k['rescore']['median_ms']:.0f}",
            f"{k['exact_all']['median_ms']:.0f}",
        ])  # fmt: skip
    print_table(
        ["robot", "problems", "brute feasible", "top-1 ok", "top-5 ok", "call p50 ms", "call p95 ms",
         "brute s", "speed-up", "10k x 64: fast + re-score ms", "exact ms"],
        rows,
        title="Base placement: service (table scoring + verification) vs brute force (IK + collision grid)",
    )  # fmt: skip
    print(f"\nwrote {write_json(path, out)}")


if __name__ == "__main__":
    main()
