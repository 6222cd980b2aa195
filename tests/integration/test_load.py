"""Under load: ``/livez`` stays responsive while 4 plans run, and a full plan pool answers 503."""

from __future__ import annotations

import http.client
import threading
import time
import urllib.parse

import numpy as np
import pytest
from service_harness import api_headers

pytestmark = pytest.mark.integration

PLAN = (
    b'{"object_pose": {"position": {"x": 0.45, "y": 0.0, "z": 0.25}, "orientation": {"x": 0, "y": 0, "z": 0, '
    b'"w": 1}}, "object": {"type": "cylinder", "radius": 0.033, "height": 0.115}, "seed": 0}'
)
#: A regression guard, loose for a shared CI machine; bench/service.py measures the 50 ms target.
LIVEZ_P99_LIMIT_MS = 250.0


def test_livez_stays_responsive_under_four_plans(http_url: str) -> None:
    parts = urllib.parse.urlsplit(http_url)
    host, port = parts.hostname or "127.0.0.1", parts.port or 80
    stop = threading.Event()
    statuses: list[int] = []

    def planner() -> None:
        conn = http.client.HTTPConnection(host, port, timeout=60.0)
        try:
            while not stop.is_set():
                conn.request(
                    "POST",
                    "/v1/robots/panda/plan",
                    body=PLAN,
                    headers={"content-type": "application/json", **api_headers()},
                )
                r = conn.getresponse()
                r.read()
                statuses.append(r.status)
        finally:
            conn.close()

    threads = [threading.Thread(target=planner, daemon=True) for _ in range(4)]
    for t in threads:
        t.start()
    latencies = []
    conn = http.client.HTTPConnection(host, port, timeout=10.0)
    try:
        time.sleep(0.3)
        deadline = time.monotonic() + 3.0
        while time.monotonic() < deadline:
            t0 = time.perf_counter()
            conn.request("GET", "/livez")
            r = conn.getresponse()
            r.read()
            latencies.append(time.perf_counter() - t0)
            assert r.status == 200
            time.sleep(0.01)
    finally:
        conn.close()
        stop.set()
        for t in threads:
            t.join(timeout=60)
    assert statuses and set(statuses) <= {200, 503}
    p99 = float(np.percentile(latencies, 99) * 1e3)
    assert p99 <= LIVEZ_P99_LIMIT_MS, f"/livez p99 {p99:.1f} ms under 4 plans"
