from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define

T = TypeVar("T", bound="MeshTriangle")


@_attrs_define
class MeshTriangle:
    """``shape_msgs/MeshTriangle``: three indices into the mesh's vertices.

    Attributes:
        vertex_indices (list[int]):
    """

    vertex_indices: list[int]

    def to_dict(self) -> dict[str, Any]:
        vertex_indices = self.vertex_indices

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "vertex_indices": vertex_indices,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        vertex_indices = cast(list[int], d.pop("vertex_indices"))

        mesh_triangle = cls(
            vertex_indices=vertex_indices,
        )

        return mesh_triangle
