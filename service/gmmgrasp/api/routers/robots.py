"""``/v1/robots``: the served robots, one robot's joints, frames, table and accuracy report."""

from __future__ import annotations

from fastapi import APIRouter

from gmmgrasp import operations
from gmmgrasp.api.deps import RegistryDep, RobotDep
from gmmgrasp.api.errors import problem_responses
from gmmgrasp.schemas import RobotInfo, RobotList

router = APIRouter(prefix="/robots", tags=["robots"])


@router.get("", name="list_robots", response_model=RobotList, summary="List robots and their tables")
async def list_robots(registry: RegistryDep) -> RobotList:
    return operations.list_robots(registry)


@router.get(
    "/{robot}",
    name="get_robot",
    response_model=RobotInfo,
    summary="One robot: joints, limits, frames, TCP, table and accuracy report",
    responses=problem_responses(404, 422),
)
async def get_robot(robot: RobotDep) -> RobotInfo:
    return operations.robot_info(robot)
