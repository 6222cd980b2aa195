"""Rotation representations: round trips, agreement with scipy, and the Haar densities."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from gmmgrasp.errors import InvalidInputError
from gmmgrasp.reachability import REPRESENTATIONS, get_representation, haar_quaternions, haar_rotations
from gmmgrasp.reachability.representations import mean_rotation_quat

NAMES = list(REPRESENTATIONS)


@pytest.fixture(scope="module")
def rotations() -> np.ndarray:
    # scipy's sampler: an oracle independent of ours
    return np.asarray(Rotation.random(20000, random_state=7).as_matrix())


@pytest.mark.parametrize("name", NAMES)
def test_round_trip(name: str, rotations: np.ndarray) -> None:
    rep = get_representation(name)
    q_ref = haar_quaternions(1, np.random.default_rng(3))[0]
    x = rep.to_coords(rotations, q_ref)
    assert x.shape == (rotations.shape[0], rep.dim)
    assert np.all(rep.in_domain(x))
    back = rep.from_coords(x, q_ref)
    assert np.abs(back - rotations).max() < 1e-9


def test_coordinates_match_scipy(rotations: np.ndarray) -> None:
    r = Rotation.from_matrix(rotations)
    np.testing.assert_allclose(get_representation("euler").to_coords(rotations), r.as_euler("xyz"), atol=1e-9)
    np.testing.assert_allclose(get_representation("rotvec").to_coords(rotations), r.as_rotvec(), atol=1e-9)
    q = r.as_quat()
    q[q[:, 3] < 0] *= -1
    np.testing.assert_allclose(get_representation("quaternion").to_coords(rotations), q, atol=1e-12)
    q_ref = np.array([0.3, -0.2, 0.5, 0.78])
    q_ref /= np.linalg.norm(q_ref)
    expected = (Rotation.from_quat(q_ref).inv() * r).as_rotvec()
    np.testing.assert_allclose(get_representation("tangent").to_coords(rotations, q_ref), expected, atol=1e-9)


def test_tangent_centres_the_reference() -> None:
    rng = np.random.default_rng(0)
    R0 = Rotation.from_rotvec([2.8, 0.3, -0.4])  # near the rotvec cut locus
    R = (R0 * Rotation.from_rotvec(0.2 * rng.standard_normal((500, 3)))).as_matrix()
    q_ref = mean_rotation_quat(R)
    x = get_representation("tangent").to_coords(R, q_ref)
    assert np.abs(x.mean(axis=0)).max() < 0.05
    assert np.linalg.norm(x, axis=1).max() < 1.5  # far from |x| = pi, unlike rotvec
    assert np.linalg.norm(get_representation("rotvec").to_coords(R), axis=1).max() > 2.5


def _box(rep_name: str) -> tuple[np.ndarray, np.ndarray]:
    if rep_name == "euler":
        return np.array([-math.pi, -math.pi / 2, -math.pi]), np.array([math.pi, math.pi / 2, math.pi])
    return np.full(3, -math.pi), np.full(3, math.pi)


@pytest.mark.parametrize("name", ["euler", "rotvec", "tangent"])
def test_haar_density_integrates_to_one(name: str) -> None:
    rep = get_representation(name)
    lo, hi = _box(name)
    rng = np.random.default_rng(1)
    x = rng.uniform(lo, hi, size=(400_000, 3))
    h = np.exp(rep.log_haar_density(x))
    integral = h.mean() * np.prod(hi - lo)
    assert integral == pytest.approx(1.0, abs=0.01)


def test_quaternion_density_is_uniform_on_the_hemisphere() -> None:
    rep = get_representation("quaternion")
    q = haar_quaternions(1000, np.random.default_rng(2))
    h = np.exp(rep.log_haar_density(q))
    # hemisphere area pi^2 times the density 1 / pi^2
    np.testing.assert_allclose(h * math.pi**2, 1.0)


@pytest.mark.parametrize("name", ["euler", "rotvec", "tangent"])
def test_haar_density_matches_histogram_of_haar_samples(name: str, rotations: np.ndarray) -> None:
    """The fraction of Haar samples in sub-boxes equals the integral of h over them."""
    rep = get_representation(name)
    q_ref = np.array([0.0, 0.6, 0.0, 0.8])
    x = rep.to_coords(rotations, q_ref)
    lo, hi = _box(name)
    edges = [np.linspace(lo[i], hi[i], 4) for i in range(3)]
    counts, _ = np.histogramdd(x, bins=edges)
    frac = counts / x.shape[0]
    rng = np.random.default_rng(4)
    expected = np.zeros_like(frac)
    for i in range(3):
        for j in range(3):
            for k in range(3):
                blo = np.array([edges[0][i], edges[1][j], edges[2][k]])
                bhi = np.array([edges[0][i + 1], edges[1][j + 1], edges[2][k + 1]])
                u = rng.uniform(blo, bhi, size=(20000, 3))
                expected[i, j, k] = np.exp(rep.log_haar_density(u)).mean() * np.prod(bhi - blo)
    sigma = np.sqrt(np.maximum(expected, 1e-4) / x.shape[0])
    assert np.all(np.abs(frac - expected) < 5 * sigma + 0.003), np.abs(frac - expected).max()


def test_haar_sampler_angle_distribution() -> None:
    """Rotation angles of Haar samples have CDF (t - sin t) / pi."""
    R = haar_rotations(50000, np.random.default_rng(5))
    t = np.linalg.norm(get_representation("rotvec").to_coords(R), axis=1)
    grid = np.linspace(0.2, 3.0, 15)
    emp = (t[:, None] <= grid).mean(axis=0)
    np.testing.assert_allclose(emp, (grid - np.sin(grid)) / math.pi, atol=0.01)
    # and no preferred direction
    assert np.abs(R.mean(axis=0)).max() < 0.02


def test_unknown_representation() -> None:
    with pytest.raises(InvalidInputError, match="valid: euler"):
        get_representation("matrix")
