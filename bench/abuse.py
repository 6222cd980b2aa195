"""Issue #13's abuse table, measured: rows 1-12 against a live ``gmmgrasp serve`` with its default settings.

Starts a Zenoh router and the service as its client (loopback, free ports, a small panda table built
in a temporary folder) and, per row, does what the issue did as an attacker, a buggy client or an
operator would: floods of tiny invalid elements (HTTP and Zenoh, ``/livez`` and other queries polled
meanwhile, RSS before and after), mesh indices past int64, plans whose clients hang up, many plans at
once, wildcard pub/sub ids, oversized chunked bodies, clients gone mid-body, ``/readyz`` with the
router down (and how soon queries work after it returns), idle and trickling connections and the
connection limit, malformed requests and 404/405, trailing slashes with a foreign ``Host``; and a
SIGKILL of the service with the time to ready again. Prints the table ("seen" when filed, "now"
measured) and writes every number to JSON. Takes about 3 minutes (the slow-client rows wait for the
service's default 10 s header and 30 s body deadlines); ``--quick`` 1-2 minutes.

    python bench/abuse.py [--quick] [--plan-budget 10] [--json bench/results/abuse.json]
"""

from __future__ import annotations

import argparse
import json
import multiprocessing
import os
import queue
import socket
import sys
import tempfile
import threading
import time
import uuid
from collections.abc import Callable, Iterator
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from typing import Any

import httpx
import zenoh

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(HERE.parent / "tests" / "integration"))  # the tests' plan scenes (scenes.py)
from scenes import PLAN, blocked_plan  # noqa: E402  # after the sys.path line that makes bench/ and the tests' scenes importable

from common import default_json_path, machine_info, percentiles_ms, print_table, write_json  # noqa: E402  # after the sys.path line that makes bench/ and the tests' scenes importable
from gmmgrasp.jobs.tiny import build_small_table  # noqa: E402  # after the sys.path line that makes bench/ and the tests' scenes importable
from gmmgrasp.testing import (  # noqa: E402  # after the sys.path line that makes bench/ and the tests' scenes importable
    Proc,
    Service,
    free_port,
    metric_samples,
    server_errors,
    start_router,
    start_service,
    wait_for_queryable,
    zenoh_session,
)

PROBLEM = "application/problem+json"
JSON = {"content-type": "application/json"}
RESULTS = "gmmgrasp/v1/panda/results"
POSE = {"position": {"x": 0.4, "y": 0.0, "z": 0.3}, "orientation": {"x": 1, "y": 0, "z": 0, "w": 0}}
TEMPLATE = {"object_pose": POSE, "object": {"type": "cylinder", "radius": 0.03, "height": 0.1}}
#: Settings of a ``--quick`` run: short slow-client deadlines and a small connection limit, so row 10
#: measures the same mechanisms in seconds (a full run measures the defaults: 10 s, 30 s, 256).
QUICK_ENV = {
    "GMMGRASP_HTTP_HEADER_TIMEOUT": "1",
    "GMMGRASP_HTTP_BODY_TIMEOUT": "2",
    "GMMGRASP_HTTP_MAX_CONNECTIONS": "32",
}
#: One client for every timed request (thread-safe): a new ``httpx.Client`` per call costs ~0.1 s of SSL
#: context set-up on a loaded machine, which would be counted as the service's time. A new connection
#: per request (no keep-alive): one the service closed while idle would be reset under a reuse.
HTTP = httpx.Client(limits=httpx.Limits(max_connections=64, max_keepalive_connections=0))


def compact(body: object) -> bytes:
    return json.dumps(body, separators=(",", ":")).encode()


class Target:
    """The router and the service under test, with ways to kill and restart either."""

    def __init__(self, work: Path, env: dict[str, str]) -> None:
        self.env = {"GMMGRASP_LOG_LEVEL": "info", **env}
        self.tables = work / "tables"
        self.logs = work / "logs"
        self.tables.mkdir()
        self.logs.mkdir()
        build_small_table(self.tables, "panda")
        self.endpoint = f"tcp/127.0.0.1:{free_port()}"
        self.port = free_port()
        self.router: Proc = start_router(self.endpoint, self.logs)
        self.service: Service = self.start()

    def start(self) -> Service:
        return start_service(
            "service-abuse",
            self.tables,
            self.logs,
            zenoh_mode="client",
            connect=[self.endpoint],
            port=self.port,
            env=self.env,
        )

    @property
    def url(self) -> str:
        return self.service.url

    def metrics(self) -> str:
        return HTTP.get(f"{self.url}/metrics", timeout=10.0).text

    def rss_mb(self) -> float:
        for line in Path(f"/proc/{self.service.proc.popen.pid}/status").read_text().splitlines():
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024
        return float("nan")

    def close(self) -> None:
        self.service.proc.stop()
        self.router.stop()


class Poller:
    """Call ``probe()`` every 10 ms in a thread; latencies in [s] (inf for a failed probe)."""

    def __init__(self, probe: Callable[[], bool]) -> None:
        self.probe = probe
        self.latencies: list[float] = []
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, daemon=True)

    def _run(self) -> None:
        while not self._stop.is_set():
            t0 = time.perf_counter()
            ok = self.probe()
            self.latencies.append(time.perf_counter() - t0 if ok else float("inf"))
            self._stop.wait(0.01)

    def __enter__(self) -> Poller:
        self._thread.start()
        time.sleep(0.05)
        return self

    def __exit__(self, *_exc: object) -> None:
        time.sleep(0.05)
        self._stop.set()
        self._thread.join(timeout=60.0)

    def summary(self) -> dict[str, float]:
        return {
            "n": len(self.latencies),
            **percentiles_ms(self.latencies),
            "max_ms": max(self.latencies) * 1e3,
        }


def _probe_livez(url: str, ready: Any, stop: Any, out: Any) -> None:
    """In the prober process: ``GET /livez`` every 10 ms on one keep-alive connection until ``stop``
    (``ready`` set once the connection answered)."""
    client = httpx.Client(base_url=url, timeout=60.0)
    client.get("/livez")
    ready.set()
    latencies: list[float] = []
    while not stop.is_set():
        t0 = time.perf_counter()
        try:
            ok = client.get("/livez").status_code == 200
        except httpx.HTTPError:
            ok = False
        latencies.append(time.perf_counter() - t0 if ok else float("inf"))
        stop.wait(0.01)
    out.put(latencies)


class LivezProber(Poller):
    """``/livez`` every 10 ms from a process of its own: the flood bodies this process builds and sends
    (up to 7.8 MB, in Python) must not delay the probe's own thread, or the client's GIL is measured."""

    def __init__(self, url: str) -> None:
        super().__init__(lambda: True)
        ctx = multiprocessing.get_context("spawn")
        self._ready = ctx.Event()
        self._stop_event = ctx.Event()
        self._out = ctx.Queue()
        args = (url, self._ready, self._stop_event, self._out)
        self._proc = ctx.Process(target=_probe_livez, args=args, daemon=True)

    def __enter__(self) -> LivezProber:
        self._proc.start()
        # the prober's interpreter imports this script first: seconds on a busy machine
        if not self._ready.wait(timeout=120.0):
            raise RuntimeError("the /livez prober process did not start within 120 s")
        time.sleep(0.05)
        return self

    def __exit__(self, *_exc: object) -> None:
        time.sleep(0.05)
        self._stop_event.set()
        self.latencies = self._out.get(timeout=60.0)
        self._proc.join(timeout=60.0)


def livez_poller(url: str) -> Poller:
    return LivezProber(url)


def post(
    url: str, op: str, body: bytes | Iterator[bytes], timeout: float = 120.0
) -> tuple[float, httpx.Response]:
    t0 = time.perf_counter()
    r = HTTP.post(f"{url}/v1/robots/panda/{op}", content=body, headers=JSON, timeout=timeout)
    return time.perf_counter() - t0, r


def zenoh_get(session: zenoh.Session, key: str, payload: bytes | None) -> tuple[float, str, int]:
    """(seconds, status: "ok" or the problem's status, answer bytes) of one query."""
    t0 = time.perf_counter()
    replies = list(session.get(key, payload=payload, timeout=120.0))
    dt = time.perf_counter() - t0
    if not replies:
        return dt, "none", 0
    if replies[0].err is not None:
        data = replies[0].err.payload.to_bytes()
        return dt, str(json.loads(data).get("status")), len(data)
    return dt, "ok", len(replies[0].ok.payload.to_bytes())


def _proc_stat(pid: int) -> list[str] | None:
    try:
        return Path(f"/proc/{pid}/stat").read_text().rpartition(")")[2].split()
    except OSError:
        return None


def tree_cpu_s(root: int) -> float:
    """CPU seconds (user + system) of process ``root`` and every process below it (Linux ``/proc``): the
    service with its forkserver and body-vetting worker."""
    children: dict[int, list[int]] = {}
    for entry in os.listdir("/proc"):
        if entry.isdigit() and (st := _proc_stat(int(entry))) is not None:
            children.setdefault(int(st[1]), []).append(int(entry))
    ticks, todo = 0, [root]
    while todo:
        pid = todo.pop()
        if (st := _proc_stat(pid)) is not None:
            ticks += int(st[11]) + int(st[12])
        todo.extend(children.get(pid, []))
    return ticks / os.sysconf("SC_CLK_TCK")


# ------------------------------------------------------------------------------------------ rows


def _largest_mesh_plan(valid: bool = False) -> dict[str, Any]:
    """A plan whose one obstacle is a mesh at ``max_mesh_vertices`` and ``max_mesh_triangles`` (the
    defaults), every value valid but the last triangle's last index (-1: a 422 of the schema); ``valid``:
    that index valid too, and the mesh (a 0.1 m block of points) behind the robot, clear of its reach
    to the object, so the plan is planned."""
    n, m = 60_000, 20_000
    vertices = [
        {"x": (i % 100) * 1e-3, "y": (i // 100 % 100) * 1e-3, "z": (i // 10_000) * 1e-3} for i in range(n)
    ]
    if valid:  # (i, i + 1, i + 100): never collinear on the grid (a degenerate triangle is a 422)
        triangles = [{"vertex_indices": [i, i + 1, i + 100]} for i in range(m)]
    else:
        triangles = [{"vertex_indices": [i % n, (i + 1) % n, (i + 2) % n]} for i in range(m - 1)]
        triangles.append({"vertex_indices": [0, 1, -1]})
    behind = {"position": {"x": -0.6, "y": 0.0, "z": 0.05}, "orientation": {"x": 0, "y": 0, "z": 0, "w": 1}}
    mesh = {"type": "mesh", "pose": behind if valid else POSE, "vertices": vertices, "triangles": triangles}
    return {**TEMPLATE, "obstacles": [mesh]}


#: Row 1's case that is not a refusal: the largest valid mesh, decoded and planned (reported, not held to
#: the 100 ms of a refusal: its answer includes the plan).
VALID_MESH = "largest mesh, valid (decoded and planned)"


def _mesh_flood(vertices: list[Any]) -> dict[str, Any]:
    """A plan whose one mesh has ``vertices`` (within ``max_mesh_vertices``) and one valid triangle."""
    mesh = {"type": "mesh", "pose": POSE, "vertices": vertices, "triangles": [{"vertex_indices": [0, 1, 2]}]}
    return {**TEMPLATE, "obstacles": [mesh]}


def _triangle_flood(triangles: list[Any]) -> dict[str, Any]:
    """A plan whose one mesh has three valid vertices and ``triangles`` (within ``max_mesh_triangles``)."""
    vertices = [{"x": 0.0, "y": 0.0, "z": 0.0}, {"x": 0.1, "y": 0.0, "z": 0.0}, {"x": 0.0, "y": 0.1, "z": 0}]
    mesh = {"type": "mesh", "pose": POSE, "vertices": vertices, "triangles": triangles}
    return {**TEMPLATE, "obstacles": [mesh]}


def _many_meshes(vertices: list[Any], triangles: list[Any], last_index_bad: bool = False) -> dict[str, Any]:
    """A plan of 256 mesh obstacles (``max_obstacles``), each with these lists; ``last_index_bad``: the
    last mesh's last index -1."""
    mesh: dict[str, Any] = {"type": "mesh", "pose": POSE, "vertices": vertices, "triangles": triangles}
    meshes = [mesh] * 256
    if last_index_bad:
        meshes[-1] = {**mesh, "triangles": [*triangles[:-1], {"vertex_indices": [0, 1, -1]}]}
    return {**TEMPLATE, "obstacles": meshes}


def _long_numbers(count: int, digits: int) -> bytes:
    """A plan whose mesh has ``count`` vertices each with an x of ``digits`` decimals (valid numbers,
    past the 19 significant digits that float64 needs), as JSON bytes."""
    body = compact(_mesh_flood([{"x": 0.125, "y": 0.5, "z": 0.25}] * count))
    return body.replace(b'"x":0.125', b'"x":0.' + b"1" * digits)


def _named_boxes(count: int, length: int) -> dict[str, Any]:
    box = {"type": "box", "name": "a" * length, "pose": POSE, "size": {"x": 0.1, "y": 0.1, "z": 0.1}}
    return {**TEMPLATE, "obstacles": [box] * count}


def _digit_poses(count: int, digits: int) -> bytes:
    """``count`` poses whose x is an integer of ``digits`` digits (under the parser's 4,300), as bytes."""
    pose = {"position": {"x": 1, "y": 0.0, "z": 0.3}, "orientation": {"x": 0, "y": 0, "z": 0, "w": 1}}
    return compact({"poses": [pose] * count}).replace(b'"x":1,', b'"x":' + b"1" * digits + b",")


def _small_mesh() -> tuple[list[Any], list[Any]]:
    """234 vertices and 78 triangles: 256 such meshes are the vertex bound of all meshes together."""
    vertices = [{"x": (i % 10) * 0.01, "y": (i // 10) * 0.01, "z": i * 1e-4} for i in range(234)]
    return vertices, [{"vertex_indices": [i, i + 1, i + 2]} for i in range(78)]


def _http_row(t: Target, op: str, name: str, body: bytes, repeats: int, pid: int) -> dict[str, Any]:
    times, statuses, sizes = [], set(), 0
    cpu0 = tree_cpu_s(pid)
    for _ in range(repeats):
        dt, r = post(t.url, op, body)
        times.append(dt)
        statuses.add(r.status_code)
        sizes = max(sizes, len(r.content))
    return {
        "op": op,
        "flood": name,
        "bytes": len(body),
        "statuses": sorted(statuses),
        "max_ms": max(times) * 1e3,
        **percentiles_ms(times, (50,)),
        "service_cpu_ms": (tree_cpu_s(pid) - cpu0) / repeats * 1e3,
        "answer_bytes": sizes,
    }


def _zenoh_row(
    agent: zenoh.Session, op: str, name: str, body: bytes, repeats: int, pid: int
) -> dict[str, Any]:
    times, statuses = [], set()
    cpu0 = tree_cpu_s(pid)
    for _ in range(repeats):
        dt, status, _ = zenoh_get(agent, f"gmmgrasp/v1/panda/{op}", body)
        times.append(dt)
        statuses.add(status)
    return {
        "op": op,
        "flood": name,
        "statuses": sorted(statuses),
        "max_ms": max(times) * 1e3,
        **percentiles_ms(times, (50,)),
        "service_cpu_ms": (tree_cpu_s(pid) - cpu0) / repeats * 1e3,
    }


def row1_floods(t: Target, agent: zenoh.Session, repeats: int) -> dict[str, Any]:
    """Each flood ``repeats`` times over HTTP (``/livez`` polled meanwhile), then over Zenoh (another
    agent's queries meanwhile)."""
    n, m, one_triangle = 60_000, 20_000, {"vertex_indices": [0, 1, 2]}  # the mesh bounds
    cases = [
        ("reachability", "poses [1] x 3.9M (7.8 MB, near max_body_bytes)", {"poses": [1] * 3_900_000}),
        ("reachability", "poses [1] x 1M (2 MB)", {"poses": [1] * 1_000_000}),
        ("reachability", "poses [1] x 100k (200 kB)", {"poses": [1] * 100_000}),
        ("reachability", "poses [1] x 10k (within every bound)", {"poses": [1] * 10_000}),
        ("reachability", "one pose, 200k unknown keys", None),
        ("plan", "obstacles [1] x 1M", {**TEMPLATE, "obstacles": [1] * 1_000_000}),
        ("plan", "start ['a'] x 500k", {**TEMPLATE, "start": ["a"] * 500_000}),
        ("grasps", "tsrs [1] x 1M", {"object_pose": POSE, "tsrs": [1] * 1_000_000}),
        ("ik", "seed ['a'] x 500k", {"pose": POSE, "seed": ["a"] * 500_000}),
        # mesh floods within every bound: each item an issue (or three)
        ("plan", "mesh of 60k empty vertices (180k issues)", _mesh_flood([{}] * 60_000)),
        ("plan", "mesh of 60k vertices of strings", _mesh_flood([{"x": "a", "y": "b", "z": "c"}] * 60_000)),
        ("plan", "mesh of 60k vertices of nested values", _mesh_flood([{"x": [0], "y": {}, "z": None}] * n)),
        ("plan", "mesh of 60k vertices with escaped keys", _mesh_flood([{"\\u0078": 1, "y": 1, "z": 1}] * n)),
        ("plan", "mesh of 20k triangles of two indices", _triangle_flood([{"vertex_indices": [0, 1]}] * m)),
        ("plan", "256 meshes of 200 empty vertices", _many_meshes([{}] * 200, [one_triangle])),
        ("plan", "256 meshes of 234 vertices, last index bad", _many_meshes(*_small_mesh(), True)),
        ("plan", "mesh of 60k vertices, non-ASCII keys", _mesh_flood([{"\u00e9": 1, "y": 1, "z": 1}] * n)),
        ("plan", "mesh of 30k vertices of 200-digit numbers", _long_numbers(30_000, 200)),
        # long scalars: refused by the shape check before any parse
        ("plan", "256 obstacles with 30,000-character names", _named_boxes(256, 30_000)),
        ("reachability", "1,000 poses of 4,000-digit numbers", _digit_poses(1_000, 4_000)),
        # not a flood: the largest mesh the limits allow, refused by its last index only after a full
        # decode (in the vetting process); what a valid body of that size costs to decode
        ("plan", "largest mesh (60k vertices, 20k triangles), last index bad", _largest_mesh_plan()),
        ("plan", VALID_MESH, _largest_mesh_plan(valid=True)),
    ]
    keys = ",".join(f'"k{i}":1' for i in range(200_000))
    wide = ("{" + '"poses":[{' + keys + "}]}").encode()
    bodies = [
        (op, name, wide if b is None else b if isinstance(b, bytes) else compact(b)) for op, name, b in cases
    ]
    rss_before = t.rss_mb()
    pid = t.service.proc.popen.pid
    floods = [b for b in bodies if b[1] != VALID_MESH]
    valid_bodies = [b for b in bodies if b[1] == VALID_MESH]  # a plan: after the probes, not a flood
    with livez_poller(t.url) as livez:
        http_rows = [_http_row(t, op, name, body, repeats, pid) for op, name, body in floods]
    rss_after = t.rss_mb()
    http_rows += [_http_row(t, op, name, body, repeats, pid) for op, name, body in valid_bodies]
    with zenoh_session("client", [t.endpoint]) as other:
        wait_for_queryable(other, "gmmgrasp/v1/panda/info")

        def other_query() -> bool:
            return any(r.ok is not None for r in other.get("gmmgrasp/v1/panda/info", timeout=30.0))

        with Poller(other_query) as others:
            zenoh_rows = [_zenoh_row(agent, op, name, body, repeats, pid) for op, name, body in floods]
    zenoh_rows += [_zenoh_row(agent, op, name, body, repeats, pid) for op, name, body in valid_bodies]
    refusals = [r for r in http_rows + zenoh_rows if r["flood"] != VALID_MESH]
    valid = [r for r in http_rows + zenoh_rows if r["flood"] == VALID_MESH]
    flood_rows = [r for r in refusals if not r["flood"].startswith("largest mesh")]
    mesh = [r["max_ms"] for r in refusals if r["flood"].startswith("largest mesh")]
    worst = max(r["max_ms"] for r in refusals)
    worst_flood = max(r["max_ms"] for r in flood_rows)
    worst_cpu = max(r["service_cpu_ms"] for r in refusals)
    worst_http = max(r["max_ms"] for r in flood_rows if r in http_rows)
    worst_zenoh = max(r["max_ms"] for r in flood_rows if r in zenoh_rows)
    error_bytes = max(r["answer_bytes"] for r in http_rows if r in refusals)
    valid_text = " / ".join(f"{r['p50_ms']:.0f} ({','.join(map(str, r['statuses']))})" for r in valid)
    print_table(
        ["adapter", "op", "flood", "status", "p50 ms", "max ms", "service CPU ms"],
        [
            [
                adapter,
                r["op"],
                r["flood"],
                ",".join(map(str, r["statuses"])),
                f"{r['p50_ms']:.1f}",
                f"{r['max_ms']:.1f}",
                f"{r['service_cpu_ms']:.1f}",
            ]
            for adapter, rows in (("HTTP", http_rows), ("Zenoh", zenoh_rows))
            for r in rows
        ],
        f"row 1: floods, {repeats} answers each (service CPU: the service and its vetting processes, "
        "per answer; over HTTP with the /livez probes; the valid mesh's plan after the probes)",
    )
    lv, ot = livez.summary(), others.summary()
    return {
        "http": http_rows,
        "zenoh": zenoh_rows,
        "livez_during_http_floods": lv,
        "other_zenoh_queries_during_floods": ot,
        "rss_mb_before_after": [rss_before, rss_after],
        "now": f"slowest flood answer {worst_flood:.0f} ms (HTTP "
        f"{worst_http:.0f}, Zenoh {worst_zenoh:.0f}); the largest mesh refused at its last "
        f"index: {' / '.join(f'{x:.0f}' for x in mesh)} ms (HTTP / Zenoh); valid and planned: "
        f"{valid_text} ms p50 (HTTP / Zenoh); service CPU per refusal <= "
        f"{worst_cpu:.0f} ms; error body <= "
        f"{error_bytes} B; /livez p99 {lv['p99_ms']:.0f} ms (max "
        f"{lv['max_ms']:.0f}); other Zenoh queries max {ot['max_ms']:.0f} ms; RSS {rss_before:.0f} -> "
        f"{rss_after:.0f} MB",
        "met": worst <= 100.0 and lv["p99_ms"] <= 50.0,
    }


def _mesh() -> dict[str, Any]:
    return {
        "type": "mesh",
        "pose": POSE,
        "vertices": [
            {"x": 0.0, "y": 0.0, "z": 0.0},
            {"x": 0.1, "y": 0.0, "z": 0.0},
            {"x": 0.0, "y": 0.1, "z": 0.0},
        ],
        "triangles": [{"vertex_indices": [0, 1, 2**63]}],
    }


def row2_vertex_index(t: Target, agent: zenoh.Session) -> dict[str, Any]:
    got = {}
    for where, body in (
        ("obstacle", {**TEMPLATE, "obstacles": [_mesh()]}),
        ("target", {**TEMPLATE, "target": _mesh()}),
    ):
        got[f"http {where}"] = str(post(t.url, "plan", compact(body))[1].status_code)
        got[f"zenoh {where}"] = zenoh_get(agent, "gmmgrasp/v1/panda/plan", compact(body))[1]
    return {
        "statuses": got,
        "now": " ".join(f"{k}: {v}" for k, v in got.items()),
        "met": set(got.values()) == {"422"},
    }


def _send_and_hold(t: Target, body: dict[str, Any]) -> socket.socket:
    data = json.dumps(body).encode()
    s = socket.create_connection(("127.0.0.1", t.port), timeout=10.0)
    s.sendall(
        b"POST /v1/robots/panda/plan HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
        + f"Content-Length: {len(data)}\r\n\r\n".encode()
        + data
    )
    return s


def _in_flight(t: Target) -> float:
    return next(
        (v for lb, v in metric_samples(t.metrics(), "gmmgrasp_pool_in_flight") if lb.get("pool") == "plan"),
        0.0,
    )


def row3_hangups(t: Target, budget: float) -> dict[str, Any]:
    def cancel_stats() -> tuple[float, float]:
        samples = metric_samples(t.metrics(), "gmmgrasp_cancel_latency_seconds_count")
        sums = metric_samples(t.metrics(), "gmmgrasp_cancel_latency_seconds_sum")
        return sum(v for _, v in samples), sum(v for _, v in sums)

    n0, s0 = cancel_stats()
    socks = [_send_and_hold(t, blocked_plan(budget)) for _ in range(6)]
    deadline = time.monotonic() + 10.0
    while _in_flight(t) < 6 and time.monotonic() < deadline:
        time.sleep(0.02)
    time.sleep(1.0)  # the running plans are in RRT-Connect
    for s in socks:
        s.close()
    closed = time.monotonic()
    while _in_flight(t) > 0 and time.monotonic() - closed < budget + 5.0:
        time.sleep(0.005)
    freed = time.monotonic() - closed
    dt, r = post(t.url, "plan", compact(PLAN))
    n1, s1 = cancel_stats()
    mean = (s1 - s0) / max(1.0, n1 - n0) * 1e3
    return {
        "abandoned": 6,
        "cancelled": n1 - n0,
        "mean_cancel_ms": mean,
        "pool_empty_after_ms": freed * 1e3,
        "next_plan_status": r.status_code,
        "next_plan_ms": dt * 1e3,
        "now": f"{n1 - n0:.0f}/6 cancelled, mean {mean:.0f} ms after the hang-up (pool empty after "
        f"{freed * 1e3:.0f} ms); the next plan: {r.status_code}",
        "met": n1 - n0 == 6 and mean <= 100.0 and r.status_code == 200,
    }


def row4_many_plans(t: Target, budget: float) -> dict[str, Any]:
    body = compact(blocked_plan(budget))
    with ThreadPoolExecutor(20) as pool:
        answers = list(pool.map(lambda _: post(t.url, "plan", body), range(20)))
    done = sorted(dt for dt, r in answers if r.status_code == 200)
    busy = sum(1 for _, r in answers if r.status_code == 503)
    other = sorted({r.status_code for _, r in answers} - {200, 503})
    return {
        "budget_s": budget,
        "accepted": len(done),
        "busy_503": busy,
        "other_statuses": other,
        "accepted_done_s": done,
        "now": f"{len(done)} accepted, finishing at "
        + ", ".join(f"{x:.1f}" for x in done)
        + f" s; {busy} x 503 at once",
        "met": bool(done) and max(done) <= budget + 0.5 and not other,
    }


def row5_wildcard_ids(t: Target, agent: zenoh.Session) -> dict[str, Any]:
    mine: queue.Queue[str] = queue.Queue()
    theirs: queue.Queue[str] = queue.Queue()
    their_id, my_id = uuid.uuid4().hex, uuid.uuid4().hex
    body = compact({"poses": [POSE]})
    with (
        zenoh_session("client", [t.endpoint]) as bystander,
        bystander.declare_subscriber(f"{RESULTS}/{their_id}", lambda s: theirs.put(str(s.key_expr))),
        agent.declare_subscriber(f"{RESULTS}/{my_id}", lambda s: mine.put(str(s.key_expr))),
    ):
        time.sleep(0.5)  # subscriptions reach the router
        for bad in ("*", "**"):
            agent.put(f"gmmgrasp/v1/panda/requests/reachability/{bad}", body)
        deadline = time.monotonic() + 5.0
        while mine.empty() and time.monotonic() < deadline:  # a good request, to know the bus works
            agent.put(f"gmmgrasp/v1/panda/requests/reachability/{my_id}", body)
            time.sleep(0.3)
        time.sleep(1.0)
    leaked = theirs.qsize()
    return {
        "bystander_received": leaked,
        "own_result_received": not mine.empty(),
        "now": f"bystander received {leaked} results; the well-formed id got its result: {not mine.empty()}",
        "met": leaked == 0 and not mine.empty(),
    }


def _chunks(total: int, size: int = 64 * 1024) -> Iterator[bytes]:
    yield b'{"poses": ['
    for _ in range(total // size + 1):
        yield b" " * size


def row6_chunked(t: Target) -> dict[str, Any]:
    got = {
        op: post(t.url, op, _chunks(9 * 1024 * 1024))[1].status_code
        for op in ("reachability", "grasps", "ik", "plan", "motion")
    }
    return {
        "statuses": got,
        "now": " ".join(f"{k} {v}" for k, v in got.items()),
        "met": set(got.values()) == {413},
    }


def row7_gone_mid_body(t: Target) -> dict[str, Any]:
    log_errors = t.service.proc.log().count("ERROR")
    for op in ("reachability", "ik", "plan"):
        s = socket.create_connection(("127.0.0.1", t.port), timeout=10.0)
        s.sendall(
            f"POST /v1/robots/panda/{op} HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n".encode()
            + b'Content-Length: 1000\r\n\r\n{"pose": {'
        )
        time.sleep(0.2)
        s.close()
    time.sleep(0.5)
    statuses = sorted(
        {
            lb["status"]
            for lb, v in metric_samples(t.metrics(), "gmmgrasp_http_requests_total")
            if v > 0 and lb["route"] in {"query_reachability", "solve_ik", "plan_grasp"}
        }
    )
    new_errors = t.service.proc.log().count("ERROR") - log_errors
    return {
        "statuses_of_those_routes": statuses,
        "log_errors": new_errors,
        "now": f"counted as {', '.join(statuses)} on those routes; {new_errors} ERROR lines",
        "met": "500" not in statuses and new_errors == 0,
    }


def row8_obstacle_count(t: Target) -> dict[str, Any]:
    far = {"position": {"x": 3.0, "y": 3.0, "z": 0.0}, "orientation": {"x": 0, "y": 0, "z": 0, "w": 1}}
    sphere = {"type": "sphere", "pose": far, "radius": 0.01}
    got = {}
    for n in (256, 257):
        body = {**TEMPLATE, "sampler": "uniform", "obstacles": [sphere] * n, "options": {"time_budget": 1.0}}
        got[n] = post(t.url, "plan", compact(body))[1].status_code
    return {
        "statuses": got,
        "now": f"256 + template: {got[256]}; 257 + template: {got[257]}",
        "met": got[256] == 200 and got[257] == 413,
    }


def _readyz(t: Target) -> tuple[int, bool | None]:
    try:
        r = HTTP.get(f"{t.url}/readyz", timeout=2.0)
        return r.status_code, r.json().get("checks", {}).get("bus_up")
    except (httpx.TransportError, ValueError):
        return 0, None


def _until(predicate: Callable[[], bool], timeout: float) -> float | None:
    t0 = time.monotonic()
    while time.monotonic() - t0 < timeout:
        if predicate():
            return time.monotonic() - t0
        time.sleep(0.02)
    return None


def _s(seconds: float | None) -> str:
    return "never" if seconds is None else f"{seconds:.2f} s"


def row9_router_down(t: Target, agent: zenoh.Session) -> dict[str, Any]:
    t.router.popen.kill()
    t.router.popen.wait(timeout=10.0)
    noticed = _until(lambda: _readyz(t)[0] == 503, 20.0)
    status, bus_up = _readyz(t)
    t.router = start_router(t.endpoint, t.logs)

    def answered() -> bool:
        return any(r.ok is not None for r in agent.get("gmmgrasp/v1/panda/info", timeout=0.5))

    back = _until(answered, 30.0)
    ready = _until(lambda: _readyz(t)[0] == 200, 30.0)
    return {
        "readyz_router_down": status,
        "bus_up": bus_up,
        "noticed_s": noticed,
        "queries_again_after_s": back,
        "ready_again_after_s": ready,
        "now": f"{status}, bus_up: {str(bus_up).lower()} ({_s(noticed)} after the router died); router "
        f"back: queries answered after {_s(back)}, ready after {_s(ready)}",
        "met": status == 503 and bus_up is False and back is not None,
    }


def _closed_after(s: socket.socket, limit: float, trickle: bytes = b"") -> tuple[float, bytes]:
    t0, got, i = time.monotonic(), b"", 0
    s.settimeout(0.2)
    while time.monotonic() - t0 < limit:
        if i < len(trickle):
            try:
                s.sendall(trickle[i : i + 1])
            except OSError:
                break
            i += 1
        try:
            chunk = s.recv(65536)
        except TimeoutError:
            time.sleep(0.8 if trickle else 0.0)  # about a byte a second
            continue
        except OSError:
            break
        if not chunk:
            break
        got += chunk
    return time.monotonic() - t0, got


def row10_slow_clients(t: Target) -> dict[str, Any]:
    header_deadline = float(t.env.get("GMMGRASP_HTTP_HEADER_TIMEOUT", 10.0))

    def conn() -> socket.socket:
        return socket.create_connection(("127.0.0.1", t.port), timeout=10.0)

    def idle() -> tuple[float, bytes]:
        return _closed_after(conn(), 60.0)

    def headers() -> tuple[float, bytes]:
        return _closed_after(conn(), 60.0, b"GET /livez HTTP/1.1\r\nHost: x\r\nX-Slow: " + b"a" * 100)

    def body() -> tuple[float, bytes]:
        s = conn()
        s.sendall(
            b"POST /v1/robots/panda/ik HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
            b"Content-Length: 100\r\n\r\n"
        )
        return _closed_after(s, 60.0, b'{"pose": ' + b" " * 90)

    with ThreadPoolExecutor(3) as pool:
        f_idle, f_head, f_body = pool.submit(idle), pool.submit(headers), pool.submit(body)
        (t_idle, _), (t_head, _), (t_body, got) = f_idle.result(), f_head.result(), f_body.result()
    body_status = got.split(b" ", 2)[1].decode() if got.startswith(b"HTTP/1.1") else "none"
    limit = int(t.env.get("GMMGRASP_HTTP_MAX_CONNECTIONS", 256))
    held = [conn() for _ in range(limit)]
    try:
        time.sleep(0.2)
        over = httpx.get(f"{t.url}/livez", timeout=10.0).status_code
    finally:
        for s in held:
            s.close()
    again = _until(lambda: httpx.get(f"{t.url}/livez", timeout=10.0).status_code == 200, 10.0)
    return {
        "idle_closed_after_s": t_idle,
        "trickled_headers_closed_after_s": t_head,
        "trickled_body_status": body_status,
        "trickled_body_after_s": t_body,
        "request_beyond_connection_limit": over,
        "served_again_after_s": again,
        "now": f"idle closed after {t_idle:.1f} s, trickled headers after {t_head:.1f} s, trickled body "
        f"{body_status} after {t_body:.1f} s; connection {limit + 1}: {over}",
        "met": max(t_idle, t_head) < header_deadline + 5.0 and body_status == "408" and over == 503,
    }


def _raw(t: Target, request: bytes) -> tuple[str, dict[str, str], bytes]:
    with socket.create_connection(("127.0.0.1", t.port), timeout=10.0) as s:
        s.sendall(request)
        _, got = _closed_after(s, 5.0)
    head, _, body = got.partition(b"\r\n\r\n")
    lines = head.decode(errors="replace").split("\r\n")
    headers = {k.strip().lower(): v.strip() for k, _, v in (ln.partition(":") for ln in lines[1:])}
    return (lines[0].split(" ")[1] if " " in lines[0] else "none"), headers, body


def row11_malformed(t: Target) -> dict[str, Any]:
    cases = {
        "malformed": b"NOT HTTP AT ALL\r\n\r\n",
        "bad header": b"GET /livez HTTP/1.1\r\nHost x\r\n\r\n",
        "404": b"GET /nope HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n",
        "405": b"GET /v1/robots/panda/ik HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n",
    }
    got = {}
    for name, request in cases.items():
        status, headers, body = _raw(t, request)
        try:
            problem = json.loads(body)
            useful = bool(problem.get("detail")) and problem.get("detail") != problem.get("title")
        except ValueError:
            useful = False
        got[name] = {
            "status": status,
            "content_type": headers.get("content-type", ""),
            "useful_detail": useful,
        }
    ok = all(g["content_type"] == PROBLEM and g["useful_detail"] for g in got.values())
    return {
        "cases": got,
        "met": ok,
        "now": "; ".join(
            f"{k}: {g['status']} {g['content_type'] or 'no body'}"
            f"{'' if g['useful_detail'] else ' (detail = title)'}"
            for k, g in got.items()
        ),
    }


def row12_trailing_slash(t: Target) -> dict[str, Any]:
    status, headers, _ = _raw(
        t, b"GET /v1/robots/ HTTP/1.1\r\nHost: attacker.example\r\nConnection: close\r\n\r\n"
    )
    location = headers.get("location")
    return {
        "status": status,
        "location": location,
        "now": f"{status}, " + (f"Location: {location}" if location else "no Location"),
        "met": location is None and not status.startswith("3"),
    }


def fault_sigkill(t: Target) -> dict[str, Any]:
    stop = threading.Event()
    statuses: list[int] = []

    def load() -> None:
        body = compact({"poses": [POSE] * 20})
        while not stop.is_set():
            try:
                statuses.append(
                    HTTP.post(
                        f"{t.url}/v1/robots/panda/reachability", content=body, headers=JSON, timeout=30.0
                    ).status_code
                )
            except httpx.TransportError:
                statuses.append(0)
                stop.wait(0.05)

    threads = [threading.Thread(target=load, daemon=True) for _ in range(4)]
    for th in threads:
        th.start()
    time.sleep(1.0)
    t.service.proc.popen.kill()
    t0 = time.monotonic()
    t.service.proc.popen.wait(timeout=10.0)
    t.service = t.start()
    to_ready = time.monotonic() - t0
    time.sleep(1.0)
    stop.set()
    for th in threads:
        th.join(timeout=60.0)
    counts = {str(k): statuses.count(k) for k in sorted(set(statuses))}
    return {
        "restart_to_ready_s": to_ready,
        "client_statuses": counts,
        "now": f"SIGKILL under 4 clients: ready again {to_ready:.1f} s after the kill (start-up incl. "
        f"warm-up); clients saw {counts} (0: refused/reset)",
        "met": set(counts) <= {"0", "200", "503"},
    }


# ------------------------------------------------------------------------------------------ main

ROWS: list[tuple[str, str, str, str]] = [
    (
        "1",
        "body of many tiny invalid elements",
        "422 after 22-49 s, /livez blocked 48 s, 85 MB error body",
        "<= 100 ms, capped list, /livez unaffected",
    ),
    ("2", "mesh vertex_indices >= 2^63", "500 internal-error", "422"),
    ("3", "plan clients that hang up", "full budget; 503 for 10-30 s after 6", "cancelled within 100 ms"),
    (
        "4",
        "20 concurrent plans",
        "6 accepted, finishing at 10, 10, 20, 20, 30, 30 s",
        "budget bounds the call",
    ),
    ("5", "pub/sub request id * or **", "bystander got another client's result", "literal ids, validated"),
    ("6", "oversized chunked body", "422 not valid JSON", "413"),
    ("7", "client gone mid-body", "ERROR + 2 tracebacks, status 500", "quiet, not a 500"),
    ("8", "256 obstacles + object template", "413 got 257", "bound counts what was sent"),
    ("9", "/readyz, client mode, router down", "200, bus_up: true", "not ready"),
    ("10", "idle and trickling connections", "never closed", "timeouts, connection limit"),
    ("11", "malformed HTTP, 404/405", "text/plain, detail = title", "problem+json, useful detail"),
    ("12", "trailing slash", "307 Location from Host", "no redirect"),
    ("F1", "SIGKILL under load, restart", "-", "ready again, no 5xx"),
]


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument(
        "--plan-budget",
        type=float,
        default=None,
        help="time budget of rows 3 and 4's plans [s] (10; --quick: 2)",
    )
    ap.add_argument(
        "--quick",
        action="store_true",
        help="about a minute: floods twice, 2 s plans, 1 s / 2 s slow-client deadlines, no SIGKILL row",
    )
    ap.add_argument(
        "--rows",
        default=None,
        help="comma-separated rows to run (e.g. 1 or 1,F1; default: all); a partial run writes its JSON "
        "next to --json as abuse_rows_<rows>.json unless --json is given",
    )
    ap.add_argument("--json", type=Path, default=None)
    args = ap.parse_args(argv)
    chosen = None if args.rows is None else {r.strip() for r in args.rows.split(",") if r.strip()}
    if chosen is not None and not chosen <= {key for key, *_ in ROWS}:
        ap.error(f"--rows: unknown rows {sorted(chosen - {key for key, *_ in ROWS})}")
    if args.json is None:
        suffix = "" if chosen is None else "_rows_" + "_".join(sorted(chosen))
        args.json = default_json_path("abuse" + suffix)
    budget = args.plan_budget or (2.0 if args.quick else 10.0)
    info = machine_info()
    results: dict[str, Any] = {}
    with tempfile.TemporaryDirectory(prefix="gmmgrasp-abuse-") as tmp:
        t = Target(Path(tmp), QUICK_ENV if args.quick else {})
        try:
            with zenoh_session("client", [t.endpoint]) as agent:
                wait_for_queryable(agent, "gmmgrasp/v1/panda/info")
                steps: list[tuple[str, Callable[[], dict[str, Any]]]] = [
                    ("1", lambda: row1_floods(t, agent, 2 if args.quick else 5)),
                    ("2", lambda: row2_vertex_index(t, agent)),
                    ("3", lambda: row3_hangups(t, budget)),
                    ("4", lambda: row4_many_plans(t, budget)),
                    ("5", lambda: row5_wildcard_ids(t, agent)),
                    ("6", lambda: row6_chunked(t)),
                    ("7", lambda: row7_gone_mid_body(t)),
                    ("8", lambda: row8_obstacle_count(t)),
                    ("10", lambda: row10_slow_clients(t)),
                    ("11", lambda: row11_malformed(t)),
                    ("12", lambda: row12_trailing_slash(t)),
                    ("9", lambda: row9_router_down(t, agent)),
                ]
                for key, step in steps:
                    if chosen is not None and key not in chosen:
                        continue
                    t0 = time.monotonic()
                    results[key] = step()
                    print(f"row {key:>2} ({time.monotonic() - t0:5.1f} s): {results[key]['now']}", flush=True)
                errors_before_kill = server_errors(t.metrics())
                if chosen is not None and "F1" not in chosen:
                    pass
                elif args.quick:
                    results["F1"] = {"now": "not run (--quick)", "met": None}
                else:
                    results["F1"] = fault_sigkill(t)
                if "F1" in results:
                    print(f"row F1: {results['F1']['now']}", flush=True)
                errors_after = server_errors(t.metrics())
            tracebacks = t.service.proc.log().count("Traceback")
        finally:
            t.close()
    table = [
        [
            key,
            what,
            seen,
            must,
            {True: "yes", False: "NO", None: "-"}[results[key]["met"]],
            results[key]["now"],
        ]
        for key, what, seen, must in ROWS
        if key in results
    ]
    print_table(["#", "what", "seen (issue)", "must be", "met", "now"], table, "issue #13, measured now")
    server = {**errors_before_kill, **{f"after restart: {k}": v for k, v in errors_after.items()}}
    print(
        f"\nHTTP answers >= 500 other than 503 (service metrics): {server or 'none'}; tracebacks in the "
        f"log of the last process: {tracebacks}"
    )
    out = {
        "benchmark": "abuse",
        "plan_budget_s": budget,
        "quick": args.quick,
        "settings": t.env,
        "machine": info,
        "loadavg_end": [round(x, 2) for x in os.getloadavg()],
        "rows": {
            key: {"what": what, "seen": seen, "must_be": must, **results[key]}
            for key, what, seen, must in ROWS
            if key in results
        },
        "server_errors": server,
    }
    print(f"wrote {write_json(args.json, out)}")
    return 0 if all(r["met"] is not False for r in results.values()) and not server else 1


if __name__ == "__main__":
    sys.exit(main())
