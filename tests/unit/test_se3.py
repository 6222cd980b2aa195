"""Quaternion (x, y, z, w) <-> matrix conversions round-trip and reject bad input."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest
from scipy.spatial.transform import Rotation

from gmmgrasp import se3
from gmmgrasp.errors import InvalidInputError


def test_quaternion_round_trip() -> None:
    q = Rotation.random(500, random_state=1).as_quat()
    R = se3.quaternions_xyzw_to_matrices(q)
    back = se3.matrices_to_quaternions_xyzw(R)
    # q and -q are the same rotation; compare up to sign.
    np.testing.assert_allclose(np.abs(np.einsum("ij,ij->i", q, back)), 1.0, atol=1e-12)
    assert np.all(back[:, 3] >= 0)


def test_scalar_last_matches_pinocchio() -> None:
    # pin.Quaternion's constructor takes (w, x, y, z); coeffs() are (x, y, z, w): ours must agree.
    x, y, z, w = 0.1, -0.4, 0.7, 0.5
    pq = pin.Quaternion(w, x, y, z)
    pq.normalize()
    np.testing.assert_allclose(se3.quaternions_xyzw_to_matrices([x, y, z, w])[0], pq.matrix(), atol=1e-12)
    np.testing.assert_allclose(np.asarray(pq.coeffs()), se3.normalize_quaternions_xyzw([x, y, z, w])[0])


def test_pose_round_trip_and_inverse() -> None:
    rng = np.random.default_rng(0)
    p = rng.normal(size=(50, 3))
    q = Rotation.random(50, random_state=2).as_quat()
    T = se3.poses_to_matrices(p, q)
    p2, q2 = se3.matrices_to_poses(T)
    np.testing.assert_allclose(p2, p, atol=1e-12)
    np.testing.assert_allclose(se3.quaternions_xyzw_to_matrices(q2), T[:, :3, :3], atol=1e-12)
    np.testing.assert_allclose(se3.invert_transforms(T) @ T, np.broadcast_to(np.eye(4), T.shape), atol=1e-12)
    M = se3.se3_to_matrix(se3.matrix_to_se3(T[0]))
    np.testing.assert_allclose(M, T[0], atol=1e-12)


def test_unit_quaternions_closed_form_is_scipys() -> None:
    """The unchecked closed form the boundary uses is scipy's rotation, to rounding, for every sign."""
    rng = np.random.default_rng(16)
    q = rng.normal(size=(2000, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    q = np.concatenate([q, -q, np.eye(4)])  # both covers, and the four axes
    R = se3.unit_quaternions_to_matrices(q)
    assert R.shape == (q.shape[0], 3, 3)
    assert np.abs(R - Rotation.from_quat(q).as_matrix()).max() < 2e-15
    assert np.abs(se3.unit_quaternions_to_matrices(q[:1]) - R[:1]).max() == 0.0  # one pose as in a batch
    for qi, Ri in zip(q[::97], R[::97], strict=True):  # the Python-float form: the same bits
        got = np.array(se3.unit_quaternion_to_matrix(*qi.tolist()))
        assert (got.view(np.uint64) == Ri.ravel().view(np.uint64)).all()


def test_quaternion_is_normalised() -> None:
    q = se3.normalize_quaternions_xyzw([[0, 0, 0, 2.0]])
    np.testing.assert_allclose(q, [[0, 0, 0, 1.0]])


@pytest.mark.parametrize(
    "bad",
    [[0, 0, 0, 0], [np.nan, 0, 0, 1], [np.inf, 0, 0, 1], [0, 0, 1]],
)
def test_bad_quaternions(bad: list[float]) -> None:
    with pytest.raises(InvalidInputError):
        se3.normalize_quaternions_xyzw(bad)


def test_non_orthonormal_rotation_rejected() -> None:
    R = np.eye(3)
    R[0, 1] = 0.1
    with pytest.raises(InvalidInputError, match="not a rotation"):
        se3.validate_rotations(R)
    with pytest.raises(InvalidInputError, match="not a rotation"):
        se3.validate_rotations(np.diag([1.0, 1.0, -1.0]))  # a reflection
