"""The grasp-side domain calls the HTTP and Zenoh adapters make: reachability of poses, grasp sampling.

Pure domain: numpy arrays and domain types in, domain types out; the adapters convert wire models
(``schemas.py``) to these arguments and map ``GmmGraspError`` subclasses to problems.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from pydantic import BaseModel, ConfigDict, Field

from gmmgrasp.errors import InvalidInputError, LimitExceededError, TableError
from gmmgrasp.grasps._kernels import check_poses_kernel
from gmmgrasp.grasps.samplers import (
    SAMPLERS,
    GraspSamples,
    SamplerName,
    SamplerOptions,
    sample_gmm,
    sample_paper,
    sample_uniform,
)
from gmmgrasp.grasps.templates import Box, Cylinder, ObjectTemplate, TemplateOptions, template_tsr_set
from gmmgrasp.grasps.tsr import TSR, TSRSet
from gmmgrasp.robots.model import Robot
from gmmgrasp.se3 import ORTHONORMAL_TOLERANCE, FloatArray, Poses
from gmmgrasp.tables.table import ReachabilityQuery, ReachabilityTable


class GraspLimits(BaseModel):
    """Request bounds of the domain calls (the service passes its configured ``Limits``)."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    max_poses_per_request: int = Field(default=10000, ge=1, description="poses per reachability call")
    max_grasps: int = Field(default=1000, ge=1, description="grasps per sampling call")
    max_tsrs: int = Field(default=64, ge=1, description="TSRs per sampling call")


def _check_poses(T: object, name: str) -> FloatArray:
    """``(N, 4, 4)`` finite poses with proper rotation blocks and a (0, 0, 0, 1) last row."""
    try:
        mat = np.asarray(T, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise InvalidInputError(f"{name}: not a numeric array ({exc})", field=name) from exc
    if mat.shape == (4, 4):
        mat = mat[None]
    if mat.ndim != 3 or mat.shape[1:] != (4, 4):
        raise InvalidInputError(f"{name}: expected shape (N, 4, 4), got {mat.shape}", field=name)
    mat = np.ascontiguousarray(mat)
    # one compiled pass (finite, orthonormal, det > 0, last row) instead of se3.validate_transforms'
    # dozen numpy calls: a single-pose reachability query should cost microseconds, not tens of them
    i, code, err, det = check_poses_kernel(mat, ORTHONORMAL_TOLERANCE)
    if code == 1:
        raise InvalidInputError(f"{name}: pose {i} contains NaN or infinite values", field=name)
    if code == 2:
        raise InvalidInputError(
            f"{name}: pose {i} has a rotation block that is not a rotation "
            f"(|R^T R - I| = {err:.2e}, det = {det:.4f})",
            field=name,
        )
    if code == 3:
        raise InvalidInputError(
            f"{name}: pose {i}: last row of a homogeneous transform must be (0, 0, 0, 1)", field=name
        )
    return mat


def _check_table(robot: Robot, table: ReachabilityTable) -> None:
    if table.robot_name != robot.name or table.model_hash != robot.model_hash:
        raise TableError(
            table.path or "<memory>",
            "model-hash",
            f"table is for {table.robot_name!r} (model {table.model_hash[:12]}), "
            f"not {robot.name!r} (model {robot.model_hash[:12]})",
        )


def reachability(
    table: ReachabilityTable, T_base_tcp: object, limits: GraspLimits | None = None
) -> ReachabilityQuery:
    """Reachability of poses ``T_base_tcp`` ``(N, 4, 4)`` or ``(4, 4)`` in the robot's base frame.

    Validates (shape, finite, proper rotations, at most ``limits.max_poses_per_request``), then
    ``table.query_poses``:
    calibrated probability, raw density, in-workspace flag and voxel per pose.
    """
    lim = limits or GraspLimits()
    T = _check_poses(T_base_tcp, "T_base_tcp")
    if T.shape[0] > lim.max_poses_per_request:
        raise LimitExceededError("max_poses_per_request", lim.max_poses_per_request, T.shape[0])
    return table.query_poses(Poses(T))


def resolve_tsr_set(
    grasps_from: TSRSet | ObjectTemplate | Sequence[TSR],
    robot: Robot,
    template_options: TemplateOptions | None = None,
) -> TSRSet:
    """A TSR set from a set, a list of TSRs, or an object template (with the robot's gripper)."""
    if isinstance(grasps_from, TSRSet):
        return grasps_from
    if isinstance(grasps_from, Cylinder | Box):
        return template_tsr_set(grasps_from, robot.spec.gripper, template_options)
    if isinstance(grasps_from, Sequence) and not isinstance(grasps_from, str | bytes):
        return TSRSet.from_tsrs(list(grasps_from))
    raise InvalidInputError(
        "grasps must come from a TSRSet, a list of TSRs or an object template, "
        f"got {type(grasps_from).__name__}",
        field="tsrs",
    )


def sample_grasps(
    robot: Robot,
    table: ReachabilityTable,
    T_base_object: object,
    grasps_from: TSRSet | ObjectTemplate | Sequence[TSR],
    n: int,
    sampler: SamplerName = "gmm",
    seed: int | None = None,
    options: SamplerOptions | None = None,
    template_options: TemplateOptions | None = None,
    limits: GraspLimits | None = None,
) -> GraspSamples:
    """``n`` grasps for an object at ``T_base_object`` ``(4, 4)`` (base frame, [m]).

    ``grasps_from`` is a ``TSRSet`` / list of ``TSR`` (``T0_w`` in the object frame) or a ``Cylinder`` /
    ``Box`` template (TSRs from ``robot.spec.gripper``). ``sampler`` is ``"gmm"`` (default), ``"uniform"``
    or ``"paper"``; ``seed`` makes the draw deterministic (None: fresh entropy). Poses come back in the
    base frame with their calibrated probability (``GraspSamples``); ``gmm`` orders them by probability.
    """
    lim = limits or GraspLimits()
    if sampler not in SAMPLERS:
        raise InvalidInputError(f"unknown sampler {sampler!r}; valid: {', '.join(SAMPLERS)}", field="sampler")
    if isinstance(n, bool) or not isinstance(n, int | np.integer) or n < 1:
        raise InvalidInputError(f"number of grasps must be an integer >= 1, got {n!r}", field="n")
    if n > lim.max_grasps:
        raise LimitExceededError("max_grasps", lim.max_grasps, int(n))
    if isinstance(grasps_from, Sequence) and len(grasps_from) > lim.max_tsrs:
        raise LimitExceededError("max_tsrs", lim.max_tsrs, len(grasps_from))
    if isinstance(grasps_from, TSRSet) and len(grasps_from) > lim.max_tsrs:
        raise LimitExceededError("max_tsrs", lim.max_tsrs, len(grasps_from))
    _check_table(robot, table)
    T_obj = _check_poses(T_base_object, "T_base_object")
    if T_obj.shape[0] != 1:
        raise InvalidInputError("T_base_object must be a single (4, 4) pose", field="T_base_object")
    tsr_set = resolve_tsr_set(grasps_from, robot, template_options)
    rng = np.random.default_rng(seed)
    if sampler == "uniform":
        return sample_uniform(tsr_set, T_obj[0], int(n), table, rng)
    if sampler == "paper":
        return sample_paper(tsr_set, T_obj[0], int(n), table, rng, options)
    return sample_gmm(tsr_set, T_obj[0], int(n), table, rng, options)
