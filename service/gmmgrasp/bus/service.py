"""The Zenoh side of the service: queryables, request/result pub/sub, liveliness, table status.

One ``ZenohBus`` owns the session and everything declared on it; ``close()`` undeclares it all.
Handlers call the same ``operations`` as HTTP. Cheap operations (robots, info, reachability) run
inside Zenoh's callback thread (lowest latency); IK goes to the quick pool, grasps to the compute
pool, plans, motions and base placements to the bounded plan pool, which replies ``service-busy``
(the 503 problem) when full. Every failure goes back as ``reply_err`` (queries) or a result with
encoding ``application/problem+json`` (pub/sub) carrying the same RFC 9457 problem JSON as HTTP.
"""

from __future__ import annotations

import logging
import threading
import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from functools import partial
from typing import Any

import zenoh
from pydantic import BaseModel, ValidationError

from gmmgrasp import operations
from gmmgrasp.boundary import catalog, metrics
from gmmgrasp.boundary.catalog import Operation, PoolName
from gmmgrasp.boundary.problems import problem_from_error, problem_from_validation, problem_internal
from gmmgrasp.bus import keys
from gmmgrasp.bus.config import config_from_settings
from gmmgrasp.bus.fastpath import small_reachability_rows
from gmmgrasp.errors import GmmGraspError, InvalidInputError, LimitExceededError
from gmmgrasp.pools import BoundedPool, WorkPools
from gmmgrasp.registry import LoadedRobot, Registry
from gmmgrasp.schemas import Problem, TableStatus
from gmmgrasp.settings import Limits, Settings

log = logging.getLogger("gmmgrasp.bus")

_PROBLEM_ENCODING = zenoh.Encoding(keys.PROBLEM_ENCODING)


@dataclass(frozen=True)
class FastWay:
    """An inline operation's fast way through a small plain payload (``bus.fastpath``): ``decode``
    reads it (``None``: not one, decode it the general way), ``run`` answers what it read exactly as
    the operation answers the request the general decoding gives. Always inline: it takes fewer
    poses than the catalog's offload bound."""

    decode: Callable[[bytes, Limits], Any]
    run: Callable[[LoadedRobot, Any, Limits], bytes]  # the answer's JSON, as ``model_dump_json`` gives it


@dataclass(frozen=True)
class BusOperation:
    """How the bus serves one per-robot operation: a catalog entry, or the bus's own ``info``."""

    request_model: type[BaseModel] | None  # None: the payload is ignored (info)
    run: Callable[..., BaseModel]  # (loaded, request, limits, **timing); plans also take received_at
    pool: PoolName
    pool_for: Callable[[BaseModel], PoolName] | None = None  # the catalog's offload policy
    fast: FastWay | None = None  # an inline operation's fast way through small plain payloads

    @classmethod
    def of(cls, op: Operation) -> BusOperation:
        return cls(op.request, op.run, op.pool, op.pool_for, _FAST.get(op.name))

    def pool_of(self, request: BaseModel | None) -> PoolName:
        return self.pool_for(request) if self.pool_for is not None and request is not None else self.pool


#: The operations with a fast way through small payloads (``BusOperation.fast``).
_FAST = {"reachability": FastWay(small_reachability_rows, operations.reachability_json_of_rows)}


def _info(loaded: LoadedRobot, _request: Any, _limits: Limits) -> BaseModel:
    return operations.robot_info(loaded)


def default_operations() -> dict[str, BusOperation]:
    """The per-robot operations served on ``gmmgrasp/v1/<robot>/<op>``: ``info`` and the catalog's."""
    ops = {op.name: BusOperation.of(op) for op in catalog.OPERATIONS}
    return {"info": BusOperation(None, _info, "inline"), **ops}


class _Reply:
    """Where an answer goes: a query (reply / reply_err) or a pub/sub result key (put)."""

    def __init__(
        self, bus: ZenohBus, query: zenoh.Query | None, result_key: str | None, reply_key: str
    ) -> None:
        self.bus = bus
        self.query = query
        self.result_key = result_key
        self.reply_key = reply_key

    def ok(self, body: bytes) -> None:
        try:
            if self.query is not None:
                self.query.reply(self.reply_key, body, encoding=zenoh.Encoding.APPLICATION_JSON)
                self.query.drop()  # finalise now: the querier's get() completes without waiting
            elif self.result_key is not None:
                self.bus.put(self.result_key, body, keys.JSON_ENCODING)
        except zenoh.ZError as exc:  # the querier went away or the session is closing
            log.debug("reply on %s dropped: %s", self.reply_key, exc)

    def err(self, problem: Problem) -> None:
        body = problem.model_dump_json(exclude_none=True).encode()
        try:
            if self.query is not None:
                self.query.reply_err(body, encoding=_PROBLEM_ENCODING)
                self.query.drop()
            elif self.result_key is not None:
                self.bus.put(self.result_key, body, keys.PROBLEM_ENCODING)
        except zenoh.ZError as exc:
            log.debug("error reply on %s dropped: %s", self.reply_key, exc)


class ZenohBus:
    """Owns the Zenoh session of a service process and everything declared on it."""

    def __init__(
        self,
        settings: Settings,
        registry: Registry,
        pools: WorkPools,
        ops: Mapping[str, BusOperation] | None = None,
        *,
        table_status_period: float = 5.0,
    ) -> None:
        self.settings = settings
        self.registry = registry
        self.pools = pools
        self.ops = dict(ops) if ops is not None else default_operations()
        self.table_status_period = table_status_period
        self._session: zenoh.Session | None = None
        self._declared: list[Any] = []
        self._publishers: dict[str, zenoh.Publisher] = {}
        self._stop = threading.Event()
        self._status_thread: threading.Thread | None = None
        self._put_lock = threading.Lock()

    # ----------------------------------------------------------------- lifecycle
    @property
    def is_up(self) -> bool:
        """The session is open and, in client mode, connected to at least one router.

        A client session stays open while its router is down (it keeps trying to reconnect), but
        nothing it declares is reachable then: not ready.
        """
        session = self._session
        if session is None or session.is_closed():
            return False
        if self.settings.zenoh_mode == "client":
            try:
                return any(True for _ in session.info.routers_zid())
            except zenoh.ZError:  # closing under us
                return False
        return True

    @property
    def zid(self) -> str:
        if self._session is None:
            raise RuntimeError("bus not started")
        return str(self._session.zid())

    def start(self) -> ZenohBus:
        """Open the session and declare queryables, subscribers, tokens; publish table status."""
        if self._session is not None:
            return self
        session = zenoh.open(config_from_settings(self.settings))
        self._session = session
        try:
            zid = str(session.zid())
            self._declared.append(session.declare_queryable(keys.ROBOTS, self._on_robots, complete=True))
            self._declared.append(session.liveliness().declare_token(keys.liveliness(zid)))
            for loaded in self.registry:
                name = loaded.name
                for op in self.ops:
                    self._declared.append(
                        session.declare_queryable(
                            keys.operation(name, op), self._query_handler(loaded, op), complete=True
                        )
                    )
                self._declared.append(
                    session.declare_subscriber(keys.requests(name), self._request_handler(loaded))
                )
                self._declared.append(
                    session.declare_queryable(
                        keys.table(name), self._table_query_handler(loaded), complete=True
                    )
                )
                self._publishers[name] = session.declare_publisher(
                    keys.table(name), encoding=zenoh.Encoding.APPLICATION_JSON
                )
                self._declared.append(session.liveliness().declare_token(keys.robot_liveliness(name, zid)))
            self.publish_table_status()
            self._status_thread = threading.Thread(
                target=self._status_loop, name="gmmgrasp-table-status", daemon=True
            )
            self._status_thread.start()
        except BaseException:
            self.close()
            raise
        log.info("zenoh bus up: zid=%s mode=%s", zid, self.settings.zenoh_mode)
        return self

    def close(self) -> None:
        """Undeclare everything and close the session (idempotent)."""
        self._stop.set()
        if self._status_thread is not None:
            self._status_thread.join(timeout=2.0)
            self._status_thread = None
        for pub in self._publishers.values():
            _quietly(pub.undeclare)
        self._publishers.clear()
        for entity in reversed(self._declared):
            _quietly(entity.undeclare)
        self._declared.clear()
        if self._session is not None:
            _quietly(self._session.close)
            self._session = None

    def __enter__(self) -> ZenohBus:
        return self.start()

    def __exit__(self, *_exc: object) -> None:
        self.close()

    # ----------------------------------------------------------------- publications
    def put(self, key: str, body: bytes, encoding: str) -> None:
        session = self._session
        if session is None or session.is_closed():
            return
        with self._put_lock:
            session.put(key, body, encoding=encoding)

    def table_status(self, loaded: LoadedRobot) -> TableStatus:
        return TableStatus(
            robot=loaded.name,
            loaded=loaded.table is not None,
            service_id=self.zid,
            table=operations.table_info(loaded),
        )

    def publish_table_status(self) -> None:
        """Publish every robot's table status once."""
        for loaded in self.registry:
            pub = self._publishers.get(loaded.name)
            if pub is not None:
                pub.put(self.table_status(loaded).model_dump_json().encode())

    def _status_loop(self) -> None:
        while not self._stop.wait(self.table_status_period):
            try:
                self.publish_table_status()
            except zenoh.ZError as exc:  # session closing under us: stop quietly
                log.debug("table status publication stopped: %s", exc)
                return

    # ----------------------------------------------------------------- handlers
    def _on_robots(self, query: zenoh.Query) -> None:
        reply = _Reply(self, query, None, keys.ROBOTS)
        self._serve(reply, "robots", "query", lambda: operations.list_robots(self.registry))

    def _table_query_handler(self, loaded: LoadedRobot) -> Callable[[zenoh.Query], None]:
        key = keys.table(loaded.name)

        def handler(query: zenoh.Query) -> None:
            self._serve(_Reply(self, query, None, key), "table", "query", lambda: self.table_status(loaded))

        return handler

    def _query_handler(self, loaded: LoadedRobot, op: str) -> Callable[[zenoh.Query], None]:
        key = keys.operation(loaded.name, op)

        def handler(query: zenoh.Query) -> None:
            payload = query.payload
            self._dispatch(
                loaded,
                op,
                payload.to_bytes() if payload is not None else b"",
                _Reply(self, query, None, key),
                "query",
            )

        return handler

    def _request_handler(self, loaded: LoadedRobot) -> Callable[[zenoh.Sample], None]:
        def handler(sample: zenoh.Sample) -> None:
            parts = str(sample.key_expr).split("/")
            op, request_id = parts[-2], parts[-1]
            if not keys.valid_request_id(request_id):
                # A wildcard id (``*``, ``**``, ``$*``) would publish the result to every client's
                # result key: drop the request; nothing is published.
                log.warning(
                    "dropped a request on %s: the request id must match %s",
                    sample.key_expr,
                    keys.REQUEST_ID.pattern,
                )
                metrics.ZENOH_REQUESTS.labels(op="invalid", transport="pubsub", outcome="dropped").inc()
                return
            reply = _Reply(
                self, None, keys.result(loaded.name, request_id), keys.result(loaded.name, request_id)
            )
            if op not in self.ops:
                reply.err(problem_from_error(_unknown_operation(op, self.ops), instance=str(sample.key_expr)))
                metrics.ZENOH_REQUESTS.labels(op="unknown", transport="pubsub", outcome="error").inc()
                return
            self._dispatch(loaded, op, sample.payload.to_bytes(), reply, "pubsub")

        return handler

    def _dispatch(self, loaded: LoadedRobot, op: str, payload: bytes, reply: _Reply, transport: str) -> None:
        spec = self.ops[op]
        limits = self.settings.limits
        if spec.fast is not None and not self.pools.bodies.needs_worker(payload):
            read = spec.fast.decode(payload, limits)
            if read is not None:  # a small plain request: answered inline
                self._serve(reply, op, transport, partial(spec.fast.run, loaded, read, limits))
                return
        # a plan's time budget counts from here, so time queued for a plan worker is part of it
        timing: dict[str, float] = {"received_at": time.perf_counter()} if spec.pool == "plan" else {}

        def decoded() -> BaseModel | None:
            if len(payload) > limits.max_body_bytes:
                raise LimitExceededError("max_body_bytes", limits.max_body_bytes, len(payload))
            if spec.request_model is None:
                return None
            return self.pools.bodies.decode(spec.request_model, payload, limits, dof=loaded.robot.dof)

        def run(request: BaseModel | None) -> BaseModel:
            return spec.run(loaded, request, limits, **timing)

        # A large payload is vetted in a worker process (pools.bodies); waiting for it inline would
        # hold Zenoh's callback thread, and every query behind it: a compute thread waits instead.
        where = spec.pool
        work: Callable[[], BaseModel]
        if spec.pool == "inline" and not self.pools.bodies.needs_worker(payload):
            try:
                request = decoded()
            except Exception as exc:  # answered as any failure of the work is (problem, metrics)
                self._serve(reply, op, transport, partial(_reraise, exc))
                return
            where = spec.pool_of(request)  # the catalog's policy: a large batch goes to compute
            work = partial(run, request)
        else:
            where = "compute" if spec.pool == "inline" else spec.pool
            work = lambda: run(decoded())  # noqa: E731  # decoded on the worker thread
        if where == "inline":
            self._serve(reply, op, transport, work)
            return
        pool: BoundedPool = self.pools.named(where)
        try:
            pool.submit(self._serve, reply, op, transport, work)
        except GmmGraspError as exc:  # the pool is full: service-busy
            metrics.POOL_REJECTED.labels(pool.name).inc()
            metrics.ZENOH_REQUESTS.labels(op=op, transport=transport, outcome="error").inc()
            reply.err(problem_from_error(exc, instance=reply.reply_key))

    def _serve(self, reply: _Reply, op: str, transport: str, work: Callable[[], BaseModel | bytes]) -> None:
        t0 = time.perf_counter()
        outcome = "ok"
        try:
            answer = work()  # a model, or a fast way's JSON
            body = answer if isinstance(answer, bytes) else answer.model_dump_json().encode()
        except ValidationError as exc:
            outcome = "error"
            reply.err(
                problem_from_validation(
                    [dict(e) for e in exc.errors(include_url=False)], instance=reply.reply_key
                )
            )
        except GmmGraspError as exc:
            outcome = "error"
            reply.err(problem_from_error(exc, instance=reply.reply_key))
        except Exception:
            outcome = "error"
            log.exception("unhandled error serving %s over zenoh", op)
            reply.err(problem_internal(instance=reply.reply_key))
        else:
            reply.ok(body)
        finally:
            metrics.labelled(metrics.ZENOH_REQUESTS, op, transport, outcome).inc()
            metrics.labelled(metrics.ZENOH_LATENCY, op).observe(time.perf_counter() - t0)


def _reraise(exc: Exception) -> BaseModel:
    raise exc


def _unknown_operation(op: str, ops: Mapping[str, BusOperation]) -> GmmGraspError:
    return InvalidInputError(f"unknown operation {op!r}; valid operations: {', '.join(ops)}", field="op")


def _quietly(fn: Callable[[], object]) -> None:
    try:
        fn()
    except Exception as exc:  # closing: an entity already gone is fine
        log.debug("ignored while closing the bus: %s", exc)
