from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="Quaternion")


@_attrs_define
class Quaternion:
    """A rotation as a quaternion (x, y, z, w), scalar last. Normalised by the server; not zero.

    Attributes:
        x (float | Unset):  Default: 0.0.
        y (float | Unset):  Default: 0.0.
        z (float | Unset):  Default: 0.0.
        w (float | Unset):  Default: 1.0.
    """

    x: float | Unset = 0.0
    y: float | Unset = 0.0
    z: float | Unset = 0.0
    w: float | Unset = 1.0

    def to_dict(self) -> dict[str, Any]:
        x = self.x

        y = self.y

        z = self.z

        w = self.w

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if x is not UNSET:
            field_dict["x"] = x
        if y is not UNSET:
            field_dict["y"] = y
        if z is not UNSET:
            field_dict["z"] = z
        if w is not UNSET:
            field_dict["w"] = w

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        x = d.pop("x", UNSET)

        y = d.pop("y", UNSET)

        z = d.pop("z", UNSET)

        w = d.pop("w", UNSET)

        quaternion = cls(
            x=x,
            y=y,
            z=z,
            w=w,
        )

        return quaternion
