from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define

T = TypeVar("T", bound="ScoreGridWire")


@_attrs_define
class ScoreGridWire:
    """The coarse score map: cell ``(ix, iy)`` centred at ``(origin_x + ix * resolution, origin_y + iy *
    resolution)`` [m]; lists are row-major in y (``index = iy * nx + ix``).

        Attributes:
            origin_x (float):
            origin_y (float):
            resolution (float): cell size, [m]
            nx (int):
            ny (int):
            score (list[float]): best score over the yaws of the free bases in the cell (0: none)
            yaw (list[float]): the yaw of that best score, [rad]
            free (list[bool]): the cell is in the region and some yaw there is clear of obstacles
    """

    origin_x: float
    origin_y: float
    resolution: float
    nx: int
    ny: int
    score: list[float]
    yaw: list[float]
    free: list[bool]

    def to_dict(self) -> dict[str, Any]:
        origin_x = self.origin_x

        origin_y = self.origin_y

        resolution = self.resolution

        nx = self.nx

        ny = self.ny

        score = self.score

        yaw = self.yaw

        free = self.free

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "origin_x": origin_x,
                "origin_y": origin_y,
                "resolution": resolution,
                "nx": nx,
                "ny": ny,
                "score": score,
                "yaw": yaw,
                "free": free,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        origin_x = d.pop("origin_x")

        origin_y = d.pop("origin_y")

        resolution = d.pop("resolution")

        nx = d.pop("nx")

        ny = d.pop("ny")

        score = cast(list[float], d.pop("score"))

        yaw = cast(list[float], d.pop("yaw"))

        free = cast(list[bool], d.pop("free"))

        score_grid_wire = cls(
            origin_x=origin_x,
            origin_y=origin_y,
            resolution=resolution,
            nx=nx,
            ny=ny,
            score=score,
            yaw=yaw,
            free=free,
        )

        return score_grid_wire
