"""Large request bodies are vetted in worker processes, so a flood never holds the service's GIL.

``wire.decode_request`` bounds what a body costs by its bytes, but that cost is spent in
pydantic-core and ``bytes.count``, which hold the GIL: a 2 MB body of a million tiny elements held
it for ~100 ms, and every thread of the service waited (the event loop too: ``/livez`` p99 376 ms
during floods, issue 13). A worker thread does not help; another process does.

``BodyVetter.decode`` therefore runs the checks that need no parse here first (``wire.check_values``:
size, value count and shape, in short GIL holds or none), then decodes a body of at most
``inline_bytes`` and ``inline_values`` JSON values where it is called, and any other in a worker
process. What decoding costs follows the values, not the bytes (a 16 KiB body of 10,000 empty mesh
vertices is 30,000 validation issues, ~25 ms), so the value bound keeps an inline decode to a few ms
while a 100-pose reachability body (1,600 values, 8-21 kB) never waits for a worker. A body the
worker refuses is refused with the worker's error (413 / 422, as ``decode_request`` raises it), and
the service's own process never parses it; a body the worker accepts comes back as the decoded model
(pickled: the service unpickles it instead of decoding the body a second time). The worker processes
start on the first large body (or ``warm()``, in the background); a worker that dies is replaced and
its body decoded here. Jobs in flight are bounded (``workers + queue``): a full vetter is a 503
(``ServiceBusyError``), like a full plan pool.

A worker exits when the service process does, however it ends (``_exit_with_service``): the
forkserver hands every worker the write end of its own "alive" pipe, so a worker blocked on its job
queue kept the forkserver, itself and multiprocessing's resource tracker alive after a SIGKILLed
service (orphans with PPID 1). ``PR_SET_PDEATHSIG`` would not do: a worker's parent is the
forkserver, which outlives the service for as long as a worker does.
"""

from __future__ import annotations

import asyncio
import gc
import logging
import multiprocessing
import os
import queue
import select
import threading
import time
from concurrent.futures import Future, ProcessPoolExecutor
from concurrent.futures.process import BrokenProcessPool
from typing import Any, TypeVar

from pydantic import BaseModel

from gmmgrasp.errors import GmmGraspError, ServiceBusyError
from gmmgrasp.mesh_wire import Split
from gmmgrasp.settings import Limits
from gmmgrasp.wire import MESH_MODELS, check_values, count_values, decode_request, decode_split

M = TypeVar("M", bound=BaseModel)

log = logging.getLogger("gmmgrasp.vetting")

#: Blocks of ``mesh_wire.BLOCK`` mesh items the compiled pass could not prove that the service process
#: validates one by one when it decodes a large mesh body itself (``decode_meshes``): one block is 1-5 ms
#: of GIL (1024 items of three issues each: 3072 issues); a body with more goes to a vetting process.
#: A flood's blocks past its listed issues are counted in the pass, not validated (``mesh_json``).
FAST_UNPROVEN = 1
#: Blocks left unproven that a vetting process still decodes from the split (``decode_meshes``); more,
#: and it decodes the body as usual.
WORKER_UNPROVEN = 16

#: What a worker sends back for a refused body: the error's class, message args and attributes.
_Refusal = tuple[type[GmmGraspError], tuple[Any, ...], dict[str, Any]]
#: What a worker sends back: the decoded model of an accepted body, or the refusal.
_Verdict = BaseModel | _Refusal


def _vet(
    model: type[BaseModel], raw: bytes, limits: Limits, dof: int | None, parts: Split | None = None
) -> _Verdict | None:
    """In a worker process: the ``model`` that ``raw`` decodes to, else the error it raised; with
    ``parts`` (``mesh_json.split`` of the body, made lean in the service: ``raw`` is then
    ``Split.lean``'s bytes), the model or error ``wire.decode_split`` gives, or ``None`` where it
    declines (the service sends the whole body then).

    ``raw`` passed ``check_values`` in the service already. The error travels as its parts: the
    package's errors take keyword or differently named arguments, which ``pickle``'s default
    ``cls(*args)`` cannot rebuild.

    The garbage collector is off meanwhile: a decode makes up to ~10^5 containers at once (a 2.9 MB
    mesh body: 80,000 dicts) and frees them all by reference count, and the collections their
    allocation set off, which found no cycle, doubled the parse's CPU time (37 -> 80 ms)."""
    parsed: list[Any] = []
    gc.disable()
    try:
        verdict: _Verdict | None = (
            decode_split(model, raw, parts, limits, dof=dof)
            if parts is not None
            else decode_request(model, raw, limits, dof=dof, checked=True, spare=parsed.append)
        )
    except GmmGraspError as exc:
        verdict = type(exc), exc.args, dict(vars(exc))
    finally:
        gc.enable()
    if _sweeper.is_alive():  # a worker process (elsewhere, no sweeper: freed here)
        _litter.put(parsed)  # its only reference now (the decode's frame is gone, with any traceback)
    return verdict


#: A worker's parsed bodies, freed by its ``_sweep`` thread while the worker sends its answer and waits
#: for the next body, not before the answer (the 80,000 dicts of the largest mesh: ~7 ms).
_litter: queue.SimpleQueue[list[Any]] = queue.SimpleQueue()


def _sweep() -> None:
    while True:
        _litter.get().clear()


#: Started by a worker's initializer (``_exit_with_service``).
_sweeper = threading.Thread(target=_sweep, name="gmmgrasp-vetting-sweep", daemon=True)


def _rebuild(refusal: _Refusal) -> GmmGraspError:
    cls, args, attrs = refusal
    exc = cls.__new__(cls)
    Exception.__init__(exc, *args)
    vars(exc).update(attrs)
    return exc


def _ready() -> bool:
    return True


#: [s] how often a worker without ``os.pidfd_open`` (not Linux) checks that the service still runs
_POLL_SERVICE = 0.5


def _exit_with_service(service_pid: int) -> None:
    """Worker initializer: a daemon thread that ends this worker when process ``service_pid`` ends, and
    one that frees parsed bodies (``_sweep``)."""
    threading.Thread(
        target=_watch_service, args=(service_pid,), name="gmmgrasp-vetting-watch", daemon=True
    ).start()
    _sweeper.start()


def _watch_service(service_pid: int) -> None:
    """Return never: ``os._exit`` once ``service_pid`` has ended (already gone: at once).

    Linux: a pidfd, readable when the process ends (no polling); elsewhere ``os.kill(pid, 0)`` every
    ``_POLL_SERVICE`` seconds. ``os._exit``: the worker may be mid-decode, and nothing of it is worth
    flushing."""
    try:
        fd = os.pidfd_open(service_pid)
    except ProcessLookupError:
        os._exit(0)
    except (AttributeError, OSError):  # no pidfds here (not Linux, or an old kernel): poll
        while True:
            try:
                os.kill(service_pid, 0)
            except ProcessLookupError:
                os._exit(0)
            except PermissionError:  # exists, another user's: our service is gone, its pid reused
                os._exit(0)
            time.sleep(_POLL_SERVICE)
    select.select([fd], [], [])
    os._exit(0)


class BodyVetter:
    """Decodes request bodies: those over ``inline_bytes`` or ``inline_values`` JSON values (``,`` and
    ``:`` bytes) in ``workers`` processes.

    ``workers=0`` decodes every body in the calling thread (no processes)."""

    def __init__(
        self, workers: int, queue: int, inline_bytes: int, retry_after: float, inline_values: int = 2048
    ) -> None:
        self.workers = workers
        self.inline_bytes = inline_bytes
        self.inline_values = inline_values
        self.retry_after = retry_after
        self.capacity = workers + queue
        self._slots = threading.BoundedSemaphore(max(1, self.capacity))
        self._lock = threading.Lock()
        self._executor: ProcessPoolExecutor | None = None
        self._closed = False

    def _pool(self) -> ProcessPoolExecutor:
        with self._lock:
            if self._closed:
                raise RuntimeError("the body vetter is shut down")
            if self._executor is None:
                # forkserver: children are forked from a fresh server process, never from this one
                # (its Zenoh and HTTP threads); the server preloads the decoder once.
                ctx = multiprocessing.get_context("forkserver")
                ctx.set_forkserver_preload(["gmmgrasp.wire"])
                self._executor = ProcessPoolExecutor(
                    max_workers=self.workers,
                    mp_context=ctx,
                    initializer=_exit_with_service,
                    initargs=(os.getpid(),),
                )
            return self._executor

    def _reset(self, broken: ProcessPoolExecutor) -> None:
        with self._lock:
            if self._executor is broken:
                self._executor = None
        broken.shutdown(wait=False, cancel_futures=True)

    def warm(self) -> threading.Thread | None:
        """Start the worker processes now, in a background thread (the forkserver's import of the
        decoder takes seconds on a busy machine), instead of on the first large body."""
        if self.workers == 0:
            return None
        thread = threading.Thread(target=self._warm, name="gmmgrasp-vetting-warm", daemon=True)
        thread.start()
        return thread

    def _warm(self) -> None:
        try:
            self._pool().submit(_ready).result()
        except Exception as exc:  # shut down meanwhile, or a worker that cannot start: the next body says
            log.warning("body vetting workers did not start: %s", exc)

    def needs_worker(self, raw: bytes) -> bool:
        """Whether ``decode`` would send ``raw`` (passing ``check_values``) to a worker: O(1) for a body
        over ``inline_bytes`` or no longer than ``inline_values`` (a body holds fewer ``,`` and ``:``
        bytes than bytes: a one-pose query's, by default), else its values counted (at most ~0.1 ms)."""
        if self.workers == 0 or len(raw) > self.inline_bytes:
            return self.workers > 0
        return len(raw) > self.inline_values and count_values(raw) > self.inline_values

    def _inline(self, size: int, values: int) -> bool:
        return self.workers == 0 or (size <= self.inline_bytes and values <= self.inline_values)

    def submit(
        self, model: type[BaseModel], raw: bytes, limits: Limits, dof: int | None, parts: Split | None = None
    ) -> Future[_Verdict | None] | None:
        """Start vetting ``raw`` in a worker (from ``parts`` and its lean bytes when split: ``raw`` is
        not sent); ``None`` when no worker can (it died: decode here).

        Raises ``ServiceBusyError`` when ``workers + queue`` bodies are already being vetted."""
        if not self._slots.acquire(blocking=False):
            raise ServiceBusyError(
                f"the body vetter is full ({self.capacity} large bodies in flight); retry later",
                retry_after=self.retry_after,
                pool="bodies",  # gmmgrasp_pool_rejected{pool="bodies"}
            )
        pool = self._pool()
        try:
            if parts is None:
                future = pool.submit(_vet, model, raw, limits, dof)
            else:
                lean_raw, lean = parts.lean(raw)
                future = pool.submit(_vet, model, lean_raw, limits, dof, lean)
        except BrokenProcessPool:
            self._slots.release()
            self._reset(pool)
            return None
        except BaseException:
            self._slots.release()
            raise
        future.add_done_callback(lambda _f: self._slots.release())
        return future

    def outcome(self, model: type[M], future: Future[_Verdict | None] | None) -> M | None:
        """The decoded model of an accepted body (``future`` done), or raise the error of a refused one;
        ``None``: no worker vetted it (it died, or declined a split: send the body)."""
        if future is None:
            return None
        try:
            verdict = future.result()
            if verdict is None:
                return None
        except BrokenProcessPool:  # the worker died (killed, out of memory): decode here instead
            log.warning("a body vetting worker died; decoding that body in the service process")
            if self._executor is not None:
                self._reset(self._executor)
            return None
        if isinstance(verdict, model):
            return verdict
        if isinstance(verdict, BaseModel):  # not possible: the worker decodes the model it is given
            raise TypeError(f"a vetting worker returned {type(verdict).__name__}, not {model.__name__}")
        raise _rebuild(verdict)

    def decode(self, model: type[M], raw: bytes, limits: Limits, *, dof: int | None = None) -> M:
        """``decode_request(model, raw, ...)``, a large ``raw`` decoded in a worker (blocking).

        The size, value-count and shape checks run here first (``wire.check_values``: scans in short
        GIL holds, or none), so a body they refuse is not copied to a worker."""
        values = check_values(model, raw, limits, dof=dof)
        if self._inline(len(raw), values):
            return decode_request(model, raw, limits, dof=dof, checked=True)
        fast, parts = self.decode_meshes(model, raw, limits, dof)
        if fast is not None:
            return fast
        decoded = self.outcome(model, self.submit(model, raw, limits, dof, parts))
        if decoded is None and parts is not None:  # the split declined: the whole body
            decoded = self.outcome(model, self.submit(model, raw, limits, dof))
        return decoded if decoded is not None else decode_request(model, raw, limits, dof=dof, checked=True)

    async def decode_async(
        self, model: type[M], raw: bytes, limits: Limits, *, dof: int | None = None, values: int | None = None
    ) -> M:
        """``decode`` for the event loop: a small body checked and decoded in place (at most
        ``inline_bytes``, ``inline_values``: a few ms), a large one checked in a thread and decoded in a
        worker (the loop is free meanwhile). ``values``: the body's ``,`` and ``:`` bytes, if counted."""
        parts: Split | None = None
        if self.workers == 0 or len(raw) <= self.inline_bytes:
            values = check_values(model, raw, limits, dof=dof, values=values)
            if not self._inline(len(raw), values):  # (a small body of many values: a mesh's, maybe)
                fast, parts = await asyncio.to_thread(self.decode_meshes, model, raw, limits, dof)
                if fast is not None:
                    return fast
        else:
            counted, (fast, parts) = await asyncio.to_thread(
                self._checked_meshes, model, raw, limits, dof, values
            )
            if fast is not None:
                return fast
            values = counted
        if self._inline(len(raw), values):
            return decode_request(model, raw, limits, dof=dof, checked=True)
        for split in (parts, None) if parts is not None else (None,):  # a declined split: the body
            future = self.submit(model, raw, limits, dof, split)
            if future is not None:
                await asyncio.wait((asyncio.wrap_future(future),))
            decoded = self.outcome(model, future)
            if decoded is not None:
                return decoded
        return await asyncio.to_thread(decode_request, model, raw, limits, dof=dof, checked=True)

    def decode_meshes(
        self, model: type[M], raw: bytes, limits: Limits, dof: int | None
    ) -> tuple[M | None, Split | None]:
        """``raw`` (passing ``check_values``, too large to decode here) decoded here when its mesh lists
        can be read from its bytes (``mesh_json.split``, compiled, the GIL released) and what is left is
        small (at most ``inline_bytes`` and ``inline_values``, and ``FAST_UNPROVEN`` blocks of mesh
        items to validate one by one): (the model, ``None``). Else (``None``, the split for a vetting
        process to decode from, or ``None``: decode the body as usual). The verdict, issues and count
        are ``decode_request``'s (``wire.decode_split``)."""
        if model not in MESH_MODELS:
            return None, None
        from gmmgrasp import mesh_json  # numba: not imported by the vetting processes

        parts = mesh_json.split(raw, limits.max_mesh_vertices, limits.max_mesh_triangles, WORKER_UNPROVEN)
        if parts is None:
            return None, None
        if (
            sum(len(draft.unproven) for draft in parts.drafts) > FAST_UNPROVEN
            or len(parts.skeleton) > self.inline_bytes
            or count_values(parts.skeleton) > self.inline_values
        ):
            return None, parts
        return decode_split(model, raw, parts, limits, dof=dof), None

    def _checked_meshes(
        self, model: type[M], raw: bytes, limits: Limits, dof: int | None, values: int | None
    ) -> tuple[int, tuple[M | None, Split | None]]:
        """``check_values`` and then ``decode_meshes`` (in one thread of the event loop's)."""
        counted = check_values(model, raw, limits, dof=dof, values=values)
        return counted, self.decode_meshes(model, raw, limits, dof)

    def shutdown(self, wait: bool = True) -> None:
        with self._lock:
            self._closed = True
            executor, self._executor = self._executor, None
        if executor is not None:
            executor.shutdown(wait=wait, cancel_futures=True)
