from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define

if TYPE_CHECKING:
    from ..models.pose import Pose


T = TypeVar("T", bound="ReachabilityRequest")


@_attrs_define
class ReachabilityRequest:
    """A batch of TCP poses in the robot's base frame.

    Attributes:
        poses (list[Pose]): TCP poses, base frame (at most the setting `limits.max_poses_per_request`; beyond it a 413)
    """

    poses: list[Pose]

    def to_dict(self) -> dict[str, Any]:
        poses = []
        for poses_item_data in self.poses:
            poses_item = poses_item_data.to_dict()
            poses.append(poses_item)

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "poses": poses,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.pose import Pose

        d = dict(src_dict)
        poses = []
        _poses = d.pop("poses")
        for poses_item_data in _poses:
            poses_item = Pose.from_dict(poses_item_data)

            poses.append(poses_item)

        reachability_request = cls(
            poses=poses,
        )

        return reachability_request
