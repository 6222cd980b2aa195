"""Random poses for table building: Haar-uniform orientations and positions uniform in voxels."""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

FloatArray = npt.NDArray[np.float64]


def haar_quaternions(n: int, rng: np.random.Generator) -> FloatArray:
    """``n`` quaternions ``(x, y, z, w)`` uniform on SO(3) (Haar), with ``w >= 0``.

    A standard normal 4-vector is isotropic, so its direction is uniform on S^3, and the double
    cover S^3 -> SO(3) maps the uniform measure to Haar.
    """
    q = rng.standard_normal((n, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    q[q[:, 3] < 0] *= -1.0
    return q


def quaternions_to_matrices(q: FloatArray) -> FloatArray:
    """Rotation matrices ``(N, 3, 3)`` from unit quaternions ``(x, y, z, w)`` (no validation)."""
    x, y, z, w = q[:, 0], q[:, 1], q[:, 2], q[:, 3]
    R = np.empty((q.shape[0], 3, 3))
    R[:, 0, 0] = 1 - 2 * (y * y + z * z)
    R[:, 0, 1] = 2 * (x * y - z * w)
    R[:, 0, 2] = 2 * (x * z + y * w)
    R[:, 1, 0] = 2 * (x * y + z * w)
    R[:, 1, 1] = 1 - 2 * (x * x + z * z)
    R[:, 1, 2] = 2 * (y * z - x * w)
    R[:, 2, 0] = 2 * (x * z - y * w)
    R[:, 2, 1] = 2 * (y * z + x * w)
    R[:, 2, 2] = 1 - 2 * (x * x + y * y)
    return R


def haar_rotations(n: int, rng: np.random.Generator) -> FloatArray:
    """``n`` rotation matrices ``(n, 3, 3)`` uniform on SO(3) (Haar)."""
    return quaternions_to_matrices(haar_quaternions(n, rng))


def random_poses_in_boxes(lower: FloatArray, size: float, rng: np.random.Generator) -> FloatArray:
    """One pose ``T_base_tcp`` ``(N, 4, 4)`` per row of ``lower`` ``(N, 3)``.

    Position uniform in the cube ``[lower, lower + size]`` (in [m]), orientation Haar-uniform.
    """
    n = lower.shape[0]
    T = np.zeros((n, 4, 4))
    T[:, :3, 3] = lower + size * rng.random((n, 3))
    T[:, :3, :3] = haar_rotations(n, rng)
    T[:, 3, 3] = 1.0
    return T
