"""The compiled and vectorised copies of ``gmmgrasp.se3``'s conventions give its answers.

numba kernels cannot call scipy, so the reachability kernels carry their own quaternion code and
``reachability.sampling`` its own unchecked quaternion -> matrix (a hot path without validation).
Each is checked here against ``se3`` (the one owner of the layout and the sign rule, ``w >= 0``).
"""

from __future__ import annotations

import numpy as np
from scipy.spatial.transform import Rotation

from gmmgrasp import se3
from gmmgrasp.reachability import _kernels as K  # noqa: N812  # K reads as the kernels' namespace
from gmmgrasp.reachability.sampling import haar_quaternions, quaternions_to_matrices


def _rotations() -> np.ndarray:
    """Haar-random rotations plus the hard cases: identity, half turns about each axis and a diagonal,
    and turns just short of a half turn (each branch of Shepperd's method)."""
    rng = np.random.default_rng(16)
    R = Rotation.random(500, random_state=rng).as_matrix()
    axes = np.array([[1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 1]]) / np.array([[1], [1], [1], [np.sqrt(3)]])
    special = [np.eye(3)]
    for angle in (np.pi, np.pi - 1e-9, 1e-9):
        special += list(Rotation.from_rotvec(axes * angle).as_matrix())
    return np.concatenate([R, np.asarray(special)])


def test_kernel_matrix_to_quaternion_is_se3s() -> None:
    R = _rotations()
    expected = se3.matrices_to_quaternions_xyzw(R)
    got = np.empty_like(expected)
    for i in range(R.shape[0]):
        K._matrix_to_quat(np.ascontiguousarray(R[i]), got[i])
    # w >= 0 on both sides; at w == 0 (half turns) q and -q are the same rotation
    same = np.minimum(np.abs(got - expected).max(axis=1), np.abs(got + expected).max(axis=1))
    assert same.max() < 1e-9
    assert np.all(got[:, 3] >= 0.0)


def test_kernel_rotation_vector_is_scipys_of_se3s_quaternion() -> None:
    q = se3.matrices_to_quaternions_xyzw(_rotations())
    out = np.empty(3)
    for sign in (1.0, -1.0):  # any sign of the quaternion: the same rotation vector
        for qi in q:
            x, y, z, w = (sign * qi).tolist()
            K._quat_to_rotvec(x, y, z, w, out)
            expected = Rotation.from_quat(qi).as_rotvec()
            if np.linalg.norm(expected) > np.pi - 1e-6:  # a half turn: +-axis * pi are one rotation
                assert min(np.abs(out - expected).max(), np.abs(out + expected).max()) < 1e-6
            else:
                assert np.abs(out - expected).max() < 1e-9


def test_sampling_quaternion_to_matrix_is_se3s() -> None:
    q = haar_quaternions(1000, np.random.default_rng(3))
    assert np.abs(quaternions_to_matrices(q) - se3.quaternions_xyzw_to_matrices(q)).max() < 1e-12
    assert np.abs(np.linalg.norm(q, axis=1) - 1.0).max() < 1e-12 and np.all(q[:, 3] >= 0.0)
