from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="IKOptionsWire")


@_attrs_define
class IKOptionsWire:
    """IK tolerances and budget; omitted fields take the solver's defaults.

    Attributes:
        position_tolerance (float | None | Unset): in [m]
        orientation_tolerance (float | None | Unset): in [rad]
        max_restarts (int | None | Unset): random restarts after the seed
        max_iterations (int | None | Unset): iterations per attempt
    """

    position_tolerance: float | Unset | None = UNSET
    orientation_tolerance: float | Unset | None = UNSET
    max_restarts: int | Unset | None = UNSET
    max_iterations: int | Unset | None = UNSET

    def to_dict(self) -> dict[str, Any]:
        position_tolerance: float | Unset | None
        if isinstance(self.position_tolerance, Unset):
            position_tolerance = UNSET
        else:
            position_tolerance = self.position_tolerance

        orientation_tolerance: float | Unset | None
        if isinstance(self.orientation_tolerance, Unset):
            orientation_tolerance = UNSET
        else:
            orientation_tolerance = self.orientation_tolerance

        max_restarts: int | Unset | None
        if isinstance(self.max_restarts, Unset):
            max_restarts = UNSET
        else:
            max_restarts = self.max_restarts

        max_iterations: int | Unset | None
        if isinstance(self.max_iterations, Unset):
            max_iterations = UNSET
        else:
            max_iterations = self.max_iterations

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if position_tolerance is not UNSET:
            field_dict["position_tolerance"] = position_tolerance
        if orientation_tolerance is not UNSET:
            field_dict["orientation_tolerance"] = orientation_tolerance
        if max_restarts is not UNSET:
            field_dict["max_restarts"] = max_restarts
        if max_iterations is not UNSET:
            field_dict["max_iterations"] = max_iterations

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)

        def _parse_position_tolerance(data: object) -> float | Unset | None:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        position_tolerance = _parse_position_tolerance(d.pop("position_tolerance", UNSET))

        def _parse_orientation_tolerance(data: object) -> float | Unset | None:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        orientation_tolerance = _parse_orientation_tolerance(d.pop("orientation_tolerance", UNSET))

        def _parse_max_restarts(data: object) -> int | Unset | None:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        max_restarts = _parse_max_restarts(d.pop("max_restarts", UNSET))

        def _parse_max_iterations(data: object) -> int | Unset | None:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        max_iterations = _parse_max_iterations(d.pop("max_iterations", UNSET))

        ik_options_wire = cls(
            position_tolerance=position_tolerance,
            orientation_tolerance=orientation_tolerance,
            max_restarts=max_restarts,
            max_iterations=max_iterations,
        )

        return ik_options_wire
