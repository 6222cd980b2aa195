"""``gmmgrasp build-table``: parse the CLI values into build options and run the job."""

from __future__ import annotations

import shlex
import sys
from pathlib import Path

from pydantic import ValidationError

from gmmgrasp.errors import GmmGraspError
from gmmgrasp.jobs.build import BuildSummary, build_table
from gmmgrasp.jobs.options import BuildOptions, ReportOptions, RunOptions
from gmmgrasp.kinematics import IKOptions
from gmmgrasp.reachability.gmm import GMMOptions
from gmmgrasp.tables.accuracy import report_intervals


def parse_region(text: str | None) -> tuple[float, float, float, float, float, float] | None:
    """``"xmin,xmax,ymin,ymax,zmin,zmax"`` in [m] -> tuple (None for None/empty)."""
    if not text:
        return None
    parts = [p for p in text.replace(" ", ",").split(",") if p]
    if len(parts) != 6:
        raise ValueError(f"--region needs 6 numbers xmin,xmax,ymin,ymax,zmin,zmax, got {text!r}")
    v = [float(p) for p in parts]
    return (v[0], v[1], v[2], v[3], v[4], v[5])


def build_command(
    *,
    robot: str,
    resolution: float,
    samples: int,
    representation: str,
    out: Path,
    workers: int,
    ray_address: str | None,
    region: str | None,
    seed: int,
    max_attempts: int,
    chunk_size: int,
    selection: str,
    max_components: int,
    accuracy_poses: int,
    checkpoint_dir: Path | None,
    fresh: bool,
    progress: bool,
    ik_restarts: int = 4,
    ik_iterations: int = 250,
    wrist_rejection: bool = False,
    post_model_poses: int | None = None,
    report: bool = True,
    report_poses: int = 3000,
    report_grasps: int = 200,
) -> int:
    """Run a build; returns the process exit code (0 ok, 2 bad options, 1 build failure)."""
    try:
        gmm = GMMOptions.model_validate({"selection": selection, "max_components": max_components})
        options = BuildOptions(
            robot=robot,
            resolution=resolution,
            samples=samples,
            representation=representation,
            region=parse_region(region),
            seed=seed,
            max_attempts=max_attempts,
            chunk_size=chunk_size,
            gmm=gmm,
            accuracy_poses=accuracy_poses,
            ik=IKOptions.table_build(
                max_restarts=ik_restarts,
                max_total_iterations=ik_iterations,
                max_iterations=min(50, ik_iterations),
            ),
            wrist_rejection=wrist_rejection,
            post_model_poses=post_model_poses,
        )
        run = RunOptions(workers=workers, ray_address=ray_address, progress=progress, fresh=fresh)
        wanted = ReportOptions(poses=report_poses, grasps_per_position=report_grasps, seed=seed)
        drawn = wanted if report else None
    except (ValidationError, ValueError) as exc:
        print(f"error: bad build options: {exc}", file=sys.stderr)
        return 2
    try:
        summary = build_table(
            options,
            out,
            run,
            checkpoint_dir,
            command=shlex.join(["gmmgrasp", *sys.argv[1:]]),
            report=drawn,
        )
    except GmmGraspError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 1
    _print_summary(summary, out)
    return 0


def _print_summary(summary: BuildSummary, out: Path) -> None:
    """What was written, and the table's accuracy with its 95 % intervals."""
    meta = summary.metadata
    acc = meta.get("accuracy") or {}
    stats = meta["stats"]
    print(
        f"wrote {out} ({out.stat().st_size / 1e6:.2f} MB): {stats['voxels_nonempty']} non-empty voxels, "
        f"{stats['ik_attempts']} IK attempts, {summary.chunks_computed} chunks computed, "
        f"{summary.chunks_resumed} resumed, {summary.wall_seconds:.1f} s"
    )
    if acc:
        ci = report_intervals(acc)
        p_ci, r_ci = ci.get("precision_at_recall_90_ci95"), ci.get("recall_at_recall_90_ci95")
        print(
            f"accuracy on {acc['n_poses']} fresh poses ({acc['n_reachable']} reachable): precision "
            f"{acc['precision_at_recall_90']:.3f} {_interval(p_ci)} at recall "
            f"{acc['recall_at_recall_90']:.3f} {_interval(r_ci)} (95 % intervals), Brier {acc['brier']:.4f}"
        )
        if ci["warning"]:
            print(f"warning: {ci['warning']}")
    if summary.report is not None:
        print(f"report: {summary.report}")


def _interval(ci: list[float] | None) -> str:
    return f"[{ci[0]:.3f}, {ci[1]:.3f}]" if ci else "[-]"
