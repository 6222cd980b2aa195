from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Literal, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.pose import Pose


T = TypeVar("T", bound="CylinderObstacle")


@_attrs_define
class CylinderObstacle:
    """A solid cylinder centred on its pose, axis along the pose's z.

    Attributes:
        pose (Pose): ``geometry_msgs/Pose``: position in [m] and orientation (x, y, z, w) of a frame.
        radius (float): in [m]
        length (float): full height, in [m]
        type_ (Literal['cylinder'] | Unset):  Default: 'cylinder'.
        name (str | Unset):  Default: ''.
    """

    pose: Pose
    radius: float
    length: float
    type_: Literal["cylinder"] | Unset = "cylinder"
    name: str | Unset = ""

    def to_dict(self) -> dict[str, Any]:
        pose = self.pose.to_dict()

        radius = self.radius

        length = self.length

        type_ = self.type_

        name = self.name

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "pose": pose,
                "radius": radius,
                "length": length,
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

        d = dict(src_dict)
        pose = Pose.from_dict(d.pop("pose"))

        radius = d.pop("radius")

        length = d.pop("length")

        type_ = cast(Literal["cylinder"] | Unset, d.pop("type", UNSET))
        if type_ != "cylinder" and not isinstance(type_, Unset):
            raise ValueError(f"type must match const 'cylinder', got '{type_}'")

        name = d.pop("name", UNSET)

        cylinder_obstacle = cls(
            pose=pose,
            radius=radius,
            length=length,
            type_=type_,
            name=name,
        )

        return cylinder_obstacle
