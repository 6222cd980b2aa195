from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Literal, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="CylinderObject")


@_attrs_define
class CylinderObject:
    """A cylinder template: frame at the centroid, z along the axis; side and top grasps.

    Attributes:
        radius (float): in [m]
        height (float): in [m]
        type_ (Literal['cylinder'] | Unset):  Default: 'cylinder'.
    """

    radius: float
    height: float
    type_: Literal["cylinder"] | Unset = "cylinder"

    def to_dict(self) -> dict[str, Any]:
        radius = self.radius

        height = self.height

        type_ = self.type_

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "radius": radius,
                "height": height,
            }
        )
        if type_ is not UNSET:
            field_dict["type"] = type_

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        radius = d.pop("radius")

        height = d.pop("height")

        type_ = cast(Literal["cylinder"] | Unset, d.pop("type", UNSET))
        if type_ != "cylinder" and not isinstance(type_, Unset):
            raise ValueError(f"type must match const 'cylinder', got '{type_}'")

        cylinder_object = cls(
            radius=radius,
            height=height,
            type_=type_,
        )

        return cylinder_object
