from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define

T = TypeVar("T", bound="JointTrajectoryPoint")


@_attrs_define
class JointTrajectoryPoint:
    """``trajectory_msgs/JointTrajectoryPoint``: positions [rad], velocities [rad/s], accelerations
    [rad/s^2], time [s]. A controller interpolates between points with the quintic matching all three.

        Attributes:
            positions (list[float]):
            velocities (list[float]):
            accelerations (list[float]):
            time_from_start (float): in [s]
    """

    positions: list[float]
    velocities: list[float]
    accelerations: list[float]
    time_from_start: float

    def to_dict(self) -> dict[str, Any]:
        positions = self.positions

        velocities = self.velocities

        accelerations = self.accelerations

        time_from_start = self.time_from_start

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "positions": positions,
                "velocities": velocities,
                "accelerations": accelerations,
                "time_from_start": time_from_start,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        positions = cast(list[float], d.pop("positions"))

        velocities = cast(list[float], d.pop("velocities"))

        accelerations = cast(list[float], d.pop("accelerations"))

        time_from_start = d.pop("time_from_start")

        joint_trajectory_point = cls(
            positions=positions,
            velocities=velocities,
            accelerations=accelerations,
            time_from_start=time_from_start,
        )

        return joint_trajectory_point
