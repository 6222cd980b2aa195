from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="PlanOptionsWire")


@_attrs_define
class PlanOptionsWire:
    """Planning tunables; omitted fields take the planner's defaults.

    Attributes:
        time_budget (float | Unset): bound on the whole call, in [s] (at most the setting `limits.max_plan_time`; beyond
            it a 413) Default: 2.0.
        n_grasps (int | None | Unset): grasp candidates
        pregrasp_offset (float | None | Unset): pre-grasp distance back along the TCP -z axis, [m]; 0: no pre-grasp
        planning_time_per_goal (float | None | Unset): RRT-Connect limit of a goal's first try, [s] (later tries double
            it)
        goal_retries (int | None | Unset): IK re-solves from random seeds when a goal collides
        min_pregrasp_offset (float | None | Unset): shortest pre-grasp distance tried when longer ones are blocked, [m]
        uniform_share (float | None | Unset): gmm: share of each round drawn uniformly, tried whatever the table says
    """

    time_budget: float | Unset = 2.0
    n_grasps: int | Unset | None = UNSET
    pregrasp_offset: float | Unset | None = UNSET
    planning_time_per_goal: float | Unset | None = UNSET
    goal_retries: int | Unset | None = UNSET
    min_pregrasp_offset: float | Unset | None = UNSET
    uniform_share: float | Unset | None = UNSET

    def to_dict(self) -> dict[str, Any]:
        time_budget = self.time_budget

        n_grasps: int | Unset | None
        if isinstance(self.n_grasps, Unset):
            n_grasps = UNSET
        else:
            n_grasps = self.n_grasps

        pregrasp_offset: float | Unset | None
        if isinstance(self.pregrasp_offset, Unset):
            pregrasp_offset = UNSET
        else:
            pregrasp_offset = self.pregrasp_offset

        planning_time_per_goal: float | Unset | None
        if isinstance(self.planning_time_per_goal, Unset):
            planning_time_per_goal = UNSET
        else:
            planning_time_per_goal = self.planning_time_per_goal

        goal_retries: int | Unset | None
        if isinstance(self.goal_retries, Unset):
            goal_retries = UNSET
        else:
            goal_retries = self.goal_retries

        min_pregrasp_offset: float | Unset | None
        if isinstance(self.min_pregrasp_offset, Unset):
            min_pregrasp_offset = UNSET
        else:
            min_pregrasp_offset = self.min_pregrasp_offset

        uniform_share: float | Unset | None
        if isinstance(self.uniform_share, Unset):
            uniform_share = UNSET
        else:
            uniform_share = self.uniform_share

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if time_budget is not UNSET:
            field_dict["time_budget"] = time_budget
        if n_grasps is not UNSET:
            field_dict["n_grasps"] = n_grasps
        if pregrasp_offset is not UNSET:
            field_dict["pregrasp_offset"] = pregrasp_offset
        if planning_time_per_goal is not UNSET:
            field_dict["planning_time_per_goal"] = planning_time_per_goal
        if goal_retries is not UNSET:
            field_dict["goal_retries"] = goal_retries
        if min_pregrasp_offset is not UNSET:
            field_dict["min_pregrasp_offset"] = min_pregrasp_offset
        if uniform_share is not UNSET:
            field_dict["uniform_share"] = uniform_share

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        time_budget = d.pop("time_budget", UNSET)

        def _parse_n_grasps(data: object) -> int | Unset | None:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        n_grasps = _parse_n_grasps(d.pop("n_grasps", UNSET))

        def _parse_pregrasp_offset(data: object) -> float | Unset | None:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        pregrasp_offset = _parse_pregrasp_offset(d.pop("pregrasp_offset", UNSET))

        def _parse_planning_time_per_goal(data: object) -> float | Unset | None:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        planning_time_per_goal = _parse_planning_time_per_goal(d.pop("planning_time_per_goal", UNSET))

        def _parse_goal_retries(data: object) -> int | Unset | None:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        goal_retries = _parse_goal_retries(d.pop("goal_retries", UNSET))

        def _parse_min_pregrasp_offset(data: object) -> float | Unset | None:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        min_pregrasp_offset = _parse_min_pregrasp_offset(d.pop("min_pregrasp_offset", UNSET))

        def _parse_uniform_share(data: object) -> float | Unset | None:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        uniform_share = _parse_uniform_share(d.pop("uniform_share", UNSET))

        plan_options_wire = cls(
            time_budget=time_budget,
            n_grasps=n_grasps,
            pregrasp_offset=pregrasp_offset,
            planning_time_per_goal=planning_time_per_goal,
            goal_retries=goal_retries,
            min_pregrasp_offset=min_pregrasp_offset,
            uniform_share=uniform_share,
        )

        return plan_options_wire
