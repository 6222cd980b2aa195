"""Wire poses -> ``(N, 4, 4)`` transforms (``conversions.rows_to_matrices``): a few poses are converted in
Python floats, a batch in numpy; both give the same bits and the same errors, and scipy's rotations."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from gmmgrasp import conversions
from gmmgrasp.conversions import SCALAR_POSES, pose_rows, rows_to_matrices, wire_poses_to_matrices
from gmmgrasp.errors import InvalidInputError
from gmmgrasp.schemas import Pose, Quaternion, Vector3


def _rows(n: int, seed: int) -> np.ndarray:
    """Pose rows with quaternions of any norm, from 1e-300 to 1e300 (the scale step's reason)."""
    rng = np.random.default_rng(seed)
    scale = 10.0 ** rng.integers(-300, 300, (n, 1))
    return np.concatenate([rng.uniform(-1, 1, (n, 3)), rng.normal(size=(n, 4)) * scale], axis=1)


def _bits(T: np.ndarray) -> np.ndarray:
    return np.ascontiguousarray(T).view(np.uint64)


def test_a_pose_gets_the_same_bits_alone_as_in_a_batch() -> None:
    n = 3 * SCALAR_POSES + 5
    rows = _rows(n, 16)
    batch = rows_to_matrices(rows, "/poses")  # numpy
    assert batch.shape == (n, 4, 4) and batch.flags.c_contiguous
    for i in range(n):
        alone = rows_to_matrices(rows[i : i + 1], "/poses")  # Python floats
        assert (_bits(alone) == _bits(batch[i : i + 1])).all(), i
    few = rows_to_matrices(rows[:SCALAR_POSES], "/poses")
    assert (_bits(few) == _bits(batch[:SCALAR_POSES])).all()
    q = rows[:, 3:] / np.abs(rows[:, 3:]).max(axis=1, keepdims=True)
    unit = q / np.linalg.norm(q, axis=1, keepdims=True)
    assert np.abs(batch[:, :3, :3] - Rotation.from_quat(unit).as_matrix()).max() < 2e-15
    assert (batch[:, :3, 3] == rows[:, :3]).all() and (batch[:, 3] == [0.0, 0.0, 0.0, 1.0]).all()


def _xyz(v: list[float]) -> Vector3:
    return {"x": v[0], "y": v[1], "z": v[2]}


def _xyzw(v: list[float]) -> Quaternion:
    return {"x": v[0], "y": v[1], "z": v[2], "w": v[3]}


def test_wire_poses_convert_as_their_rows() -> None:
    for n in (1, SCALAR_POSES, SCALAR_POSES + 1):
        rows = _rows(n, n)
        poses: list[Pose] = [{"position": _xyz(r[:3]), "orientation": _xyzw(r[3:])} for r in rows.tolist()]
        got = wire_poses_to_matrices(poses, "/poses")
        assert (_bits(got) == _bits(rows_to_matrices(pose_rows(poses), "/poses"))).all()
    assert conversions.pose_to_matrix(poses[0]).shape == (4, 4)


@pytest.mark.parametrize("n", [4, SCALAR_POSES + 4])
@pytest.mark.parametrize(
    ("bad", "field", "message"),
    [
        ([0.0, np.nan, 0.0, 0.0, 0.0, 0.0, 1.0], "/poses/1", "/poses/1: non-finite number"),
        ([0.0, 0.0, 0.0, 0.0, 0.0, -np.inf, 1.0], "/poses/1", "/poses/1: non-finite number"),
        ([0.0] * 7, "/poses/1/orientation", "/poses/1/orientation: zero quaternion"),
    ],
)
def test_bad_rows_are_named_alike_by_both_ways(n: int, bad: list[float], field: str, message: str) -> None:
    rows = _rows(n, 3)
    rows[1] = bad
    rows[3] = [0.0] * 7  # a zero quaternion after the first bad row: the first is named
    with pytest.raises(InvalidInputError) as info:
        rows_to_matrices(rows, "/poses")
    assert info.value.field == field and str(info.value).startswith(message)
