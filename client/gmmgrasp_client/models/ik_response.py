from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define

T = TypeVar("T", bound="IKResponse")


@_attrs_define
class IKResponse:
    """IK outcome; on failure ``positions`` is the best configuration found and errors its residual.

    Attributes:
        success (bool):
        joint_names (list[str]):
        positions (list[float]): joint positions, [rad] or [m]
        position_error (float): in [m]
        orientation_error (float): in [rad]
        iterations (int):
        restarts (int):
    """

    success: bool
    joint_names: list[str]
    positions: list[float]
    position_error: float
    orientation_error: float
    iterations: int
    restarts: int

    def to_dict(self) -> dict[str, Any]:
        success = self.success

        joint_names = self.joint_names

        positions = self.positions

        position_error = self.position_error

        orientation_error = self.orientation_error

        iterations = self.iterations

        restarts = self.restarts

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "success": success,
                "joint_names": joint_names,
                "positions": positions,
                "position_error": position_error,
                "orientation_error": orientation_error,
                "iterations": iterations,
                "restarts": restarts,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        success = d.pop("success")

        joint_names = cast(list[str], d.pop("joint_names"))

        positions = cast(list[float], d.pop("positions"))

        position_error = d.pop("position_error")

        orientation_error = d.pop("orientation_error")

        iterations = d.pop("iterations")

        restarts = d.pop("restarts")

        ik_response = cls(
            success=success,
            joint_names=joint_names,
            positions=positions,
            position_error=position_error,
            orientation_error=orientation_error,
            iterations=iterations,
            restarts=restarts,
        )

        return ik_response
