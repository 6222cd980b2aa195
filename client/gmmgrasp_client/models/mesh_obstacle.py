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
        type_ (Literal['mesh']):
        pose (Pose): ``geometry_msgs/Pose``: position in [m] and orientation (x, y, z, w) of a frame.
        vertices (list[Vector3]): vertices; the bound holds for all meshes of a request together (at most the setting
            `limits.max_mesh_vertices`; beyond it a 413)
        triangles (list[MeshTriangle]): triangles, each index below the number of vertices; the bound holds for all
            meshes together (at most the setting `limits.max_mesh_triangles`; beyond it a 413)
        name (str | Unset):  Default: ''.
    """

    type_: Literal["mesh"]
    pose: Pose
    vertices: list[Vector3]
    triangles: list[MeshTriangle]
    name: str | Unset = ""

    def to_dict(self) -> dict[str, Any]:
        type_ = self.type_

        pose = self.pose.to_dict()

        vertices = []
        for vertices_item_data in self.vertices:
            vertices_item = vertices_item_data.to_dict()
            vertices.append(vertices_item)

        triangles = []
        for triangles_item_data in self.triangles:
            triangles_item = triangles_item_data.to_dict()
            triangles.append(triangles_item)

        name = self.name

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "type": type_,
                "pose": pose,
                "vertices": vertices,
                "triangles": triangles,
            }
        )
        if name is not UNSET:
            field_dict["name"] = name

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.mesh_triangle import MeshTriangle
        from ..models.pose import Pose
        from ..models.vector_3 import Vector3

        d = dict(src_dict)
        type_ = cast(Literal["mesh"], d.pop("type"))
        if type_ != "mesh":
            raise ValueError(f"type must match const 'mesh', got '{type_}'")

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

        name = d.pop("name", UNSET)

        mesh_obstacle = cls(
            type_=type_,
            pose=pose,
            vertices=vertices,
            triangles=triangles,
            name=name,
        )

        return mesh_obstacle
