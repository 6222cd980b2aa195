from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Literal, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.mesh_triangle import MeshTriangle
    from ..models.pose import Pose
    from ..models.vector_3 import Vector3


T = TypeVar("T", bound="MeshObstacle")


@_attrs_define
class MeshObstacle:
    """``shape_msgs/Mesh`` posed in the base frame: vertices in [m] in the obstacle frame.

    Attributes:
        pose (Pose): ``geometry_msgs/Pose``: position in [m] and orientation (x, y, z, w) of a frame.
        vertices (list[Vector3]):
        triangles (list[MeshTriangle]):
        type_ (Literal['mesh'] | Unset):  Default: 'mesh'.
        name (str | Unset):  Default: ''.
    """

    pose: Pose
    vertices: list[Vector3]
    triangles: list[MeshTriangle]
    type_: Literal["mesh"] | Unset = "mesh"
    name: str | Unset = ""

    def to_dict(self) -> dict[str, Any]:
        pose = self.pose.to_dict()

        vertices = []
        for vertices_item_data in self.vertices:
            vertices_item = vertices_item_data.to_dict()
            vertices.append(vertices_item)

        triangles = []
        for triangles_item_data in self.triangles:
            triangles_item = triangles_item_data.to_dict()
            triangles.append(triangles_item)

        type_ = self.type_

        name = self.name

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "pose": pose,
                "vertices": vertices,
                "triangles": triangles,
            }
        )
        if type_ is not UNSET:
            field_dict["type"] = type_
        if name is not UNSET:
            field_dict["name"] = name

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.mesh_triangle import MeshTriangle
        from ..models.pose import Pose
        from ..models.vector_3 import Vector3

        d = dict(src_dict)
        pose = Pose.from_dict(d.pop("pose"))

        vertices = []
        _vertices = d.pop("vertices")
        for vertices_item_data in _vertices:
            vertices_item = Vector3.from_dict(vertices_item_data)

            vertices.append(vertices_item)

        triangles = []
        _triangles = d.pop("triangles")
        for triangles_item_data in _triangles:
            triangles_item = MeshTriangle.from_dict(triangles_item_data)

            triangles.append(triangles_item)

        type_ = cast(Literal["mesh"] | Unset, d.pop("type", UNSET))
        if type_ != "mesh" and not isinstance(type_, Unset):
            raise ValueError(f"type must match const 'mesh', got '{type_}'")

        name = d.pop("name", UNSET)

        mesh_obstacle = cls(
            pose=pose,
            vertices=vertices,
            triangles=triangles,
            type_=type_,
            name=name,
        )

        return mesh_obstacle
