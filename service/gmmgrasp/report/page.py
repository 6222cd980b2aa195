"""``write_report``: a table's figures (PNG) and one static HTML page linking them, plus report.json.

The fresh evaluation sets are labelled by the IK oracle of the table's own accuracy report (its
options are in the table metadata): a **uniform** set (a voxel uniform among the sampled ones, a
position uniform in it, a Haar-uniform orientation, as the build's report) and a **grasp-region** set
(uniform TSR grasps of the paper's can at the named positions), so the curves show how the table does
where grasps are actually asked for.
"""

from __future__ import annotations

import html
import json
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from gmmgrasp.grasps import Cylinder, sample_grasps
from gmmgrasp.kinematics import IKOptions, kinematics_for
from gmmgrasp.reachability.sampling import random_poses_in_boxes
from gmmgrasp.registry import load_robot_table
from gmmgrasp.report import figures
from gmmgrasp.report.figures import FloatArray, LabelledSet
from gmmgrasp.robots import Robot, load_robot
from gmmgrasp.tables import ReachabilityTable

#: The paper's can, [m].
CAN = Cylinder(radius=0.033, height=0.115)

#: Can centroids in the base frame, [m]: the named positions of bench/paper.py (paper Table 1), each
#: towards the edge of the arm's workspace in its direction, and ``center``, its control.
CAN_POSITIONS: dict[str, dict[str, tuple[float, float, float]]] = {
    "panda": {
        "near": (0.30, 0.0, -0.28),
        "far": (0.80, 0.0, 0.10),
        "left": (0.45, 0.68, 0.10),
        "right": (0.45, -0.68, 0.10),
        "high": (0.45, 0.0, 0.92),
        "center": (0.45, 0.0, 0.10),
    },
    "baxter_left": {
        "near": (0.60, 0.45, 0.0),
        "far": (0.90, 0.45, 0.0),
        "left": (0.75, 0.80, 0.0),
        "right": (0.75, 0.10, 0.0),
        "high": (0.75, 0.45, 0.40),
        "center": (0.20, 0.45, 0.0),
    },
}


@dataclass(frozen=True)
class ReportSummary:
    """What ``write_report`` wrote: the page, the figures and the numbers (also in report.json)."""

    index: Path
    figures: dict[str, Path]
    numbers: dict[str, Any]


def can_positions(robot: Robot, table: ReachabilityTable) -> dict[str, FloatArray]:
    """The paper's named positions for its robots; for any other, the centroid of the voxels with
    r_v > 0.5 and four offsets of a quarter of their spread around it."""
    named = CAN_POSITIONS.get(robot.name)
    if named is not None:
        return {k: np.asarray(p, dtype=np.float64) for k, p in named.items()}
    good = table.slot_voxel[table.slot_r > 0.5]
    if good.size == 0:
        good = table.slot_voxel
    c = table.grid.center(good)
    mid = c.mean(axis=0)
    spread = 0.25 * (c.max(axis=0) - c.min(axis=0))
    offsets = {
        "center": (0, 0, 0),
        "far": (1, 0, 0),
        "left": (0, 1, 0),
        "right": (0, -1, 0),
        "high": (0, 0, 1),
    }
    return {k: mid + spread * np.asarray(o, dtype=np.float64) for k, o in offsets.items()}


def _object_pose(p: FloatArray) -> FloatArray:
    T = np.eye(4)
    T[:3, 3] = p
    return T


def _oracle(table: ReachabilityTable) -> IKOptions:
    acc = table.accuracy or {}
    oracle = acc.get("oracle") if isinstance(acc.get("oracle"), dict) else {}
    stored = oracle.get("ik") if isinstance(oracle, dict) else None
    return IKOptions(**stored) if isinstance(stored, dict) else IKOptions.planning(max_restarts=40)


def write_report(
    robot_name: str,
    out: Path,
    tables_dir: Path,
    *,
    poses: int = 3000,
    grasps_per_position: int = 200,
    seed: int = 0,
) -> ReportSummary:
    """Write ``out/index.html``, its PNG figures and ``out/report.json`` for the table
    ``tables_dir/<robot_name>.npz``; ``poses`` fresh uniform poses and ``grasps_per_position`` uniform
    grasps per can position are labelled by the IK oracle for the curves (a few seconds each)."""
    robot = load_robot(robot_name)
    table_path = tables_dir / f"{robot.name}.npz"
    table = load_robot_table(robot, table_path)
    return write_table_report(
        robot, table, table_path, out, poses=poses, grasps_per_position=grasps_per_position, seed=seed
    )


def write_table_report(
    robot: Robot,
    table: ReachabilityTable,
    table_path: Path,
    out: Path,
    *,
    poses: int = 3000,
    grasps_per_position: int = 200,
    seed: int = 0,
) -> ReportSummary:
    """``write_report`` of a table already loaded (``build-table`` draws the one it just wrote)."""
    t0 = time.perf_counter()
    kin = kinematics_for(robot)
    rng = np.random.default_rng(seed)
    out.mkdir(parents=True, exist_ok=True)
    oracle = _oracle(table)

    sampled = np.flatnonzero(table.voxel_attempts > 0)
    T_uniform = random_poses_in_boxes(
        table.grid.lower_corner(rng.choice(sampled, size=poses)), table.resolution, rng
    )
    y_uniform = kin.ik_batch(T_uniform, options=oracle, rng=int(rng.integers(2**62))).success
    positions = can_positions(robot, table)
    region_T = []
    gmm_grasps: dict[str, tuple[FloatArray, FloatArray]] = {}
    for k, (label, p) in enumerate(positions.items()):
        T_obj = _object_pose(p)
        uniform = sample_grasps(
            robot, table, T_obj, CAN, grasps_per_position, sampler="uniform", seed=seed + k
        )
        region_T.append(uniform.T_base_tcp)
        best = sample_grasps(robot, table, T_obj, CAN, 40, sampler="gmm", seed=seed + k)
        gmm_grasps[label] = (best.T_base_tcp, best.probability)
    T_region = np.concatenate(region_T)
    y_region = kin.ik_batch(T_region, options=oracle, rng=int(rng.integers(2**62))).success
    sets = [
        LabelledSet("uniform", table.query(T_uniform).probability, y_uniform),
        LabelledSet("grasp region", table.query(T_region).probability, y_region),
    ]

    figs: dict[str, Path] = {}
    figs["reachability_slices"] = figures.reachability_slices(table, out / "reachability_slices.png")
    figs["probability_slices"] = figures.probability_slices(table, out / "probability_slices.png")
    figs["accuracy"], curve_numbers = figures.accuracy_curves(table, sets, out / "accuracy.png")
    figs["voxel_samples"] = figures.voxel_samples(table, out / "voxel_samples.png")
    figs["grasps"] = figures.grasps_figure(robot.name, positions, gmm_grasps, out / "grasps.png")

    acc = table.accuracy or {}
    numbers: dict[str, Any] = {
        "robot": robot.name,
        "table": str(table_path),
        "representation": table.representation,
        "resolution": table.resolution,
        "nonempty_voxels": table.n_slots,
        "sampled_voxels": int(sampled.size),
        "build_report": {k: acc.get(k) for k in ("n_poses", "auc", "brier", "precision_at_recall_90")},
        "fresh": curve_numbers["sets"],
        "grasps_best_probability": {
            k: float(v[1].max()) if v[1].size else None for k, v in gmm_grasps.items()
        },
        "positions": {k: [float(x) for x in p] for k, p in positions.items()},
        "seed": seed,
        "seconds": round(time.perf_counter() - t0, 2),
    }
    (out / "report.json").write_text(json.dumps(numbers, indent=2) + "\n")
    index = out / "index.html"
    index.write_text(_page(numbers, figs))
    return ReportSummary(index=index, figures=figs, numbers=numbers)


CAPTIONS = {
    "reachability_slices": "Reachable fraction r_v of each voxel (IK successes / attempts over Haar-uniform "
    "orientations) in horizontal slices of the base frame. White: not sampled, or no reachable pose.",
    "probability_slices": "Calibrated P(reachable) at each voxel centre for a TCP pointing straight down "
    "(quaternion (1, 0, 0, 0)), the same slices.",
    "accuracy": "Left: reliability of the calibrated probability (the build's accuracy report before and "
    "after its isotonic recalibration, and the two fresh sets). Right: precision/recall of the "
    "classifier P >= t on the fresh sets, labelled by the table's IK oracle.",
    "voxel_samples": "IK attempts and reachable samples per sampled voxel, with the build's attempt cap "
    "and target sample count; right: attempts in a middle slice.",
    "grasps": "The 40 most probable grasps (gmm sampler) of the paper's can at each named position, "
    "coloured by their probability; strokes run back along each TCP's approach axis.",
}


def _page(numbers: dict[str, Any], figs: dict[str, Path]) -> str:
    def row(k: str, v: Any) -> str:
        return f"<tr><th>{html.escape(k)}</th><td>{html.escape(json.dumps(v))}</td></tr>"

    rows = "".join(row(k, v) for k, v in numbers.items() if k not in ("positions",))
    body = "".join(
        f'<figure><img src="{p.name}" alt="{html.escape(k)}"><figcaption>{html.escape(CAPTIONS[k])}'
        "</figcaption></figure>"
        for k, p in figs.items()
    )
    title = f"gmmgrasp report: {html.escape(str(numbers['robot']))}"
    return f"""<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>{title}</title>
<style>body{{font:14px system-ui,sans-serif;max-width:1300px;margin:1em auto;color:#1d2330}}
table{{border-collapse:collapse}}th,td{{border:1px solid #ccd;padding:2px 8px;text-align:left;font-size:13px}}
img{{max-width:100%}}figure{{margin:1.5em 0}}figcaption{{color:#4a5568}}</style></head>
<body><h1>{title}</h1><table>{rows}</table>{body}</body></html>
"""
