"""A local stand-in for docker/compose.yaml on loopback: a Zenoh router and N ``gmmgrasp serve`` replicas.

No Docker engine needed. ``up`` starts the deployment and prints its environment; ``test`` starts it,
runs the ``tests`` image's own command (the ENTRYPOINT of the Dockerfile's ``tests`` stage) once per
replica with ``GMMGRASP_URL`` / ``GMMGRASP_ZENOH_CONNECT`` pointing at it, and tears everything down.

The replicas are configured the way compose configures the containers: through ``GMMGRASP_*``
environment variables only (client mode, connect to the router, no listen endpoints), on the shipped
tables in ``tables/``. Every child runs in its own process group; teardown signals the group
(SIGTERM, bounded wait, then SIGKILL), on success, failure, Ctrl-C or SIGTERM alike.

    python scripts/local_deploy.py up                 # until Ctrl-C
    python scripts/local_deploy.py test               # exit code: non-zero if any run failed
    python scripts/local_deploy.py test -- -k "not slow"   # extra pytest arguments (a fast subset)
"""

from __future__ import annotations

import contextlib
import json
import os
import re
import signal
import subprocess
import sys
import tempfile
import threading
import time
from collections.abc import Iterator, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Annotated

import typer
import zenoh

from gmmgrasp.testing import START_TIMEOUT, Proc, free_port, wait_ready

ROOT = Path(__file__).resolve().parents[1]
DOCKERFILE = ROOT / "docker" / "Dockerfile"
SHIPPED_TABLES = ROOT / "tables"


ROUTER_CONFIG = ROOT / "docker" / "zenoh-router.json5"  # the open router (compose runs the secure one)
STOP_TIMEOUT = 10.0  # [s] per process group, after SIGTERM, before SIGKILL
ROUTER_START_TIMEOUT = 30.0  # [s]
TEST_RUN_TIMEOUT = 1800.0  # [s] one run of the integration suite


class DeployError(RuntimeError):
    """The local deployment could not be started (the message carries the failing process's log)."""


# ------------------------------------------------------------------------------------ processes
def spawn(name: str, cmd: Sequence[str], log_dir: Path, env: dict[str, str] | None = None) -> Proc:
    """Start ``cmd`` in its own session (so its whole group can be signalled), output to a log file.

    stdin is a pipe this process holds: the router exits when it closes, i.e. when we die.
    """
    log_path = log_dir / f"{name}.log"
    full_env = {**os.environ, "PYTHONUNBUFFERED": "1", **(env or {})}
    with log_path.open("wb") as log:
        popen = subprocess.Popen(
            list(cmd),
            stdin=subprocess.PIPE,
            stdout=log,
            stderr=subprocess.STDOUT,
            env=full_env,
            cwd=ROOT,
            start_new_session=True,
        )
    return Proc(name=name, popen=popen, log_path=log_path)


def stop_group(proc: Proc, timeout: float = STOP_TIMEOUT) -> None:
    """SIGTERM the process group of ``proc``, wait (bounded) for it to empty, then SIGKILL; idempotent."""
    pgid = proc.popen.pid  # start_new_session: the leader's pid is the group id
    for sig in (signal.SIGTERM, signal.SIGKILL):
        try:
            os.killpg(pgid, sig)
        except ProcessLookupError:
            break  # nothing left in the group
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline and _group_alive(proc):
            time.sleep(0.05)
        if not _group_alive(proc):
            break
    with contextlib.suppress(subprocess.TimeoutExpired):
        proc.popen.wait(timeout=timeout)
    if proc.popen.stdin is not None:
        with contextlib.suppress(OSError):
            proc.popen.stdin.close()


def _group_alive(proc: Proc) -> bool:
    proc.popen.poll()  # reap the leader, else its zombie keeps the group "alive"
    try:
        os.killpg(proc.popen.pid, 0)
    except (ProcessLookupError, PermissionError):
        return False
    return True


# ------------------------------------------------------------------------------------ deployment
@dataclass
class Replica:
    """One ``gmmgrasp serve`` process: its name, HTTP base URL and process."""

    name: str
    url: str
    proc: Proc


@dataclass
class LocalDeployment:
    """A running router and replicas; ``stop()`` tears all of it down (replicas first)."""

    router_endpoint: str
    router: Proc
    replicas: list[Replica]
    log_dir: Path
    _stopped: bool = field(default=False, repr=False)

    def env(self, replica: int = 0) -> dict[str, str]:
        """The environment the ``tests`` service gets, pointed at one replica."""
        return {"GMMGRASP_URL": self.replicas[replica].url, "GMMGRASP_ZENOH_CONNECT": self.router_endpoint}

    def describe(self) -> str:
        lines = [f"GMMGRASP_ZENOH_CONNECT={self.router_endpoint}"]
        lines += [f"GMMGRASP_URL={r.url}  # {r.name}" for r in self.replicas]
        pids = [f"{p.name}={p.popen.pid}" for p in (self.router, *(r.proc for r in self.replicas))]
        lines.append(f"# process groups: {' '.join(pids)}")
        lines.append(f"# logs: {self.log_dir}")
        return "\n".join(lines)

    def stop(self) -> None:
        if self._stopped:
            return
        self._stopped = True
        for replica in self.replicas:
            stop_group(replica.proc)
        stop_group(self.router)


def replica_env(port: int, router_endpoint: str, tables_dir: Path) -> dict[str, str]:
    """The replica's settings, as compose sets them on the ``gmmgrasp`` service (plus loopback binds)."""
    return {
        "GMMGRASP_HOST": "127.0.0.1",  # compose: 0.0.0.0 inside the container's network namespace
        "GMMGRASP_PORT": str(port),
        "GMMGRASP_TABLES_DIR": str(tables_dir),  # compose: the image's /opt/gmmgrasp/tables
        "GMMGRASP_ZENOH_MODE": "client",
        "GMMGRASP_ZENOH_CONNECT": router_endpoint,
        "GMMGRASP_ZENOH_LISTEN": "[]",
        "GMMGRASP_LOG_LEVEL": "warning",
    }


def router_config(endpoint: str, config_file: Path = ROUTER_CONFIG) -> zenoh.Config:
    """The compose router's config file, listening on ``endpoint`` only, multicast scouting off."""
    conf = zenoh.Config.from_file(str(config_file))
    if json.loads(conf.get_json("mode")) != "router":
        raise DeployError(f"{config_file}: mode is not 'router'")
    conf.insert_json5("listen/endpoints", json.dumps([endpoint]))
    conf.insert_json5("scouting/multicast/enabled", "false")  # hermetic on loopback, whatever the file says
    return conf


def run_router(endpoint: str, config_file: Path = ROUTER_CONFIG) -> None:
    """Serve as a Zenoh router until SIGTERM, SIGINT or stdin closing (our parent died); print "ready"."""
    stop = threading.Event()
    for sig in (signal.SIGTERM, signal.SIGINT):
        signal.signal(sig, lambda *_: stop.set())

    def watch_stdin() -> None:
        sys.stdin.read()
        stop.set()

    threading.Thread(target=watch_stdin, daemon=True).start()
    with zenoh.open(router_config(endpoint, config_file)):
        print("ready", flush=True)
        stop.wait()


def start_router(log_dir: Path, timeout: float = ROUTER_START_TIMEOUT) -> tuple[str, Proc]:
    """A Zenoh router process (zenoh-python, docker/zenoh-router.json5) on a free loopback port."""
    endpoint = f"tcp/127.0.0.1:{free_port()}"
    proc = spawn("zenoh-router", [sys.executable, str(Path(__file__).resolve()), "router", endpoint], log_dir)
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if "ready" in proc.log():
            return endpoint, proc
        if not proc.alive():
            raise DeployError(f"zenoh router exited with {proc.popen.returncode}:\n{proc.log()}")
        time.sleep(0.05)
    stop_group(proc)
    raise DeployError(f"zenoh router not ready after {timeout} s:\n{proc.log()}")


def start_deployment(
    replicas: int = 2,
    tables_dir: Path = SHIPPED_TABLES,
    log_dir: Path | None = None,
    ready_timeout: float = START_TIMEOUT,
) -> LocalDeployment:
    """Router, then ``replicas`` services started together, then wait for every ``/readyz`` (at most
    ``ready_timeout`` per replica in all)."""
    if replicas < 1:
        raise DeployError(f"replicas must be >= 1, got {replicas}")
    log_dir = log_dir or Path(tempfile.mkdtemp(prefix="gmmgrasp-local-deploy-"))
    log_dir.mkdir(parents=True, exist_ok=True)
    router_endpoint, router = start_router(log_dir)
    deployment = LocalDeployment(router_endpoint, router, [], log_dir)
    try:
        for i in range(1, replicas + 1):
            port = free_port()
            name = f"gmmgrasp-{i}"
            cmd = [sys.executable, "-m", "gmmgrasp.cli", "serve"]  # the image's ENTRYPOINT + CMD
            proc = spawn(name, cmd, log_dir, replica_env(port, router_endpoint, tables_dir))
            deployment.replicas.append(Replica(name, f"http://127.0.0.1:{port}", proc))
        # They start in parallel and share the cores: on kernels not yet cached each compiles its own
        # (about 100 s of CPU in a fresh checkout here), so one deadline of ready_timeout per replica
        # covers all of them.
        deadline = time.monotonic() + ready_timeout * replicas
        for replica in deployment.replicas:
            try:
                wait_ready(replica.url, replica.proc, timeout=max(1.0, deadline - time.monotonic()))
            except RuntimeError as exc:
                raise DeployError(str(exc)) from None
    except BaseException:
        deployment.stop()
        raise
    return deployment


@contextlib.contextmanager
def local_deployment(
    replicas: int = 2,
    tables_dir: Path = SHIPPED_TABLES,
    log_dir: Path | None = None,
    ready_timeout: float = START_TIMEOUT,
) -> Iterator[LocalDeployment]:
    """``start_deployment`` as a context manager: torn down on exit, whatever happened."""
    deployment = start_deployment(replicas, tables_dir, log_dir, ready_timeout)
    try:
        yield deployment
    finally:
        deployment.stop()


# ------------------------------------------------------------------------------------ the tests command
_STAGE_RE = re.compile(r"^FROM\s+(?:--\S+\s+)*(\S+)(?:\s+AS\s+(\S+))?\s*$", re.IGNORECASE)
_ENTRYPOINT_RE = re.compile(r"^ENTRYPOINT\s+(\[.*\])\s*$", re.IGNORECASE)


def stage_entrypoint(dockerfile: Path, stage: str) -> list[str]:
    """The exec-form ENTRYPOINT in effect in ``stage``: its last own one, else its parent stage's."""
    bases: dict[str, str] = {}
    entrypoints: dict[str, list[str]] = {}
    current: str | None = None
    for line in dockerfile.read_text().splitlines():
        if m := _STAGE_RE.match(line.strip()):
            current = m.group(2) or f"#{len(bases)}"
            bases[current] = m.group(1)
        elif current is not None and (m := _ENTRYPOINT_RE.match(line.strip())):
            entrypoints[current] = json.loads(m.group(1))
    if stage not in bases:
        raise DeployError(f"{dockerfile}: no stage named {stage!r}")
    name, seen = stage, set()
    while name in bases and name not in seen:
        if name in entrypoints:
            return entrypoints[name]
        seen.add(name)
        name = bases[name]
    raise DeployError(f"{dockerfile}: stage {stage!r} declares no exec-form ENTRYPOINT, nor do its parents")


def tests_command(extra: Sequence[str] = (), dockerfile: Path = DOCKERFILE) -> list[str]:
    """The ``tests`` image's command, with this interpreter for ``python`` (the image's is the venv's)."""
    cmd = stage_entrypoint(dockerfile, "tests")
    if cmd[0] in ("python", "python3"):
        cmd = [sys.executable, *cmd[1:]]
    return [*cmd, *extra]


def run_tests(
    deployment: LocalDeployment, extra: Sequence[str] = (), timeout: float = TEST_RUN_TIMEOUT
) -> list[int]:
    """Run the tests command once per replica (output to our stdout); returns the exit codes."""
    codes: list[int] = []
    cmd = tests_command(extra)
    for i, replica in enumerate(deployment.replicas):
        env = {**os.environ, **deployment.env(i), "PYTHONUNBUFFERED": "1"}
        print(f"\n== {replica.name}: {' '.join(cmd)}", flush=True)
        print(f"   GMMGRASP_URL={env['GMMGRASP_URL']} GMMGRASP_ZENOH_CONNECT={env['GMMGRASP_ZENOH_CONNECT']}")
        t0 = time.monotonic()
        popen = subprocess.Popen(cmd, env=env, cwd=ROOT, start_new_session=True)
        proc = Proc(name=f"tests-{replica.name}", popen=popen, log_path=deployment.log_dir / "-")
        try:
            code = popen.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            print(f"== {replica.name}: tests still running after {timeout} s, killed", flush=True)
            code = 124
        finally:
            stop_group(proc)
        print(f"== {replica.name}: exit {code} in {time.monotonic() - t0:.1f} s", flush=True)
        codes.append(code)
        for r in deployment.replicas:  # a replica that died under test is a failure even if pytest passed
            if not r.proc.alive():
                raise DeployError(f"{r.name} exited during the tests:\n{r.proc.log()[-4000:]}")
    return codes


# ------------------------------------------------------------------------------------ CLI
app = typer.Typer(add_completion=False, no_args_is_help=True, help=__doc__)

ReplicasOpt = Annotated[int, typer.Option("--replicas", min=1, help="service replicas")]
TablesOpt = Annotated[Path, typer.Option("--tables-dir", help="folder with <robot>.npz")]
LogsOpt = Annotated[Path | None, typer.Option("--log-dir", help="process logs (default: a temp dir)")]
ReadyOpt = Annotated[float, typer.Option("--ready-timeout", help="bound on start-up per replica, in [s]")]


class _TerminatedError(Exception):
    """SIGINT or SIGTERM, turned into an exception so ``finally`` blocks tear the deployment down."""


def _raise_on_signals() -> None:
    """Install the handlers explicitly: a shell starts background jobs with SIGINT ignored."""

    def handler(_sig: int, _frame: object) -> None:
        raise _TerminatedError

    if threading.current_thread() is threading.main_thread():
        for sig in (signal.SIGINT, signal.SIGTERM):
            signal.signal(sig, handler)


@app.command()
def up(
    replicas: ReplicasOpt = 2,
    tables_dir: TablesOpt = SHIPPED_TABLES,
    log_dir: LogsOpt = None,
    ready_timeout: ReadyOpt = START_TIMEOUT,
) -> None:
    """Start the router and replicas, print their environment, run until Ctrl-C or SIGTERM."""
    _raise_on_signals()
    t0 = time.monotonic()
    try:
        with local_deployment(replicas, tables_dir, log_dir, ready_timeout) as deployment:
            print(f"# ready in {time.monotonic() - t0:.1f} s; Ctrl-C stops everything", flush=True)
            print(deployment.describe(), flush=True)
            while True:
                for r in deployment.replicas:
                    if not r.proc.alive():
                        raise DeployError(f"{r.name} exited:\n{r.proc.log()[-4000:]}")
                if not deployment.router.alive():
                    raise DeployError(f"zenoh router exited:\n{deployment.router.log()[-4000:]}")
                time.sleep(0.5)
    except (KeyboardInterrupt, _TerminatedError):
        print("# stopped", flush=True)
    except DeployError as exc:
        typer.echo(f"local_deploy: {exc}", err=True)
        raise typer.Exit(code=1) from None


@app.command("router", hidden=True)
def router_command(
    endpoint: Annotated[str, typer.Argument(help="listen endpoint, e.g. tcp/127.0.0.1:7447")],
    config_file: Annotated[Path, typer.Option("--config", help="router config")] = ROUTER_CONFIG,
) -> None:
    """Run the Zenoh router of the deployment (the child process ``up`` and ``test`` start)."""
    run_router(endpoint, config_file)


@app.command(context_settings={"allow_extra_args": True, "ignore_unknown_options": True})
def test(
    ctx: typer.Context,
    replicas: ReplicasOpt = 2,
    tables_dir: TablesOpt = SHIPPED_TABLES,
    log_dir: LogsOpt = None,
    ready_timeout: ReadyOpt = START_TIMEOUT,
    timeout: Annotated[float, typer.Option("--timeout", help="bound on each test run, in [s]")] = (
        TEST_RUN_TIMEOUT
    ),
) -> None:
    """Start the deployment, run the tests image's command against each replica; exit 1 if any failed.

    Arguments after ``--`` are appended to the pytest command (e.g. ``-- -k "not fuzz"``).
    """
    _raise_on_signals()
    t0 = time.monotonic()
    try:
        with local_deployment(replicas, tables_dir, log_dir, ready_timeout) as deployment:
            print(f"# ready in {time.monotonic() - t0:.1f} s", flush=True)
            print(deployment.describe(), flush=True)
            codes = run_tests(deployment, list(ctx.args), timeout)
    except (KeyboardInterrupt, _TerminatedError):
        typer.echo("local_deploy: interrupted", err=True)
        raise typer.Exit(code=130) from None
    except DeployError as exc:
        typer.echo(f"local_deploy: {exc}", err=True)
        raise typer.Exit(code=1) from None
    print(f"# exit codes {codes}, {time.monotonic() - t0:.1f} s in total", flush=True)
    raise typer.Exit(code=0 if all(c == 0 for c in codes) else 1)


if __name__ == "__main__":
    app()
