from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define

from ..models.planned_grasp_approach import PlannedGraspApproach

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
        approach (PlannedGraspApproach): how the hand moves onto the grasp from the pre-grasp: back along the TCP z
            axis, or down the base frame's z axis
        pregrasp_offset (float): pre-grasp distance from the grasp, [m] (0: no pre-grasp)
    """

    pose: Pose
    probability: float
    candidate_index: int
    tsr_index: int
    approach: PlannedGraspApproach
    pregrasp_offset: float

    def to_dict(self) -> dict[str, Any]:
        pose = self.pose.to_dict()

        probability = self.probability

        candidate_index = self.candidate_index

        tsr_index = self.tsr_index

        approach = self.approach.value

        pregrasp_offset = self.pregrasp_offset

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "pose": pose,
                "probability": probability,
                "candidate_index": candidate_index,
                "tsr_index": tsr_index,
                "approach": approach,
                "pregrasp_offset": pregrasp_offset,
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

        approach = PlannedGraspApproach(d.pop("approach"))

        pregrasp_offset = d.pop("pregrasp_offset")

        planned_grasp = cls(
            pose=pose,
            probability=probability,
            candidate_index=candidate_index,
            tsr_index=tsr_index,
            approach=approach,
            pregrasp_offset=pregrasp_offset,
        )

        return planned_grasp
