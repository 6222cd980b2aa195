from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Literal, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.pose import Pose


T = TypeVar("T", bound="SphereObstacle")


@_attrs_define
class SphereObstacle:
    """A sphere centred on its pose.

    Attributes:
        type_ (Literal['sphere']):
        pose (Pose): ``geometry_msgs/Pose``: position in [m] and orientation (x, y, z, w) of a frame.
        radius (float): in [m]
        name (str | Unset):  Default: ''.
    """

    type_: Literal["sphere"]
    pose: Pose
    radius: float
    name: str | Unset = ""

    def to_dict(self) -> dict[str, Any]:
        type_ = self.type_

        pose = self.pose.to_dict()

        radius = self.radius

        name = self.name

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "type": type_,
                "pose": pose,
                "radius": radius,
            }
        )
        if name is not UNSET:
            field_dict["name"] = name

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.pose import Pose

        d = dict(src_dict)
        type_ = cast(Literal["sphere"], d.pop("type"))
        if type_ != "sphere":
            raise ValueError(f"type must match const 'sphere', got '{type_}'")

        pose = Pose.from_dict(d.pop("pose"))

        radius = d.pop("radius")

        name = d.pop("name", UNSET)

        sphere_obstacle = cls(
            type_=type_,
            pose=pose,
            radius=radius,
            name=name,
        )

        return sphere_obstacle
