"""Hostile Zenoh input (issue #13): floods, huge mesh indices, wildcard request ids; readiness in
client mode follows the router."""

from __future__ import annotations

import json
import queue
import time
from collections.abc import Callable

import zenoh
from fastapi.testclient import TestClient

from gmmgrasp.api.app import create_app
from gmmgrasp.bus import keys
from gmmgrasp.bus.config import zenoh_config
from gmmgrasp.bus.service import ZenohBus
from gmmgrasp.pools import WorkPools
from gmmgrasp.registry import Registry
from gmmgrasp.settings import Settings

POSE = {"position": {"x": 0.4, "y": 0.0, "z": 0.3}, "orientation": {"x": 0, "y": 0, "z": 0, "w": 1}}
TEMPLATE = {"object_pose": POSE, "object": {"type": "cylinder", "radius": 0.03, "height": 0.1}}
FAST = 2.0  # [s] generous for a loaded machine; before the fix a flood held the callback 25 s


def _problem(session: zenoh.Session, op: str, payload: bytes) -> tuple[float, dict[str, object]]:
    t0 = time.perf_counter()
    replies = list(session.get(keys.operation("panda", op), payload=payload, timeout=60.0))
    elapsed = time.perf_counter() - t0
    assert len(replies) == 1 and replies[0].err is not None
    return elapsed, json.loads(replies[0].err.payload.to_bytes())


def test_floods_are_refused_fast_with_a_capped_error_list(peer: zenoh.Session) -> None:
    elapsed, problem = _problem(peer, "reachability", json.dumps({"poses": [1] * 1_000_000}).encode())
    assert elapsed < FAST and problem["status"] == 413 and problem["bound"] == "max_json_values"
    elapsed, problem = _problem(peer, "reachability", json.dumps({"poses": [1] * 20_000}).encode())
    assert elapsed < FAST and problem["status"] == 413 and problem["bound"] == "max_poses_per_request"
    elapsed, problem = _problem(peer, "reachability", json.dumps({"poses": [1] * 10_000}).encode())
    assert elapsed < FAST and problem["status"] == 422
    assert len(problem["errors"]) == 20 and problem["errors_total"] == 10_000  # type: ignore[arg-type]  # the problem body is untyped JSON
    elapsed, problem = _problem(peer, "plan", json.dumps({**TEMPLATE, "obstacles": [1] * 1_000_000}).encode())
    assert elapsed < FAST and problem["status"] == 413 and problem["bound"] == "max_obstacles"
    keys_flood = ",".join(f'"k{i}":1' for i in range(200_000))
    elapsed, problem = _problem(peer, "ik", ('{"pose": {' + keys_flood + "}}").encode())
    assert elapsed < FAST and problem["status"] == 413 and problem["bound"] == "max_json_values"
    few = ",".join(f'"k{i}":1' for i in range(1_000))
    elapsed, problem = _problem(peer, "ik", ('{"pose": {' + few + "}}").encode())
    assert elapsed < FAST and problem["status"] == 422 and problem["field"] == ""


def test_a_vertex_index_past_int64_is_422(peer: zenoh.Session) -> None:
    mesh = {
        "type": "mesh",
        "pose": POSE,
        "vertices": [{"x": 0.0, "y": 0.0, "z": 0.0}, {"x": 0.1, "y": 0.0, "z": 0.0}, {"x": 0.0, "y": 0.1, "z": 0.0}],  # noqa: E501  # one mesh literal reads best on one line
        "triangles": [{"vertex_indices": [0, 1, 2**63]}],
    }
    for body, pointer in [
        ({**TEMPLATE, "sampler": "uniform", "obstacles": [mesh]}, "/obstacles/0/triangles/0/vertex_indices"),
        ({**TEMPLATE, "sampler": "uniform", "target": mesh}, "/target/triangles/0/vertex_indices"),
    ]:
        _, problem = _problem(peer, "plan", json.dumps(body).encode())
        assert problem["status"] == 422 and problem["field"] == pointer, problem


def test_wildcard_request_ids_are_dropped_never_published(peer: zenoh.Session) -> None:
    results: queue.Queue[zenoh.Sample] = queue.Queue()
    bystander: queue.Queue[zenoh.Sample] = queue.Queue()
    with (
        peer.declare_subscriber("gmmgrasp/v1/panda/results/**", results.put),
        peer.declare_subscriber("gmmgrasp/v1/panda/results/someone-else", bystander.put),
    ):
        time.sleep(0.3)  # let the subscriptions propagate to the service
        for bad in ("*", "**", "a$*", "x" * 129):
            peer.put(f"gmmgrasp/v1/panda/requests/info/{bad}", b"")
        peer.put("gmmgrasp/v1/panda/requests/info/**", b"")
        peer.put(keys.request("panda", "info", "good-1"), b"")
        got = []
        deadline = time.monotonic() + 3.0
        while time.monotonic() < deadline:
            try:
                got.append(str(results.get(timeout=0.2).key_expr))
            except queue.Empty:
                if "gmmgrasp/v1/panda/results/good-1" in got:
                    break
    assert got == ["gmmgrasp/v1/panda/results/good-1"], got
    assert bystander.empty()


def test_readyz_in_client_mode_follows_the_router(
    bus_registry: Registry, free_port: Callable[[], int]
) -> None:
    endpoint = f"tcp/127.0.0.1:{free_port()}"
    router = zenoh.open(zenoh_config("router", listen=[endpoint]))
    settings = Settings(robots=["panda"], require_tables=False, zenoh_mode="client", zenoh_connect=[endpoint])
    pools = WorkPools(settings.pools)
    bus = ZenohBus(settings, bus_registry, pools).start()
    try:
        with TestClient(create_app(settings, bus_registry, pools=pools, bus=bus)) as http:

            def ready(expected: bool, timeout: float = 15.0) -> int:
                deadline = time.monotonic() + timeout
                while True:
                    r = http.get("/readyz")
                    if r.json()["checks"]["bus_up"] is expected or time.monotonic() > deadline:
                        return int(r.status_code)
                    time.sleep(0.1)

            assert ready(True) == 200
            router.close()  # type: ignore[no-untyped-call]  # zenoh's stub leaves Session.close untyped
            assert ready(False) == 503
            assert not bus.is_up
    finally:
        bus.close()
        pools.shutdown()
        if not router.is_closed():
            router.close()  # type: ignore[no-untyped-call]  # zenoh's stub leaves Session.close untyped


def test_a_mesh_flood_is_counted_over_zenoh_too(peer: zenoh.Session) -> None:
    mesh = {
        "type": "mesh",
        "pose": POSE,
        "vertices": [{"x": "a"}] * 60_000,
        "triangles": [{"vertex_indices": [0, 1, 2]}],
    }
    _, problem = _problem(peer, "plan", json.dumps({**TEMPLATE, "obstacles": [mesh]}).encode())
    assert problem["status"] == 422 and problem["errors_total"] == 180_000  # a bad x, a missing y and z
    assert len(problem["errors"]) == 20  # type: ignore[arg-type]  # the problem body is untyped JSON
