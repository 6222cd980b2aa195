from enum import StrEnum


class PlanResponseReasonType0(StrEnum):
    APPROACH_IN_COLLISION = "approach_in_collision"
    GOAL_IN_COLLISION = "goal_in_collision"
    GRASP_IN_COLLISION = "grasp_in_collision"
    IK_FAILED = "ik_failed"
    INVALID_START = "invalid_start"
    NO_REACHABLE_GRASP = "no_reachable_grasp"
    PLANNING_TIMEOUT = "planning_timeout"
    START_IN_COLLISION = "start_in_collision"
    TIME_BUDGET_EXCEEDED = "time_budget_exceeded"

    def __str__(self) -> str:
        return str(self.value)
