from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define

if TYPE_CHECKING:
    from ..models.pose import Pose


T = TypeVar("T", bound="Grasp")


@_attrs_define
class Grasp:
    """One sampled grasp: the TCP pose in the base frame and how reachable it is.

    Attributes:
        pose (Pose): ``geometry_msgs/Pose``: position in [m] and orientation (x, y, z, w) of a frame.
        probability (float): calibrated P(reachable | pose), in [0, 1]
        density (float): raw GMM density (the paper's score)
        in_workspace (bool):
        tsr_index (int): index of the TSR it came from
        tsr_name (str):
    """

    pose: Pose
    probability: float
    density: float
    in_workspace: bool
    tsr_index: int
    tsr_name: str

    def to_dict(self) -> dict[str, Any]:
        pose = self.pose.to_dict()

        probability = self.probability

        density = self.density

        in_workspace = self.in_workspace

        tsr_index = self.tsr_index

        tsr_name = self.tsr_name

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "pose": pose,
                "probability": probability,
                "density": density,
                "in_workspace": in_workspace,
                "tsr_index": tsr_index,
                "tsr_name": tsr_name,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.pose import Pose

        d = dict(src_dict)
        pose = Pose.from_dict(d.pop("pose"))

        probability = d.pop("probability")

        density = d.pop("density")

        in_workspace = d.pop("in_workspace")

        tsr_index = d.pop("tsr_index")

        tsr_name = d.pop("tsr_name")

        grasp = cls(
            pose=pose,
            probability=probability,
            density=density,
            in_workspace=in_workspace,
            tsr_index=tsr_index,
            tsr_name=tsr_name,
        )

        return grasp
