from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Literal, TypeVar, cast

from attrs import define as _attrs_define

if TYPE_CHECKING:
    from ..models.interval import Interval


T = TypeVar("T", bound="BoxRegion")


@_attrs_define
class BoxRegion:
    """An axis-aligned rectangle of the floor (map frame) where the mobile base frame's origin may stand.

    Attributes:
        type_ (Literal['box']):
        x (Interval): A closed interval ``[lower, upper]``; ``lower <= upper`` is checked by the server.
        y (Interval): A closed interval ``[lower, upper]``; ``lower <= upper`` is checked by the server.
    """

    type_: Literal["box"]
    x: Interval
    y: Interval

    def to_dict(self) -> dict[str, Any]:
        type_ = self.type_

        x = self.x.to_dict()

        y = self.y.to_dict()

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "type": type_,
                "x": x,
                "y": y,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.interval import Interval

        d = dict(src_dict)
        type_ = cast(Literal["box"], d.pop("type"))
        if type_ != "box":
            raise ValueError(f"type must match const 'box', got '{type_}'")

        x = Interval.from_dict(d.pop("x"))

        y = Interval.from_dict(d.pop("y"))

        box_region = cls(
            type_=type_,
            x=x,
            y=y,
        )

        return box_region
