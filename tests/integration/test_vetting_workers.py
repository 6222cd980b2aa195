"""The body-vetting processes (``vetting.py``) die with the service: a SIGKILLed ``gmmgrasp serve`` leaves
no forkserver, decode worker or resource tracker behind (issue #13: ~50 orphans with PPID 1 had piled up
from test runs before the workers watched the service's pid).

Real processes: ``gmmgrasp serve`` on a free loopback port, its vetting processes started by a large
body, found as the service's descendants in ``/proc``; every wait is bounded.
"""

from __future__ import annotations

import json
import os
import signal
import sys
import time
from collections.abc import Iterator
from pathlib import Path

import httpx
import pytest
from service_harness import Service, free_port, start_service

from gmmgrasp.jobs.tiny import build_small_table

pytestmark = [
    pytest.mark.integration,
    pytest.mark.skipif(not sys.platform.startswith("linux"), reason="reads the process tree from /proc"),
    pytest.mark.skipif(bool(os.environ.get("GMMGRASP_URL")), reason="kills a local service it starts"),
]

#: [s] from the SIGKILL until every vetting process is gone (they exit at once; a loaded CI machine)
GONE_WITHIN = 10.0
POSE = {"position": {"x": 0.4, "y": 0.0, "z": 0.3}, "orientation": {"x": 1, "y": 0, "z": 0, "w": 0}}


def _stat(pid: int) -> tuple[str, int, int] | None:
    """(state, ppid, start time in clock ticks) of ``pid``, or None if it is gone."""
    try:
        text = Path(f"/proc/{pid}/stat").read_text()
    except OSError:
        return None
    fields = text.rpartition(")")[2].split()
    return fields[0], int(fields[1]), int(fields[19])


def descendants(root: int) -> dict[int, int]:
    """Every process below ``root`` in the process tree: pid -> its start time (to tell a reused pid)."""
    children: dict[int, list[tuple[int, int]]] = {}
    for entry in os.listdir("/proc"):
        if entry.isdigit() and (st := _stat(int(entry))) is not None:
            children.setdefault(st[1], []).append((int(entry), st[2]))
    found: dict[int, int] = {}
    todo = [root]
    while todo:
        for pid, started in children.get(todo.pop(), []):
            found[pid] = started
            todo.append(pid)
    return found


def running(pid: int, started: int) -> bool:
    """``pid`` is still the process that started at ``started`` and not a zombie."""
    st = _stat(pid)
    return st is not None and st[2] == started and st[0] != "Z"


def cmdline(pid: int) -> str:
    try:
        return Path(f"/proc/{pid}/cmdline").read_bytes().replace(b"\0", b" ").decode(errors="replace")
    except OSError:
        return ""


@pytest.fixture()
def service(tmp_path: Path) -> Iterator[Service]:
    tables, logs = tmp_path / "tables", tmp_path / "logs"
    tables.mkdir()
    logs.mkdir()
    build_small_table(tables, "panda")
    svc = start_service(
        "service-vetting", tables, logs, zenoh_mode="peer", listen=[f"tcp/127.0.0.1:{free_port()}"]
    )
    try:
        yield svc
    finally:
        svc.proc.stop()


def test_sigkill_of_the_service_leaves_no_vetting_process(service: Service) -> None:
    pid = service.proc.popen.pid
    body = json.dumps({"poses": [POSE] * 400}).encode()  # over the inline size: vetted in a worker
    r = httpx.post(
        f"{service.url}/v1/robots/panda/reachability",
        content=body,
        headers={"content-type": "application/json"},
        timeout=60.0,
    )
    assert r.status_code == 200, r.text[:300]
    tree = descendants(pid)
    vetting = {p: s for p, s in tree.items() if "multiprocessing" in cmdline(p)}
    workers = [p for p in vetting if "forkserver" in cmdline(p) and _stat(p) is not None]
    # the forkserver and the decode worker it forked (both run the forkserver's command line)
    assert len(workers) >= 2, {p: cmdline(p)[:100] for p in tree}

    os.kill(pid, signal.SIGKILL)
    service.proc.popen.wait(timeout=10.0)
    killed = time.monotonic()
    while time.monotonic() - killed < GONE_WITHIN and any(running(p, s) for p, s in vetting.items()):
        time.sleep(0.05)
    left = {p: cmdline(p)[:100] for p, s in vetting.items() if running(p, s)}
    for p in left:  # do not leave them to the next test run
        os.kill(p, signal.SIGKILL)
    assert not left, f"alive {GONE_WITHIN} s after the service's SIGKILL: {left}"
    print(f"{len(vetting)} vetting processes gone {time.monotonic() - killed:.2f} s after the SIGKILL")
