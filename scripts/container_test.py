"""docker/compose.yaml's topology run for real with ``docker run`` on the host network, and checked.

Run by ``scripts/container_test.sh`` (which installs and starts the engine, makes the base image and the
wheelhouse); on its own, with an engine running and a base image:

    python scripts/container_test.py --base-image NAME [--skip-build] [--out bench/results/containers.json]

Why ``docker run`` and not compose: no compose implementation runs here (Debian's docker-compose 1.29
rejects the top-level ``name`` key; compose v2 is not packaged for bookworm), and the engine runs
without a bridge network (``dockerd --bridge=none --iptables=false``), so every container shares the
host's network. Each container is made from its compose service's own settings (image, environment,
env_file, secrets, volumes, command, restart policy, healthcheck, depends_on conditions, replicas),
with only what host networking forces changed, each change made by a rule below and checked to apply:

- compose's service names resolve to 127.0.0.1 (``--add-host``), and every listener binds 127.0.0.1
  (``0.0.0.0`` becomes ``127.0.0.1``) on a free port, since all containers share one port space:
  ``<service>:<container port>`` in environment values and healthchecks becomes the host port;
- the router gets zenohd's ``--cfg listen/endpoints:[...]`` with its config file's endpoints moved to
  loopback; the proxy gets a copy of ``docker/nginx.conf`` listening on loopback with one upstream
  ``server`` line per replica (no Docker DNS on the host network, and Debian's nginx 1.22 has no
  ``resolve``);
- images that cannot be pulled are replaced by the Dockerfile's stand-in targets (``--image A=B``);
- a compose project of its own (``<name>-ct``: containers, the ``tables`` volume), so a real
  deployment on the same engine is never touched.

Then: the replicas healthy, the ``tests`` image against the proxy (HTTP) and the router (Zenoh), a
worker build of a tiny table into the volume, verified; a replica's process SIGKILLed and brought back
by its restart policy (timed, with requests through the proxy meanwhile); nothing of ours listening on
a non-loopback address; image sizes and memory per replica. Prints a table, writes JSON, and removes
every container and volume it made, whatever happens.
"""

from __future__ import annotations

import argparse
import calendar
import contextlib
import json
import os
import re
import shlex
import signal
import subprocess
import sys
import threading
import time
import urllib.error
import urllib.request
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml
import zenoh

from gmmgrasp.settings import Pools
from gmmgrasp.testing import free_port

ROOT = Path(__file__).resolve().parents[1]
DOCKER_DIR = ROOT / "docker"
COMPOSE_FILE = DOCKER_DIR / "compose.yaml"
LABEL = "gmmgrasp.container-test"
LOOPBACK_HOST = "127.0.0.1"
SERVICE_IMAGE_LIMIT_MB = 800.0  # issue 20
START_TO_READY_LIMIT_S = 5.0  # issue 20
HEALTHY_TIMEOUT_S = 180.0  # [s] above the replicas' start_period (a numba recompile on another CPU)
TESTS_TIMEOUT_S = 1800.0  # [s] one run of the tests image
WORKER_TIMEOUT_S = 900.0  # [s] the tiny table build
RESTART_TIMEOUT_S = 120.0  # [s] kill to healthy
# The tiny table: the options of gmmgrasp.jobs.tiny.tiny_options, as build-table flags (seconds of work).
TINY_BUILD = [
    "--robot", "panda", "--resolution", "0.25", "--samples", "150",
    "--region", "0.25,0.75,-0.25,0.25,0.0,0.75", "--max-attempts", "1500", "--chunk-size", "4",
    "--accuracy-poses", "400", "--selection", "bic", "--max-components", "3", "--workers", "1",
    "--no-progress",
]  # fmt: skip


class ContainerCheckError(RuntimeError):
    """A check of the run failed; the message says which and what was seen."""


def log(message: str) -> None:
    print(f"[container-test {time.strftime('%H:%M:%S')}] {message}", flush=True)


def docker(*args: str, timeout: float = 120.0, check: bool = True) -> subprocess.CompletedProcess[str]:
    proc = subprocess.run(["docker", *args], capture_output=True, text=True, timeout=timeout)
    if check and proc.returncode != 0:
        raise ContainerCheckError(
            f"docker {shlex.join(args[:4])} ... exited {proc.returncode}:\n{proc.stderr[-4000:]}"
        )
    return proc


def sub_once(pattern: str, repl: str, text: str, what: str, flags: int = 0) -> str:
    """``re.subn`` that must match: a rule that stops applying means compose changed under it."""
    out, n = re.subn(pattern, repl, text, flags=flags)
    if n == 0:
        raise ContainerCheckError(f"derivation rule for {what} no longer applies ({pattern!r})")
    return out


# ------------------------------------------------------------------------------------ the derivation
@dataclass
class Container:
    name: str
    service: str
    host_port: int | None = None  # where it listens on loopback (HTTP or Zenoh)


@dataclass
class Topology:
    """The compose file turned into ``docker run`` argument lists for the host network."""

    compose: dict[str, Any]
    images: dict[str, str]  # compose image -> image to run
    work: Path
    run_id: str
    ports: dict[tuple[str, int], int] = field(default_factory=dict)  # (service, container port) -> host port
    replica_ports: list[int] = field(default_factory=list)

    @property
    def project(self) -> str:
        return f"{self.compose.get('name', 'gmmgrasp')}-ct"

    def service(self, name: str) -> dict[str, Any]:
        return dict(self.compose["services"][name])

    def volume_name(self, volume: str) -> str:
        return f"{self.project}_{volume}"

    def localise(self, service: str, text: str) -> str:
        """Service-name ports to host ports, wildcard binds to loopback (the rules of the docstring)."""
        text = text.replace("0.0.0.0", LOOPBACK_HOST)
        for (svc, cport), hport in self.ports.items():
            text = re.sub(rf"\b{re.escape(svc)}:{cport}\b", f"{svc}:{hport}", text)
            if cport == 80:  # http://proxy (the default port) -> http://proxy:PORT
                text = re.sub(rf"(https?://{re.escape(svc)})(?=/|$)", rf"\g<1>:{hport}", text)
            if svc == service:  # its own healthcheck probes 127.0.0.1 on the container port
                text = re.sub(rf"\b127\.0\.0\.1([ :]){cport}\b", rf"127.0.0.1\g<1>{hport}", text)
                if cport == 80:
                    text = re.sub(r"(http://127\.0\.0\.1)(?=/)", rf"\g<1>:{hport}", text)
        return text

    def healthcheck_args(self, name: str, svc: dict[str, Any]) -> list[str]:
        hc = svc.get("healthcheck") or {}
        test = hc.get("test")
        if not test:
            return []
        if isinstance(test, str):
            cmd = test
        elif test[0] == "CMD-SHELL":
            cmd = test[1]
        else:  # CMD: exec form; --health-cmd is a shell string, so quote each word
            cmd = shlex.join(test[1:])
        args = ["--health-cmd", self.localise(name, cmd)]
        for key, flag in (
            ("interval", "--health-interval"),
            ("timeout", "--health-timeout"),
            ("retries", "--health-retries"),
            ("start_period", "--health-start-period"),
        ):
            if key in hc:
                args += [flag, str(hc[key])]
        return args

    def run_args(
        self,
        name: str,
        container: str,
        *,
        env: dict[str, str] | None = None,
        command: list[str] | None = None,
        entrypoint: str | None = None,
        volume_overrides: dict[str, Path] | None = None,
        detach: bool = True,
    ) -> list[str]:
        svc = self.service(name)
        args = ["run", "--name", container, "--network", "host", "--label", f"{LABEL}={self.run_id}"]
        args += ["-d"] if detach else []
        for other in self.compose["services"]:
            args += ["--add-host", f"{other}:{LOOPBACK_HOST}"]
        if restart := svc.get("restart"):
            args += ["--restart", restart]
        args += self.healthcheck_args(name, svc)
        environment = {k: str(v) for k, v in (svc.get("environment") or {}).items()}
        for key, value in {**environment, **(env or {})}.items():
            args += ["-e", f"{key}={self.localise(name, value)}"]
        env_files = svc.get("env_file") or []
        for env_file in [env_files] if isinstance(env_files, str) else env_files:
            args += ["--env-file", str(DOCKER_DIR / env_file)]
        for secret in svc.get("secrets") or []:
            source = DOCKER_DIR / self.compose["secrets"][secret]["file"]
            args += ["-v", f"{source}:/run/secrets/{secret}:ro"]
        for volume in svc.get("volumes") or []:
            source, target, *mode = volume.split(":")
            if source.startswith((".", "/")):
                host = (volume_overrides or {}).get(source, DOCKER_DIR / source)
                args += ["-v", ":".join([str(Path(host).resolve()), target, *mode])]
            else:
                args += ["-v", ":".join([self.volume_name(source), target, *mode])]
        if "shm_size" in svc:
            args += ["--shm-size", str(svc["shm_size"])]
        if entrypoint is not None:
            args += ["--entrypoint", entrypoint]
        image = self.images.get(svc["image"], svc["image"])
        args.append(image)
        args += command if command is not None else [self.localise(name, c) for c in svc.get("command") or []]
        return args

    def router_command(self) -> list[str]:
        """compose's router command, plus zenohd's ``--cfg`` moving its config's endpoints to loopback."""
        svc = self.service("zenoh-router")
        mount = next(v for v in svc["volumes"] if v.split(":")[1] == "/zenoh/router.json5")
        config = zenoh.Config.from_file(str(DOCKER_DIR / mount.split(":")[0]))
        endpoints = json.loads(config.get_json("listen/endpoints"))
        port = self.ports[("zenoh-router", 7447)]
        moved = [
            sub_once(r"/[^/]+:7447$", f"/{LOOPBACK_HOST}:{port}", e, "the router endpoint") for e in endpoints
        ]
        return [*svc.get("command", []), "--cfg", f"listen/endpoints:{json.dumps(moved)}"]

    def nginx_conf(self) -> Path:
        """docker/nginx.conf on loopback: one upstream server per replica, no Docker DNS resolver."""
        text = (DOCKER_DIR / "nginx.conf").read_text()
        text = sub_once(r"^\s*resolver 127\.0\.0\.11[^;]*;\n", "", text, "the resolver", re.MULTILINE)

        def servers(m: re.Match[str]) -> str:
            rest = m.group(1).replace("resolve", "").strip()
            return "\n    ".join(f"server {LOOPBACK_HOST}:{p} {rest};" for p in self.replica_ports)

        text = sub_once(r"server gmmgrasp:8000 ([^;]*);", servers, text, "the upstream")  # type: ignore[arg-type]  # the servers text is built from str only
        port = self.ports[("proxy", 80)]
        text = sub_once(r"listen 80;", f"listen {LOOPBACK_HOST}:{port};", text, "the proxy's listen")
        out = self.work / "nginx.conf"
        out.write_text(text)
        return out


# ------------------------------------------------------------------------------------ the run
@dataclass
class Run:
    topology: Topology
    results: dict[str, Any] = field(default_factory=dict)
    started: list[Container] = field(default_factory=list)

    def start(self, name: str, index: int | None = None, **kwargs: Any) -> Container:
        container = f"{self.topology.project}-{name}-{index or 1}"
        docker("rm", "-f", container, check=False)
        docker(*self.topology.run_args(name, container, **kwargs))
        self.started.append(Container(container, name))
        return self.started[-1]

    def inspect(self, container: str) -> dict[str, Any]:
        return json.loads(docker("inspect", container).stdout)[0]

    def wait_healthy(self, container: str, timeout: float = HEALTHY_TIMEOUT_S) -> float:
        t0 = time.monotonic()
        while time.monotonic() - t0 < timeout:
            state = self.inspect(container)["State"]
            status = (state.get("Health") or {}).get("Status")
            if status == "healthy":
                return time.monotonic() - t0
            if not state["Running"] and state.get("Restarting") is False and state["ExitCode"] != 0:
                logs = docker("logs", "--tail", "50", container, check=False)
                raise ContainerCheckError(
                    f"{container} exited {state['ExitCode']}:\n{logs.stdout}{logs.stderr}"
                )
            time.sleep(0.25)
        logs = docker("logs", "--tail", "50", container, check=False)
        raise ContainerCheckError(f"{container} not healthy after {timeout} s:\n{logs.stdout}{logs.stderr}")

    def cleanup(self) -> None:
        """Remove every container and volume of this project, ours by label (also a crashed run's)."""
        ids = docker("ps", "-aq", "--filter", f"label={LABEL}", check=False).stdout.split()
        if ids:
            docker("rm", "-f", *ids, check=False, timeout=120)
        volumes = docker("volume", "ls", "-q", "--filter", f"label={LABEL}", check=False).stdout.split()
        if volumes:
            docker("volume", "rm", "-f", *volumes, check=False)


def wait_http(url: str, timeout: float, headers: dict[str, str] | None = None) -> float:
    """Seconds until ``url`` answers 200 (polled every 50 ms)."""
    t0 = time.monotonic()
    while time.monotonic() - t0 < timeout:
        try:
            request = urllib.request.Request(url, headers=headers or {})
            with urllib.request.urlopen(request, timeout=1.0) as response:
                if response.status == 200:
                    return time.monotonic() - t0
        except (urllib.error.URLError, OSError):
            pass
        time.sleep(0.05)
    raise ContainerCheckError(f"{url} did not answer 200 within {timeout} s")


def container_cpu_s(container: str) -> float | None:
    """CPU seconds the container's processes have used (its cgroup's counter; None where not found)."""
    cid = docker("inspect", "-f", "{{.Id}}", container).stdout.strip()
    v1 = Path("/sys/fs/cgroup/cpuacct/docker") / cid / "cpuacct.usage"  # cgroup v1, cgroupfs driver
    with contextlib.suppress(OSError, ValueError):
        return int(v1.read_text()) / 1e9
    for v2 in (
        Path("/sys/fs/cgroup/docker") / cid / "cpu.stat",  # cgroup v2, cgroupfs driver
        Path("/sys/fs/cgroup/system.slice") / f"docker-{cid}.scope" / "cpu.stat",  # v2, systemd driver
    ):
        with contextlib.suppress(OSError, ValueError):
            stat = dict(line.split() for line in v2.read_text().splitlines())
            return int(stat["usage_usec"]) / 1e6
    return None


def wait_all_ready(
    targets: list[tuple[str, float, str]], timeout: float = HEALTHY_TIMEOUT_S
) -> list[tuple[float, float | None]]:
    """Per ``(url, t0, container)``: seconds from ``t0`` (its ``docker run``) to ``url``'s first 200, and
    the CPU seconds the container had used by then (the figure a loaded machine does not inflate)."""
    done: dict[str, tuple[float, float | None]] = {}
    deadline = time.monotonic() + timeout
    while len(done) < len(targets) and time.monotonic() < deadline:
        for url, t0, container in targets:
            if url in done:
                continue
            with (
                contextlib.suppress(urllib.error.URLError, OSError),
                urllib.request.urlopen(url, timeout=1.0) as response,
            ):
                if response.status == 200:
                    wall = round(time.monotonic() - t0, 2)
                    cpu = container_cpu_s(container)
                    done[url] = (wall, None if cpu is None else round(cpu, 2))
        time.sleep(0.05)
    missing = [url for url, _, _ in targets if url not in done]
    if missing:
        raise ContainerCheckError(f"not ready within {timeout} s: {missing}")
    return [done[url] for url, _, _ in targets]


#: The line gmmgrasp.warmup logs when the start-up warm-up ended (the image warms up after ready).
_WARM_UP_DONE = re.compile(r"warm-up done in ([\d.]+) s \(([\d.]+) s CPU\)")
#: A small plan on panda (a can on a table, as the README's example), timed at the replica's ready.
FIRST_PLAN = {
    "object_pose": {
        "position": {"x": 0.5, "y": 0.0, "z": 0.3},
        "orientation": {"x": 0.0, "y": 0.0, "z": 0.0, "w": 1.0},
    },
    "object": {"type": "cylinder", "radius": 0.03, "height": 0.1},
    "seed": 0,
}


def timed_plan(port: int, key: str) -> dict[str, Any]:
    """One ``POST /v1/robots/panda/plan`` straight to a replica: seconds and status (the first request
    after ready meets the warm-up still running)."""
    request = urllib.request.Request(
        f"http://{LOOPBACK_HOST}:{port}/v1/robots/panda/plan",
        data=json.dumps(FIRST_PLAN).encode(),
        headers={"Authorization": f"Bearer {key}", "Content-Type": "application/json"},
        method="POST",
    )
    t0 = time.monotonic()
    try:
        with urllib.request.urlopen(request, timeout=120.0) as response:
            status, success = response.status, json.loads(response.read()).get("success")
    except urllib.error.HTTPError as exc:
        status, success = exc.code, None
    return {"seconds": round(time.monotonic() - t0, 3), "status": status, "success": success}


def _log_time(stamp: str) -> float:
    """Seconds since the epoch of a ``docker logs -t`` / ``docker inspect`` time (RFC 3339, ns)."""
    m = re.match(r"(\d{4}-\d\d-\d\dT\d\d:\d\d:\d\d)(?:\.(\d+))?Z", stamp)
    if not m:
        raise ContainerCheckError(f"not a docker time stamp: {stamp!r}")
    whole = calendar.timegm(time.strptime(m.group(1), "%Y-%m-%dT%H:%M:%S"))
    return whole + float(f"0.{m.group(2) or 0}")


#: The line gmmgrasp.serve logs before it listens: seconds since the process started per start step.
_START_PHASES = re.compile(r"start phases, s since the process started \(wall / CPU\): (.*)$")
_PHASE = re.compile(r"([\w-]+) ([\d.]+) / ([\d.]+)")


def start_phases(container: str) -> dict[str, dict[str, float]]:
    """The replica's start steps from its log (``serve.StartPhases``): step -> wall and CPU seconds
    since its process started; the CPU is the serving process's own (not its vetting processes')."""
    logs = docker("logs", container, check=False)
    for line in (logs.stdout + logs.stderr).splitlines():
        if m := _START_PHASES.search(line):
            return {
                step: {"wall_s": float(wall), "cpu_s": float(cpu)}
                for step, wall, cpu in _PHASE.findall(m.group(1))
            }
    return {}


def wait_warm_up(container: str, timeout: float = HEALTHY_TIMEOUT_S) -> dict[str, Any]:
    """When the container logged the warm-up's end, in seconds from its start (both times by
    Docker's clock: ``State.StartedAt`` and the log line's stamp), with the warm-up's own wall and
    CPU seconds; and the container's CPU seconds when this saw the line."""
    deadline = time.monotonic() + timeout
    started = _log_time(docker("inspect", "-f", "{{.State.StartedAt}}", container).stdout.strip())
    while time.monotonic() < deadline:
        logs = docker("logs", "-t", container, check=False)
        for line in (logs.stdout + logs.stderr).splitlines():
            m = _WARM_UP_DONE.search(line)
            if m:
                cpu = container_cpu_s(container)
                return {
                    "start_to_warm_s": round(_log_time(line.split()[0]) - started, 2),
                    "warm_up_s": float(m.group(1)),
                    "warm_up_cpu_s": float(m.group(2)),
                    "cpu_at_warm_seen_s": None if cpu is None else round(cpu, 2),
                }
        time.sleep(0.2)
    raise ContainerCheckError(f"{container} logged no 'warm-up done' within {timeout} s")


# ------------------------------------------------------------------------------------ listeners
_SS_USER = re.compile(r"pid=(\d+)")


def container_pids(containers: list[str]) -> set[int]:
    pids: set[int] = set()
    for name in containers:
        proc = docker("top", name, "-eo", "pid", check=False)
        pids |= {int(w) for w in proc.stdout.split()[1:] if w.isdigit()}
    return pids


def engine_pids() -> set[int]:
    out = subprocess.run(["pidof", "dockerd", "containerd", "docker-proxy"], capture_output=True, text=True)
    return {int(p) for p in out.stdout.split()}


def listeners(pids: set[int]) -> list[tuple[str, str, int]]:
    """(protocol, local address, pid) of every listening TCP and bound UDP socket of ``pids``."""
    out = subprocess.run(["ss", "-Hltunp"], capture_output=True, text=True, check=True, timeout=30).stdout
    found = []
    for line in out.splitlines():
        words = line.split()
        if len(words) < 6:
            continue
        for pid in (int(p) for p in _SS_USER.findall(line)):
            if pid in pids:
                found.append((words[0], words[4], pid))
    return found


def is_loopback(address: str) -> bool:
    host = address.rsplit(":", 1)[0].strip("[]").split("%")[0]
    return host.startswith("127.") or host in ("::1", "::ffff:127.0.0.1") or host.startswith("::ffff:127.")


@dataclass
class ListenWatch:
    """Samples the listeners of our containers and the engine until stopped; any non-loopback one fails."""

    containers: list[str]
    samples: int = 0
    seen: set[tuple[str, str]] = field(default_factory=set)
    exposed: set[tuple[str, str, int]] = field(default_factory=set)
    _stop: threading.Event = field(default_factory=threading.Event)

    def sample(self) -> None:
        for proto, address, pid in listeners(container_pids(self.containers) | engine_pids()):
            self.seen.add((proto, address))
            if not is_loopback(address):
                self.exposed.add((proto, address, pid))
        self.samples += 1

    @contextlib.contextmanager
    def during(self, period: float = 2.0) -> Iterator[None]:
        def loop() -> None:
            while not self._stop.wait(period):
                self.sample()

        self.sample()
        thread = threading.Thread(target=loop, daemon=True)
        thread.start()
        try:
            yield
        finally:
            self._stop.set()
            thread.join(timeout=30)
            self._stop.clear()


# ------------------------------------------------------------------------------------ steps
def memory_mib(container: str) -> float:
    usage = (
        docker("stats", "--no-stream", "--format", "{{.MemUsage}}", container).stdout.split("/")[0].strip()
    )
    m = re.match(r"([\d.]+)\s*([KMG]i?B)", usage)
    if not m:
        raise ContainerCheckError(f"docker stats: {usage!r}")
    scale = {
        "KiB": 1 / 1024,
        "MiB": 1.0,
        "GiB": 1024.0,
        "kB": 1e3 / 2**20,
        "MB": 1e6 / 2**20,
        "GB": 1e9 / 2**20,
    }
    return float(m.group(1)) * scale[m.group(2)]


def thread_nices(container: str) -> dict[str, Any]:
    """The nice value of the container's main process (a replica's event loop) and of all its threads,
    read on the host from ``/proc`` (field 19 of each thread's ``stat``)."""
    pid = int(docker("inspect", "-f", "{{.State.Pid}}", container).stdout.strip())
    values = []
    for task in Path(f"/proc/{pid}/task").iterdir():
        with contextlib.suppress(OSError, IndexError, ValueError):  # a thread that just ended
            values.append(int(task.joinpath("stat").read_text().rsplit(")", 1)[1].split()[16]))
    main_stat = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    return {"main": int(main_stat[16]), "threads": sorted(set(values))}


def image_mb(image: str) -> float:
    return int(docker("image", "inspect", "-f", "{{.Size}}", image).stdout.strip()) / 1e6


def bring_up(run: Run, key: str) -> None:
    """Router, replicas, proxy in compose's depends_on order, each waited for until healthy."""
    topo = run.topology
    router = run.start("zenoh-router", command=topo.router_command())
    router.host_port = topo.ports[("zenoh-router", 7447)]
    run.results["router_healthy_s"] = round(run.wait_healthy(router.name), 2)
    replicas = int(topo.service("gmmgrasp").get("deploy", {}).get("replicas", 1))
    t_run: dict[str, float] = {}
    started = []
    for i, port in enumerate(topo.replica_ports[:replicas], start=1):
        t_run[str(i)] = time.monotonic()
        c = run.start("gmmgrasp", i, env={"GMMGRASP_HOST": LOOPBACK_HOST, "GMMGRASP_PORT": str(port)})
        c.host_port = port
        started.append(c)
    ready = wait_all_ready(
        [
            (f"http://{LOOPBACK_HOST}:{c.host_port}/readyz", t_run[str(i)], c.name)
            for i, c in enumerate(started, start=1)
        ]
    )
    assert started[0].host_port is not None
    first_plan = timed_plan(started[0].host_port, key)
    memory_at_ready = {c.name: round(memory_mib(c.name), 1) for c in started}
    warm = [wait_warm_up(c.name) for c in started]
    healthy = [round(run.wait_healthy(c.name), 2) for c in started]
    run.results["replicas"] = [
        {
            "container": c.name,
            "port": c.host_port,
            "start_to_ready_s": r,
            "cpu_to_ready_s": cpu,
            "start_to_healthy_s": h,
            **w,
            "phases": start_phases(c.name),
        }
        for c, (r, cpu), h, w in zip(started, ready, healthy, warm, strict=True)
    ]
    run.results["first_plan_at_ready"] = {"container": started[0].name, **first_plan}
    # pools.worker_nice makes the plan and compute threads that much nicer than the event loop; Linux
    # caps nice at 19, so an event loop already at 19 - worker_nice + 1 or more loses its priority.
    run.results["thread_nice"] = {c.name: thread_nices(c.name) for c in started}
    run.results["worker_nice"] = Pools().worker_nice
    run.results["memory_mib_at_ready"] = memory_at_ready
    proxy = run.start("proxy", volume_overrides={"./nginx.conf": topo.nginx_conf()})
    proxy.host_port = topo.ports[("proxy", 80)]
    run.results["proxy_healthy_s"] = round(run.wait_healthy(proxy.name), 2)
    wait_http(f"http://{LOOPBACK_HOST}:{proxy.host_port}/v1/robots", 30.0, {"Authorization": f"Bearer {key}"})


def run_tests_image(run: Run, watch: ListenWatch) -> None:
    topo = run.topology
    container = f"{topo.project}-tests-run"
    args = topo.run_args("tests", container, detach=False)
    t0 = time.monotonic()
    with watch.during():
        proc = subprocess.run(["docker", *args], capture_output=True, text=True, timeout=TESTS_TIMEOUT_S)
    docker("rm", "-f", container, check=False)
    (topo.work / "tests.log").write_text(proc.stdout + proc.stderr)
    summary = next(
        (ln for ln in reversed(proc.stdout.splitlines()) if re.search(r"\d+ (passed|failed)", ln)), ""
    )
    run.results["tests_image"] = {
        "exit": proc.returncode,
        "summary": summary.strip("= "),
        "seconds": round(time.monotonic() - t0, 1),
    }
    log(f"tests image: {summary.strip('= ')} (exit {proc.returncode})")
    if proc.returncode != 0 or " passed" not in summary:  # failed at the end, after the other checks ran
        print(proc.stdout[-6000:], proc.stderr[-2000:], sep="\n")
        run.results["tests_image"]["failed"] = True


def worker_build(run: Run) -> None:
    topo = run.topology
    out = "/data/tables/tiny/panda.npz"
    container = f"{topo.project}-worker-run"
    t0 = time.monotonic()
    args = topo.run_args("worker", container, command=[*TINY_BUILD, "--out", out], detach=False)
    proc = subprocess.run(["docker", *args], capture_output=True, text=True, timeout=WORKER_TIMEOUT_S)
    docker("rm", "-f", container, check=False)
    build_s = time.monotonic() - t0
    if proc.returncode != 0:
        raise ContainerCheckError(
            f"worker build exited {proc.returncode}:\n{proc.stdout[-3000:]}{proc.stderr[-3000:]}"
        )
    container = f"{topo.project}-worker-verify"
    args = topo.run_args(
        "worker", container, entrypoint="gmmgrasp", command=["verify-table", out, "--json"], detach=False
    )
    verify = subprocess.run(["docker", *args], capture_output=True, text=True, timeout=300)
    docker("rm", "-f", container, check=False)
    if verify.returncode != 0:
        raise ContainerCheckError(
            f"verify-table exited {verify.returncode}:\n{verify.stdout[-3000:]}{verify.stderr[-3000:]}"
        )
    meta, _ = json.JSONDecoder().raw_decode(verify.stdout[verify.stdout.index("{") :])
    run.results["worker"] = {
        "table": f"{topo.volume_name('tables')}:{out}",
        "build_s": round(build_s, 1),
        "verified": True,
        "robot": meta.get("robot"),
        "voxels": meta.get("n_voxels", meta.get("voxels")),
    }
    log(f"worker: tiny table built in {build_s:.1f} s into the volume and verified")


def kill_and_recover(run: Run, key: str) -> None:
    """SIGKILL replica 1's process from the host; its restart policy must bring it back healthy."""
    replica = next(c for c in run.started if c.service == "gmmgrasp")
    before = run.inspect(replica.name)
    pid, restarts = before["State"]["Pid"], before["RestartCount"]
    proxy = next(c for c in run.started if c.service == "proxy")
    answers: list[int] = []
    stop = threading.Event()

    def through_proxy() -> None:  # bounded: stops with the measurement (<= RESTART_TIMEOUT_S, 10 Hz)
        url = f"http://{LOOPBACK_HOST}:{proxy.host_port}/v1/robots"
        while not stop.wait(0.1):
            try:
                req = urllib.request.Request(url, headers={"Authorization": f"Bearer {key}"})
                with urllib.request.urlopen(req, timeout=5.0) as response:
                    answers.append(response.status)
            except urllib.error.HTTPError as exc:
                answers.append(exc.code)
            except OSError:
                answers.append(0)

    thread = threading.Thread(target=through_proxy, daemon=True)
    thread.start()
    t0 = time.monotonic()
    os.kill(pid, signal.SIGKILL)
    restarted = ready = healthy = None
    try:
        while time.monotonic() - t0 < RESTART_TIMEOUT_S:
            info = run.inspect(replica.name)
            state = info["State"]
            if restarted is None and info["RestartCount"] > restarts and state["Running"]:
                restarted = time.monotonic() - t0
            if restarted is not None and ready is None:
                with (
                    contextlib.suppress(OSError),
                    urllib.request.urlopen(
                        f"http://{LOOPBACK_HOST}:{replica.host_port}/readyz", timeout=1.0
                    ) as r,
                ):
                    if r.status == 200:
                        ready = time.monotonic() - t0
            if restarted is not None and (state.get("Health") or {}).get("Status") == "healthy":
                healthy = time.monotonic() - t0
                break
            time.sleep(0.05)
    finally:
        stop.set()
        thread.join(timeout=10)
    after = run.inspect(replica.name)
    if healthy is None or restarted is None:
        raise ContainerCheckError(
            f"{replica.name} not restarted and healthy within {RESTART_TIMEOUT_S} s: {after['State']}"
        )
    run.results["sigkill"] = {
        "container": replica.name,
        "exit_code_seen": after["State"].get("ExitCode"),
        "restart_count": after["RestartCount"],
        "restarted_s": round(restarted, 2),
        "ready_s": round(ready, 2) if ready is not None else None,
        "healthy_s": round(healthy, 2),
        "healthcheck_interval": run.topology.service("gmmgrasp")["healthcheck"]["interval"],
        "proxy_requests": len(answers),
        "proxy_non_200": sum(1 for a in answers if a != 200),
    }
    log(
        f"SIGKILL: restarted after {restarted:.2f} s, /readyz after {ready or float('nan'):.2f} s, "
        f"healthy after {healthy:.2f} s"
    )


def print_table(results: dict[str, Any]) -> None:
    rows = [("image " + k, f"{v:.0f} MB") for k, v in results["images_mb"].items()]
    for r in results["replicas"]:
        rows.append(
            (
                f"{r['container']} start to ready / healthy (CPU to ready)",
                f"{r['start_to_ready_s']} s / {r['start_to_healthy_s']} s ({r.get('cpu_to_ready_s')} s)",
            )
        )
        if r.get("phases"):
            steps = ", ".join(f"{k} {v['wall_s']}/{v['cpu_s']}" for k, v in r["phases"].items())
            rows.append((f"{r['container']} start steps, s wall/CPU", steps))
        if "start_to_warm_s" in r:
            rows.append(
                (
                    f"{r['container']} start to warm (warm-up wall / CPU)",
                    f"{r['start_to_warm_s']} s ({r['warm_up_s']} / {r['warm_up_cpu_s']} s)",
                )
            )
    if "first_plan_at_ready" in results:
        p = results["first_plan_at_ready"]
        rows.append((f"{p['container']} first plan at ready", f"{p['seconds']} s, {p['status']}"))
    memories = (("at ready", "memory_mib_at_ready"), ("warm", "memory_mib_warm"), ("end", "memory_mib"))
    for label, key in memories:
        for name, mib in results.get(key, {}).items():
            rows.append((f"{name} memory {label}", f"{mib:.0f} MiB"))
    if "tests_image" in results:
        t = results["tests_image"]
        rows.append(("tests image vs proxy + router", f"{t['summary']} ({t['seconds']} s)"))
    if "worker" in results:
        rows.append(("worker tiny table build + verify", f"{results['worker']['build_s']} s, verified"))
    if "sigkill" in results:
        k = results["sigkill"]
        rows.append(
            (
                "SIGKILL -> restarted / ready / healthy",
                f"{k['restarted_s']} / {k['ready_s']} / {k['healthy_s']} s",
            )
        )
        rows.append(
            ("requests through the proxy meanwhile", f"{k['proxy_requests']}, {k['proxy_non_200']} not 200")
        )
    for name, n in results.get("thread_nice", {}).items():
        rows.append((f"{name} nice: event loop / threads", f"{n['main']} / {n['threads']}"))
    ls = results["listeners"]
    rows.append(
        (
            "listeners seen (samples), non-loopback",
            f"{len(ls['seen'])} ({ls['samples']}), {len(ls['exposed'])}",
        )
    )
    width = max(len(a) for a, _ in rows)
    print()
    for a, b in rows:
        print(f"  {a:<{width}}  {b}")
    print()


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--image", action="append", default=[], metavar="COMPOSE_IMAGE=LOCAL_IMAGE")
    parser.add_argument("--work", type=Path, default=Path("/var/tmp/gmmgrasp-container"))
    parser.add_argument("--out", type=Path, default=ROOT / "bench" / "results" / "containers.json")
    parser.add_argument("--no-kill", action="store_true", help="skip the SIGKILL check")
    parser.add_argument("--no-tests-image", action="store_true", help="skip the tests image run")
    args = parser.parse_args(argv)
    compose = yaml.safe_load(COMPOSE_FILE.read_text())
    images = dict(item.split("=", 1) for item in args.image)
    work = args.work
    work.mkdir(parents=True, exist_ok=True)
    topo = Topology(compose, images, work, run_id=str(os.getpid()))
    topo.ports = {("zenoh-router", 7447): free_port(), ("proxy", 80): free_port()}
    replicas = int(topo.service("gmmgrasp").get("deploy", {}).get("replicas", 1))
    topo.replica_ports = [free_port() for _ in range(replicas)]
    run = Run(topo)
    key_file = DOCKER_DIR / compose["secrets"]["tests_api_key"]["file"]
    key = key_file.read_text().strip()

    def on_signal(signum: int, _frame: object) -> None:
        raise KeyboardInterrupt(f"signal {signum}")

    signal.signal(signal.SIGTERM, on_signal)
    run.cleanup()  # a crashed earlier run's containers and volume (ours by label only)
    try:
        docker("volume", "create", "--label", f"{LABEL}={topo.run_id}", topo.volume_name("tables"))
        run.results["images_mb"] = {
            name: round(
                image_mb(images.get(compose["services"][svc]["image"], compose["services"][svc]["image"])), 1
            )
            for name, svc in (
                ("service", "gmmgrasp"),
                ("worker", "worker"),
                ("tests", "tests"),
                ("router", "zenoh-router"),
                ("proxy", "proxy"),
            )
            if not (name == "tests" and args.no_tests_image)  # maybe never built
        }
        log(f"images: {run.results['images_mb']}")
        bring_up(run, key)
        watch = ListenWatch([c.name for c in run.started])
        replicas_c = [c.name for c in run.started if c.service == "gmmgrasp"]
        run.results["memory_mib_warm"] = {c: round(memory_mib(c), 1) for c in replicas_c}
        log(
            f"up: {run.results['replicas']}; first plan {run.results['first_plan_at_ready']}; memory at "
            f"ready {run.results['memory_mib_at_ready']}, warm {run.results['memory_mib_warm']}"
        )
        watch.containers.append(f"{topo.project}-tests-run")
        if not args.no_tests_image:
            run_tests_image(run, watch)
        run.results["memory_mib"] = {c: round(memory_mib(c), 1) for c in replicas_c}
        worker_build(run)
        if not args.no_kill:
            with watch.during(period=1.0):
                kill_and_recover(run, key)
        watch.sample()
        run.results["listeners"] = {
            "samples": watch.samples,
            "seen": sorted(f"{p} {a}" for p, a in watch.seen),
            "exposed": sorted(f"{p} {a} pid {pid}" for p, a, pid in watch.exposed),
        }
        print_table(run.results)
        problems = []
        if run.results.get("tests_image", {}).get("failed"):
            t = run.results["tests_image"]
            problems.append(f"the tests image failed against the proxy and the router: {t['summary']}")
        if run.results["images_mb"]["service"] > SERVICE_IMAGE_LIMIT_MB:
            problems.append(
                f"service image {run.results['images_mb']['service']} MB > {SERVICE_IMAGE_LIMIT_MB} MB"
            )
        if watch.exposed:
            problems.append(f"listening on non-loopback addresses: {sorted(watch.exposed)}")
        worker_nice = Pools().worker_nice
        capped = {c: n["main"] for c, n in run.results["thread_nice"].items() if n["main"] + worker_nice > 19}
        if capped:
            problems.append(
                f"replica event loops at nice {capped}: pools.worker_nice ({worker_nice}) cannot "
                "make their plan threads nicer (Linux caps nice at 19); start the engine's containerd lower"
            )
        if len(watch.seen) < 2 + replicas:
            problems.append(
                f"the listener check saw only {sorted(watch.seen)}: "
                "it cannot have checked the router, the replicas and the proxy"
            )
        # Reported against the target, not failed on: on a shared 2-core machine two replicas
        # starting at once (compose's way) take several times a lone start's time.
        slow = [r for r in run.results["replicas"] if r["start_to_ready_s"] > START_TO_READY_LIMIT_S]
        run.results["start_to_ready_target_s"] = START_TO_READY_LIMIT_S
        run.results["start_to_ready_over_target"] = [r["container"] for r in slow]
        if slow:
            log(f"start to ready above the {START_TO_READY_LIMIT_S} s target: {slow}")
        if "sigkill" in run.results and run.results["sigkill"]["proxy_non_200"]:
            problems.append(f"the proxy answered non-200 while a replica restarted: {run.results['sigkill']}")
        run.results["problems"] = problems
        run.results["when"] = time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime())
        run.results["load_average"] = os.getloadavg()
        args.out.parent.mkdir(parents=True, exist_ok=True)
        args.out.write_text(json.dumps(run.results, indent=2) + "\n")
        log(f"results written to {args.out}")
        if problems:
            raise ContainerCheckError("; ".join(problems))
    except ContainerCheckError as exc:
        log(f"FAILED: {exc}")
        return 1
    finally:
        run.cleanup()
        log("removed every container and volume of this run")
    log("container test passed")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
