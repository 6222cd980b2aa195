"""The local two-replica deployment (scripts/local_deploy.py): Zenoh through the router, HTTP per replica.

What compose runs, minus Docker: a Zenoh router process on the compose router's config and two
``gmmgrasp serve`` replicas configured by environment only (Zenoh clients of the router, no listen
endpoint), on the shipped tables. A test-side Zenoh session that knows only the router gets answers
from both replicas, told apart by the replier's Zenoh id; HTTP reaches each replica; the ``test``
subcommand runs the ``tests`` image's command against both; ``up`` stops everything on a signal.
"""

from __future__ import annotations

import contextlib
import json
import os
import queue
import re
import signal
import socket
import subprocess
import sys
import threading
import time
from collections.abc import Iterator
from pathlib import Path
from types import ModuleType
from typing import Any

import httpx
import pytest
import zenoh

from gmmgrasp.schemas import ReachabilityResponse, RobotList, TableStatus

from .conftest import SCRIPT, load_local_deploy

pytestmark = [pytest.mark.integration, pytest.mark.slow]

ROOT = Path(__file__).resolve().parents[2]
TIMEOUT = 10.0  # [s] every get, request and wait below is bounded
DOWN = {"x": 1.0, "y": 0.0, "z": 0.0, "w": 0.0}  # TCP z axis pointing down, quaternion (x, y, z, w)
REACHABILITY = {
    "poses": [{"position": {"x": 0.45, "y": y, "z": 0.3}, "orientation": DOWN} for y in (-0.1, 0.0, 0.1)]
    + [{"position": {"x": 3.0, "y": 0.0, "z": 0.3}, "orientation": DOWN}]  # 3 m out: outside the workspace
}


@pytest.fixture(scope="module")
def local_deploy() -> ModuleType:
    return load_local_deploy()


@pytest.fixture(scope="module")
def local(local_deploy: ModuleType, tmp_path_factory: pytest.TempPathFactory) -> Iterator[Any]:
    deployment = local_deploy.start_deployment(replicas=2, log_dir=tmp_path_factory.mktemp("local-deploy"))
    try:
        yield deployment
    finally:
        deployment.stop()
    for proc in [deployment.router, *(r.proc for r in deployment.replicas)]:
        assert not proc.alive(), f"{proc.name} survived teardown"


@pytest.fixture(scope="module")
def router_session(local: Any) -> Iterator[zenoh.Session]:
    """A Zenoh client whose only endpoint is the router: every answer it gets came through the router."""
    from gmmgrasp.testing import wait_for_queryable, zenoh_session

    with zenoh_session("client", [local.router_endpoint]) as session:
        wait_for_queryable(session, "gmmgrasp/v1/robots")
        yield session


def _replica_zids(local: Any) -> dict[str, str]:
    """Replica name -> its Zenoh id, as ``gmmgrasp serve`` logs it at start-up."""
    zids = {}
    for replica in local.replicas:
        m = re.search(r"and zenoh client ([0-9a-f]+)", replica.proc.log())
        assert m, f"{replica.name} did not log its zenoh id:\n{replica.proc.log()}"
        zids[replica.name] = m.group(1)
    return zids


def _counter(url: str, name: str, *labels: str) -> float:
    """Sum of the Prometheus samples ``name{...}`` at ``url``/metrics whose labels include all ``labels``."""
    text = httpx.get(f"{url}/metrics", timeout=TIMEOUT).text
    total = 0.0
    for m in re.finditer(rf"^{name}\{{([^}}]*)\}} (\S+)$", text, re.MULTILINE):
        if all(label in m.group(1) for label in labels):
            total += float(m.group(2))
    return total


def _replies_from_all(
    session: zenoh.Session, key: str, payload: object | None, want: int
) -> list[zenoh.Reply]:
    """Ask every matching queryable (target ALL, no consolidation) until ``want`` distinct repliers answered.

    Declarations reach a new client asynchronously, hence the bounded retry.
    """
    body = None if payload is None else json.dumps(payload)
    deadline = time.monotonic() + TIMEOUT
    replies: list[zenoh.Reply] = []
    while time.monotonic() < deadline:
        replies = list(
            session.get(
                key,
                payload=body,
                target=zenoh.QueryTarget.ALL,
                consolidation=zenoh.ConsolidationMode.NONE,
                timeout=TIMEOUT,
            )
        )
        if len({str(r.replier_id.zid) for r in replies if r.replier_id is not None}) >= want:
            break
        time.sleep(0.1)
    return replies


def _ok(reply: zenoh.Reply) -> bytes:
    assert reply.ok is not None, reply.err.payload.to_string() if reply.err else "no reply"
    return reply.ok.payload.to_bytes()


def _replier(reply: zenoh.Reply) -> str:
    assert reply.replier_id is not None, "the reply names no replier"
    return str(reply.replier_id.zid)


def _get_one(session: zenoh.Session, key: str, payload: object) -> list[zenoh.Reply]:
    """A plain get, as a robot sends it (default target and consolidation)."""
    return list(session.get(key, payload=json.dumps(payload), timeout=TIMEOUT))


def test_zenoh_queries_are_answered_by_both_replicas_through_the_router(
    local: Any, router_session: zenoh.Session
) -> None:
    zids = set(_replica_zids(local).values())
    assert len(zids) == 2
    # robots: both replicas answer, with the same list
    replies = _replies_from_all(router_session, "gmmgrasp/v1/robots", None, want=2)
    assert {_replier(r) for r in replies} == zids
    for reply in replies:
        assert "panda" in [r.name for r in RobotList.model_validate_json(_ok(reply)).robots]
    # reachability: both replicas answer, with the same numbers (the same shipped table)
    replies = _replies_from_all(router_session, "gmmgrasp/v1/panda/reachability", REACHABILITY, want=2)
    assert {_replier(r) for r in replies} == zids
    answers = [ReachabilityResponse.model_validate_json(_ok(r)) for r in replies]
    for answer in answers:
        assert len(answer.probability) == 4 and all(0.0 <= p <= 1.0 for p in answer.probability)
        assert answer.in_workspace[-1] is False and answer.probability[-1] == 0.0
        assert max(answer.probability[:3]) > 0.5  # in front of the robot, gripper down: reachable
    assert answers[0] == answers[1]
    for replica in local.replicas:  # an oracle independent of replier ids: each replica counted a query
        queries = _counter(
            replica.url, "gmmgrasp_zenoh_requests_total", 'op="reachability"', 'transport="query"'
        )
        assert queries >= 1, replica.name
    # a plain get (what a robot sends) gets exactly one answer, from one of the two
    single = _get_one(router_session, "gmmgrasp/v1/panda/reachability", REACHABILITY)
    assert len(single) == 1 and ReachabilityResponse.model_validate_json(_ok(single[0])) == answers[0]
    assert _replier(single[0]) in zids
    # the bus identifies itself by the same ids in its liveliness tokens and table status
    live = router_session.liveliness().get("gmmgrasp/v1/services/*", timeout=TIMEOUT)
    tokens = {str(r.ok.key_expr) for r in live if r.ok is not None}
    assert tokens == {f"gmmgrasp/v1/services/{z}" for z in zids}
    status = _replies_from_all(router_session, "gmmgrasp/v1/panda/table", None, want=2)
    assert {TableStatus.model_validate_json(_ok(r)).service_id for r in status} == zids


def test_http_reaches_each_replica(local: Any, router_session: zenoh.Session) -> None:
    replies = _get_one(router_session, "gmmgrasp/v1/panda/reachability", REACHABILITY)
    over_zenoh = ReachabilityResponse.model_validate_json(_ok(replies[0]))
    ports = set()
    for replica in local.replicas:
        ready = httpx.get(f"{replica.url}/readyz", timeout=TIMEOUT)
        assert ready.status_code == 200, ready.text
        assert ready.json()["checks"] == {"robots_loaded": True, "tables_loaded": True, "bus_up": True}
        r = httpx.post(f"{replica.url}/v1/robots/panda/reachability", json=REACHABILITY, timeout=TIMEOUT)
        assert r.status_code == 200, r.text
        assert ReachabilityResponse.model_validate(r.json()) == over_zenoh
        # counted by this replica's own metrics: the request really went there
        assert _counter(replica.url, "gmmgrasp_http_requests_total", 'route="query_reachability"') >= 1
        ports.add(replica.url.rsplit(":", 1)[1])
    assert len(ports) == 2


def test_the_documented_robot_snippet_works(local: Any) -> None:
    """docs/DEPLOYING.md's zenoh config and zenoh-python snippet, pointed at this router, get an answer."""
    doc = (ROOT / "docs" / "DEPLOYING.md").read_text()
    conf = re.findall(r"```json5\n(.*?)```", doc, re.DOTALL)[0]
    parsed = zenoh.Config.from_json5(conf.replace("<docker host>", "127.0.0.1"))
    assert json.loads(parsed.get_json("mode")) == "client"
    snippet = re.findall(r"```python\n(.*?)```", doc, re.DOTALL)[0]
    # compose's router is TLS with users; this local one is the open router (the snippet's tcp/ branch)
    assert snippet.count('"tls/<docker host>:7447"') == 1
    code = snippet.replace('"tls/<docker host>:7447"', json.dumps(local.router_endpoint))
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    probabilities = json.loads(proc.stdout.strip())
    assert len(probabilities) == 1 and 0.0 <= probabilities[0] <= 1.0


def test_container_healthcheck_script_against_a_replica(local: Any, local_deploy: ModuleType) -> None:
    script = ROOT / "docker" / "service_health.py"

    def health(port: str) -> int:
        env = {**os.environ, "GMMGRASP_PORT": port}
        return subprocess.run(
            [sys.executable, str(script)], env=env, capture_output=True, timeout=30
        ).returncode

    assert health(local.replicas[0].url.rsplit(":", 1)[1]) == 0
    assert health(str(local_deploy.free_port())) == 1  # nothing listens there


def test_warm_cache_step_runs_on_the_shipped_tables() -> None:
    """The image build's numba warm-up (docker/warm_cache.py) works against today's code and tables."""
    env = {k: v for k, v in os.environ.items() if not k.startswith("GMMGRASP_")}
    env["GMMGRASP_TABLES_DIR"] = str(ROOT / "tables")
    proc = subprocess.run(
        [sys.executable, str(ROOT / "docker" / "warm_cache.py")],
        env=env,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert proc.returncode == 0, proc.stdout + proc.stderr
    served = re.search(r"numba kernels cached for (.*) in ", proc.stdout)
    assert served, proc.stdout
    assert set(served.group(1).split(", ")) == {p.stem for p in (ROOT / "tables").glob("*.npz")}


def test_a_failing_run_is_reported(local: Any, local_deploy: ModuleType) -> None:
    """Runs that fail (here: pytest collects nothing, exit 5) come back as non-zero codes, one per replica."""
    codes = local_deploy.run_tests(local, ["-k", "no_test_is_named_like_this"], timeout=120)
    assert codes == [5, 5]


def test_the_test_subcommand_passes_end_to_end(tmp_path: Path) -> None:
    """``local_deploy.py test``: the tests image's command once per replica, fast subset (``-k "not slow"``).

    The full command (with the slow table-build and fuzz tests) takes minutes per replica on a shared
    two-core machine; docs/DEPLOYING.md gives the measured time.
    """
    t0 = time.monotonic()
    proc = subprocess.run(
        [sys.executable, str(SCRIPT), "test", "--log-dir", str(tmp_path), "--", "-k", "not slow"],
        capture_output=True,
        text=True,
        timeout=600,
        cwd=ROOT,
    )
    out = proc.stdout + proc.stderr
    assert proc.returncode == 0, out
    runs = re.findall(r"== (gmmgrasp-\d): exit (\d+)", out)
    assert runs == [("gmmgrasp-1", "0"), ("gmmgrasp-2", "0")], out
    # the interpreter is this one (python or python3, by path); the rest is the Dockerfile ENTRYPOINT
    ignores = r"( --(?:ignore|deselect)=tests/integration/\S+)*"
    command = rf" -m pytest -q tests/integration -m integration{ignores} -k not slow"
    assert len(re.findall(command, out)) == 2, out
    assert len(re.findall(r"\d+ passed", out)) == 2
    assert time.monotonic() - t0 < 600


class _Lines:
    """A process's stdout, read by a thread (select() on a buffered text stream misses buffered lines)."""

    def __init__(self, proc: subprocess.Popen[str]) -> None:
        assert proc.stdout is not None
        self._stdout = proc.stdout
        self._queue: queue.Queue[str] = queue.Queue()
        self._eof = False
        threading.Thread(target=self._pump, daemon=True).start()

    def _pump(self) -> None:
        for line in self._stdout:
            self._queue.put(line)
        self._queue.put("")  # EOF

    def until(self, pattern: str, timeout: float) -> str:
        """Lines until one matches ``pattern``, EOF, or ``timeout`` [s] passes."""
        text = ""
        deadline = time.monotonic() + timeout
        while not self._eof and not re.search(pattern, text) and (left := deadline - time.monotonic()) > 0:
            try:
                line = self._queue.get(timeout=left)
            except queue.Empty:
                break
            self._eof = not line
            text += line
        return text


def _port_open(port: int) -> bool:
    with socket.socket() as s:
        s.settimeout(1.0)
        return s.connect_ex(("127.0.0.1", port)) == 0


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM], ids=["ctrl-c", "sigterm"])
def test_up_stops_everything_on_a_signal(tmp_path: Path, sig: signal.Signals) -> None:
    proc = subprocess.Popen(
        [sys.executable, str(SCRIPT), "up", "--log-dir", str(tmp_path)],
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
        cwd=ROOT,
        start_new_session=True,  # our signal goes to the script only, as a terminal's Ctrl-C would
    )
    out = ""
    lines = _Lines(proc)
    try:
        out = lines.until(r"# logs:", timeout=120)
        router = re.search(r"GMMGRASP_ZENOH_CONNECT=tcp/127\.0\.0\.1:(\d+)", out)
        urls = re.findall(r"GMMGRASP_URL=(http://127\.0\.0\.1:(\d+))", out)
        assert router and len(urls) == 2, out
        for url, _port in urls:
            assert httpx.get(f"{url}/readyz", timeout=TIMEOUT).status_code == 200
        proc.send_signal(sig)
        proc.wait(timeout=60)
        rest = lines.until(r"# stopped", timeout=10)
        assert proc.returncode == 0, out + rest
        assert "# stopped" in rest
        ports = [int(router.group(1))] + [int(p) for _url, p in urls]
        assert not any(_port_open(p) for p in ports), "a process of the deployment still listens"
    finally:  # whatever happened, leave nothing behind: the script, then the groups it reported
        groups = [proc.pid] + [int(g) for g in re.findall(r"=(\d+)(?:\s|$)", _groups_line(out))]
        for pgid in groups:
            with contextlib.suppress(ProcessLookupError, PermissionError):
                os.killpg(pgid, signal.SIGKILL)
        with contextlib.suppress(subprocess.TimeoutExpired):
            proc.wait(timeout=30)


def _groups_line(out: str) -> str:
    m = re.search(r"^# process groups: (.*)$", out, re.MULTILINE)
    return m.group(1) if m else ""
