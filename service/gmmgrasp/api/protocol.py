"""uvicorn's HTTP protocols with a request-header deadline: idle and trickling connections are closed.

uvicorn closes a keep-alive connection idle after a response (``timeout_keep_alive``) but waits
forever for the first request of a connection and for headers arriving a byte at a time. These
subclasses arm a timer when a connection opens and after every response; when it fires while no
request is being served (its headers never completed), the connection is closed. The body has its
own deadline (``BodyLimitMiddleware``). A request the parser cannot read gets a 400 problem (JSON)
instead of uvicorn's text/plain line.
"""

from __future__ import annotations

import asyncio
import importlib.util
import logging
from typing import Any

from uvicorn.protocols.http.h11_impl import H11Protocol

from gmmgrasp.boundary.problems import PROBLEM_JSON, problem_from_status

log = logging.getLogger("gmmgrasp.api")


class _HeaderDeadline:
    """Mixin over a uvicorn HTTP protocol (``transport``, ``cycle``, ``loop`` are the protocol's)."""

    header_timeout: float = 10.0
    transport: asyncio.Transport
    cycle: Any
    loop: asyncio.AbstractEventLoop
    _header_timer: asyncio.TimerHandle | None = None

    def _arm_header_timer(self) -> None:
        self._disarm_header_timer()
        self._header_timer = self.loop.call_later(self.header_timeout, self._header_timeout_expired)

    def _disarm_header_timer(self) -> None:
        if self._header_timer is not None:
            self._header_timer.cancel()
            self._header_timer = None

    def _header_timeout_expired(self) -> None:
        self._header_timer = None
        serving = self.cycle is not None and not self.cycle.response_complete
        if not serving and not self.transport.is_closing():
            log.debug("closing a connection: request headers incomplete after %g s", self.header_timeout)
            self.transport.close()

    def connection_made(self, transport: asyncio.Transport) -> None:
        super().connection_made(transport)  # type: ignore[misc]  # uvicorn's protocol classes are untyped
        self._arm_header_timer()

    def connection_lost(self, exc: Exception | None) -> None:
        self._disarm_header_timer()
        super().connection_lost(exc)  # type: ignore[misc]  # uvicorn's protocol classes are untyped

    def send_400_response(self, msg: str) -> None:
        """A malformed request (the parser gave up): a 400 problem, then close (uvicorn: text/plain)."""
        problem = problem_from_status(400, f"malformed HTTP request: {msg}")
        body = problem.model_dump_json(exclude_none=True).encode()
        head = (
            f"HTTP/1.1 400 Bad Request\r\ncontent-type: {PROBLEM_JSON}\r\n"
            f"content-length: {len(body)}\r\nconnection: close\r\n\r\n"
        )
        self.transport.write(head.encode("ascii") + body)
        self.transport.close()

    def on_response_complete(self) -> None:
        super().on_response_complete()  # type: ignore[misc]  # uvicorn's protocol classes are untyped
        if not self.transport.is_closing():
            self._arm_header_timer()  # the next request's headers get the same deadline


def protocol_class(parser: str, header_timeout: float) -> type[asyncio.Protocol]:
    """The uvicorn protocol for ``parser`` (auto: httptools when installed) with a header deadline."""
    base: type[asyncio.Protocol] = H11Protocol
    if parser == "httptools" or (parser == "auto" and importlib.util.find_spec("httptools") is not None):
        from uvicorn.protocols.http.httptools_impl import HttpToolsProtocol

        base = HttpToolsProtocol
    return type(
        f"HeaderDeadline{base.__name__}", (_HeaderDeadline, base), {"header_timeout": header_timeout}
    )
