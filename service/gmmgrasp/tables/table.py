"""The loaded reachability table: vectorised queries and per-voxel mixtures for the samplers.

Usage::

    from gmmgrasp.tables import load_table
    table = load_table("tables/panda.npz", robot)      # every check; TableError names file + check
    q = table.query(T_base_tcp)                        # (N, 4, 4) -> ReachabilityQuery
    q.probability                                      # (N,) calibrated P(reachable | pose) in [0, 1]
    gmm = table.voxel_gmm(np.array([0.4, 0.0, 0.3]))   # one voxel's mixture, or None
"""

from __future__ import annotations

import threading
from dataclasses import dataclass
from pathlib import Path
from typing import Any, NoReturn

import numpy as np
import numpy.typing as npt

from gmmgrasp.errors import InvalidInputError, TableError
from gmmgrasp.reachability import _kernels as K  # noqa: N812  # K reads as the kernels' namespace
from gmmgrasp.reachability.gmm import MixtureParams, kernel_arrays, pack_lower, unpack_lower
from gmmgrasp.reachability.representations import Representation, get_representation
from gmmgrasp.reachability.sampling import quaternions_to_matrices
from gmmgrasp.robots.model import Robot
from gmmgrasp.se3 import Poses
from gmmgrasp.tables.format import POST_MODEL_FORMAT, read_table_file
from gmmgrasp.tables.grid import VoxelGrid
from gmmgrasp.tables.lookup import OrientationLookup
from gmmgrasp.tables.postmodel import PostModel, load_post_model

FloatArray = npt.NDArray[np.float64]
IntArray = npt.NDArray[np.int64]
BoolArray = npt.NDArray[np.bool_]


@dataclass(frozen=True, eq=False)
class ReachabilityQuery:
    """The answer for a batch of ``N`` poses (all arrays ``(N,)``).

    * ``probability``: calibrated P(reachable | pose): the Bayes estimate clip(r_v p(x) / (Z_v h(x)),
      0, 1) (or its complement form in mostly reachable voxels), passed through the table's
      isotonic recalibration when it has one (``calib_x`` / ``calib_y``), in format 2 the score maps
      through the interpolation, in format 3 corrected by the post-model too
      (``gmmgrasp.tables.postmodel``); 0 outside the workspace;
    * ``density``: the raw mixture density p(x) in the table's representation coordinates (the
      paper's threshold classifier); 0 outside the workspace;
    * ``in_workspace``: the pose's voxel has a model (non-empty voxel);
    * ``voxel``: flat voxel index, ``-1`` outside the grid.
    """

    probability: FloatArray
    density: FloatArray
    in_workspace: BoolArray
    voxel: IntArray


@dataclass(frozen=True, eq=False)
class VoxelGMM:
    """One voxel's model, for samplers that draw orientations from it (e.g. the paper's sampler).

    ``params`` is the mixture in ``representation`` coordinates (``weights`` ``(m,)``, ``means``
    ``(m, D)``, ``covariances`` / ``chol`` ``(m, D, D)``); ``m == 0`` means the uniform (Haar)
    model. ``q_ref`` (x, y, z, w) / ``R_ref`` is the tangent chart's reference rotation (identity for
    the other representations): ``R = representation.from_coords(x, q_ref)``. ``complement`` is the
    mixture of the voxel's unreachable orientations (mostly reachable voxels only, else None),
    from which the table computes the calibrated probability of such voxels; for a pose's
    probability call ``ReachabilityTable.query``.
    """

    voxel: int
    slot: int
    lower_corner: FloatArray
    center: FloatArray
    resolution: float
    representation: Representation
    params: MixtureParams
    r_v: float
    log_z: float
    q_ref: FloatArray
    complement: MixtureParams | None = None
    complement_log_z: float = 0.0

    @property
    def weights(self) -> FloatArray:
        return self.params.weights

    @property
    def means(self) -> FloatArray:
        return self.params.means

    @property
    def covariances(self) -> FloatArray:
        return self.params.covariances

    @property
    def chol(self) -> FloatArray:
        return self.params.chol

    @property
    def R_ref(self) -> FloatArray:  # noqa: N802  # a rotation matrix, named like one
        R: FloatArray = quaternions_to_matrices(self.q_ref[None])[0]
        return R

    def to_coords(self, R: FloatArray) -> FloatArray:
        """Coordinates ``(N, D)`` of rotations ``(N, 3, 3)`` in this voxel's chart."""
        return self.representation.to_coords(R, self.q_ref)

    def from_coords(self, x: FloatArray) -> FloatArray:
        """Rotations ``(N, 3, 3)`` from this voxel's chart coordinates ``(N, D)``."""
        return self.representation.from_coords(x, self.q_ref)

    def sample_coords(self, n: int, rng: np.random.Generator) -> FloatArray:
        """``n`` draws ``(n, D)`` from the voxel's mixture (Haar draws for the uniform model)."""
        if self.params.n_components == 0:
            from gmmgrasp.reachability.sampling import haar_rotations

            return self.to_coords(haar_rotations(n, rng))
        return self.params.sample(n, rng)

    def sample_rotations(self, n: int, rng: np.random.Generator) -> FloatArray:
        """``n`` rotations ``(n, 3, 3)`` drawn from the voxel's mixture."""
        return self.from_coords(self.sample_coords(n, rng))


class ReachabilityTable:
    """A verified, loaded table; immutable and safe to share between threads.

    Attributes: ``robot_name``, ``model_hash``, ``representation`` (its name; the object is
    ``rep``), ``resolution`` [m], ``grid`` (``VoxelGrid``), ``metadata`` (the file's JSON, dict),
    ``path`` (or None for an in-memory table), ``n_slots`` (non-empty voxels).
    """

    def __init__(
        self, arrays: dict[str, npt.NDArray[Any]], metadata: dict[str, Any], path: Path | None
    ) -> None:
        self.path = path
        self.metadata = metadata
        self.robot_name: str = metadata["robot_name"]
        self.model_hash: str = metadata["model_hash"]
        where = path if path is not None else "<memory>"
        try:
            self.rep = get_representation(metadata["representation"])
        except InvalidInputError as exc:
            raise TableError(where, "metadata", str(exc)) from exc
        self.representation: str = self.rep.name
        shape = tuple(int(s) for s in arrays["grid_shape"])
        if len(shape) != 3 or min(shape) < 1:
            raise TableError(where, "consistency", f"bad grid shape {shape}")
        self.grid = VoxelGrid(
            np.asarray(arrays["grid_origin"], dtype=np.float64),
            float(arrays["grid_resolution"]),
            (shape[0], shape[1], shape[2]),
        )
        self.resolution = self.grid.resolution
        self._check_consistency(arrays, where)
        self.voxel_slot = np.ascontiguousarray(arrays["voxel_slot"], dtype=np.int32)
        self.voxel_attempts = np.asarray(arrays["voxel_attempts"])
        self.voxel_reachable = np.asarray(arrays["voxel_reachable"])
        self.slot_voxel = np.asarray(arrays["slot_voxel"], dtype=np.int64)
        self.slot_r = np.asarray(arrays["slot_r"], dtype=np.float64)
        self.slot_log_z = np.asarray(arrays["slot_log_z"], dtype=np.float64)
        q = np.asarray(arrays["slot_ref_quat"], dtype=np.float64)
        self.slot_ref_quat = (
            np.ascontiguousarray(q / np.linalg.norm(q, axis=1, keepdims=True)) if q.size else q
        )
        self.slot_n_components = np.asarray(arrays["slot_n_components"], dtype=np.int64)
        # The mixtures stay in the file's float32 where the kernels read them as such: weights (the
        # kernels take log_coef) and means (widened exactly inside the kernels), and the Cholesky factors
        # as packed lower triangles (``voxel_gmm`` widens one voxel's: the very values a float64 copy
        # holds); the precision factors are float64, packed. 52 MB less for the three shipped tables.
        self._weights = np.asarray(arrays["weights"])
        self._means = np.ascontiguousarray(arrays["means"])
        self._chol = pack_lower(np.asarray(arrays["chol"]))
        self._log_coef, self._kmeans, self._prec = kernel_arrays(
            self._weights, self._means, np.asarray(arrays["chol"]), fast_inverse=True
        )
        with np.errstate(divide="ignore"):
            self._log_scale = np.ascontiguousarray(np.log(self.slot_r) - self.slot_log_z)
        self._uniform = np.ascontiguousarray(self.slot_n_components == 0)
        self.slot_c_n_components = np.ascontiguousarray(arrays["slot_c_n_components"], dtype=np.int64)
        self.slot_c_log_z = np.asarray(arrays["slot_c_log_z"], dtype=np.float64)
        self._c_weights = np.asarray(arrays["c_weights"])
        self._c_means = np.ascontiguousarray(arrays["c_means"])
        self._c_chol = pack_lower(np.asarray(arrays["c_chol"]))
        # forward substitution as for the reachable mixture (LAPACK's batched inv took ~0.2 s of a start
        # for baxter_left's; the two differ in the last bits: probabilities by <= 3e-15)
        self._c_log_coef, self._c_kmeans, self._c_prec = kernel_arrays(
            self._c_weights, self._c_means, np.asarray(arrays["c_chol"]), fast_inverse=True
        )
        with np.errstate(divide="ignore"):
            self._c_log_scale = np.ascontiguousarray(np.log1p(-self.slot_r) - self.slot_c_log_z)
        self._r_v = np.ascontiguousarray(self.slot_r)
        self.calib_x = np.ascontiguousarray(arrays["calib_x"], dtype=np.float64)
        self.calib_y = np.ascontiguousarray(arrays["calib_y"], dtype=np.float64)
        #: ``metadata["query"]["position"] == "simplex"`` (format 2): the probability is interpolated
        #: between 4 of the 8 voxel centres around a pose (``_kernels.interpolated_probability``); else
        #: the pose's own voxel answers (format 1).
        query_meta = metadata.get("query")
        self.interpolate = isinstance(query_meta, dict) and query_meta.get("position") == "simplex"
        self._shape = np.asarray(self.grid.shape, dtype=np.int64)
        #: The post-model correcting P (format 3, ``gmmgrasp.tables.postmodel``), or None.
        self.post_model: PostModel | None = _post_model(arrays, metadata, where, self.interpolate)
        self._lookup: OrientationLookup | None = None
        self._lookup_lock = threading.Lock()

    @property
    def n_slots(self) -> int:
        return int(self.slot_r.shape[0])

    @property
    def accuracy(self) -> dict[str, Any] | None:
        acc = self.metadata.get("accuracy")
        return acc if isinstance(acc, dict) else None

    def _check_consistency(self, a: dict[str, npt.NDArray[Any]], where: Path | str) -> None:
        """Shapes, index maps and value ranges of a table's arrays: a ``TableError`` names the first
        violated rule (checked before any array is used, so a bad file never reaches a kernel)."""
        _check_slots(a, self.grid.size, self.rep, where)
        _check_mixture(a, "", where)
        _check_mixture(a, "c_", where)
        version = self.metadata.get("format_version", 1)
        _check_calibration(a, where, version if isinstance(version, int) else 1)
        if "post_nodes" in a and (not isinstance(version, int) or version < POST_MODEL_FORMAT):
            _fail(where, f"a post-model needs format version {POST_MODEL_FORMAT}")

    def query(self, T_base_tcp: FloatArray) -> ReachabilityQuery:
        """Reachability of a batch of poses ``T_base_tcp`` ``(N, 4, 4)`` (a single ``(4, 4)`` is lifted).

        Vectorised: one compiled pass over the batch. Rotations are assumed proper (callers from the
        wire validate them); NaN or infinite entries raise ``InvalidInputError``.
        """
        T = np.asarray(T_base_tcp, dtype=np.float64)
        if T.shape == (4, 4):
            T = T[None]
        if T.ndim != 3 or T.shape[1:] != (4, 4):
            raise InvalidInputError(
                f"T_base_tcp: expected shape (N, 4, 4), got {T.shape}", field="T_base_tcp"
            )
        T = np.ascontiguousarray(T)
        if not np.isfinite(T).all():
            raise InvalidInputError("T_base_tcp: contains NaN or infinite values", field="T_base_tcp")
        return self.query_poses(Poses(T))

    def query_poses(self, T: Poses) -> ReachabilityQuery:
        """``query`` of poses checked at the boundary (``gmmgrasp.se3.Poses``): no check again."""
        n = T.shape[0]
        probability = np.empty(n)
        log_density = np.empty(n)
        voxel = np.empty(n, dtype=np.int64)
        in_ws = np.empty(n, dtype=np.bool_)
        K.query_kernel(
            T,
            self.grid.origin,
            self.grid.resolution,
            self._shape,
            self.voxel_slot,
            self.rep.code,
            self.rep.dim,
            self.slot_ref_quat,
            self._log_coef,
            self._kmeans,
            self._prec,
            self._log_scale,
            self._uniform,
            self.slot_c_n_components,
            self._c_log_coef,
            self._c_kmeans,
            self._c_prec,
            self._c_log_scale,
            self._r_v,
            self.calib_x,
            self.calib_y,
            self.interpolate,
            probability,
            log_density,
            voxel,
            in_ws,
        )
        if self.post_model is not None:
            self.post_model.apply(T, probability)
        return ReachabilityQuery(probability, np.exp(log_density), in_ws, voxel)

    def query_from_frames(
        self, T_frame_base: FloatArray, T_frame_tcp: FloatArray, corrected: bool = True
    ) -> FloatArray:
        """Calibrated probability ``(N, K)`` of each TCP pose ``T_frame_tcp`` ``(K, 4, 4)`` seen from each
        base pose ``T_frame_base`` ``(N, 4, 4)``, both in one frame (a map), [m].

        The same answer as ``query`` on ``T_frame_base[n]^-1 @ T_frame_tcp[k]`` for every pair, in one
        compiled pass without the ``(N, K, 4, 4)`` temporary (base placement scores thousands of bases).
        ``corrected=False``: without the post-model (format 3), the P that the orientation lookup
        (``tables.lookup``) approximates.
        """
        Tb = np.ascontiguousarray(np.asarray(T_frame_base, dtype=np.float64))
        Tt = np.ascontiguousarray(np.asarray(T_frame_tcp, dtype=np.float64))
        self.check_frames(Tb, Tt)
        probability = np.zeros((Tb.shape[0], Tt.shape[0]))
        if probability.size == 0:
            return probability
        K.query_from_frames_kernel(
            Tb, Tt, self.grid.origin, self.grid.resolution, self._shape, self.voxel_slot, self.rep.code,
            self.rep.dim, self.slot_ref_quat, self._log_coef, self._kmeans, self._prec, self._log_scale,
            self._uniform, self.slot_c_n_components, self._c_log_coef, self._c_kmeans, self._c_prec,
            self._c_log_scale, self._r_v, self.calib_x, self.calib_y, self.interpolate, probability,
        )  # fmt: skip
        if corrected and self.post_model is not None:
            self.post_model.apply_frames(Tb, Tt, probability)
        return probability

    @staticmethod
    def check_frames(T_frame_base: FloatArray, T_frame_tcp: FloatArray) -> None:
        """``InvalidInputError`` unless both are finite ``(N, 4, 4)`` stacks."""
        for name, T in (("T_frame_base", T_frame_base), ("T_frame_tcp", T_frame_tcp)):
            if T.ndim != 3 or T.shape[1:] != (4, 4):
                raise InvalidInputError(f"{name}: expected shape (N, 4, 4), got {T.shape}", field=name)
            if not np.isfinite(T).all():
                raise InvalidInputError(f"{name}: contains NaN or infinite values", field=name)

    def orientation_lookup(self) -> OrientationLookup:
        """This table's ``OrientationLookup`` (created empty on first use, one per table; its rows are
        built by ``OrientationLookup.start_build`` or ``build``)."""
        with self._lookup_lock:
            if self._lookup is None:
                self._lookup = OrientationLookup(self)
            return self._lookup

    def voxel_index(self, position: FloatArray) -> IntArray:
        """Flat voxel index of each position ``(N, 3)`` in [m] (base frame); ``-1`` outside the grid."""
        return self.grid.index_of(position)

    def voxel_gmm(self, position: FloatArray) -> VoxelGMM | None:
        """The model of the voxel containing ``position`` ``(3,)`` [m], or None (outside / empty)."""
        p = np.asarray(position, dtype=np.float64).reshape(-1)
        if p.shape != (3,) or not np.all(np.isfinite(p)):
            raise InvalidInputError(f"position must be 3 finite numbers, got {p}", field="position")
        v = int(self.grid.index_of(p[None])[0])
        if v < 0:
            return None
        s = int(self.voxel_slot[v])
        if s < 0:
            return None
        m = int(self.slot_n_components[s])
        mc = int(self.slot_c_n_components[s])
        complement = None
        if mc >= 0:
            complement = MixtureParams(
                weights=self._c_weights[s, :mc].astype(np.float64),
                means=self._c_means[s, :mc].astype(np.float64),
                chol=unpack_lower(self._c_chol[s, :mc], self.rep.dim),
            )
        params = MixtureParams(
            weights=self._weights[s, :m].astype(np.float64),
            means=self._means[s, :m].astype(np.float64),
            chol=unpack_lower(self._chol[s, :m], self.rep.dim),
        )
        return VoxelGMM(
            voxel=v,
            slot=s,
            lower_corner=self.grid.lower_corner(np.array([v]))[0],
            center=self.grid.center(np.array([v]))[0],
            resolution=self.resolution,
            representation=self.rep,
            params=params,
            r_v=float(self.slot_r[s]),
            log_z=float(self.slot_log_z[s]),
            q_ref=self.slot_ref_quat[s].copy(),
            complement=complement,
            complement_log_z=float(self.slot_c_log_z[s]),
        )


def _post_model(
    arrays: dict[str, npt.NDArray[Any]], metadata: dict[str, Any], where: Path | str, interpolate: bool
) -> PostModel | None:
    post = load_post_model(arrays, metadata)
    if isinstance(post, str):
        _fail(where, post)
    if post is not None and not interpolate:
        _fail(where, "a post-model corrects an interpolating table only")
    return post


def _fail(where: Path | str, msg: str) -> NoReturn:
    raise TableError(where, "consistency", msg)


def _check_slots(a: dict[str, npt.NDArray[Any]], V: int, rep: Representation, where: Path | str) -> None:
    """Per-voxel and per-slot shapes, then their values (``_check_slot_values``)."""
    for name in ("voxel_slot", "voxel_attempts", "voxel_reachable"):
        if a[name].shape != (V,):
            _fail(where, f"{name} has shape {a[name].shape}, grid has {V} voxels")
    S = a["slot_r"].shape[0]
    w, mu, L = a["weights"], a["means"], a["chol"]
    if w.shape[0] != S or mu.shape[:2] != w.shape or L.shape[:2] != w.shape:
        _fail(where, f"per-slot arrays disagree: weights {w.shape}, means {mu.shape}, chol {L.shape}")
    D = mu.shape[2]
    if rep.dim != D or L.shape[2:] != (D, D):
        _fail(where, f"coordinates have dimension {D}, representation {rep.name} needs {rep.dim}")
    for name in ("slot_voxel", "slot_log_z", "slot_n_components", "slot_c_n_components", "slot_c_log_z"):
        if a[name].shape != (S,):
            _fail(where, f"{name} has shape {a[name].shape}, expected ({S},)")
    if a["slot_ref_quat"].shape != (S, 4):
        _fail(where, f"slot_ref_quat has shape {a['slot_ref_quat'].shape}, expected ({S}, 4)")
    _check_slot_values(a, V, where)


def _check_slot_values(a: dict[str, npt.NDArray[Any]], V: int, where: Path | str) -> None:
    """The voxel <-> slot maps, ``r_v``, finiteness and the reference quaternions."""
    S = a["slot_r"].shape[0]
    slot = a["voxel_slot"]
    if np.any(slot < -2) or np.any(slot >= S):
        _fail(where, "voxel_slot holds an index outside [-2, n_slots)")
    sv = a["slot_voxel"]
    if np.any(sv < 0) or np.any(sv >= V) or not np.array_equal(slot[sv], np.arange(S)):
        _fail(where, "slot_voxel and voxel_slot are not inverse maps")
    if np.count_nonzero(slot >= 0) != S:
        _fail(where, "some slots are not referenced by any voxel")
    r = a["slot_r"]
    if not np.all(np.isfinite(r)) or np.any(r <= 0) or np.any(r > 1):
        _fail(where, "slot_r must lie in (0, 1]")
    for name in ("slot_log_z", "slot_c_log_z", "slot_ref_quat"):
        if not np.all(np.isfinite(a[name])):
            _fail(where, f"{name} has non-finite entries")
    if np.any(np.linalg.norm(a["slot_ref_quat"], axis=1) < 0.5):
        _fail(where, "slot_ref_quat has non-unit quaternions")
    if np.any(a["voxel_attempts"] < a["voxel_reachable"]) or np.any(a["voxel_reachable"] < 0):
        _fail(where, "voxel_reachable must lie in [0, voxel_attempts]")


def _check_mixture(a: dict[str, npt.NDArray[Any]], prefix: str, where: Path | str) -> None:
    """The padded mixtures: ``""`` the reachable one, ``"c_"`` the complement (``-1`` components: none)."""
    what = "complement " if prefix else ""
    w, mu, L = a[f"{prefix}weights"], a[f"{prefix}means"], a[f"{prefix}chol"]
    S = a["slot_r"].shape[0]
    if w.shape[0] != S or mu.shape[:2] != w.shape or L.shape[:2] != w.shape:
        _fail(
            where,
            f"{what}arrays disagree: {prefix}weights {w.shape}, {prefix}means {mu.shape}, "
            f"{prefix}chol {L.shape}",
        )
    D = a["means"].shape[2]
    if mu.shape[2] != D or L.shape[2:] != (D, D):
        _fail(where, "complement mixture has another coordinate dimension than the reachable one")
    for name in (f"{prefix}weights", f"{prefix}means", f"{prefix}chol"):
        if not np.all(np.isfinite(a[name])):
            _fail(where, f"{name} has non-finite entries")
    m = a[f"slot_{prefix}n_components"].astype(np.int64)
    M = w.shape[1]
    if np.any(m < (-1 if prefix else 0)) or np.any(m > M):
        _fail(where, f"slot_{prefix}n_components outside [{-1 if prefix else 0}, {'Mc' if prefix else 'M'}]")
    used = np.arange(M)[None, :] < m[:, None]
    if np.any(w[~used] != 0) or np.any(w[used] <= 0):
        _fail(where, f"{what}weights must be > 0 for used components and 0 for padding")
    if not prefix:
        sums = np.where(m > 0, w.sum(axis=1), 1.0)
        if np.any(np.abs(sums - 1.0) > 1e-4):
            _fail(where, "mixture weights do not sum to 1")
    if np.any(np.diagonal(L, axis1=-2, axis2=-1)[used] <= 0):
        _fail(where, f"{what}Cholesky factors need a positive diagonal")


def _check_calibration(a: dict[str, npt.NDArray[Any]], where: Path | str, version: int = 1) -> None:
    """A Bayes-probability map (format 1) is monotone over ``[0, ...]``; a score-mode map (format 2,
    ``_kernels.SCORE_SPAN``: first knot negative) is monotone within each class's band."""
    cx, cy = a["calib_x"], a["calib_y"]
    if cx.shape != cy.shape or not (np.all(np.isfinite(cx)) and np.all(np.isfinite(cy))):
        _fail(where, "calib_x and calib_y must be finite and of equal length")
    if np.any(np.diff(cx) < 0) or np.any((cy < 0) | (cy > 1)):
        _fail(where, "the recalibration must be monotone and map into [0, 1]")
    if cx.size and cx[0] < 0:
        if version < 2:
            _fail(where, "a score-mode recalibration (first knot < 0) needs format version >= 2")
        band = np.floor((cx.astype(np.float64) + K.SCORE_SPAN) / K.SCORE_BAND)
        if np.any(band < 0) or np.any(band >= K.SCORE_CLASSES + K.POST_MAPS):
            _fail(where, "score-mode recalibration knots outside the class bands")
        every = np.arange(K.SCORE_CLASSES + K.POST_MAPS)
        if band[-1] >= K.SCORE_CLASSES and not np.all(np.isin(every, band)):
            _fail(where, "a score-mode recalibration with post-interpolation maps needs every band")
        for c in range(K.SCORE_CLASSES + K.POST_MAPS):  # the class bands, then the post-interpolation maps
            if np.any(np.diff(cy[band == c]) < 0):
                _fail(where, "the recalibration must be monotone and map into [0, 1]")
    elif np.any(np.diff(cy) < 0):
        _fail(where, "the recalibration must be monotone and map into [0, 1]")


def load_table(path: Path | str, robot: Robot | None = None) -> ReachabilityTable:
    """Load and verify a table file.

    Checks, in order: the file exists and is a readable npz (``allow_pickle=False``), metadata,
    format version, sha256 of metadata and arrays, the robot model hash (when ``robot`` is given;
    ``verify-table`` loads the robot named in the file), internal consistency. Any failure raises
    ``TableError(path, check, message)``.
    """
    path = Path(path)
    arrays, metadata = read_table_file(path)
    if robot is not None:
        check_robot(path, metadata, robot)
    return ReachabilityTable(arrays, metadata, path)


def check_robot(path: Path | str, metadata: dict[str, Any], robot: Robot) -> None:
    """``TableError`` (check ``model-hash``) unless the table's metadata names ``robot`` and its model."""
    if metadata["robot_name"] != robot.name:
        msg = f"table is for robot {metadata['robot_name']!r}, not {robot.name!r}"
        raise TableError(path, "model-hash", msg)
    if metadata["model_hash"] != robot.model_hash:
        raise TableError(
            path,
            "model-hash",
            f"table was built for model {metadata['model_hash'][:12]}, robot {robot.name!r} is "
            f"{robot.model_hash[:12]} (URDF, spec or limits changed: rebuild the table)",
        )
