"""TSR and TSR-set behaviour: validation, sampling inside the bounds, contains, distance, volume split."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from gmmgrasp.errors import InvalidInputError
from gmmgrasp.grasps import TSR, TSRSet, TSRVolumeOptions, matrices_to_rpy, rpy_to_matrices


def _random_transform(rng: np.random.Generator) -> np.ndarray:
    T = np.eye(4)
    T[:3, :3] = Rotation.random(random_state=int(rng.integers(1 << 31))).as_matrix()
    T[:3, 3] = rng.normal(size=3)
    return T


def _random_tsr(rng: np.random.Generator) -> TSR:
    lo = np.concatenate([rng.uniform(-0.5, 0.0, 3), rng.uniform(-math.pi, 0.0, 3)])
    width = rng.uniform(0.0, 1.0, 6) * np.array([0.3, 0.3, 0.3, 2 * math.pi, math.pi, 2 * math.pi])
    width[rng.random(6) < 0.3] = 0.0  # some degenerate dimensions, as in real grasp TSRs
    return TSR.from_arrays(_random_transform(rng), _random_transform(rng), np.stack([lo, lo + width], axis=1))


def test_rpy_convention_matches_scipy_extrinsic_xyz() -> None:
    rng = np.random.default_rng(0)
    rpy = rng.uniform(-3.0, 3.0, (200, 3))
    np.testing.assert_allclose(rpy_to_matrices(rpy), Rotation.from_euler("xyz", rpy).as_matrix(), atol=1e-12)
    R = Rotation.random(500, random_state=1).as_matrix()
    np.testing.assert_allclose(rpy_to_matrices(matrices_to_rpy(R)), R, atol=1e-9)


def test_samples_lie_inside_their_tsr_and_at_distance_zero() -> None:
    rng = np.random.default_rng(1)
    for _ in range(50):
        tsr = _random_tsr(rng)
        T = tsr.sample(300, rng)
        assert tsr.contains(T).all()
        assert np.all(tsr.distance(T) < 1e-6)


def test_samples_are_uniform_in_the_displacement_box() -> None:
    Bw = np.array([[0, 0.1], [0, 0], [-0.2, 0.2], [0, 0], [0, 0], [-math.pi, math.pi]])
    tsr = TSR.from_arrays(np.eye(4), np.eye(4), Bw)
    T = tsr.sample(20000, np.random.default_rng(2))
    # Tw_e and T0_w are identity, so the pose is Tw(d) directly
    assert T[:, 0, 3].min() >= 0.0 and T[:, 0, 3].max() <= 0.1
    assert abs(T[:, 2, 3].mean()) < 0.01 and abs(T[:, 2, 3].std() - 0.4 / math.sqrt(12)) < 0.005
    yaw = np.arctan2(T[:, 1, 0], T[:, 0, 0])
    counts, _ = np.histogram(yaw, bins=8, range=(-math.pi, math.pi))
    assert counts.min() > 0.9 * 20000 / 8


def test_contains_rejects_and_distance_measures_poses_outside() -> None:
    Bw = np.array([[0, 0], [0, 0], [-0.05, 0.05], [0, 0], [0, 0], [-0.5, 0.5]])
    tsr = TSR.from_arrays(np.eye(4), np.eye(4), Bw)
    d = np.zeros((4, 6))
    d[0, 2] = 0.08  # 3 cm above the z bound
    d[1, 5] = 0.8  # 0.3 rad past the yaw bound
    d[2, 3] = 0.2  # roll fixed at 0: 0.2 rad off
    d[3, 2] = 0.02  # inside
    T = tsr.displacements_to_transforms(d)
    assert tsr.contains(T).tolist() == [False, False, False, True]
    np.testing.assert_allclose(tsr.distance(T), [0.03, 0.3, 0.2, 0.0], atol=1e-9)
    np.testing.assert_allclose(tsr.distance(T, angle_weight=0.5), [0.03, 0.15, 0.1, 0.0], atol=1e-9)


def test_angle_intervals_wrap_around_pi() -> None:
    # yaw in [2.5, 3.8] rad is the arc through +-pi: -3.0 rad is inside it, 0 is not
    Bw = np.array([[0, 0]] * 5 + [[2.5, 3.8]], dtype=float)
    tsr = TSR.from_arrays(np.eye(4), np.eye(4), Bw)
    d = np.zeros((2, 6))
    d[:, 5] = [-3.0, 0.0]
    T = tsr.displacements_to_transforms(d)
    assert tsr.contains(T).tolist() == [True, False]
    # 0 is 2.5 rad below the lower end and 2pi - 3.8 = 2.483 rad past the upper end (going round)
    np.testing.assert_allclose(tsr.distance(T)[1], 2 * math.pi - 3.8, atol=1e-9)


def test_contains_at_the_roll_pitch_yaw_singularity() -> None:
    # pitch fixed at +pi/2: only roll - yaw is defined; the box allows roll - yaw in [-0.8, 0.8]
    Bw = np.array([[0, 0], [0, 0], [0, 0], [-0.5, 0.5], [math.pi / 2, math.pi / 2], [-0.3, 0.3]])
    tsr = TSR.from_arrays(np.eye(4), np.eye(4), Bw)
    rng = np.random.default_rng(3)
    assert tsr.contains(tsr.sample(500, rng)).all()
    d = np.array([[0, 0, 0, 1.0, math.pi / 2, -0.3], [0, 0, 0, 1.0, math.pi / 2, 0.3]])
    T = tsr.displacements_to_transforms(d)  # roll - yaw = 1.3 (0.5 outside) and 0.7 (inside)
    assert tsr.contains(T).tolist() == [False, True]
    np.testing.assert_allclose(tsr.distance(T)[0], 0.5, atol=1e-6)


@pytest.mark.parametrize(
    ("Bw", "message"),
    [
        (np.full((6, 2), np.nan), "finite"),
        (np.array([[0.1, 0.0]] + [[0, 0]] * 5), "x lower bound 0.1 > upper bound 0"),
        (np.array([[0, 0]] * 5 + [[1.0, -1.0]]), "yaw lower bound"),
        (np.array([[0, 0]] * 3 + [[-180.0, 180.0]] + [[0, 0]] * 2), "radians, not degrees"),
        (np.array([[0, 0]] * 5 + [[-4.0, 4.0]]), "wider than a full turn"),
        (np.zeros((6, 3)), "expected shape (6, 2)"),
        ([["a", "b"]] * 6, "not a numeric array"),
    ],
)
def test_bad_bounds_raise_clear_errors(Bw: object, message: str) -> None:
    with pytest.raises(InvalidInputError, match=message.replace("(", r"\(").replace(")", r"\)")):
        TSR.from_arrays(np.eye(4), np.eye(4), Bw)


def test_bad_transforms_raise() -> None:
    T = np.eye(4)
    T[0, 0] = 2.0
    with pytest.raises(InvalidInputError, match="T0_w"):
        TSR.from_arrays(T, np.eye(4), np.zeros((6, 2)))
    T = np.eye(4)
    T[1, 3] = np.inf
    with pytest.raises(InvalidInputError, match="Tw_e"):
        TSR.from_arrays(np.eye(4), T, np.zeros((6, 2)))


def test_tsr_is_immutable() -> None:
    tsr = TSR.from_arrays(np.eye(4), np.eye(4), np.zeros((6, 2)))
    with pytest.raises(ValueError, match="read-only"):
        tsr.Bw[0, 0] = 1.0


def test_empty_and_zero_weight_sets_raise() -> None:
    with pytest.raises(InvalidInputError, match="TSR set is empty"):
        TSRSet.from_tsrs([])
    tsr = TSR.from_arrays(np.eye(4), np.eye(4), np.zeros((6, 2)))
    with pytest.raises(InvalidInputError, match="sum to zero"):
        TSRSet.from_tsrs([tsr], weights=[0.0])
    with pytest.raises(InvalidInputError, match=">= 0"):
        TSRSet.from_tsrs([tsr, tsr], weights=[1.0, -1.0])
    with pytest.raises(InvalidInputError, match="2 weights for 1 TSRs"):
        TSRSet.from_tsrs([tsr], weights=[1.0, 1.0])


def test_set_volume_rule_and_sampling_proportions() -> None:
    # 2-D TSR (z 0.1 m x full yaw) vs 1-D (full yaw only): volume ratio 0.1 / resolution 0.01 = 10
    yaw = [-math.pi, math.pi]
    a = TSR.from_arrays(np.eye(4), np.eye(4), np.array([[0, 0], [0, 0], [-0.05, 0.05], [0, 0], [0, 0], yaw]))
    b = TSR.from_arrays(np.eye(4), np.eye(4), np.array([[0, 0]] * 5 + [yaw]))
    s = TSRSet.from_tsrs([a, b])
    np.testing.assert_allclose(s.weights, [10 / 11, 1 / 11])
    _, idx = s.sample(22000, np.random.default_rng(4))
    assert abs(np.mean(idx == 1) - 1 / 11) < 0.01
    coarse = TSRSet.from_tsrs([a, b], volume_options=TSRVolumeOptions(translation_resolution=0.1))
    np.testing.assert_allclose(coarse.weights, [0.5, 0.5])
    explicit = TSRSet.from_tsrs([a, b], weights=[1.0, 3.0])
    np.testing.assert_allclose(explicit.weights, [0.25, 0.75])


def test_set_sampling_applies_the_object_pose_and_each_sample_is_in_its_tsr() -> None:
    rng = np.random.default_rng(5)
    tsrs = [_random_tsr(rng) for _ in range(4)]
    s = TSRSet.from_tsrs(tsrs)
    T_base_object = _random_transform(rng)
    T_base, idx = s.sample(400, np.random.default_rng(6), T_base_object)
    T_obj, idx2 = s.sample(400, np.random.default_rng(6))
    np.testing.assert_array_equal(idx, idx2)
    np.testing.assert_allclose(T_base, T_base_object @ T_obj, atol=1e-12)
    for k, tsr in enumerate(tsrs):
        assert tsr.contains(T_obj[idx == k]).all()
    assert s.contains(T_obj).all()
    assert np.all(s.distance(T_obj) < 1e-6)


def test_compiled_set_composition_matches_the_numpy_one_per_tsr() -> None:
    rng = np.random.default_rng(7)
    tsrs = [_random_tsr(rng) for _ in range(3)]
    s = TSRSet.from_tsrs(tsrs)
    idx, d = s.sample_displacements(500, rng)
    T = s.displacements_to_transforms(idx, d)
    for k, tsr in enumerate(tsrs):
        np.testing.assert_allclose(T[idx == k], tsr.displacements_to_transforms(d[idx == k]), atol=1e-12)
