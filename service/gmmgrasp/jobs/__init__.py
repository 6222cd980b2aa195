"""Table-build worker job: voxel planning, chunks, checkpoints, local pool and Ray backends."""

from gmmgrasp.jobs.build import BuildError, BuildPlan, BuildSummary, build_table, plan_build
from gmmgrasp.jobs.chunk import ChunkTask, run_chunk
from gmmgrasp.jobs.options import DEFAULT_REPRESENTATION, BuildOptions, RunOptions

__all__ = [
    "DEFAULT_REPRESENTATION",
    "BuildError",
    "BuildOptions",
    "BuildPlan",
    "BuildSummary",
    "ChunkTask",
    "RunOptions",
    "build_table",
    "plan_build",
    "run_chunk",
]
