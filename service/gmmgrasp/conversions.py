"""Conversions between wire models (``schemas``) and the domain's numpy types, in one place.

Quaternion order is (x, y, z, w) on both sides; the layout conversions themselves are delegated to
``gmmgrasp.se3`` (the one module that owns them). Errors name the offending field with a JSON
pointer into the request (``/poses/3/orientation``), so the problem body says where to look.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import numpy.typing as npt

from gmmgrasp.errors import InvalidInputError
from gmmgrasp.schemas import AngleInterval, Interval, Pose
from gmmgrasp.se3 import (
    Poses,
    make_transforms,
    matrices_to_quaternions_xyzw,
    unit_quaternions_to_matrices,
)

FloatArray = npt.NDArray[np.float64]


def pose_rows(poses: Sequence[Pose]) -> FloatArray:
    """``(N, 7)`` rows ``x, y, z, qx, qy, qz, qw`` (the one Python loop of a batch: attribute reads)."""
    rows = np.array(
        [
            (pos["x"], pos["y"], pos["z"], ori["x"], ori["y"], ori["z"], ori["w"])
            for pos, ori in ((p["position"], p["orientation"]) for p in poses)
        ],
        dtype=np.float64,
    )
    return rows.reshape(-1, 7)


def rows_to_matrices(rows: FloatArray, pointer: str) -> Poses:
    """``(N, 4, 4)`` from ``(N, 7)`` pose rows; a non-finite number or a zero quaternion raises naming
    its index. The one check of wire poses: the result is ``Poses`` (see ``gmmgrasp.se3``)."""
    if not np.all(np.isfinite(rows)):
        bad = int(np.flatnonzero(~np.all(np.isfinite(rows), axis=1))[0])
        raise InvalidInputError(f"{pointer}/{bad}: non-finite number", field=f"{pointer}/{bad}")
    # Any non-zero quaternion is a rotation (the contract's rule, which JSON Schema states exactly):
    # scaling by the largest component first keeps the norm of tiny ones (1e-300) from underflowing.
    scale = np.abs(rows[:, 3:]).max(axis=1) if rows.size else np.zeros(0)
    zero = np.flatnonzero(scale == 0.0)
    if zero.size:
        where = f"{pointer}/{int(zero[0])}/orientation"
        raise InvalidInputError(
            f"{where}: zero quaternion (x, y, z, w); it must have a non-zero norm", field=where
        )
    q = rows[:, 3:] / scale[:, None]
    R = unit_quaternions_to_matrices(q / np.linalg.norm(q, axis=1)[:, None])
    return Poses(make_transforms(R, rows[:, :3]))  # finite, unit quaternions: proper rotations


def wire_poses_to_matrices(poses: Sequence[Pose], pointer: str = "/poses") -> FloatArray:
    """``T`` ``(N, 4, 4)`` from wire poses (quaternions normalised)."""
    return rows_to_matrices(pose_rows(poses), pointer)


def pose_to_matrix(pose: Pose, pointer: str = "/pose") -> FloatArray:
    """``T`` ``(4, 4)`` from one wire pose; errors point at ``pointer``."""
    try:
        return rows_to_matrices(pose_rows([pose]), pointer)[0]
    except InvalidInputError as exc:
        # The batch pointer ends in "/0"; a single pose has no index.
        msg = str(exc).replace(f"{pointer}/0", pointer)
        field = (exc.field or pointer).replace(f"{pointer}/0", pointer)
        raise InvalidInputError(msg, field=field) from None


def matrices_to_wire_poses(T: FloatArray) -> list[Pose]:
    """Wire poses from ``(N, 4, 4)`` rigid transforms (quaternion with ``w >= 0``)."""
    q = matrices_to_quaternions_xyzw(T[:, :3, :3])
    p = T[:, :3, 3]
    return [
        {
            "position": {"x": pi[0], "y": pi[1], "z": pi[2]},
            "orientation": {"x": qi[0], "y": qi[1], "z": qi[2], "w": qi[3]},
        }
        for pi, qi in zip(p.tolist(), q.tolist(), strict=True)
    ]


def matrix_to_wire_pose(T: FloatArray) -> Pose:
    """A wire pose from one ``(4, 4)`` rigid transform."""
    return matrices_to_wire_poses(T[None])[0]


def joint_vector(values: Sequence[float] | None, dof: int, pointer: str) -> FloatArray | None:
    """A ``(dof,)`` joint vector, or None; a wrong length raises naming ``pointer``."""
    if values is None:
        return None
    q = np.asarray(values, dtype=np.float64)
    if q.shape != (dof,):
        raise InvalidInputError(f"{pointer}: expected {dof} joint values, got {q.size}", field=pointer)
    return q


def check_interval(interval: Interval | AngleInterval, pointer: str) -> None:
    """Raise unless ``lower <= upper``."""
    if interval.lower > interval.upper:
        raise InvalidInputError(
            f"{pointer}: lower {interval.lower:g} > upper {interval.upper:g}", field=pointer
        )
