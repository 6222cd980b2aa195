"""A table build's cost per voxel, measured on a sample of its voxels (issue 15): what a stronger IK
costs, and what the wrist-reach rejection before IK (``build-table --wrist-rejection``) saves.

For each robot, the shipped table's build options (its manifest) are the base; ``--voxels`` candidate
voxels are drawn uniformly (``--seed``) from its build plan and run through the real chunk function
(``jobs.chunk.run_chunk``: sampling, IK, both fits) once per variant: the build's own IK, a stronger IK
(``--restarts`` / ``--iterations``), each with and without the rejection. CPU seconds per voxel (this
process, so other load matters little) and the estimate of the whole build's wall time on ``--workers``
workers: the variant's CPU time over the as-built variant's on the same voxels (paired: the voxels'
cost is heavy-tailed and CPU time per process depends on the load) times the shipped build's wall time
(``build_min_from_cpu`` in the JSON: CPU per voxel x candidate voxels / workers x the shipped build's
wall over its chunks' CPU / workers, which load inflates). Reachable fractions are shown so that the
variants can be compared: the rejection must not change them beyond sampling noise.

    python bench/table_build_cost.py [--robots baxter_left] [--voxels 160] [--restarts 4 --iterations 250]
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path
from typing import Any

import numpy as np

from common import default_json_path, machine_info, print_table, write_json
from gmmgrasp.jobs.build import plan_build
from gmmgrasp.jobs.chunk import ChunkTask, run_chunk
from gmmgrasp.jobs.options import BuildOptions
from gmmgrasp.kinematics import IKOptions, kinematics_for
from gmmgrasp.robots import load_robot

ROOT = Path(__file__).resolve().parent.parent


def run_variant(options: BuildOptions, plan: Any, voxels: np.ndarray, model_hash: str) -> dict[str, Any]:
    text = options.model_dump_json()
    cpu = ik = fit = 0.0
    attempts = reachable = 0
    for i in range(0, voxels.size, options.chunk_size):
        v = voxels[i : i + options.chunk_size]
        task = ChunkTask(i, v, plan.grid.lower_corner(v), plan.grid.resolution, text, model_hash)
        t0 = time.process_time()
        out = run_chunk(task)
        cpu += time.process_time() - t0
        ik += float(out["ik_seconds"])
        fit += float(out["fit_seconds"])
        attempts += int(out["attempts"].sum())
        reachable += int(out["reachable"].sum())
    n = voxels.size
    return {
        "cpu_s_per_voxel": cpu / n,
        # the chunk times IK and fits by the clock: their ratio splits this process's CPU time
        "ik_share": ik / max(ik + fit, 1e-12),
        "attempts_per_voxel": attempts / n,
        "reachable_fraction": reachable / max(attempts, 1),
    }


def measure(robot_name: str, args: argparse.Namespace) -> list[dict[str, Any]]:
    manifest = json.loads((ROOT / "tables" / f"{robot_name}.manifest.json").read_text())
    build = dict(manifest["build"])
    build.pop("content_hash", None)
    base = BuildOptions.model_validate(build)
    robot = load_robot(robot_name)
    kin = kinematics_for(robot)
    plan = plan_build(robot, kin, base)
    candidates = np.flatnonzero(plan.candidate)
    voxels = np.sort(np.random.default_rng(args.seed).choice(candidates, size=args.voxels, replace=False))
    stats = manifest["stats"]
    overhead = stats["wall_seconds_all_runs"] / (
        (stats["ik_cpu_seconds"] + stats["fit_cpu_seconds"]) / manifest["backend"]["workers"]
    )
    strong = IKOptions.table_build(
        max_restarts=args.restarts,
        max_total_iterations=args.iterations,
        max_iterations=min(50, args.iterations),
    )
    ik_name = f"{base.ik.max_restarts}/{base.ik.max_total_iterations}"
    variants = [
        (ik_name, base),
        (f"{ik_name} + rejection", base.model_copy(update={"wrist_rejection": True})),
        (f"{args.restarts}/{args.iterations}", base.model_copy(update={"ik": strong})),
        (f"{args.restarts}/{args.iterations} + rejection",
         base.model_copy(update={"ik": strong, "wrist_rejection": True})),
    ]  # fmt: skip
    kin.ik_batch(np.eye(4)[None], options=strong, rng=0)  # compiled before any timing
    rows = []
    for name, options in variants:
        r = run_variant(options, plan, voxels, robot.model_hash)
        r["build_min_from_cpu"] = r["cpu_s_per_voxel"] * candidates.size / args.workers * overhead / 60.0
        rows.append({"robot": robot_name, "variant": name, **r})
        print(f"  {robot_name} {name}: {r['cpu_s_per_voxel'] * 1e3:.1f} ms/voxel", flush=True)
    for r in rows:
        # paired on the same voxels: the ratio to the build as shipped, times its measured wall time
        r["cost_ratio"] = r["cpu_s_per_voxel"] / rows[0]["cpu_s_per_voxel"]
        r["build_min_estimate"] = r["cost_ratio"] * stats["wall_seconds_all_runs"] / 60.0
        r["candidate_voxels"] = int(candidates.size)
        r["shipped_build_min"] = stats["wall_seconds_all_runs"] / 60.0
        r["overhead"] = overhead
    return rows


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--robots", nargs="+", default=["baxter_left"])
    ap.add_argument("--voxels", type=int, default=160, help="candidate voxels sampled per robot")
    ap.add_argument("--restarts", type=int, default=4, help="the stronger IK's restarts")
    ap.add_argument("--iterations", type=int, default=250, help="the stronger IK's iteration budget")
    ap.add_argument("--workers", type=int, default=2, help="workers of the estimated build")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--json", type=Path, default=default_json_path("table_build_cost"))
    args = ap.parse_args()
    t0 = time.perf_counter()
    rows = [r for name in args.robots for r in measure(name, args)]
    print_table(
        ["robot", "variant", "CPU ms/voxel", "x as built", "IK share", "attempts", "reachable",
         "build min (est.)"],
        [
            [r["robot"], r["variant"], f"{r['cpu_s_per_voxel'] * 1e3:.1f}", f"{r['cost_ratio']:.2f}",
             f"{r['ik_share']:.2f}",
             f"{r['attempts_per_voxel']:.0f}", f"{r['reachable_fraction']:.4f}",
             f"{r['build_min_estimate']:.0f}"]
            for r in rows
        ],
    )  # fmt: skip
    for name in args.robots:
        r = next(x for x in rows if x["robot"] == name)
        print(f"{name}: {r['candidate_voxels']} candidate voxels; the shipped build took "
              f"{r['shipped_build_min']:.0f} min (x{r['overhead']:.2f} its chunks' CPU / workers)",
              flush=True)  # fmt: skip
    write_json(args.json, {"args": vars(args) | {"json": str(args.json)}, "machine": machine_info(),
                           "seconds": time.perf_counter() - t0, "rows": rows})  # fmt: skip


if __name__ == "__main__":
    main()
