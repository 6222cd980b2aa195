"""Service latency and throughput over HTTP and Zenoh, against a live ``gmmgrasp serve`` on loopback.

Per operation (reachability of 1 and 1000 poses, grasps N=100, IK, plan): p50/p99 latency with one
sequential client and with 16 concurrent clients, and requests/s; plus ``/livez`` p99 while 4 plan
requests run.

The layer-cost floor (issue 16): ``bench/floor.py`` serves a minimal FastAPI route and a bare Zenoh
queryable under the service's own uvicorn and Zenoh settings; the same clients time them and one-pose
reachability in alternating rounds (the machine's load drifts). In this process, the same request's
layers are timed alone: the domain function (``ReachabilityTable.query``), the body's decoding and
validation, ``operations.reachability`` and the answer's JSON. Over the floor, one-pose reachability
should cost at most 0.3 ms (HTTP) and 0.1 ms (Zenoh) at p50. ``--floor-only`` runs this part alone.

Starts its own service (peer-mode Zenoh on a loopback port) on ``--tables-dir`` (default:
the shipped tables; a small table is built when panda has none), or measures ``--url`` /
``--zenoh-connect``. ``--quick`` finishes in under a minute. The machine is shared: the JSON records
the load average at the start.

    python bench/service.py --quick --json bench/results/service.json
"""

from __future__ import annotations

import argparse
import contextlib
import http.client
import json
import os
import signal
import subprocess
import sys
import tempfile
import threading
import time
import urllib.parse
import urllib.request
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from typing import Any

import numpy as np
import zenoh

sys.path.insert(0, str(Path(__file__).resolve().parent))
from common import default_json_path, machine_info, percentiles_ms, print_table, write_json
from gmmgrasp.testing import Proc, free_port, spawn, wait_ready

ROOT = Path(__file__).resolve().parents[1]
ROBOT = "panda"
DOWN = {"x": 1.0, "y": 0.0, "z": 0.0, "w": 0.0}
IDENTITY = {"x": 0.0, "y": 0.0, "z": 0.0, "w": 1.0}
CONCURRENCY = 16
#: The issue's bounds on one-pose reachability over the floor at p50, [ms].
FLOOR_TARGET_MS = {"http": 0.3, "zenoh": 0.1}


# ----------------------------------------------------------------------------------- requests


def requests_by_op() -> dict[str, dict[str, Any]]:
    """The request body of each measured operation (same JSON over HTTP and Zenoh)."""
    rng = np.random.default_rng(0)
    pts = rng.uniform([0.35, -0.15, 0.15], [0.55, 0.15, 0.45], size=(1000, 3))
    quats = rng.normal(size=(1000, 4))
    quats /= np.linalg.norm(quats, axis=1, keepdims=True)
    poses = [
        {"position": dict(zip("xyz", p, strict=True)), "orientation": dict(zip("xyzw", q, strict=True))}
        for p, q in zip(pts.tolist(), quats.tolist(), strict=True)
    ]
    can = {"type": "cylinder", "radius": 0.033, "height": 0.115}
    obj = {"position": {"x": 0.5, "y": 0.0, "z": 0.2}, "orientation": IDENTITY}
    table_top = {
        "type": "box",
        "name": "table",
        "pose": {"position": {"x": 0.5, "y": 0.0, "z": 0.1}, "orientation": IDENTITY},
        "size": {"x": 0.6, "y": 1.0, "z": 0.085},
    }
    return {
        "reachability_1": {"poses": poses[:1]},
        "reachability_1000": {"poses": poses},
        "grasps_100": {"object_pose": obj, "object": can, "n": 100, "seed": 1},
        "ik": {"pose": {"position": {"x": 0.45, "y": 0.1, "z": 0.35}, "orientation": DOWN}, "random_seed": 1},
        "plan": {"object_pose": obj, "object": can, "obstacles": [table_top], "seed": 0},
    }


ZENOH_KEY = {
    "reachability_1": "reachability",
    "reachability_1000": "reachability",
    "grasps_100": "grasps",
    "ik": "ik",
    "plan": "plan",
}
HTTP_PATH = {op: f"/v1/robots/{ROBOT}/{key}" for op, key in ZENOH_KEY.items()}


# ----------------------------------------------------------------------------------- service


class LocalService:
    """``gmmgrasp serve`` in a subprocess: HTTP and peer-mode Zenoh on loopback; killed on close."""

    def __init__(self, tables_dir: Path, log: Path, source: Path | None = None) -> None:
        """``source``: serve the ``gmmgrasp`` under this folder (another checkout's ``service/``)."""
        self.http_port = free_port()
        self.zenoh_endpoint = f"tcp/127.0.0.1:{free_port()}"
        cmd = [
            sys.executable, "-m", "gmmgrasp.cli", "serve", "--host", "127.0.0.1",
            "--port", str(self.http_port), "--tables-dir", str(tables_dir), "--robot", ROBOT,
            "--zenoh-mode", "peer", "--zenoh-listen", self.zenoh_endpoint,
        ]  # fmt: skip
        self.log = log
        with log.open("wb") as fh:
            env = {**os.environ, "GMMGRASP_LOG_LEVEL": "warning"}
            if source is not None:
                env["PYTHONPATH"] = os.pathsep.join(p for p in (str(source), env.get("PYTHONPATH")) if p)
            self.proc = subprocess.Popen(cmd, stdout=fh, stderr=subprocess.STDOUT, cwd=ROOT, env=env)
        self.url = f"http://127.0.0.1:{self.http_port}"
        try:
            wait_ready(self.url, timeout=120.0)
        except RuntimeError as exc:
            self.close()
            raise RuntimeError(f"{exc}\n{log.read_text()}") from None

    def close(self) -> None:
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGTERM)
            try:
                self.proc.wait(timeout=15)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait(timeout=15)


def ensure_tables(tables_dir: Path | None, scratch: Path) -> Path:
    """The tables folder to serve: the given/shipped one if it has panda, else a small built table."""
    candidate = tables_dir or ROOT / "tables"
    if (candidate / f"{ROBOT}.npz").is_file():
        return candidate
    from gmmgrasp.jobs.tiny import build_small_table

    print(f"no {ROBOT}.npz in {candidate}: building a small table (0.1 m voxels in front of the robot)")
    build_small_table(scratch, ROBOT, region=(0.3, 0.7, -0.2, 0.2, 0.1, 0.5))
    return scratch


# ----------------------------------------------------------------------------------- measurement


def summarise(latencies: list[float], wall: float) -> dict[str, float]:
    out = percentiles_ms(latencies)
    out["requests_per_s"] = len(latencies) / wall if wall > 0 else float("nan")
    out["n"] = len(latencies)
    return out


def time_sequential(once: Callable[[], None], n: int) -> dict[str, float]:
    """``once()`` ``n`` times in a row, after up to 3 untimed calls (connection and lazy server state)."""
    for _ in range(min(3, n)):
        once()
    lat = []
    t0 = time.perf_counter()
    for _ in range(n):
        t = time.perf_counter()
        once()
        lat.append(time.perf_counter() - t)
    return summarise(lat, time.perf_counter() - t0)


def http_sequential(url: str, path: str, body: bytes, n: int) -> dict[str, float]:
    """One keep-alive connection through the stdlib client (thin: the numbers are the server's)."""
    parsed = urllib.parse.urlsplit(url)
    conn = http.client.HTTPConnection(parsed.hostname or "127.0.0.1", parsed.port or 80, timeout=60.0)
    headers = {"content-type": "application/json"}

    def once() -> None:
        conn.request("POST", path, body=body, headers=headers)
        r = conn.getresponse()
        data = r.read()
        if r.status != 200:
            raise RuntimeError(f"POST {path}: {r.status} {data[:300]!r}")

    try:
        return time_sequential(once, n)
    finally:
        conn.close()


def concurrently(
    clients: int, per_client: int, open_client: Callable[[], tuple[Callable[[], bool], Callable[[], None]]]
) -> dict[str, float]:
    """``clients`` threads; each opens its client (``open_client()``: a call that says whether its answer
    was ok, and a close) and makes ``per_client`` calls. Latencies, requests/s and ``not_ok``."""
    lat: list[float] = []
    lock = threading.Lock()
    errors = [0]

    def worker() -> None:
        call, close = open_client()
        try:
            for _ in range(per_client):
                t = time.perf_counter()
                ok = call()
                dt = time.perf_counter() - t
                with lock:
                    lat.append(dt)
                    errors[0] += not ok
        finally:
            close()

    t0 = time.perf_counter()
    with ThreadPoolExecutor(clients) as pool:
        for f in [pool.submit(worker) for _ in range(clients)]:
            f.result()
    out = summarise(lat, time.perf_counter() - t0)
    out["not_ok"] = errors[0]
    return out


def http_concurrent(url: str, path: str, body: bytes, n: int, clients: int) -> dict[str, float]:
    """``clients`` threads, each with its own keep-alive connection, ``n`` requests in total."""
    parsed = urllib.parse.urlsplit(url)
    headers = {"content-type": "application/json"}

    def open_client() -> tuple[Callable[[], bool], Callable[[], None]]:
        conn = http.client.HTTPConnection(parsed.hostname or "127.0.0.1", parsed.port or 80, timeout=120.0)

        def call() -> bool:
            conn.request("POST", path, body=body, headers=headers)
            r = conn.getresponse()
            r.read()
            return r.status == 200  # 503 when the plan pool is full: counted, not fatal

        return call, conn.close

    out = concurrently(clients, max(1, n // clients), open_client)
    out["non_200"] = out.pop("not_ok")
    return out


def zenoh_sequential(session: zenoh.Session, key: str, body: bytes, n: int) -> dict[str, float]:
    def once() -> None:
        replies = list(session.get(key, payload=body, timeout=60.0))
        if len(replies) != 1 or replies[0].ok is None:
            err = replies[0].err.payload.to_string() if replies and replies[0].err else "no reply"
            raise RuntimeError(f"{key}: {err}")

    return time_sequential(once, n)


def zenoh_concurrent(session: zenoh.Session, key: str, body: bytes, n: int, clients: int) -> dict[str, float]:
    """``clients`` threads querying ``key`` on one session, ``n`` queries in total."""

    def call() -> bool:
        replies = list(session.get(key, payload=body, timeout=120.0))
        return len(replies) == 1 and replies[0].ok is not None

    out = concurrently(clients, max(1, n // clients), lambda: (call, lambda: None))
    out["non_ok"] = out.pop("not_ok")
    return out


def livez_under_plan_load(url: str, plan_body: bytes, seconds: float, planners: int = 4) -> dict[str, float]:
    """``/livez`` latency while ``planners`` clients keep a plan request in flight each."""
    stop = threading.Event()
    plans = [0]

    parsed = urllib.parse.urlsplit(url)
    host, port = parsed.hostname or "127.0.0.1", parsed.port or 80
    headers = {"content-type": "application/json"}

    def planner() -> None:
        conn = http.client.HTTPConnection(host, port, timeout=120.0)
        try:
            while not stop.is_set():
                conn.request("POST", HTTP_PATH["plan"], body=plan_body, headers=headers)
                conn.getresponse().read()
                plans[0] += 1
        finally:
            conn.close()

    threads = [threading.Thread(target=planner, daemon=True) for _ in range(planners)]
    for t in threads:
        t.start()
    time.sleep(0.5)  # let the plans start
    lat = []
    conn = http.client.HTTPConnection(host, port, timeout=10.0)
    try:
        t_end = time.monotonic() + seconds
        while time.monotonic() < t_end:
            t = time.perf_counter()
            conn.request("GET", "/livez")
            r = conn.getresponse()
            r.read()
            lat.append(time.perf_counter() - t)
            if r.status != 200:
                raise RuntimeError(f"/livez answered {r.status}")
            time.sleep(0.01)
    finally:
        conn.close()
    stop.set()
    for t in threads:
        t.join(timeout=60)
    out = percentiles_ms(lat)
    out["n"] = len(lat)
    out["plans_completed"] = plans[0]
    return out


# ----------------------------------------------------------------------------------- the floor


class FloorService:
    """``bench/floor.py`` in a subprocess: the minimal route and the bare queryable, on loopback."""

    def __init__(self, log_dir: Path) -> None:
        port = free_port()
        self.zenoh_endpoint = f"tcp/127.0.0.1:{free_port()}"
        self.url = f"http://127.0.0.1:{port}"
        cmd = [sys.executable, str(Path(__file__).resolve().parent / "floor.py"), "--port", str(port),
               "--zenoh-listen", self.zenoh_endpoint]  # fmt: skip
        self.proc: Proc = spawn("floor", cmd, log_dir)
        deadline = time.monotonic() + 60.0
        while True:
            try:
                http_sequential(self.url, "/floor", b"{}", 1)
                return
            except OSError:
                if self.proc.popen.poll() is not None or time.monotonic() > deadline:
                    self.proc.stop()
                    raise RuntimeError(f"bench/floor.py did not start:\n{self.proc.log()}") from None
                time.sleep(0.1)

    def close(self) -> None:
        self.proc.stop()


def alternating(timers: dict[str, Callable[[int], dict[str, float]]], n: int, rounds: int) -> dict[str, Any]:
    """Each timer ``n`` calls in all, in ``rounds`` alternating rounds; p50 per round and overall (the
    median of the round p50s), so that a drift of the machine's load falls on every timer alike."""
    per_round: dict[str, list[float]] = {name: [] for name in timers}
    for _ in range(rounds):
        for name, timer in timers.items():
            per_round[name].append(timer(max(1, n // rounds))["p50_ms"])
    return {name: {"p50_ms": float(np.median(p)), "round_p50s_ms": p} for name, p in per_round.items()}


def in_process_layers(tables_dir: Path, body: bytes, n: int) -> dict[str, dict[str, float]]:
    """One-pose reachability's layers timed alone in this process, each p50 over ``n`` calls [ms]."""
    from gmmgrasp import operations
    from gmmgrasp.bus.fastpath import small_reachability_rows
    from gmmgrasp.registry import load_registry
    from gmmgrasp.schemas import ReachabilityRequest
    from gmmgrasp.se3 import poses_to_matrices
    from gmmgrasp.settings import Limits
    from gmmgrasp.wire import decode_request

    loaded = load_registry(tables_dir, [ROBOT]).get(ROBOT)
    assert loaded.table is not None, f"no {ROBOT} table in {tables_dir}"
    table, limits, dof = loaded.table, Limits(), loaded.robot.dof
    request = decode_request(ReachabilityRequest, body, limits, dof=dof)
    pose = json.loads(body)["poses"][0]
    T = poses_to_matrices(
        np.array([[pose["position"][k] for k in "xyz"]]), np.array([[pose["orientation"][k] for k in "xyzw"]])
    )
    answer = operations.reachability(loaded, request, limits)
    steps: dict[str, Callable[[], object]] = {
        "domain: ReachabilityTable.query": lambda: table.query(T),
        "decode + validate the body": lambda: decode_request(ReachabilityRequest, body, limits, dof=dof),
        "the same, Zenoh's fast decoding": lambda: small_reachability_rows(body, limits),
        "operations.reachability": lambda: operations.reachability(loaded, request, limits),
        "answer to JSON": answer.model_dump_json,
    }

    def timed(step: Callable[[], object]) -> dict[str, float]:
        def once() -> None:
            step()

        return time_sequential(once, n)

    out = {name: timed(step) for name, step in steps.items()}
    out.update(whole_adapters_in_process(loaded, body, n))
    return out


def whole_adapters_in_process(loaded: Any, body: bytes, n: int) -> dict[str, dict[str, float]]:
    """The whole request in this process, without sockets: the HTTP app and ``bench/floor.py``'s app
    called as ASGI apps, and the Zenoh queryable's handler (``ZenohBus._dispatch``, its reply kept)."""
    import asyncio

    from floor import floor_app
    from gmmgrasp.api.app import create_app
    from gmmgrasp.bus.service import ZenohBus, _Reply
    from gmmgrasp.registry import Registry
    from gmmgrasp.settings import Settings

    settings = Settings(host="127.0.0.1", zenoh_enabled=False, log_level="warning")
    registry = Registry(robots={ROBOT: loaded})
    app = create_app(settings, registry)
    apps = {
        "HTTP app, ASGI (no socket)": (app, HTTP_PATH["reachability_1"]),
        "HTTP floor app, ASGI": (floor_app(), "/floor"),
    }
    out = {name: asyncio.run(_time_asgi(a, path, body, n)) for name, (a, path) in apps.items()}
    answers: list[bytes] = []

    class Kept(_Reply):
        def ok(self, answer: bytes) -> None:
            answers.append(answer)

    bus = ZenohBus(settings, registry, app.state.service.pools)  # not started: no session
    reply = Kept(bus, None, None, f"gmmgrasp/v1/{ROBOT}/reachability")

    def dispatch() -> None:
        bus._dispatch(loaded, "reachability", body, reply, "query")
        answers.clear()

    out["Zenoh handler (no session)"] = time_sequential(dispatch, n)
    app.state.service.pools.shutdown(wait=False)
    return out


async def _time_asgi(app: Any, path: str, body: bytes, n: int) -> dict[str, float]:
    """``app`` answering one POST of ``body`` to ``path`` ``n`` times (after 3 untimed calls)."""
    headers = [(b"host", b"127.0.0.1"), (b"content-type", b"application/json"),
               (b"content-length", str(len(body)).encode())]  # fmt: skip
    scope = {"type": "http", "asgi": {"version": "3.0"}, "http_version": "1.1", "method": "POST",
             "scheme": "http", "path": path, "raw_path": path.encode(), "root_path": "", "query_string": b"",
             "headers": headers, "client": ("127.0.0.1", 1), "server": ("127.0.0.1", 2)}  # fmt: skip

    async def once() -> None:
        sent: list[dict[str, Any]] = []
        message = {"type": "http.request", "body": body, "more_body": False}

        async def receive() -> dict[str, Any]:
            return message

        async def send(m: dict[str, Any]) -> None:
            sent.append(m)

        await app({**scope, "state": {}}, receive, send)
        if sent[0]["status"] != 200:
            raise RuntimeError(f"POST {path} in process: {sent}")

    for _ in range(3):
        await once()
    lat = []
    t0 = time.perf_counter()
    for _ in range(n):
        t = time.perf_counter()
        await once()
        lat.append(time.perf_counter() - t)
    return summarise(lat, time.perf_counter() - t0)


def floor_section(
    url: str,
    endpoint: str | None,
    tables_dir: Path,
    body: bytes,
    n: int,
    log_dir: Path,
    baseline: LocalService | None = None,
    rounds: int = 5,
) -> dict[str, Any]:
    """The floor and one-pose reachability over both transports, and the in-process layers; with a
    ``baseline`` service (another checkout), its one-pose reachability too, in the same rounds."""
    floor = FloorService(log_dir)
    key = f"gmmgrasp/v1/{ROBOT}/reachability"
    path = HTTP_PATH["reachability_1"]
    try:
        http_timers: dict[str, Callable[[int], dict[str, float]]] = {
            "floor": lambda k: http_sequential(floor.url, "/floor", body, k),
            "reachability_1": lambda k: http_sequential(url, path, body, k),
        }
        if baseline is not None:
            http_timers["baseline_reachability_1"] = lambda k: http_sequential(baseline.url, path, body, k)
        http = alternating(http_timers, n, rounds=rounds)
        zen: dict[str, Any] = {}
        if endpoint:
            endpoints = [endpoint, floor.zenoh_endpoint]
            with _peer_session(endpoints) as session:
                _wait_for_queryables(session, [f"gmmgrasp/v1/{ROBOT}/info", "bench/floor"])
                zenoh_timers: dict[str, Callable[[int], dict[str, float]]] = {
                    "floor": lambda k: zenoh_sequential(session, "bench/floor", body, k),
                    "reachability_1": lambda k: zenoh_sequential(session, key, body, k),
                }
                with contextlib.ExitStack() as stack:
                    if baseline is not None:  # a session of its own: both services answer the same key
                        other = stack.enter_context(_peer_session([baseline.zenoh_endpoint]))
                        _wait_for_queryables(other, [f"gmmgrasp/v1/{ROBOT}/info"])
                        zenoh_timers["baseline_reachability_1"] = lambda k: zenoh_sequential(
                            other, key, body, k
                        )
                    zen = alternating(zenoh_timers, n, rounds=rounds)
    finally:
        floor.close()
    layers = in_process_layers(tables_dir, body, 5 * n)
    out: dict[str, Any] = {"http": http, "zenoh": zen, "in_process": layers}
    for transport, res in (("http", http), ("zenoh", zen)):
        if res:
            over = res["reachability_1"]["p50_ms"] - res["floor"]["p50_ms"]
            res["over_floor_ms"] = over
            res["over_floor_rounds_ms"] = _round_differences(res, "reachability_1")
            res["target_ms"] = FLOOR_TARGET_MS[transport]
            res["met"] = over <= FLOOR_TARGET_MS[transport]
            if "baseline_reachability_1" in res:
                before = res["baseline_reachability_1"]["p50_ms"]
                res["baseline_over_floor_ms"] = before - res["floor"]["p50_ms"]
                res["baseline_over_floor_rounds_ms"] = _round_differences(res, "baseline_reachability_1")
    return out


def _round_differences(res: dict[str, Any], name: str) -> list[float]:
    """``name``'s p50 over the floor's in each round (the rounds alternate: the same load for both)."""
    return [a - f for a, f in zip(res[name]["round_p50s_ms"], res["floor"]["round_p50s_ms"], strict=True)]


def _spread(rounds: list[float]) -> str:
    return f"rounds {min(rounds):+.3f}..{max(rounds):+.3f}"


def print_floor(floor: dict[str, Any]) -> None:
    rows: list[list[Any]] = []
    for transport in ("http", "zenoh"):
        res = floor[transport]
        if not res:
            continue
        rows.append([transport, "floor (minimal route / bare queryable)", res["floor"]["p50_ms"], ""])
        verdict = "met" if res["met"] else "not met"
        over = f"+{res['over_floor_ms']:.3f} (target {res['target_ms']}: {verdict}; "
        over += f"{_spread(res['over_floor_rounds_ms'])})"
        rows.append([transport, "reachability, 1 pose", res["reachability_1"]["p50_ms"], over])
        if "baseline_reachability_1" in res:
            before = res["baseline_reachability_1"]["p50_ms"]
            rows.append(
                [
                    transport,
                    "reachability, 1 pose (--baseline)",
                    before,
                    f"+{res['baseline_over_floor_ms']:.3f} ({_spread(res['baseline_over_floor_rounds_ms'])})",
                ]
            )
    for name, t in floor["in_process"].items():
        rows.append(["in process", name, t["p50_ms"], ""])
    print_table(["where", "layer", "p50 ms", "over the floor ms"], rows, title="the layer-cost floor")


def _peer_session(endpoints: list[str]) -> zenoh.Session:
    conf = zenoh.Config()
    conf.insert_json5("mode", '"peer"')
    conf.insert_json5("connect/endpoints", json.dumps(endpoints))
    conf.insert_json5("scouting/multicast/enabled", "false")
    return zenoh.open(conf)


def _wait_for_queryables(session: zenoh.Session, keys: list[str], timeout: float = 10.0) -> None:
    deadline = time.monotonic() + timeout
    for key in keys:
        while not any(r.ok for r in session.get(key, timeout=1.0)):
            if time.monotonic() > deadline:
                raise RuntimeError(f"no queryable answers {key}")
            time.sleep(0.05)


# ----------------------------------------------------------------------------------- main


def _row(transport: str, op: str, seq: dict[str, float], con: dict[str, float]) -> list[Any]:
    return [transport, op, seq["p50_ms"], seq["p99_ms"], seq["requests_per_s"], con["p50_ms"],
            con["p99_ms"], con["requests_per_s"]]  # fmt: skip


def run_operations(
    url: str,
    endpoint: str | None,
    bodies: dict[str, bytes],
    counts: dict[str, int],
    concurrent: dict[str, int],
) -> tuple[dict[str, Any], list[list[Any]]]:
    """Every operation sequentially and with ``CONCURRENCY`` clients, over HTTP and (with an endpoint)
    Zenoh: the results by transport and operation, and the table's rows."""
    results: dict[str, Any] = {"http": {}, "zenoh": {}}
    rows = []
    for op, body in bodies.items():
        seq = http_sequential(url, HTTP_PATH[op], body, counts[op])
        con = http_concurrent(url, HTTP_PATH[op], body, concurrent[op], CONCURRENCY)
        results["http"][op] = {"sequential": seq, f"concurrent_{CONCURRENCY}": con}
        rows.append(_row("http", op, seq, con))
    if endpoint:
        with _peer_session([endpoint]) as session:
            _wait_for_queryables(session, ["gmmgrasp/v1/robots"])
            for op, body in bodies.items():
                key = f"gmmgrasp/v1/{ROBOT}/{ZENOH_KEY[op]}"
                seq = zenoh_sequential(session, key, body, counts[op])
                con = zenoh_concurrent(session, key, body, concurrent[op], CONCURRENCY)
                results["zenoh"][op] = {"sequential": seq, f"concurrent_{CONCURRENCY}": con}
                rows.append(_row("zenoh", op, seq, con))
    return results, rows


def floor_headline(floor: dict[str, Any]) -> dict[str, Any]:
    """The floor section's figures a machine compares: p50s and the cost over the floor, [ms]."""
    out: dict[str, Any] = {}
    for transport in ("http", "zenoh"):
        res = floor[transport]
        if res:
            out[transport] = {
                "floor_ms_p50": res["floor"]["p50_ms"],
                "reachability_1_ms_p50": res["reachability_1"]["p50_ms"],
                "over_floor_ms": res["over_floor_ms"],
                "over_floor_rounds_ms": res["over_floor_rounds_ms"],
                "target_ms": res["target_ms"],
                "met": res["met"],
            }
            if "baseline_over_floor_ms" in res:
                out[transport]["baseline_reachability_1_ms_p50"] = res["baseline_reachability_1"]["p50_ms"]
                out[transport]["baseline_over_floor_ms"] = res["baseline_over_floor_ms"]
                out[transport]["baseline_over_floor_rounds_ms"] = res["baseline_over_floor_rounds_ms"]
    out["in_process_ms_p50"] = {name: t["p50_ms"] for name, t in floor["in_process"].items()}
    return out


def print_report(results: dict[str, Any], rows: list[list[Any]], livez: dict[str, float]) -> None:
    headers = ["transport", "operation", "seq p50 ms", "seq p99 ms", "seq req/s", "16x p50 ms", "16x p99 ms",
               "16x req/s"]  # fmt: skip
    load = results["machine"]["loadavg_1_5_15"]
    print_table(headers, rows, title=f"gmmgrasp service on loopback ({ROBOT}; load average at start {load})")
    print(f"\n/livez under 4 concurrent plans: p50 {livez['p50_ms']:.2f} ms, p99 {livez['p99_ms']:.2f} ms "
          f"({livez['n']} probes, {livez['plans_completed']} plans completed)")  # fmt: skip


def headline(results: dict[str, Any], livez: dict[str, float]) -> dict[str, Any]:
    def p50(transport: str, op: str) -> float:
        return float(results[transport].get(op, {}).get("sequential", {}).get("p50_ms", float("nan")))

    ops = ("reachability_1", "reachability_1000", "grasps_100", "ik", "plan")
    return {
        **{t: {f"{op}_ms_p50": p50(t, op) for op in ops} for t in ("http", "zenoh")},
        "livez_ms_p99_under_plan_load": float(livez["p99_ms"]),
        "floor": floor_headline(results["floor"]),
        "details": results,
    }


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--quick", action="store_true", help="fewer requests; under 60 s")
    parser.add_argument(
        "--json", type=Path, default=None, help="default bench/results/service.json (--floor-only: _floor)"
    )
    parser.add_argument("--url", help="measure this HTTP service instead of starting one")
    parser.add_argument("--zenoh-connect", help="Zenoh endpoint of that service (peer mode dials it)")
    parser.add_argument("--tables-dir", type=Path, default=None)
    parser.add_argument("--floor-only", action="store_true", help="only the layer-cost floor section")
    parser.add_argument(
        "--rounds",
        type=int,
        default=5,
        help="alternating rounds of the floor section (more: a drifting load evens out better)",
    )
    parser.add_argument(
        "--baseline",
        type=Path,
        default=None,
        help="another checkout's service/ folder (`git archive REV service | tar -x -C DIR`): it serves "
        "a second instance whose one-pose reachability the floor section times in the same rounds",
    )
    args = parser.parse_args(argv)

    counts = (
        {"reachability_1": 200, "reachability_1000": 40, "grasps_100": 40, "ik": 100, "plan": 8}
        if args.quick
        else {"reachability_1": 2000, "reachability_1000": 300, "grasps_100": 300, "ik": 1000, "plan": 50}
    )
    concurrent_counts = {op: max(CONCURRENCY, c) for op, c in counts.items()}
    concurrent_counts["plan"] = CONCURRENCY if args.quick else 4 * CONCURRENCY
    livez_seconds = 4.0 if args.quick else 15.0

    bodies = {op: json.dumps(b).encode() for op, b in requests_by_op().items()}
    results: dict[str, Any] = {"machine": machine_info(), "quick": args.quick}
    rows: list[list[Any]] = []
    livez: dict[str, float] = {}
    service = baseline = None
    scratch = tempfile.TemporaryDirectory(prefix="gmmgrasp-bench-")
    try:
        tables = ensure_tables(args.tables_dir, Path(scratch.name))
        if args.url:
            url, endpoint = args.url.rstrip("/"), args.zenoh_connect
        else:
            service = LocalService(tables, Path(scratch.name) / "service.log")
            url, endpoint = service.url, service.zenoh_endpoint
        if args.baseline is not None:
            baseline = LocalService(tables, Path(scratch.name) / "baseline.log", source=args.baseline)
            results["baseline_source"] = str(args.baseline)
        n_floor = 5 * counts["reachability_1"]
        results["floor"] = floor_section(
            url,
            endpoint,
            tables,
            bodies["reachability_1"],
            n_floor,
            Path(scratch.name),
            baseline,
            args.rounds,
        )
        results["floor_rounds"] = args.rounds
        results["loadavg_after_floor"] = [round(x, 2) for x in os.getloadavg()]
        if not args.floor_only:
            by_transport, rows = run_operations(url, endpoint, bodies, counts, concurrent_counts)
            results.update(by_transport)
            livez = livez_under_plan_load(url, bodies["plan"], livez_seconds)
            results["livez_under_plan_load"] = livez
    finally:
        for running in (service, baseline):
            if running is not None:
                running.close()
        scratch.cleanup()

    if args.floor_only:
        print_floor(results["floor"])
        out = {"floor": floor_headline(results["floor"]), "details": results}
        path = write_json(args.json or default_json_path("service_floor"), out)
    else:
        print_report(results, rows, livez)
        print()
        print_floor(results["floor"])
        path = write_json(args.json or default_json_path("service"), headline(results, livez))
    print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
