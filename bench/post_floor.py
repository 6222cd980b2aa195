"""The post-model's floor side by side: a corrected P never below ``min(P, k)``, for several ``k``.

For each robot's table, on fresh poses of ``--seed`` (labelled by the table's IK oracle): the uniform
and grasp-region sets' lowest reliability bin (mean predicted / observed), the calibration test
(chi2 / bins), Brier and the unreachable share of P >= 0.9; the FK-generated reachable grasp-region
poses and, for panda, the MotionBenchMaker dev set's goal and start hand poses under P 0.05 (the
false zeros). Every ``k`` is applied to the very same trees' output (``PostModel.apply_raw``), so the
rows differ by the floor alone; the first row is checked against the served ``table.query``.

    python bench/post_floor.py [--robots panda baxter_left ur5] [--floors 0.05 0.01 0.001] [--json PATH]
"""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

import numpy as np

from common import default_json_path, machine_info, print_table, write_json
from gmmgrasp.kinematics import IKOptions, kinematics_for
from gmmgrasp.robots import load_robot
from gmmgrasp.tables import load_table, read_table_file, regions
from gmmgrasp.tables.calibration import without_post_model
from gmmgrasp.tables.evaluate import labelled_sets, set_report
from gmmgrasp.tables.postmodel import LOW_KEEP, SKIP_BELOW
from gmmgrasp.tables.table import ReachabilityTable
from table_accuracy import mbm_hand_poses

ROOT = Path(__file__).resolve().parent.parent
FALSE_ZERO_P = 0.05


def unfloored(table: ReachabilityTable, format2: ReachabilityTable, T: np.ndarray) -> tuple[np.ndarray, ...]:
    """The format-2 P of poses ``T`` and ``table``'s post-model output for them before its floor."""
    p = format2.query(T).probability
    raw = p.copy()
    assert table.post_model is not None
    table.post_model.apply_raw(T, raw)
    return p, raw


def with_floor(p: np.ndarray, raw: np.ndarray, k: float) -> np.ndarray:
    """The served answer with the post-model's floor at ``k`` instead of ``LOW_KEEP``."""
    return np.where(p >= SKIP_BELOW, np.maximum(raw, np.minimum(p, k)), p)


def measure(robot_name: str, args: argparse.Namespace) -> list[dict[str, Any]]:
    robot = load_robot(robot_name)
    kin = kinematics_for(robot)
    path = args.tables_dir / f"{robot_name}.npz"
    table = load_table(path, robot)
    format2 = ReachabilityTable(*without_post_model(*read_table_file(path)), None)
    oracle = IKOptions(**(table.accuracy or {})["oracle"]["ik"])
    rng = np.random.default_rng(np.random.SeedSequence(args.seed, spawn_key=(0xF100,)))
    sets = labelled_sets(robot, format2, kin, oracle, args.uniform, args.uniform // 2, rng)
    labelled = {
        "uniform": sets["uniform"],
        "region": tuple(np.concatenate(v) for v in zip(sets["region_top"], sets["region_side"], strict=True)),
    }
    known = {**regions.fk_region_poses(robot, kin, regions.grasp_region(robot), args.fk, rng),
             **mbm_hand_poses(robot_name)}  # fmt: skip
    # the floor-free part once per set: every floor is then a cheap np.where on it
    scored = {name: unfloored(table, format2, T) for name, (T, _) in labelled.items()}
    scored_known = {name: unfloored(table, format2, T) for name, T in known.items()}
    T0 = labelled["uniform"][0]
    np.testing.assert_allclose(with_floor(*scored["uniform"], LOW_KEEP), table.query(T0).probability)
    out = []
    for k in args.floors:
        row: dict[str, Any] = {"robot": robot_name, "floor": k}
        for name, (_, y) in labelled.items():
            rep = set_report(with_floor(*scored[name], k), y)
            row[name] = {key: rep[key] for key in ("n_poses", "brier", "near_certain", "calibration_test")}
            row[name]["lowest_bin"] = rep["calibration"][0]
        row["false_zeros"] = {
            name: {"n_poses": int(p.size), "below": int((with_floor(p, raw, k) < FALSE_ZERO_P).sum())}
            for name, (p, raw) in scored_known.items()
        }
        out.append(row)
    return out


def rows_of(r: dict[str, Any]) -> list[list[Any]]:
    cells: list[Any] = [r["robot"], r["floor"]]
    for name in ("uniform", "region"):
        s, b, t = r[name], r[name]["lowest_bin"], r[name]["calibration_test"]
        nc = s["near_certain"]
        cells += [f"{b['mean_predicted']:.4f}/{b['observed']:.4f}", f"{t['chi2']:.0f}/{t['dof']}", s["brier"],
                  f"{nc['unreachable']}/{nc['count']}"]  # fmt: skip
    cells.append(", ".join(f"{k} {v['below']}/{v['n_poses']}" for k, v in r["false_zeros"].items()))
    return [cells]


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--robots", nargs="+", default=["panda", "baxter_left", "ur5"])
    ap.add_argument("--tables-dir", type=Path, default=ROOT / "tables")
    ap.add_argument("--floors", nargs="+", type=float, default=[0.05, 0.02, 0.01, 0.005, 0.001])
    ap.add_argument("--uniform", type=int, default=20000, help="uniform poses (half as many per grasp kind)")
    ap.add_argument("--fk", type=int, default=10000, help="FK-generated reachable poses per grasp kind")
    ap.add_argument("--seed", type=int, default=31337)
    ap.add_argument("--json", type=Path, default=default_json_path("post_floor"))
    args = ap.parse_args(argv)
    results: dict[str, Any] = {"machine": machine_info(), "args": {k: str(v) for k, v in vars(args).items()}}
    rows = []
    for name in args.robots:
        results[name] = measure(name, args)
        for r in results[name]:
            rows += rows_of(r)
    heads = ["robot", "floor"]
    for name in ("uniform", "region"):
        heads += [f"{name} lowest bin", f"{name} chi2/bins", f"{name} Brier", f"{name} P>=0.9 unreachable"]
    print_table([*heads, f"reachable poses under P {FALSE_ZERO_P}"], rows, "the post-model's floor min(P, k)")
    print(f"wrote {write_json(args.json, results)}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
