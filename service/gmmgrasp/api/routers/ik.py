"""``/v1/robots/{robot}/ik``: inverse kinematics for one TCP pose."""

from __future__ import annotations

from fastapi import APIRouter

from gmmgrasp import operations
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
)
async def solve_ik(robot: RobotDep, body: IKRequest, limits: LimitsDep, pools: PoolsDep) -> IKResponse:
    return await run_on(pools.compute, operations.ik, robot, body, limits)
