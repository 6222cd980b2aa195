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
        type_ (Literal['cylinder']):
        pose (Pose): ``geometry_msgs/Pose``: position in [m] and orientation (x, y, z, w) of a frame.
        radius (float): in [m]
        length (float): full height, in [m]
        name (str | Unset):  Default: ''.
    """

    type_: Literal["cylinder"]
    pose: Pose
    radius: float
    length: float
    name: str | Unset = ""

    def to_dict(self) -> dict[str, Any]:
        type_ = self.type_

        pose = self.pose.to_dict()

        radius = self.radius

        length = self.length

        name = self.name

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "type": type_,
                "pose": pose,
                "radius": radius,
                "length": length,
            }
        )
        if name is not UNSET:
            field_dict["name"] = name

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.pose import Pose

        d = dict(src_dict)
        type_ = cast(Literal["cylinder"], d.pop("type"))
        if type_ != "cylinder":
            raise ValueError(f"type must match const 'cylinder', got '{type_}'")

        pose = Pose.from_dict(d.pop("pose"))

        radius = d.pop("radius")

        length = d.pop("length")

        name = d.pop("name", UNSET)

        cylinder_obstacle = cls(
            type_=type_,
            pose=pose,
            radius=radius,
            length=length,
            name=name,
        )

        return cylinder_obstacle
