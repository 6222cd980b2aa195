"""``gmmgrasp serve``: load robots and tables (fail fast), then run HTTP (uvicorn) and Zenoh together."""

from __future__ import annotations

import ctypes
import gc
import logging
import os
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

import uvicorn
from fastapi import FastAPI

from gmmgrasp import jsonscan, warmup
from gmmgrasp.api.app import create_app
from gmmgrasp.api.auth import KeyConfigError, is_loopback, key_ring
from gmmgrasp.api.protocol import protocol_class
from gmmgrasp.boundary import metrics
from gmmgrasp.bus.service import ZenohBus
from gmmgrasp.errors import GmmGraspError
from gmmgrasp.pools import WorkPools
from gmmgrasp.registry import Registry, load_registry
from gmmgrasp.settings import DEFAULT_TABLES_DIR, Settings

log = logging.getLogger("gmmgrasp.serve")

#: glibc's mallopt parameter number for the mmap threshold (malloc.h).
_M_MMAP_THRESHOLD = -3
#: Allocations from this size on get their own mapping, returned to the OS when freed, in [bytes].
MMAP_THRESHOLD = 1 << 20


def process_age_s() -> float:
    """Wall seconds since this process started (Linux ``/proc``: to 10 ms; elsewhere since this module
    was imported)."""
    try:
        start_ticks = int(Path("/proc/self/stat").read_text().rsplit(")", 1)[1].split()[19])
        uptime = float(Path("/proc/uptime").read_text().split()[0])
    except (OSError, ValueError, IndexError):
        return time.monotonic() - _IMPORTED
    return max(uptime - start_ticks / os.sysconf("SC_CLK_TCK"), 0.0)


_IMPORTED = time.monotonic()


@dataclass
class StartPhases:
    """Wall and CPU seconds since the process started at the end of each step of a start, for the log
    line ``serve`` writes before it listens: where a slow start spends its time (CPU below the wall
    time is waiting: for a core on a loaded machine, or for I/O)."""

    marks: list[tuple[str, float, float]] = field(default_factory=list)

    def mark(self, step: str) -> None:
        self.marks.append((step, process_age_s(), time.process_time()))

    def line(self) -> str:
        steps = ", ".join(f"{step} {wall:.2f} / {cpu:.2f}" for step, wall, cpu in self.marks)
        return f"start phases, s since the process started (wall / CPU): {steps}"


class StartupError(Exception):
    """The service refused to start; the message names the file and the check that failed."""


def load_for_serving(settings: Settings, *, warm: bool = True, phases: StartPhases | None = None) -> Registry:
    """Load robots, kinematics and tables; with ``warm``, run the warm-ups (``gmmgrasp.warmup``) here,
    so the first request is fast. ``phases`` is marked after the tables and after the warm-up."""
    phases = phases or StartPhases()
    try:
        registry = load_registry(
            served_tables_dirs(settings),
            settings.robots,
            require_tables=settings.require_tables,
            specs_dir=settings.robot_specs_dir,
        )
    except GmmGraspError as exc:
        raise StartupError(f"refusing to start: {exc}") from exc
    phases.mark("tables")
    if warm:
        warmup.warm_up(registry)
        phases.mark("warm-up")
    return registry


def served_tables_dirs(settings: Settings) -> list[Path]:
    """Where tables are looked up: ``tables_dir`` first, then the shipped ``tables/`` (unless
    ``shipped_tables`` is off), so a folder of your own tables adds robots to the shipped ones."""
    dirs = [settings.tables_dir]
    if settings.shipped_tables and settings.tables_dir.resolve() != DEFAULT_TABLES_DIR.resolve():
        dirs.append(DEFAULT_TABLES_DIR)
    return dirs


@dataclass
class Service:
    """A running service process: registry, pools, bus, HTTP server; ``close()`` stops all of it."""

    settings: Settings
    registry: Registry
    pools: WorkPools
    bus: ZenohBus | None
    #: the warm-up thread (setting ``warm_up = "background"``), once ``start_warm_up`` started it
    warm_up: warmup.BackgroundWarmUp | None = None

    def start_warm_up(self) -> None:
        """The warm-ups in a background thread, when the settings leave them until after ready (with the
        body-vetting processes and the body scan's kernel, which ``build_service`` starts otherwise)."""
        if self.settings.warm_up == "background" and self.warm_up is None:
            self.pools.bodies.warm()
            self.warm_up = warmup.start_in_background(
                self.registry, first=[jsonscan.warm_up], then=[release_start_up_libraries]
            )

    def close(self) -> None:
        if self.bus is not None:
            self.bus.close()
        self.pools.shutdown(wait=False)


def return_freed_arrays_to_the_os() -> bool:
    """Fix glibc's mmap threshold at ``MMAP_THRESHOLD`` (whether it could: glibc only).

    By default glibc raises the threshold after the first large block is freed (up to 32 MiB), so the
    temporaries of the table loads then come from the heap and stay there as holes after they are
    freed. With the threshold fixed, every large array is its own mapping and goes back to the OS:
    ~40 MB less RSS for the three shipped tables (``bench/memory.py``), at the cost of a page fault per
    4 KiB on arrays over 1 MiB, which no hot path allocates per request.
    """
    try:
        libc = ctypes.CDLL("libc.so.6")
    except OSError:  # not glibc (musl, macOS): keep the allocator's defaults
        return False
    return bool(libc.mallopt(_M_MMAP_THRESHOLD, MMAP_THRESHOLD))


#: Shared libraries a serving process runs only while it starts: LLVM (llvmlite: compiling and loading
#: numba kernels, all loaded by the warm-up) and assimp (reading the robots' meshes).
START_UP_LIBRARIES = ("libllvmlite.so", "libassimp.so")
#: madvise's advice to drop pages from this process (Linux: re-read from the file at the next touch).
_MADV_DONTNEED = 4


def release_start_up_libraries(names: tuple[str, ...] = START_UP_LIBRARIES) -> float:
    """Drop this process's resident pages of ``names``' unmodified read-only mappings; the MB dropped.

    LLVM's static initialisers and the kernel loads touch about 70 MB of libllvmlite's code and
    constants, which serving from loaded kernels never runs again (``bench/memory.py``). Only mappings
    without write permission and without a private (copy-on-write) page are dropped: their pages are the
    file's, so the next touch (a kernel compiled or loaded later) reads them back from it unchanged.
    Linux only (``/proc/self/smaps``, glibc's ``madvise``); elsewhere nothing is dropped.
    """
    try:
        libc = ctypes.CDLL("libc.so.6", use_errno=True)
        text = Path("/proc/self/smaps").read_text()
    except OSError:
        return 0.0
    madvise = libc.madvise
    madvise.argtypes = [ctypes.c_void_p, ctypes.c_size_t, ctypes.c_int]
    dropped_kb = 0
    mapping: list[str] = []
    private_kb = rss_kb = 0

    def drop() -> None:
        nonlocal dropped_kb
        if len(mapping) < 6 or "w" in mapping[1] or private_kb or not rss_kb:
            return
        if Path(mapping[5]).name.split(".so")[0] + ".so" not in names:
            return
        lo, hi = (int(x, 16) for x in mapping[0].split("-"))
        if madvise(lo, hi - lo, _MADV_DONTNEED) == 0:
            dropped_kb += rss_kb

    for line in text.splitlines():
        key, _, value = line.partition(" ")
        if "-" in key and not key.endswith(":"):  # a mapping's header: range perms offset dev inode path
            drop()
            mapping, private_kb, rss_kb = line.split(), 0, 0
        elif key == "Rss:":
            rss_kb = int(value.split()[0])
        elif key in ("Private_Dirty:", "Anonymous:"):
            private_kb += int(value.split()[0])
    drop()
    return dropped_kb / 1024.0


def build_service(settings: Settings, phases: StartPhases | None = None) -> Service:
    """Everything but the HTTP server loop: tables loaded, bus started (when enabled); ``phases``
    marked after each step."""
    phases = phases or StartPhases()
    return_freed_arrays_to_the_os()  # before the tables load (their temporaries are large)
    # LLVM's pages the imports touched (its initialisers) go before the tables load, and again after
    # the warm-up those it needed: the start's peak RSS stays lower (bench/memory.py: 413 -> 394 MB)
    release_start_up_libraries()
    registry = load_for_serving(settings, warm=settings.warm_up == "before-ready", phases=phases)
    pools = WorkPools(settings.pools)
    if settings.warm_up != "background":  # else Service.start_warm_up, after ready
        pools.bodies.warm()  # the body-vetting processes start while the rest starts up
        jsonscan.warm_up()  # the body shape scan's kernel, compiled or loaded now, not on the first request
        phases.mark("vetting")
        if settings.warm_up == "before-ready":
            log.info("start-up libraries released: %.0f MB", release_start_up_libraries())
    bus = None
    if settings.zenoh_enabled:
        try:
            bus = ZenohBus(settings, registry, pools).start()
        except Exception as exc:  # zenoh raises ZError (an Exception) for bad endpoints or ports in use
            pools.shutdown(wait=False)
            raise StartupError(f"refusing to start: zenoh session failed to open: {exc}") from exc
        phases.mark("bus")
    return Service(settings=settings, registry=registry, pools=pools, bus=bus)


def uvicorn_config(app: FastAPI, settings: Settings) -> uvicorn.Config:
    """uvicorn's settings for serving ``app`` (bench/service.py serves its floor route with them too)."""
    return uvicorn.Config(
        app,
        host=settings.host,
        port=settings.port,
        log_level=settings.log_level.lower(),
        access_log=False,  # metrics count every request; a log line per request costs latency
        http=protocol_class(settings.http_parser, settings.http_header_timeout),
        loop=settings.event_loop,
        lifespan="on",
        timeout_keep_alive=settings.http_keep_alive_timeout,
        limit_concurrency=settings.http_max_connections,
        h11_max_incomplete_event_size=settings.http_max_header_bytes,
    )


def serve(settings: Settings) -> None:
    """Run until SIGINT/SIGTERM; raises ``StartupError`` on a missing or corrupt table."""
    logging.basicConfig(
        level=settings.log_level.upper(), format="%(asctime)s %(levelname)s %(name)s: %(message)s"
    )
    sys.setswitchinterval(settings.gil_switch_interval)
    try:
        keys = key_ring(settings) if settings.http_enabled else None  # before the tables: fail fast
    except KeyConfigError as exc:
        raise StartupError(f"refusing to start: {exc}") from exc
    if keys is None and settings.http_enabled and not is_loopback(settings.host):
        log.warning(
            "HTTP on %s without API keys (GMMGRASP_AUTH__REQUIRED=false): anyone can call it", settings.host
        )
    phases = StartPhases()
    phases.mark("imports")
    service = build_service(settings, phases)
    try:
        if not settings.http_enabled:
            service.start_warm_up()
            freeze_start_up_objects(settings.gc_freeze)
            _wait_forever()
            return
        app = create_app(settings, service.registry, pools=service.pools, bus=service.bus)
        config = uvicorn_config(app, settings)
        robots = ", ".join(
            f"{r.name}{'' if r.table is not None else ' (no table)'}" for r in service.registry
        )
        print(
            f"gmmgrasp: serving {robots} on http://{settings.host}:{settings.port}"
            + (f" and zenoh {settings.zenoh_mode} {service.bus.zid}" if service.bus else ""),
            file=sys.stderr,
            flush=True,
        )
        service.start_warm_up()  # ready as soon as uvicorn listens: the warm-up does not gate /readyz
        phases.mark("app")
        log.info("%s", phases.line())
        freeze_start_up_objects(settings.gc_freeze)
        uvicorn.Server(config).run()
    finally:
        service.close()


def freeze_start_up_objects(freeze: bool = True) -> int:
    """With ``freeze``, collect once and move every object alive into the GC's permanent generation
    (``gc.freeze``): robots, tables, models and modules are read-only from here on, and a full
    collection no longer walks them (125,000 objects took 185-460 ms of GIL a collection on this
    2-core machine). Either way the GC's pauses are timed into ``gmmgrasp_gc_pause_seconds``.
    Returns the number of objects frozen."""
    metrics.observe_gc_pauses()
    if not freeze:
        return 0
    gc.collect()
    gc.freeze()
    frozen = gc.get_freeze_count()
    log.info("%d start-up objects frozen out of the cyclic GC", frozen)
    return frozen


def _wait_forever() -> None:
    import signal
    import threading

    stop = threading.Event()
    for sig in (signal.SIGINT, signal.SIGTERM):
        signal.signal(sig, lambda *_: stop.set())
    stop.wait()


def settings_with_overrides(
    *,
    host: str | None = None,
    port: int | None = None,
    tables_dir: Path | None = None,
    robots: list[str] | None = None,
    zenoh_mode: str | None = None,
    zenoh_listen: list[str] | None = None,
    zenoh_connect: list[str] | None = None,
    no_zenoh: bool = False,
    allow_missing_tables: bool = False,
    no_shipped_tables: bool = False,
) -> Settings:
    """``Settings`` from the environment, with command-line values taking precedence."""
    overrides: dict[str, object] = {
        k: v
        for k, v in {
            "host": host,
            "port": port,
            "tables_dir": tables_dir,
            "robots": robots or None,
            "zenoh_mode": zenoh_mode,
            "zenoh_listen": zenoh_listen or None,
            "zenoh_connect": zenoh_connect or None,
        }.items()
        if v is not None
    }
    if no_zenoh:
        overrides["zenoh_enabled"] = False
    if allow_missing_tables:
        overrides["require_tables"] = False
    if no_shipped_tables:
        overrides["shipped_tables"] = False
    return Settings(**overrides)  # type: ignore[arg-type]  # validated by pydantic at run time
