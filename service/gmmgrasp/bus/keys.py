"""Zenoh key expressions of the gmmgrasp v1 interface (DESIGN.md, Interfaces), built in one place."""

from __future__ import annotations

import re

PREFIX = "gmmgrasp/v1"
ROBOTS = f"{PREFIX}/robots"
PROBLEM_ENCODING = "application/problem+json"
JSON_ENCODING = "application/json"


def operation(robot: str, op: str) -> str:
    """``gmmgrasp/v1/<robot>/<op>``: the queryable of one operation."""
    return f"{PREFIX}/{robot}/{op}"


def requests(robot: str) -> str:
    """``gmmgrasp/v1/<robot>/requests/*/*``: what the service subscribes to (``<op>/<request_id>``)."""
    return f"{PREFIX}/{robot}/requests/*/*"


#: A pub/sub request id: one literal key chunk (no ``*``, ``$``, ``/``, ``?``, ``#``), 1-128 characters.
REQUEST_ID = re.compile(r"[A-Za-z0-9_.-]{1,128}")


def valid_request_id(request_id: str) -> bool:
    """Whether ``request_id`` may name a result key (a literal chunk, never a wildcard)."""
    return REQUEST_ID.fullmatch(request_id) is not None


def request(robot: str, op: str, request_id: str) -> str:
    """Where a client publishes one request."""
    return f"{PREFIX}/{robot}/requests/{op}/{request_id}"


def result(robot: str, request_id: str) -> str:
    """Where the service publishes the result of request ``request_id`` (``*``: every result)."""
    return f"{PREFIX}/{robot}/results/{request_id}"


def table(robot: str) -> str:
    """Table status publications (and a queryable answering the latest status)."""
    return f"{PREFIX}/{robot}/table"


def liveliness(zid: str) -> str:
    """The service's liveliness token: ``gmmgrasp/v1/services/<zid>``."""
    return f"{PREFIX}/services/{zid}"


def robot_liveliness(robot: str, zid: str) -> str:
    """One token per served robot: ``gmmgrasp/v1/<robot>/alive/<zid>``."""
    return f"{PREFIX}/{robot}/alive/{zid}"
