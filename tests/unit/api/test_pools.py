"""Bounded pools: refuse work when full (service-busy), never queue without bound."""

from __future__ import annotations

import contextlib
import os
import threading
import time
from collections.abc import Callable, Iterator

import pytest
from fastapi.testclient import TestClient

from gmmgrasp.api.examples import REQUESTS
from gmmgrasp.boundary import catalog
from gmmgrasp.boundary.catalog import Operation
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


@contextlib.contextmanager
def _filled(pool: BoundedPool) -> Iterator[None]:
    """Every slot of ``pool`` taken by a job that waits until the block ends (at most 120 s: a first
    IK call may compile kernels meanwhile)."""
    gate = threading.Event()
    try:
        for _ in range(pool.capacity):
            pool.submit(gate.wait, 120.0)
        yield
    finally:
        gate.set()


def test_a_503_is_counted_under_the_pool_that_refused(
    registry_without_tables: Registry, client_factory: Callable[..., TestClient]
) -> None:
    """IK runs on the quick pool: its refusal counts as ``quick``, not ``compute`` nor ``plan``."""
    with client_factory(registry_without_tables, pools=Pools(quick_workers=1)) as client:
        pools = client.app.state.service.pools  # type: ignore[attr-defined]  # FastAPI app state
        with _filled(pools.quick):
            before = [_rejected(client, name) for name in ("quick", "compute", "plan")]
            r = client.post("/v1/robots/panda/ik", json={"pose": POSE})
            assert r.status_code == 503, r.text
            assert r.json()["type"] == "urn:gmmgrasp:problem:service-busy"
            after = [_rejected(client, name) for name in ("quick", "compute", "plan")]
            assert after == [before[0] + 1, before[1], before[2]]


def test_ik_does_not_queue_behind_a_busy_compute_pool(
    registry_without_tables: Registry, client_factory: Callable[..., TestClient]
) -> None:
    """The quick lane: with every compute slot taken (grasps, large batches), IK still answers."""
    with client_factory(registry_without_tables, pools=Pools(compute_workers=1)) as client:
        pool = client.app.state.service.pools.compute  # type: ignore[attr-defined]  # FastAPI app state
        with _filled(pool):
            r = client.post("/v1/robots/panda/ik", json={"pose": POSE})
            assert r.status_code == 200, r.text
            assert pool.in_flight == pool.capacity  # nothing of the compute pool was freed for it


@pytest.mark.parametrize("op", [op for op in catalog.OPERATIONS if op.pool == "plan"], ids=lambda op: op.name)
def test_every_plan_pool_operation_is_503_when_full_and_answers_once_freed(
    op: Operation, registry_with_table: Registry, client_factory: Callable[..., TestClient]
) -> None:
    """Plan, motion and base placement share the bounded plan pool (from the catalog: a new plan-pool
    operation is tested here too): full, each is a 503 service-busy with Retry-After; freed, it runs."""
    url = f"/v1/robots/panda/{op.name}"
    body = next(iter(REQUESTS[op.operation_id].values()))[1]  # the documented example
    pools = Pools(plan_workers=1, plan_queue=0, retry_after=3.0)
    with client_factory(registry_with_table, pools=pools) as client:
        pool = client.app.state.service.pools.plan  # type: ignore[attr-defined]  # FastAPI app state
        gate = threading.Event()
        try:
            pool.submit(gate.wait, 10.0)  # occupy the only slot
            r = client.post(url, json=body)
            assert r.status_code == 503 and r.headers["retry-after"] == "3", r.text
            assert r.json()["type"] == "urn:gmmgrasp:problem:service-busy"
        finally:
            gate.set()
        # the slot is released by the job's done callback, just after the job returns: wait for it
        deadline = time.monotonic() + 10.0
        while pool.in_flight and time.monotonic() < deadline:
            time.sleep(0.01)
        r = client.post(url, json=body)
        assert r.status_code == 200, r.text


def test_pool_threads_run_nicer_than_the_thread_that_made_the_pool() -> None:
    """``worker_nice``: Linux keeps a nice value per thread, so the pool's threads are lowered and the
    caller's (the event loop's) is not."""

    def nice_of_this_thread() -> int:
        return os.getpriority(os.PRIO_PROCESS, threading.get_native_id())

    mine = nice_of_this_thread()
    pool = BoundedPool("t", workers=1, queue=0, retry_after=1.0, nice=3)
    try:
        assert pool.submit(nice_of_this_thread).result(timeout=10) == min(19, mine + 3)
    finally:
        pool.shutdown()
    assert nice_of_this_thread() == mine
    plain = BoundedPool("t", workers=1, queue=0, retry_after=1.0)
    try:
        assert plain.submit(nice_of_this_thread).result(timeout=10) == mine
    finally:
        plain.shutdown()
