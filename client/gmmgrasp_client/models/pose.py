from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define

if TYPE_CHECKING:
    from ..models.quaternion import Quaternion
    from ..models.vector_3 import Vector3


T = TypeVar("T", bound="Pose")


@_attrs_define
class Pose:
    """``geometry_msgs/Pose``: position in [m] and orientation (x, y, z, w) of a frame.

    Attributes:
        position (Vector3): A point or vector (``geometry_msgs/Point``), in [m] unless a field says otherwise.
        orientation (Quaternion): A rotation as a quaternion (x, y, z, w), scalar last. Normalised by the server; any
            non-zero
            quaternion is valid, the zero one is a 422.
    """

    position: Vector3
    orientation: Quaternion

    def to_dict(self) -> dict[str, Any]:
        position = self.position.to_dict()

        orientation = self.orientation.to_dict()

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "position": position,
                "orientation": orientation,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.quaternion import Quaternion
        from ..models.vector_3 import Vector3

        d = dict(src_dict)
        position = Vector3.from_dict(d.pop("position"))

        orientation = Quaternion.from_dict(d.pop("orientation"))

        pose = cls(
            position=position,
            orientation=orientation,
        )

        return pose
