from enum import StrEnum


class PlanRequestSampler(StrEnum):
    GMM = "gmm"
    PAPER = "paper"
    UNIFORM = "uniform"

    def __str__(self) -> str:
        return str(self.value)
