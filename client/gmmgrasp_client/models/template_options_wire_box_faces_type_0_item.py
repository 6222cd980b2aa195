from enum import StrEnum


class TemplateOptionsWireBoxFacesType0Item(StrEnum):
    VALUE_0 = "+x"
    VALUE_1 = "-x"
    VALUE_2 = "+y"
    VALUE_3 = "-y"
    VALUE_4 = "+z"
    VALUE_5 = "-z"

    def __str__(self) -> str:
        return str(self.value)
