"""The per-robot operations with a request body, once: both adapters are derived from this table.

An ``Operation`` names what HTTP and Zenoh need alike: the name (the HTTP path segment under
``/v1/robots/{robot}/`` and the Zenoh key chunk of ``gmmgrasp/v1/<robot>/<name>``), the request and
response models, the domain function in ``operations.py``, the pool it runs on (``pool_for``: the
one offload policy) and its documentation. ``api/routers/operations.py`` makes one FastAPI route of
each entry, ``bus/service.py`` one queryable and one pub/sub request key.

A new operation: its models (``schemas.py``), its domain function (``operations.py``), one entry
in ``OPERATIONS``, tests.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, Literal

from pydantic import BaseModel

from gmmgrasp import operations
from gmmgrasp.schemas import (
    BasePlacementRequest,
    BasePlacementResponse,
    GraspsRequest,
    GraspsResponse,
    IKRequest,
    IKResponse,
    MotionRequest,
    MotionResponse,
    PlanRequest,
    PlanResponse,
    ReachabilityRequest,
    ReachabilityResponse,
)

#: Where an operation runs. ``inline``: on the adapter's own thread (the event loop, Zenoh's
#: callback thread), for calls of microseconds; ``quick``: the quick pool (IK: a millisecond or less,
#: never queued behind grasps); ``compute``: the compute pool (grasps, large batches); ``plan``: the
#: bounded plan pool (503 when full), whose jobs also get ``received_at`` (their time budget counts
#: from the request's arrival) and ``cancel`` (set when the client goes away).
PoolName = Literal["inline", "quick", "compute", "plan"]

#: A reachability batch up to this size is answered inline: a query costs microseconds per pose,
#: less than the hop to a worker thread. Larger batches go to the compute pool.
INLINE_POSES = 256


@dataclass(frozen=True)
class Operation:
    """One operation of a robot, as both adapters serve it."""

    name: str
    operation_id: str  # the OpenAPI operationId (FastAPI route name)
    request: type[BaseModel]
    response: type[BaseModel]
    run: Callable[..., BaseModel]  # (loaded, request, limits); plan-pool jobs also received_at, cancel
    pool: PoolName
    tag: str
    summary: str
    description: str
    problems: tuple[int, ...]  # the HTTP problem statuses it documents
    #: For an ``inline`` operation: whether a decoded request is still small enough to run inline.
    inline_if: Callable[[Any], bool] | None = None

    def pool_for(self, request: BaseModel) -> PoolName:
        """The pool ``request`` runs on (an inline operation's large request goes to ``compute``)."""
        if self.pool == "inline" and self.inline_if is not None and not self.inline_if(request):
            return "compute"
        return self.pool

    @property
    def path(self) -> str:
        """The HTTP path under ``/v1``."""
        return f"/robots/{{robot}}/{self.name}"


def _few_poses(request: ReachabilityRequest) -> bool:
    return len(request.poses) <= INLINE_POSES


OPERATIONS: tuple[Operation, ...] = (
    Operation(
        name="reachability",
        operation_id="query_reachability",
        request=ReachabilityRequest,
        response=ReachabilityResponse,
        run=operations.reachability,
        pool="inline",
        inline_if=_few_poses,
        tag="reachability",
        summary="Reachability of a batch of TCP poses (base frame)",
        description="Columnar answer: index i of every list belongs to poses[i].",
        problems=(404, 409, 413, 422, 503),
    ),
    Operation(
        name="grasps",
        operation_id="sample_grasps",
        request=GraspsRequest,
        response=GraspsResponse,
        run=operations.grasps,
        pool="compute",
        tag="grasps",
        summary="Sample N grasps for an object (gmm: reachable first)",
        description="Give `object` (a cylinder or box template, with the robot's gripper unless `gripper` "
        "overrides it) or `tsrs` (TSRs in the object frame), never both.",
        problems=(404, 409, 413, 422, 503),
    ),
    Operation(
        name="ik",
        operation_id="solve_ik",
        request=IKRequest,
        response=IKResponse,
        run=operations.ik,
        pool="quick",
        tag="kinematics",
        summary="IK for one TCP pose in the base frame",
        description="An unreachable pose is a 200 with `success: false` and the best residual found.",
        problems=(404, 422, 413, 503),
    ),
    Operation(
        name="plan",
        operation_id="plan_grasp",
        request=PlanRequest,
        response=PlanResponse,
        run=operations.plan,
        pool="plan",
        tag="planning",
        summary="Plan a collision-free trajectory to a grasp of the object",
        description="Grasps (gmm by default) -> IK -> collision-free goal -> pre-grasp and straight approach "
        "-> RRT-Connect -> JointTrajectory. A plan that fails is a 200 with `success: false` and a `reason` "
        "code; bad input is a 422 and a full planning pool a 503 with Retry-After. A client that hangs up "
        "cancels its plan.",
        problems=(404, 409, 413, 422, 503),
    ),
    Operation(
        name="motion",
        operation_id="plan_motion",
        request=MotionRequest,
        response=MotionResponse,
        run=operations.motion,
        pool="plan",
        tag="planning",
        summary="Plan a collision-free trajectory to a joint, pose or TSR goal",
        description="Exactly one goal (`type`: `joints`, `pose` or `tsrs`) -> goal configurations (IK for "
        "poses and TSRs) -> collision checks -> RRT-Connect to any of them -> JointTrajectory. The optional "
        "`target` is a held object only the hand may touch. A motion that fails is a 200 with `success: "
        "false` and a `reason` code; bad input is a 422, a request over a bound a 413 and a full planning "
        "pool a 503 with Retry-After. A client that hangs up cancels its motion.",
        problems=(404, 413, 422, 503),
    ),
    Operation(
        name="base-placement",
        operation_id="place_base",
        request=BasePlacementRequest,
        response=BasePlacementResponse,
        run=operations.base_placement,
        pool="plan",
        tag="planning",
        summary="Rank mobile-base poses in a floor region from which the arm can grasp the object",
        description="Every pose is in one map frame (floor z = 0). Candidate bases (a coarse grid over the "
        "`region` x yaws, refined around the best) clear of the `floor_obstacles` are scored against "
        "candidate grasps of the object in one batched table query, no IK; the best are then verified "
        "with IK, goal collision and approach checks, and the first placement is one that passed. No "
        "placement is a 200 with `success: false` and a `reason` (`empty_region`, `region_blocked`, "
        "`out_of_reach`, `not_verified`); bad input is a 422, a request over a bound a 413, a full "
        "planning pool a 503 with Retry-After. A robot whose spec has no `mobile_base` needs `footprint` "
        "and `mount_height`.",
        problems=(404, 409, 413, 422, 503),
    ),
)
