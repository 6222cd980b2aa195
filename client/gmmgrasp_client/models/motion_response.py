from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..models.motion_response_reason_type_0 import MotionResponseReasonType0

if TYPE_CHECKING:
    from ..models.joint_trajectory import JointTrajectory
    from ..models.motion_statistics import MotionStatistics


T = TypeVar("T", bound="MotionResponse")


@_attrs_define
class MotionResponse:
    """A motion, or on failure the reason code (a result, not an error: the request was fine).

    Attributes:
        success (bool):
        reason (MotionResponseReasonType0 | None): null on success
        message (str):
        goal (list[float] | None): goal joint positions reached (the trajectory's last point)
        trajectory (JointTrajectory | None):
        statistics (MotionStatistics): What the motion call did; times in [s]. Field for field
            ``planning.MotionStatistics``.
    """

    success: bool
    reason: MotionResponseReasonType0 | None
    message: str
    goal: list[float] | None
    trajectory: JointTrajectory | None
    statistics: MotionStatistics

    def to_dict(self) -> dict[str, Any]:
        from ..models.joint_trajectory import JointTrajectory

        success = self.success

        reason: str | None
        if isinstance(self.reason, MotionResponseReasonType0):
            reason = self.reason.value
        else:
            reason = self.reason

        message = self.message

        goal: list[float] | None
        if isinstance(self.goal, list):
            goal = self.goal

        else:
            goal = self.goal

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
                "goal": goal,
                "trajectory": trajectory,
                "statistics": statistics,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.joint_trajectory import JointTrajectory
        from ..models.motion_statistics import MotionStatistics

        d = dict(src_dict)
        success = d.pop("success")

        def _parse_reason(data: object) -> MotionResponseReasonType0 | None:
            if data is None:
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                reason_type_0 = MotionResponseReasonType0(data)

                return reason_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(MotionResponseReasonType0 | None, data)

        reason = _parse_reason(d.pop("reason"))

        message = d.pop("message")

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

        statistics = MotionStatistics.from_dict(d.pop("statistics"))

        motion_response = cls(
            success=success,
            reason=reason,
            message=message,
            goal=goal,
            trajectory=trajectory,
            statistics=statistics,
        )

        return motion_response
