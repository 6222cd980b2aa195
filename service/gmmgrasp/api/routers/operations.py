"""``POST /v1/robots/{robot}/<op>``: one route per entry of ``boundary.catalog.OPERATIONS``.

Each route reads its body (``read_body``: 415 unless JSON, large bodies vetted in a worker process)
and runs the operation where ``Operation.pool_for`` says: inline on the event loop, on the compute
pool, or on the bounded plan pool (503 when full), where a client that hangs up cancels its job.

The route takes the robot's name and the request and reads the service state itself instead of
through ``RobotDep`` / ``LimitsDep`` / ``PoolsDep``: FastAPI's resolution of those five dependencies
cost about 0.1 ms of every call, as much as a one-pose reachability query and its conversions. The
OpenAPI document is the same (the path parameter is ``deps.RobotName``).
"""

from __future__ import annotations

import time
from collections.abc import Callable, Coroutine, Sequence
from typing import Any

from fastapi import APIRouter, Request
from pydantic import BaseModel

from gmmgrasp.api.body import json_body, read_body
from gmmgrasp.api.deps import RobotName, get_state
from gmmgrasp.api.errors import problem_responses
from gmmgrasp.api.offload import run_cancellable, run_on
from gmmgrasp.boundary import catalog
from gmmgrasp.boundary.catalog import Operation

Endpoint = Callable[..., Coroutine[Any, Any, BaseModel]]


def endpoint(op: Operation) -> Endpoint:
    """The route function of ``op``."""

    async def serve(robot: RobotName, request: Request) -> BaseModel:
        received_at = time.perf_counter()  # a plan's time budget counts from here, queue wait included
        state = get_state(request)
        loaded = state.registry.get(robot)  # an unknown name: 404 listing the served ones
        limits, pools = state.settings.limits, state.pools
        body = await read_body(request, op.request, loaded, limits)
        pool = op.pool_for(body)
        if pool == "inline":
            return op.run(loaded, body, limits)
        if pool == "compute":
            return await run_on(pools.compute, op.run, loaded, body, limits)
        return await run_cancellable(
            request,
            pools.plan,
            op.name,
            lambda cancel: op.run(loaded, body, limits, received_at=received_at, cancel=cancel),
        )

    serve.__name__ = serve.__qualname__ = op.operation_id
    return serve


def operations_router(ops: Sequence[Operation] | None = None) -> APIRouter:
    """A router with the route of each of ``ops`` (default: ``catalog.OPERATIONS``, read now), in order
    (the OpenAPI document lists them so)."""
    router = APIRouter()
    for op in catalog.OPERATIONS if ops is None else ops:
        router.add_api_route(
            op.path,
            endpoint(op),
            methods=["POST"],
            name=op.operation_id,
            response_model=op.response,
            summary=op.summary,
            description=op.description,
            responses=problem_responses(*op.problems),
            openapi_extra=json_body(op.request),
            tags=[op.tag],
        )
    return router
