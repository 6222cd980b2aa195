from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Literal, TypeVar, cast

from attrs import define as _attrs_define

T = TypeVar("T", bound="BoxObject")


@_attrs_define
class BoxObject:
    """A box template: frame at the centroid, axes along the edges; face grasps.

    Attributes:
        type_ (Literal['box']):
        size_x (float): full edge length along x, in [m]
        size_y (float): full edge length along y, in [m]
        size_z (float): full edge length along z, in [m]
    """

    type_: Literal["box"]
    size_x: float
    size_y: float
    size_z: float

    def to_dict(self) -> dict[str, Any]:
        type_ = self.type_

        size_x = self.size_x

        size_y = self.size_y

        size_z = self.size_z

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "type": type_,
                "size_x": size_x,
                "size_y": size_y,
                "size_z": size_z,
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

        size_z = d.pop("size_z")

        box_object = cls(
            type_=type_,
            size_x=size_x,
            size_y=size_y,
            size_z=size_z,
        )

        return box_object
