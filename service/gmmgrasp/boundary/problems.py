"""RFC 9457 problem details: one problem type per ``GmmGraspError`` class, shared by HTTP and Zenoh.

The type URI is ``urn:gmmgrasp:problem:<code>`` where ``code`` is the error class's ``code``; the
HTTP status comes from the nearest class in ``STATUS_BY_CLASS`` along the exception's MRO, so a new
subclass in ``errors.py`` gets its own type and its parent's status without touching this file.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence, Sized
from http import HTTPStatus
from itertools import islice
from typing import Any

from gmmgrasp import errors
from gmmgrasp.schemas import Problem, ValidationIssue
from gmmgrasp.wire import MAX_ISSUES

PROBLEM_TYPE_PREFIX = "urn:gmmgrasp:problem:"
PROBLEM_JSON = "application/problem+json"

#: HTTP status per error class; looked up along the MRO (most specific first).
STATUS_BY_CLASS: dict[type[errors.GmmGraspError], int] = {
    errors.GmmGraspError: 500,
    errors.InvalidInputError: 422,
    errors.LimitExceededError: 413,
    errors.UnknownRobotError: 404,
    errors.UnknownModelFileError: 404,
    errors.UnknownFrameError: 422,
    errors.UnknownJointError: 422,
    errors.RobotSpecError: 500,
    errors.IKFailedError: 422,
    errors.TableError: 500,
    errors.NoTableError: 409,
    errors.ServiceBusyError: 503,
    errors.AuthenticationError: 401,
    errors.PermissionDeniedError: 403,
    errors.UnsupportedMediaTypeError: 415,
}

#: Problem types that are not an error class: the request failed before reaching the domain.
INTERNAL_ERROR = "internal-error"


def problem_type(code: str) -> str:
    """The problem type URI for an error ``code``."""
    return PROBLEM_TYPE_PREFIX + code


def status_for(exc_type: type[errors.GmmGraspError]) -> int:
    """HTTP status of an error class (the nearest mapped ancestor's)."""
    for klass in exc_type.__mro__:
        if klass in STATUS_BY_CLASS:
            return STATUS_BY_CLASS[klass]
    return 500


def _title(code: str) -> str:
    return code.replace("-", " ").capitalize()


def problem_from_error(exc: errors.GmmGraspError, instance: str | None = None) -> Problem:
    """The problem body for a domain error, with its diagnostics as extension members."""
    if isinstance(exc, errors._RequestValidationFailedError):
        return problem_from_validation(exc.issues, instance=instance, total=exc.total)
    status = status_for(type(exc))
    extra: dict[str, Any] = {}
    if isinstance(exc, errors.InvalidInputError):
        extra["field"] = exc.field
    if isinstance(exc, errors.LimitExceededError):
        extra.update(bound=exc.bound, limit=exc.limit, got=exc.got)
    if isinstance(exc, errors._UnknownNameError):
        extra["valid"] = list(exc.valid)
    if isinstance(exc, errors.ServiceBusyError):
        extra["retry_after"] = exc.retry_after
    if isinstance(exc, errors.IKFailedError):
        extra.update(
            position_error=exc.position_error,
            orientation_error=exc.orientation_error,
            iterations=exc.iterations,
        )
    if isinstance(exc, errors.TableError):
        extra.update(path=exc.path, check=exc.check)
    if isinstance(exc, errors.PermissionDeniedError):
        extra["scope"] = exc.scope
    return Problem(
        type=problem_type(exc.code),
        title=_title(exc.code),
        status=status,
        detail=str(exc),
        instance=instance,
        code=exc.code,
        **extra,
    )


def _pointer(loc: Sequence[Any]) -> str:
    """The RFC 6901 pointer of a pydantic ``loc``: ``""`` is the whole body."""
    if not loc:
        return ""
    return "/" + "/".join(str(p).replace("~", "~0").replace("/", "~1") for p in loc)


def problem_from_validation(
    issues: Iterable[dict[str, Any]], instance: str | None = None, *, total: int | None = None
) -> Problem:
    """A 422 ``invalid-input`` problem from pydantic's error list (``loc``, ``msg``, ``type``).

    Lists the first ``MAX_ISSUES`` issues; ``errors_total`` (and the detail) count all of them,
    ``total`` when the caller already cut the list.
    """
    items = [
        ValidationIssue(
            pointer=_pointer(e.get("loc", ())), message=str(e.get("msg", "")), type=str(e.get("type", ""))
        )
        for e in islice(issues, MAX_ISSUES)
    ]
    if total is None:
        total = len(items) + sum(1 for _ in issues) if not isinstance(issues, Sized) else len(issues)
    total = max(total, len(items))
    first = items[0] if items else None
    detail = f"{first.pointer or 'the body'}: {first.message}" if first else "request validation failed"
    if total > 1:
        detail += f" (and {total - 1} more)"
    code = errors.InvalidInputError.code
    return Problem(
        type=problem_type(code),
        title=_title(code),
        status=422,
        detail=detail,
        instance=instance,
        code=code,
        errors=items,
        errors_total=total,
        field=first.pointer if first else None,
    )


def problem_from_status(status: int, detail: str, instance: str | None = None) -> Problem:
    """A problem for a plain HTTP error (unknown route, wrong method): type ``about:blank``."""
    phrase = HTTPStatus(status).phrase if status in HTTPStatus._value2member_map_ else "Error"
    code = phrase.lower().replace(" ", "-")
    return Problem(
        type="about:blank", title=phrase, status=status, detail=detail, instance=instance, code=code
    )


def problem_internal(instance: str | None = None) -> Problem:
    """The last-resort 500 body (the cause is logged, never sent)."""
    return Problem(
        type=problem_type(INTERNAL_ERROR),
        title="Internal error",
        status=500,
        detail="an unexpected error occurred; it has been logged",
        instance=instance,
        code=INTERNAL_ERROR,
    )


def documented_types() -> dict[str, tuple[int, str]]:
    """``code -> (status, first docstring line)`` for every error class: the problem-type table."""
    out: dict[str, tuple[int, str]] = {}

    def walk(klass: type[errors.GmmGraspError]) -> None:
        if not klass.__name__.startswith("_"):
            doc = (klass.__doc__ or "").strip().splitlines()[0] if klass.__doc__ else ""
            out.setdefault(klass.code, (status_for(klass), doc))
        for sub in klass.__subclasses__():
            walk(sub)

    walk(errors.GmmGraspError)
    out[INTERNAL_ERROR] = (500, "An unexpected server error (a bug); the cause is logged.")
    return out
