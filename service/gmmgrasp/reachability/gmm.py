"""Per-voxel Gaussian mixtures: scikit-learn EM fits, model selection, and the stored parameters.

A fit picks the component count m in 1..M by k-fold cross-validated held-out log-likelihood (the
paper's method, default) or by BIC (faster), then refits on all samples. Only plain arrays leave
this module (never a scikit-learn object), so tables stay loadable with ``allow_pickle=False``.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, Literal

import numpy as np
import numpy.typing as npt
from pydantic import BaseModel, ConfigDict, Field

from gmmgrasp.errors import InvalidInputError
from gmmgrasp.reachability import _kernels as K  # noqa: N812  # K reads as the kernels' namespace
from gmmgrasp.reachability.representations import Representation
from gmmgrasp.reachability.sampling import haar_quaternions

if TYPE_CHECKING:
    from sklearn.mixture import GaussianMixture

FloatArray = npt.NDArray[np.float64]


class GMMOptions(BaseModel):
    """Options of the per-voxel mixture fit (coordinates are in the representation's units, [rad])."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    max_components: int = Field(6, ge=1, le=16, description="largest component count M tried")
    selection: Literal["cv", "bic"] = Field("cv", description="model selection: k-fold CV or BIC")
    cv_folds: int = Field(3, ge=2, le=10, description="folds of the cross-validation")
    patience: int = Field(
        1, ge=1, description="stop trying larger m after this many m without a better held-out score"
    )
    reg_covar: float = Field(1e-4, gt=0, description="added to covariance diagonals, in [rad^2]")
    max_iter: int = Field(100, ge=1, description="EM iterations per fit")
    tol: float = Field(1e-3, gt=0, description="EM convergence threshold on the mean log-likelihood")
    min_samples: int = Field(
        10, ge=2, description="fewer reachable samples than this: no mixture, P = r_v (uniform model)"
    )
    min_samples_per_component: int = Field(
        10, ge=2, description="m is capped at n_samples / this, so every component has data"
    )
    domain_mc_samples: int = Field(
        20000, ge=100, description="Monte Carlo samples to estimate the mixture's mass on the chart domain"
    )


@dataclass(frozen=True)
class MixtureParams:
    """A full-covariance Gaussian mixture in a representation's coordinates.

    ``weights`` ``(m,)`` sum to 1; ``means`` ``(m, D)``; ``chol`` ``(m, D, D)`` lower-triangular with
    ``Sigma_k = chol[k] @ chol[k].T``. ``m == 0`` is the uniform (Haar) model of a voxel with too
    few samples to fit.
    """

    weights: FloatArray
    means: FloatArray
    chol: FloatArray

    @property
    def n_components(self) -> int:
        return int(self.weights.shape[0])

    @property
    def dim(self) -> int:
        return int(self.means.shape[1])

    @property
    def covariances(self) -> FloatArray:
        return np.asarray(np.einsum("kij,klj->kil", self.chol, self.chol))

    def kernel_arrays(self) -> tuple[FloatArray, FloatArray, FloatArray]:
        """``(log_coef, means, prec)`` as the numba kernels take them (see ``_kernels``)."""
        return kernel_arrays(self.weights[None], self.means[None], self.chol[None])

    def log_pdf(self, x: FloatArray) -> FloatArray:
        """Log-density (w.r.t. Lebesgue measure on R^D) at each row of ``x`` ``(N, D)``."""
        if self.n_components == 0:
            raise InvalidInputError("the uniform model has no coordinate density")
        log_coef, means, prec = self.kernel_arrays()
        xa = np.ascontiguousarray(np.asarray(x, dtype=np.float64).reshape(-1, self.dim))
        slot = np.zeros(xa.shape[0], dtype=np.int64)
        return np.asarray(K.mixture_logpdf_batch(xa, slot, log_coef, means, prec))

    def sample(self, n: int, rng: np.random.Generator) -> FloatArray:
        """``n`` draws ``(n, D)`` from the mixture."""
        if self.n_components == 0:
            raise InvalidInputError("the uniform model has no coordinate density to sample")
        k = rng.choice(self.n_components, size=n, p=self.weights / self.weights.sum())
        z = rng.standard_normal((n, self.dim))
        return np.asarray(self.means[k] + np.einsum("nij,nj->ni", self.chol[k], z))


def lower_triangular_inverse(L: FloatArray) -> FloatArray:
    """Inverse of a stack of lower-triangular matrices ``(..., D, D)`` by forward substitution.

    D^2 vectorised steps over the whole stack: at table load this is ~20x faster than the batched
    LAPACK ``inv`` on 10^5 tiny matrices.
    """
    d = L.shape[-1]
    X = np.zeros_like(L)
    for j in range(d):
        X[..., j, j] = 1.0 / L[..., j, j]
        for i in range(j + 1, d):
            acc = np.zeros(L.shape[:-2])
            for k in range(j, i):
                acc += L[..., i, k] * X[..., k, j]
            X[..., i, j] = -acc / L[..., i, i]
    return X


def pack_lower(A: npt.NDArray[Any]) -> npt.NDArray[Any]:
    """The lower triangles of a stack of square matrices ``(..., D, D)``, by rows: ``(..., D (D + 1) / 2)``
    (entry ``(i, j)``, ``j <= i``, at ``i (i + 1) / 2 + j``), in ``A``'s dtype."""
    rows, cols = np.tril_indices(A.shape[-1])
    return np.ascontiguousarray(A[..., rows, cols])


def unpack_lower(packed: npt.NDArray[Any], d: int) -> FloatArray:
    """``pack_lower``'s inverse as float64 ``(..., d, d)``, zeros above the diagonal."""
    rows, cols = np.tril_indices(d)
    out = np.zeros((*packed.shape[:-1], d, d))
    out[..., rows, cols] = packed
    return out


def kernel_arrays(
    weights: FloatArray, means: npt.NDArray[Any], chol: FloatArray, fast_inverse: bool = False
) -> tuple[FloatArray, npt.NDArray[Any], FloatArray]:
    """Kernel inputs from padded per-slot parameters ``(S, M)``, ``(S, M, D)``, ``(S, M, D, D)``:
    ``log_coef`` ``(S, M)``, the means as given (float32 or float64, made contiguous) and the packed
    precision factors ``(S, M, D (D + 1) / 2)`` (``pack_lower``).

    Padding components (weight 0) get ``log_coef = -inf`` and are skipped by the kernels.
    ``fast_inverse`` uses ``lower_triangular_inverse`` (table loads) instead of LAPACK (fits).
    """
    w = np.asarray(weights, dtype=np.float64)
    L = np.asarray(chol, dtype=np.float64)
    d = L.shape[-1]
    diag = np.diagonal(L, axis1=-2, axis2=-1)
    valid = (w > 0) & np.all(diag > 0, axis=-1)
    safe_L = np.where(valid[..., None, None], L, np.eye(d))
    with np.errstate(divide="ignore"):
        log_det = np.sum(np.log(np.diagonal(safe_L, axis1=-2, axis2=-1)), axis=-1)
        log_coef = np.where(valid, np.log(np.where(valid, w, 1.0)) - 0.5 * d * K.LOG_2PI - log_det, -np.inf)
    # inv of a lower-triangular matrix is lower triangular: tril drops LAPACK's round-off above it
    prec = lower_triangular_inverse(safe_L) if fast_inverse else np.tril(np.linalg.inv(safe_L))
    means = np.asarray(means)
    if means.dtype not in (np.float32, np.float64):
        means = means.astype(np.float64)
    return np.ascontiguousarray(log_coef), np.ascontiguousarray(means), pack_lower(prec)


@dataclass(frozen=True)
class FitResult:
    """A fitted voxel model and how it was chosen."""

    params: MixtureParams
    #: log of the mixture's mass on the chart domain, ``log Z`` (0 for the uniform model)
    log_z: float
    #: ``{m: score}``: mean held-out log-likelihood per sample (cv) or minus BIC per sample (bic)
    scores: dict[int, float]


def _seed(rng: np.random.Generator) -> int:
    return int(rng.integers(0, 2**31 - 1))


def _fit_sklearn(X: FloatArray, m: int, options: GMMOptions, seed: int) -> GaussianMixture:
    # imported here: only table builds fit mixtures, and the service installs without scikit-learn
    # (the `build` extra, pyproject.toml)
    from sklearn.exceptions import ConvergenceWarning
    from sklearn.mixture import GaussianMixture

    gm = GaussianMixture(
        n_components=m,
        covariance_type="full",
        init_params="kmeans",
        reg_covar=options.reg_covar,
        max_iter=options.max_iter,
        tol=options.tol,
        n_init=1,
        random_state=seed,
    )
    with warnings.catch_warnings():
        # a capped EM run is still a valid mixture; model selection judges it on held-out data
        warnings.simplefilter("ignore", ConvergenceWarning)
        gm.fit(X)
    return gm


def _params_from_sklearn(gm: GaussianMixture) -> MixtureParams:
    return MixtureParams(
        weights=np.asarray(gm.weights_, dtype=np.float64),
        means=np.asarray(gm.means_, dtype=np.float64),
        chol=np.linalg.cholesky(np.asarray(gm.covariances_, dtype=np.float64)),
    )


def select_and_fit(X: FloatArray, options: GMMOptions, rng: np.random.Generator) -> FitResult:
    """Fit the mixture for one voxel's reachable coordinates ``X`` ``(n, D)`` (domain mass not set).

    Deterministic for a given ``rng`` state. Fewer than ``options.min_samples`` rows: the uniform
    model (``m = 0``).
    """
    X = np.asarray(X, dtype=np.float64)
    n, d = X.shape
    if n < options.min_samples:
        empty = MixtureParams(np.zeros(0), np.zeros((0, d)), np.zeros((0, d, d)))
        return FitResult(empty, 0.0, {})
    m_max = max(1, min(options.max_components, n // options.min_samples_per_component))
    scores: dict[int, float] = {}
    best_m, best_score, since_best = 1, -math.inf, 0
    if options.selection == "cv":
        folds = np.array_split(rng.permutation(n), options.cv_folds)
        fold_seed = _seed(rng)
        for m in range(1, m_max + 1):
            total = 0.0
            for f, test in enumerate(folds):
                train = np.concatenate([folds[g] for g in range(len(folds)) if g != f])
                if train.size < m:
                    total = -math.inf
                    break
                gm = _fit_sklearn(X[train], m, options, fold_seed + 31 * m + f)
                total += float(np.sum(gm.score_samples(X[test])))
            scores[m] = total / n
            if scores[m] > best_score:
                best_m, best_score, since_best = m, scores[m], 0
            else:
                since_best += 1
                if since_best >= options.patience:
                    break
        final = _fit_sklearn(X, best_m, options, _seed(rng))
    else:
        final_seed = _seed(rng)
        fits: dict[int, GaussianMixture] = {}
        for m in range(1, m_max + 1):
            gm = _fit_sklearn(X, m, options, final_seed + m)
            fits[m] = gm
            scores[m] = -float(gm.bic(X)) / n
            if scores[m] > best_score:
                best_m, best_score, since_best = m, scores[m], 0
            else:
                since_best += 1
                if since_best >= options.patience:
                    break
        final = fits[best_m]
    return FitResult(_params_from_sklearn(final), 0.0, scores)


def domain_log_mass(
    params: MixtureParams,
    rep: Representation,
    n_mc: int,
    rng: np.random.Generator,
) -> float:
    """``log Z``: the log of the mixture's mass on the representation's chart domain.

    The table serves ``P = r_v p(x) / (Z h(x))``, the Bayes posterior under a model whose density on
    SO(3) is the mixture truncated to the domain and renormalised. For euler / rotvec / tangent the
    domain is a box or a ball in R^3 and ``Z`` is the fraction of mixture draws inside it (a binomial
    estimate, low variance). For quaternion the mixture lives in R^4 while the data live on the
    3-sphere, so ``Z`` is the mixture's surface integral over the hemisphere ``w >= 0``,
    ``Z = pi^2 E_Haar[p(q)]``, estimated with ``n_mc`` Haar-uniform quaternions; then
    ``P = r_v p(q) / E_Haar[p(q)]``.
    """
    if params.n_components == 0:
        return 0.0
    if rep.code == K.QUATERNION:
        q = haar_quaternions(n_mc, rng)
        lp = params.log_pdf(q)
        top = float(np.max(lp))
        return top + math.log(float(np.mean(np.exp(lp - top)))) + K.LOG_PI2
    x = params.sample(n_mc, rng)
    frac = float(np.count_nonzero(rep.in_domain(x))) / n_mc
    # a mixture almost entirely outside its chart cannot happen for data inside it; guard the log
    return math.log(max(frac, 1.0 / n_mc))


def fit_voxel(X: FloatArray, rep: Representation, options: GMMOptions, rng: np.random.Generator) -> FitResult:
    """Select, fit and calibrate (``log Z``) one voxel's mixture over coordinates ``X`` ``(n, D)``."""
    result = select_and_fit(X, options, rng)
    log_z = domain_log_mass(result.params, rep, options.domain_mc_samples, rng)
    return FitResult(result.params, log_z, result.scores)
