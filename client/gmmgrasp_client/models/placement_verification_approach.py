from enum import StrEnum


class PlacementVerificationApproach(StrEnum):
    TCP = "tcp"
    VERTICAL = "vertical"

    def __str__(self) -> str:
        return str(self.value)
