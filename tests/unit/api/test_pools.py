"""Bounded pools: refuse work when full (service-busy), never queue without bound."""

from __future__ import annotations

import threading
from collections.abc import Callable

import pytest
from fastapi.testclient import TestClient

from gmmgrasp.errors import ServiceBusyError
from gmmgrasp.pools import BoundedPool
from gmmgrasp.registry import Registry
from gmmgrasp.settings import Pools
from gmmgrasp.testing import metric_samples

POSE = {"position": {"x": 0.45, "y": 0.1, "z": 0.35}, "orientation": {"x": 1.0, "y": 0.0, "z": 0.0, "w": 0.0}}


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


def _rejected(client: TestClient, pool: str) -> float:
    text = client.get("/metrics").text
    samples = metric_samples(text, "gmmgrasp_pool_rejected_total")
    return sum(v for labels, v in samples if labels["pool"] == pool)


def test_a_503_is_counted_under_the_pool_that_refused(
    registry_without_tables: Registry, client_factory: Callable[..., TestClient]
) -> None:
    """IK runs on the compute pool: its refusal counts as ``compute``, not ``plan``."""
    with client_factory(registry_without_tables, pools=Pools(compute_workers=1)) as client:
        pool = client.app.state.service.pools.compute  # type: ignore[attr-defined]  # FastAPI app state
        gate = threading.Event()
        try:
            for _ in range(pool.capacity):  # occupy every slot
                pool.submit(gate.wait, 10.0)
            before = _rejected(client, "compute"), _rejected(client, "plan")
            r = client.post("/v1/robots/panda/ik", json={"pose": POSE})
            assert r.status_code == 503, r.text
            assert r.json()["type"] == "urn:gmmgrasp:problem:service-busy"
            assert (_rejected(client, "compute"), _rejected(client, "plan")) == (before[0] + 1, before[1])
        finally:
            gate.set()
