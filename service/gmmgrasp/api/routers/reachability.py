"""``/v1/robots/{robot}/reachability``: calibrated reachability of a batch of TCP poses."""

from __future__ import annotations

from fastapi import APIRouter, Request

from gmmgrasp import operations
from gmmgrasp.api.body import json_body, read_body
from gmmgrasp.api.deps import LimitsDep, PoolsDep, RobotDep
from gmmgrasp.api.errors import problem_responses
from gmmgrasp.api.offload import run_on
from gmmgrasp.schemas import ReachabilityRequest, ReachabilityResponse

router = APIRouter(prefix="/robots/{robot}", tags=["reachability"])

#: Batches up to this size are answered on the event loop: a query costs microseconds per pose,
#: less than the hop to a worker thread. Larger batches go to the compute pool.
INLINE_POSES = 256


@router.post(
    "/reachability",
    name="query_reachability",
    response_model=ReachabilityResponse,
    summary="Reachability of a batch of TCP poses (base frame)",
    description="Columnar answer: index i of every list belongs to poses[i].",
    responses=problem_responses(404, 409, 413, 422, 503),
    openapi_extra=json_body(ReachabilityRequest),
)
async def query_reachability(
    robot: RobotDep, request: Request, limits: LimitsDep, pools: PoolsDep
) -> ReachabilityResponse:
    body = await read_body(request, ReachabilityRequest, robot, limits)
    if len(body.poses) <= INLINE_POSES:
        return operations.reachability(robot, body, limits)
    return await run_on(pools.compute, operations.reachability, robot, body, limits)
