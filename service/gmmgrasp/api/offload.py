"""Run blocking domain calls on a bounded pool from async handlers, so the event loop stays free."""

from __future__ import annotations

import asyncio
import logging
import threading
import time
from collections.abc import Callable
from concurrent.futures import Future
from typing import ParamSpec, TypeVar

from starlette.requests import ClientDisconnect, Request

from gmmgrasp.boundary import metrics
from gmmgrasp.errors import ServiceBusyError
from gmmgrasp.pools import BoundedPool

P = ParamSpec("P")
R = TypeVar("R")

log = logging.getLogger("gmmgrasp.api")


async def run_on(pool: BoundedPool, fn: Callable[P, R], /, *args: P.args, **kwargs: P.kwargs) -> R:
    """Await ``fn(*args, **kwargs)`` on ``pool``; a full pool raises ``ServiceBusyError`` (503)."""
    return await asyncio.wrap_future(_submit(pool, fn, *args, **kwargs))


def _submit(pool: BoundedPool, fn: Callable[P, R], /, *args: P.args, **kwargs: P.kwargs) -> Future[R]:
    """``pool.submit``; a refusal names the pool (the 503 is counted under it)."""
    try:
        return pool.submit(fn, *args, **kwargs)
    except ServiceBusyError as exc:
        exc.pool = exc.pool or pool.name
        raise


async def _client_gone(request: Request) -> None:
    """Return when the client of ``request`` (its body already read) disconnects."""
    while True:
        message = await request.receive()
        if message["type"] == "http.disconnect":
            return


async def run_cancellable(
    request: Request, pool: BoundedPool, op: str, fn: Callable[[threading.Event], R]
) -> R:
    """Await ``fn(cancel)`` on ``pool``, setting ``cancel`` if the HTTP client hangs up first.

    A job still waiting for a worker is dropped at once; a running one stops at its next clock check
    (``planning``'s clocks read the event). Either way its pool slot is free when this returns, which
    is then by raising ``ClientDisconnect`` (nothing is sent; metrics count it as 499). The time from
    the disconnect to the job's end is observed in ``gmmgrasp_cancel_latency_seconds{op}``.
    A full pool raises ``ServiceBusyError`` (503).
    """
    cancel = threading.Event()
    future = _submit(pool, fn, cancel)
    job = asyncio.wrap_future(future)
    gone = asyncio.ensure_future(_client_gone(request))
    try:
        await asyncio.wait((job, gone), return_when=asyncio.FIRST_COMPLETED)
    except asyncio.CancelledError:  # the server is shutting down this handler: stop the job too
        cancel.set()
        future.cancel()
        raise
    finally:
        gone.cancel()
    if not job.done():
        t0 = time.perf_counter()
        cancel.set()
        queued = future.cancel()  # True: it had not started, and never will
        await asyncio.wait((job,))
        stopped = time.perf_counter() - t0
        metrics.CANCEL_LATENCY.labels(op).observe(stopped)
        log.info(
            "%s %s: client went away; %s %.1f ms after the disconnect",
            request.method,
            request.url.path,
            "dropped from the queue" if queued else "stopped",
            stopped * 1e3,
        )
        raise ClientDisconnect
    return job.result()
