"""``POST /v1/robots/{robot}/<op>``: one route per entry of ``boundary.catalog.OPERATIONS``.

Each route reads its body (``read_body``: 415 unless JSON, large bodies vetted in a worker process)
and runs the operation where ``Operation.pool_for`` says: inline on the event loop, on the compute
pool, or on the bounded plan pool (503 when full), where a client that hangs up cancels its job.

The route takes the robot's name and the request and reads the service state itself instead of
through ``RobotDep`` / ``LimitsDep`` / ``PoolsDep``: FastAPI's resolution of those five dependencies
cost about 0.1 ms of every call, as much as a one-pose reachability query and its conversions. The
OpenAPI document is the same (the path parameter is ``deps.RobotName``).

FastAPI documents each route from its endpoint's signature and ``response_model``, as any route, but
``OperationRoute`` serves it with the endpoint alone (FastAPI's ``route_class`` hook): the robot
taken from the path, the answer serialised once by its model (``model_dump_json``, as over Zenoh).
FastAPI's generic handler would solve the two parameters as dependencies, then validate the answer
against ``response_model`` again and serialise it: about 50 us of a one-pose reachability call
(``bench/service.py``'s floor section), for the same bytes.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Coroutine, Sequence
from typing import Any

from fastapi import APIRouter, Request, Response
from fastapi.routing import APIRoute
from pydantic import BaseModel

from gmmgrasp.api.body import json_body, read_body
from gmmgrasp.api.deps import RobotName, get_state
from gmmgrasp.api.errors import problem_responses
from gmmgrasp.api.offload import run_cancellable, run_on
from gmmgrasp.boundary import catalog
from gmmgrasp.boundary.catalog import Operation

Endpoint = Callable[..., Coroutine[Any, Any, Response]]


def endpoint(op: Operation) -> Endpoint:
    """The route function of ``op``."""

    async def serve(robot: RobotName, request: Request) -> Response:
        answer = await _answer(robot, request)
        return Response(answer.model_dump_json().encode(), media_type="application/json")

    async def _answer(robot: str, request: Request) -> BaseModel:
        received_at = time.perf_counter()  # a plan's time budget counts from here, queue wait included
        state = get_state(request)
        loaded = state.registry.get(robot)  # an unknown name: 404 listing the served ones
        limits, pools = state.settings.limits, state.pools
        body = await read_body(request, op.request, loaded, limits)
        pool = op.pool_for(body)
        if pool == "inline":
            return op.run(loaded, body, limits)
        if pool != "plan":
            return await run_on(pools.named(pool), op.run, loaded, body, limits)
        return await run_cancellable(
            request,
            pools.plan,
            op.name,
            lambda cancel: op.run(loaded, body, limits, received_at=received_at, cancel=cancel),
        )

    serve.__name__ = serve.__qualname__ = op.operation_id
    return serve


class OperationRoute(APIRoute):
    """A catalog operation's route: documented by FastAPI from its endpoint, served by the endpoint alone
    (``serve(robot, request)`` gets the path's robot name; its answer is the response)."""

    def get_route_handler(self) -> Callable[[Request], Coroutine[Any, Any, Response]]:
        serve: Endpoint = self.endpoint

        async def handle(request: Request) -> Response:
            return await serve(request.path_params["robot"], request)

        return handle


def operations_router(ops: Sequence[Operation] | None = None) -> APIRouter:
    """A router with the route of each of ``ops`` (default: ``catalog.OPERATIONS``, read now), in order
    (the OpenAPI document lists them so)."""
    router = APIRouter(route_class=OperationRoute)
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
