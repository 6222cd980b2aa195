"""Bounded pools: refuse work when full (service-busy), never queue without bound."""

from __future__ import annotations

import threading

import pytest

from gmmgrasp.errors import ServiceBusyError
from gmmgrasp.pools import BoundedPool


def test_full_pool_raises_service_busy_and_recovers() -> None:
    pool = BoundedPool("test", workers=1, queue=1, retry_after=2.0)
    gate = threading.Event()
    try:
        f1 = pool.submit(gate.wait, 5.0)
        f2 = pool.submit(gate.wait, 5.0)
        assert pool.in_flight == 2
        with pytest.raises(ServiceBusyError) as info:
            pool.submit(gate.wait, 5.0)
        assert info.value.retry_after == 2.0
        gate.set()
        assert f1.result(timeout=5) and f2.result(timeout=5)
        assert pool.submit(lambda: 42).result(timeout=5) == 42
    finally:
        gate.set()
        pool.shutdown()
