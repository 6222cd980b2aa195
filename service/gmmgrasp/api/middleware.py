"""Pure ASGI middleware: request body size limit and deadline (413/408 problems), per-route metrics."""

from __future__ import annotations

import asyncio
import logging
import time

from starlette.requests import ClientDisconnect
from starlette.types import ASGIApp, Message, Receive, Scope, Send

from gmmgrasp.boundary.metrics import HTTP_LATENCY, HTTP_REQUESTS
from gmmgrasp.boundary.problems import PROBLEM_JSON, problem_from_error, problem_from_status
from gmmgrasp.errors import LimitExceededError
from gmmgrasp.schemas import Problem

log = logging.getLogger("gmmgrasp.api")

#: Scope key set when the client went away before its request body was complete (metrics: 499).
CLIENT_GONE = "gmmgrasp.client_gone"
#: The status recorded for such requests (nginx's "client closed request"); nothing is sent.
CLIENT_CLOSED_REQUEST = 499


class _BodyTooLargeError(Exception):
    pass


class _BodyTimeoutError(Exception):
    pass


class _ClientGoneError(Exception):
    pass


class BodyLimitMiddleware:
    """Refuse bodies over ``max_bytes`` (413) or slower than ``timeout`` seconds in all (408).

    Checks ``Content-Length`` up front and counts streamed chunks as they arrive, so a lying or
    chunked client cannot make the server buffer more than the bound; the deadline runs from the
    first read of the body to its last chunk, so a client trickling a byte a second is cut off. A
    client that disconnects mid-body is not an error of ours: logged at debug, counted as 499.
    """

    def __init__(self, app: ASGIApp, max_bytes: int, timeout: float | None = None) -> None:
        self.app = app
        self.max_bytes = max_bytes
        self.timeout = timeout

    @staticmethod
    async def _send_problem(send: Send, problem: Problem) -> None:
        body = problem.model_dump_json(exclude_none=True).encode()
        await send(
            {
                "type": "http.response.start",
                "status": problem.status,
                "headers": [
                    (b"content-type", PROBLEM_JSON.encode()),
                    (b"content-length", str(len(body)).encode()),
                    (b"connection", b"close"),
                ],
            }
        )
        await send({"type": "http.response.body", "body": body})

    async def _reject(self, scope: Scope, send: Send, got: int) -> None:
        error = LimitExceededError("max_body_bytes", self.max_bytes, got)
        await self._send_problem(send, problem_from_error(error, instance=scope.get("path")))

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
        body_done = False
        deadline: float | None = None

        async def limited_receive() -> Message:
            nonlocal received, body_done, deadline
            if body_done:
                return await receive()  # after the body: disconnect notices, no deadline
            if self.timeout is None:
                message = await receive()
            else:
                loop = asyncio.get_running_loop()
                if deadline is None:
                    deadline = loop.time() + self.timeout
                try:
                    message = await asyncio.wait_for(receive(), max(0.0, deadline - loop.time()))
                except TimeoutError:
                    raise _BodyTimeoutError from None
            if message["type"] == "http.request":
                received += len(message.get("body", b""))
                if received > self.max_bytes:
                    raise _BodyTooLargeError
                body_done = not message.get("more_body", False)
            elif message["type"] == "http.disconnect":
                raise _ClientGoneError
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
        except _BodyTimeoutError:
            if started:
                raise
            detail = f"the request body did not arrive within {self.timeout:g} s ({received} bytes read)"
            await self._send_problem(send, problem_from_status(408, detail, scope.get("path")))
        except (_ClientGoneError, ClientDisconnect):
            scope[CLIENT_GONE] = True
            log.debug("client went away during %s %s (%d body bytes read)", scope.get("method"),
                      scope.get("path"), received)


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
            if scope.get(CLIENT_GONE) and status == 500:
                status = CLIENT_CLOSED_REQUEST  # nothing was sent: the client had gone
            route = scope.get("route")
            # The route's operationId (solve_ik), never the raw path: bounded label cardinality.
            name = getattr(route, "name", None) or "unmatched"
            method = scope.get("method", "")
            HTTP_REQUESTS.labels(method, name, str(status)).inc()
            HTTP_LATENCY.labels(method, name).observe(time.perf_counter() - t0)
