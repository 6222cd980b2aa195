from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Literal, TypeVar, cast

from attrs import define as _attrs_define

T = TypeVar("T", bound="CircleFootprint")


@_attrs_define
class CircleFootprint:
    """A round mobile base, centred on the mobile base frame.

    Attributes:
        type_ (Literal['circle']):
        radius (float): in [m]
    """

    type_: Literal["circle"]
    radius: float

    def to_dict(self) -> dict[str, Any]:
        type_ = self.type_

        radius = self.radius

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "type": type_,
                "radius": radius,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        type_ = cast(Literal["circle"], d.pop("type"))
        if type_ != "circle":
            raise ValueError(f"type must match const 'circle', got '{type_}'")

        radius = d.pop("radius")

        circle_footprint = cls(
            type_=type_,
            radius=radius,
        )

        return circle_footprint
