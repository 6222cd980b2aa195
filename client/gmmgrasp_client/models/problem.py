from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.validation_issue import ValidationIssue


T = TypeVar("T", bound="Problem")


@_attrs_define
class Problem:
    """RFC 9457 problem details (``application/problem+json``) with gmmgrasp extension members.

    Attributes:
        type_ (str): URI of the problem type, one per error class
        title (str):
        status (int):
        detail (str):
        code (str): machine-readable slug of the error class
        instance (None | str | Unset):
        errors (list[ValidationIssue] | None | Unset): request validation issues (the first 20; errors_total counts all)
        errors_total (int | None | Unset): how many validation issues there were
        field (None | str | Unset): the offending field or bound, if known
        bound (None | str | Unset): the bound exceeded (limit-exceeded)
        limit (float | None | Unset):
        got (float | None | Unset):
        valid (list[str] | None | Unset): valid names (unknown-robot, ...)
        retry_after (float | None | Unset): in [s] (service-busy)
    """

    type_: str
    title: str
    status: int
    detail: str
    code: str
    instance: str | Unset | None = UNSET
    errors: list[ValidationIssue] | Unset | None = UNSET
    errors_total: int | Unset | None = UNSET
    field: str | Unset | None = UNSET
    bound: str | Unset | None = UNSET
    limit: float | Unset | None = UNSET
    got: float | Unset | None = UNSET
    valid: list[str] | Unset | None = UNSET
    retry_after: float | Unset | None = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        type_ = self.type_

        title = self.title

        status = self.status

        detail = self.detail

        code = self.code

        instance: str | Unset | None
        if isinstance(self.instance, Unset):
            instance = UNSET
        else:
            instance = self.instance

        errors: list[dict[str, Any]] | Unset | None
        if isinstance(self.errors, Unset):
            errors = UNSET
        elif isinstance(self.errors, list):
            errors = []
            for errors_type_0_item_data in self.errors:
                errors_type_0_item = errors_type_0_item_data.to_dict()
                errors.append(errors_type_0_item)

        else:
            errors = self.errors

        errors_total: int | Unset | None
        if isinstance(self.errors_total, Unset):
            errors_total = UNSET
        else:
            errors_total = self.errors_total

        field: str | Unset | None
        if isinstance(self.field, Unset):
            field = UNSET
        else:
            field = self.field

        bound: str | Unset | None
        if isinstance(self.bound, Unset):
            bound = UNSET
        else:
            bound = self.bound

        limit: float | Unset | None
        if isinstance(self.limit, Unset):
            limit = UNSET
        else:
            limit = self.limit

        got: float | Unset | None
        if isinstance(self.got, Unset):
            got = UNSET
        else:
            got = self.got

        valid: list[str] | Unset | None
        if isinstance(self.valid, Unset):
            valid = UNSET
        elif isinstance(self.valid, list):
            valid = self.valid

        else:
            valid = self.valid

        retry_after: float | Unset | None
        if isinstance(self.retry_after, Unset):
            retry_after = UNSET
        else:
            retry_after = self.retry_after

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "type": type_,
                "title": title,
                "status": status,
                "detail": detail,
                "code": code,
            }
        )
        if instance is not UNSET:
            field_dict["instance"] = instance
        if errors is not UNSET:
            field_dict["errors"] = errors
        if errors_total is not UNSET:
            field_dict["errors_total"] = errors_total
        if field is not UNSET:
            field_dict["field"] = field
        if bound is not UNSET:
            field_dict["bound"] = bound
        if limit is not UNSET:
            field_dict["limit"] = limit
        if got is not UNSET:
            field_dict["got"] = got
        if valid is not UNSET:
            field_dict["valid"] = valid
        if retry_after is not UNSET:
            field_dict["retry_after"] = retry_after

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.validation_issue import ValidationIssue

        d = dict(src_dict)
        type_ = d.pop("type")

        title = d.pop("title")

        status = d.pop("status")

        detail = d.pop("detail")

        code = d.pop("code")

        def _parse_instance(data: object) -> str | Unset | None:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        instance = _parse_instance(d.pop("instance", UNSET))

        def _parse_errors(data: object) -> list[ValidationIssue] | Unset | None:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                errors_type_0 = []
                _errors_type_0 = data
                for errors_type_0_item_data in _errors_type_0:
                    errors_type_0_item = ValidationIssue.from_dict(errors_type_0_item_data)

                    errors_type_0.append(errors_type_0_item)

                return errors_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[ValidationIssue] | None | Unset, data)

        errors = _parse_errors(d.pop("errors", UNSET))

        def _parse_errors_total(data: object) -> int | Unset | None:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        errors_total = _parse_errors_total(d.pop("errors_total", UNSET))

        def _parse_field(data: object) -> str | Unset | None:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        field = _parse_field(d.pop("field", UNSET))

        def _parse_bound(data: object) -> str | Unset | None:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        bound = _parse_bound(d.pop("bound", UNSET))

        def _parse_limit(data: object) -> float | Unset | None:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        limit = _parse_limit(d.pop("limit", UNSET))

        def _parse_got(data: object) -> float | Unset | None:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        got = _parse_got(d.pop("got", UNSET))

        def _parse_valid(data: object) -> list[str] | Unset | None:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                valid_type_0 = cast(list[str], data)

                return valid_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[str] | None | Unset, data)

        valid = _parse_valid(d.pop("valid", UNSET))

        def _parse_retry_after(data: object) -> float | Unset | None:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        retry_after = _parse_retry_after(d.pop("retry_after", UNSET))

        problem = cls(
            type_=type_,
            title=title,
            status=status,
            detail=detail,
            code=code,
            instance=instance,
            errors=errors,
            errors_total=errors_total,
            field=field,
            bound=bound,
            limit=limit,
            got=got,
            valid=valid,
            retry_after=retry_after,
        )

        problem.additional_properties = d
        return problem

    @property
    def additional_keys(self) -> list[str]:
        return list(self.additional_properties.keys())

    def __getitem__(self, key: str) -> Any:
        return self.additional_properties[key]

    def __setitem__(self, key: str, value: Any) -> None:
        self.additional_properties[key] = value

    def __delitem__(self, key: str) -> None:
        del self.additional_properties[key]

    def __contains__(self, key: str) -> bool:
        return key in self.additional_properties
