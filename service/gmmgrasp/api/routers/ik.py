"""``/v1/robots/{robot}/ik``: inverse kinematics for one TCP pose."""

from __future__ import annotations

from fastapi import APIRouter, Request

from gmmgrasp import operations
from gmmgrasp.api.body import json_body, read_body
from gmmgrasp.api.deps import LimitsDep, PoolsDep, RobotDep
from gmmgrasp.api.errors import problem_responses
from gmmgrasp.api.offload import run_on
from gmmgrasp.schemas import IKRequest, IKResponse

router = APIRouter(prefix="/robots/{robot}", tags=["kinematics"])


@router.post(
    "/ik",
    name="solve_ik",
    response_model=IKResponse,
    summary="IK for one TCP pose in the base frame",
    description="An unreachable pose is a 200 with `success: false` and the best residual found.",
    responses=problem_responses(404, 422, 413, 503),
    openapi_extra=json_body(IKRequest),
)
async def solve_ik(robot: RobotDep, request: Request, limits: LimitsDep, pools: PoolsDep) -> IKResponse:
    body = await read_body(request, IKRequest, robot, limits)
    return await run_on(pools.compute, operations.ik, robot, body, limits)
