"""Prometheus metrics: requests and latency per route, plus domain counters shared by both adapters."""

from __future__ import annotations

import gc
import time
from typing import Any

from prometheus_client import CollectorRegistry, Counter, Gauge, Histogram
from prometheus_client.gc_collector import GCCollector

#: One registry for the process; ``/metrics`` renders it. Not the global default registry, so
#: importing this module twice (tests) or a library's own metrics cannot clash with ours.
REGISTRY = CollectorRegistry(auto_describe=True)
GCCollector(registry=REGISTRY)  # python_gc_{objects_collected,objects_uncollectable,collections}_total

_LATENCY_BUCKETS = (0.0005, 0.001, 0.002, 0.005, 0.01, 0.025, 0.05, 0.1, 0.25, 0.5, 1.0, 2.5, 5.0, 10.0)

HTTP_REQUESTS = Counter(
    "gmmgrasp_http_requests",
    "HTTP requests by route (operationId), method and status",
    ["method", "route", "status"],
    registry=REGISTRY,
)
HTTP_LATENCY = Histogram(
    "gmmgrasp_http_request_duration_seconds",
    "HTTP request latency by route (operationId), in [s]",
    ["method", "route"],
    buckets=_LATENCY_BUCKETS,
    registry=REGISTRY,
)
EVENT_LOOP_LAG = Histogram(
    "gmmgrasp_event_loop_lag_seconds",
    "How late the HTTP event loop woke from a 50 ms sleep: what every request waits while the loop is "
    "busy or waits for the GIL, in [s]",
    buckets=(0.0005, 0.001, 0.002, 0.005, 0.01, 0.025, 0.05, 0.1, 0.25, 0.5, 1.0),
    registry=REGISTRY,
)
ZENOH_REQUESTS = Counter(
    "gmmgrasp_zenoh_requests",
    "Zenoh queries and pub/sub requests by operation and outcome",
    ["op", "transport", "outcome"],
    registry=REGISTRY,
)
ZENOH_LATENCY = Histogram(
    "gmmgrasp_zenoh_request_duration_seconds",
    "Zenoh request handling latency by operation, in [s]",
    ["op"],
    buckets=_LATENCY_BUCKETS,
    registry=REGISTRY,
)
IK_CALLS = Counter(
    "gmmgrasp_ik_calls",
    "IK solves requested through the ik operation, by robot and outcome",
    ["robot", "outcome"],
    registry=REGISTRY,
)
PLAN_IK_CALLS = Counter(
    "gmmgrasp_plan_ik_calls",
    "IK solves made inside plan requests, by robot",
    ["robot"],
    registry=REGISTRY,
)
PLAN_OUTCOMES = Counter(
    "gmmgrasp_plan_outcomes",
    "Plan results by robot and reason code (success or the failure reason)",
    ["robot", "reason"],
    registry=REGISTRY,
)
MOTION_OUTCOMES = Counter(
    "gmmgrasp_motion_outcomes",
    "Motion results by robot, goal type and reason code (success or the failure reason)",
    ["robot", "goal", "reason"],
    registry=REGISTRY,
)
POSES_QUERIED = Counter(
    "gmmgrasp_reachability_poses",
    "Poses answered by the reachability operation, by robot",
    ["robot"],
    registry=REGISTRY,
)
GRASPS_SAMPLED = Counter(
    "gmmgrasp_grasps_sampled",
    "Grasps returned by the grasps operation, by robot and sampler",
    ["robot", "sampler"],
    registry=REGISTRY,
)
TABLES_LOADED = Gauge(
    "gmmgrasp_tables_loaded",
    "Reachability tables loaded (1) or not (0), by robot",
    ["robot"],
    registry=REGISTRY,
)
WARM_UP_DONE = Gauge(
    "gmmgrasp_warm_up_done",
    "1 once the start-up warm-up (kernels, collision models; gmmgrasp.warmup) has ended, else 0",
    registry=REGISTRY,
)
WARM_UP_SECONDS = Gauge(
    "gmmgrasp_warm_up_seconds",
    "Wall time the start-up warm-up took, in [s] (0 until it ends)",
    registry=REGISTRY,
)
POOL_IN_FLIGHT = Gauge(
    "gmmgrasp_pool_in_flight",
    "Jobs running or waiting in a worker pool",
    ["pool"],
    registry=REGISTRY,
)
POOL_REJECTED = Counter(
    "gmmgrasp_pool_rejected",
    "Jobs refused because a bounded pool was full (503)",
    ["pool"],
    registry=REGISTRY,
)
CANCEL_LATENCY = Histogram(
    "gmmgrasp_cancel_latency_seconds",
    "Plans and motions whose HTTP client hung up: time from the disconnect to the job's end (its pool "
    "slot free), by operation, in [s]",
    ["op"],
    buckets=(0.001, 0.005, 0.01, 0.025, 0.05, 0.1, 0.25, 0.5, 1.0, 2.5, 5.0, 10.0),
    registry=REGISTRY,
)


_CHILDREN: dict[tuple[int, tuple[str, ...]], Any] = {}


def labelled(metric: Counter | Histogram | Gauge, *values: str) -> Any:
    """``metric.labels(*values)``, kept per label set: ``labels`` checks and joins the values and takes a
    lock on every call (~2 us, three or four times in a request), for a child that never changes.
    ``Any``: the child's class (``inc``, ``observe``, ``set``) is the metric's own."""
    key = (id(metric), values)
    child = _CHILDREN.get(key)
    if child is None:
        child = _CHILDREN[key] = metric.labels(*values)
    return child


GC_PAUSE = Histogram(
    "gmmgrasp_gc_pause_seconds",
    "Cyclic garbage collections by generation: the time each held the GIL (every thread waits), in [s]",
    ["generation"],
    buckets=_LATENCY_BUCKETS,
    registry=REGISTRY,
)

_GC_PAUSE_BY_GENERATION = {generation: GC_PAUSE.labels(str(generation)) for generation in range(3)}
_gc_started = [0.0]  # the running collection's start (collections never overlap: they hold the GIL)


def _time_collection(phase: str, info: dict[str, int]) -> None:
    if phase == "start":
        _gc_started[0] = time.perf_counter()
    else:
        _GC_PAUSE_BY_GENERATION[info["generation"]].observe(time.perf_counter() - _gc_started[0])


def observe_gc_pauses() -> None:
    """Time every collection of the cyclic GC into ``GC_PAUSE`` (``gc.callbacks``; once per process).

    prometheus-client's ``GCCollector`` counts collections but not how long they take, which is what
    stalls a server: a collection holds the GIL throughout."""
    if _time_collection not in gc.callbacks:
        gc.callbacks.append(_time_collection)
