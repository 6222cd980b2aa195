"""A live ``gmmgrasp serve`` against misbehaving clients (issue #13): clients gone mid-body, idle and
trickling connections, too many connections; ``/readyz`` of a Zenoh client whose router goes down.

The service runs with short deadlines (1 s) so every wait here stays short and bounded.
"""

from __future__ import annotations

import json
import socket
import time
from collections.abc import Iterator
from dataclasses import dataclass

import httpx
import pytest
from service_harness import Deployment, Proc, Service, free_port, start_router, start_service

pytestmark = pytest.mark.integration

DEADLINE = 1.0  # [s] header and body deadlines of the service under test
MAX_CONNECTIONS = 8


@dataclass
class Target:
    service: Service
    router: Proc
    router_endpoint: str
    host: str
    port: int


@pytest.fixture(scope="module")
def target(deployment: Deployment, tmp_path_factory: pytest.TempPathFactory) -> Iterator[Target]:
    if not deployment.local or deployment.tables_dir is None:
        pytest.skip("needs a local deployment (it stops its own Zenoh router)")
    logs = tmp_path_factory.mktemp("robustness-logs")
    endpoint = f"tcp/127.0.0.1:{free_port()}"
    router = start_router(endpoint, logs)
    try:
        service = start_service(
            "service-robustness",
            deployment.tables_dir,
            logs,
            zenoh_mode="client",
            connect=[endpoint],
            env={
                "GMMGRASP_HTTP_HEADER_TIMEOUT": str(DEADLINE),
                "GMMGRASP_HTTP_BODY_TIMEOUT": str(DEADLINE),
                "GMMGRASP_HTTP_KEEP_ALIVE_TIMEOUT": "1",
                "GMMGRASP_HTTP_MAX_CONNECTIONS": str(MAX_CONNECTIONS),
            },
        )
    except BaseException:
        router.stop()
        raise
    port = int(service.url.rsplit(":", 1)[1])
    try:
        yield Target(service, router, endpoint, "127.0.0.1", port)
    finally:
        service.proc.stop()
        router.stop()


def _connect(t: Target) -> socket.socket:
    s = socket.create_connection((t.host, t.port), timeout=10.0)
    return s


def _closed_within(s: socket.socket, seconds: float, trickle: bytes = b"") -> tuple[float, bytes]:
    """Seconds until the server closed ``s`` (sending ``trickle`` a byte every 0.2 s), and what it sent."""
    t0 = time.monotonic()
    got = b""
    s.settimeout(0.2)
    i = 0
    while time.monotonic() - t0 < seconds:
        if i < len(trickle):
            try:
                s.sendall(trickle[i : i + 1])
            except OSError:
                break
            i += 1
        try:
            chunk = s.recv(65536)
        except TimeoutError:
            continue
        except OSError:
            break
        if not chunk:
            break
        got += chunk
    return time.monotonic() - t0, got


def test_a_client_gone_mid_body_is_not_a_500(target: Target) -> None:
    for op in ("reachability", "ik"):
        s = _connect(target)
        s.sendall(
            f"POST /v1/robots/panda/{op} HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n".encode()
            + b'Content-Length: 1000\r\n\r\n{"pose": {'
        )
        time.sleep(0.2)
        s.close()
    time.sleep(0.5)
    text = httpx.get(f"{target.service.url}/metrics", timeout=10.0).text
    counter = "gmmgrasp_http_requests_total{"
    for route in ("query_reachability", "solve_ik"):
        lines = [ln for ln in text.splitlines() if ln.startswith(counter) and f'route="{route}"' in ln]
        assert any('status="499"' in ln for ln in lines), lines
        assert not any('status="500"' in ln or 'status="422"' in ln for ln in lines), lines
    log = target.service.proc.log()
    assert "Traceback" not in log and "ERROR" not in log, log[-3000:]


def test_an_idle_connection_is_closed(target: Target) -> None:
    elapsed, _ = _closed_within(_connect(target), 10.0)
    assert elapsed < DEADLINE + 3.0


def test_trickling_headers_are_cut_off(target: Target) -> None:
    headers = b"GET /livez HTTP/1.1\r\nHost: x\r\n" + b"X-Slow: " + b"a" * 100
    elapsed, _ = _closed_within(_connect(target), 10.0, trickle=headers)
    assert elapsed < DEADLINE + 3.0


def test_a_trickling_body_gets_408(target: Target) -> None:
    s = _connect(target)
    s.sendall(
        b"POST /v1/robots/panda/ik HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
        b"Content-Length: 100\r\n\r\n"
    )
    elapsed, got = _closed_within(s, 10.0, trickle=b'{"pose": ' + b" " * 90)
    assert elapsed < DEADLINE + 3.0
    assert got.startswith(b"HTTP/1.1 408"), got[:200]
    assert b"application/problem+json" in got


def test_a_keep_alive_connection_idle_after_a_response_is_closed(target: Target) -> None:
    s = _connect(target)
    s.sendall(b"GET /livez HTTP/1.1\r\nHost: x\r\n\r\n")
    elapsed, got = _closed_within(s, 10.0)
    assert got.startswith(b"HTTP/1.1 200")
    assert elapsed < 1.0 + 3.0


def test_a_malformed_request_is_a_400_problem(target: Target) -> None:
    s = _connect(target)
    s.sendall(b"NOT HTTP AT ALL\r\n\r\n")
    _, got = _closed_within(s, 5.0)
    head, _, body = got.partition(b"\r\n\r\n")
    assert head.startswith(b"HTTP/1.1 400"), got[:200]
    assert b"content-type: application/problem+json" in head.lower()
    assert json.loads(body)["status"] == 400


def test_connections_beyond_the_limit_get_503(target: Target) -> None:
    idle = [_connect(target) for _ in range(MAX_CONNECTIONS)]
    try:
        time.sleep(0.1)
        r = httpx.get(f"{target.service.url}/livez", timeout=10.0)
        assert r.status_code == 503
    finally:
        for s in idle:
            s.close()
    deadline = time.monotonic() + 5.0
    while time.monotonic() < deadline:
        if httpx.get(f"{target.service.url}/livez", timeout=10.0).status_code == 200:
            break
        time.sleep(0.1)
    assert httpx.get(f"{target.service.url}/livez", timeout=10.0).status_code == 200


def _ready(url: str, expected: int, timeout: float = 20.0) -> int:
    deadline = time.monotonic() + timeout
    while True:
        status = httpx.get(f"{url}/readyz", timeout=10.0).status_code
        if status == expected or time.monotonic() > deadline:
            return status
        time.sleep(0.2)


def test_readyz_follows_the_router_in_client_mode(
    target: Target, tmp_path_factory: pytest.TempPathFactory
) -> None:
    assert _ready(target.service.url, 200) == 200
    target.router.stop()
    assert _ready(target.service.url, 503) == 503
    body = httpx.get(f"{target.service.url}/readyz", timeout=10.0).json()
    assert body["checks"]["bus_up"] is False
    target.router = start_router(target.router_endpoint, tmp_path_factory.mktemp("router-again"))
    assert _ready(target.service.url, 200, timeout=30.0) == 200
