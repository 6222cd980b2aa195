from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Literal, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="BoxObject")


@_attrs_define
class BoxObject:
    """A box template: frame at the centroid, axes along the edges; face grasps.

    Attributes:
        size_x (float): full edge length along x, in [m]
        size_y (float): full edge length along y, in [m]
        size_z (float): full edge length along z, in [m]
        type_ (Literal['box'] | Unset):  Default: 'box'.
    """

    size_x: float
    size_y: float
    size_z: float
    type_: Literal["box"] | Unset = "box"

    def to_dict(self) -> dict[str, Any]:
        size_x = self.size_x

        size_y = self.size_y

        size_z = self.size_z

        type_ = self.type_

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "size_x": size_x,
                "size_y": size_y,
                "size_z": size_z,
            }
        )
        if type_ is not UNSET:
            field_dict["type"] = type_

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        size_x = d.pop("size_x")

        size_y = d.pop("size_y")

        size_z = d.pop("size_z")

        type_ = cast(Literal["box"] | Unset, d.pop("type", UNSET))
        if type_ != "box" and not isinstance(type_, Unset):
            raise ValueError(f"type must match const 'box', got '{type_}'")

        box_object = cls(
            size_x=size_x,
            size_y=size_y,
            size_z=size_z,
            type_=type_,
        )

        return box_object
