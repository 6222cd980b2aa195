"""``/v1/robots/{robot}/motion``: a trajectory to a joint, pose or TSR goal, on the bounded plan pool."""

from __future__ import annotations

import time

from fastapi import APIRouter, Request

from gmmgrasp import operations
from gmmgrasp.api.body import json_body, read_body
from gmmgrasp.api.deps import LimitsDep, PoolsDep, RobotDep
from gmmgrasp.api.errors import problem_responses
from gmmgrasp.api.offload import run_cancellable
from gmmgrasp.schemas import MotionRequest, MotionResponse

router = APIRouter(prefix="/robots/{robot}", tags=["planning"])


@router.post(
    "/motion",
    name="plan_motion",
    response_model=MotionResponse,
    summary="Plan a collision-free trajectory to a joint, pose or TSR goal",
    description="Exactly one goal (`type`: `joints`, `pose` or `tsrs`) -> goal configurations (IK for poses "
    "and TSRs) -> collision checks -> RRT-Connect to any of them -> JointTrajectory. The optional `target` "
    "is a held object only the hand may touch. A motion that fails is a 200 with `success: false` and a "
    "`reason` code; bad input is a 422, a request over a bound a 413 and a full planning pool a 503 with "
    "Retry-After. A client that hangs up cancels its motion.",
    responses=problem_responses(404, 413, 422, 503),
    openapi_extra=json_body(MotionRequest),
)
async def plan_motion(
    robot: RobotDep, request: Request, limits: LimitsDep, pools: PoolsDep
) -> MotionResponse:
    received_at = time.perf_counter()  # the time budget counts from here, queue wait included
    body = await read_body(request, MotionRequest, robot, limits)
    return await run_cancellable(
        request,
        pools.plan,
        "motion",
        lambda cancel: operations.motion(robot, body, limits, received_at=received_at, cancel=cancel),
    )
