"""FastAPI dependencies as ``Annotated`` aliases: the service state, the registry, the robot, limits.

Each is an ``async def``: FastAPI runs a plain ``def`` dependency on its thread pool, and the hop
there and back cost more than everything else of a one-pose reachability request (about 0.25 ms a
dependency, four per request; ``bench/service.py``'s floor section). These only read the app state.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Annotated, Protocol

from fastapi import Depends, Path, Request

from gmmgrasp.pools import WorkPools
from gmmgrasp.registry import LoadedRobot, Registry
from gmmgrasp.settings import Limits, Settings


class BusStatus(Protocol):
    """What the HTTP side needs to know about the Zenoh bus (for ``/readyz``)."""

    @property
    def is_up(self) -> bool: ...


@dataclass
class ServiceState:
    """Everything a request handler may touch; one per app, stored on ``app.state.service``."""

    settings: Settings
    registry: Registry
    pools: WorkPools
    bus: BusStatus | None = None
    owns_pools: bool = field(default=False)


def get_state(request: Request) -> ServiceState:
    state: ServiceState = request.app.state.service
    return state


async def _state(request: Request) -> ServiceState:
    return get_state(request)


StateDep = Annotated[ServiceState, Depends(_state)]


async def get_registry(state: StateDep) -> Registry:
    return state.registry


RegistryDep = Annotated[Registry, Depends(get_registry)]


async def get_limits(state: StateDep) -> Limits:
    return state.settings.limits


LimitsDep = Annotated[Limits, Depends(get_limits)]


async def get_pools(state: StateDep) -> WorkPools:
    return state.pools


PoolsDep = Annotated[WorkPools, Depends(get_pools)]


#: The ``{robot}`` path parameter.
RobotName = Annotated[str, Path(description="robot name, as listed by GET /v1/robots", examples=["panda"])]


async def get_robot(robot: RobotName, registry: RegistryDep) -> LoadedRobot:
    """The served robot named in the path; unknown names are a 404 listing the valid ones."""
    return registry.get(robot)


RobotDep = Annotated[LoadedRobot, Depends(get_robot)]
