"""The service's operations: ``(LoadedRobot, request model) -> response model``, shared by both adapters.

HTTP routers and Zenoh handlers call these and nothing else, so the two interfaces cannot drift:
same validation, same limits, same metrics, same answers. Everything here is synchronous and may
be CPU-heavy; the adapters decide which thread runs it (see ``pools``).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from gmmgrasp.api import metrics
from gmmgrasp.conversions import joint_vector, pose_to_matrix
from gmmgrasp.errors import LimitExceededError
from gmmgrasp.kinematics import IKOptions
from gmmgrasp.registry import LoadedRobot, Registry
from gmmgrasp.schemas import (
    GripperInfo,
    IKRequest,
    IKResponse,
    JointInfo,
    Pose,
    Quaternion,
    RobotInfo,
    RobotList,
    RobotSummary,
    TableInfo,
    Vector3,
)
from gmmgrasp.settings import Limits


def check_limit(bound: str, limit: float, got: float) -> None:
    """Raise ``LimitExceededError`` (413, naming ``bound``) when ``got > limit``."""
    if got > limit:
        raise LimitExceededError(bound, limit, got)


# ----------------------------------------------------------------------------------- robots


def _opt_int(meta: dict[str, Any], *keys: str) -> int | None:
    for k in keys:
        v = meta.get(k)
        if isinstance(v, int | float) and not isinstance(v, bool):
            return int(v)
    return None


def _opt_float(meta: dict[str, Any], *keys: str) -> float | None:
    for k in keys:
        v = meta.get(k)
        if isinstance(v, int | float) and not isinstance(v, bool):
            return float(v)
    return None


def table_info(loaded: LoadedRobot) -> TableInfo | None:
    """The wire description of a robot's loaded table (None without one)."""
    if loaded.table is None or loaded.table_path is None:
        return None
    meta: dict[str, Any] = dict(loaded.table.metadata)
    build = meta.get("build") if isinstance(meta.get("build"), dict) else {}
    rep = meta.get("representation")
    return TableInfo(
        file=loaded.table_path.name,
        sha256=loaded.table_sha256,
        format_version=_opt_int(meta, "format_version"),
        representation=str(rep) if rep is not None else None,
        resolution=_opt_float(meta, "resolution") or _opt_float(build or {}, "resolution"),
        voxels=_opt_int(meta, "voxels", "n_voxels"),
        nonempty_voxels=_opt_int(meta, "nonempty_voxels", "n_slots"),
        model_hash=str(meta["model_hash"]) if "model_hash" in meta else None,
        metadata=meta,
    )


def robot_summary(loaded: LoadedRobot) -> RobotSummary:
    r = loaded.robot
    return RobotSummary(
        name=r.name,
        dof=r.dof,
        base_frame=r.spec.base_frame,
        tip_frame=r.spec.tip_frame,
        model_hash=r.model_hash,
        table=table_info(loaded),
    )


def list_robots(registry: Registry) -> RobotList:
    """Every served robot with its table metadata."""
    return RobotList(robots=[robot_summary(lr) for lr in registry])


def robot_info(loaded: LoadedRobot) -> RobotInfo:
    """One robot: joints, limits, frames, TCP, gripper, table and accuracy report."""
    r = loaded.robot
    joints = [
        JointInfo(
            name=name,
            lower=float(r.lower[i]),
            upper=float(r.upper[i]),
            velocity_limit=float(r.velocity_limits[i]),
            home=float(r.home[i]),
        )
        for i, name in enumerate(r.joint_names)
    ]
    tcp = r.spec.tcp
    return RobotInfo(
        name=r.name,
        description=r.spec.description,
        dof=r.dof,
        joint_names=list(r.joint_names),
        joints=joints,
        base_frame=r.spec.base_frame,
        tip_frame=r.spec.tip_frame,
        tcp_in_tip=Pose(
            position=Vector3(x=tcp.position[0], y=tcp.position[1], z=tcp.position[2]),
            orientation=Quaternion(
                x=tcp.orientation[0], y=tcp.orientation[1], z=tcp.orientation[2], w=tcp.orientation[3]
            ),
        ),
        gripper=GripperInfo(max_opening=r.spec.gripper.max_opening, finger_depth=r.spec.gripper.finger_depth),
        model_hash=r.model_hash,
        table=table_info(loaded),
    )


# ----------------------------------------------------------------------------------- IK


def ik(loaded: LoadedRobot, request: IKRequest, limits: Limits) -> IKResponse:
    """IK for one TCP pose (base frame); an unreachable pose is ``success: false``, not an error."""
    del limits  # IK is bounded by the solver's own iteration budget
    robot = loaded.robot
    T_base_tcp = pose_to_matrix(request.pose, "/pose")
    seed = joint_vector(request.seed, robot.dof, "/seed")
    overrides = request.options.model_dump(exclude_none=True) if request.options is not None else {}
    options = IKOptions.planning(**overrides)
    result = loaded.kinematics.ik(T_base_tcp, seed=seed, options=options, rng=request.random_seed)
    metrics.IK_CALLS.labels(robot.name, "success" if result.success else "failure").inc()
    return IKResponse(
        success=result.success,
        joint_names=list(robot.joint_names),
        positions=np.asarray(result.q, dtype=np.float64).tolist(),
        position_error=result.position_error,
        orientation_error=result.orientation_error,
        iterations=result.iterations,
        restarts=result.restarts,
    )
