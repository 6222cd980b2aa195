"""Live processes for tests, benches and scripts: free ports, ``gmmgrasp serve`` waited on ``/readyz``.

One copy of the loopback helpers (the tests, ``bench/`` and ``scripts/`` import them from here; no
``sys.path`` edits). Everything binds to 127.0.0.1, every wait has a deadline, and ``Proc.stop`` kills
what it started (SIGTERM, then SIGKILL). Standard library and ``zenoh`` only (both are serving
dependencies), so importing it loads nothing of the service.

``python -m gmmgrasp.testing ENDPOINT [CONFIG.json5 [KEY=JSON5 ...]]`` runs a Zenoh router (zenoh-python
in router mode): a plain router listening on ENDPOINT, or the router of a zenohd config file
(``docker/zenoh-router.secure.json5``) with ``KEY=JSON5`` values replaced (certificate and credential
paths). It prints "ready" once listening and exits on SIGTERM, SIGINT or when its stdin closes (so a
crashed test run cannot leave it behind).
"""

from __future__ import annotations

import json
import os
import re
import signal
import socket
import subprocess
import sys
import threading
import time
import urllib.error
import urllib.request
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import zenoh

#: [s] a cold start compiles numba kernels (cached afterwards)
START_TIMEOUT = 90.0


def free_port() -> int:
    """A TCP port on 127.0.0.1 that nothing listens on right now."""
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


@dataclass
class Proc:
    """A child process with its log file; ``stop()`` is idempotent."""

    name: str
    popen: subprocess.Popen[bytes]
    log_path: Path

    def log(self) -> str:
        return self.log_path.read_text(errors="replace") if self.log_path.exists() else ""

    def alive(self) -> bool:
        return self.popen.poll() is None

    def stop(self, timeout: float = 10.0) -> None:
        if self.popen.poll() is not None:
            return
        self.popen.send_signal(signal.SIGTERM)
        try:
            self.popen.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            self.popen.kill()
            self.popen.wait(timeout=timeout)


def spawn(
    name: str, cmd: Sequence[str], log_dir: Path, env: dict[str, str] | None = None, cwd: Path | None = None
) -> Proc:
    """Start ``cmd`` with stdout and stderr in ``log_dir/<name>.log`` and a stdin pipe (a child that
    watches its stdin exits when this process dies)."""
    log_path = log_dir / f"{name}.log"
    log = log_path.open("wb")
    full_env = {**os.environ, **(env or {})}
    full_env.setdefault("PYTHONUNBUFFERED", "1")
    popen = subprocess.Popen(
        list(cmd), stdin=subprocess.PIPE, stdout=log, stderr=subprocess.STDOUT, env=full_env, cwd=cwd
    )
    log.close()
    return Proc(name=name, popen=popen, log_path=log_path)


def start_router(
    endpoint: str, log_dir: Path, config: Path | None = None, overrides: Mapping[str, object] | None = None
) -> Proc:
    """A Zenoh router in its own process (see the module docstring), listening on ``endpoint``; with
    ``config``, that zenohd JSON5 file with ``overrides`` (config key -> JSON value) applied."""
    cmd = [sys.executable, "-m", "gmmgrasp.testing", endpoint]
    if config is not None:
        cmd += [str(config), *(f"{k}={json.dumps(v)}" for k, v in (overrides or {}).items())]
    proc = spawn("zenoh-router", cmd, log_dir)
    deadline = time.monotonic() + 30.0
    while time.monotonic() < deadline:
        if "ready" in proc.log():
            return proc
        if not proc.alive():
            raise RuntimeError(f"zenoh router exited:\n{proc.log()}")
        time.sleep(0.05)
    proc.stop()
    raise RuntimeError(f"zenoh router not ready after 30 s:\n{proc.log()}")


def serve_command(
    port: int,
    tables_dir: Path,
    zenoh_mode: str,
    listen: Sequence[str] = (),
    connect: Sequence[str] = (),
    *,
    shipped_tables: bool = False,
    robots: Sequence[str] = (),
) -> list[str]:
    """``gmmgrasp serve`` on 127.0.0.1:``port`` with the tables of ``tables_dir`` (only those unless
    ``shipped_tables``), every robot with a table or only ``robots``."""
    cmd = [
        sys.executable, "-m", "gmmgrasp.cli", "serve", "--host", "127.0.0.1", "--port", str(port),
        "--tables-dir", str(tables_dir), "--zenoh-mode", zenoh_mode,
    ]  # fmt: skip
    if not shipped_tables:
        cmd.append("--no-shipped-tables")
    for r in robots:
        cmd += ["--robot", r]
    for e in listen:
        cmd += ["--zenoh-listen", e]
    for e in connect:
        cmd += ["--zenoh-connect", e]
    return cmd


@dataclass
class Service:
    """A running ``gmmgrasp serve``: its HTTP base URL and Zenoh endpoints."""

    proc: Proc
    url: str
    zenoh_listen: list[str] = field(default_factory=list)


def start_service(
    name: str,
    tables_dir: Path,
    log_dir: Path,
    *,
    zenoh_mode: str,
    listen: Sequence[str] = (),
    connect: Sequence[str] = (),
    env: dict[str, str] | None = None,
    port: int | None = None,
    shipped_tables: bool = False,
    robots: Sequence[str] = (),
    timeout: float = START_TIMEOUT,
) -> Service:
    """Start ``gmmgrasp serve`` (``serve_command``) and wait until ``/readyz`` says ready (tables
    loaded, bus up); on ``port`` when given (a restart where the last process served), else on a free
    port. A service that does not get ready is stopped and its log raised."""
    port = port or free_port()
    cmd = serve_command(
        port, tables_dir, zenoh_mode, listen, connect, shipped_tables=shipped_tables, robots=robots
    )
    proc = spawn(name, cmd, log_dir, {"GMMGRASP_LOG_LEVEL": "warning", **(env or {})})
    url = f"http://127.0.0.1:{port}"
    try:
        wait_ready(url, proc, timeout=timeout)
    except BaseException:
        proc.stop()
        raise
    return Service(proc=proc, url=url, zenoh_listen=list(listen))


def wait_ready(url: str, proc: Proc | None = None, timeout: float = START_TIMEOUT) -> None:
    """Poll ``url/readyz`` until it answers 200; raises with the last answer (and ``proc``'s log)."""
    deadline = time.monotonic() + timeout
    last = ""
    while time.monotonic() < deadline:
        if proc is not None and not proc.alive():
            raise RuntimeError(f"{proc.name} exited with {proc.popen.returncode}:\n{proc.log()}")
        try:
            with urllib.request.urlopen(f"{url}/readyz", timeout=2.0) as r:
                if r.status == 200:
                    return
        except urllib.error.HTTPError as exc:
            last = exc.read().decode(errors="replace")
        except OSError as exc:
            last = str(exc)
        time.sleep(0.1)
    raise RuntimeError(f"{url} not ready after {timeout} s ({last})\n{proc.log() if proc else ''}")


def rss_mb(pid: int) -> dict[str, float]:
    """VmRSS and VmHWM (peak) of process ``pid`` in [MB] (Linux ``/proc``)."""
    out: dict[str, float] = {}
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        key, _, value = line.partition(":")
        if key in ("VmRSS", "VmHWM"):
            out[key] = int(value.split()[0]) / 1024.0
    return {"rss_mb": out.get("VmRSS", float("nan")), "peak_rss_mb": out.get("VmHWM", float("nan"))}


_SAMPLE = re.compile(r"^(\w+)(?:\{(.*)\})? (\S+)$")
_LABEL = re.compile(r'(\w+)="((?:[^"\\]|\\.)*)"')


def metric_samples(text: str, name: str) -> list[tuple[dict[str, str], float]]:
    """Every sample of metric ``name`` in the Prometheus text ``text``: (labels, value)."""
    out = []
    for line in text.splitlines():
        m = _SAMPLE.match(line)
        if m and m.group(1) == name:
            out.append((dict(_LABEL.findall(m.group(2) or "")), float(m.group(3))))
    return out


def server_errors(metrics_text: str) -> dict[str, float]:
    """HTTP answers >= 500 other than 503 counted in ``/metrics``: ``"METHOD route status" -> count``."""
    return {
        f"{labels['method']} {labels['route']} {labels['status']}": value
        for labels, value in metric_samples(metrics_text, "gmmgrasp_http_requests_total")
        if value > 0 and labels.get("status", "0").isdigit() and int(labels["status"]) >= 500
        and labels["status"] != "503"
    }  # fmt: skip


def zenoh_session(mode: str, connect: Sequence[str]) -> zenoh.Session:
    """A caller's session: ``client`` of a router or ``peer`` dialling the service; no multicast.

    A router that wants TLS and a user (compose's default, ``docker/zenoh-router.secure.json5``) gets
    them from the service's own variables: ``GMMGRASP_ZENOH_TLS_ROOT_CA`` (the CA certificate),
    ``GMMGRASP_ZENOH_USERNAME`` and ``GMMGRASP_ZENOH_PASSWORD`` (the compose ``tests`` profile sets them).
    """
    conf = zenoh.Config()
    conf.insert_json5("mode", json.dumps(mode))
    conf.insert_json5("connect/endpoints", json.dumps(list(connect)))
    conf.insert_json5("scouting/multicast/enabled", "false")
    if ca := os.environ.get("GMMGRASP_ZENOH_TLS_ROOT_CA"):
        conf.insert_json5("transport/link/tls/root_ca_certificate", json.dumps(ca))
    if user := os.environ.get("GMMGRASP_ZENOH_USERNAME"):
        conf.insert_json5("transport/auth/usrpwd/user", json.dumps(user))
        password = os.environ.get("GMMGRASP_ZENOH_PASSWORD", "")
        conf.insert_json5("transport/auth/usrpwd/password", json.dumps(password))
    if mode == "peer":
        conf.insert_json5("listen/endpoints", json.dumps([f"tcp/127.0.0.1:{free_port()}"]))
    return zenoh.open(conf)


def wait_for_queryable(session: zenoh.Session, key: str, timeout: float = 30.0) -> None:
    """Block until ``key`` answers a query (routes propagate asynchronously after connecting)."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if any(r.ok is not None for r in session.get(key, timeout=1.0)):
            return
        time.sleep(0.05)
    raise RuntimeError(f"no queryable answered {key} within {timeout} s")


def _router_main(argv: Sequence[str]) -> None:
    endpoint = argv[0]
    conf = zenoh.Config.from_file(argv[1]) if len(argv) > 1 else zenoh.Config()
    for override in argv[2:]:
        key, _, value = override.partition("=")
        conf.insert_json5(key, value)
    conf.insert_json5("mode", '"router"')
    conf.insert_json5("listen/endpoints", json.dumps([endpoint]))
    conf.insert_json5("scouting/multicast/enabled", "false")
    stop = threading.Event()
    for sig in (signal.SIGTERM, signal.SIGINT):
        signal.signal(sig, lambda *_: stop.set())

    def watch_stdin() -> None:
        sys.stdin.read()
        stop.set()

    threading.Thread(target=watch_stdin, daemon=True).start()
    with zenoh.open(conf):
        print("ready", flush=True)
        stop.wait()


if __name__ == "__main__":
    _router_main(sys.argv[1:])
