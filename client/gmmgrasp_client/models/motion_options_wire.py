from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="MotionOptionsWire")


@_attrs_define
class MotionOptionsWire:
    """Motion planning tunables; omitted fields take the planner's defaults.

    Attributes:
        time_budget (float | Unset): bound on the whole call, in [s] (at most the setting `limits.max_plan_time`; beyond
            it a 413) Default: 2.0.
        resolution (float | None | Unset): largest joint change between collision-checked states, [rad]
        range_ (float | None | Unset): RRT-Connect extension length, [rad] (L2); 0: OMPL's default
        max_goals (int | None | Unset): pose and TSR goals: goal configurations searched for at once
        goal_samples (int | None | Unset): pose and TSR goals: IK problems per goal-sampling round
        planning_time_per_goal (float | None | Unset): each goal configuration's RRT-Connect time in the first round,
            [s]
    """

    time_budget: float | Unset = 2.0
    resolution: float | Unset | None = UNSET
    range_: float | Unset | None = UNSET
    max_goals: int | Unset | None = UNSET
    goal_samples: int | Unset | None = UNSET
    planning_time_per_goal: float | Unset | None = UNSET

    def to_dict(self) -> dict[str, Any]:
        time_budget = self.time_budget

        resolution: float | Unset | None
        if isinstance(self.resolution, Unset):
            resolution = UNSET
        else:
            resolution = self.resolution

        range_: float | Unset | None
        if isinstance(self.range_, Unset):
            range_ = UNSET
        else:
            range_ = self.range_

        max_goals: int | Unset | None
        if isinstance(self.max_goals, Unset):
            max_goals = UNSET
        else:
            max_goals = self.max_goals

        goal_samples: int | Unset | None
        if isinstance(self.goal_samples, Unset):
            goal_samples = UNSET
        else:
            goal_samples = self.goal_samples

        planning_time_per_goal: float | Unset | None
        if isinstance(self.planning_time_per_goal, Unset):
            planning_time_per_goal = UNSET
        else:
            planning_time_per_goal = self.planning_time_per_goal

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if time_budget is not UNSET:
            field_dict["time_budget"] = time_budget
        if resolution is not UNSET:
            field_dict["resolution"] = resolution
        if range_ is not UNSET:
            field_dict["range"] = range_
        if max_goals is not UNSET:
            field_dict["max_goals"] = max_goals
        if goal_samples is not UNSET:
            field_dict["goal_samples"] = goal_samples
        if planning_time_per_goal is not UNSET:
            field_dict["planning_time_per_goal"] = planning_time_per_goal

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        time_budget = d.pop("time_budget", UNSET)

        def _parse_resolution(data: object) -> float | Unset | None:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        resolution = _parse_resolution(d.pop("resolution", UNSET))

        def _parse_range_(data: object) -> float | Unset | None:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        range_ = _parse_range_(d.pop("range", UNSET))

        def _parse_max_goals(data: object) -> int | Unset | None:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        max_goals = _parse_max_goals(d.pop("max_goals", UNSET))

        def _parse_goal_samples(data: object) -> int | Unset | None:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        goal_samples = _parse_goal_samples(d.pop("goal_samples", UNSET))

        def _parse_planning_time_per_goal(data: object) -> float | Unset | None:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        planning_time_per_goal = _parse_planning_time_per_goal(d.pop("planning_time_per_goal", UNSET))

        motion_options_wire = cls(
            time_budget=time_budget,
            resolution=resolution,
            range_=range_,
            max_goals=max_goals,
            goal_samples=goal_samples,
            planning_time_per_goal=planning_time_per_goal,
        )

        return motion_options_wire
