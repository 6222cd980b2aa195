from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define

T = TypeVar("T", bound="AngleInterval")


@_attrs_define
class AngleInterval:
    """A closed interval of angles ``[lower, upper]`` in [rad], each within a full turn of zero;
    ``lower <= upper`` and ``upper - lower <= 2 pi`` are checked by the server.

        Attributes:
            lower (float):
            upper (float):
    """

    lower: float
    upper: float

    def to_dict(self) -> dict[str, Any]:
        lower = self.lower

        upper = self.upper

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "lower": lower,
                "upper": upper,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        lower = d.pop("lower")

        upper = d.pop("upper")

        angle_interval = cls(
            lower=lower,
            upper=upper,
        )

        return angle_interval
