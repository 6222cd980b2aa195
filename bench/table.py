"""Reachability-table benchmark: build throughput, GMM fit time, query throughput, load time, memory.

Measured on one core (the process is pinned):

* IK attempts/s during data collection, failures included: Haar-random poses in random candidate
  voxels of the table's grid, solved with the table's build IK options;
* voxels/s and GMM fit time per voxel: the real chunk function on random candidate voxels;
* calibrated-probability throughput on a 100,000-pose batch (poses over the grid);
* table load time (every check) and the resident memory the loaded table adds.

``--compare`` also fits the four representations on the same data (the paper's Table 2).

    python bench/table.py [--quick] [--json PATH] [--table tables/panda.npz] [--compare]
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path
from typing import Any

import numpy as np

from common import default_json_path, machine_info, pin_to_one_core, print_table, write_json
from gmmgrasp.jobs.build import plan_build
from gmmgrasp.jobs.chunk import ChunkTask, run_chunk
from gmmgrasp.jobs.compare import compare_representations
from gmmgrasp.jobs.options import BuildOptions
from gmmgrasp.kinematics import kinematics_for
from gmmgrasp.reachability.sampling import haar_rotations, random_poses_in_boxes
from gmmgrasp.robots import load_robot
from gmmgrasp.tables import ReachabilityTable, load_table

ROOT = Path(__file__).resolve().parent.parent


def _rss_bytes() -> int:
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * 4096


def _build_options(meta: dict[str, Any], samples: int | None) -> BuildOptions:
    build = {k: v for k, v in meta["build"].items() if k != "content_hash"}
    if samples is not None:
        build["samples"] = samples
    return BuildOptions.model_validate(build)


def bench_load(path: Path, repeats: int) -> tuple[ReachabilityTable, dict[str, Any]]:
    meta_robot = json.loads(str(np.load(path, allow_pickle=False)["metadata"]))["robot_name"]
    robot = load_robot(meta_robot)
    times = []
    cpu = []
    rss0 = _rss_bytes()
    table = load_table(path, robot)
    rss1 = _rss_bytes()
    for _ in range(repeats):
        t0, c0 = time.perf_counter(), time.process_time()
        table = load_table(path, robot)
        times.append(time.perf_counter() - t0)
        cpu.append(time.process_time() - c0)
    return table, {
        "load_s": float(np.median(times)),
        "load_s_max": float(np.max(times)),
        # the machine is shared: CPU time is what one uncontended core would take
        "load_cpu_s": float(np.median(cpu)),
        "table_mb": path.stat().st_size / 1e6,
        "resident_mb": (rss1 - rss0) / 1e6,
    }


def bench_query(table: ReachabilityTable, n: int, repeats: int) -> dict[str, Any]:
    rng = np.random.default_rng(0)
    sampled = np.flatnonzero(table.voxel_slot >= -1)
    v = rng.choice(sampled, size=n)
    T = np.zeros((n, 4, 4))
    T[:, :3, 3] = table.grid.lower_corner(v) + table.resolution * rng.random((n, 3))
    T[:, :3, :3] = haar_rotations(n, rng)
    T[:, 3, 3] = 1.0
    table.query(T[:100])  # compile / load the kernel cache
    times = []
    cpu = []
    for _ in range(repeats):
        t0, c0 = time.perf_counter(), time.process_time()
        q = table.query(T)
        times.append(time.perf_counter() - t0)
        cpu.append(time.process_time() - c0)
    best = float(np.min(times))
    return {
        "query_batch": n,
        "query_poses_per_s": n / best,
        "query_poses_per_cpu_s": n / float(np.min(cpu)),
        "query_batch_ms": best * 1e3,
        "query_in_workspace_fraction": float(q.in_workspace.mean()),
    }


def bench_build(options: BuildOptions, n_ik: int, n_voxels: int) -> dict[str, Any]:
    robot = load_robot(options.robot)
    kin = kinematics_for(robot)
    kin.warmup()
    plan = plan_build(robot, kin, options)
    rng = np.random.default_rng(1)
    cand = np.flatnonzero(plan.candidate)
    v = rng.choice(cand, size=n_ik)
    T = random_poses_in_boxes(plan.grid.lower_corner(v), plan.grid.resolution, rng)
    t0, c0 = time.perf_counter(), time.process_time()
    res = kin.ik_batch(T, options=options.ik, rng=2)
    ik_s = time.perf_counter() - t0
    ik_cpu = time.process_time() - c0
    thorough = kin.ik_batch(T, options=options.oracle_ik, rng=3)
    vox = np.sort(rng.choice(cand, size=n_voxels, replace=False))
    task = ChunkTask(
        0, vox, plan.grid.lower_corner(vox), plan.grid.resolution, options.model_dump_json(), robot.model_hash
    )
    t0 = time.perf_counter()
    out = run_chunk(task)
    chunk_s = time.perf_counter() - t0
    nonempty = int(np.count_nonzero(out["reachable"]))
    n_pos = max(int(thorough.success.sum()), 1)
    return {
        "ik_attempts_per_s_per_core": n_ik / ik_s,
        "ik_attempts_per_cpu_s": n_ik / ik_cpu,
        "ik_success_rate_build_options": float(res.success.mean()),
        "ik_success_rate_oracle": float(thorough.success.mean()),
        "ik_build_misses_of_oracle_reachable": float(
            np.count_nonzero(thorough.success & ~res.success) / n_pos
        ),
        "build_voxels_per_s_per_core": n_voxels / chunk_s,
        "build_chunk_ik_attempts_per_s": float(out["attempts"].sum() / float(out["ik_seconds"])),
        "gmm_fit_s_per_voxel": float(out["fit_seconds"]) / max(nonempty, 1),
        "build_voxels_timed": n_voxels,
        "build_samples_per_voxel": options.samples,
        "candidate_voxels": int(cand.size),
        "estimated_full_build_core_s": cand.size * chunk_s / n_voxels,
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--quick", action="store_true", help="small sizes, < 60 s")
    ap.add_argument("--json", type=Path, default=default_json_path("table"))
    ap.add_argument("--table", type=Path, default=ROOT / "tables" / "panda.npz")
    ap.add_argument("--compare", action="store_true", help="also compare the four representations")
    ap.add_argument("--compare-voxels", type=int, default=None)
    args = ap.parse_args()

    cpu = pin_to_one_core()
    result: dict[str, Any] = {"machine": machine_info(), "pinned_cpu": cpu, "table": str(args.table)}
    table, load = bench_load(args.table, 3 if args.quick else 10)
    result.update(load)
    result.update(bench_query(table, 100_000, 3 if args.quick else 10))
    options = _build_options(table.metadata, 200 if args.quick else None)
    result["build_options"] = {
        "samples": options.samples,
        "ik": options.ik.model_dump(),
        "selection": options.gmm.selection,
    }
    result.update(bench_build(options, 2000 if args.quick else 20000, 4 if args.quick else 24))

    print_table(
        ["metric", "value"],
        [
            ["IK attempts/s per core (failures included)", result["ik_attempts_per_s_per_core"]],
            [
                "IK success, build options / oracle",
                f"{result['ik_success_rate_build_options']:.3f} / {result['ik_success_rate_oracle']:.3f}",
            ],
            ["build misses of oracle-reachable", result["ik_build_misses_of_oracle_reachable"]],
            ["build voxels/s per core", result["build_voxels_per_s_per_core"]],
            ["GMM fit s per voxel", result["gmm_fit_s_per_voxel"]],
            ["est. full build, core-s", result["estimated_full_build_core_s"]],
            ["IK attempts per CPU-second", result["ik_attempts_per_cpu_s"]],
            ["query poses/s (100k batch)", result["query_poses_per_s"]],
            ["query poses per CPU-second", result["query_poses_per_cpu_s"]],
            ["table load s (median)", result["load_s"]],
            ["table load CPU-s (median)", result["load_cpu_s"]],
            ["table MB on disk", result["table_mb"]],
            ["resident MB after load", result["resident_mb"]],
        ],
        title=f"bench/table.py on {args.table.name} (load avg {result['machine']['loadavg_1_5_15']})",
    )  # fmt: skip

    if args.compare:
        n = args.compare_voxels or (6 if args.quick else 40)
        cmp_opts = options.model_copy(update={"samples": 300 if args.quick else max(options.samples, 1000)})
        cmp = compare_representations(cmp_opts, n_voxels=n, test_poses_per_voxel=100 if args.quick else 200)
        result["representations"] = cmp
        rows = [
            [
                name,
                r["held_out_loglik_so3"],
                r["precision_at_recall_90"],
                r["brier"],
                r["auc"],
                r["gmm_sample_ik_success"],
                r["fit_seconds_per_voxel"],
            ]
            for name, r in cmp["representations"].items()
        ]
        print_table(
            ["representation", "held-out LL", "prec@rec90", "Brier", "AUC", "sample IK ok", "fit s/vox"],
            rows,
            title=(
                f"representations on {cmp['voxels']} voxels x {cmp['samples_per_voxel']} samples, "
                f"{cmp['test_poses']} oracle-labelled poses, Haar IK success {cmp['haar_ik_success']:.3f}; "
                "held-out LL [nats] of reachable rotations on SO(3), relative to Haar"
            ),
        )  # fmt: skip
    out = write_json(args.json, result)
    print(f"\nwrote {out}")


if __name__ == "__main__":
    main()
