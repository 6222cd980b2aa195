from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Literal, TypeVar, cast

from attrs import define as _attrs_define

T = TypeVar("T", bound="CylinderObject")


@_attrs_define
class CylinderObject:
    """A cylinder template: frame at the centroid, z along the axis; side and top grasps.

    Attributes:
        type_ (Literal['cylinder']):
        radius (float): in [m]
        height (float): in [m]
    """

    type_: Literal["cylinder"]
    radius: float
    height: float

    def to_dict(self) -> dict[str, Any]:
        type_ = self.type_

        radius = self.radius

        height = self.height

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "type": type_,
                "radius": radius,
                "height": height,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        type_ = cast(Literal["cylinder"], d.pop("type"))
        if type_ != "cylinder":
            raise ValueError(f"type must match const 'cylinder', got '{type_}'")

        radius = d.pop("radius")

        height = d.pop("height")

        cylinder_object = cls(
            type_=type_,
            radius=radius,
            height=height,
        )

        return cylinder_object
