"""Table accuracy where grasps happen (issue 15): uniform and grasp-region sets, false zeros, MBM goals.

For each robot's table (``--tables-dir``, default the shipped ``tables/``), on fresh poses from
``--seed`` (``gmmgrasp.tables.evaluate.region_report``): the uniform set (as the build's report draws
it) and the grasp-region set (top and side grasps at table height in front of the robot,
``gmmgrasp.tables.regions``), both labelled by the table's own IK oracle (40 restarts), with precision
at 90 % recall, Brier, AUC, the worst reliability bin with >= 20 poses, near-certain misses (unreachable
among P >= 0.9); the false-zero rate (P < 0.05) on FK-generated reachable grasp-region poses (half top,
half side) and, for panda, on the MotionBenchMaker dev set's goal and start hand poses (FK of the
in-limit goal / start joints; ``bench/mbm.py``'s reader); side grasps by approach direction (azimuth
from the radial direction, elevation: where the models are too smooth in orientation); the query cost
(poses per CPU-second on one mixed batch). A second table set (``--compare DIR``) is measured on the
very same poses, for before -> after. "z" is the worst bin's gap in binomial standard errors.

    python bench/table_accuracy.py [--robots panda baxter_left ur5] [--compare DIR] [--json PATH]
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np

from common import default_json_path, machine_info, print_table, write_json
from gmmgrasp.kinematics import IKOptions, kinematics_for
from gmmgrasp.robots import load_robot
from gmmgrasp.tables import load_table, regions
from gmmgrasp.tables.evaluate import region_report, uniform_poses

ROOT = Path(__file__).resolve().parent.parent


def mbm_hand_poses(robot_name: str) -> dict[str, np.ndarray]:
    """The MBM dev set's goal and start TCP poses (FK of the in-limit joints), panda only."""
    if robot_name != "panda":
        return {}
    from mbm import DEFAULT_PROBLEMS, SCENARIOS, load_problems

    if not DEFAULT_PROBLEMS.is_file():
        print(f"no MBM problems at {DEFAULT_PROBLEMS}; skipping its poses", file=sys.stderr)
        return {}
    robot = load_robot(robot_name)
    kin = kinematics_for(robot)
    problems = load_problems(DEFAULT_PROBLEMS, SCENARIOS, None)
    out = {}
    for what in ("goal", "start"):
        Q = np.array([getattr(p, what) for p in problems])
        ok = np.all((robot.lower <= Q) & (robot.upper >= Q), axis=1)
        out[f"mbm_{what}s"] = kin.fk_batch(Q[ok])
    return out


def measure(robot_name: str, tables: list[Path], args: argparse.Namespace) -> list[dict[str, Any]]:
    robot = load_robot(robot_name)
    kin = kinematics_for(robot)
    extra = mbm_hand_poses(robot_name)
    out = []
    for tdir in tables:
        table = load_table(tdir / f"{robot_name}.npz", robot)
        acc = table.accuracy or {}
        stored = (acc.get("oracle") or {}).get("ik")
        oracle = IKOptions(**stored) if isinstance(stored, dict) else IKOptions.planning(max_restarts=40)
        t0 = time.perf_counter()
        rep = region_report(
            robot, table, kin, oracle, n_uniform=args.uniform, n_region_per_kind=args.region,
            n_fk_per_kind=args.fk, seed=args.seed, extra_reachable=extra,
        )  # fmt: skip
        rep["seconds"] = time.perf_counter() - t0
        rep["query"] = query_cost(robot, table)
        rep["table"] = str(tdir / f"{robot_name}.npz")
        rep["calibration_method"] = (table.metadata.get("recalibration") or {}).get("method")
        out.append(rep)
    return out


def query_cost(robot: Any, table: Any, n: int = 60_000, repeats: int = 3) -> dict[str, Any]:
    """Poses per CPU-second of ``table.query`` on one batch: a third each uniform (the build's accuracy
    sampling, the same poses for tables of one build), grasp-region top and side grasps; best of
    ``repeats`` after a warm-up call, CPU time of this process (not wall: a shared machine)."""
    rng = np.random.default_rng(7)
    region = regions.grasp_region(robot)
    T = np.concatenate([uniform_poses(table, n // 3, rng), regions.region_poses(region, n // 3, "top", rng),
                        regions.region_poses(region, n // 3, "side", rng)])  # fmt: skip
    table.query(T[:16])
    best = np.inf
    for _ in range(repeats):
        t0 = time.process_time()
        table.query(T)
        best = min(best, time.process_time() - t0)
    return {"poses": int(T.shape[0]), "cpu_seconds": best, "poses_per_cpu_second": T.shape[0] / best,
            "post_model": table.post_model is not None}  # fmt: skip


def rows_of(robot: str, rep: dict[str, Any]) -> list[list[Any]]:
    rows = []
    sets = [("uniform", rep["uniform"]), ("region", rep["grasp_region"])]
    sets += [(f"region {k}", v) for k, v in rep["grasp_region"]["by_kind"].items()]
    for name, s in sets:
        nc = s["near_certain"]
        rows.append(
            [
                robot, Path(rep["table"]).parent.name, name, s["n_poses"], s["base_rate"],
                s["precision_at_recall_90"], s["brier"], s["brier_base_rate"], s["auc"], s["worst_bin_gap"],
                s.get("worst_bin_gap_z"), _hl_p(s), f"{nc['unreachable']}/{nc['count']}",
            ]
        )  # fmt: skip
    return rows


def _hl_p(s: dict[str, Any]) -> str:
    """The set's calibration test as ``chi2/dof p``: a small p says the bins are off by more than noise."""
    t = s.get("calibration_test") or {}
    return f"{t['chi2']:.1f}/{t['dof']} p={t['p_value']:.2g}" if t.get("dof") else "-"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--robots", nargs="+", default=["panda", "baxter_left", "ur5"])
    ap.add_argument("--tables-dir", type=Path, default=ROOT / "tables")
    ap.add_argument("--compare", type=Path, default=None, help="a second tables folder, same poses")
    ap.add_argument("--uniform", type=int, default=5000)
    ap.add_argument("--region", type=int, default=2500, help="grasp-region poses per kind")
    ap.add_argument("--fk", type=int, default=1000, help="FK-generated reachable poses per kind")
    ap.add_argument("--seed", type=int, default=20261217)
    ap.add_argument("--json", type=Path, default=default_json_path("table_accuracy"))
    args = ap.parse_args(argv)
    tables = [args.tables_dir] + ([args.compare] if args.compare else [])
    results: dict[str, Any] = {"machine": machine_info(), "args": {k: str(v) for k, v in vars(args).items()}}
    rows, fz_rows = [], []
    for name in args.robots:
        reps = measure(name, tables, args)
        results[name] = reps
        for rep in reps:
            rows += rows_of(name, rep)
            for k, f in rep["false_zeros_fk_region"].items():
                fz_rows.append([name, Path(rep["table"]).parent.name, k, f["n_poses"], f["p_below_0.05"],
                                f["rate"], f["p_zero"]])  # fmt: skip
    print_table(
        ["robot", "tables", "set", "poses", "base", "prec@R90", "Brier", "Brier base", "AUC", "worst bin",
         "z", "HL chi2/dof", "P>=0.9 miss"],
        rows, title="Labelled sets (IK oracle, fresh poses)",
    )  # fmt: skip
    print_table(["robot", "tables", "reachable set", "poses", "P<0.05", "rate", "P=0"], fz_rows,
                title="False zeros on known-reachable poses")  # fmt: skip
    side_rows = [
        [name, Path(rep["table"]).parent.name, "{:.0f}-{:.0f}".format(*b["azimuth_deg"]),
         "{:.0f}-{:.0f}".format(*b["elevation_deg"]), b["n_poses"], b["observed"], b["mean_predicted"]]
        for name in args.robots for rep in results[name]
        for b in rep["grasp_region"].get("side_by_approach", [])
    ]  # fmt: skip
    print_table(["robot", "tables", "|azimuth| deg", "elevation deg", "poses", "observed", "mean P"],
                side_rows, title="Side grasps by approach (azimuth from radial, elevation)")  # fmt: skip
    q_rows = [
        [name, Path(rep["table"]).parent.name, rep["query"]["post_model"], rep["query"]["poses"],
         rep["query"]["poses_per_cpu_second"] / 1e6]
        for name in args.robots for rep in results[name]
    ]  # fmt: skip
    print_table(["robot", "tables", "post-model", "poses", "M poses / CPU-s"], q_rows,
                title="Query cost (one batch: uniform, top and side grasps)")  # fmt: skip
    write_json(args.json, results)
    print(f"\nwrote {args.json}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
