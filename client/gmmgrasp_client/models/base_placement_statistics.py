from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define

T = TypeVar("T", bound="BasePlacementStatistics")


@_attrs_define
class BasePlacementStatistics:
    """What the call did; times in [s]. Field for field ``placement.PlacementStatistics``.

    Attributes:
        grasps (int): candidate grasps scored at every base
        coarse_bases (int): base poses of the coarse grid inside the region
        free_bases (int): of those, clear of floor obstacles (scored)
        fine_bases (int): base poses scored in the fine search
        pairs_scored (int): base x grasp pairs looked up in the table
        verified_bases (int):
        ik_calls (int):
        scoring_time (float):
        verification_time (float):
        total_time (float): from the call's start, [s] (queue_time is before it)
        queue_time (float):
        budget_exhausted (bool):
    """

    grasps: int
    coarse_bases: int
    free_bases: int
    fine_bases: int
    pairs_scored: int
    verified_bases: int
    ik_calls: int
    scoring_time: float
    verification_time: float
    total_time: float
    queue_time: float
    budget_exhausted: bool

    def to_dict(self) -> dict[str, Any]:
        grasps = self.grasps

        coarse_bases = self.coarse_bases

        free_bases = self.free_bases

        fine_bases = self.fine_bases

        pairs_scored = self.pairs_scored

        verified_bases = self.verified_bases

        ik_calls = self.ik_calls

        scoring_time = self.scoring_time

        verification_time = self.verification_time

        total_time = self.total_time

        queue_time = self.queue_time

        budget_exhausted = self.budget_exhausted

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "grasps": grasps,
                "coarse_bases": coarse_bases,
                "free_bases": free_bases,
                "fine_bases": fine_bases,
                "pairs_scored": pairs_scored,
                "verified_bases": verified_bases,
                "ik_calls": ik_calls,
                "scoring_time": scoring_time,
                "verification_time": verification_time,
                "total_time": total_time,
                "queue_time": queue_time,
                "budget_exhausted": budget_exhausted,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        grasps = d.pop("grasps")

        coarse_bases = d.pop("coarse_bases")

        free_bases = d.pop("free_bases")

        fine_bases = d.pop("fine_bases")

        pairs_scored = d.pop("pairs_scored")

        verified_bases = d.pop("verified_bases")

        ik_calls = d.pop("ik_calls")

        scoring_time = d.pop("scoring_time")

        verification_time = d.pop("verification_time")

        total_time = d.pop("total_time")

        queue_time = d.pop("queue_time")

        budget_exhausted = d.pop("budget_exhausted")

        base_placement_statistics = cls(
            grasps=grasps,
            coarse_bases=coarse_bases,
            free_bases=free_bases,
            fine_bases=fine_bases,
            pairs_scored=pairs_scored,
            verified_bases=verified_bases,
            ik_calls=ik_calls,
            scoring_time=scoring_time,
            verification_time=verification_time,
            total_time=total_time,
            queue_time=queue_time,
            budget_exhausted=budget_exhausted,
        )

        return base_placement_statistics
