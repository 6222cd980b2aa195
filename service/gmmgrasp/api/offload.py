"""Run blocking domain calls on a bounded pool from async handlers, so the event loop stays free."""

from __future__ import annotations

import asyncio
from collections.abc import Callable
from typing import ParamSpec, TypeVar

from gmmgrasp.pools import BoundedPool

P = ParamSpec("P")
R = TypeVar("R")


async def run_on(pool: BoundedPool, fn: Callable[P, R], /, *args: P.args, **kwargs: P.kwargs) -> R:
    """Await ``fn(*args, **kwargs)`` on ``pool``; a full pool raises ``ServiceBusyError`` (503)."""
    return await asyncio.wrap_future(pool.submit(fn, *args, **kwargs))
