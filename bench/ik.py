"""IK benchmark: gmmgrasp's numba LM solver vs a plain per-pose pinocchio CLIK loop, per robot.

Per robot: targets from FK of random configurations within limits (all reachable; the seeds never
include the generating configuration: home first, then random restarts) and random workspace poses
(positions uniform in a ball of ``robot.reach_radius()`` around the first joint, Haar-random
orientations; many unreachable). Reports success on reachable targets (verified by pinocchio FK and
joint limits), p50/p99 single-solve wall time, batch solves per second on one core, and the time
spent per unreachable pose before giving up (on the poses the solver fails on).

    python bench/ik.py [--quick] [--json PATH] [--robots panda ur5]
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from typing import Any

import numpy as np
import pinocchio as pin
from scipy.spatial.transform import Rotation

from common import default_json_path, machine_info, percentiles_ms, pin_to_one_core, print_table, write_json
from gmmgrasp.kinematics import ArmKinematics, IKOptions, kinematics_for
from gmmgrasp.robots import Robot, load_robot

ROBOTS = ["panda", "baxter_left", "ur5"]


@dataclass(frozen=True)
class ClikOptions:
    """The baseline: what a user writes first with pinocchio (fixed damping, clamp, few restarts)."""

    damping: float = 1e-3  # [m^2], fixed
    max_iterations: int = 100  # per attempt
    restarts: int = 5  # random restarts after the home seed


def make_targets(robot: Robot, kin: ArmKinematics, n: int, rng: np.random.Generator) -> np.ndarray:
    """FK of ``n`` random configurations within the limits: reachable ``T_base_tcp`` (n, 4, 4)."""
    return kin.fk_batch(robot.random_configurations(n, rng))


def make_workspace_poses(robot: Robot, kin: ArmKinematics, n: int, rng: np.random.Generator) -> np.ndarray:
    """Positions uniform in the reach ball around the first joint, Haar-uniform orientations."""
    d = rng.normal(size=(n, 3))
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    d *= robot.reach_radius() * rng.uniform(size=(n, 1)) ** (1.0 / 3.0)
    T = np.tile(np.eye(4), (n, 1, 1))
    T[:, :3, 3] = kin.chain.reach_center + d
    T[:, :3, :3] = Rotation.random(n, random_state=int(rng.integers(1 << 31))).as_matrix()
    return T


def verified(
    robot: Robot, T_target: np.ndarray, Q: np.ndarray, ok: np.ndarray, opts: IKOptions
) -> np.ndarray:
    """Rows that pinocchio FK confirms within tolerance and whose q is within the joint limits."""
    data = robot.model.createData()
    T_base_world = np.linalg.inv(robot.T_world_base)
    out = np.zeros(len(Q), dtype=bool)
    for i in np.flatnonzero(ok):
        pin.framesForwardKinematics(robot.model, data, Q[i])
        T = T_base_world @ data.oMf[robot.tcp_frame_id].homogeneous
        dp, dr = ArmKinematics.pose_error(T, T_target[i])
        out[i] = dp[0] <= opts.position_tolerance and dr[0] <= opts.orientation_tolerance
    return out & robot.within_limits(Q, tol=0.0)


# ------------------------------------------------------------------------------------ baseline
class PinocchioClik:
    """Per-pose damped least squares on pinocchio: world-aligned TCP Jacobian, full steps, clamp."""

    def __init__(self, robot: Robot, opts: IKOptions, clik: ClikOptions) -> None:
        self.robot = robot
        self.model = robot.model
        self.data = robot.model.createData()
        self.fid = robot.tcp_frame_id
        self.opts = opts
        self.clik = clik
        self.T_world_base = np.asarray(robot.T_world_base)

    def solve(self, T_base_tcp: np.ndarray, rng: np.random.Generator) -> tuple[bool, np.ndarray]:
        model, data, fid = self.model, self.data, self.fid
        T_world = self.T_world_base @ T_base_tcp
        R_t, p_t = T_world[:3, :3], T_world[:3, 3]
        lo, hi = self.robot.lower, self.robot.upper
        damp = self.clik.damping * np.eye(6)
        q = np.array(self.robot.home)
        for attempt in range(1 + self.clik.restarts):
            q = np.array(self.robot.home) if attempt == 0 else rng.uniform(lo, hi)
            for _ in range(self.clik.max_iterations):
                pin.framesForwardKinematics(model, data, q)
                oMf = data.oMf[fid]
                e = np.concatenate([p_t - oMf.translation, pin.log3(R_t @ oMf.rotation.T)])
                if (
                    np.linalg.norm(e[:3]) <= self.opts.position_tolerance
                    and np.linalg.norm(e[3:]) <= self.opts.orientation_tolerance
                ):
                    return True, q
                J = pin.computeFrameJacobian(model, data, q, fid, pin.LOCAL_WORLD_ALIGNED)
                q = np.clip(q + J.T @ np.linalg.solve(J @ J.T + damp, e), lo, hi)
        return False, q


# ------------------------------------------------------------------------------------ runs
def bench_ours(
    robot: Robot, T_reach: np.ndarray, T_ws: np.ndarray, opts: IKOptions, seed: int, repeats: int
) -> dict[str, Any]:
    kin = kinematics_for(robot)
    n = len(T_reach)
    # single solves, one API call each (validation and result building included)
    times = np.empty(n)
    cpu_times = np.empty(n)  # this thread's CPU time: what the solve costs without preemption
    Q1 = np.empty((n, robot.dof))
    ok1 = np.empty(n, dtype=bool)
    for i in range(n):
        c0 = time.thread_time()
        t0 = time.perf_counter()
        r = kin.ik(T_reach[i], options=opts, rng=seed + i)
        times[i] = time.perf_counter() - t0
        cpu_times[i] = time.thread_time() - c0
        Q1[i], ok1[i] = r.q, r.success
    single_ok = verified(robot, T_reach, Q1, ok1, opts)
    # batch: one call over all targets; best of a few repeats (other agents load this machine)
    batch_s = batch_cpu_s = np.inf
    for _ in range(repeats):
        c0 = time.thread_time()
        t0 = time.perf_counter()
        res = kin.ik_batch(T_reach, options=opts, rng=seed)
        batch_s = min(batch_s, time.perf_counter() - t0)
        batch_cpu_s = min(batch_cpu_s, time.thread_time() - c0)
    batch_ok = verified(robot, T_reach, res.q, res.success, opts)
    # workspace poses: which fail, and what a failure costs
    ws = kin.ik_batch(T_ws, options=opts, rng=seed)
    ws_ok = verified(robot, T_ws, ws.q, ws.success, opts)
    failed = T_ws[~ws.success]
    fail_times = np.empty(len(failed))
    for i in range(len(failed)):
        t0 = time.perf_counter()
        kin.ik(failed[i], options=opts, rng=seed)
        fail_times[i] = time.perf_counter() - t0
    t0 = time.perf_counter()
    fb = kin.ik_batch(failed, options=opts, rng=seed)
    fail_batch_s = time.perf_counter() - t0
    pct = percentiles_ms(times)
    pct_cpu = percentiles_ms(cpu_times)
    return {
        "success_reachable": float(batch_ok.mean()),
        "single_p50_ms": pct["p50_ms"],
        "single_p99_ms": pct["p99_ms"],
        "batch_solves_per_s": n / batch_s,
        "unreachable_ms_per_pose": float(fail_times.mean() * 1e3) if len(failed) else float("nan"),
        "single_success_reachable": float(single_ok.mean()),
        "single_p50_cpu_ms": pct_cpu["p50_ms"],
        "single_p99_cpu_ms": pct_cpu["p99_ms"],
        "batch_solves_per_cpu_s": n / batch_cpu_s,
        "single_mean_ms": float(times.mean() * 1e3),
        "unreachable_batch_ms_per_pose": fail_batch_s / max(1, len(failed)) * 1e3,
        "unreachable_mean_iterations": float(fb.iterations.mean()) if len(failed) else float("nan"),
        "reachable_mean_iterations": float(res.iterations.mean()),
        "reachable_mean_restarts": float(res.restarts.mean()),
        "workspace_success": float(ws_ok.mean()),
        "workspace_poses": len(T_ws),
        "workspace_failed": len(failed),
        "targets": n,
        "unverified_claims": int((res.success & ~batch_ok).sum() + (ws.success & ~ws_ok).sum()),
    }


def bench_baseline(
    robot: Robot, T_reach: np.ndarray, T_ws: np.ndarray, opts: IKOptions, clik: ClikOptions, seed: int
) -> dict[str, Any]:
    solver = PinocchioClik(robot, opts, clik)
    rng = np.random.default_rng(seed)
    n = len(T_reach)
    times = np.empty(n)
    Q = np.empty((n, robot.dof))
    ok = np.empty(n, dtype=bool)
    t_all = time.perf_counter()
    for i in range(n):
        t0 = time.perf_counter()
        ok[i], Q[i] = solver.solve(T_reach[i], rng)
        times[i] = time.perf_counter() - t0
    total = time.perf_counter() - t_all
    good = verified(robot, T_reach, Q, ok, opts)
    ws_times = np.empty(len(T_ws))
    ws_ok = np.empty(len(T_ws), dtype=bool)
    for i in range(len(T_ws)):
        t0 = time.perf_counter()
        ws_ok[i], _ = solver.solve(T_ws[i], rng)
        ws_times[i] = time.perf_counter() - t0
    pct = percentiles_ms(times)
    return {
        "success_reachable": float(good.mean()),
        "single_p50_ms": pct["p50_ms"],
        "single_p99_ms": pct["p99_ms"],
        # the baseline has no batch solver: a Python loop over the per-pose solver is all a user has
        "batch_solves_per_s": n / total,
        "unreachable_ms_per_pose": float(ws_times[~ws_ok].mean() * 1e3) if (~ws_ok).any() else float("nan"),
        "workspace_success": float(ws_ok.mean()),
        "workspace_poses": len(T_ws),
        "targets": n,
        "options": {
            "damping": clik.damping,
            "max_iterations": clik.max_iterations,
            "restarts": clik.restarts,
        },
    }


def compile_times() -> dict[str, float]:
    """Import + kernel compile wall time in a fresh process: cold (empty numba cache), then warm."""
    code = (
        "import time; t = time.perf_counter()\n"
        "from gmmgrasp.robots import load_robot\n"
        "from gmmgrasp.kinematics import kinematics_for\n"
        "kinematics_for(load_robot('panda')).warmup()\n"
        "print(time.perf_counter() - t)\n"
    )
    out: dict[str, float] = {}
    with tempfile.TemporaryDirectory() as cache:
        env = dict(os.environ, NUMBA_CACHE_DIR=cache)
        for key in ("cold_s", "warm_s"):
            proc = subprocess.run(
                [sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True, timeout=600
            )
            out[key] = float(proc.stdout.strip().splitlines()[-1])
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="fewer targets, finishes in under 60 s")
    ap.add_argument("--json", type=str, default=None, help="output path (default bench/results/ik.json)")
    ap.add_argument("--robots", nargs="+", default=ROBOTS)
    ap.add_argument("--targets", type=int, default=None, help="reachable targets per robot (default 2000)")
    ap.add_argument("--workspace", type=int, default=None, help="workspace poses per robot (default 2000)")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--no-compile-times", action="store_true", help="skip the cold/warm compile measurement")
    args = ap.parse_args(argv)

    n_reach = args.targets or (500 if args.quick else 2000)
    n_ws = args.workspace or (300 if args.quick else 2000)
    # The baseline is slow on unreachable poses (every restart runs to its iteration cap): subsample.
    n_base_reach = min(n_reach, 200 if args.quick else 2000)
    n_base_ws = min(n_ws, 40 if args.quick else 400)
    repeats = 1 if args.quick else 3
    cpu = pin_to_one_core()
    info = machine_info()
    opts = IKOptions.planning()
    table_opts = IKOptions.table_build()
    clik = ClikOptions()

    result: dict[str, Any] = {
        "robots": {},
        "machine": info | {"pinned_cpu": cpu},
        "quick": args.quick,
        "seed": args.seed,
        "options": opts.model_dump(),
        "table_build_options": table_opts.model_dump(),
    }
    if not args.quick and not args.no_compile_times:
        result["compile"] = compile_times()

    rows = []
    for k, name in enumerate(args.robots):
        robot = load_robot(name)
        kin = kinematics_for(robot)
        t0 = time.perf_counter()
        kin.warmup()
        warm = time.perf_counter() - t0
        rng = np.random.default_rng([args.seed, k])
        T_reach = make_targets(robot, kin, n_reach, rng)
        T_ws = make_workspace_poses(robot, kin, n_ws, rng)
        ours = bench_ours(robot, T_reach, T_ws, opts, args.seed, repeats)
        table = bench_ours(robot, T_reach, T_ws, table_opts, args.seed, repeats)
        base = bench_baseline(robot, T_reach[:n_base_reach], T_ws[:n_base_ws], opts, clik, args.seed)
        result["robots"][name] = ours | {"baseline": base, "table_build": table, "warmup_s": warm}
        for label, r in (("gmmgrasp", ours), ("gmmgrasp table_build", table), ("pinocchio CLIK", base)):
            rows.append(
                [
                    name,
                    label,
                    f"{100 * r['success_reachable']:.2f}",
                    r["single_p50_ms"],
                    r["single_p99_ms"],
                    f"{r['batch_solves_per_s']:.0f}",
                    r["unreachable_ms_per_pose"],
                    f"{100 * r['workspace_success']:.1f}",
                    r.get("single_p99_cpu_ms", "-"),
                    f"{r['batch_solves_per_cpu_s']:.0f}" if "batch_solves_per_cpu_s" in r else "-",
                ]
            )
        print(f"{name}: done", file=sys.stderr, flush=True)

    print_table(
        [
            "robot",
            "solver",
            "reach succ %",
            "p50 ms",
            "p99 ms",
            "batch /s",
            "unreach ms/pose",
            "workspace succ %",
            "p99 cpu ms",
            "batch /cpu-s",
        ],
        rows,
        title=(
            f"IK benchmark ({'quick' if args.quick else 'full'}: {n_reach} reachable + {n_ws} workspace "
            f"poses per robot; baseline on {n_base_reach} + {n_base_ws}); one core; "
            f"load avg at start {info['loadavg_1_5_15']}; wall times unless marked cpu"
        ),
    )
    if "compile" in result:
        c = result["compile"]
        print(f"\nnumba import + compile: cold {c['cold_s']:.1f} s, warm (on-disk cache) {c['warm_s']:.2f} s")
    path = write_json(args.json or default_json_path("ik"), result)
    print(f"\nwrote {path}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
