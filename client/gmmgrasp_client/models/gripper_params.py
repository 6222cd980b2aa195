from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define

T = TypeVar("T", bound="GripperParams")


@_attrs_define
class GripperParams:
    """Parallel-jaw gripper overriding the robot's own, in [m] (each at most 0.5 m).

    Attributes:
        max_opening (float):
        finger_depth (float):
    """

    max_opening: float
    finger_depth: float

    def to_dict(self) -> dict[str, Any]:
        max_opening = self.max_opening

        finger_depth = self.finger_depth

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "max_opening": max_opening,
                "finger_depth": finger_depth,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        max_opening = d.pop("max_opening")

        finger_depth = d.pop("finger_depth")

        gripper_params = cls(
            max_opening=max_opening,
            finger_depth=finger_depth,
        )

        return gripper_params
