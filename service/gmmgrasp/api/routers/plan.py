"""``/v1/robots/{robot}/plan``: the full grasp plan, on the bounded plan pool (503 when full)."""

from __future__ import annotations

import time

from fastapi import APIRouter, Request

from gmmgrasp import operations
from gmmgrasp.api.body import json_body, read_body
from gmmgrasp.api.deps import LimitsDep, PoolsDep, RobotDep
from gmmgrasp.api.errors import problem_responses
from gmmgrasp.api.offload import run_cancellable
from gmmgrasp.schemas import PlanRequest, PlanResponse

router = APIRouter(prefix="/robots/{robot}", tags=["planning"])


@router.post(
    "/plan",
    name="plan_grasp",
    response_model=PlanResponse,
    summary="Plan a collision-free trajectory to a grasp of the object",
    description="Grasps (gmm by default) -> IK -> collision-free goal -> pre-grasp and straight approach "
    "-> RRT-Connect -> JointTrajectory. A plan that fails is a 200 with `success: false` and a `reason` "
    "code; bad input is a 422 and a full planning pool a 503 with Retry-After. A client that hangs up "
    "cancels its plan.",
    responses=problem_responses(404, 409, 413, 422, 503),
    openapi_extra=json_body(PlanRequest),
)
async def plan_grasp(robot: RobotDep, request: Request, limits: LimitsDep, pools: PoolsDep) -> PlanResponse:
    received_at = time.perf_counter()  # the time budget counts from here, queue wait included
    body = await read_body(request, PlanRequest, robot, limits)
    return await run_cancellable(
        request,
        pools.plan,
        "plan",
        lambda cancel: operations.plan(robot, body, limits, received_at=received_at, cancel=cancel),
    )
