"""Wire models: the JSON contract shared by the HTTP and Zenoh adapters (pydantic v2).

Conventions (DESIGN.md): SI units; poses are ROS ``geometry_msgs/Pose`` in the robot's base frame,
quaternion ``(x, y, z, w)`` normalised by the server (a zero or non-finite one is a 422); joint
vectors follow the robot's ``joint_names``; trajectories mirror ``trajectory_msgs/JointTrajectory``.
No tuple-typed fields: fixed-size groups are named fields, so client generators stay happy.
Batches are columnar where the batch is large (reachability): index ``i`` of every output list
belongs to ``poses[i]``.
"""

from __future__ import annotations

from typing import Annotated, Any, Literal

from pydantic import BaseModel, ConfigDict, Field

#: A float that must be finite (NaN and +-inf are a 422).
Finite = Annotated[float, Field(allow_inf_nan=False)]
NonNegative = Annotated[float, Field(allow_inf_nan=False, ge=0.0)]
Positive = Annotated[float, Field(allow_inf_nan=False, gt=0.0)]
RobotName = Annotated[str, Field(pattern=r"^[a-z][a-z0-9_]{0,63}$", examples=["panda"])]


class WireModel(BaseModel):
    """Base of every wire model: unknown fields are rejected so typos do not pass silently."""

    model_config = ConfigDict(extra="forbid")


# ----------------------------------------------------------------------------------- geometry


class Vector3(WireModel):
    """A point or vector, in [m] unless a field says otherwise (``geometry_msgs/Point``)."""

    x: Finite
    y: Finite
    z: Finite


class Quaternion(WireModel):
    """A rotation as a quaternion (x, y, z, w), scalar last. Normalised by the server; not zero."""

    x: Finite = 0.0
    y: Finite = 0.0
    z: Finite = 0.0
    w: Finite = 1.0


class Pose(WireModel):
    """``geometry_msgs/Pose``: position in [m] and orientation (x, y, z, w) of a frame."""

    position: Vector3
    orientation: Quaternion = Quaternion()


class Interval(WireModel):
    """A closed interval ``[lower, upper]``; ``lower <= upper`` is checked by the server."""

    lower: Finite
    upper: Finite


# ----------------------------------------------------------------------------------- robots


class JointInfo(WireModel):
    """One arm joint: limits in [rad] (revolute) or [m] (prismatic), velocity in [rad/s] or [m/s]."""

    name: str
    lower: float
    upper: float
    velocity_limit: float
    home: float


class GripperInfo(WireModel):
    """Parallel-jaw gripper parameters used by the object templates, in [m]."""

    max_opening: float
    finger_depth: float


class CalibrationBin(WireModel):
    """One bin of a calibration table: mean predicted probability vs observed reachable fraction."""

    lower: float
    upper: float
    count: int
    mean_predicted: float | None = None
    observed: float | None = None


class TableInfo(WireModel):
    """The reachability table loaded for a robot, with the accuracy report of its build."""

    file: str = Field(description="file name of the table in the tables directory")
    sha256: str | None = None
    format_version: int | None = None
    representation: str | None = None
    resolution: float | None = Field(default=None, description="voxel edge length, in [m]")
    voxels: int | None = Field(default=None, description="voxels in the grid")
    nonempty_voxels: int | None = Field(default=None, description="voxels with a fitted GMM")
    model_hash: str | None = None
    metadata: dict[str, Any] = Field(
        default_factory=dict, description="the table's metadata JSON (build parameters, accuracy report)"
    )


class RobotSummary(WireModel):
    """One served robot in the robot list."""

    name: str
    dof: int
    base_frame: str
    tip_frame: str
    model_hash: str
    table: TableInfo | None = Field(description="null when the robot is served without a table")


class RobotList(WireModel):
    """Every robot this service serves."""

    robots: list[RobotSummary]


class RobotInfo(WireModel):
    """One robot: joints, limits, frames, TCP, gripper and table (with its accuracy report)."""

    name: str
    description: str
    dof: int
    joint_names: list[str]
    joints: list[JointInfo]
    base_frame: str
    tip_frame: str
    tcp_in_tip: Pose = Field(description="pose of the TCP in the tip frame")
    gripper: GripperInfo
    model_hash: str
    table: TableInfo | None


# ----------------------------------------------------------------------------------- reachability


class ReachabilityRequest(WireModel):
    """A batch of TCP poses in the robot's base frame."""

    poses: list[Pose] = Field(min_length=1, description="TCP poses, base frame")


class ReachabilityResponse(WireModel):
    """Columnar answers: index ``i`` of every list belongs to ``poses[i]``."""

    robot: str
    probability: list[float] = Field(description="calibrated P(reachable | pose), in [0, 1]")
    density: list[float] = Field(description="raw GMM density at the pose (the paper's score)")
    in_workspace: list[bool] = Field(description="the pose's position lies in a non-empty voxel")


# ----------------------------------------------------------------------------------- IK


class IKOptionsWire(WireModel):
    """IK tolerances and budget; omitted fields take the solver's defaults."""

    position_tolerance: Positive | None = Field(default=None, description="in [m]")
    orientation_tolerance: Positive | None = Field(default=None, description="in [rad]")
    max_restarts: Annotated[int, Field(ge=0, le=1000)] | None = Field(
        default=None, description="random restarts after the seed"
    )
    max_iterations: Annotated[int, Field(ge=1, le=100_000)] | None = Field(
        default=None, description="iterations per attempt"
    )


class IKRequest(WireModel):
    """IK for one TCP pose in the base frame, seeded from ``seed`` (default: the robot's home)."""

    pose: Pose
    seed: list[Finite] | None = Field(default=None, description="joint positions, joint_names order")
    options: IKOptionsWire | None = None
    random_seed: Annotated[int, Field(ge=0, le=2**63 - 1)] | None = Field(
        default=None, description="seed of the restart generator, for reproducible answers"
    )


class IKResponse(WireModel):
    """IK outcome; on failure ``positions`` is the best configuration found and errors its residual."""

    success: bool
    joint_names: list[str]
    positions: list[float] = Field(description="joint positions, [rad] or [m]")
    position_error: float = Field(description="in [m]")
    orientation_error: float = Field(description="in [rad]")
    iterations: int
    restarts: int


# ----------------------------------------------------------------------------------- bus


class TableStatus(WireModel):
    """Published on ``gmmgrasp/v1/<robot>/table`` at start-up and periodically (and answered on get)."""

    robot: str
    loaded: bool
    service_id: str = Field(description="Zenoh id of the publishing service process")
    table: TableInfo | None


# ----------------------------------------------------------------------------------- health


class Health(WireModel):
    """``/livez`` and ``/readyz`` body."""

    status: Literal["ok", "unavailable"]
    checks: dict[str, bool] = Field(default_factory=dict)


# ----------------------------------------------------------------------------------- problems


class ValidationIssue(WireModel):
    """One failed validation: where (a JSON pointer into the request), what and why."""

    pointer: str = Field(examples=["/body/poses/0/orientation/w"])
    message: str
    type: str


class Problem(BaseModel):
    """RFC 9457 problem details (``application/problem+json``) with gmmgrasp extension members."""

    model_config = ConfigDict(extra="allow")

    type: str = Field(description="URI of the problem type, one per error class")
    title: str
    status: int
    detail: str
    instance: str | None = None
    code: str = Field(description="machine-readable slug of the error class")
    errors: list[ValidationIssue] | None = Field(default=None, description="request validation issues")
    field: str | None = Field(default=None, description="the offending field or bound, if known")
    bound: str | None = Field(default=None, description="the bound exceeded (limit-exceeded)")
    limit: float | None = None
    got: float | None = None
    valid: list[str] | None = Field(default=None, description="valid names (unknown-robot, ...)")
    retry_after: float | None = Field(default=None, description="in [s] (service-busy)")
