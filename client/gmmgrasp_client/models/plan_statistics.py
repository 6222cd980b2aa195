from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define

T = TypeVar("T", bound="PlanStatistics")


@_attrs_define
class PlanStatistics:
    """What the plan call did; times in [s]. Field for field ``planning.PlanStatistics``.

    Per stage, how many candidate grasps stopped there: ``gripper_rejections`` (the hand alone collides
    at the grasp or at every pre-grasp), ``ik_failures``, ``goals_in_collision``, ``approach_failures``,
    ``planner_failures`` (goals that passed every check but RRT-Connect found no path in time).

        Attributes:
            rounds (int): sampling rounds (fresh draws of candidates)
            candidates_sampled (int):
            uniform_candidates (int): of those, drawn uniformly whatever the table says
            gripper_rejections (int):
            candidates_tried (int): candidates that reached IK
            ik_calls (int):
            ik_solutions (int):
            ik_failures (int):
            goals_in_collision (int):
            approach_failures (int):
            planner_calls (int):
            planner_failures (int):
            collision_checks (int):
            time_to_first_ik (float | None): from the call's start, [s]
            sampling_time (float):
            ik_time (float):
            planning_time (float):
            total_time (float): from the call's start, [s] (queue_time is before it)
            queue_time (float): from the request's arrival to the call's start, [s]
            budget_exhausted (bool): the time budget ended the search
            path_status (None | str): direct (straight segment) or exact (RRT-Connect)
            padding (float): collision margin the plan used, [m]
    """

    rounds: int
    candidates_sampled: int
    uniform_candidates: int
    gripper_rejections: int
    candidates_tried: int
    ik_calls: int
    ik_solutions: int
    ik_failures: int
    goals_in_collision: int
    approach_failures: int
    planner_calls: int
    planner_failures: int
    collision_checks: int
    time_to_first_ik: float | None
    sampling_time: float
    ik_time: float
    planning_time: float
    total_time: float
    queue_time: float
    budget_exhausted: bool
    path_status: str | None
    padding: float

    def to_dict(self) -> dict[str, Any]:
        rounds = self.rounds

        candidates_sampled = self.candidates_sampled

        uniform_candidates = self.uniform_candidates

        gripper_rejections = self.gripper_rejections

        candidates_tried = self.candidates_tried

        ik_calls = self.ik_calls

        ik_solutions = self.ik_solutions

        ik_failures = self.ik_failures

        goals_in_collision = self.goals_in_collision

        approach_failures = self.approach_failures

        planner_calls = self.planner_calls

        planner_failures = self.planner_failures

        collision_checks = self.collision_checks

        time_to_first_ik: float | None
        time_to_first_ik = self.time_to_first_ik

        sampling_time = self.sampling_time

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
                "rounds": rounds,
                "candidates_sampled": candidates_sampled,
                "uniform_candidates": uniform_candidates,
                "gripper_rejections": gripper_rejections,
                "candidates_tried": candidates_tried,
                "ik_calls": ik_calls,
                "ik_solutions": ik_solutions,
                "ik_failures": ik_failures,
                "goals_in_collision": goals_in_collision,
                "approach_failures": approach_failures,
                "planner_calls": planner_calls,
                "planner_failures": planner_failures,
                "collision_checks": collision_checks,
                "time_to_first_ik": time_to_first_ik,
                "sampling_time": sampling_time,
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
        rounds = d.pop("rounds")

        candidates_sampled = d.pop("candidates_sampled")

        uniform_candidates = d.pop("uniform_candidates")

        gripper_rejections = d.pop("gripper_rejections")

        candidates_tried = d.pop("candidates_tried")

        ik_calls = d.pop("ik_calls")

        ik_solutions = d.pop("ik_solutions")

        ik_failures = d.pop("ik_failures")

        goals_in_collision = d.pop("goals_in_collision")

        approach_failures = d.pop("approach_failures")

        planner_calls = d.pop("planner_calls")

        planner_failures = d.pop("planner_failures")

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

        queue_time = d.pop("queue_time")

        budget_exhausted = d.pop("budget_exhausted")

        def _parse_path_status(data: object) -> str | None:
            if data is None:
                return data
            return cast(None | str, data)

        path_status = _parse_path_status(d.pop("path_status"))

        padding = d.pop("padding")

        plan_statistics = cls(
            rounds=rounds,
            candidates_sampled=candidates_sampled,
            uniform_candidates=uniform_candidates,
            gripper_rejections=gripper_rejections,
            candidates_tried=candidates_tried,
            ik_calls=ik_calls,
            ik_solutions=ik_solutions,
            ik_failures=ik_failures,
            goals_in_collision=goals_in_collision,
            approach_failures=approach_failures,
            planner_calls=planner_calls,
            planner_failures=planner_failures,
            collision_checks=collision_checks,
            time_to_first_ik=time_to_first_ik,
            sampling_time=sampling_time,
            ik_time=ik_time,
            planning_time=planning_time,
            total_time=total_time,
            queue_time=queue_time,
            budget_exhausted=budget_exhausted,
            path_status=path_status,
            padding=padding,
        )

        return plan_statistics
