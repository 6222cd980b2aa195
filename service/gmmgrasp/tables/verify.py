"""``gmmgrasp verify-table``: every load check plus a smoke query, then the metadata and accuracy."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np

from gmmgrasp.errors import GmmGraspError, TableError
from gmmgrasp.reachability.sampling import haar_rotations
from gmmgrasp.robots import Robot, load_robot
from gmmgrasp.tables.accuracy import report_intervals
from gmmgrasp.tables.format import read_table_file
from gmmgrasp.tables.table import ReachabilityTable, load_table

CHECKS = (
    "exists",
    "readable",
    "metadata",
    "format-version",
    "arrays",
    "checksum",
    "model-hash",
    "consistency",
    "query",
)


def verify_table(path: Path | str, robot: Robot | None = None) -> tuple[ReachabilityTable, list[str]]:
    """Run every check on ``path``; returns the table and the names of the passed checks.

    Without ``robot`` the robot named in the file is loaded from the installed specs, so a table for
    a changed model fails the ``model-hash`` check. Raises ``TableError`` on the first failure.
    """
    path = Path(path)
    if robot is None:
        _, metadata = read_table_file(path)
        try:
            robot = load_robot(metadata["robot_name"])
        except GmmGraspError as exc:
            raise TableError(
                path, "model-hash", f"cannot load robot {metadata['robot_name']!r}: {exc}"
            ) from exc
    table = load_table(path, robot)
    # smoke query: random poses over the grid must give probabilities in [0, 1]
    rng = np.random.default_rng(0)
    n = 2000
    T = np.zeros((n, 4, 4))
    lo = table.grid.origin
    hi = lo + table.resolution * np.asarray(table.grid.shape)
    T[:, :3, 3] = rng.uniform(lo, hi, size=(n, 3))
    T[:, :3, :3] = haar_rotations(n, rng)
    T[:, 3, 3] = 1.0
    q = table.query(T)
    if not (np.all(np.isfinite(q.probability)) and np.all((q.probability >= 0) & (q.probability <= 1))):
        raise TableError(path, "query", "query returned probabilities outside [0, 1]")
    if not np.all(np.isfinite(q.density)) or np.any(q.density < 0):
        raise TableError(path, "query", "query returned non-finite or negative densities")
    return table, list(CHECKS)


def _fmt(v: Any) -> str:
    return f"{v:.4f}" if isinstance(v, float) else str(v)


def _ci(interval: list[float] | None) -> str:
    return f"[{interval[0]:.3f}, {interval[1]:.3f}]" if interval else "[-]"


def render_report(table: ReachabilityTable, checks: list[str]) -> str:
    """Human-readable metadata and accuracy summary."""
    m = table.metadata
    lines = [
        f"table       {table.path}",
        f"checks      {', '.join(checks)}: all passed",
        f"robot       {table.robot_name}  model {table.model_hash[:16]}",
        f"format      v{m.get('format_version')}  code {m.get('code_version')}",
        f"grid        resolution {table.resolution:g} m, shape {list(table.grid.shape)}, "
        f"{table.n_slots} non-empty voxels",
        f"model       representation {table.representation}",
    ]
    post = m.get("post_model")
    if table.post_model is not None and isinstance(post, dict):
        fit = post.get("fit") or {}
        lines.append(
            f"post-model  {post.get('trees')} trees ({post.get('nodes')} nodes), fitted on "
            f"{fit.get('fit_poses')} poses (seed stream {fit.get('fit_stream')}), map of "
            f"{post.get('map_knots')} knots on the held-out ones"
        )
    build = m.get("build", {})
    if build:
        lines.append(
            "build       "
            + ", ".join(
                f"{k}={_fmt(build[k])}"
                for k in ("samples", "seed", "max_attempts", "chunk_size")
                if k in build
            )
        )
    stats = m.get("stats", {})
    if stats:
        lines.append(
            "stats       " + ", ".join(f"{k}={_fmt(v)}" for k, v in stats.items() if not isinstance(v, dict))
        )
    acc = table.accuracy
    if acc:
        ci = report_intervals(acc)
        lines.append(
            f"accuracy    {acc['n_poses']} fresh poses, {acc['n_reachable']} reachable by the IK oracle "
            f"(base rate {_fmt(acc['base_rate'])}); [95 % Wilson intervals]"
        )
        lines.append(
            f"  P >= {acc['threshold']}: precision {_fmt(acc['precision'])} {_ci(ci.get('precision_ci95'))}, "
            f"recall {_fmt(acc['recall'])} {_ci(ci.get('recall_ci95'))}"
        )
        lines.append(
            f"  P >= {_fmt(acc['threshold_at_recall_90'])}: precision {_fmt(acc['precision_at_recall_90'])} "
            f"{_ci(ci.get('precision_at_recall_90_ci95'))} at recall {_fmt(acc['recall_at_recall_90'])} "
            f"{_ci(ci.get('recall_at_recall_90_ci95'))}"
        )
        if ci["warning"]:
            lines.append(f"  WARNING: {ci['warning']}")
        lines.append(
            f"  raw density: precision {_fmt(acc['density_precision_at_recall_90'])} at recall "
            f"{_fmt(acc['density_recall_at_recall_90'])}"
        )
        lines.append(
            f"  Brier {_fmt(acc['brier'])} (base-rate predictor {_fmt(acc['brier_base_rate'])}), "
            f"AUC {_fmt(acc['auc'])}"
        )
        split = acc.get("by_voxel_sampling")
        if split:
            lines.append(f"  by voxel sampling, at P >= {_fmt(split['threshold'])}:")
            for name, g in split["groups"].items():
                lines.append(
                    f"    {name:<20} {g['n_poses']:>5} poses, {g['n_reachable']:>5} reachable: "
                    f"precision {_fmt(g['precision_at_threshold'])}, "
                    f"recall {_fmt(g['recall_at_threshold'])}, Brier {_fmt(g['brier'])}"
                )
        lines += _regions_lines(acc.get("regions"))
        lines.append("  calibration  bin          count  predicted  observed")
        for row in acc.get("calibration", []):
            if row["count"]:
                lines.append(
                    f"               [{row['bin_lo']:.1f}, {row['bin_hi']:.1f})  {row['count']:>6}  "
                    f"{row['mean_predicted']:9.3f}  {row['observed']:8.3f}"
                )
    return "\n".join(lines)


def _z(z: Any) -> str:
    return f" ({z:.1f} SE)" if isinstance(z, int | float) else ""


def _hl(test: Any) -> str:
    """``chi2/dof (p), `` of a set's calibration test (``evaluate.calibration_test``); empty before it."""
    if not isinstance(test, dict) or not test.get("dof"):
        return ""
    return f"{test['chi2']:.1f}/{test['dof']} (p {test['p_value']:.2g}), "


def _regions_lines(reg: Any) -> list[str]:
    """The grasp-region report (``gmmgrasp.tables.evaluate.region_report``), when the table has one."""
    if not isinstance(reg, dict):
        return []
    lines = [f"  fresh sets (seed {reg.get('seed')}): precision@R90, Brier (base rate), AUC, worst bin >= 20 "
             "poses (its gap in standard errors), calibration test chi2/dof (p), unreachable among "
             "P >= 0.9"]  # fmt: skip
    sets = [("uniform", reg["uniform"]), ("grasp region", reg["grasp_region"])]
    sets += [(f"  {k} grasps", v) for k, v in reg["grasp_region"].get("by_kind", {}).items()]
    for name, g in sets:
        nc = g["near_certain"]
        lines.append(
            f"    {name:<16} {g['n_poses']:>5} poses: {_fmt(g['precision_at_recall_90'])}, "
            f"{_fmt(g['brier'])} ({_fmt(g['brier_base_rate'])}), {_fmt(g['auc'])}, "
            f"{_fmt(g['worst_bin_gap'])}{_z(g.get('worst_bin_gap_z'))}, {_hl(g.get('calibration_test'))}"
            f"{nc['unreachable']}/{nc['count']}"
        )
    for name, f in reg.get("false_zeros_fk_region", {}).items():
        lines.append(
            f"    false zeros {name:<10} {f['p_below_0.05']}/{f['n_poses']} reachable poses with P < 0.05"
        )
    return lines


def verify_command(path: Path, as_json: bool, robot_ref: str | None = None) -> int:
    """CLI body: print the report (or JSON: the metadata plus a ``verify`` block); returns the exit code.

    ``robot_ref`` is a spec name or file (the one robot lookup); default: the robot the table names,
    looked up in ``$GMMGRASP_ROBOT_SPECS_DIR`` and the shipped specs."""
    try:
        robot = load_robot(robot_ref) if robot_ref is not None else None
        table, checks = verify_table(path, robot)
    except TableError as exc:
        if as_json:
            print(
                json.dumps({"verify": {"ok": False, "file": exc.path, "check": exc.check, "error": str(exc)}})
            )
        else:
            print(f"FAILED {exc}")
        return 1
    if as_json:
        out = dict(table.metadata)
        out["verify"] = {"ok": True, "file": str(path), "checks": checks, "n_slots": table.n_slots}
        print(json.dumps(out, indent=2))
    else:
        print(render_report(table, checks))
    return 0
