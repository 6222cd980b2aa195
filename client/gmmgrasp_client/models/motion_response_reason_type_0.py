from enum import StrEnum


class MotionResponseReasonType0(StrEnum):
    GOAL_IN_COLLISION = "goal_in_collision"
    GOAL_OUT_OF_LIMITS = "goal_out_of_limits"
    IK_FAILED = "ik_failed"
    INVALID_START = "invalid_start"
    PLANNING_TIMEOUT = "planning_timeout"
    START_IN_COLLISION = "start_in_collision"
    TIME_BUDGET_EXCEEDED = "time_budget_exceeded"

    def __str__(self) -> str:
        return str(self.value)
