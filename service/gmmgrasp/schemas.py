"""Wire models: the JSON contract shared by the HTTP and Zenoh adapters (pydantic v2).

Conventions (DESIGN.md): SI units; poses are ROS ``geometry_msgs/Pose`` in the robot's base frame,
quaternion ``(x, y, z, w)`` normalised by the server (a zero or non-finite one is a 422); joint
vectors follow the robot's ``joint_names``; trajectories mirror ``trajectory_msgs/JointTrajectory``.
No tuple-typed fields: fixed-size groups are named fields, so client generators stay happy.
Batches are columnar where the batch is large (reachability): index ``i`` of every output list
belongs to ``poses[i]``.
"""

from __future__ import annotations

import math
from typing import Annotated, Any, Literal

from pydantic import BaseModel, ConfigDict, Field, GetCoreSchemaHandler, GetJsonSchemaHandler, with_config
from pydantic.json_schema import JsonSchemaValue
from pydantic_core import PydanticCustomError, core_schema
from typing_extensions import TypedDict

from gmmgrasp.mesh_wire import MeshFaces, MeshVertices, faces_list, vertices_list

#: Every wire model and TypedDict validates strictly: no coercion, so a controller's bug is a 422
#: instead of a plan for the wrong pose. Booleans and strings are not numbers, strings are not
#: booleans, a number with a fraction is not an integer (JSON integers are accepted for floats, and
#: integer fields take ``INTEGRAL``: ``3.0`` is the integer 3).
STRICT = ConfigDict(extra="forbid", strict=True)


def _integral_float(value: float) -> int:
    """The integer a float without a fraction is (Python runs only for floats given to an int field;
    pydantic's ``multiple_of=1`` passes 2.6e-42, within its float tolerance)."""
    if not value.is_integer():
        raise PydanticCustomError("integer_type", "Input should be an integer")
    return int(value)


_BOUND_OPS = (("ge", ">="), ("gt", ">"), ("le", "<="), ("lt", "<"))


class _IntegralNumbers:
    """``Annotated`` marker of an integer field: it also takes a JSON number without a fraction (``3.0``
    is the integer 3, as JSON Schema's ``integer`` reads it, and as ``json.dumps(3.0)`` writes it);
    strings, booleans and ``3.5`` stay a 422. Put it after the field's bounds (``Field(ge=...)``), which
    hold either way.

    One rust-side union (no Python call per value: a mesh holds thousands of vertex indices), whose
    issue names the field's bounds instead of listing both branches."""

    def __get_pydantic_core_schema__(
        self, source: Any, handler: GetCoreSchemaHandler
    ) -> core_schema.CoreSchema:
        ints = handler(source)
        floats = core_schema.chain_schema(
            [
                core_schema.float_schema(strict=True, allow_inf_nan=False),
                core_schema.no_info_plain_validator_function(_integral_float),
                ints,
            ]
        )
        given: dict[str, Any] = dict(ints)
        bounds = [f" {op} {given[k]}" for k, op in _BOUND_OPS if k in given]
        return core_schema.union_schema(
            [ints, floats],
            mode="left_to_right",
            custom_error_type="integer_type",  # pydantic's int_type takes no message of ours
            custom_error_message="Input should be an integer" + " and".join(bounds),
        )

    def __get_pydantic_json_schema__(
        self, schema: core_schema.CoreSchema, handler: GetJsonSchemaHandler
    ) -> JsonSchemaValue:
        assert schema["type"] == "union"
        return handler(schema["choices"][0])  # the integer branch


INTEGRAL = _IntegralNumbers()

#: A float that must be finite (NaN and +-inf are a 422).
Finite = Annotated[float, Field(allow_inf_nan=False)]
NonNegative = Annotated[float, Field(allow_inf_nan=False, ge=0.0)]
Positive = Annotated[float, Field(allow_inf_nan=False, gt=0.0)]
#: A pose coordinate or quaternion component: finite and within +-1e6 (a bound far beyond any arm's
#: workspace, which keeps squared norms and IK residuals finite instead of overflowing).
Coordinate = Annotated[float, Field(allow_inf_nan=False, ge=-1e6, le=1e6)]
#: A size (radius, edge, height): positive and at most 1 km.
Length = Annotated[float, Field(allow_inf_nan=False, gt=0.0, le=1e3)]
RobotName = Annotated[str, Field(pattern=r"^[a-z][a-z0-9_]{0,63}$", examples=["panda"])]
#: A random seed: a non-negative int64.
Seed = Annotated[int, Field(ge=0, le=2**63 - 1), INTEGRAL]
#: A free label of an object, obstacle or TSR.
Label = Annotated[str, Field(max_length=128)]

#: JSON Schema extension naming the ``Limits`` setting that bounds a field: ``api.app`` writes the
#: served value as the field's ``maxItems`` (arrays) or ``maximum`` (numbers) into the OpenAPI
#: document, so the contract states the bound the service enforces (413 beyond it).
LIMIT_KEY = "x-gmmgrasp-limit"


def limited(setting: str, description: str) -> dict[str, Any]:
    """``Field`` keywords of a field bounded by the ``Limits`` setting ``setting`` (a 413 beyond it)."""
    return {
        "description": f"{description} (at most the setting `limits.{setting}`; beyond it a 413)",
        "json_schema_extra": {LIMIT_KEY: setting},
    }


#: JSON Schema extension of a joint vector: a served document bounds its length by the served robots'
#: fewest and most joints (``api.app``).
JOINTS_KEY = "x-gmmgrasp-joints"


def joints_field(description: str, **kwargs: Any) -> Any:
    """A joint vector field: exactly the robot's DOF values, in ``joint_names`` order (not expressible
    in a schema shared by every robot: the length is in ``GET /v1/robots/{robot}``; a served document
    says ``minItems``/``maxItems`` of its robots' DOFs)."""
    return Field(
        description=f"{description}; exactly `dof` values of the robot, in its `joint_names` order",
        max_length=MAX_DOF,
        json_schema_extra={JOINTS_KEY: True},
        **kwargs,
    )


#: The longest joint vector any robot may have (a bound for the schema; a robot's own DOF is exact).
MAX_DOF = 64


class WireModel(BaseModel):
    """Base of every wire model: strict types, and unknown fields are rejected so typos do not pass."""

    model_config = STRICT


# ----------------------------------------------------------------------------------- geometry


# Vector3, Quaternion and Pose are TypedDicts, not models: a reachability batch holds thousands of
# them, and validating plain dicts is ~4x faster than building model instances (measured: 1.8 ms
# vs 6.6 ms for 1000 poses). The JSON schema is the same: named objects, no extra keys.


@with_config(STRICT)
class Vector3(TypedDict):
    """A point or vector (``geometry_msgs/Point``), in [m] unless a field says otherwise."""

    x: Coordinate
    y: Coordinate
    z: Coordinate


@with_config(STRICT)
class BoxSize(TypedDict):
    """Full edge lengths of a box along its frame's x, y and z, in [m]: each positive, at most 1 km."""

    x: Length
    y: Length
    z: Length


#: JSON Schema of "not the zero quaternion" (JSON numbers compare by value: 0, 0.0 and -0.0 alike).
_NOT_ZERO: dict[str, Any] = {
    "not": {"properties": {k: {"const": 0} for k in "xyzw"}, "required": ["x", "y", "z", "w"]}
}


@with_config(ConfigDict(extra="forbid", strict=True, json_schema_extra=_NOT_ZERO))
class Quaternion(TypedDict):
    """A rotation as a quaternion (x, y, z, w), scalar last. Normalised by the server; any non-zero
    quaternion is valid, the zero one is a 422."""

    x: Coordinate
    y: Coordinate
    z: Coordinate
    w: Coordinate


@with_config(STRICT)
class Pose(TypedDict):
    """``geometry_msgs/Pose``: position in [m] and orientation (x, y, z, w) of a frame."""

    position: Vector3
    orientation: Quaternion


#: The identity orientation, for building poses in code.
IDENTITY: Quaternion = {"x": 0.0, "y": 0.0, "z": 0.0, "w": 1.0}


def make_pose(x: float, y: float, z: float, orientation: Quaternion = IDENTITY) -> Pose:
    """A wire pose from a position in [m] and an orientation (x, y, z, w)."""
    q = orientation
    return {
        "position": {"x": x, "y": y, "z": z},
        "orientation": {"x": q["x"], "y": q["y"], "z": q["z"], "w": q["w"]},
    }


class Interval(WireModel):
    """A closed interval ``[lower, upper]``; ``lower <= upper`` is checked by the server."""

    lower: Coordinate
    upper: Coordinate


#: Largest TSR angle bound, [rad]: a full turn, with the tolerance of ``grasps.tsr.validate_bounds``.
ANGLE_LIMIT = 2.0 * math.pi + 1e-9
Angle = Annotated[float, Field(allow_inf_nan=False, ge=-ANGLE_LIMIT, le=ANGLE_LIMIT)]


class AngleInterval(WireModel):
    """A closed interval of angles ``[lower, upper]`` in [rad], each within a full turn of zero;
    ``lower <= upper`` and ``upper - lower <= 2 pi`` are checked by the server."""

    lower: Angle
    upper: Angle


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

    poses: list[Pose] = Field(min_length=1, **limited("max_poses_per_request", "TCP poses, base frame"))


class ReachabilityResponse(WireModel):
    """Columnar answers: index ``i`` of every list belongs to ``poses[i]``."""

    robot: str
    probability: list[float] = Field(description="calibrated P(reachable | pose), in [0, 1]")
    density: list[float] = Field(description="raw GMM density at the pose (the paper's score)")
    in_workspace: list[bool] = Field(description="the pose's position lies in a non-empty voxel")
    voxel: list[int] = Field(description="flat voxel index of the pose's position, -1 outside the grid")


class VoxelTable(WireModel):
    """The table's per-voxel data, columnar, for pictures of it: index ``i`` of every list belongs to
    voxel ``voxels[i]``. Lists every voxel the build sampled (``attempts > 0``), reachable or not.

    Voxel ``(ix, iy, iz)`` covers ``origin + resolution * [i, i + 1)`` per axis (base frame); its flat
    index is ``(ix * ny + iy) * nz + iz``."""

    robot: str
    table_sha256: str | None = Field(description="sha256 of the table file (also the response's ETag)")
    origin: Vector3 = Field(description="lower corner of voxel (0, 0, 0), base frame, in [m]")
    resolution: float = Field(description="voxel edge length, in [m]")
    nx: int
    ny: int
    nz: int
    voxels: list[int] = Field(description="flat voxel indices")
    r_v: list[float] = Field(description="reachable fraction of the voxel's IK attempts, in [0, 1]")
    attempts: list[int] = Field(description="IK attempts the build made in the voxel")
    reachable: list[int] = Field(description="attempts that IK solved")
    components: list[int] = Field(description="GMM components (0: uniform model, -1: no reachable pose)")
    max_attempts: int | None = Field(description="the build's cap on IK attempts per voxel")
    target_samples: int | None = Field(description="the build's target reachable orientations per voxel")


# ----------------------------------------------------------------------------------- grasps


class TSRBounds(WireModel):
    """Berenson's ``Bw``: displacement bounds of the TSR frame, x/y/z in [m], roll/pitch/yaw in [rad].

    Angles are fixed-axis roll-pitch-yaw (``R = Rz(yaw) Ry(pitch) Rx(roll)``); an angle interval
    means every angle congruent mod 2 pi to a value in it, ``[-pi, pi]`` is a full turn.
    """

    x: Interval = Interval(lower=0.0, upper=0.0)
    y: Interval = Interval(lower=0.0, upper=0.0)
    z: Interval = Interval(lower=0.0, upper=0.0)
    roll: AngleInterval = AngleInterval(lower=0.0, upper=0.0)
    pitch: AngleInterval = AngleInterval(lower=0.0, upper=0.0)
    yaw: AngleInterval = AngleInterval(lower=0.0, upper=0.0)


class TSR(WireModel):
    """A Task Space Region: grasp pose ``T_object_tcp = T0_w @ Tw(d) @ Tw_e`` for ``d`` within ``Bw``."""

    name: Label = Field(default="", description="a free label")
    T0_w: Pose = Field(description="TSR frame w in the object frame")
    Tw_e: Pose = Field(description="TCP frame in w at zero displacement")
    Bw: TSRBounds


class CylinderObject(WireModel):
    """A cylinder template: frame at the centroid, z along the axis; side and top grasps."""

    type: Literal["cylinder"]
    radius: Length = Field(description="in [m]", examples=[0.033])
    height: Length = Field(description="in [m]", examples=[0.115])


class BoxObject(WireModel):
    """A box template: frame at the centroid, axes along the edges; face grasps."""

    type: Literal["box"]
    size_x: Length = Field(description="full edge length along x, in [m]")
    size_y: Length = Field(description="full edge length along y, in [m]")
    size_z: Length = Field(description="full edge length along z, in [m]")


ObjectTemplate = Annotated[CylinderObject | BoxObject, Field(discriminator="type")]
BoxFace = Literal["+x", "-x", "+y", "-y", "+z", "-z"]


#: A gripper dimension: positive and at most 0.5 m (the largest parallel-jaw grippers open about
#: 0.3 m). Cylinder side grasps come in 4 mm levels over the finger depth: a 955 m finger made
#: 417,801 TSRs in 295 s, 0.5 m makes about 200 in 0.3 s.
GripperLength = Annotated[float, Field(allow_inf_nan=False, gt=0.0, le=0.5)]


class GripperParams(WireModel):
    """Parallel-jaw gripper overriding the robot's own, in [m] (each at most 0.5 m)."""

    max_opening: GripperLength
    finger_depth: GripperLength


class TemplateOptionsWire(WireModel):
    """Which template grasps to generate; omitted fields take the template defaults."""

    clearance: NonNegative | None = Field(
        default=None, description="free space between the object and the palm at the deepest grasp, [m]"
    )
    jaw_clearance: NonNegative | None = Field(
        default=None, description="free space between the object and each open jaw, [m]"
    )
    min_grasp_depth: NonNegative | None = Field(
        default=None, description="shallowest grasp: fingertips this far past a rim or face edge, [m]"
    )
    max_short_of_axis: Annotated[float, Field(ge=-1.0, le=1.0, allow_inf_nan=False)] | None = Field(
        default=None,
        description="cylinder side grasps: farthest the fingertips may stop short of the axis, in radii",
    )
    edge_margin: NonNegative | None = Field(
        default=None, description="fingers stay this far from an object's edges when sliding, [m]"
    )
    side: bool | None = Field(default=None, description="cylinder: side grasps")
    top: bool | None = Field(default=None, description="cylinder: top-cap grasps")
    bottom: bool | None = Field(default=None, description="cylinder: bottom-cap grasps")
    include_flipped: bool | None = Field(default=None, description="also the gripper turned half a turn")
    box_faces: list[BoxFace] | None = Field(default=None, max_length=6, description="box faces to approach")
    max_tilt: Annotated[float, Field(ge=0.0, le=math.pi / 2, allow_inf_nan=False)] | None = Field(
        default=None,
        description="box grasps: farthest the hand may turn about its closing axis from a face's normal, "
        "towards a neighbouring face in box_faces, [rad] (default pi/4; 0: face-normal grasps only)",
    )


Sampler = Literal["gmm", "uniform", "paper"]

#: "Give ``object`` or ``tsrs``, never both" as JSON Schema (absent and null are alike): neither both
#: nor none. Stated with ``not`` rather than an object-level ``oneOf``, which client generators read as
#: a union of models (openapi-python-client refuses it).
OBJECT_XOR_TSRS: dict[str, Any] = {
    "not": {
        "anyOf": [
            {
                "required": ["object", "tsrs"],
                "properties": {"object": {"type": "object"}, "tsrs": {"type": "array"}},
            },
            {"properties": {"object": {"type": "null"}, "tsrs": {"type": "null"}}},
        ]
    }
}


class GraspsRequest(WireModel):
    """N grasps for an object at ``object_pose`` (base frame), from an object template or explicit TSRs."""

    model_config = ConfigDict(json_schema_extra=OBJECT_XOR_TSRS)

    object_pose: Pose = Field(description="object frame in the robot's base frame")
    object: ObjectTemplate | None = Field(default=None, description="a template (give this or tsrs)")
    tsrs: list[TSR] | None = Field(
        default=None, min_length=1, **limited("max_tsrs", "TSRs in the object frame (give this or object)")
    )
    n: Annotated[int, Field(ge=1), INTEGRAL] = Field(default=10, **limited("max_grasps", "grasps to return"))
    sampler: Sampler = "gmm"
    seed: Seed | None = Field(default=None, description="makes the draw deterministic")
    gripper: GripperParams | None = Field(default=None, description="override the robot's gripper")
    template_options: TemplateOptionsWire | None = None


class Grasp(WireModel):
    """One sampled grasp: the TCP pose in the base frame and how reachable it is."""

    pose: Pose
    probability: float = Field(description="calibrated P(reachable | pose), in [0, 1]")
    density: float = Field(description="raw GMM density (the paper's score)")
    in_workspace: bool
    tsr_index: int = Field(description="index of the TSR it came from")
    tsr_name: str


class GraspsResponse(WireModel):
    """Grasps in the sampler's order (``gmm``: most probable first)."""

    robot: str
    sampler: Sampler
    grasps: list[Grasp]
    candidates: int = Field(description="candidate poses scored (gmm) or orientations drawn (paper)")
    fallback: int = Field(description="grasps the paper sampler filled with uniform samples")


# ----------------------------------------------------------------------------------- scene


class BoxObstacle(WireModel):
    """A box centred on its pose; ``size`` holds the full edge lengths in [m]."""

    type: Literal["box"]
    name: Label = ""
    pose: Pose = Field(description="obstacle frame in the robot's base frame")
    size: BoxSize


class SphereObstacle(WireModel):
    """A sphere centred on its pose."""

    type: Literal["sphere"]
    name: Label = ""
    pose: Pose
    radius: Length = Field(description="in [m]")


class CylinderObstacle(WireModel):
    """A solid cylinder centred on its pose, axis along the pose's z."""

    type: Literal["cylinder"]
    name: Label = ""
    pose: Pose
    radius: Length = Field(description="in [m]")
    length: Length = Field(description="full height, in [m]")


class MeshTriangle(WireModel):
    """``shape_msgs/MeshTriangle``: three indices into the mesh's vertices."""

    vertex_indices: list[Annotated[int, Field(ge=0), INTEGRAL]] = Field(min_length=3, max_length=3)


class MeshObstacle(WireModel):
    """``shape_msgs/Mesh`` posed in the base frame: vertices in [m] in the obstacle frame."""

    # The lists are held as arrays (``mesh_wire``: validated in vectorised passes, as the item models
    # would; a 60,000-vertex mesh is two arrays, not 80,000 Python objects). The JSON form is the lists'.

    type: Literal["mesh"]
    name: Label = ""
    pose: Pose
    vertices: Annotated[MeshVertices, vertices_list(list[Vector3], min_length=3)] = Field(
        **limited("max_mesh_vertices", "vertices; the bound holds for all meshes of a request together"),
    )
    triangles: Annotated[MeshFaces, faces_list(list[MeshTriangle], min_length=1)] = Field(
        **limited(
            "max_mesh_triangles",
            "triangles, each index below the number of vertices; the bound holds for all meshes together",
        ),
    )


Obstacle = Annotated[
    BoxObstacle | SphereObstacle | CylinderObstacle | MeshObstacle, Field(discriminator="type")
]


# ----------------------------------------------------------------------------------- plan


class PlanOptionsWire(WireModel):
    """Planning tunables; omitted fields take the planner's defaults."""

    time_budget: Positive = Field(default=2.0, **limited("max_plan_time", "bound on the whole call, in [s]"))
    n_grasps: Annotated[int, Field(ge=1, le=1000), INTEGRAL] | None = Field(
        default=None, description="grasp candidates"
    )
    pregrasp_offset: Annotated[float, Field(ge=0.0, le=0.5, allow_inf_nan=False)] | None = Field(
        default=None, description="pre-grasp distance back along the TCP -z axis, [m]; 0: no pre-grasp"
    )
    planning_time_per_goal: Positive | None = Field(
        default=None, description="RRT-Connect limit of a goal's first try, [s] (later tries double it)"
    )
    goal_retries: Annotated[int, Field(ge=0, le=50), INTEGRAL] | None = Field(
        default=None, description="IK re-solves from random seeds when a goal collides"
    )
    min_pregrasp_offset: Annotated[float, Field(ge=0.0, le=0.5, allow_inf_nan=False)] | None = Field(
        default=None, description="shortest pre-grasp distance tried when longer ones are blocked, [m]"
    )
    uniform_share: Annotated[float, Field(ge=0.0, le=1.0, allow_inf_nan=False)] | None = Field(
        default=None, description="gmm: share of each round drawn uniformly, tried whatever the table says"
    )


PlanReason = Literal[
    "invalid_start",
    "start_in_collision",
    "no_reachable_grasp",
    "grasp_in_collision",
    "ik_failed",
    "goal_in_collision",
    "approach_in_collision",
    "planning_timeout",
    "time_budget_exceeded",
]


class PlanRequest(WireModel):
    """Plan from ``start`` to a grasp of the object, avoiding ``obstacles`` (all in the base frame)."""

    model_config = ConfigDict(json_schema_extra=OBJECT_XOR_TSRS)

    start: list[Finite] | None = joints_field("start joint positions; default: home", default=None)
    object_pose: Pose = Field(description="object frame in the robot's base frame")
    object: ObjectTemplate | None = Field(default=None, description="a template (give this or tsrs)")
    tsrs: list[TSR] | None = Field(
        default=None, min_length=1, **limited("max_tsrs", "TSRs in the object frame (give this or object)")
    )
    target: Obstacle | None = Field(
        default=None,
        description="collision shape of the grasped object (default: the template's shape; none for tsrs)",
    )
    obstacles: list[Obstacle] = Field(
        default_factory=list, **limited("max_obstacles", "the scene, without the target")
    )
    gripper: GripperParams | None = None
    template_options: TemplateOptionsWire | None = None
    sampler: Sampler = "gmm"
    seed: Seed | None = Field(default=0, description="grasp sampling and IK restarts; null: fresh entropy")
    options: PlanOptionsWire | None = None


class JointTrajectoryPoint(WireModel):
    """``trajectory_msgs/JointTrajectoryPoint``: positions [rad], velocities [rad/s], accelerations
    [rad/s^2], time [s]. A controller interpolates between points with the quintic matching all three."""

    positions: list[float]
    velocities: list[float]
    accelerations: list[float]
    time_from_start: float = Field(description="in [s]")


class JointTrajectory(WireModel):
    """``trajectory_msgs/JointTrajectory``; the first point is the start configuration."""

    joint_names: list[str]
    points: list[JointTrajectoryPoint]


class PlannedGrasp(WireModel):
    """The grasp a plan ends at."""

    pose: Pose = Field(description="TCP pose in the base frame")
    probability: float = Field(description="calibrated P(reachable | pose)")
    candidate_index: int = Field(description="index in the sampler's order")
    tsr_index: int
    approach: Literal["tcp", "vertical"] = Field(
        description="how the hand moves onto the grasp from the pre-grasp: back along the TCP z axis, or "
        "down the base frame's z axis"
    )
    pregrasp_offset: float = Field(description="pre-grasp distance from the grasp, [m] (0: no pre-grasp)")


class PlanStatistics(WireModel):
    """What the plan call did; times in [s]. Field for field ``planning.PlanStatistics``.

    Per stage, how many candidate grasps stopped there: ``gripper_rejections`` (the hand alone collides
    at the grasp or at every pre-grasp), ``ik_failures``, ``goals_in_collision``, ``approach_failures``,
    ``planner_failures`` (goals that passed every check but RRT-Connect found no path in time).
    """

    rounds: int = Field(description="sampling rounds (fresh draws of candidates)")
    candidates_sampled: int
    uniform_candidates: int = Field(description="of those, drawn uniformly whatever the table says")
    gripper_rejections: int
    candidates_tried: int = Field(description="candidates that reached IK")
    ik_calls: int
    ik_solutions: int
    ik_failures: int
    goals_in_collision: int
    approach_failures: int
    planner_calls: int
    planner_failures: int
    collision_checks: int
    time_to_first_ik: float | None = Field(description="from the call's start, [s]")
    sampling_time: float
    ik_time: float
    planning_time: float
    total_time: float = Field(description="from the call's start, [s] (queue_time is before it)")
    queue_time: float = Field(description="from the request's arrival to the call's start, [s]")
    budget_exhausted: bool = Field(description="the time budget ended the search")
    path_status: str | None = Field(description="direct (straight segment) or exact (RRT-Connect)")
    padding: float = Field(description="collision margin the plan used, [m]")


class PlanResponse(WireModel):
    """A plan, or on failure the reason code (a result, not an error: the request was fine)."""

    success: bool
    reason: PlanReason | None = Field(description="null on success")
    message: str
    grasp: PlannedGrasp | None
    goal: list[float] | None = Field(description="goal joint positions")
    pregrasp: list[float] | None = Field(description="pre-grasp joint positions")
    approach_start: int | None = Field(description="trajectory point where the final approach begins")
    trajectory: JointTrajectory | None
    statistics: PlanStatistics


# ----------------------------------------------------------------------------------- motion


class JointGoal(WireModel):
    """A goal configuration (MoveIt joint constraints): joint positions in ``joint_names`` order."""

    type: Literal["joints"]
    positions: list[Finite] = joints_field("goal joint positions, [rad] or [m]", min_length=1)
    tolerance: Annotated[float, Field(ge=0.0, le=0.1, allow_inf_nan=False)] = Field(
        default=0.0,
        description="how far outside the joint limits a position may lie and be moved onto them, [rad]",
    )


class PoseGoal(WireModel):
    """A TCP pose in the base frame (MoveIt position and orientation constraints on the TCP)."""

    type: Literal["pose"]
    pose: Pose = Field(description="TCP pose in the robot's base frame")
    position_tolerance: Annotated[float, Field(gt=0.0, le=0.1, allow_inf_nan=False)] = Field(
        default=1e-3, description="largest distance of the TCP from the goal position, [m]"
    )
    orientation_tolerance: Annotated[float, Field(gt=0.0, le=3.1416, allow_inf_nan=False)] = Field(
        default=1e-2, description="largest rotation angle of the TCP from the goal orientation, [rad]"
    )


class TSRGoal(WireModel):
    """Any TCP pose inside a TSR set (the TSR wire model of grasps and plan)."""

    type: Literal["tsrs"]
    object_pose: Pose | None = Field(
        default=None, description="frame of the TSRs in the base frame (default: the base frame itself)"
    )
    tsrs: list[TSR] = Field(min_length=1, **limited("max_tsrs", "TSRs; a goal pose lies in at least one"))


MotionGoal = Annotated[JointGoal | PoseGoal | TSRGoal, Field(discriminator="type")]


class MotionOptionsWire(WireModel):
    """Motion planning tunables; omitted fields take the planner's defaults."""

    time_budget: Positive = Field(default=2.0, **limited("max_plan_time", "bound on the whole call, in [s]"))
    resolution: Annotated[float, Field(ge=1e-3, le=0.5, allow_inf_nan=False)] | None = Field(
        default=None, description="largest joint change between collision-checked states, [rad]"
    )
    range: Annotated[float, Field(ge=0.0, le=10.0, allow_inf_nan=False)] | None = Field(
        default=None, description="RRT-Connect extension length, [rad] (L2); 0: OMPL's default"
    )
    max_goals: Annotated[int, Field(ge=1, le=64), INTEGRAL] | None = Field(
        default=None, description="pose and TSR goals: goal configurations searched for at once"
    )
    goal_samples: Annotated[int, Field(ge=1, le=256), INTEGRAL] | None = Field(
        default=None, description="pose and TSR goals: IK problems per goal-sampling round"
    )
    planning_time_per_goal: Positive | None = Field(
        default=None, description="each goal configuration's RRT-Connect time in the first round, [s]"
    )


MotionReason = Literal[
    "invalid_start",
    "start_in_collision",
    "goal_out_of_limits",
    "ik_failed",
    "goal_in_collision",
    "planning_timeout",
    "time_budget_exceeded",
]


class MotionRequest(WireModel):
    """Plan from ``start`` to one goal (joints, TCP pose or TSR set), avoiding ``obstacles`` (base frame).

    ``target``: an object the hand may touch all along the motion (held, or about to be grasped); every
    other link treats it as an obstacle. It is not one of ``obstacles``.
    """

    start: list[Finite] | None = joints_field("start joint positions; default: home", default=None)
    goal: MotionGoal
    target: Obstacle | None = Field(
        default=None, description="held object: the hand's geometries may touch it, no other link may"
    )
    obstacles: list[Obstacle] = Field(
        default_factory=list, **limited("max_obstacles", "the scene, without the target")
    )
    seed: Seed | None = Field(
        default=0, description="IK seeds and restarts, TSR samples; null: fresh entropy"
    )
    options: MotionOptionsWire | None = None


class MotionStatistics(WireModel):
    """What the motion call did; times in [s]. Field for field ``planning.MotionStatistics``."""

    goal_rounds: int = Field(description="goal-sampling rounds (pose and TSR goals)")
    ik_calls: int
    ik_solutions: int
    goal_candidates: int = Field(description="distinct goal configurations found")
    goals_in_collision: int
    goals: int = Field(description="free goal configurations the search went to")
    collision_checks: int
    time_to_first_goal: float | None = Field(
        description="first free goal configuration, from the call's start"
    )
    ik_time: float
    planning_time: float
    total_time: float = Field(description="from the call's start, [s] (queue_time is before it)")
    queue_time: float = Field(description="from the request's arrival to the call's start, [s]")
    budget_exhausted: bool = Field(description="the time budget ended the search")
    path_status: str | None = Field(description="direct (straight segment) or exact (RRT-Connect)")
    padding: float = Field(description="collision margin the motion used, [m]")


class MotionResponse(WireModel):
    """A motion, or on failure the reason code (a result, not an error: the request was fine)."""

    success: bool
    reason: MotionReason | None = Field(description="null on success")
    message: str
    goal: list[float] | None = Field(description="goal joint positions reached (the trajectory's last point)")
    trajectory: JointTrajectory | None
    statistics: MotionStatistics


# ----------------------------------------------------------------------------------- IK


class IKOptionsWire(WireModel):
    """IK tolerances and budget; omitted fields take the solver's defaults."""

    position_tolerance: Positive | None = Field(default=None, description="in [m]")
    orientation_tolerance: Positive | None = Field(default=None, description="in [rad]")
    max_restarts: Annotated[int, Field(ge=0, le=1000), INTEGRAL] | None = Field(
        default=None, description="random restarts after the seed"
    )
    max_iterations: Annotated[int, Field(ge=1, le=100_000), INTEGRAL] | None = Field(
        default=None, description="iterations per attempt"
    )


class IKRequest(WireModel):
    """IK for one TCP pose in the base frame, seeded from ``seed`` (default: the robot's home)."""

    pose: Pose
    seed: list[Finite] | None = joints_field("IK seed joint positions; default: home", default=None)
    options: IKOptionsWire | None = None
    random_seed: Seed | None = Field(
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

    pointer: str = Field(
        description="JSON pointer (RFC 6901) into the request body; empty for the whole body",
        examples=["/poses/0/orientation/w"],
    )
    message: str
    type: str


#: A real 422 (a zero quaternion in a reachability batch), the example of the Problem schema.
_PROBLEM_EXAMPLE: dict[str, Any] = {
    "type": "urn:gmmgrasp:problem:invalid-input",
    "title": "Invalid input",
    "status": 422,
    "detail": "/poses/0/orientation: zero quaternion (x, y, z, w); it must have a non-zero norm",
    "instance": "/v1/robots/panda/reachability",
    "code": "invalid-input",
    "field": "/poses/0/orientation",
}


class Problem(BaseModel):
    """RFC 9457 problem details (``application/problem+json``) with gmmgrasp extension members."""

    model_config = ConfigDict(extra="allow", json_schema_extra={"examples": [_PROBLEM_EXAMPLE]})

    type: str = Field(description="URI of the problem type, one per error class")
    title: str
    status: int
    detail: str
    instance: str | None = None
    code: str = Field(description="machine-readable slug of the error class")
    errors: list[ValidationIssue] | None = Field(
        default=None, description="request validation issues (the first 20; errors_total counts all)"
    )
    errors_total: int | None = Field(default=None, description="how many validation issues there were")
    field: str | None = Field(default=None, description="the offending field or bound, if known")
    bound: str | None = Field(default=None, description="the bound exceeded (limit-exceeded)")
    limit: float | None = None
    got: float | None = None
    valid: list[str] | None = Field(default=None, description="valid names (unknown-robot, ...)")
    retry_after: float | None = Field(default=None, description="in [s] (service-busy)")


# ----------------------------------------------------------------------------------- base placement


class Point2(WireModel):
    """A point on the floor: x and y in the map frame, in [m]."""

    x: Coordinate
    y: Coordinate


class BoxRegion(WireModel):
    """An axis-aligned rectangle of the floor (map frame) where the mobile base frame's origin may stand."""

    type: Literal["box"]
    x: Interval = Field(description="x range, [m]")
    y: Interval = Field(description="y range, [m]")


class PolygonRegion(WireModel):
    """A simple polygon on the floor (map frame) where the mobile base frame's origin may stand."""

    type: Literal["polygon"]
    vertices: list[Point2] = Field(
        min_length=3, **limited("max_region_vertices", "vertices in order, either winding, [m]")
    )


PlacementRegion = Annotated[BoxRegion | PolygonRegion, Field(discriminator="type")]


class CircleFootprint(WireModel):
    """A round mobile base, centred on the mobile base frame."""

    type: Literal["circle"]
    radius: Annotated[float, Field(allow_inf_nan=False, gt=0.0, le=10.0)] = Field(description="in [m]")


class BoxFootprint(WireModel):
    """A rectangular mobile base, centred on the mobile base frame, sides along its x and y axes."""

    type: Literal["box"]
    size_x: Annotated[float, Field(allow_inf_nan=False, gt=0.0, le=20.0)] = Field(description="in [m]")
    size_y: Annotated[float, Field(allow_inf_nan=False, gt=0.0, le=20.0)] = Field(description="in [m]")


Footprint = Annotated[CircleFootprint | BoxFootprint, Field(discriminator="type")]


#: A turn between two ranked bases, [rad].
YawSeparation = Annotated[float, Field(ge=0.0, le=3.141592653589793, allow_inf_nan=False)]


class BasePlacementOptionsWire(WireModel):
    """Base placement tunables; omitted fields take the search's defaults (``placement.PlacementOptions``)."""

    time_budget: Positive = Field(default=2.0, **limited("max_plan_time", "bound on the whole call, in [s]"))
    n_grasps: Annotated[int, Field(ge=1), INTEGRAL] | None = Field(
        default=None, **limited("max_placement_grasps", "candidate grasps scored at every base (default 64)")
    )
    combine: Literal["max", "any"] | None = Field(
        default=None,
        description="a base's score from its grasps' probabilities: max (default; the grasps of one object "
        "are far from independent) or any = 1 - prod(1 - p)",
    )
    coarse_resolution: Annotated[float, Field(ge=0.01, le=5.0, allow_inf_nan=False)] | None = Field(
        default=None, description="coarse grid step, [m] (default 0.15)"
    )
    yaw_steps: Annotated[int, Field(ge=1, le=360), INTEGRAL] | None = Field(
        default=None, description="coarse yaws over a full turn (default 12)"
    )
    refine: Annotated[int, Field(ge=0, le=100), INTEGRAL] | None = Field(
        default=None, description="best coarse bases searched again on the fine grid (default 8)"
    )
    fine_resolution: Annotated[float, Field(ge=0.005, le=5.0, allow_inf_nan=False)] | None = Field(
        default=None, description="fine grid step, [m] (default 0.05)"
    )
    fine_yaw_steps: Annotated[int, Field(ge=1, le=36), INTEGRAL] | None = Field(
        default=None, description="fine yaws over one coarse yaw step (default 3)"
    )
    min_separation: Annotated[float, Field(ge=0.0, le=10.0, allow_inf_nan=False)] | None = Field(
        default=None, description="ranked bases at least this far apart, [m] (default 0.25) ..."
    )
    min_yaw_separation: YawSeparation | None = Field(
        default=None, description="... or turned at least this much, [rad] (default pi/4)"
    )
    footprint_padding: Annotated[float, Field(ge=0.0, le=1.0, allow_inf_nan=False)] | None = Field(
        default=None, description="clearance between the footprint and floor obstacles, [m] (default 0.05)"
    )
    verify: bool = Field(default=True, description="check the best bases with IK and collision checks")
    verify_candidates: Annotated[int, Field(ge=1, le=100), INTEGRAL] | None = Field(
        default=None, description="bases verified at most, best first, until one passes (default 5)"
    )
    verify_grasps: Annotated[int, Field(ge=1, le=256), INTEGRAL] | None = Field(
        default=None, description="grasps tried per verified base, most probable first (default 16)"
    )
    grid: bool = Field(default=False, description="return the coarse score map")


class BasePlacementRequest(WireModel):
    """Where should the mobile base stand to grasp the object? Every pose and obstacle is in one map
    frame whose floor is z = 0 (not the robot's base frame)."""

    model_config = ConfigDict(json_schema_extra=OBJECT_XOR_TSRS)

    object_pose: Pose = Field(description="object frame in the map frame")
    object: ObjectTemplate | None = Field(default=None, description="a template (give this or tsrs)")
    tsrs: list[TSR] | None = Field(
        default=None, min_length=1, **limited("max_tsrs", "TSRs in the object frame (give this or object)")
    )
    target: Obstacle | None = Field(
        default=None,
        description="collision shape of the object, map frame (default: the template's shape; none for tsrs)",
    )
    gripper: GripperParams | None = None
    template_options: TemplateOptionsWire | None = None
    region: PlacementRegion = Field(description="where the mobile base frame's origin may stand")
    yaw: Interval = Field(
        default=Interval(lower=-3.141592653589793, upper=3.141592653589793),
        description="yaws the mobile base may take, [rad] about the map's z",
    )
    mount_height: Annotated[float, Field(gt=0.0, le=5.0, allow_inf_nan=False)] | None = Field(
        default=None, description="the arm's base frame over the floor, [m]; default: the robot spec's"
    )
    footprint: Footprint | None = Field(
        default=None, description="the mobile base's outline; default: the robot spec's"
    )
    floor_obstacles: list[BoxObstacle] = Field(
        default_factory=list,
        **limited(
            "max_obstacles",
            "boxes standing on the floor, map frame: they block the base (where their bottom is below the "
            "mount) and the arm; the bound holds for floor_obstacles and obstacles together",
        ),
    )
    obstacles: list[Obstacle] = Field(
        default_factory=list,
        **limited("max_obstacles", "obstacles for the arm only, map frame, without the target"),
    )
    n: Annotated[int, Field(ge=1, le=100), INTEGRAL] = Field(default=5, description="placements to return")
    seed: Seed | None = Field(default=0, description="grasp candidates and IK restarts; null: fresh entropy")
    options: BasePlacementOptionsWire | None = None


class PlacementGrasp(WireModel):
    """One candidate grasp as seen from a base."""

    candidate_index: int = Field(description="index in the request's candidate set (same at every base)")
    pose: Pose = Field(description="TCP pose in the map frame")
    probability: float = Field(description="calibrated P(reachable | pose) from this base")
    tsr_index: int


class PlacementVerification(WireModel):
    """What the planning pipeline found at a base: a grasp, its goal configuration and approach."""

    candidate_index: int = Field(description="the grasp verified (index in the candidate set)")
    goal: list[float] = Field(description="goal joint positions, in joint_names order")
    pregrasp: list[float] | None = Field(description="pre-grasp joint positions (null: no pre-grasp)")
    approach: Literal["tcp", "vertical"]
    pregrasp_offset: float = Field(description="pre-grasp distance from the grasp, [m]")


class BasePlacement(WireModel):
    """A base pose: the mobile base frame at ``(x, y)`` [m] turned ``yaw`` [rad] on the map's floor."""

    x: float
    y: float
    yaw: float
    score: float = Field(description="the combined probability that a grasp is reachable from here")
    pose: Pose = Field(description="mobile base frame in the map frame")
    arm_base_pose: Pose = Field(description="the arm's base frame in the map frame")
    grasps: list[PlacementGrasp] = Field(
        description="up to five candidate grasps here: the verified one first, then the most probable"
    )
    verified: bool | None = Field(description="null: not checked; else whether IK and collision checks pass")
    verification: PlacementVerification | None


class ScoreGridWire(WireModel):
    """The coarse score map: cell ``(ix, iy)`` centred at ``(origin_x + ix * resolution, origin_y + iy *
    resolution)`` [m]; lists are row-major in y (``index = iy * nx + ix``)."""

    origin_x: float
    origin_y: float
    resolution: float = Field(description="cell size, [m]")
    nx: int
    ny: int
    score: list[float] = Field(description="best score over the yaws of the free bases in the cell (0: none)")
    yaw: list[float] = Field(description="the yaw of that best score, [rad]")
    free: list[bool] = Field(description="the cell is in the region and some yaw there is clear of obstacles")


class BasePlacementStatistics(WireModel):
    """What the call did; times in [s]. Field for field ``placement.PlacementStatistics``."""

    grasps: int = Field(description="candidate grasps scored at every base")
    coarse_bases: int = Field(description="base poses of the coarse grid inside the region")
    free_bases: int = Field(description="of those, clear of floor obstacles (scored)")
    fine_bases: int = Field(description="base poses scored in the fine search")
    pairs_scored: int = Field(description="base x grasp pairs looked up in the table")
    verified_bases: int
    ik_calls: int
    scoring_time: float
    verification_time: float
    total_time: float = Field(description="from the call's start, [s] (queue_time is before it)")
    queue_time: float
    budget_exhausted: bool


PlacementReason = Literal[
    "empty_region", "region_blocked", "out_of_reach", "not_verified", "time_budget_exceeded"
]


class BasePlacementResponse(WireModel):
    """Ranked base poses, or on failure a reason code (a result, not an error: the request was fine).

    With verification the first placement is the best that passed it; ``not_verified`` still ranks the
    placements by the table's estimate."""

    success: bool
    reason: PlacementReason | None = Field(description="null on success")
    message: str
    mobile_base_frame: str
    mount_height: float = Field(description="the arm's base frame over the floor used, [m]")
    placements: list[BasePlacement]
    grid: ScoreGridWire | None
    statistics: BasePlacementStatistics
