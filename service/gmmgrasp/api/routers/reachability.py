"""``/v1/robots/{robot}/reachability``: calibrated reachability of a batch of TCP poses."""

from __future__ import annotations

from fastapi import APIRouter, Request
from fastapi.exceptions import RequestValidationError
from pydantic import ValidationError

from gmmgrasp import operations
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
    openapi_extra={
        "requestBody": {
            "required": True,
            "content": {"application/json": {"schema": {"$ref": "#/components/schemas/ReachabilityRequest"}}},
        }
    },
)
async def query_reachability(
    robot: RobotDep, request: Request, limits: LimitsDep, pools: PoolsDep
) -> ReachabilityResponse:
    # The body is validated from the raw bytes (pydantic's JSON parser) instead of json.loads +
    # validation of Python objects: the same model and errors, ~1 ms less for 1000 poses.
    try:
        body = ReachabilityRequest.model_validate_json(await request.body())
    except ValidationError as exc:
        raise RequestValidationError(
            [{**e, "loc": ("body", *e["loc"])} for e in exc.errors(include_url=False)]
        ) from None
    if len(body.poses) <= INLINE_POSES:
        return operations.reachability(robot, body, limits)
    return await run_on(pools.compute, operations.reachability, robot, body, limits)
