from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define

T = TypeVar("T", bound="JointInfo")


@_attrs_define
class JointInfo:
    """One arm joint: limits in [rad] (revolute) or [m] (prismatic), velocity in [rad/s] or [m/s].

    Attributes:
        name (str):
        lower (float):
        upper (float):
        velocity_limit (float):
        home (float):
    """

    name: str
    lower: float
    upper: float
    velocity_limit: float
    home: float

    def to_dict(self) -> dict[str, Any]:
        name = self.name

        lower = self.lower

        upper = self.upper

        velocity_limit = self.velocity_limit

        home = self.home

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "name": name,
                "lower": lower,
                "upper": upper,
                "velocity_limit": velocity_limit,
                "home": home,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        name = d.pop("name")

        lower = d.pop("lower")

        upper = d.pop("upper")

        velocity_limit = d.pop("velocity_limit")

        home = d.pop("home")

        joint_info = cls(
            name=name,
            lower=lower,
            upper=upper,
            velocity_limit=velocity_limit,
            home=home,
        )

        return joint_info
