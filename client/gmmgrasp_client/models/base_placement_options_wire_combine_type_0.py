from enum import StrEnum


class BasePlacementOptionsWireCombineType0(StrEnum):
    ANY = "any"
    MAX = "max"

    def __str__(self) -> str:
        return str(self.value)
