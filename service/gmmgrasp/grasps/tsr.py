"""Task Space Regions (Berenson et al. 2011) and TSR sets: validation, sampling, contains, distance.

A TSR is three things (Berenson's names):

* ``T0_w`` ``(4, 4)``: the TSR frame ``w`` expressed in the reference frame (for grasps, the object frame);
* ``Tw_e`` ``(4, 4)``: the end-effector (TCP) frame ``e`` expressed in ``w`` when the displacement is zero;
* ``Bw`` ``(6, 2)``: bounds ``[lower, upper]`` on the displacement ``d = (x, y, z, roll, pitch, yaw)`` of
  ``w``, translations in [m], angles in [rad].

A displacement ``d`` gives the pose ``T_ref_tcp = T0_w @ Tw(d) @ Tw_e`` with ``Tw(d) = [R(roll, pitch, yaw),
(x, y, z)]`` and ``R = Rz(yaw) @ Ry(pitch) @ Rx(roll)`` (fixed-axis roll-pitch-yaw, as in Berenson's code and
ROS; scipy's ``from_euler("xyz", ...)``). For a grasp, the base-frame pose is
``T_base_tcp = T_base_object @ T_ref_tcp``.

**Angle wrap rule.** An angle interval ``[lower, upper]`` means every angle congruent (mod 2 pi) to a value in
it. Bounds must satisfy ``lower <= upper``, ``upper - lower <= 2 pi`` and both within ``[-2 pi, 2 pi]`` (a
wider value is almost always degrees passed by mistake). ``[-pi, pi]`` is a full turn. A pitch interval
wider than ``[-pi/2, pi/2]`` is legal but covers some rotations twice (roll-pitch-yaw is a double cover
there); uniform sampling then over-weights them, as in Berenson's sampler.

**Volume of a TSR** (for sampling a set in proportion to volume): ``prod_i max(upper_i - lower_i,
resolution_i)`` with a resolution per dimension (``TSRVolumeOptions``, default 0.01 m and 0.1 rad). A
zero-width dimension then counts as one "resolution cell" instead of making the volume zero, so a set
mixing a 2-D TSR (height x yaw) and a 1-D TSR (yaw only) gets a sensible split: the 2-D one weighs
``height / 0.01 m`` times more. An explicit per-TSR weight in ``TSRSet`` overrides the volume.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np
import numpy.typing as npt
from pydantic import BaseModel, ConfigDict, Field

from gmmgrasp.errors import InvalidInputError
from gmmgrasp.grasps._kernels import compose_kernel, sample_compose_kernel
from gmmgrasp.se3 import FloatArray, as_float_array, invert_transforms, validate_transforms

IntArray = npt.NDArray[np.int64]
BoolArray = npt.NDArray[np.bool_]

TWO_PI = 2.0 * math.pi
DIM_NAMES = ("x", "y", "z", "roll", "pitch", "yaw")
#: Slack for membership tests, in [m] for translations and [rad] for angles (round-off of composed poses).
CONTAINS_TOLERANCE = 1e-6
# cos(pitch) below this is treated as the roll-pitch-yaw singularity (pitch = +-pi/2), where only
# roll -+ yaw is defined; the generic decomposition there loses digits as 1e-16 / cos(pitch).
_SINGULAR_COS = 1e-6


class TSRVolumeOptions(BaseModel):
    """How a TSR's volume is measured when a set is sampled in proportion to volume."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    translation_resolution: float = Field(
        default=0.01, gt=0.0, description="width a zero-width translation bound counts as, [m]"
    )
    rotation_resolution: float = Field(
        default=0.1, gt=0.0, description="width a zero-width angle bound counts as, [rad]"
    )


# ---------------------------------------------------------------------------------------------------------
# roll-pitch-yaw <-> rotation matrices, vectorised


def rpy_to_matrices(rpy: FloatArray) -> FloatArray:
    """Rotation matrices ``(N, 3, 3)`` ``Rz(yaw) @ Ry(pitch) @ Rx(roll)`` from ``(N, 3)`` angles in [rad]."""
    cr, sr = np.cos(rpy[:, 0]), np.sin(rpy[:, 0])
    cp, sp = np.cos(rpy[:, 1]), np.sin(rpy[:, 1])
    cy, sy = np.cos(rpy[:, 2]), np.sin(rpy[:, 2])
    R = np.empty((rpy.shape[0], 3, 3))
    R[:, 0, 0] = cp * cy
    R[:, 0, 1] = sr * sp * cy - cr * sy
    R[:, 0, 2] = cr * sp * cy + sr * sy
    R[:, 1, 0] = cp * sy
    R[:, 1, 1] = sr * sp * sy + cr * cy
    R[:, 1, 2] = cr * sp * sy - sr * cy
    R[:, 2, 0] = -sp
    R[:, 2, 1] = sr * cp
    R[:, 2, 2] = cr * cp
    return R


def matrices_to_rpy(R: FloatArray) -> FloatArray:
    """The principal roll-pitch-yaw ``(N, 3)`` (pitch in ``[-pi/2, pi/2]``) of rotations ``(N, 3, 3)``.

    The other solution of a non-singular rotation is ``(roll + pi, pi - pitch, yaw + pi)``. At the
    singularity (``|pitch| = pi/2``) yaw is set to 0 and roll carries the whole free angle.
    """
    pitch = -np.arcsin(np.clip(R[:, 2, 0], -1.0, 1.0))
    singular = np.hypot(R[:, 0, 0], R[:, 1, 0]) < _SINGULAR_COS
    roll = np.arctan2(R[:, 2, 1], R[:, 2, 2])
    yaw = np.arctan2(R[:, 1, 0], R[:, 0, 0])
    if np.any(singular):
        # pitch = +pi/2: R = Rz(y) Ry(pi/2) Rx(r) depends on r - y; pitch = -pi/2 on r + y. With y = 0 the
        # remaining angle is read from the first row.
        up = R[:, 2, 0] < 0.0
        roll_up = np.arctan2(R[:, 0, 1], R[:, 0, 2])
        roll_down = np.arctan2(-R[:, 0, 1], -R[:, 0, 2])
        roll = np.where(singular, np.where(up, roll_up, roll_down), roll)
        yaw = np.where(singular, 0.0, yaw)
    return np.stack([roll, pitch, yaw], axis=1)


def _angle_excess(a: FloatArray, lower: FloatArray, width: FloatArray) -> FloatArray:
    """Circular distance [rad] from angles ``a`` to the arcs ``[lower, lower + width]`` (0 inside)."""
    rel = (a - lower) % TWO_PI  # in [0, 2 pi)
    past_upper = rel - width
    return np.where(past_upper <= 0.0, 0.0, np.minimum(past_upper, TWO_PI - rel))


def _stack_transforms(R: FloatArray, p: FloatArray) -> FloatArray:
    T = np.zeros((R.shape[0], 4, 4))
    T[:, :3, :3] = R
    T[:, :3, 3] = p
    T[:, 3, 3] = 1.0
    return T


# ---------------------------------------------------------------------------------------------------------
# TSR


def validate_bounds(Bw: object, name: str = "Bw") -> FloatArray:
    """Check a ``(6, 2)`` bound matrix (rows x, y, z [m], roll, pitch, yaw [rad]); see the wrap rule."""
    try:
        arr = np.array(Bw, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise InvalidInputError(f"{name}: not a numeric array ({exc})", field=name) from exc
    if arr.shape != (6, 2):
        raise InvalidInputError(
            f"{name}: expected shape (6, 2) (rows x, y, z, roll, pitch, yaw; columns lower, upper), "
            f"got {arr.shape}",
            field=name,
        )
    for i, dim in enumerate(DIM_NAMES):
        lo, hi = arr[i]
        if not (math.isfinite(lo) and math.isfinite(hi)):
            raise InvalidInputError(f"{name}: {dim} bounds must be finite, got [{lo}, {hi}]", field=name)
        if lo > hi:
            raise InvalidInputError(f"{name}: {dim} lower bound {lo:g} > upper bound {hi:g}", field=name)
        if i >= 3:
            if abs(lo) > TWO_PI + 1e-9 or abs(hi) > TWO_PI + 1e-9:
                raise InvalidInputError(
                    f"{name}: {dim} bounds [{lo:g}, {hi:g}] must lie within [-2pi, 2pi] rad "
                    "(angles are in radians, not degrees)",
                    field=name,
                )
            if hi - lo > TWO_PI + 1e-9:
                raise InvalidInputError(
                    f"{name}: {dim} interval [{lo:g}, {hi:g}] is wider than a full turn (2pi rad)",
                    field=name,
                )
    arr.setflags(write=False)
    return arr


@dataclass(frozen=True, eq=False)
class TSR:
    """One Task Space Region. Immutable; build with ``TSR.from_arrays`` (validates).

    ``T0_w`` ``(4, 4)`` is the TSR frame in the reference (object) frame, ``Tw_e`` ``(4, 4)`` the TCP in the
    TSR frame, ``Bw`` ``(6, 2)`` the displacement bounds (x, y, z [m], roll, pitch, yaw [rad]); ``name`` is
    a free label (templates use it: ``"side"``, ``"top"``, ``"+x/close-y"``...).
    """

    T0_w: FloatArray = field(repr=False)
    Tw_e: FloatArray = field(repr=False)
    Bw: FloatArray
    name: str = ""
    # Derived, cached: inverses used by contains/distance.
    Tw_0: FloatArray = field(repr=False, init=False)
    Te_w: FloatArray = field(repr=False, init=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "Tw_0", invert_transforms(self.T0_w[None])[0])
        object.__setattr__(self, "Te_w", invert_transforms(self.Tw_e[None])[0])
        for arr in (self.T0_w, self.Tw_e, self.Bw, self.Tw_0, self.Te_w):
            arr.setflags(write=False)

    @classmethod
    def from_arrays(cls, T0_w: object, Tw_e: object, Bw: object, name: str = "") -> TSR:
        """Validate and build: rigid ``(4, 4)`` transforms, finite bounds with lower <= upper (wrap rule)."""
        t0w = validate_transforms(T0_w, "T0_w")
        twe = validate_transforms(Tw_e, "Tw_e")
        if t0w.shape[0] != 1 or twe.shape[0] != 1:
            raise InvalidInputError("T0_w and Tw_e must each be a single (4, 4) transform")
        return cls(T0_w=t0w[0].copy(), Tw_e=twe[0].copy(), Bw=validate_bounds(Bw).copy(), name=name)

    @property
    def lower(self) -> FloatArray:
        """Lower bounds ``(6,)``."""
        return self.Bw[:, 0]

    @property
    def upper(self) -> FloatArray:
        """Upper bounds ``(6,)``."""
        return self.Bw[:, 1]

    @property
    def free_dims(self) -> tuple[str, ...]:
        """Names of the dimensions with a non-zero width."""
        return tuple(d for d, lo, hi in zip(DIM_NAMES, self.lower, self.upper, strict=True) if hi > lo)

    def volume(self, options: TSRVolumeOptions | None = None) -> float:
        """``prod_i max(width_i, resolution_i)``, in [m^3 rad^3] (module docstring)."""
        opts = options or TSRVolumeOptions()
        res = np.array([opts.translation_resolution] * 3 + [opts.rotation_resolution] * 3)
        return float(np.prod(np.maximum(self.upper - self.lower, res)))

    def sample_displacements(self, n: int, rng: np.random.Generator) -> FloatArray:
        """``n`` displacements ``(n, 6)`` uniform in ``Bw`` (Berenson's uniform TSR sampling)."""
        return self.lower + rng.random((n, 6)) * (self.upper - self.lower)

    def displacements_to_transforms(self, d: object) -> FloatArray:
        """Poses ``T_ref_tcp`` ``(N, 4, 4)`` for displacements ``(N, 6)`` (not checked against ``Bw``)."""
        disp = as_float_array(d, (6,), "displacement")
        Rd = rpy_to_matrices(disp[:, 3:])
        R = self.T0_w[:3, :3] @ Rd @ self.Tw_e[:3, :3]
        p = (disp[:, :3] + Rd @ self.Tw_e[:3, 3]) @ self.T0_w[:3, :3].T + self.T0_w[:3, 3]
        return _stack_transforms(R, p)

    def sample(self, n: int, rng: np.random.Generator) -> FloatArray:
        """``n`` poses ``T_ref_tcp`` ``(n, 4, 4)`` uniform in the TSR's displacement box."""
        return self.displacements_to_transforms(self.sample_displacements(n, rng))

    def transforms_to_w(self, T_ref_tcp: object) -> FloatArray:
        """``Tw(d)`` ``(N, 4, 4)`` of poses: ``T0_w^-1 @ T_ref_tcp @ Tw_e^-1``."""
        T = as_float_array(T_ref_tcp, (4, 4), "T_ref_tcp")
        return np.asarray(self.Tw_0 @ T @ self.Te_w, dtype=np.float64)

    def excess(self, T_ref_tcp: object) -> FloatArray:
        """Per pose, the displacement ``(N, 6)`` outside ``Bw`` (0 where inside), [m] and [rad].

        Both roll-pitch-yaw solutions of each pose are tried and the one closer to the box is kept (per
        pose, by the norm of the angle part); at the singularity the free angle is split optimally.
        """
        Tw = self.transforms_to_w(T_ref_tcp)
        xyz = Tw[:, :3, 3]
        lo, hi = self.lower, self.upper
        dxyz = np.where(xyz < lo[:3], xyz - lo[:3], np.where(xyz > hi[:3], xyz - hi[:3], 0.0))
        d_ang = _rpy_excess(Tw[:, :3, :3], lo[3:], hi[3:] - lo[3:])
        return np.concatenate([dxyz, d_ang], axis=1)

    def contains(self, T_ref_tcp: object, tol: float = CONTAINS_TOLERANCE) -> BoolArray:
        """Per pose ``(N,)``: inside the TSR, within ``tol`` ([m] and [rad]) per dimension."""
        return np.asarray(np.all(np.abs(self.excess(T_ref_tcp)) <= tol, axis=1))

    def distance(self, T_ref_tcp: object, angle_weight: float = 1.0) -> FloatArray:
        """Berenson's distance to the TSR per pose ``(N,)``.

        Map each pose into the ``w`` frame (``T0_w^-1 T Tw_e^-1``), read its (x, y, z, roll, pitch, yaw),
        and take the Euclidean norm of the part outside ``Bw`` (angles on the circle, best of the two
        roll-pitch-yaw solutions). Mixed units: ``angle_weight`` is the [m] one [rad] counts as (Berenson
        uses 1). Zero exactly on the TSR.
        """
        e = self.excess(T_ref_tcp)
        e[:, 3:] *= angle_weight
        return np.asarray(np.linalg.norm(e, axis=1))


def _rpy_excess(Rw: FloatArray, lower: FloatArray, width: FloatArray) -> FloatArray:
    """Angle part of ``TSR.excess``: ``(N, 3)`` circular excess of the best roll-pitch-yaw solution."""
    rpy1 = matrices_to_rpy(Rw)
    rpy2 = np.stack([rpy1[:, 0] + math.pi, math.pi - rpy1[:, 1], rpy1[:, 2] + math.pi], axis=1)
    e1 = _angle_excess(rpy1, lower, width)
    e2 = _angle_excess(rpy2, lower, width)
    best = np.where((np.sum(e1**2, axis=1) <= np.sum(e2**2, axis=1))[:, None], e1, e2)
    singular = np.hypot(Rw[:, 0, 0], Rw[:, 1, 0]) < _SINGULAR_COS
    if np.any(singular):
        best[singular] = _singular_excess(Rw[singular], rpy1[singular], lower, width)
    return best


def _singular_excess(Rw: FloatArray, rpy: FloatArray, lower: FloatArray, width: FloatArray) -> FloatArray:
    """Excess at pitch = +-pi/2, where only ``c = roll - s*yaw`` is fixed (``s = +1`` up, ``-1`` down).

    The pose is inside when some (roll, yaw) in the box gives ``c``: ``c`` must lie (mod 2 pi) in the
    interval ``[r_lo - s*y_hi, r_hi - s*y_lo]`` (for ``s = +1``; mirrored for ``-1``). The excess of
    ``c`` is put on roll; pitch's excess is the usual one.
    """
    s = np.where(Rw[:, 2, 0] < 0.0, 1.0, -1.0)  # pitch = +pi/2 when R[2, 0] = -1
    c = rpy[:, 0]  # with yaw = 0, the decomposition's roll is the combination
    r_lo, y_lo = lower[0], lower[2]
    r_w, y_w = width[0], width[2]
    c_lo = np.where(s > 0, r_lo - (y_lo + y_w), r_lo + y_lo)
    c_w = np.minimum(r_w + y_w, TWO_PI)
    out = np.zeros((Rw.shape[0], 3))
    out[:, 0] = _angle_excess(c, c_lo, np.full_like(c, c_w))
    # pitch is +-pi/2 exactly here; either representation of it (p or pi - p is the same value)
    pitch = rpy[:, 1:2]
    out[:, 1] = _angle_excess(pitch, lower[1:2], width[1:2])[:, 0]
    return out


# ---------------------------------------------------------------------------------------------------------
# TSR sets


@dataclass(frozen=True, eq=False)
class TSRSet:
    """A union of TSRs, sampled in proportion to ``weights`` (default: each TSR's volume).

    Build with ``TSRSet.from_tsrs``; an empty set is an error. The stacked arrays (``T0_w`` ``(K, 4, 4)``,
    ``Tw_e`` ``(K, 4, 4)``, ``lower``/``upper`` ``(K, 6)``) make sampling one vectorised pass.
    """

    tsrs: tuple[TSR, ...]
    weights: FloatArray
    T0_w: FloatArray = field(repr=False)
    Tw_e: FloatArray = field(repr=False)
    lower: FloatArray = field(repr=False)
    upper: FloatArray = field(repr=False)
    _cdf: FloatArray = field(repr=False, init=False)
    _Tw_e_c: FloatArray = field(repr=False, init=False)
    _lower_c: FloatArray = field(repr=False, init=False)
    _upper_c: FloatArray = field(repr=False, init=False)
    _cdf_c: FloatArray = field(repr=False, init=False)

    def __post_init__(self) -> None:
        cdf = np.cumsum(self.weights)
        cdf.setflags(write=False)
        object.__setattr__(self, "_cdf", cdf)
        # the kernels take writeable C arrays (one numba specialisation); keep private copies
        object.__setattr__(self, "_Tw_e_c", np.ascontiguousarray(self.Tw_e, dtype=np.float64).copy())
        object.__setattr__(self, "_lower_c", np.ascontiguousarray(self.lower, dtype=np.float64).copy())
        object.__setattr__(self, "_upper_c", np.ascontiguousarray(self.upper, dtype=np.float64).copy())
        object.__setattr__(self, "_cdf_c", np.array(cdf, dtype=np.float64))

    @classmethod
    def from_tsrs(
        cls,
        tsrs: Sequence[TSR],
        weights: Sequence[float] | None = None,
        volume_options: TSRVolumeOptions | None = None,
    ) -> TSRSet:
        """A set of TSRs; ``weights`` (non-negative, one per TSR) override the volume rule."""
        items = tuple(tsrs)
        if not items:
            raise InvalidInputError(
                "TSR set is empty: give at least one TSR (or a template that fits the gripper)"
            )
        for i, t in enumerate(items):
            if not isinstance(t, TSR):
                raise InvalidInputError(f"TSR set item {i} is a {type(t).__name__}, not a TSR")
        if weights is None:
            w = np.array([t.volume(volume_options) for t in items], dtype=np.float64)
        else:
            w = np.array(weights, dtype=np.float64).reshape(-1)
            if w.shape != (len(items),):
                raise InvalidInputError(f"TSR set: {w.size} weights for {len(items)} TSRs", field="weights")
            if not np.all(np.isfinite(w)) or np.any(w < 0.0):
                raise InvalidInputError("TSR set: weights must be finite and >= 0", field="weights")
        total = float(w.sum())
        if not total > 0.0:
            raise InvalidInputError("TSR set: weights sum to zero, nothing to sample", field="weights")
        w = w / total
        T0_w = np.stack([t.T0_w for t in items])
        Tw_e = np.stack([t.Tw_e for t in items])
        lower = np.stack([t.lower for t in items])
        upper = np.stack([t.upper for t in items])
        for arr in (w, T0_w, Tw_e, lower, upper):
            arr.setflags(write=False)
        return cls(tsrs=items, weights=w, T0_w=T0_w, Tw_e=Tw_e, lower=lower, upper=upper)

    def __len__(self) -> int:
        return len(self.tsrs)

    def sample_displacements(self, n: int, rng: np.random.Generator) -> tuple[IntArray, FloatArray]:
        """``n`` draws: TSR index ``(n,)`` (in proportion to weight), displacement ``(n, 6)`` in its box."""
        if len(self.tsrs) == 1:
            idx = np.zeros(n, dtype=np.int64)
        else:
            # inverse-CDF on the cumulative weights: same law as Generator.choice(p=...), cheaper per call
            idx = np.minimum(np.searchsorted(self._cdf, rng.random(n), side="right"), len(self.tsrs) - 1)
        lo = self.lower[idx]
        d = lo + rng.random((n, 6)) * (self.upper[idx] - lo)
        return idx.astype(np.int64, copy=False), d

    def displacements_to_transforms(
        self, idx: IntArray, d: FloatArray, T_base_ref: FloatArray | None = None
    ) -> FloatArray:
        """Poses ``(N, 4, 4)`` ``T_base_ref @ T0_w[idx] @ Tw(d) @ Tw_e[idx]`` (default: no ``T_base_ref``)."""
        # a fresh writeable array either way, so the kernel compiles for one array type only
        T_base_w = (
            self.T0_w.copy() if T_base_ref is None else np.asarray(T_base_ref @ self.T0_w, dtype=np.float64)
        )
        out = np.empty((idx.shape[0], 4, 4))
        compose_kernel(
            np.ascontiguousarray(T_base_w, dtype=np.float64),
            self._Tw_e_c,
            np.ascontiguousarray(idx, dtype=np.int64),
            np.ascontiguousarray(d, dtype=np.float64),
            out,
        )
        return out

    def sample(
        self, n: int, rng: np.random.Generator, T_base_ref: FloatArray | None = None
    ) -> tuple[FloatArray, IntArray]:
        """``n`` uniform poses ``(n, 4, 4)`` (base frame if ``T_base_ref`` is given) and their TSR indices."""
        T, idx, _ = self.sample_with_displacements(n, rng, T_base_ref)
        return T, idx

    def sample_with_displacements(
        self, n: int, rng: np.random.Generator, T_base_ref: FloatArray | None = None
    ) -> tuple[FloatArray, IntArray, FloatArray]:
        """Poses ``(n, 4, 4)``, TSR indices ``(n,)`` and displacements ``(n, 6)`` in one compiled pass.

        Draws ``rng.random((n, 7))`` (TSR choice by inverse CDF, then the displacement), so it follows the
        same law as ``sample_displacements`` + ``displacements_to_transforms``, without the temporaries.
        """
        T_base_w = (
            self.T0_w.copy() if T_base_ref is None else np.asarray(T_base_ref @ self.T0_w, dtype=np.float64)
        )
        u = rng.random((n, 7))
        idx = np.empty(n, dtype=np.int64)
        d = np.empty((n, 6))
        out = np.empty((n, 4, 4))
        sample_compose_kernel(
            np.ascontiguousarray(T_base_w),
            self._Tw_e_c,
            self._lower_c,
            self._upper_c,
            self._cdf_c,
            u,
            idx,
            d,
            out,
        )
        return out, idx, d

    def contains(self, T_ref_tcp: object, tol: float = CONTAINS_TOLERANCE) -> BoolArray:
        """Per pose ``(N,)``: inside at least one TSR of the set."""
        T = as_float_array(T_ref_tcp, (4, 4), "T_ref_tcp")
        inside = np.zeros(T.shape[0], dtype=bool)
        for t in self.tsrs:  # K is a handful; the per-pose work is vectorised
            inside |= t.contains(T, tol)
        return inside

    def distance(self, T_ref_tcp: object, angle_weight: float = 1.0) -> FloatArray:
        """Per pose ``(N,)``: distance to the nearest TSR of the set (``TSR.distance``)."""
        T = as_float_array(T_ref_tcp, (4, 4), "T_ref_tcp")
        return np.asarray(np.min(np.stack([t.distance(T, angle_weight) for t in self.tsrs]), axis=0))
