"""``/v1/robots/{robot}/base-placement``: where a mobile base should stand, on the bounded plan pool."""

from __future__ import annotations

import time

from fastapi import APIRouter, Request

from gmmgrasp import operations
from gmmgrasp.api.body import json_body, read_body
from gmmgrasp.api.deps import LimitsDep, PoolsDep, RobotDep
from gmmgrasp.api.errors import problem_responses
from gmmgrasp.api.offload import run_cancellable
from gmmgrasp.schemas import BasePlacementRequest, BasePlacementResponse

router = APIRouter(prefix="/robots/{robot}", tags=["planning"])


@router.post(
    "/base-placement",
    name="place_base",
    response_model=BasePlacementResponse,
    summary="Rank mobile-base poses in a floor region from which the arm can grasp the object",
    description="Every pose is in one map frame (floor z = 0). Candidate bases (a coarse grid over the "
    "`region` x yaws, refined around the best) clear of the `floor_obstacles` are scored against candidate "
    "grasps of the object in one batched table query, no IK; the best are then verified with IK, goal "
    "collision and approach checks, and the first placement is one that passed. No placement is a 200 "
    "with `success: false` and a `reason` (`empty_region`, `region_blocked`, `out_of_reach`, "
    "`not_verified`); bad input is a 422, a request over a bound a 413, a full planning pool a 503 with "
    "Retry-After. A robot whose spec has no `mobile_base` needs `footprint` and `mount_height`.",
    responses=problem_responses(404, 409, 413, 422, 503),
    openapi_extra=json_body(BasePlacementRequest),
)
async def place_base(
    robot: RobotDep, request: Request, limits: LimitsDep, pools: PoolsDep
) -> BasePlacementResponse:
    received_at = time.perf_counter()  # the time budget counts from here, queue wait included
    body = await read_body(request, BasePlacementRequest, robot, limits)
    return await run_cancellable(
        request,
        pools.plan,
        "base-placement",
        lambda cancel: operations.base_placement(robot, body, limits, received_at=received_at, cancel=cancel),
    )
