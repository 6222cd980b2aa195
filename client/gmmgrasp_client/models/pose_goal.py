from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Literal, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.pose import Pose


T = TypeVar("T", bound="PoseGoal")


@_attrs_define
class PoseGoal:
    """A TCP pose in the base frame (MoveIt position and orientation constraints on the TCP).

    Attributes:
        type_ (Literal['pose']):
        pose (Pose): ``geometry_msgs/Pose``: position in [m] and orientation (x, y, z, w) of a frame.
        position_tolerance (float | Unset): largest distance of the TCP from the goal position, [m] Default: 0.001.
        orientation_tolerance (float | Unset): largest rotation angle of the TCP from the goal orientation, [rad]
            Default: 0.01.
    """

    type_: Literal["pose"]
    pose: Pose
    position_tolerance: float | Unset = 0.001
    orientation_tolerance: float | Unset = 0.01

    def to_dict(self) -> dict[str, Any]:
        type_ = self.type_

        pose = self.pose.to_dict()

        position_tolerance = self.position_tolerance

        orientation_tolerance = self.orientation_tolerance

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "type": type_,
                "pose": pose,
            }
        )
        if position_tolerance is not UNSET:
            field_dict["position_tolerance"] = position_tolerance
        if orientation_tolerance is not UNSET:
            field_dict["orientation_tolerance"] = orientation_tolerance

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.pose import Pose

        d = dict(src_dict)
        type_ = cast(Literal["pose"], d.pop("type"))
        if type_ != "pose":
            raise ValueError(f"type must match const 'pose', got '{type_}'")

        pose = Pose.from_dict(d.pop("pose"))

        position_tolerance = d.pop("position_tolerance", UNSET)

        orientation_tolerance = d.pop("orientation_tolerance", UNSET)

        pose_goal = cls(
            type_=type_,
            pose=pose,
            position_tolerance=position_tolerance,
            orientation_tolerance=orientation_tolerance,
        )

        return pose_goal
