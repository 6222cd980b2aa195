"""The voxel grid of a table: an axis-aligned lattice in the robot's base frame, flat C-order indices."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from gmmgrasp.errors import InvalidInputError

FloatArray = npt.NDArray[np.float64]
IntArray = npt.NDArray[np.int64]
BoolArray = npt.NDArray[np.bool_]


@dataclass(frozen=True, eq=False)
class VoxelGrid:
    """Voxels of edge ``resolution`` [m] from ``origin`` (base frame, [m]), ``shape`` = (nx, ny, nz).

    Voxel ``(ix, iy, iz)`` covers ``origin + resolution * [i, i + 1)`` per axis; its flat index is
    ``(ix * ny + iy) * nz + iz``. ``origin`` and ``resolution`` are float32-representable, so the file
    (float32) and the build (float64) agree on every boundary.
    """

    origin: FloatArray
    resolution: float
    shape: tuple[int, int, int]

    @property
    def size(self) -> int:
        return int(self.shape[0] * self.shape[1] * self.shape[2])

    @staticmethod
    def around_ball(
        center: FloatArray,
        radius: float,
        resolution: float,
        region: tuple[float, float, float, float, float, float] | None = None,
    ) -> VoxelGrid:
        """The smallest grid aligned to multiples of ``resolution`` covering the ball ∩ ``region``.

        ``region`` is ``(xmin, xmax, ymin, ymax, zmin, zmax)`` in [m] (base frame).
        """
        if not (resolution > 0 and math.isfinite(resolution)):
            raise InvalidInputError(f"resolution must be > 0, got {resolution}", field="resolution")
        res = float(np.float32(resolution))
        lo = np.asarray(center, dtype=np.float64) - radius
        hi = np.asarray(center, dtype=np.float64) + radius
        if region is not None:
            box = np.asarray(region, dtype=np.float64).reshape(3, 2)
            if np.any(box[:, 0] >= box[:, 1]):
                raise InvalidInputError(f"region needs min < max per axis, got {region}", field="region")
            lo = np.maximum(lo, box[:, 0])
            hi = np.minimum(hi, box[:, 1])
            if np.any(lo >= hi):
                raise InvalidInputError(f"region {region} does not meet the arm's reach", field="region")
        i_lo = np.floor(lo / res + 1e-9).astype(np.int64)
        i_hi = np.ceil(hi / res - 1e-9).astype(np.int64)
        shape = np.maximum(i_hi - i_lo, 1)
        origin = (i_lo * res).astype(np.float32).astype(np.float64)
        return VoxelGrid(origin, res, (int(shape[0]), int(shape[1]), int(shape[2])))

    def unravel(self, voxel: IntArray) -> IntArray:
        """Integer coordinates ``(N, 3)`` of flat indices."""
        return np.stack(np.unravel_index(np.asarray(voxel, dtype=np.int64), self.shape), axis=-1)

    def lower_corner(self, voxel: IntArray) -> FloatArray:
        """Lower corners ``(N, 3)`` in [m] of flat voxel indices."""
        return np.asarray(self.origin + self.resolution * self.unravel(voxel), dtype=np.float64)

    def center(self, voxel: IntArray) -> FloatArray:
        """Centres ``(N, 3)`` in [m] of flat voxel indices."""
        return self.lower_corner(voxel) + 0.5 * self.resolution

    def index_of(self, position: FloatArray) -> IntArray:
        """Flat voxel index of each position ``(N, 3)`` [m]; ``-1`` outside the grid."""
        p = np.asarray(position, dtype=np.float64).reshape(-1, 3)
        f = np.floor((p - self.origin) / self.resolution)
        shape = np.asarray(self.shape)
        inside = np.all((f >= 0) & (f < shape), axis=1)
        fi = np.where(inside[:, None], f, 0).astype(np.int64)
        flat = (fi[:, 0] * self.shape[1] + fi[:, 1]) * self.shape[2] + fi[:, 2]
        return np.where(inside, flat, -1)

    def voxels_meeting_ball(
        self,
        center: FloatArray,
        radius: float,
        region: tuple[float, float, float, float, float, float] | None = None,
    ) -> BoolArray:
        """Mask ``(size,)`` of voxels that intersect the ball (and the region box, if given)."""
        lo = self.lower_corner(np.arange(self.size))
        hi = lo + self.resolution
        closest = np.clip(np.asarray(center), lo, hi)
        mask = np.einsum("ni,ni->n", closest - center, closest - center) <= radius * radius
        if region is not None:
            box = np.asarray(region, dtype=np.float64).reshape(3, 2)
            mask &= np.all((hi > box[:, 0]) & (lo < box[:, 1]), axis=1)
        return np.asarray(mask)
