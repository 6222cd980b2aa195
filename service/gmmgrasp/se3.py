"""SE(3) and quaternion conventions: the one module that converts between layouts.

Layouts used across the package:

* quaternion: ``(x, y, z, w)``, scalar last (ROS ``geometry_msgs/Quaternion`` and scipy's default);
* batch of poses: homogeneous matrices ``T`` of shape ``(N, 4, 4)``, ``T[:, :3, :3]`` the rotation and
  ``T[:, :3, 3]`` the translation in [m]; a name such as ``T_base_tcp`` reads "pose of the TCP frame
  expressed in the base frame" (it maps TCP coordinates to base coordinates);
* pinocchio: ``pin.SE3`` inside kinematics only. ``pin.Quaternion(w, x, y, z)`` takes the scalar
  first in its constructor but stores ``coeffs()`` as ``(x, y, z, w)``; we never build one by
  hand, we go through rotation matrices.
"""

from __future__ import annotations

from typing import NewType

import numpy as np
import numpy.typing as npt
from scipy.spatial.transform import Rotation

from gmmgrasp.errors import InvalidInputError

FloatArray = npt.NDArray[np.float64]

#: ``(N, 4, 4)`` float64 C-contiguous rigid transforms checked once, where they entered the service:
#: finite, proper rotation blocks, last row ``(0, 0, 0, 1)``. Made by ``checked_poses`` (any array) or
#: ``conversions.rows_to_matrices`` (wire poses: finite rows, normalised quaternions); functions that
#: take ``Poses`` do not check them again (``ReachabilityTable.query_poses``).
Poses = NewType("Poses", FloatArray)

#: A rotation matrix whose columns deviate from orthonormal by more than this is rejected.
ORTHONORMAL_TOLERANCE = 1e-6
_MIN_QUAT_NORM = 1e-9
_LAST_ROW = np.array([0.0, 0.0, 0.0, 1.0])


def as_float_array(value: object, shape_tail: tuple[int, ...], name: str) -> FloatArray:
    """Return ``value`` as a float64 array of shape ``(N, *shape_tail)`` (a single item is lifted).

    Raises ``InvalidInputError`` for a wrong shape or non-finite entries.
    """
    try:
        arr = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise InvalidInputError(f"{name}: not a numeric array ({exc})", field=name) from exc
    if arr.shape == shape_tail:
        arr = arr[None]
    if arr.ndim != len(shape_tail) + 1 or arr.shape[1:] != shape_tail:
        raise InvalidInputError(
            f"{name}: expected shape (N, {', '.join(map(str, shape_tail))}), got {arr.shape}", field=name
        )
    if not np.all(np.isfinite(arr)):
        raise InvalidInputError(f"{name}: contains NaN or infinite values", field=name)
    return arr


def normalize_quaternions_xyzw(quat_xyzw: object, name: str = "orientation") -> FloatArray:
    """Normalise quaternions ``(x, y, z, w)``, shape ``(N, 4)``; zero or non-finite ones are an error."""
    q = as_float_array(quat_xyzw, (4,), name)
    norms = np.linalg.norm(q, axis=1)
    bad = np.flatnonzero(norms < _MIN_QUAT_NORM)
    if bad.size:
        raise InvalidInputError(f"{name}: zero quaternion at index {int(bad[0])}", field=name)
    unit: FloatArray = q / norms[:, None]
    return unit


def unit_quaternion_to_matrix(x: float, y: float, z: float, w: float) -> tuple[float, ...]:
    """The rotation matrix of the unit quaternion ``(x, y, z, w)``, row-major, in Python floats, unchecked.

    The homogeneous form (``R00 = xx - yy - zz + ww``, ``R01 = 2 (xy - zw)``, ...), exact for unit
    quaternions: for one or a few poses, where a numpy call (~1 us each) costs more than the arithmetic.
    ``unit_quaternions_to_matrices`` does the same operations in the same order, so a pose gets the same
    bits either way."""
    xx, yy, zz, ww = x * x, y * y, z * z, w * w
    xy, xz, xw, yz, yw, zw = x * y, x * z, x * w, y * z, y * w, z * w
    return (
        xx - yy - zz + ww, 2.0 * (xy - zw), 2.0 * (xz + yw),
        2.0 * (xy + zw), -xx + yy - zz + ww, 2.0 * (yz - xw),
        2.0 * (xz - yw), 2.0 * (yz + xw), -xx - yy + zz + ww,
    )  # fmt: skip


def unit_quaternions_to_matrices(q: FloatArray) -> FloatArray:
    """Rotation matrices ``(N, 3, 3)`` from unit quaternions ``(x, y, z, w)`` ``(N, 4)``, unchecked.

    For callers that hold unit quaternions already (wire poses the boundary checked and normalised):
    ``unit_quaternion_to_matrix``'s arithmetic column by column (the same bits), where
    ``quaternions_xyzw_to_matrices`` (checks, then scipy) cost ~60 us for one pose.
    """
    x, y, z, w = q[:, 0], q[:, 1], q[:, 2], q[:, 3]
    xx, yy, zz, ww = x * x, y * y, z * z, w * w
    xy, xz, xw, yz, yw, zw = x * y, x * z, x * w, y * z, y * w, z * w
    R = np.empty((q.shape[0], 3, 3))
    R[:, 0, 0] = xx - yy - zz + ww
    R[:, 0, 1] = 2.0 * (xy - zw)
    R[:, 0, 2] = 2.0 * (xz + yw)
    R[:, 1, 0] = 2.0 * (xy + zw)
    R[:, 1, 1] = -xx + yy - zz + ww
    R[:, 1, 2] = 2.0 * (yz - xw)
    R[:, 2, 0] = 2.0 * (xz - yw)
    R[:, 2, 1] = 2.0 * (yz + xw)
    R[:, 2, 2] = -xx - yy + zz + ww
    return R


def quaternions_xyzw_to_matrices(quat_xyzw: object) -> FloatArray:
    """Rotation matrices ``(N, 3, 3)`` from quaternions ``(x, y, z, w)`` (normalised first)."""
    q = normalize_quaternions_xyzw(quat_xyzw)
    return np.asarray(Rotation.from_quat(q).as_matrix(), dtype=np.float64).reshape(-1, 3, 3)


def matrices_to_quaternions_xyzw(R: object) -> FloatArray:
    """Quaternions ``(x, y, z, w)`` with ``w >= 0`` from rotation matrices ``(N, 3, 3)``."""
    rot = validate_rotations(R)
    q = np.asarray(Rotation.from_matrix(rot).as_quat(), dtype=np.float64).reshape(-1, 4)
    return np.where(q[:, 3:4] < 0.0, -q, q)


def validate_rotations(R: object, name: str = "rotation") -> FloatArray:
    """Return ``R`` as ``(N, 3, 3)``, raising if any matrix is not a proper rotation."""
    rot = as_float_array(R, (3, 3), name)
    gram = np.einsum("nji,njk->nik", rot, rot)
    err = np.abs(gram - np.eye(3)).max(axis=(1, 2))
    det = np.linalg.det(rot)
    bad = np.flatnonzero((err > ORTHONORMAL_TOLERANCE) | (det < 0.0))
    if bad.size:
        i = int(bad[0])
        raise InvalidInputError(
            f"{name}: matrix {i} is not a rotation (|R^T R - I| = {err[i]:.2e}, det = {det[i]:.4f})",
            field=name,
        )
    return rot


def poses_to_matrices(position: object, quat_xyzw: object) -> FloatArray:
    """Homogeneous ``(N, 4, 4)`` from positions ``(N, 3)`` in [m] and quaternions ``(x, y, z, w)``."""
    p = as_float_array(position, (3,), "position")
    R = quaternions_xyzw_to_matrices(quat_xyzw)
    if p.shape[0] != R.shape[0]:
        raise InvalidInputError(f"{p.shape[0]} positions but {R.shape[0]} orientations")
    T = np.zeros((p.shape[0], 4, 4))
    T[:, :3, :3] = R
    T[:, :3, 3] = p
    T[:, 3, 3] = 1.0
    return T


def matrices_to_poses(T: object) -> tuple[FloatArray, FloatArray]:
    """Positions ``(N, 3)`` and quaternions ``(x, y, z, w)`` ``(N, 4)`` from homogeneous matrices."""
    mat = validate_transforms(T)
    return mat[:, :3, 3].copy(), matrices_to_quaternions_xyzw(mat[:, :3, :3])


def validate_transforms(T: object, name: str = "pose") -> FloatArray:
    """Return ``T`` as ``(N, 4, 4)``, raising on a bad rotation block or a bad last row."""
    mat = as_float_array(T, (4, 4), name)
    validate_rotations(mat[:, :3, :3], name)
    # Same test as np.allclose (rtol 1e-5, atol 1e-8), written out: allclose costs ~25 us per call,
    # which would dominate a single IK solve.
    if not np.all(np.abs(mat[:, 3, :] - _LAST_ROW) <= 1e-8 + 1e-5 * _LAST_ROW):
        raise InvalidInputError(f"{name}: last row of a homogeneous transform must be (0, 0, 0, 1)")
    return mat


def checked_poses(T: object, name: str = "pose") -> Poses:
    """``T`` ``(N, 4, 4)`` (a single ``(4, 4)`` is lifted) as ``Poses``; raises as ``validate_transforms``."""
    return Poses(np.ascontiguousarray(validate_transforms(T, name)))


def make_transforms(R: FloatArray, p: FloatArray) -> FloatArray:
    """Stack rotations ``(N, 3, 3)`` and translations ``(N, 3)`` into ``(N, 4, 4)`` (no validation)."""
    T = np.zeros((R.shape[0], 4, 4))
    T[:, :3, :3] = R
    T[:, :3, 3] = p
    T[:, 3, 3] = 1.0
    return T


def invert_transforms(T: FloatArray) -> FloatArray:
    """Inverse of rigid transforms ``(N, 4, 4)``: ``T_b_a`` from ``T_a_b``."""
    Rt = np.swapaxes(T[:, :3, :3], 1, 2)
    return make_transforms(Rt, -np.einsum("nij,nj->ni", Rt, T[:, :3, 3]))


def se3_to_matrix(placement: object) -> FloatArray:
    """A ``pin.SE3`` as a ``(4, 4)`` homogeneous matrix."""
    return np.array(placement.homogeneous, dtype=np.float64)  # type: ignore[attr-defined]  # pin.SE3


def matrix_to_se3(T: FloatArray) -> object:
    """A ``(4, 4)`` homogeneous matrix as a ``pin.SE3``."""
    import pinocchio as pin  # local: keep this module importable without pinocchio for light tools

    return pin.SE3(np.ascontiguousarray(T[:3, :3]), np.ascontiguousarray(T[:3, 3]))
