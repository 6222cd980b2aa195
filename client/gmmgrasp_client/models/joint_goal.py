from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Literal, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="JointGoal")


@_attrs_define
class JointGoal:
    """A goal configuration (MoveIt joint constraints): joint positions in ``joint_names`` order.

    Attributes:
        type_ (Literal['joints']):
        positions (list[float]): goal joint positions, [rad] or [m]; exactly `dof` values of the robot, in its
            `joint_names` order
        tolerance (float | Unset): how far outside the joint limits a position may lie and be moved onto them, [rad]
            Default: 0.0.
    """

    type_: Literal["joints"]
    positions: list[float]
    tolerance: float | Unset = 0.0

    def to_dict(self) -> dict[str, Any]:
        type_ = self.type_

        positions = self.positions

        tolerance = self.tolerance

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "type": type_,
                "positions": positions,
            }
        )
        if tolerance is not UNSET:
            field_dict["tolerance"] = tolerance

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        type_ = cast(Literal["joints"], d.pop("type"))
        if type_ != "joints":
            raise ValueError(f"type must match const 'joints', got '{type_}'")

        positions = cast(list[float], d.pop("positions"))

        tolerance = d.pop("tolerance", UNSET)

        joint_goal = cls(
            type_=type_,
            positions=positions,
            tolerance=tolerance,
        )

        return joint_goal
