"""Options of a table build (what the table depends on) and of how it runs (what it does not)."""

from __future__ import annotations

import hashlib
import json
from typing import Annotated

from pydantic import BaseModel, ConfigDict, Field, field_validator

from gmmgrasp.kinematics import IKOptions
from gmmgrasp.reachability.gmm import GMMOptions
from gmmgrasp.reachability.representations import REPRESENTATIONS

#: The representation with the best held-out log-likelihood on SO(3) in the comparison
#: (bench/table.py --compare: 30 panda voxels x 1000 samples, bench/results/table_compare.json);
#: rotvec was within noise of it on precision at 90 % recall and Brier, euler and quaternion behind.
DEFAULT_REPRESENTATION = "tangent"

Region = tuple[float, float, float, float, float, float]


def _build_ik() -> IKOptions:
    # 4 restarts / 250 iterations: ~16k attempts/s per core on the panda, and it misses ~5 % of the
    # poses the thorough oracle solves (measured in every table's accuracy report, ``ik_bias``)
    return IKOptions.table_build(max_restarts=4, max_total_iterations=250, max_iterations=50)


def _oracle_ik() -> IKOptions:
    return IKOptions.planning()


#: Options that shape no chunk (the calibration and the reports after assembly): not in the hash.
_NOT_IN_CHUNKS = {
    "accuracy_poses",
    "oracle_ik",
    "recalibration_poses",
    "recalibration_region_poses",
    "post_model_poses",
}


class BuildOptions(BaseModel):
    """Everything the table's content depends on; its hash keys the checkpoints.

    Two builds with equal options (and robot model) produce tables with identical arrays, whatever
    the backend, worker count or interruptions.
    """

    model_config = ConfigDict(extra="forbid", frozen=True)

    robot: str = Field(description="robot spec name or spec file path")
    resolution: float = Field(0.05, gt=0.0, le=1.0, description="voxel edge, in [m]")
    samples: int = Field(1000, ge=1, description="target reachable orientations per voxel")
    representation: str = Field(DEFAULT_REPRESENTATION, description="rotation representation of the GMMs")
    max_attempts: int = Field(
        5000, ge=1, description="cap on IK attempts per voxel (voxels with r_v < samples / cap stop here)"
    )
    probe_attempts: int = Field(
        64, ge=1, description="first batch per voxel; zero successes in it marks the voxel empty"
    )
    complement_threshold: float = Field(
        0.5,
        ge=0.0,
        le=1.0,
        description="voxels with r_v above this get a mixture of their unreachable orientations too",
    )
    complement_samples: int = Field(
        100, ge=0, description="target unreachable orientations per mostly reachable voxel"
    )
    complement_max_attempts: int = Field(
        2500, ge=1, description="attempt cap while collecting unreachable orientations"
    )
    max_batch: int = Field(4096, ge=16, description="largest IK batch per voxel and round")
    region: Region | None = Field(
        None, description="(xmin, xmax, ymin, ymax, zmin, zmax) in [m], base frame; None: the whole reach"
    )
    seed: int = Field(0, ge=0, description="root seed; voxel v draws from SeedSequence(seed, (0, v))")
    chunk_size: int = Field(16, ge=1, description="voxels per chunk (the unit of work and of checkpoints)")
    fk_prepass_samples: int = Field(
        300_000, ge=0, description="random configurations whose FK marks the candidate voxels (0: off)"
    )
    fk_prepass_dilation: int = Field(
        1, ge=0, description="candidate voxels grow by this many voxels around every FK hit"
    )
    ik: IKOptions = Field(default_factory=_build_ik, description="IK used to label the build's samples")
    wrist_rejection: bool = Field(
        False,
        description="label poses whose wrist point lies beyond the arm's reach unreachable without IK "
        "(a sound test, reachability.prefilter: no label changes, but the IK streams of the other poses "
        "do, so it is a different table)",
    )
    gmm: GMMOptions = Field(default_factory=GMMOptions)
    accuracy_poses: int = Field(5000, ge=0, description="fresh random poses of the accuracy report")
    recalibration_poses: int = Field(
        10_000,
        ge=0,
        description="fresh uniform oracle-labelled poses (not a report's) fitting the format-2 calibration "
        "(0: none)",
    )
    recalibration_region_poses: int = Field(
        5000, ge=0, description="fresh grasp-region fit poses per grasp kind (top, side), next to the uniform"
    )
    post_model_poses: int | None = Field(
        None,
        ge=0,
        description="fresh uniform oracle-labelled poses (plus half as many top and side grasps each) "
        "fitting the post-model after the maps (tables.postmodel; None: 16 per voxel with a model, at most "
        "400,000, none below 1000; 0: none, a format-2 table)",
    )
    oracle_ik: IKOptions = Field(default_factory=_oracle_ik, description="IK oracle of the accuracy report")

    @field_validator("representation")
    @classmethod
    def _known_representation(cls, v: str) -> str:
        if v not in REPRESENTATIONS:
            raise ValueError(f"unknown representation {v!r}; valid: {', '.join(REPRESENTATIONS)}")
        return v

    def content_hash(self, model_hash: str) -> str:
        """sha256 of the options that shape the chunks, plus the robot model hash."""
        payload = self.model_dump(mode="json", exclude=_NOT_IN_CHUNKS)
        if not payload["wrist_rejection"]:
            del payload["wrist_rejection"]  # builds without it keep the hashes they had before it existed
        text = json.dumps({"options": payload, "model_hash": model_hash, "chunk_format": 1}, sort_keys=True)
        return hashlib.sha256(text.encode()).hexdigest()


class RunOptions(BaseModel):
    """How a build runs; none of it changes the table."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    workers: Annotated[int, Field(ge=1)] = Field(default=2, description="local worker processes")
    ray_address: str | None = Field(
        None, description="Ray cluster address ('auto', 'host:port', 'ray://...', or 'local' to start one)"
    )
    progress: bool = Field(True, description="show a progress bar")
    fresh: bool = Field(False, description="discard existing checkpoints instead of resuming")


class ReportOptions(BaseModel):
    """The report ``build-table`` draws next to the table it built (``gmmgrasp report``'s settings)."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    poses: int = Field(3000, ge=1, description="fresh uniform poses labelled by the IK oracle for the curves")
    grasps_per_position: int = Field(200, ge=1, description="uniform can grasps per named position")
    seed: int = Field(0, ge=0, description="seed of the fresh poses and grasps")
