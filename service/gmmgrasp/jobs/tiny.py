"""A small real table in seconds, for tests across the project (the real job, tiny settings)."""

from __future__ import annotations

from pathlib import Path

from gmmgrasp.jobs.build import build_table
from gmmgrasp.jobs.options import BuildOptions, ReportOptions, RunOptions
from gmmgrasp.reachability.gmm import GMMOptions

#: Regions (base frame, [m]) in front of each shipped arm where the tiny tables have data.
TINY_REGIONS: dict[str, tuple[float, float, float, float, float, float]] = {
    "panda": (0.25, 0.75, -0.25, 0.25, 0.0, 0.75),
    "baxter_left": (0.5, 1.0, 0.0, 0.5, 0.0, 0.5),
    "ur5": (0.0, 0.5, -0.5, 0.0, 0.0, 0.5),
}


def tiny_options(robot: str = "panda", **overrides: object) -> BuildOptions:
    """Options of a tiny build: 0.25 m voxels over ``TINY_REGIONS[robot]``, 150 samples per voxel."""
    base: dict[str, object] = {
        "robot": robot,
        "resolution": 0.25,
        "samples": 150,
        "region": TINY_REGIONS.get(robot),
        "max_attempts": 1500,
        "chunk_size": 4,
        "accuracy_poses": 400,
        "recalibration_poses": 300,
        "recalibration_region_poses": 150,
        "post_model_poses": 2000,
        "fk_prepass_samples": 20_000,
        "complement_samples": 40,
        "complement_max_attempts": 600,
        "gmm": GMMOptions(selection="bic", max_components=3),
    }
    base.update(overrides)
    return BuildOptions.model_validate(base)


def build_tiny_table(tmp_dir: Path | str, robot: str = "panda", **overrides: object) -> Path:
    """Build a tiny real table in ``tmp_dir`` (in-process, one worker); returns the ``.npz`` path.

    A few seconds on one core; the table passes ``load_table`` with every check.
    """
    tmp = Path(tmp_dir)
    out = tmp / f"{robot}_tiny.npz"
    build_table(
        tiny_options(robot, **overrides),
        out,
        RunOptions(workers=1, progress=False),
        checkpoint_dir=tmp / f"{robot}_tiny.chunks",
        command=f"build_tiny_table({str(tmp)!r}, robot={robot!r})",
    )
    return out


#: The small tables' box in front of the robot (the HTTP/Zenoh tests' workspace), [m].
SMALL_REGION: tuple[float, float, float, float, float, float] = (0.3, 0.6, -0.2, 0.2, 0.1, 0.5)


def build_small_table(
    out_dir: Path | str,
    robot: str = "panda",
    region: tuple[float, float, float, float, float, float] = SMALL_REGION,
    report: ReportOptions | None = None,
) -> Path:
    """A real table at ``<out_dir>/<robot>.npz`` (the name a tables folder needs), ~3 s on one core.

    0.1 m voxels over ``region`` ((xmin, xmax, ymin, ymax, zmin, zmax), base frame), 60 samples
    per voxel, a 100-pose accuracy report; with ``report``, its figures in ``<robot>.report/``.
    """
    out = Path(out_dir) / f"{robot}.npz"
    options = BuildOptions(
        robot=robot,
        resolution=0.1,
        samples=60,
        region=region,
        gmm=GMMOptions(selection="bic", max_components=2, domain_mc_samples=500),
        accuracy_poses=100,
        recalibration_poses=1500,
        recalibration_region_poses=500,
        post_model_poses=2000,
        fk_prepass_samples=0,
        seed=3,
    )
    build_table(options, out, RunOptions(workers=1, progress=False), report=report)
    return out
