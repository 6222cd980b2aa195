"""Pure ASGI middleware: request body size limit (413 problem) and per-route Prometheus metrics."""

from __future__ import annotations

import time

from starlette.types import ASGIApp, Message, Receive, Scope, Send

from gmmgrasp.api.metrics import HTTP_LATENCY, HTTP_REQUESTS
from gmmgrasp.api.problems import PROBLEM_JSON, problem_from_error
from gmmgrasp.errors import LimitExceededError


class _BodyTooLargeError(Exception):
    pass


class BodyLimitMiddleware:
    """Refuse bodies over ``max_bytes`` with a 413 problem naming the ``max_body_bytes`` bound.

    Checks ``Content-Length`` up front and counts streamed chunks as they arrive, so a lying or
    chunked client cannot make the server buffer more than the bound.
    """

    def __init__(self, app: ASGIApp, max_bytes: int) -> None:
        self.app = app
        self.max_bytes = max_bytes

    async def _reject(self, scope: Scope, send: Send, got: int) -> None:
        problem = problem_from_error(
            LimitExceededError("max_body_bytes", self.max_bytes, got), instance=scope.get("path")
        )
        body = problem.model_dump_json(exclude_none=True).encode()
        await send(
            {
                "type": "http.response.start",
                "status": 413,
                "headers": [
                    (b"content-type", PROBLEM_JSON.encode()),
                    (b"content-length", str(len(body)).encode()),
                    (b"connection", b"close"),
                ],
            }
        )
        await send({"type": "http.response.body", "body": body})

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        declared = None
        for name, value in scope.get("headers", ()):
            if name == b"content-length":
                try:
                    declared = int(value)
                except ValueError:
                    declared = None
                break
        if declared is not None and declared > self.max_bytes:
            await self._reject(scope, send, declared)
            return
        received = 0
        started = False

        async def limited_receive() -> Message:
            nonlocal received
            message = await receive()
            if message["type"] == "http.request":
                received += len(message.get("body", b""))
                if received > self.max_bytes:
                    raise _BodyTooLargeError
            return message

        async def tracking_send(message: Message) -> None:
            nonlocal started
            if message["type"] == "http.response.start":
                started = True
            await send(message)

        try:
            await self.app(scope, limited_receive, tracking_send)
        except _BodyTooLargeError:
            if started:
                raise
            await self._reject(scope, send, received)


class MetricsMiddleware:
    """Count and time every HTTP request by method, route (its operationId) and status."""

    def __init__(self, app: ASGIApp) -> None:
        self.app = app

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        t0 = time.perf_counter()
        status = 500

        async def status_send(message: Message) -> None:
            nonlocal status
            if message["type"] == "http.response.start":
                status = int(message["status"])
            await send(message)

        try:
            await self.app(scope, receive, status_send)
        finally:
            route = scope.get("route")
            # The route's operationId (solve_ik), never the raw path: bounded label cardinality.
            name = getattr(route, "name", None) or "unmatched"
            method = scope.get("method", "")
            HTTP_REQUESTS.labels(method, name, str(status)).inc()
            HTTP_LATENCY.labels(method, name).observe(time.perf_counter() - t0)
