from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define

T = TypeVar("T", bound="PlanStatistics")


@_attrs_define
class PlanStatistics:
    """What the plan call did; times in [s].

    Attributes:
        candidates_sampled (int):
        candidates_tried (int):
        ik_calls (int):
        ik_solutions (int):
        goals_in_collision (int):
        approach_failures (int):
        planner_calls (int):
        collision_checks (int):
        time_to_first_ik (float | None): from the call's start, [s]
        sampling_time (float):
        ik_time (float):
        planning_time (float):
        total_time (float):
    """

    candidates_sampled: int
    candidates_tried: int
    ik_calls: int
    ik_solutions: int
    goals_in_collision: int
    approach_failures: int
    planner_calls: int
    collision_checks: int
    time_to_first_ik: float | None
    sampling_time: float
    ik_time: float
    planning_time: float
    total_time: float

    def to_dict(self) -> dict[str, Any]:
        candidates_sampled = self.candidates_sampled

        candidates_tried = self.candidates_tried

        ik_calls = self.ik_calls

        ik_solutions = self.ik_solutions

        goals_in_collision = self.goals_in_collision

        approach_failures = self.approach_failures

        planner_calls = self.planner_calls

        collision_checks = self.collision_checks

        time_to_first_ik: float | None
        time_to_first_ik = self.time_to_first_ik

        sampling_time = self.sampling_time

        ik_time = self.ik_time

        planning_time = self.planning_time

        total_time = self.total_time

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "candidates_sampled": candidates_sampled,
                "candidates_tried": candidates_tried,
                "ik_calls": ik_calls,
                "ik_solutions": ik_solutions,
                "goals_in_collision": goals_in_collision,
                "approach_failures": approach_failures,
                "planner_calls": planner_calls,
                "collision_checks": collision_checks,
                "time_to_first_ik": time_to_first_ik,
                "sampling_time": sampling_time,
                "ik_time": ik_time,
                "planning_time": planning_time,
                "total_time": total_time,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        candidates_sampled = d.pop("candidates_sampled")

        candidates_tried = d.pop("candidates_tried")

        ik_calls = d.pop("ik_calls")

        ik_solutions = d.pop("ik_solutions")

        goals_in_collision = d.pop("goals_in_collision")

        approach_failures = d.pop("approach_failures")

        planner_calls = d.pop("planner_calls")

        collision_checks = d.pop("collision_checks")

        def _parse_time_to_first_ik(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        time_to_first_ik = _parse_time_to_first_ik(d.pop("time_to_first_ik"))

        sampling_time = d.pop("sampling_time")

        ik_time = d.pop("ik_time")

        planning_time = d.pop("planning_time")

        total_time = d.pop("total_time")

        plan_statistics = cls(
            candidates_sampled=candidates_sampled,
            candidates_tried=candidates_tried,
            ik_calls=ik_calls,
            ik_solutions=ik_solutions,
            goals_in_collision=goals_in_collision,
            approach_failures=approach_failures,
            planner_calls=planner_calls,
            collision_checks=collision_checks,
            time_to_first_ik=time_to_first_ik,
            sampling_time=sampling_time,
            ik_time=ik_time,
            planning_time=planning_time,
            total_time=total_time,
        )

        return plan_statistics
