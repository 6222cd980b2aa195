"""Time invalid-body floods against a live ``gmmgrasp serve`` (HTTP and Zenoh), with /livez alongside.

Usage: python scripts/probe_floods.py [--quick]. Builds a small panda table in a temporary folder,
starts the service on loopback (free ports), sends each flood once per adapter and prints status,
time, answer size and the slowest /livez answer while the flood was being handled (issue #13).
"""

from __future__ import annotations

import json
import sys
import tempfile
import threading
import time
from pathlib import Path

import httpx

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests" / "integration"))

from service_harness import free_port, start_service, zenoh_session  # noqa: E402

from gmmgrasp.jobs.tiny import build_small_table  # noqa: E402

POSE = {"position": {"x": 0.4, "y": 0.0, "z": 0.3}, "orientation": {"x": 0, "y": 0, "z": 0, "w": 1}}
TEMPLATE = {"object_pose": POSE, "object": {"type": "cylinder", "radius": 0.03, "height": 0.1}}


def floods(quick: bool) -> list[tuple[str, str, bytes]]:
    out = [("reachability", "poses: [1] x 1M (2 MB)", json.dumps({"poses": [1] * 1_000_000}).encode())]
    if quick:
        return out
    keys = ",".join(f'"k{i}":1' for i in range(200_000))
    out += [
        ("reachability", "poses: [1] x 10k (within the limit)", json.dumps({"poses": [1] * 10_000}).encode()),
        ("reachability", "one pose with 200k unknown keys", ('{"poses": [{' + keys + "}]}").encode()),
        ("plan", "obstacles: [1] x 1M", json.dumps({**TEMPLATE, "obstacles": [1] * 1_000_000}).encode()),
        ("plan", "start: [\"a\"] x 500k", json.dumps({**TEMPLATE, "start": ["a"] * 500_000}).encode()),
        ("grasps", "tsrs: [1] x 1M", json.dumps({"object_pose": POSE, "tsrs": [1] * 1_000_000}).encode()),
        ("ik", "seed: [\"a\"] x 500k", json.dumps({"pose": POSE, "seed": ["a"] * 500_000}).encode()),
    ]
    return out


def main() -> None:
    quick = "--quick" in sys.argv
    with tempfile.TemporaryDirectory() as tmp:
        tables, logs = Path(tmp) / "tables", Path(tmp) / "logs"
        tables.mkdir()
        logs.mkdir()
        build_small_table(tables, "panda")
        peer = f"tcp/127.0.0.1:{free_port()}"
        service = start_service("probe", tables, logs, zenoh_mode="peer", listen=[peer])
        try:
            run(service.url, peer, floods(quick))
        finally:
            service.proc.stop()


def poll_livez(url: str, stop: threading.Event, worst: list[float]) -> None:
    """GET /livez every 10 ms until ``stop``; the slowest answer goes to ``worst[0]``, in [s]."""
    with httpx.Client(base_url=url, timeout=120.0) as c:
        while not stop.is_set():
            t0 = time.perf_counter()
            c.get("/livez")
            worst[0] = max(worst[0], time.perf_counter() - t0)
            time.sleep(0.01)


def run(url: str, peer: str, cases: list[tuple[str, str, bytes]]) -> None:
    http = httpx.Client(base_url=url, timeout=120.0)
    print(f"{'adapter':8} {'op':13} {'flood':38} {'status':>6} {'time [ms]':>10} {'answer [B]':>11} ", end="")
    print(f"{'livez max [ms]':>15}")
    for op, name, body in cases:
        worst = [0.0]
        stop = threading.Event()
        poller = threading.Thread(target=poll_livez, args=(url, stop, worst), daemon=True)
        poller.start()
        time.sleep(0.05)
        t0 = time.perf_counter()
        r = http.post(f"/v1/robots/panda/{op}", content=body, headers={"content-type": "application/json"})
        dt = time.perf_counter() - t0
        time.sleep(0.05)
        stop.set()
        poller.join()
        print(f"{'http':8} {op:13} {name:38} {r.status_code:>6} {dt * 1e3:>10.1f} ", end="")
        print(f"{len(r.content):>11} {worst[0] * 1e3:>15.1f}")
    with zenoh_session("peer", [peer]) as session:
        deadline = time.monotonic() + 30
        while not list(session.get("gmmgrasp/v1/robots", timeout=1.0)) and time.monotonic() < deadline:
            time.sleep(0.05)
        for op, name, body in cases:
            t0 = time.perf_counter()
            replies = list(session.get(f"gmmgrasp/v1/panda/{op}", payload=body, timeout=120.0))
            dt = time.perf_counter() - t0
            reply = replies[0] if replies else None
            if reply is None:
                status, size = "none", 0
            elif reply.err is not None:
                payload = reply.err.payload.to_bytes()
                status, size = str(json.loads(payload).get("status")), len(payload)
            else:
                status, size = "ok", len(reply.ok.payload.to_bytes())
            print(f"{'zenoh':8} {op:13} {name:38} {status:>6} {dt * 1e3:>10.1f} {size:>11} {'':>15}")


if __name__ == "__main__":
    main()
