"""``/v1/robots/{robot}/grasps``: N grasps for an object from a template or explicit TSRs."""

from __future__ import annotations

from fastapi import APIRouter, Request

from gmmgrasp import operations
from gmmgrasp.api.body import json_body, read_body
from gmmgrasp.api.deps import LimitsDep, PoolsDep, RobotDep
from gmmgrasp.api.errors import problem_responses
from gmmgrasp.api.offload import run_on
from gmmgrasp.schemas import GraspsRequest, GraspsResponse

router = APIRouter(prefix="/robots/{robot}", tags=["grasps"])


@router.post(
    "/grasps",
    name="sample_grasps",
    response_model=GraspsResponse,
    summary="Sample N grasps for an object (gmm: reachable first)",
    description="Give `object` (a cylinder or box template, with the robot's gripper unless `gripper` "
    "overrides it) or `tsrs` (TSRs in the object frame), never both.",
    responses=problem_responses(404, 409, 413, 422, 503),
    openapi_extra=json_body(GraspsRequest),
)
async def sample_grasps(
    robot: RobotDep, request: Request, limits: LimitsDep, pools: PoolsDep
) -> GraspsResponse:
    body = await read_body(request, GraspsRequest, robot, limits)
    return await run_on(pools.compute, operations.grasps, robot, body, limits)
