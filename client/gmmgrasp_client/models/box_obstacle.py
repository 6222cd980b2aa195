from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Literal, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.box_size import BoxSize
    from ..models.pose import Pose


T = TypeVar("T", bound="BoxObstacle")


@_attrs_define
class BoxObstacle:
    """A box centred on its pose; ``size`` holds the full edge lengths in [m].

    Attributes:
        type_ (Literal['box']):
        pose (Pose): ``geometry_msgs/Pose``: position in [m] and orientation (x, y, z, w) of a frame.
        size (BoxSize): Full edge lengths of a box along its frame's x, y and z, in [m]: each positive, at most 1 km.
        name (str | Unset):  Default: ''.
    """

    type_: Literal["box"]
    pose: Pose
    size: BoxSize
    name: str | Unset = ""

    def to_dict(self) -> dict[str, Any]:
        type_ = self.type_

        pose = self.pose.to_dict()

        size = self.size.to_dict()

        name = self.name

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "type": type_,
                "pose": pose,
                "size": size,
            }
        )
        if name is not UNSET:
            field_dict["name"] = name

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.box_size import BoxSize
        from ..models.pose import Pose

        d = dict(src_dict)
        type_ = cast(Literal["box"], d.pop("type"))
        if type_ != "box":
            raise ValueError(f"type must match const 'box', got '{type_}'")

        pose = Pose.from_dict(d.pop("pose"))

        size = BoxSize.from_dict(d.pop("size"))

        name = d.pop("name", UNSET)

        box_obstacle = cls(
            type_=type_,
            pose=pose,
            size=size,
            name=name,
        )

        return box_obstacle
