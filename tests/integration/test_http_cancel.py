"""A live ``gmmgrasp serve``: plans and motions whose HTTP client hangs up are cancelled (issue #13, row 3).

The service runs with 2 plan workers and 4 queue places (6 plans in flight, the 2-core default). Six
clients send plans that would run their whole 10 s budget (every grasp behind a wall the arm cannot
pass) and hang up; the service must stop them, free the pool and answer the next plan with a 200.
How fast each stopped is read from ``gmmgrasp_cancel_latency_seconds`` in ``/metrics``.
"""

from __future__ import annotations

import json
import re
import socket
import time
from collections.abc import Iterator

import httpx
import pytest
from scenes import PLAN, blocked_motion, blocked_plan
from service_harness import Service, start_service

from gmmgrasp.jobs.tiny import build_small_table

pytestmark = pytest.mark.integration

BLOCKED_PLAN = blocked_plan(10.0)
BLOCKED_MOTION = blocked_motion(10.0)
WORKERS, QUEUE = 2, 4
#: Generous bound for a shared 2-core CI machine; the design bound is 100 ms (operations.CANCELLABLE_TRY).
STOP_BOUND = 0.5


@pytest.fixture(scope="module")
def service(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Service]:
    tables = tmp_path_factory.mktemp("cancel-tables")
    build_small_table(tables, "panda")
    logs = tmp_path_factory.mktemp("cancel-logs")
    svc = start_service(
        "service-cancel",
        tables,
        logs,
        zenoh_mode="peer",
        env={
            "GMMGRASP_ZENOH_ENABLED": "false",
            "GMMGRASP_POOLS__PLAN_WORKERS": str(WORKERS),
            "GMMGRASP_POOLS__PLAN_QUEUE": str(QUEUE),
            "GMMGRASP_LOG_LEVEL": "info",
        },
    )
    try:
        yield svc
    finally:
        svc.proc.stop()


def _send(url: str, path: str, body: dict[str, object]) -> socket.socket:
    """A raw connection with the whole request sent and no response read (a client about to hang up)."""
    host, port = url.removeprefix("http://").split(":")
    data = json.dumps(body).encode()
    s = socket.create_connection((host, int(port)), timeout=10.0)
    head = f"POST {path} HTTP/1.1\r\nHost: {host}\r\nContent-Type: application/json\r\n"
    s.sendall(f"{head}Content-Length: {len(data)}\r\n\r\n".encode() + data)
    return s


def _metric(text: str, name: str, **labels: str) -> float:
    """The value of one sample of the Prometheus text ``text`` (0 when absent)."""
    want = ",".join(f'{k}="{v}"' for k, v in labels.items())
    for line in text.splitlines():
        m = re.match(r"^(\w+)(?:\{(.*)\})? (\S+)$", line)
        if m and m.group(1) == name and all(p in (m.group(2) or "") for p in want.split(",")):
            return float(m.group(3))
    return 0.0


def _wait_in_flight(http: httpx.Client, want: int, timeout: float = 10.0) -> float:
    deadline = time.monotonic() + timeout
    while True:
        got = _metric(http.get("/metrics").text, "gmmgrasp_pool_in_flight", pool="plan")
        if got == want or time.monotonic() > deadline:
            return got
        time.sleep(0.02)


def test_abandoned_plans_are_cancelled_and_free_the_pool(service: Service) -> None:
    with httpx.Client(base_url=service.url, timeout=30.0) as http:
        before = http.get("/metrics").text
        # two plans occupy the workers (in RRT-Connect behind the wall), four more wait in the queue
        running = [_send(service.url, "/v1/robots/panda/plan", BLOCKED_PLAN) for _ in range(WORKERS)]
        assert _wait_in_flight(http, WORKERS) == WORKERS
        queued = [_send(service.url, "/v1/robots/panda/plan", BLOCKED_PLAN) for _ in range(QUEUE - 2)]
        queued += [_send(service.url, "/v1/robots/panda/motion", BLOCKED_MOTION) for _ in range(2)]
        assert _wait_in_flight(http, WORKERS + QUEUE) == WORKERS + QUEUE
        full = http.post("/v1/robots/panda/plan", json=PLAN)
        assert full.status_code == 503, full.text  # the pool is full
        time.sleep(1.0)  # the running plans are well into RRT-Connect by now
        for s in running + queued:
            s.close()
        hung_up = time.monotonic()
        # the next plan is accepted as soon as the pool has room: no 503 for seconds
        while True:
            r = http.post("/v1/robots/panda/plan", json=PLAN)
            if r.status_code != 503 or time.monotonic() - hung_up > 2.0:
                break
            time.sleep(0.02)
        accepted_after = time.monotonic() - hung_up
        assert r.status_code == 200, r.text
        assert r.json()["success"], r.json()["message"]
        assert accepted_after < 2.0
        in_flight = _wait_in_flight(http, 0, timeout=3.0)
        assert in_flight == 0
        after = http.get("/metrics").text

    def delta(name: str, **labels: str) -> float:
        return _metric(after, name, **labels) - _metric(before, name, **labels)

    cancelled = delta("gmmgrasp_cancel_latency_seconds_count", op="plan")
    cancelled += delta("gmmgrasp_cancel_latency_seconds_count", op="motion")
    assert cancelled == WORKERS + QUEUE
    within = delta("gmmgrasp_cancel_latency_seconds_bucket", op="plan", le=str(STOP_BOUND))
    within += delta("gmmgrasp_cancel_latency_seconds_bucket", op="motion", le=str(STOP_BOUND))
    assert within == cancelled, after
    # the abandoned requests are 499s (client closed), not 500s, and their plans count as cancelled
    assert (
        delta("gmmgrasp_http_requests_total", method="POST", route="plan_grasp", status="499")
        == WORKERS + QUEUE - 2
    )
    assert delta("gmmgrasp_http_requests_total", method="POST", route="plan_motion", status="499") == 2
    # the running plans end as cancelled; a queued plan that a freed worker took up just before its
    # own hang-up was noticed ran too, and ends the same way
    outcomes = delta("gmmgrasp_plan_outcomes_total", robot="panda", reason="cancelled")
    assert WORKERS <= outcomes <= WORKERS + QUEUE - 2, outcomes
    log = service.proc.log()
    print(*(line for line in log.splitlines() if "client went away" in line), sep="\n")
    assert "client went away; stopped" in log and "client went away; dropped from the queue" in log
    assert "Traceback" not in log


def test_a_plan_whose_client_stays_is_answered(service: Service) -> None:
    with httpx.Client(base_url=service.url, timeout=30.0) as http:
        r = http.post("/v1/robots/panda/plan", json={**PLAN, "options": {"time_budget": 2.0}})
    assert r.status_code == 200 and r.json()["success"], r.text


def test_the_blocked_problem_is_blocked(service: Service) -> None:
    """The abandoned plans above would have run their budget: the same plan, with a 1 s budget."""
    with httpx.Client(base_url=service.url, timeout=30.0) as http:
        r = http.post("/v1/robots/panda/plan", json={**BLOCKED_PLAN, "options": {"time_budget": 1.0}})
    assert r.status_code == 200
    assert r.json()["reason"] == "planning_timeout", r.json()["message"]
