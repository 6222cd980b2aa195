"""Faults against a live deployment (issue #13): a Zenoh router process restarted, ``gmmgrasp serve``
SIGKILLed under load and restarted, its table file replaced on disk while it serves; and the issue's
abuse cases through real uvicorn and a real router (floods with ``/livez`` alongside, a flood over
Zenoh next to other queries, many plans at once against their time budget, chunked bodies, huge mesh
indices, 404/405, trailing slashes with a foreign ``Host``).

Tables are read into memory once at start-up (``registry.load_registry``); a file replaced on disk is
ignored until the next start, and a start on a half-written file is refused (the file's sha256
trailer fails). Every test ends by checking ``/metrics``: no HTTP answer >= 500 other than 503.
Every loop here is bounded in time; everything binds 127.0.0.1.
"""

from __future__ import annotations

import hashlib
import json
import os
import socket
import subprocess
import threading
import time
from collections.abc import Callable, Iterator
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import httpx
import numpy as np
import pytest
import zenoh
from scenes import PLAN, blocked_plan
from service_harness import (
    Deployment,
    Proc,
    Service,
    free_port,
    serve_command,
    server_errors,
    start_router,
    start_service,
    wait_for_queryable,
    zenoh_session,
)

from gmmgrasp.jobs.tiny import SMALL_REGION, build_small_table

pytestmark = pytest.mark.integration

WORKERS, QUEUE = 2, 4
PROBLEM = "application/problem+json"
JSON = {"content-type": "application/json"}
DOWN = {"x": 1.0, "y": 0.0, "z": 0.0, "w": 0.0}
POSE = {"position": {"x": 0.4, "y": 0.0, "z": 0.3}, "orientation": DOWN}
TEMPLATE = {"object_pose": POSE, "object": {"type": "cylinder", "radius": 0.03, "height": 0.1}}
#: [s] regression bounds for a shared 2-core CI machine (before the fixes: 22-49 s per flood, /livez
#: blocked 48 s); bench/abuse.py measures against the design targets (100 ms, /livez p99 50 ms)
FAST = 2.0
LIVEZ_BOUND = 2.0
#: One client for the timed requests: a new ``httpx.Client`` per call spends ~0.1 s setting up SSL on a
#: loaded machine, which would be timed as the service's. A new connection per request (no keep-alive):
#: one the service closed while idle would be reset when reused.
HTTP = httpx.Client(limits=httpx.Limits(max_connections=32, max_keepalive_connections=0))
#: [s] a router back -> queries through it answered; measured 0.7-3.4 s when the issue was filed
ROUTER_RECOVERY_BOUND = 10.0


@dataclass
class Stack:
    """A Zenoh router and one ``gmmgrasp serve`` (client of it, own tables folder), restartable."""

    tables: Path
    logs: Path
    router_endpoint: str
    router: Proc
    service: Service
    port: int
    env: dict[str, str] = field(default_factory=dict)

    @property
    def url(self) -> str:
        return self.service.url

    def start_service(self) -> float:
        """Start the service on its port again; returns the seconds until ``/readyz`` said ready."""
        t0 = time.monotonic()
        self.service = start_service(
            "service-faults", self.tables, self.logs, zenoh_mode="client",
            connect=[self.router_endpoint], env=self.env, port=self.port,
        )  # fmt: skip
        return time.monotonic() - t0


@pytest.fixture(scope="module")
def stack(deployment: Deployment, tmp_path_factory: pytest.TempPathFactory) -> Iterator[Stack]:
    if not deployment.local:
        pytest.skip("needs local processes (it kills and restarts them)")
    tables = tmp_path_factory.mktemp("faults-tables")
    build_small_table(tables, "panda")
    logs = tmp_path_factory.mktemp("faults-logs")
    endpoint = f"tcp/127.0.0.1:{free_port()}"
    env = {
        "GMMGRASP_POOLS__PLAN_WORKERS": str(WORKERS),
        "GMMGRASP_POOLS__PLAN_QUEUE": str(QUEUE),
    }
    router = start_router(endpoint, logs)
    port = free_port()
    try:
        service = start_service(
            "service-faults", tables, logs, zenoh_mode="client", connect=[endpoint], env=env, port=port
        )
    except BaseException:
        router.stop()
        raise
    s = Stack(tables, logs, endpoint, router, service, port, env)
    try:
        yield s
    finally:
        s.service.proc.stop()
        s.router.stop()


@pytest.fixture()
def client(stack: Stack) -> Iterator[zenoh.Session]:
    """A test agent: a Zenoh client of the stack's router."""
    with zenoh_session("client", [stack.router_endpoint]) as session:
        wait_for_queryable(session, "gmmgrasp/v1/panda/info")
        yield session


def _no_server_errors(url: str) -> None:
    errors = server_errors(httpx.get(f"{url}/metrics", timeout=10.0).text)
    assert not errors, f"HTTP answers >= 500 other than 503: {errors}"


def _post(url: str, op: str, body: bytes, **headers: str) -> tuple[float, httpx.Response]:
    t0 = time.perf_counter()
    r = HTTP.post(
        f"{url}/v1/robots/panda/{op}",
        content=body,
        headers={"content-type": "application/json", **headers},
        timeout=60.0,
    )
    return time.perf_counter() - t0, r


class LivezPoller:
    """GET ``/livez`` every 10 ms on its own connection, in a thread; the latencies in [s]."""

    def __init__(self, url: str) -> None:
        self.url = url
        self.latencies: list[float] = []
        self.statuses: list[int] = []
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, daemon=True)

    def _run(self) -> None:
        with httpx.Client(base_url=self.url, timeout=30.0) as c:
            while not self._stop.is_set():
                t0 = time.perf_counter()
                self.statuses.append(c.get("/livez").status_code)
                self.latencies.append(time.perf_counter() - t0)
                self._stop.wait(0.01)

    def __enter__(self) -> LivezPoller:
        self._thread.start()
        time.sleep(0.05)
        return self

    def __exit__(self, *_exc: object) -> None:
        time.sleep(0.05)
        self._stop.set()
        self._thread.join(timeout=30.0)


# --------------------------------------------------------------- the cases, live (rows 1-12)


def test_floods_are_answered_fast_and_livez_is_unaffected(stack: Stack) -> None:
    """Row 1 through real uvicorn: bodies of many tiny invalid elements, ``/livez`` polled meanwhile."""
    floods = [
        ("reachability", {"poses": [1] * 1_000_000}, 413),  # 2 MB
        ("reachability", {"poses": [1] * 100_000}, 413),  # 200 kB
        ("reachability", {"poses": [1] * 10_000}, 422),  # within every bound: 20 issues + a count
        ("plan", {**TEMPLATE, "obstacles": [1] * 1_000_000}, 413),
        ("grasps", {"object_pose": POSE, "tsrs": [1] * 1_000_000}, 413),
        ("ik", {"pose": POSE, "seed": ["a"] * 500_000}, 413),
    ]
    with LivezPoller(stack.url) as livez:
        for op, body, status in floods:
            elapsed, r = _post(stack.url, op, json.dumps(body).encode())
            assert r.status_code == status, (op, r.text[:300])
            assert r.headers["content-type"] == PROBLEM
            assert len(r.content) < 8192, (op, len(r.content))
            assert elapsed < FAST, (op, elapsed)
    assert set(livez.statuses) == {200}
    assert max(livez.latencies) < LIVEZ_BOUND, f"/livez max {max(livez.latencies):.3f} s during floods"
    _no_server_errors(stack.url)


def test_a_flood_refused_before_its_end_is_answered_and_the_client_goes_on(stack: Stack) -> None:
    """A body over the value bound is refused at its first chunk over it, the rest unread (api/body.py):
    the client, which sends it all, still reads the 413, and its next requests are answered."""
    flood = json.dumps({"poses": [1] * 3_900_000}, separators=(",", ":")).encode()  # 7.8 MB
    with httpx.Client(base_url=stack.url, timeout=60.0) as c:  # keep-alive, as a real client would
        for _ in range(3):
            r = c.post("/v1/robots/panda/reachability", content=flood, headers=JSON)
            assert r.status_code == 413, r.text[:300]
            problem = r.json()
            assert problem["bound"] == "max_json_values" and problem["got"] > problem["limit"]
            ok = c.post("/v1/robots/panda/reachability", json={"poses": [POSE]})
            assert ok.status_code == 200, ok.text[:300]
    _no_server_errors(stack.url)


def test_a_zenoh_flood_does_not_stall_other_queries(stack: Stack, client: zenoh.Session) -> None:
    """Row 1 over Zenoh: while floods are decoded, another agent's queries are answered promptly."""
    flood = json.dumps({"poses": [1] * 1_000_000}).encode()
    near_limit = json.dumps({"poses": [1] * 10_000}).encode()
    latencies: list[float] = []
    stop = threading.Event()

    def other_agent() -> None:
        with zenoh_session("client", [stack.router_endpoint]) as other:
            wait_for_queryable(other, "gmmgrasp/v1/panda/info")
            ready.set()
            while not stop.is_set():
                t0 = time.perf_counter()
                replies = list(other.get("gmmgrasp/v1/panda/info", timeout=10.0))
                latencies.append(time.perf_counter() - t0 if replies and replies[0].ok else float("inf"))
                stop.wait(0.01)

    ready = threading.Event()
    agent = threading.Thread(target=other_agent, daemon=True)
    agent.start()
    assert ready.wait(30.0)
    try:
        for payload, status in [(flood, 413), (near_limit, 422)] * 3:
            t0 = time.perf_counter()
            replies = list(client.get("gmmgrasp/v1/panda/reachability", payload=payload, timeout=30.0))
            elapsed = time.perf_counter() - t0
            assert len(replies) == 1 and replies[0].err is not None
            problem = json.loads(replies[0].err.payload.to_bytes())
            assert problem["status"] == status and elapsed < FAST, (problem["status"], elapsed)
    finally:
        stop.set()
        agent.join(timeout=30.0)
    assert latencies and max(latencies) < LIVEZ_BOUND, f"info queries: max {max(latencies):.3f} s"


def test_the_budget_bounds_queue_wait_of_many_plans(stack: Stack) -> None:
    """Row 4: more plans than workers + queue, each running its whole budget; every accepted plan is
    answered within its budget (queue wait included), the rest get 503 at once."""
    budget, slack = 2.0, 1.5  # a plan queued behind two 2 s plans would end at 4 s without the bound
    body = json.dumps(blocked_plan(budget)).encode()
    n = WORKERS + QUEUE + 2
    with ThreadPoolExecutor(n) as pool:
        answers = list(pool.map(lambda _: _post(stack.url, "plan", body), range(n)))
    statuses = sorted(r.status_code for _, r in answers)
    assert set(statuses) <= {200, 503} and statuses.count(200) >= WORKERS + QUEUE, statuses
    for elapsed, r in answers:
        if r.status_code == 200:
            # running: RRT-Connect timed out; queued: the budget went on the wait, all of it
            # (time_budget_exceeded) or most of it (the search ends at whatever stage it reached)
            res = r.json()
            assert not res["success"], res
            assert res["reason"] == "planning_timeout" or res["statistics"]["budget_exhausted"], res
            assert elapsed <= budget + slack, f"a {budget} s plan answered after {elapsed:.2f} s"
        else:
            assert r.headers["retry-after"] and elapsed < FAST
    _no_server_errors(stack.url)


def _chunks(total: int, size: int = 64 * 1024) -> Iterator[bytes]:
    yield b'{"poses": ['
    sent = 11
    while sent < total:
        yield b" " * size
        sent += size


def test_an_oversized_chunked_body_is_413_on_every_route(stack: Stack) -> None:
    """Row 6 through real uvicorn: no Content-Length, the body streamed past ``max_body_bytes``."""
    for op in ("reachability", "grasps", "ik", "plan", "motion"):
        r = httpx.post(
            f"{stack.url}/v1/robots/panda/{op}",
            content=_chunks(9 * 1024 * 1024),
            headers={"content-type": "application/json"},
            timeout=60.0,
        )
        assert r.status_code == 413, (op, r.text[:300])
        assert r.json()["bound"] == "max_body_bytes"
    _no_server_errors(stack.url)


def test_a_vertex_index_past_int64_is_422(stack: Stack) -> None:
    """Row 2 through real uvicorn (the unit tests cover the app and the bus)."""
    mesh = {
        "type": "mesh",
        "pose": POSE,
        "vertices": [
            {"x": 0.0, "y": 0.0, "z": 0.0},
            {"x": 0.1, "y": 0.0, "z": 0.0},
            {"x": 0.0, "y": 0.1, "z": 0.0},
        ],
        "triangles": [{"vertex_indices": [0, 1, 2**63]}],
    }
    for body in ({**TEMPLATE, "obstacles": [mesh]}, {**TEMPLATE, "target": mesh}):
        _, r = _post(stack.url, "plan", json.dumps(body).encode())
        assert r.status_code == 422 and r.headers["content-type"] == PROBLEM, r.text[:300]
        assert r.json()["field"].endswith("/triangles/0/vertex_indices"), r.json()
    _no_server_errors(stack.url)


def _raw(stack: Stack, request: bytes) -> tuple[bytes, dict[str, str], bytes]:
    """Send ``request`` on a fresh connection; (status line, headers lower-cased, body)."""
    with socket.create_connection(("127.0.0.1", stack.port), timeout=10.0) as s:
        s.sendall(request)
        got = b""
        while b"\r\n\r\n" not in got:
            chunk = s.recv(65536)
            if not chunk:
                break
            got += chunk
        head, _, body = got.partition(b"\r\n\r\n")
        lines = head.split(b"\r\n")
        headers = {
            k.strip().lower().decode(): v.strip().decode()
            for k, _, v in (ln.partition(b":") for ln in lines[1:])
        }
        length = int(headers.get("content-length", "0"))
        while len(body) < length:
            chunk = s.recv(65536)
            if not chunk:
                break
            body += chunk
    return lines[0], headers, body


def test_404_405_and_trailing_slashes_are_useful_problems_never_redirects(stack: Stack) -> None:
    """Rows 11 and 12 through real uvicorn, with a ``Host`` the client made up."""
    cases = [
        (b"GET /v1/robots/ HTTP/1.1\r\nHost: attacker.example\r\n\r\n", b"404"),
        (b"GET /v1/robots/panda/ HTTP/1.1\r\nHost: attacker.example\r\n\r\n", b"404"),
        (b"GET /nope HTTP/1.1\r\nHost: x\r\n\r\n", b"404"),
        (b"GET /v1/robots/panda/ik HTTP/1.1\r\nHost: x\r\n\r\n", b"405"),
        (b"DELETE /v1/robots HTTP/1.1\r\nHost: x\r\n\r\n", b"405"),
    ]
    for request, status in cases:
        line, headers, body = _raw(stack, request)
        assert line.split()[1] == status, (request, line)
        assert "location" not in headers, headers
        assert headers["content-type"] == PROBLEM, headers
        problem = json.loads(body)
        assert problem["detail"] and problem["detail"] != problem["title"], problem
    _no_server_errors(stack.url)


# ------------------------------------------------------------------------------------- the faults


def _query_ok(session: zenoh.Session, key: str, timeout: float = 1.0) -> bool:
    return any(r.ok is not None for r in session.get(key, timeout=timeout))


def _until(predicate: Callable[[], bool], timeout: float, period: float = 0.05) -> float | None:
    """Seconds until ``predicate()`` held (polled every ``period``), or None after ``timeout``."""
    t0 = time.monotonic()
    while time.monotonic() - t0 < timeout:
        if predicate():
            return time.monotonic() - t0
        time.sleep(period)
    return None


def _readyz(url: str) -> int:
    try:
        return httpx.get(f"{url}/readyz", timeout=2.0).status_code
    except httpx.TransportError:
        return 0


def test_queries_through_a_restarted_router_work_again_within_seconds(
    stack: Stack, client: zenoh.Session
) -> None:
    """The router SIGKILLed and started again on its endpoint: the service and an agent that both
    stayed up reconnect on their own; how long until the agent's queries are answered again."""
    assert _query_ok(client, "gmmgrasp/v1/panda/info", timeout=5.0)
    stack.router.popen.kill()
    stack.router.popen.wait(timeout=10.0)
    gone = _until(lambda: _readyz(stack.url) == 503, timeout=20.0)
    assert gone is not None, "the service stayed ready with its router dead"
    assert not _query_ok(client, "gmmgrasp/v1/panda/info")
    stack.router = start_router(stack.router_endpoint, stack.logs)
    back = _until(lambda: _query_ok(client, "gmmgrasp/v1/panda/info", timeout=0.5), ROUTER_RECOVERY_BOUND)
    ready = _until(lambda: _readyz(stack.url) == 200, ROUTER_RECOVERY_BOUND)
    rounded = [None if x is None else round(x, 2) for x in (back, ready)]
    print(f"router restart: not ready {gone:.2f} s after the kill; router back: queries answered after "
          f"{rounded[0]} s, ready after {rounded[1]} s")  # fmt: skip
    assert back is not None, f"no answer through the restarted router within {ROUTER_RECOVERY_BOUND} s"
    assert ready is not None
    replies = list(client.get("gmmgrasp/v1/panda/reachability", payload=json.dumps({"poses": [POSE]}),
                              timeout=10.0))  # fmt: skip
    assert replies and replies[0].ok is not None
    assert "Traceback" not in stack.service.proc.log()
    _no_server_errors(stack.url)


def _reachability_body() -> bytes:
    rng = np.random.default_rng(7)
    lo, hi = np.array(SMALL_REGION[0::2]), np.array(SMALL_REGION[1::2])
    points = rng.uniform(lo, hi, size=(50, 3))
    quats = rng.normal(size=(50, 4))
    quats /= np.linalg.norm(quats, axis=1, keepdims=True)
    poses = [
        {"position": dict(zip("xyz", p, strict=True)), "orientation": dict(zip("xyzw", q, strict=True))}
        for p, q in zip(points.tolist(), quats.tolist(), strict=True)
    ]
    return json.dumps({"poses": poses}).encode()


def _table_sha(url: str) -> str:
    return str(httpx.get(f"{url}/v1/robots/panda", timeout=10.0).json()["table"]["sha256"])


def test_a_table_replaced_on_disk_is_ignored_until_restart_and_never_half_read(
    stack: Stack, tmp_path: Path
) -> None:
    """While serving, the table file is rewritten in place (half, then whole), overwritten with junk
    and atomically replaced: every answer stays the loaded table's. A start on the half-written file
    is refused naming it; a start on the replaced one serves the new table."""
    path = stack.tables / "panda.npz"
    old = path.read_bytes()
    build_small_table(tmp_path, "panda", region=(0.25, 0.55, -0.3, 0.1, 0.15, 0.55))
    new = (tmp_path / "panda.npz").read_bytes()
    assert hashlib.sha256(old).hexdigest() == _table_sha(stack.url) != hashlib.sha256(new).hexdigest()
    body = _reachability_body()
    expected = _post(stack.url, "reachability", body)[1].json()
    answers: list[str] = []  # appended by the asker thread
    stop = threading.Event()

    def keep_asking() -> None:
        with httpx.Client(base_url=stack.url, timeout=10.0, headers=JSON) as c:
            while not stop.is_set():
                r = c.post("/v1/robots/panda/reachability", content=body)
                answers.append(
                    "same" if r.status_code == 200 and r.json() == expected else f"{r.status_code}"
                )
                answers.append("ready" if c.get("/readyz").status_code == 200 else "not ready")
                stop.wait(0.01)

    def two_more_rounds() -> None:
        """Wait (at most 10 s) until the asker has been answered twice more since this call."""
        want = len(answers) + 4
        _until(lambda: len(answers) >= want, timeout=10.0, period=0.01)

    asker = threading.Thread(target=keep_asking, daemon=True)
    asker.start()
    try:
        two_more_rounds()
        with path.open("r+b") as f:  # in place: the first half of the new table over the old one
            f.write(new[: len(new) // 2])
            f.flush()
            two_more_rounds()
            f.truncate()  # ... cut there, as a copy interrupted half way leaves it
        two_more_rounds()
        path.write_bytes(b"\0" * 4096)  # junk
        two_more_rounds()
        staged = stack.tables / ".panda.npz.tmp"
        staged.write_bytes(new)
        os.replace(staged, path)  # the atomic way a deploy should do it
        two_more_rounds()
    finally:
        stop.set()
        asker.join(timeout=30.0)
    assert len(answers) >= 20 and set(answers) == {"same", "ready"}, sorted(set(answers))
    assert _table_sha(stack.url) == hashlib.sha256(old).hexdigest()
    _no_server_errors(stack.url)

    # a restart reads the file again: the half-written one is refused, naming the file and the check
    stack.service.proc.stop()
    path.write_bytes(new[: len(new) // 2])
    cmd = serve_command(stack.port, stack.tables, "client", connect=[stack.router_endpoint])
    refused = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
    assert refused.returncode == 2, refused.stdout + refused.stderr
    assert str(path) in refused.stderr and "check '" in refused.stderr, refused.stderr
    os.replace(tmp_path / "panda.npz", path)
    stack.start_service()
    assert _table_sha(stack.url) == hashlib.sha256(new).hexdigest()
    changed = _post(stack.url, "reachability", body)[1].json()
    assert changed != expected
    _no_server_errors(stack.url)


@dataclass
class LoadRecord:
    at: float  # time.monotonic() when the answer (or the transport error) came
    op: str
    status: int  # 0: a transport error (connection refused or reset)


def _load(url: str, stop: threading.Event, out: list[LoadRecord], ops: list[tuple[str, bytes]]) -> None:
    """Send ``ops`` round robin until ``stop``; a transport error waits 50 ms and opens a new client."""
    i = 0
    while not stop.is_set():
        with httpx.Client(base_url=url, timeout=30.0, headers={"content-type": "application/json"}) as c:
            try:
                while not stop.is_set():
                    op, body = ops[i % len(ops)]
                    i += 1
                    r = c.post(f"/v1/robots/panda/{op}", content=body)
                    out.append(LoadRecord(time.monotonic(), op, r.status_code))
            except httpx.TransportError:
                out.append(LoadRecord(time.monotonic(), ops[(i - 1) % len(ops)][0], 0))
                stop.wait(0.05)


def test_sigkill_under_load_then_restart_to_ready(stack: Stack, client: zenoh.Session) -> None:
    """The service SIGKILLed while 4 clients load it (reachability, IK, grasps, plans) and started again
    on its port: clients see refused or reset connections while it is down, never a 5xx but 503, and
    200s again once it is ready; agents on the router reach it again."""
    bodies: dict[str, Any] = {
        "reachability": {"poses": [POSE] * 20},
        "ik": {"pose": POSE, "random_seed": 1},
        "grasps": {**TEMPLATE, "n": 20, "seed": 1},
        "plan": {**PLAN, "options": {"time_budget": 2.0}},
    }
    ops = [(op, json.dumps(b).encode()) for op, b in bodies.items()]
    stop = threading.Event()
    records: list[LoadRecord] = []
    threads = [
        threading.Thread(target=_load, args=(stack.url, stop, records, ops[i:] + ops[:i]), daemon=True)
        for i in range(4)
    ]
    for t in threads:
        t.start()
    try:
        time.sleep(2.0)
        assert any(r.status == 200 for r in records), [r.status for r in records]
        _no_server_errors(stack.url)
        old = stack.service.proc
        old.popen.kill()
        killed = time.monotonic()
        old.popen.wait(timeout=10.0)
        to_ready = stack.start_service()
        ready_at = time.monotonic()
        time.sleep(3.0)
    finally:
        stop.set()
        for t in threads:
            t.join(timeout=60.0)
    print(f"SIGKILL under load: restarted and ready after {to_ready:.1f} s; {len(records)} answers")
    before = [r for r in records if r.at < killed]
    down = [r for r in records if killed <= r.at < ready_at]
    after = [r for r in records if r.at >= ready_at]
    assert {r.status for r in before} <= {200, 503}, sorted({r.status for r in before})
    # in flight at the kill: a reset; while down: refused; a plan may finish on the new process
    assert {r.status for r in down} <= {0, 200, 503}
    assert any(r.status == 0 for r in down)
    assert {r.status for r in after} <= {200, 503}, sorted({r.status for r in after})
    assert {r.op for r in after if r.status == 200} == set(bodies), [(r.op, r.status) for r in after]
    assert to_ready < 90.0
    assert _until(lambda: _query_ok(client, "gmmgrasp/v1/panda/info", timeout=0.5), 10.0) is not None
    assert "Traceback" not in stack.service.proc.log()
    _no_server_errors(stack.url)
