from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

if TYPE_CHECKING:
    from ..models.vector_3 import Vector3


T = TypeVar("T", bound="VoxelTable")


@_attrs_define
class VoxelTable:
    """The table's per-voxel data, columnar, for pictures of it: index ``i`` of every list belongs to
    voxel ``voxels[i]``. Lists every voxel the build sampled (``attempts > 0``), reachable or not.

    Voxel ``(ix, iy, iz)`` covers ``origin + resolution * [i, i + 1)`` per axis (base frame); its flat
    index is ``(ix * ny + iy) * nz + iz``.

        Attributes:
            robot (str):
            table_sha256 (None | str): sha256 of the table file (also the response's ETag)
            origin (Vector3): A point or vector (``geometry_msgs/Point``), in [m] unless a field says otherwise.
            resolution (float): voxel edge length, in [m]
            nx (int):
            ny (int):
            nz (int):
            voxels (list[int]): flat voxel indices
            r_v (list[float]): reachable fraction of the voxel's IK attempts, in [0, 1]
            attempts (list[int]): IK attempts the build made in the voxel
            reachable (list[int]): attempts that IK solved
            components (list[int]): GMM components (0: uniform model, -1: no reachable pose)
            max_attempts (int | None): the build's cap on IK attempts per voxel
            target_samples (int | None): the build's target reachable orientations per voxel
    """

    robot: str
    table_sha256: str | None
    origin: Vector3
    resolution: float
    nx: int
    ny: int
    nz: int
    voxels: list[int]
    r_v: list[float]
    attempts: list[int]
    reachable: list[int]
    components: list[int]
    max_attempts: int | None
    target_samples: int | None

    def to_dict(self) -> dict[str, Any]:
        robot = self.robot

        table_sha256: str | None
        table_sha256 = self.table_sha256

        origin = self.origin.to_dict()

        resolution = self.resolution

        nx = self.nx

        ny = self.ny

        nz = self.nz

        voxels = self.voxels

        r_v = self.r_v

        attempts = self.attempts

        reachable = self.reachable

        components = self.components

        max_attempts: int | None
        max_attempts = self.max_attempts

        target_samples: int | None
        target_samples = self.target_samples

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "robot": robot,
                "table_sha256": table_sha256,
                "origin": origin,
                "resolution": resolution,
                "nx": nx,
                "ny": ny,
                "nz": nz,
                "voxels": voxels,
                "r_v": r_v,
                "attempts": attempts,
                "reachable": reachable,
                "components": components,
                "max_attempts": max_attempts,
                "target_samples": target_samples,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.vector_3 import Vector3

        d = dict(src_dict)
        robot = d.pop("robot")

        def _parse_table_sha256(data: object) -> str | None:
            if data is None:
                return data
            return cast(None | str, data)

        table_sha256 = _parse_table_sha256(d.pop("table_sha256"))

        origin = Vector3.from_dict(d.pop("origin"))

        resolution = d.pop("resolution")

        nx = d.pop("nx")

        ny = d.pop("ny")

        nz = d.pop("nz")

        voxels = cast(list[int], d.pop("voxels"))

        r_v = cast(list[float], d.pop("r_v"))

        attempts = cast(list[int], d.pop("attempts"))

        reachable = cast(list[int], d.pop("reachable"))

        components = cast(list[int], d.pop("components"))

        def _parse_max_attempts(data: object) -> int | None:
            if data is None:
                return data
            return cast(int | None, data)

        max_attempts = _parse_max_attempts(d.pop("max_attempts"))

        def _parse_target_samples(data: object) -> int | None:
            if data is None:
                return data
            return cast(int | None, data)

        target_samples = _parse_target_samples(d.pop("target_samples"))

        voxel_table = cls(
            robot=robot,
            table_sha256=table_sha256,
            origin=origin,
            resolution=resolution,
            nx=nx,
            ny=ny,
            nz=nz,
            voxels=voxels,
            r_v=r_v,
            attempts=attempts,
            reachable=reachable,
            components=components,
            max_attempts=max_attempts,
            target_samples=target_samples,
        )

        return voxel_table
