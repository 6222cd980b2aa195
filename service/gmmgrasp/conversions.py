"""Conversions between wire models (``schemas``) and the domain's numpy types, in one place.

Quaternion order is (x, y, z, w) on both sides; the layout conversions themselves are delegated to
``gmmgrasp.se3`` (the one module that owns them). Errors name the offending field with a JSON
pointer into the request (``/poses/3/orientation``), so the problem body says where to look.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import NoReturn

import numpy as np
import numpy.typing as npt

from gmmgrasp.errors import InvalidInputError
from gmmgrasp.schemas import AngleInterval, Interval, Pose
from gmmgrasp.se3 import (
    Poses,
    make_transforms,
    matrices_to_quaternions_xyzw,
    unit_quaternion_to_matrix,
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


#: Up to this many poses ``rows_to_matrices`` works pose by pose in Python floats: numpy's calls (~1 us
#: each, about twenty) cost more than the arithmetic of a few poses. Both ways do the same floating-point
#: operations in the same order, so a pose gets the same bits alone as in any batch.
SCALAR_POSES = 16


def rows_to_matrices(rows: FloatArray, pointer: str) -> Poses:
    """``(N, 4, 4)`` from ``(N, 7)`` pose rows; a non-finite number or a zero quaternion raises naming
    its index. The one check of wire poses: the result is ``Poses`` (see ``gmmgrasp.se3``)."""
    if rows.shape[0] <= SCALAR_POSES:
        return few_rows_to_matrices(rows.tolist(), pointer)
    finite = np.isfinite(rows)
    if not finite.all():
        _non_finite(int(np.flatnonzero(~finite.all(axis=1))[0]), pointer)
    # Any non-zero quaternion is a rotation (the contract's rule, which JSON Schema states exactly):
    # scaling by the largest component first keeps the norm of tiny ones (1e-300) from underflowing.
    scale = np.abs(rows[:, 3:]).max(axis=1)
    if not scale.all():
        _zero_quaternion(int(np.flatnonzero(scale == 0.0)[0]), pointer)
    q = rows[:, 3:] / scale[:, None]
    x, y, z, w = q[:, 0], q[:, 1], q[:, 2], q[:, 3]
    norm = np.sqrt(x * x + y * y + z * z + w * w)
    R = unit_quaternions_to_matrices(q / norm[:, None])
    return Poses(make_transforms(R, rows[:, :3]))  # finite, unit quaternions: proper rotations


def few_rows_to_matrices(rows: list[list[float]], pointer: str) -> Poses:
    """``rows_to_matrices`` of a few rows (up to ``SCALAR_POSES``) as lists of Python floats, pose by pose
    (the same checks in the same order, the same bits)."""
    for i, row in enumerate(rows):
        if not all(map(math.isfinite, row)):
            _non_finite(i, pointer)
    out = []
    for i, (px, py, pz, qx, qy, qz, qw) in enumerate(rows):
        scale = max(abs(qx), abs(qy), abs(qz), abs(qw))
        if scale == 0.0:
            _zero_quaternion(i, pointer)
        x, y, z, w = qx / scale, qy / scale, qz / scale, qw / scale
        norm = math.sqrt(x * x + y * y + z * z + w * w)
        r = unit_quaternion_to_matrix(x / norm, y / norm, z / norm, w / norm)
        out.append((*r[0:3], px, *r[3:6], py, *r[6:9], pz, 0.0, 0.0, 0.0, 1.0))
    return Poses(np.array(out, dtype=np.float64).reshape(-1, 4, 4))


def _non_finite(index: int, pointer: str) -> NoReturn:
    raise InvalidInputError(f"{pointer}/{index}: non-finite number", field=f"{pointer}/{index}")


def _zero_quaternion(index: int, pointer: str) -> NoReturn:
    where = f"{pointer}/{index}/orientation"
    raise InvalidInputError(
        f"{where}: zero quaternion (x, y, z, w); it must have a non-zero norm", field=where
    )


def wire_poses_to_matrices(poses: Sequence[Pose], pointer: str = "/poses") -> Poses:
    """``T`` ``(N, 4, 4)`` from wire poses (quaternions normalised): ``rows_to_matrices`` of their rows."""
    if len(poses) <= SCALAR_POSES:  # pose by pose: no array of rows
        rows = [
            [pos["x"], pos["y"], pos["z"], ori["x"], ori["y"], ori["z"], ori["w"]]
            for pos, ori in ((p["position"], p["orientation"]) for p in poses)
        ]
        return few_rows_to_matrices(rows, pointer)
    return rows_to_matrices(pose_rows(poses), pointer)


def pose_to_matrix(pose: Pose, pointer: str = "/pose") -> FloatArray:
    """``T`` ``(4, 4)`` from one wire pose; errors point at ``pointer``."""
    try:
        return wire_poses_to_matrices([pose], pointer)[0]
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
