"""Rotation representations for the per-voxel GMMs: coordinates, inverse maps and Haar densities.

Each representation is a chart ``x(R)`` of SO(3) into R^D with a canonical domain, its inverse
``R(x)`` and the Haar density ``h(x)`` expressed in those coordinates (Haar normalised to 1 over
SO(3)), which the table needs for the calibrated probability ``P = r_v p_gmm(x) / (Z_v h(x))``.

* ``euler``: ``(roll, pitch, yaw)`` with ``R = Rz(yaw) Ry(pitch) Rx(roll)`` (ROS RPY, scipy extrinsic
  ``"xyz"``); domain ``(-pi, pi] x [-pi/2, pi/2] x (-pi, pi]``; ``h = cos(pitch) / (8 pi^2)``.
  The paper's representation; it wraps at +-pi, which a Gaussian cannot see.
* ``rotvec``: Rodrigues rotation vector ``t u`` with ``t in [0, pi]``; domain the ball ``|x| <= pi``;
  ``h = (2 - 2 cos t) / t^2 / (8 pi^2)`` (from the Haar volume element ``4 sin^2(t/2) dt d^2u``).
* ``tangent``: ``log(R_ref^T R)`` as a rotation vector around a reference rotation ``R_ref`` (the
  voxel's mean reachable orientation), so the voxel's mass sits near 0, away from the cut locus
  ``t = pi``; Haar is bi-invariant, so ``h`` is the rotvec one.
* ``quaternion``: unit quaternion ``(x, y, z, w)`` on the hemisphere ``w >= 0``; a 4-D Gaussian
  mixture has no density on the 3-sphere, so ``h`` here is the Haar density w.r.t. the sphere's
  surface measure (``1 / pi^2``: the hemisphere has area ``pi^2``) and the table calibrates each
  voxel by the mixture's mass on the hemisphere (see ``gmm.domain_log_mass``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt
from scipy.spatial.transform import Rotation

from gmmgrasp.errors import InvalidInputError
from gmmgrasp.reachability import _kernels as K  # noqa: N812  # K reads as the kernels' namespace

FloatArray = npt.NDArray[np.float64]
BoolArray = npt.NDArray[np.bool_]

_IDENTITY_QUAT = np.array([[0.0, 0.0, 0.0, 1.0]])


@dataclass(frozen=True)
class Representation:
    """A chart of SO(3); instances are the module constants in ``REPRESENTATIONS``.

    All methods are vectorised over a batch: rotations ``(N, 3, 3)``, coordinates ``(N, dim)``;
    ``q_ref`` is the reference rotation as quaternions ``(x, y, z, w)``, ``(N, 4)`` or ``(4,)``
    (only ``tangent`` uses it; the others ignore it).
    """

    name: str
    dim: int
    code: int
    uses_reference: bool

    def _ref(self, q_ref: object, n: int) -> FloatArray:
        if not self.uses_reference or q_ref is None:
            return _IDENTITY_QUAT
        q = np.ascontiguousarray(np.asarray(q_ref, dtype=np.float64).reshape(-1, 4))
        if q.shape[0] not in (1, n):
            raise InvalidInputError(f"q_ref has {q.shape[0]} rows for {n} rotations", field="q_ref")
        unit: FloatArray = q / np.linalg.norm(q, axis=1, keepdims=True)
        return unit

    def to_coords(self, R: FloatArray, q_ref: object = None) -> FloatArray:
        """Canonical coordinates ``(N, dim)`` of rotation matrices ``R`` ``(N, 3, 3)``."""
        Rm = np.ascontiguousarray(np.asarray(R, dtype=np.float64).reshape(-1, 3, 3))
        return np.asarray(K.coords_batch(Rm, self.code, self._ref(q_ref, Rm.shape[0]), self.dim))

    def from_coords(self, x: FloatArray, q_ref: object = None) -> FloatArray:
        """Rotation matrices ``(N, 3, 3)`` from coordinates ``(N, dim)``.

        Any point of R^dim maps to a rotation (Euler angles are periodic, rotation vectors of any
        length are rotations, 4-vectors are normalised onto the sphere), which is what sampling
        from a Gaussian mixture needs.
        """
        xa = np.asarray(x, dtype=np.float64).reshape(-1, self.dim)
        if self.code == K.EULER:
            rot = Rotation.from_euler("xyz", xa)
        elif self.code == K.QUATERNION:
            norms = np.linalg.norm(xa, axis=1, keepdims=True)
            if np.any(norms < 1e-12):
                raise InvalidInputError("quaternion coordinates too close to zero", field="x")
            rot = Rotation.from_quat(xa / norms)
        elif self.code == K.ROTVEC:
            rot = Rotation.from_rotvec(xa)
        else:
            ref = self._ref(q_ref, xa.shape[0])
            rot = Rotation.from_quat(ref) * Rotation.from_rotvec(xa)
        return np.asarray(rot.as_matrix(), dtype=np.float64).reshape(-1, 3, 3)

    def log_haar_density(self, x: FloatArray) -> FloatArray:
        """Log of the Haar density at coordinates ``x`` ``(N, dim)``; ``-inf`` outside the domain."""
        xa = np.ascontiguousarray(np.asarray(x, dtype=np.float64).reshape(-1, self.dim))
        return np.asarray(K.log_haar_batch(xa, self.code))

    def in_domain(self, x: FloatArray) -> BoolArray:
        """Whether each row of ``x`` lies in the chart's canonical domain (where ``h`` is defined).

        For ``quaternion`` the "domain" is the hemisphere ``w >= 0`` of R^4 (the mixture's mass on
        the sphere itself is computed separately, see ``gmm.domain_log_mass``).
        """
        xa = np.asarray(x, dtype=np.float64).reshape(-1, self.dim)
        if self.code == K.EULER:
            return (
                (np.abs(xa[:, 0]) <= math.pi)
                & (np.abs(xa[:, 1]) <= math.pi / 2)
                & (np.abs(xa[:, 2]) <= math.pi)
            )
        if self.code == K.QUATERNION:
            return np.asarray(xa[:, 3] >= 0.0)
        return np.asarray(np.einsum("ni,ni->n", xa, xa) <= math.pi * math.pi)


EULER = Representation("euler", 3, K.EULER, False)
QUATERNION = Representation("quaternion", 4, K.QUATERNION, False)
ROTVEC = Representation("rotvec", 3, K.ROTVEC, False)
TANGENT = Representation("tangent", 3, K.TANGENT, True)

REPRESENTATIONS: dict[str, Representation] = {r.name: r for r in (EULER, QUATERNION, ROTVEC, TANGENT)}


def get_representation(name: str) -> Representation:
    """The representation called ``name``; an unknown name lists the valid ones."""
    try:
        return REPRESENTATIONS[name]
    except KeyError:
        raise InvalidInputError(
            f"unknown representation {name!r}; valid: {', '.join(REPRESENTATIONS)}", field="representation"
        ) from None


def mean_rotation_quat(R: FloatArray) -> FloatArray:
    """Chordal L2 mean of rotations ``(N, 3, 3)`` as a quaternion ``(x, y, z, w)`` with ``w >= 0``.

    The tangent representation's reference: the principal eigenvector of ``sum q q^T`` (sign-free,
    so the quaternion double cover does not matter).
    """
    q = np.asarray(Rotation.from_matrix(np.asarray(R).reshape(-1, 3, 3)).as_quat(), dtype=np.float64)
    _, vecs = np.linalg.eigh(q.T @ q)
    mean = vecs[:, -1]
    return np.asarray(mean if mean[3] >= 0 else -mean, dtype=np.float64)
