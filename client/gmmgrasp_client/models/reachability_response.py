from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define

T = TypeVar("T", bound="ReachabilityResponse")


@_attrs_define
class ReachabilityResponse:
    """Columnar answers: index ``i`` of every list belongs to ``poses[i]``.

    Attributes:
        robot (str):
        probability (list[float]): calibrated P(reachable | pose), in [0, 1]
        density (list[float]): raw GMM density at the pose (the paper's score)
        in_workspace (list[bool]): the pose's position lies in a non-empty voxel
        voxel (list[int]): flat voxel index of the pose's position, -1 outside the grid
    """

    robot: str
    probability: list[float]
    density: list[float]
    in_workspace: list[bool]
    voxel: list[int]

    def to_dict(self) -> dict[str, Any]:
        robot = self.robot

        probability = self.probability

        density = self.density

        in_workspace = self.in_workspace

        voxel = self.voxel

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "robot": robot,
                "probability": probability,
                "density": density,
                "in_workspace": in_workspace,
                "voxel": voxel,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        robot = d.pop("robot")

        probability = cast(list[float], d.pop("probability"))

        density = cast(list[float], d.pop("density"))

        in_workspace = cast(list[bool], d.pop("in_workspace"))

        voxel = cast(list[int], d.pop("voxel"))

        reachability_response = cls(
            robot=robot,
            probability=probability,
            density=density,
            in_workspace=in_workspace,
            voxel=voxel,
        )

        return reachability_response
