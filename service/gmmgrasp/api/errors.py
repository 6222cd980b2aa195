"""Exception handlers: every failure leaves as ``application/problem+json`` (RFC 9457), never a bare 500."""

from __future__ import annotations

import logging
import math
from typing import Any

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import Response
from starlette.exceptions import HTTPException as StarletteHTTPException
from starlette.routing import Match

from gmmgrasp.boundary.metrics import POOL_REJECTED
from gmmgrasp.boundary.problems import (
    PROBLEM_JSON,
    documented_types,
    problem_from_error,
    problem_from_status,
    problem_from_validation,
    problem_internal,
    problem_type,
)
from gmmgrasp.errors import GmmGraspError, ServiceBusyError
from gmmgrasp.schemas import Problem

log = logging.getLogger("gmmgrasp.api")


def problem_response(problem: Problem, headers: dict[str, str] | None = None) -> Response:
    """Serialise a problem with the right media type and status."""
    body = problem.model_dump_json(exclude_none=True)
    return Response(content=body, status_code=problem.status, media_type=PROBLEM_JSON, headers=headers)


async def _on_domain_error(request: Request, exc: Exception) -> Response:
    assert isinstance(exc, GmmGraspError)
    problem = problem_from_error(exc, instance=request.url.path)
    headers = None
    if isinstance(exc, ServiceBusyError):
        headers = {"Retry-After": str(max(1, math.ceil(exc.retry_after)))}
        POOL_REJECTED.labels(exc.pool or "unknown").inc()
    if problem.status >= 500:
        log.error("domain error on %s: %s", request.url.path, exc)
    return problem_response(problem, headers)


async def _on_validation_error(request: Request, exc: Exception) -> Response:
    assert isinstance(exc, RequestValidationError)
    issues: list[dict[str, Any]] = []
    for e in exc.errors():
        issue = dict(e)
        loc = tuple(issue.get("loc", ()))
        # Pointers go into the JSON body, as over Zenoh: drop FastAPI's leading "body".
        issue["loc"] = loc[1:] if loc[:1] == ("body",) else loc
        issues.append(issue)
    return problem_response(problem_from_validation(issues, instance=request.url.path))


async def _on_http_error(request: Request, exc: Exception) -> Response:
    assert isinstance(exc, StarletteHTTPException)
    detail = exc.detail if isinstance(exc.detail, str) else str(exc.detail)
    if exc.status_code == 400 and request.method == "POST":
        # FastAPI's 400 for a body it cannot decode (not UTF-8, not JSON): the same invalid-input
        # problem as any other malformed body, so clients handle one status for bad bodies.
        issue = {"loc": (), "msg": f"the request body is not valid JSON ({detail})", "type": "json_invalid"}
        return problem_response(problem_from_validation([issue], instance=request.url.path))
    headers = dict(exc.headers) if exc.headers else None
    if exc.status_code == 404 and detail == "Not Found":
        detail = _not_found_detail(request)
    elif exc.status_code == 405 and detail == "Method Not Allowed":
        allowed = (headers or {}).get("allow", (headers or {}).get("Allow", ""))
        detail = f"{request.method} is not allowed on {request.url.path}; allowed: {allowed or 'none'}"
    return problem_response(problem_from_status(exc.status_code, detail, request.url.path), headers)


def _not_found_detail(request: Request) -> str:
    """Say what exists: the path without its trailing slash when that is a route, else where to look."""
    path = request.url.path
    stripped = path.rstrip("/")
    if stripped and stripped != path:
        scope = {**request.scope, "path": stripped}
        for route in request.app.router.routes:
            match, _ = route.matches(scope)
            if match != Match.NONE:
                return f"no route {path}; did you mean {stripped} (without the trailing slash)?"
    return (
        f"no route {path}; the API is under /v1 (GET /v1/robots lists the robots), "
        "health under /livez, /readyz, /metrics; the contract is /openapi.json"
    )


async def _on_unexpected(request: Request, exc: Exception) -> Response:
    log.exception("unhandled error on %s %s", request.method, request.url.path, exc_info=exc)
    return problem_response(problem_internal(request.url.path))


def install_error_handlers(app: FastAPI) -> None:
    """Register the problem+json handlers on ``app``."""
    app.add_exception_handler(GmmGraspError, _on_domain_error)
    app.add_exception_handler(RequestValidationError, _on_validation_error)
    app.add_exception_handler(StarletteHTTPException, _on_http_error)
    app.add_exception_handler(Exception, _on_unexpected)


def problem_responses(*statuses: int) -> dict[int | str, dict[str, Any]]:
    """OpenAPI ``responses`` entries for ``statuses``, each listing the problem types it can carry."""
    by_status: dict[int, list[str]] = {}
    for code, (status, doc) in documented_types().items():
        by_status.setdefault(status, []).append(f"`{problem_type(code)}`: {doc}")
    out: dict[int | str, dict[str, Any]] = {}
    for status in statuses:
        kinds = by_status.get(status, [])
        if status == 422:
            kinds = [*kinds, "(request validation errors carry `errors`: pointer, message, type)"]
        if status == 503:
            kinds = [*kinds, "(sent with a `Retry-After` header, in [s])"]
        desc = "Problem details (RFC 9457). Types: " + "; ".join(kinds) if kinds else "Problem details"
        entry: dict[str, Any] = {
            "description": desc,
            "content": {PROBLEM_JSON: {"schema": {"$ref": "#/components/schemas/Problem"}}},
        }
        if status == 503:
            entry["headers"] = {
                "Retry-After": {
                    "description": "seconds to wait before retrying",
                    "schema": {"type": "integer"},
                }
            }
        out[status] = entry
    return out
