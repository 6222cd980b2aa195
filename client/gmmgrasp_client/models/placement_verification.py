from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define

from ..models.placement_verification_approach import PlacementVerificationApproach

T = TypeVar("T", bound="PlacementVerification")


@_attrs_define
class PlacementVerification:
    """What the planning pipeline found at a base: a grasp, its goal configuration and approach.

    Attributes:
        candidate_index (int): the grasp verified (index in the candidate set)
        goal (list[float]): goal joint positions, in joint_names order
        pregrasp (list[float] | None): pre-grasp joint positions (null: no pre-grasp)
        approach (PlacementVerificationApproach):
        pregrasp_offset (float): pre-grasp distance from the grasp, [m]
    """

    candidate_index: int
    goal: list[float]
    pregrasp: list[float] | None
    approach: PlacementVerificationApproach
    pregrasp_offset: float

    def to_dict(self) -> dict[str, Any]:
        candidate_index = self.candidate_index

        goal = self.goal

        pregrasp: list[float] | None
        if isinstance(self.pregrasp, list):
            pregrasp = self.pregrasp

        else:
            pregrasp = self.pregrasp

        approach = self.approach.value

        pregrasp_offset = self.pregrasp_offset

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "candidate_index": candidate_index,
                "goal": goal,
                "pregrasp": pregrasp,
                "approach": approach,
                "pregrasp_offset": pregrasp_offset,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        candidate_index = d.pop("candidate_index")

        goal = cast(list[float], d.pop("goal"))

        def _parse_pregrasp(data: object) -> list[float] | None:
            if data is None:
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                pregrasp_type_0 = cast(list[float], data)

                return pregrasp_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None, data)

        pregrasp = _parse_pregrasp(d.pop("pregrasp"))

        approach = PlacementVerificationApproach(d.pop("approach"))

        pregrasp_offset = d.pop("pregrasp_offset")

        placement_verification = cls(
            candidate_index=candidate_index,
            goal=goal,
            pregrasp=pregrasp,
            approach=approach,
            pregrasp_offset=pregrasp_offset,
        )

        return placement_verification
