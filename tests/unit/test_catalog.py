"""The operation table (boundary/catalog.py): both adapters serve exactly its entries, and a new
entry is served over HTTP and Zenoh with nothing else changed."""

from __future__ import annotations

import json
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
import zenoh
from fastapi.testclient import TestClient

from gmmgrasp.api import body
from gmmgrasp.api.app import create_app
from gmmgrasp.api.auth import required_scope
from gmmgrasp.boundary import catalog
from gmmgrasp.bus import keys
from gmmgrasp.bus.config import zenoh_config
from gmmgrasp.bus.service import ZenohBus, default_operations
from gmmgrasp.pools import WorkPools
from gmmgrasp.registry import LoadedRobot, Registry, load_registry
from gmmgrasp.schemas import ReachabilityRequest, WireModel, make_pose
from gmmgrasp.settings import Limits, Settings
from gmmgrasp.testing import free_port


class EchoRequest(WireModel):
    n: int


class EchoResponse(WireModel):
    robot: str
    twice: int


def echo(loaded: LoadedRobot, request: EchoRequest, limits: Limits) -> EchoResponse:
    del limits
    return EchoResponse(robot=loaded.name, twice=2 * request.n)


TOY = catalog.Operation(
    name="echo",
    operation_id="echo_twice",
    request=EchoRequest,
    response=EchoResponse,
    run=echo,
    pool="compute",
    tag="robots",
    summary="Twice n",
    description="A toy operation: one catalog entry, served by both adapters.",
    problems=(404, 422),
)


@pytest.fixture(scope="module")
def registry(tmp_path_factory: pytest.TempPathFactory) -> Registry:
    return load_registry(tmp_path_factory.mktemp("no-tables"), ["panda"], require_tables=False)


@pytest.fixture()
def with_toy(monkeypatch: pytest.MonkeyPatch) -> Iterator[None]:
    """``TOY`` appended to the table; the request models the document declares restored after."""
    monkeypatch.setattr(catalog, "OPERATIONS", (*catalog.OPERATIONS, TOY))
    declared = list(body.BODY_MODELS)
    try:
        yield
    finally:
        body.BODY_MODELS[:] = declared


def _settings(**more: Any) -> Settings:
    return Settings(robots=["panda"], require_tables=False, **more)


def _post_ops(app_paths: dict[str, Any]) -> dict[str, str]:
    """``path -> operationId`` of the POST operations under ``/v1/robots/{robot}/``."""
    prefix = "/v1/robots/{robot}/"
    return {
        p[len(prefix) :]: item["post"]["operationId"]
        for p, item in app_paths.items()
        if p.startswith(prefix) and "post" in item
    }


def test_both_adapters_serve_the_table(registry: Registry) -> None:
    app = create_app(_settings(zenoh_enabled=False), registry)
    served = _post_ops(app.openapi()["paths"])
    assert served == {op.name: op.operation_id for op in catalog.OPERATIONS}
    assert set(default_operations()) == {"info"} | {op.name for op in catalog.OPERATIONS}
    for op in catalog.OPERATIONS:
        bus_op = default_operations()[op.name]
        assert (bus_op.request_model, bus_op.run, bus_op.pool) == (op.request, op.run, op.pool)
    scopes = {op.name: required_scope(f"/v1/robots/panda/{op.name}") for op in catalog.OPERATIONS}
    plans = {"plan": "plan", "motion": "plan", "base-placement": "plan"}
    assert scopes == {op.name: plans.get(op.name, "query") for op in catalog.OPERATIONS}


def test_one_offload_policy() -> None:
    (reach,) = (op for op in catalog.OPERATIONS if op.name == "reachability")
    bus_reach = default_operations()["reachability"]

    def batch(n: int) -> ReachabilityRequest:
        return ReachabilityRequest(poses=[make_pose(0.4, 0.0, 0.3)] * n)

    small, large = batch(catalog.INLINE_POSES), batch(catalog.INLINE_POSES + 1)
    assert reach.pool_for(small) == bus_reach.pool_of(small) == "inline"
    assert reach.pool_for(large) == bus_reach.pool_of(large) == "compute"
    for op in catalog.OPERATIONS:
        if op.pool != "inline":
            assert op.pool_for(large) == op.pool  # the policy only moves inline work


def test_a_new_entry_is_served_over_http(registry: Registry, with_toy: None) -> None:
    del with_toy
    with TestClient(create_app(_settings(zenoh_enabled=False), registry)) as client:
        r = client.post("/v1/robots/panda/echo", json={"n": 21})
        assert r.status_code == 200, r.text
        assert r.json() == {"robot": "panda", "twice": 42}
        bad = client.post("/v1/robots/panda/echo", json={"n": "21"})
        assert bad.status_code == 422 and bad.headers["content-type"] == "application/problem+json"
        assert client.post("/v1/robots/nobody/echo", json={"n": 1}).status_code == 404
        doc = client.app.openapi()  # type: ignore[attr-defined]  # TestClient.app is the ASGI app
    op = doc["paths"]["/v1/robots/{robot}/echo"]["post"]
    assert op["operationId"] == "echo_twice" and op["summary"] == "Twice n"
    assert op["x-gmmgrasp-scope"] == "query"  # not on the plan pool
    assert op["requestBody"]["content"]["application/json"]["schema"]["$ref"].endswith("/EchoRequest")


def _get(session: zenoh.Session, key: str, payload: bytes) -> zenoh.Reply:
    deadline = time.monotonic() + 10.0
    while time.monotonic() < deadline:
        replies = list(session.get(key, payload=payload, timeout=5.0))
        if replies:
            return replies[0]
        time.sleep(0.05)  # the queryable is not yet known to the peer
    raise AssertionError(f"no reply on {key}")


def test_a_new_entry_is_served_over_zenoh(registry: Registry, with_toy: None, tmp_path: Path) -> None:
    del with_toy, tmp_path
    endpoint = f"tcp/127.0.0.1:{free_port()}"
    settings = _settings(zenoh_listen=[endpoint], zenoh_mode="peer")
    pools = WorkPools(settings.pools)
    bus = ZenohBus(settings, registry, pools).start()
    try:
        with zenoh.open(zenoh_config("peer", connect=[endpoint])) as session:
            reply = _get(session, keys.operation("panda", "echo"), json.dumps({"n": 21}).encode())
            assert reply.ok is not None, reply.err and reply.err.payload.to_string()
            assert json.loads(reply.ok.payload.to_bytes()) == {"robot": "panda", "twice": 42}
            bad = _get(session, keys.operation("panda", "echo"), b'{"n": "21"}')
            assert bad.err is not None and json.loads(bad.err.payload.to_bytes())["status"] == 422
    finally:
        bus.close()
        pools.shutdown()
