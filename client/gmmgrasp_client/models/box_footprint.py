from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Literal, TypeVar, cast

from attrs import define as _attrs_define

T = TypeVar("T", bound="BoxFootprint")


@_attrs_define
class BoxFootprint:
    """A rectangular mobile base, centred on the mobile base frame, sides along its x and y axes.

    Attributes:
        type_ (Literal['box']):
        size_x (float): in [m]
        size_y (float): in [m]
    """

    type_: Literal["box"]
    size_x: float
    size_y: float

    def to_dict(self) -> dict[str, Any]:
        type_ = self.type_

        size_x = self.size_x

        size_y = self.size_y

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "type": type_,
                "size_x": size_x,
                "size_y": size_y,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        type_ = cast(Literal["box"], d.pop("type"))
        if type_ != "box":
            raise ValueError(f"type must match const 'box', got '{type_}'")

        size_x = d.pop("size_x")

        size_y = d.pop("size_y")

        box_footprint = cls(
            type_=type_,
            size_x=size_x,
            size_y=size_y,
        )

        return box_footprint
