"""Unversioned operational endpoints: ``/livez``, ``/readyz``, ``/metrics``."""

from __future__ import annotations

from fastapi import APIRouter, Response
from fastapi.responses import JSONResponse
from prometheus_client import CONTENT_TYPE_LATEST, generate_latest

from gmmgrasp.api.deps import StateDep
from gmmgrasp.boundary import metrics
from gmmgrasp.schemas import Health

router = APIRouter(tags=["health"])


@router.get("/livez", name="livez", response_model=Health, summary="Liveness: the process answers")
async def livez() -> Health:
    """Always 200 while the event loop runs; cheap by design (no locks, no domain calls)."""
    return Health(status="ok")


@router.get(
    "/readyz",
    name="readyz",
    response_model=Health,
    summary="Readiness: tables loaded and the Zenoh bus up",
    responses={503: {"model": Health, "description": "not ready; `checks` says what is missing"}},
)
async def readyz(state: StateDep) -> Response:
    checks = {
        "robots_loaded": len(state.registry) > 0,
        "tables_loaded": (not state.settings.require_tables)
        or state.registry.tables_loaded == len(state.registry),
    }
    if state.settings.zenoh_enabled:
        checks["bus_up"] = state.bus is not None and state.bus.is_up
    ok = all(checks.values())
    body = Health(status="ok" if ok else "unavailable", checks=checks)
    return JSONResponse(body.model_dump(), status_code=200 if ok else 503)


@router.get(
    "/metrics",
    name="metrics",
    summary="Prometheus metrics (text exposition format)",
    response_class=Response,
    responses={200: {"content": {CONTENT_TYPE_LATEST.split(";")[0]: {"schema": {"type": "string"}}}}},
)
async def prometheus_metrics(state: StateDep) -> Response:
    metrics.POOL_IN_FLIGHT.labels("plan").set(state.pools.plan.in_flight)
    metrics.POOL_IN_FLIGHT.labels("compute").set(state.pools.compute.in_flight)
    metrics.POOL_IN_FLIGHT.labels("quick").set(state.pools.quick.in_flight)
    return Response(generate_latest(metrics.REGISTRY), media_type=CONTENT_TYPE_LATEST)
