"""The exception hierarchy: one root, narrow subclasses that carry their diagnostics.

The HTTP and Zenoh adapters map each class to exactly one RFC 9457 problem type, so a new error
kind means a new class here, never a string to parse.
"""

from __future__ import annotations

from collections.abc import Iterable
from pathlib import Path
from typing import Any


class GmmGraspError(Exception):
    """Root of every error this package raises on purpose."""

    #: Short machine-readable slug; the adapters build the problem type URI from it.
    code: str = "gmmgrasp-error"


class InvalidInputError(GmmGraspError, ValueError):
    """Input that is malformed: wrong shape, non-finite numbers, lower > upper, zero quaternion."""

    code = "invalid-input"

    def __init__(self, message: str, *, field: str | None = None) -> None:
        super().__init__(message)
        self.field = field


class _RequestValidationFailedError(InvalidInputError):
    """A request body that fails schema validation; keeps the first issues and how many there were.

    Not a problem type of its own (hence private): it is rendered as the ``invalid-input`` problem
    with the issue list (``problems.problem_from_validation``).
    """

    def __init__(self, issues: list[dict[str, Any]], total: int) -> None:
        first = issues[0] if issues else {}
        super().__init__(str(first.get("msg", "request validation failed")), field=None)
        #: The first issues (pydantic's ``loc``, ``msg``, ``type``), at most ``MAX_ISSUES`` of them.
        self.issues = issues
        #: How many issues validation found in all.
        self.total = total


class LimitExceededError(InvalidInputError):
    """A request exceeds a configured bound (poses per call, grasps, obstacles, triangles, ...)."""

    code = "limit-exceeded"

    def __init__(self, bound: str, limit: float, got: float) -> None:
        super().__init__(f"{bound} is limited to {limit:g}, got {got:g}", field=bound)
        self.bound = bound
        self.limit = limit
        self.got = got


class _UnknownNameError(GmmGraspError, KeyError):
    kind = "name"

    def __init__(self, name: str, valid: Iterable[str]) -> None:
        self.name = name
        self.valid = sorted(valid)
        super().__init__(f"unknown {self.kind} {name!r}; valid {self.kind}s: {', '.join(self.valid)}")

    def __str__(self) -> str:  # KeyError would quote the message otherwise
        return str(self.args[0])


class UnknownRobotError(_UnknownNameError):
    """No robot spec (or no loaded table) with that name."""

    code = "unknown-robot"
    kind = "robot"


class UnknownFrameError(_UnknownNameError):
    """A frame name that the robot model does not have."""

    code = "unknown-frame"
    kind = "frame"


class UnknownJointError(_UnknownNameError):
    """A joint name that the robot model does not have."""

    code = "unknown-joint"
    kind = "joint"


class UnknownModelFileError(_UnknownNameError):
    """A robot model file (URDF mesh) that the robot's URDF does not reference."""

    code = "unknown-model-file"
    kind = "model file"


class RobotSpecError(GmmGraspError):
    """A robot spec file that cannot be read or does not describe a usable arm."""

    code = "robot-spec-error"

    def __init__(self, path: Path | str, message: str) -> None:
        super().__init__(f"{path}: {message}")
        self.path = str(path)


class IKFailedError(GmmGraspError):
    """IK did not converge within tolerance; keeps the best residual found."""

    code = "ik-failed"

    def __init__(self, position_error: float, orientation_error: float, iterations: int) -> None:
        super().__init__(
            f"IK did not converge: best residual {position_error * 1e3:.3f} mm, "
            f"{orientation_error:.4f} rad after {iterations} iterations"
        )
        self.position_error = position_error
        self.orientation_error = orientation_error
        self.iterations = iterations


class TableError(GmmGraspError):
    """A table file that fails a check: missing, truncated, checksum, model hash, format version."""

    code = "table-error"

    def __init__(self, path: Path | str, check: str, message: str) -> None:
        super().__init__(f"{path}: check {check!r} failed: {message}")
        self.path = str(path)
        self.check = check


class NoTableError(GmmGraspError):
    """The robot exists but the service has no table loaded for it."""

    code = "no-table"

    def __init__(self, robot: str) -> None:
        super().__init__(f"no reachability table is loaded for robot {robot!r}")
        self.robot = robot


class ServiceBusyError(GmmGraspError):
    """A bounded worker pool is full; the caller should retry after ``retry_after`` seconds.

    ``pool`` names the pool that refused (``plan``, ``compute``, ...): the 503s are counted by it in
    ``gmmgrasp_pool_rejected{pool}``; None until the caller that submitted the job says."""

    code = "service-busy"

    def __init__(self, message: str, retry_after: float = 1.0, pool: str | None = None) -> None:
        super().__init__(message)
        self.retry_after = retry_after
        self.pool = pool


class AuthenticationError(GmmGraspError):
    """The request carries no API key (``Authorization: Bearer <key>``) and this path needs one."""

    code = "unauthorized"

    def __init__(self, message: str = "this request needs an API key: 'Authorization: Bearer <key>'") -> None:
        super().__init__(message)


class InvalidAPIKeyError(AuthenticationError):
    """The request's API key is not one the service holds (unknown, revoked or mistyped)."""

    code = "invalid-api-key"

    def __init__(self) -> None:
        super().__init__("the API key is not valid for this service")


class PermissionDeniedError(GmmGraspError):
    """The API key is valid but lacks the scope this path needs (``query``, ``plan`` or ``metrics``)."""

    code = "forbidden"

    def __init__(self, key_name: str, scope: str) -> None:
        super().__init__(f"API key {key_name!r} does not have the {scope!r} scope this request needs")
        self.key_name = key_name
        self.scope = scope


class UnsupportedMediaTypeError(GmmGraspError):
    """A request body that is not sent as JSON (``Content-Type: application/json``)."""

    code = "unsupported-media-type"

    def __init__(self, media_type: str | None) -> None:
        got = f"got {media_type!r}" if media_type else "got no Content-Type"
        super().__init__(f"request bodies are JSON: send Content-Type: application/json ({got})")
        self.media_type = media_type
