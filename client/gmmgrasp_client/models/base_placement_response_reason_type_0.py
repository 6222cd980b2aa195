from enum import StrEnum


class BasePlacementResponseReasonType0(StrEnum):
    EMPTY_REGION = "empty_region"
    NOT_VERIFIED = "not_verified"
    OUT_OF_REACH = "out_of_reach"
    REGION_BLOCKED = "region_blocked"
    TIME_BUDGET_EXCEEDED = "time_budget_exceeded"

    def __str__(self) -> str:
        return str(self.value)
