from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Literal, TypeVar, cast

from attrs import define as _attrs_define

if TYPE_CHECKING:
    from ..models.point_2 import Point2


T = TypeVar("T", bound="PolygonRegion")


@_attrs_define
class PolygonRegion:
    """A simple polygon on the floor (map frame) where the mobile base frame's origin may stand.

    Attributes:
        type_ (Literal['polygon']):
        vertices (list[Point2]): vertices in order, either winding, [m] (at most the setting
            `limits.max_region_vertices`; beyond it a 413)
    """

    type_: Literal["polygon"]
    vertices: list[Point2]

    def to_dict(self) -> dict[str, Any]:
        type_ = self.type_

        vertices = []
        for vertices_item_data in self.vertices:
            vertices_item = vertices_item_data.to_dict()
            vertices.append(vertices_item)

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "type": type_,
                "vertices": vertices,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.point_2 import Point2

        d = dict(src_dict)
        type_ = cast(Literal["polygon"], d.pop("type"))
        if type_ != "polygon":
            raise ValueError(f"type must match const 'polygon', got '{type_}'")

        vertices = []
        _vertices = d.pop("vertices")
        for vertices_item_data in _vertices:
            vertices_item = Point2.from_dict(vertices_item_data)

            vertices.append(vertices_item)

        polygon_region = cls(
            type_=type_,
            vertices=vertices,
        )

        return polygon_region
