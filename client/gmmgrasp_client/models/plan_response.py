from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..models.plan_response_reason_type_0 import PlanResponseReasonType0

if TYPE_CHECKING:
    from ..models.joint_trajectory import JointTrajectory
    from ..models.plan_statistics import PlanStatistics
    from ..models.planned_grasp import PlannedGrasp


T = TypeVar("T", bound="PlanResponse")


@_attrs_define
class PlanResponse:
    """A plan, or on failure the reason code (a result, not an error: the request was fine).

    Attributes:
        success (bool):
        reason (None | PlanResponseReasonType0): null on success
        message (str):
        grasp (None | PlannedGrasp):
        goal (list[float] | None): goal joint positions
        pregrasp (list[float] | None): pre-grasp joint positions
        approach_start (int | None): trajectory point where the final approach begins
        trajectory (JointTrajectory | None):
        statistics (PlanStatistics): What the plan call did; times in [s]. Field for field ``planning.PlanStatistics``.

            Per stage, how many candidate grasps stopped there: ``gripper_rejections`` (the hand alone collides
            at the grasp or at every pre-grasp), ``ik_failures``, ``goals_in_collision``, ``approach_failures``,
            ``planner_failures`` (goals that passed every check but RRT-Connect found no path in time).
    """

    success: bool
    reason: PlanResponseReasonType0 | None
    message: str
    grasp: PlannedGrasp | None
    goal: list[float] | None
    pregrasp: list[float] | None
    approach_start: int | None
    trajectory: JointTrajectory | None
    statistics: PlanStatistics

    def to_dict(self) -> dict[str, Any]:
        from ..models.joint_trajectory import JointTrajectory
        from ..models.planned_grasp import PlannedGrasp

        success = self.success

        reason: str | None
        if isinstance(self.reason, PlanResponseReasonType0):
            reason = self.reason.value
        else:
            reason = self.reason

        message = self.message

        grasp: dict[str, Any] | None
        if isinstance(self.grasp, PlannedGrasp):
            grasp = self.grasp.to_dict()
        else:
            grasp = self.grasp

        goal: list[float] | None
        if isinstance(self.goal, list):
            goal = self.goal

        else:
            goal = self.goal

        pregrasp: list[float] | None
        if isinstance(self.pregrasp, list):
            pregrasp = self.pregrasp

        else:
            pregrasp = self.pregrasp

        approach_start: int | None
        approach_start = self.approach_start

        trajectory: dict[str, Any] | None
        if isinstance(self.trajectory, JointTrajectory):
            trajectory = self.trajectory.to_dict()
        else:
            trajectory = self.trajectory

        statistics = self.statistics.to_dict()

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "success": success,
                "reason": reason,
                "message": message,
                "grasp": grasp,
                "goal": goal,
                "pregrasp": pregrasp,
                "approach_start": approach_start,
                "trajectory": trajectory,
                "statistics": statistics,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.joint_trajectory import JointTrajectory
        from ..models.plan_statistics import PlanStatistics
        from ..models.planned_grasp import PlannedGrasp

        d = dict(src_dict)
        success = d.pop("success")

        def _parse_reason(data: object) -> PlanResponseReasonType0 | None:
            if data is None:
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                reason_type_0 = PlanResponseReasonType0(data)

                return reason_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | PlanResponseReasonType0, data)

        reason = _parse_reason(d.pop("reason"))

        message = d.pop("message")

        def _parse_grasp(data: object) -> PlannedGrasp | None:
            if data is None:
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                grasp_type_0 = PlannedGrasp.from_dict(data)

                return grasp_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | PlannedGrasp, data)

        grasp = _parse_grasp(d.pop("grasp"))

        def _parse_goal(data: object) -> list[float] | None:
            if data is None:
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                goal_type_0 = cast(list[float], data)

                return goal_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None, data)

        goal = _parse_goal(d.pop("goal"))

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

        def _parse_approach_start(data: object) -> int | None:
            if data is None:
                return data
            return cast(int | None, data)

        approach_start = _parse_approach_start(d.pop("approach_start"))

        def _parse_trajectory(data: object) -> JointTrajectory | None:
            if data is None:
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                trajectory_type_0 = JointTrajectory.from_dict(data)

                return trajectory_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(JointTrajectory | None, data)

        trajectory = _parse_trajectory(d.pop("trajectory"))

        statistics = PlanStatistics.from_dict(d.pop("statistics"))

        plan_response = cls(
            success=success,
            reason=reason,
            message=message,
            grasp=grasp,
            goal=goal,
            pregrasp=pregrasp,
            approach_start=approach_start,
            trajectory=trajectory,
            statistics=statistics,
        )

        return plan_response
