"""Bounded worker pools that keep CPU-heavy work off the event loop and off Zenoh's threads.

``BoundedPool.submit`` never queues without bound: when ``workers + queue`` jobs are in flight it
raises ``ServiceBusyError`` at once (the adapters turn that into 503 + Retry-After), so a burst of
plans cannot pile up minutes of work behind a client that has long given up.
"""

from __future__ import annotations

import contextlib
import os
import threading
from collections.abc import Callable
from concurrent.futures import Future, ThreadPoolExecutor
from typing import Literal, ParamSpec, TypeVar

from gmmgrasp.errors import ServiceBusyError
from gmmgrasp.settings import Pools
from gmmgrasp.vetting import BodyVetter

P = ParamSpec("P")
R = TypeVar("R")


class BoundedPool:
    """A thread pool with ``workers`` threads and at most ``queue`` jobs waiting."""

    def __init__(self, name: str, workers: int, queue: int, retry_after: float, nice: int = 0) -> None:
        self.name = name
        self.capacity = workers + queue
        self.retry_after = retry_after
        self._slots = threading.BoundedSemaphore(self.capacity)
        self._executor = ThreadPoolExecutor(
            max_workers=workers,
            thread_name_prefix=f"gmmgrasp-{name}",
            initializer=_lower_thread_priority,
            initargs=(nice,),
        )
        self._in_flight = 0
        self._lock = threading.Lock()

    @property
    def in_flight(self) -> int:
        """Jobs running or waiting."""
        return self._in_flight

    def submit(self, fn: Callable[P, R], /, *args: P.args, **kwargs: P.kwargs) -> Future[R]:
        """Run ``fn`` on the pool; raises ``ServiceBusyError`` when the pool is full."""
        if not self._slots.acquire(blocking=False):
            raise ServiceBusyError(
                f"the {self.name} pool is full ({self.capacity} jobs in flight); retry later",
                retry_after=self.retry_after,
            )
        with self._lock:
            self._in_flight += 1
        try:
            future = self._executor.submit(fn, *args, **kwargs)
        except BaseException:
            self._release()
            raise
        future.add_done_callback(lambda _f: self._release())
        return future

    def _release(self) -> None:
        with self._lock:
            self._in_flight -= 1
        self._slots.release()

    def shutdown(self, wait: bool = True) -> None:
        self._executor.shutdown(wait=wait, cancel_futures=True)


def _lower_thread_priority(nice: int) -> None:
    """Make the calling thread ``nice`` steps nicer (Linux: the nice value is per thread, so
    ``setpriority`` on the thread id leaves the event loop's thread as it is)."""
    if nice > 0 and hasattr(os, "setpriority"):
        tid = threading.get_native_id()
        with contextlib.suppress(OSError):  # a sandbox may forbid it: the pool still works, un-niced
            os.setpriority(os.PRIO_PROCESS, tid, os.getpriority(os.PRIO_PROCESS, tid) + nice)


class WorkPools:
    """The service's pools: ``plan`` (bounded, 503 when full), ``compute`` (grasps, large batches),
    ``quick`` (IK) and ``bodies``, the processes that vet large request bodies (``vetting.py``)."""

    def __init__(self, options: Pools) -> None:
        self.options = options
        self.plan = BoundedPool(
            "plan", options.plan_workers, options.plan_queue, options.retry_after, options.worker_nice
        )
        # Compute jobs are short (milliseconds); a deep queue is fine, but still bounded.
        self.compute = BoundedPool(
            "compute",
            options.compute_workers,
            64 * options.compute_workers,
            options.retry_after,
            options.worker_nice,
        )
        self.quick = BoundedPool(
            "quick",
            options.quick_workers,
            64 * options.quick_workers,
            options.retry_after,
            options.worker_nice,
        )
        self.bodies = BodyVetter(
            options.decode_workers,
            options.decode_queue,
            options.decode_inline_bytes,
            options.retry_after,
            inline_values=options.decode_inline_values,
        )

    def named(self, name: Literal["quick", "compute", "plan"]) -> BoundedPool:
        """The thread pool a catalog ``PoolName`` other than ``inline`` names."""
        return {"quick": self.quick, "compute": self.compute, "plan": self.plan}[name]

    def shutdown(self, wait: bool = True) -> None:
        self.plan.shutdown(wait)
        self.compute.shutdown(wait)
        self.quick.shutdown(wait)
        self.bodies.shutdown(wait)
