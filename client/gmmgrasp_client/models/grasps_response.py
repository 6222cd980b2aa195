from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define

from ..models.grasps_response_sampler import GraspsResponseSampler

if TYPE_CHECKING:
    from ..models.grasp import Grasp


T = TypeVar("T", bound="GraspsResponse")


@_attrs_define
class GraspsResponse:
    """Grasps in the sampler's order (``gmm``: most probable first).

    Attributes:
        robot (str):
        sampler (GraspsResponseSampler):
        grasps (list[Grasp]):
        candidates (int): candidate poses scored (gmm) or orientations drawn (paper)
        fallback (int): grasps the paper sampler filled with uniform samples
    """

    robot: str
    sampler: GraspsResponseSampler
    grasps: list[Grasp]
    candidates: int
    fallback: int

    def to_dict(self) -> dict[str, Any]:
        robot = self.robot

        sampler = self.sampler.value

        grasps = []
        for grasps_item_data in self.grasps:
            grasps_item = grasps_item_data.to_dict()
            grasps.append(grasps_item)

        candidates = self.candidates

        fallback = self.fallback

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "robot": robot,
                "sampler": sampler,
                "grasps": grasps,
                "candidates": candidates,
                "fallback": fallback,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.grasp import Grasp

        d = dict(src_dict)
        robot = d.pop("robot")

        sampler = GraspsResponseSampler(d.pop("sampler"))

        grasps = []
        _grasps = d.pop("grasps")
        for grasps_item_data in _grasps:
            grasps_item = Grasp.from_dict(grasps_item_data)

            grasps.append(grasps_item)

        candidates = d.pop("candidates")

        fallback = d.pop("fallback")

        grasps_response = cls(
            robot=robot,
            sampler=sampler,
            grasps=grasps,
            candidates=candidates,
            fallback=fallback,
        )

        return grasps_response
