"""Pure ASGI middleware: request body size limit and deadline (413/408 problems), per-route metrics."""

from __future__ import annotations

import asyncio
import logging
import time

from starlette.requests import ClientDisconnect
from starlette.types import ASGIApp, Message, Receive, Scope, Send

from gmmgrasp.boundary.metrics import HTTP_LATENCY, HTTP_REQUESTS, labelled
from gmmgrasp.boundary.problems import PROBLEM_JSON, problem_from_error, problem_from_status
from gmmgrasp.errors import LimitExceededError
from gmmgrasp.schemas import Problem

log = logging.getLogger("gmmgrasp.api")

#: Scope key set when the client went away before its request body was complete (metrics: 499).
CLIENT_GONE = "gmmgrasp.client_gone"
#: The status recorded for such requests (nginx's "client closed request"); nothing is sent.
CLIENT_CLOSED_REQUEST = 499


async def send_problem(send: Send, problem: Problem, *headers: tuple[bytes, bytes]) -> None:
    """Answer with ``problem`` from ASGI middleware (before any route), ``headers`` added, and close
    the connection: the request's unread body is not drained."""
    body = problem.model_dump_json(exclude_none=True).encode()
    await send(
        {
            "type": "http.response.start",
            "status": problem.status,
            "headers": [
                (b"content-type", PROBLEM_JSON.encode()),
                (b"content-length", str(len(body)).encode()),
                *headers,
                (b"connection", b"close"),
            ],
        }
    )
    await send({"type": "http.response.body", "body": body})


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

    async def _reject(self, scope: Scope, send: Send, got: int) -> None:
        error = LimitExceededError("max_body_bytes", self.max_bytes, got)
        await send_problem(send, problem_from_error(error, instance=scope.get("path")))

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        declared = _declared_length(scope)
        if declared is not None and declared > self.max_bytes:
            await self._reject(scope, send, declared)
            return
        body = _LimitedBody(receive, send, self.max_bytes, self.timeout)
        try:
            await self.app(scope, body.receive, body.send)
        except _BodyTooLargeError:
            if body.started:
                raise
            await self._reject(scope, send, body.received)
        except _BodyTimeoutError:
            if body.started:
                raise
            detail = f"the request body did not arrive within {self.timeout:g} s ({body.received} bytes read)"
            await send_problem(send, problem_from_status(408, detail, scope.get("path")))
        except (_ClientGoneError, ClientDisconnect):
            scope[CLIENT_GONE] = True
            log.debug(
                "client went away during %s %s (%d body bytes read)",
                scope.get("method"),
                scope.get("path"),
                body.received,
            )


def _declared_length(scope: Scope) -> int | None:
    """The request's ``Content-Length``, or None (absent or not a number)."""
    for name, value in scope.get("headers", ()):
        if name == b"content-length":
            try:
                return int(value)
            except ValueError:
                return None
    return None


class _LimitedBody:
    """One request's ``receive`` counting body bytes against ``max_bytes`` within ``timeout`` [s] from
    its first read, and ``send`` noting whether the response has started."""

    def __init__(self, receive: Receive, send: Send, max_bytes: int, timeout: float | None) -> None:
        self._receive, self._send = receive, send
        self.max_bytes, self.timeout = max_bytes, timeout
        self.received = 0
        self.started = False
        self._body_done = False
        self._deadline: float | None = None

    async def receive(self) -> Message:
        if self._body_done:
            return await self._receive()  # after the body: disconnect notices, no deadline
        if self.timeout is None:
            message = await self._receive()
        else:
            loop = asyncio.get_running_loop()
            if self._deadline is None:
                self._deadline = loop.time() + self.timeout
            try:  # asyncio.timeout_at: a timer, where wait_for would wrap the receive in a new task
                async with asyncio.timeout_at(self._deadline):
                    message = await self._receive()
            except TimeoutError:
                raise _BodyTimeoutError from None
        if message["type"] == "http.request":
            self.received += len(message.get("body", b""))
            if self.received > self.max_bytes:
                raise _BodyTooLargeError
            self._body_done = not message.get("more_body", False)
        elif message["type"] == "http.disconnect":
            raise _ClientGoneError
        return message

    async def send(self, message: Message) -> None:
        if message["type"] == "http.response.start":
            self.started = True
        await self._send(message)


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
            labelled(HTTP_REQUESTS, method, name, str(status)).inc()
            labelled(HTTP_LATENCY, method, name).observe(time.perf_counter() - t0)
