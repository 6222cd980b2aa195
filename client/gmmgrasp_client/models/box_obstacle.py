from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Literal, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.pose import Pose
    from ..models.vector_3 import Vector3


T = TypeVar("T", bound="BoxObstacle")


@_attrs_define
class BoxObstacle:
    """A box centred on its pose; ``size`` holds the full edge lengths in [m].

    Attributes:
        pose (Pose): ``geometry_msgs/Pose``: position in [m] and orientation (x, y, z, w) of a frame.
        size (Vector3): A point or vector (``geometry_msgs/Point``), in [m] unless a field says otherwise.
        type_ (Literal['box'] | Unset):  Default: 'box'.
        name (str | Unset):  Default: ''.
    """

    pose: Pose
    size: Vector3
    type_: Literal["box"] | Unset = "box"
    name: str | Unset = ""

    def to_dict(self) -> dict[str, Any]:
        pose = self.pose.to_dict()

        size = self.size.to_dict()

        type_ = self.type_

        name = self.name

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "pose": pose,
                "size": size,
            }
        )
        if type_ is not UNSET:
            field_dict["type"] = type_
        if name is not UNSET:
            field_dict["name"] = name

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.pose import Pose
        from ..models.vector_3 import Vector3

        d = dict(src_dict)
        pose = Pose.from_dict(d.pop("pose"))

        size = Vector3.from_dict(d.pop("size"))

        type_ = cast(Literal["box"] | Unset, d.pop("type", UNSET))
        if type_ != "box" and not isinstance(type_, Unset):
            raise ValueError(f"type must match const 'box', got '{type_}'")

        name = d.pop("name", UNSET)

        box_obstacle = cls(
            pose=pose,
            size=size,
            type_=type_,
            name=name,
        )

        return box_obstacle
