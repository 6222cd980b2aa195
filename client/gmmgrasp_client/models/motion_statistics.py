from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define

T = TypeVar("T", bound="MotionStatistics")


@_attrs_define
class MotionStatistics:
    """What the motion call did; times in [s]. Field for field ``planning.MotionStatistics``.

    Attributes:
        goal_rounds (int): goal-sampling rounds (pose and TSR goals)
        ik_calls (int):
        ik_solutions (int):
        goal_candidates (int): distinct goal configurations found
        goals_in_collision (int):
        goals (int): free goal configurations the search went to
        collision_checks (int):
        time_to_first_goal (float | None): first free goal configuration, from the call's start
        ik_time (float):
        planning_time (float):
        total_time (float): from the call's start, [s] (queue_time is before it)
        queue_time (float): from the request's arrival to the call's start, [s]
        budget_exhausted (bool): the time budget ended the search
        path_status (None | str): direct (straight segment) or exact (RRT-Connect)
        padding (float): collision margin the motion used, [m]
    """

    goal_rounds: int
    ik_calls: int
    ik_solutions: int
    goal_candidates: int
    goals_in_collision: int
    goals: int
    collision_checks: int
    time_to_first_goal: float | None
    ik_time: float
    planning_time: float
    total_time: float
    queue_time: float
    budget_exhausted: bool
    path_status: str | None
    padding: float

    def to_dict(self) -> dict[str, Any]:
        goal_rounds = self.goal_rounds

        ik_calls = self.ik_calls

        ik_solutions = self.ik_solutions

        goal_candidates = self.goal_candidates

        goals_in_collision = self.goals_in_collision

        goals = self.goals

        collision_checks = self.collision_checks

        time_to_first_goal: float | None
        time_to_first_goal = self.time_to_first_goal

        ik_time = self.ik_time

        planning_time = self.planning_time

        total_time = self.total_time

        queue_time = self.queue_time

        budget_exhausted = self.budget_exhausted

        path_status: str | None
        path_status = self.path_status

        padding = self.padding

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "goal_rounds": goal_rounds,
                "ik_calls": ik_calls,
                "ik_solutions": ik_solutions,
                "goal_candidates": goal_candidates,
                "goals_in_collision": goals_in_collision,
                "goals": goals,
                "collision_checks": collision_checks,
                "time_to_first_goal": time_to_first_goal,
                "ik_time": ik_time,
                "planning_time": planning_time,
                "total_time": total_time,
                "queue_time": queue_time,
                "budget_exhausted": budget_exhausted,
                "path_status": path_status,
                "padding": padding,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        goal_rounds = d.pop("goal_rounds")

        ik_calls = d.pop("ik_calls")

        ik_solutions = d.pop("ik_solutions")

        goal_candidates = d.pop("goal_candidates")

        goals_in_collision = d.pop("goals_in_collision")

        goals = d.pop("goals")

        collision_checks = d.pop("collision_checks")

        def _parse_time_to_first_goal(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        time_to_first_goal = _parse_time_to_first_goal(d.pop("time_to_first_goal"))

        ik_time = d.pop("ik_time")

        planning_time = d.pop("planning_time")

        total_time = d.pop("total_time")

        queue_time = d.pop("queue_time")

        budget_exhausted = d.pop("budget_exhausted")

        def _parse_path_status(data: object) -> str | None:
            if data is None:
                return data
            return cast(None | str, data)

        path_status = _parse_path_status(d.pop("path_status"))

        padding = d.pop("padding")

        motion_statistics = cls(
            goal_rounds=goal_rounds,
            ik_calls=ik_calls,
            ik_solutions=ik_solutions,
            goal_candidates=goal_candidates,
            goals_in_collision=goals_in_collision,
            goals=goals,
            collision_checks=collision_checks,
            time_to_first_goal=time_to_first_goal,
            ik_time=ik_time,
            planning_time=planning_time,
            total_time=total_time,
            queue_time=queue_time,
            budget_exhausted=budget_exhausted,
            path_status=path_status,
            padding=padding,
        )

        return motion_statistics
