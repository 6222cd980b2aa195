from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define

T = TypeVar("T", bound="ValidationIssue")


@_attrs_define
class ValidationIssue:
    """One failed validation: where (a JSON pointer into the request), what and why.

    Attributes:
        pointer (str): JSON pointer (RFC 6901) into the request body; empty for the whole body
        message (str):
        type_ (str):
    """

    pointer: str
    message: str
    type_: str

    def to_dict(self) -> dict[str, Any]:
        pointer = self.pointer

        message = self.message

        type_ = self.type_

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "pointer": pointer,
                "message": message,
                "type": type_,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        pointer = d.pop("pointer")

        message = d.pop("message")

        type_ = d.pop("type")

        validation_issue = cls(
            pointer=pointer,
            message=message,
            type_=type_,
        )

        return validation_issue
