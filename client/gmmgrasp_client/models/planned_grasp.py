from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define

if TYPE_CHECKING:
    from ..models.pose import Pose


T = TypeVar("T", bound="PlannedGrasp")


@_attrs_define
class PlannedGrasp:
    """The grasp a plan ends at.

    Attributes:
        pose (Pose): ``geometry_msgs/Pose``: position in [m] and orientation (x, y, z, w) of a frame.
        probability (float): calibrated P(reachable | pose)
        candidate_index (int): index in the sampler's order
        tsr_index (int):
    """

    pose: Pose
    probability: float
    candidate_index: int
    tsr_index: int

    def to_dict(self) -> dict[str, Any]:
        pose = self.pose.to_dict()

        probability = self.probability

        candidate_index = self.candidate_index

        tsr_index = self.tsr_index

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "pose": pose,
                "probability": probability,
                "candidate_index": candidate_index,
                "tsr_index": tsr_index,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.pose import Pose

        d = dict(src_dict)
        pose = Pose.from_dict(d.pop("pose"))

        probability = d.pop("probability")

        candidate_index = d.pop("candidate_index")

        tsr_index = d.pop("tsr_index")

        planned_grasp = cls(
            pose=pose,
            probability=probability,
            candidate_index=candidate_index,
            tsr_index=tsr_index,
        )

        return planned_grasp
