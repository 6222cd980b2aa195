"""GMM fits: model selection, the stored parameters, the domain mass and the Bayes calibration."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.spatial.transform import Rotation
from sklearn.mixture import GaussianMixture

from gmmgrasp.reachability import GMMOptions, get_representation, haar_rotations, select_and_fit
from gmmgrasp.reachability.gmm import MixtureParams, domain_log_mass, fit_voxel
from gmmgrasp.reachability.representations import mean_rotation_quat


def _two_clusters(n: int, rng: np.random.Generator) -> np.ndarray:
    a = rng.normal([-1.0, 0.0, 0.5], 0.1, size=(n // 2, 3))
    b = rng.normal([1.0, 0.5, -0.5], 0.15, size=(n - n // 2, 3))
    return np.concatenate([a, b])


@pytest.mark.parametrize("selection", ["cv", "bic"])
def test_selection_finds_the_number_of_clusters(selection: str) -> None:
    rng = np.random.default_rng(0)
    opts = GMMOptions(selection=selection, max_components=5)
    two = select_and_fit(_two_clusters(600, rng), opts, rng)
    assert two.params.n_components == 2
    one = select_and_fit(rng.normal(0.0, 0.3, size=(600, 3)), opts, rng)
    assert one.params.n_components == 1
    assert set(two.scores) >= {1, 2, 3}


def test_log_pdf_matches_sklearn() -> None:
    rng = np.random.default_rng(1)
    X = _two_clusters(400, rng)
    gm = GaussianMixture(2, covariance_type="full", random_state=0).fit(X)
    params = MixtureParams(gm.weights_, gm.means_, np.linalg.cholesky(gm.covariances_))
    x = rng.normal(0.0, 1.0, size=(100, 3))
    np.testing.assert_allclose(params.log_pdf(x), gm.score_samples(x), rtol=1e-10, atol=1e-10)


def test_fit_is_deterministic_and_few_samples_give_the_uniform_model() -> None:
    X = _two_clusters(300, np.random.default_rng(2))
    a = select_and_fit(X, GMMOptions(), np.random.default_rng(9))
    b = select_and_fit(X, GMMOptions(), np.random.default_rng(9))
    np.testing.assert_array_equal(a.params.means, b.params.means)
    tiny = select_and_fit(X[:5], GMMOptions(), np.random.default_rng(9))
    assert tiny.params.n_components == 0


def test_domain_mass() -> None:
    rng = np.random.default_rng(3)
    inside = MixtureParams(np.ones(1), np.zeros((1, 3)), 0.1 * np.eye(3)[None])
    on_edge = MixtureParams(np.ones(1), np.array([[math.pi, 0.0, 0.0]]), 0.1 * np.eye(3)[None])
    euler = get_representation("euler")
    assert domain_log_mass(inside, euler, 20000, rng) == pytest.approx(0.0, abs=1e-3)
    # half of a Gaussian centred on roll = pi lies outside the chart
    assert math.exp(domain_log_mass(on_edge, euler, 20000, rng)) == pytest.approx(0.5, abs=0.02)


@pytest.mark.parametrize("name", ["euler", "quaternion", "rotvec", "tangent"])
def test_calibrated_probability_on_a_known_reachable_set(name: str) -> None:
    """Ground truth: reachable iff within 1 rad of R0. P must separate and be calibrated on average."""
    rep = get_representation(name)
    rng = np.random.default_rng(4)
    R0 = Rotation.from_rotvec([0.4, -1.0, 0.7])
    theta0 = 1.0
    r_true = (theta0 - math.sin(theta0)) / math.pi  # Haar mass of the ball of radius theta0

    def reachable(R: np.ndarray) -> np.ndarray:
        return np.asarray((R0.inv() * Rotation.from_matrix(R)).magnitude() < theta0, dtype=bool)

    R = haar_rotations(40000, rng)
    ok = reachable(R)
    r_v = ok.mean()
    assert r_v == pytest.approx(r_true, abs=0.01)
    R_ok = R[ok][:2000]
    q_ref = mean_rotation_quat(R_ok) if rep.uses_reference else np.array([0.0, 0.0, 0.0, 1.0])
    fit = fit_voxel(rep.to_coords(R_ok, q_ref), rep, GMMOptions(selection="bic"), rng)

    R_test = haar_rotations(20000, rng)
    y = reachable(R_test)
    x = rep.to_coords(R_test, q_ref)
    raw = r_v * np.exp(fit.params.log_pdf(x) - rep.log_haar_density(x) - fit.log_z)
    # Bayes with the Haar density and the domain mass: E_Haar[r_v p / (Z h)] = r_v
    assert raw.mean() == pytest.approx(r_v, rel=0.08)
    P = np.clip(raw, 0.0, 1.0)
    assert np.all((P >= 0) & (P <= 1))
    assert P[y].mean() > 0.6
    assert P[~y].mean() < 0.03
    brier = np.mean((P - y) ** 2)
    assert brier < 0.5 * r_v * (1 - r_v)  # much better than the constant r_v
