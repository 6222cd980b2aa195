from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define

if TYPE_CHECKING:
    from ..models.pose import Pose


T = TypeVar("T", bound="PlacementGrasp")


@_attrs_define
class PlacementGrasp:
    """One candidate grasp as seen from a base.

    Attributes:
        candidate_index (int): index in the request's candidate set (same at every base)
        pose (Pose): ``geometry_msgs/Pose``: position in [m] and orientation (x, y, z, w) of a frame.
        probability (float): calibrated P(reachable | pose) from this base
        tsr_index (int):
    """

    candidate_index: int
    pose: Pose
    probability: float
    tsr_index: int

    def to_dict(self) -> dict[str, Any]:
        candidate_index = self.candidate_index

        pose = self.pose.to_dict()

        probability = self.probability

        tsr_index = self.tsr_index

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "candidate_index": candidate_index,
                "pose": pose,
                "probability": probability,
                "tsr_index": tsr_index,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.pose import Pose

        d = dict(src_dict)
        candidate_index = d.pop("candidate_index")

        pose = Pose.from_dict(d.pop("pose"))

        probability = d.pop("probability")

        tsr_index = d.pop("tsr_index")

        placement_grasp = cls(
            candidate_index=candidate_index,
            pose=pose,
            probability=probability,
            tsr_index=tsr_index,
        )

        return placement_grasp
