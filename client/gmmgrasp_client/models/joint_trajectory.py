from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

if TYPE_CHECKING:
    from ..models.joint_trajectory_point import JointTrajectoryPoint


T = TypeVar("T", bound="JointTrajectory")


@_attrs_define
class JointTrajectory:
    """``trajectory_msgs/JointTrajectory``; the first point is the start configuration.

    Attributes:
        joint_names (list[str]):
        points (list[JointTrajectoryPoint]):
    """

    joint_names: list[str]
    points: list[JointTrajectoryPoint]

    def to_dict(self) -> dict[str, Any]:
        joint_names = self.joint_names

        points = []
        for points_item_data in self.points:
            points_item = points_item_data.to_dict()
            points.append(points_item)

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "joint_names": joint_names,
                "points": points,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.joint_trajectory_point import JointTrajectoryPoint

        d = dict(src_dict)
        joint_names = cast(list[str], d.pop("joint_names"))

        points = []
        _points = d.pop("points")
        for points_item_data in _points:
            points_item = JointTrajectoryPoint.from_dict(points_item_data)

            points.append(points_item)

        joint_trajectory = cls(
            joint_names=joint_names,
            points=points,
        )

        return joint_trajectory
