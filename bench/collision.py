"""Per-check cost of ``CollisionChecker.in_collision`` with and without the sphere pre-filter.

On a MotionBenchMaker scene (default ``bookshelf_tall_panda/scene0001``, read with
``gmmgrasp.collision.read_planning_scene``) for the Panda, on two sets of states:

* ``random``: configurations uniform in the joint limits;
* ``rrt``: the states OMPL's RRT-Connect asks about while planning MBM problems of the same scenario
  (``sceneNNNN`` with its ``requestNNNN``, start to goal; the object nearest the goal's TCP is the
  target, which the hand may touch, as at a grasp), replayed on the first problem's checkers.

For each set: the cost per check in [us] with coal alone and with the pre-filter (best of a few
repeats of the whole set, one call per state, as OMPL's callback makes them), the fraction of checks
the spheres answer alone, and that the verdicts agree. Then RRT-Connect plan times with each, the
sphere fitting time and the kernel's first-call time (cold: compiled into an empty numba cache, in
a subprocess; warm: loaded from the cache).

    python bench/collision.py [--quick] [--scene DIR/sceneNNNN.yaml] [--no-compile] [--json PATH]

Problems: extract ``../shared/benchmarks/mbm-panda/problems-dev.tar.bz2`` into ``/tmp/mbm`` first
(``mkdir -p /tmp/mbm && tar xjf ... -C /tmp/mbm``).
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from common import default_json_path, machine_info, pin_to_one_core, print_table, write_json
from gmmgrasp.collision import CollisionChecker, CollisionOptions, Obstacle, Scene, read_planning_scene
from gmmgrasp.kinematics import kinematics_for
from gmmgrasp.planning.rrt import plan_rrt_connect
from gmmgrasp.robots import Robot, load_robot

DEFAULT_SCENE = Path("/tmp/mbm/problems/bookshelf_tall_panda/scene0001.yaml")

_FIRST_CALL = """
import time, numpy as np
t0 = time.perf_counter()
from gmmgrasp.collision import CollisionChecker
from gmmgrasp.robots import load_robot
robot = load_robot("panda")
c = CollisionChecker(robot)  # fits the spheres
t1 = time.perf_counter()
c.in_collision(robot.home)
c.in_collision_batch(robot.home[None])
t2 = time.perf_counter()
print(t1 - t0, t2 - t1)
"""


def read_request(path: Path) -> tuple[np.ndarray, np.ndarray]:
    """Start and goal arm joints [rad] of an MBM ``requestNNNN.yaml``."""
    req = yaml.safe_load(path.read_text())
    start = np.asarray(req["start_state"]["joint_state"]["position"][:7], dtype=np.float64)
    joints = {c["joint_name"]: c["position"] for c in req["goal_constraints"][0]["joint_constraints"]}
    goal = np.array([joints[f"panda_joint{i}"] for i in range(1, 8)], dtype=np.float64)
    return start, goal


def split_target(robot: Robot, obstacles: list[Obstacle], goal: np.ndarray) -> tuple[Scene, Obstacle]:
    """The scene without the object nearest the goal's TCP, and that object (the target)."""
    p_tcp = kinematics_for(robot).fk(goal)[:3, 3]
    k = int(np.argmin([np.linalg.norm(ob.T_base_obj[:3, 3] - p_tcp) for ob in obstacles]))
    return Scene(tuple(ob for i, ob in enumerate(obstacles) if i != k)), obstacles[k]


def checkers(robot: Robot, scene: Scene, target: Obstacle | None) -> dict[str, CollisionChecker]:
    """The planner's two checkers (coal alone, and with the pre-filter), hand-target contact allowed."""
    out = {}
    for name, prefilter in (("coal", False), ("spheres", True)):
        opts = CollisionOptions(padding=0.0, sphere_prefilter=prefilter)
        out[name] = CollisionChecker(
            robot, scene, target=target, allow_hand_target_contact=target is not None, options=opts
        )
    return out


def time_checks(checker: CollisionChecker, Q: np.ndarray, repeats: int) -> tuple[float, np.ndarray, float]:
    """Best per-check time [us] over ``repeats`` passes over ``Q``, the verdicts, the coal fraction."""
    rows = list(Q)
    best = np.inf
    verdicts = np.zeros(len(rows), dtype=bool)
    for _ in range(repeats):
        checker.n_checks = checker.n_coal_checks = 0
        t0 = time.perf_counter()
        verdicts = np.fromiter((checker.in_collision(q) for q in rows), dtype=bool, count=len(rows))
        best = min(best, time.perf_counter() - t0)
    return best / len(rows) * 1e6, verdicts, checker.n_coal_checks / max(checker.n_checks, 1)


def measure(name: str, cs: dict[str, CollisionChecker], Q: np.ndarray, repeats: int) -> dict[str, Any]:
    t_coal, v_coal, _ = time_checks(cs["coal"], Q, repeats)
    t_sph, v_sph, coal_fraction = time_checks(cs["spheres"], Q, repeats)
    spheres = cs["spheres"]._spheres
    assert spheres is not None
    kernel_only = min(
        _timed(lambda: [spheres.certainly_free(q, True) for q in Q]) for _ in range(repeats)
    ) / len(Q) * 1e6  # fmt: skip
    return {
        "states": name,
        "n": int(Q.shape[0]),
        "in_collision_fraction": float(v_coal.mean()),
        "us_per_check_coal": t_coal,
        "us_per_check_prefilter": t_sph,
        "us_per_sphere_test": kernel_only,
        "speedup": t_coal / t_sph,
        "answered_by_spheres": 1.0 - coal_fraction,
        "free_answered_by_spheres": (1.0 - coal_fraction) / max(1.0 - float(v_coal.mean()), 1e-12),
        "verdicts_differ": int(np.count_nonzero(v_coal != v_sph)),
    }


def _timed(fn: Any) -> float:
    t0 = time.perf_counter()
    fn()
    return time.perf_counter() - t0


def rrt_runs(
    robot: Robot, problems: list[tuple[Path, Path]], time_limit: float
) -> tuple[list[dict[str, Any]], np.ndarray]:
    """Plan every (scene, request) with each checker; per-plan rows and the coal runs' checked states."""
    rows: list[dict[str, Any]] = []
    states: list[np.ndarray] = []
    for scene_path, req in problems:
        obstacles = read_planning_scene(scene_path)
        start, goal = read_request(req)
        scene, target = split_target(robot, obstacles, goal)
        for name, checker in checkers(robot, scene, target).items():
            seen: list[np.ndarray] = []

            def is_free(q: np.ndarray, c: CollisionChecker = checker, log: list[np.ndarray] = seen) -> bool:
                log.append(q)
                return not c.in_collision(q)

            t0 = time.perf_counter()
            path = plan_rrt_connect(robot.lower, robot.upper, is_free, start, goal, time_limit)
            elapsed = time.perf_counter() - t0
            if name == "coal":
                states.extend(seen)
            rows.append({
                "problem": req.name, "checker": name, "status": path.status, "plan_ms": elapsed * 1e3,
                "checks": path.validity_checks, "coal_checks": checker.n_coal_checks,
            })  # fmt: skip
    return rows, np.array(states) if states else np.empty((0, robot.dof))


def first_call_times() -> dict[str, float]:
    """Sphere fit + kernel first call [s] in fresh interpreters: cold numba cache, then warm."""
    out: dict[str, float] = {}
    with tempfile.TemporaryDirectory() as cache:
        for label, env in (("cold", {"NUMBA_CACHE_DIR": cache}), ("warm", {"NUMBA_CACHE_DIR": cache})):
            res = subprocess.run(
                [sys.executable, "-c", _FIRST_CALL], env={**os.environ, **env},
                capture_output=True, text=True, check=True,
            )  # fmt: skip
            build, first = (float(x) for x in res.stdout.split())
            out[f"{label}_first_call_s"] = first
            out[f"{label}_load_robot_and_fit_spheres_s"] = build
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--scene", type=Path, default=DEFAULT_SCENE)
    ap.add_argument("--quick", action="store_true", help="fewer states, requests and repeats")
    ap.add_argument("--no-compile", action="store_true", help="skip the cold-compile measurement")
    ap.add_argument("--json", type=Path, default=default_json_path("collision"))
    args = ap.parse_args()
    if not args.scene.exists():
        sys.exit(f"{args.scene} not found: extract problems-dev.tar.bz2 into /tmp/mbm (see --help)")
    cpu = pin_to_one_core()
    n, repeats, n_requests = (1000, 2, 3) if args.quick else (4000, 3, 8)
    robot = load_robot("panda")
    obstacles = read_planning_scene(args.scene)
    t0 = time.perf_counter()
    cs = checkers(robot, Scene(tuple(obstacles)), None)  # the first builds the spheres (cached after)
    fit_s = time.perf_counter() - t0
    for c in cs.values():
        c.in_collision(robot.home)  # compile or load the kernel
    rows = [measure("random", cs, robot.random_configurations(n, np.random.default_rng(0)), repeats)]

    others = sorted(p for p in args.scene.parent.glob("scene*.yaml") if p != args.scene)
    problems = [
        (p, p.with_name(p.name.replace("scene", "request"))) for p in [args.scene, *others][:n_requests]
    ]
    plans, states = rrt_runs(robot, problems, 1.0)
    if states.shape[0]:
        _, goal = read_request(problems[0][1])
        scene, target = split_target(robot, obstacles, goal)
        rows.append(measure("rrt", checkers(robot, scene, target), states[:n], repeats))

    print_table(
        ["states", "n", "colliding", "coal us", "prefilter us", "sphere test us", "speedup", "by spheres",
         "free by spheres", "verdicts differ"],
        [[r["states"], r["n"], r["in_collision_fraction"], r["us_per_check_coal"],
          r["us_per_check_prefilter"], r["us_per_sphere_test"], r["speedup"], r["answered_by_spheres"],
          r["free_answered_by_spheres"], r["verdicts_differ"]] for r in rows],
        title=f"in_collision per check, {args.scene.parent.name}/{args.scene.name} (Panda, padding 0)",
    )  # fmt: skip
    summary = []
    for name in ("coal", "spheres"):
        mine = [p for p in plans if p["checker"] == name]
        ok = [p for p in mine if p["status"] in ("direct", "exact")]
        summary.append({
            "checker": name, "plans": len(mine), "solved": len(ok),
            "plan_ms_median": float(np.median([p["plan_ms"] for p in ok])) if ok else float("nan"),
            "checks_median": float(np.median([p["checks"] for p in ok])) if ok else float("nan"),
        })  # fmt: skip
    print_table(
        ["checker", "plans", "solved", "plan ms (median)", "checks (median)"],
        [[s["checker"], s["plans"], s["solved"], s["plan_ms_median"], s["checks_median"]] for s in summary],
        title=f"RRT-Connect on {len(problems)} MBM problems of this scenario (1 s limit)",
    )
    compile_times = {} if args.no_compile else first_call_times()
    if compile_times:
        print_table(["measure", "s"], [[k, v] for k, v in compile_times.items()], title="first call")
    spheres = cs["spheres"]._spheres
    write_json(
        args.json,
        {
            "benchmark": "collision",
            "scene": str(args.scene),
            "machine": machine_info(),
            "pinned_cpu": cpu,
            "n_spheres": spheres.spheres.n if spheres else 0,
            "sphere_fit_and_checker_build_s": fit_s,
            "checks": rows,
            "rrt_plans": plans,
            "rrt_summary": summary,
            "first_call": compile_times,
        },
    )
    print(f"\nwrote {args.json}")


if __name__ == "__main__":
    main()
