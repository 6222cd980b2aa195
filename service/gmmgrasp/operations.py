"""The service's operations: ``(LoadedRobot, request model) -> response model``, shared by both adapters.

HTTP routers and Zenoh handlers call these and nothing else, so the two interfaces cannot drift:
same validation, same limits, same metrics, same answers. Everything here is synchronous and may
be CPU-heavy; the adapters decide which thread runs it (see ``pools``).
"""

from __future__ import annotations

import dataclasses
import re
import threading
from typing import Any, TypeVar

import numpy as np
import pydantic_core

from gmmgrasp import collision, schemas
from gmmgrasp import grasps as grasp_domain
from gmmgrasp import placement as placement_domain
from gmmgrasp.boundary import metrics
from gmmgrasp.conversions import (
    check_interval,
    few_rows_to_matrices,
    joint_vector,
    matrices_to_wire_poses,
    matrix_to_wire_pose,
    pose_to_matrix,
    wire_poses_to_matrices,
)
from gmmgrasp.errors import InvalidInputError, LimitExceededError, NoTableError
from gmmgrasp.kinematics import IKOptions
from gmmgrasp.mesh_wire import MeshFaces, MeshVertices
from gmmgrasp.planning import motion as motion_planning
from gmmgrasp.planning import pipeline as planning
from gmmgrasp.planning.trajectory import JointTrajectory as DomainTrajectory
from gmmgrasp.registry import LoadedRobot, Registry
from gmmgrasp.robots.spec import FootprintSpec, GripperSpec, MobileBaseSpec, RobotSpec
from gmmgrasp.schemas import (
    TSR,
    BoxObject,
    BoxObstacle,
    CylinderObject,
    CylinderObstacle,
    Grasp,
    GraspsRequest,
    GraspsResponse,
    GripperInfo,
    IKRequest,
    IKResponse,
    JointGoal,
    JointInfo,
    JointTrajectory,
    JointTrajectoryPoint,
    MeshObstacle,
    MotionOptionsWire,
    MotionRequest,
    MotionResponse,
    MotionStatistics,
    PlannedGrasp,
    PlanOptionsWire,
    PlanRequest,
    PlanResponse,
    PlanStatistics,
    PoseGoal,
    ReachabilityRequest,
    ReachabilityResponse,
    RobotInfo,
    RobotList,
    RobotSummary,
    SphereObstacle,
    TableInfo,
    TSRGoal,
    VoxelTable,
)
from gmmgrasp.se3 import Poses
from gmmgrasp.settings import Limits
from gmmgrasp.tables import ReachabilityQuery, ReachabilityTable

AnyObstacle = BoxObstacle | SphereObstacle | CylinderObstacle | MeshObstacle
WireOptions = TypeVar("WireOptions", PlanOptionsWire, MotionOptionsWire, schemas.BasePlacementOptionsWire)


def check_limit(bound: str, limit: float, got: float) -> None:
    """Raise ``LimitExceededError`` (413, naming ``bound``) when ``got > limit``."""
    if got > limit:
        raise LimitExceededError(bound, limit, got)


def with_time_budget(wire: WireOptions, limits: Limits) -> WireOptions:
    """``wire`` with its call's time budget: the request's (413 over ``max_plan_time``), or when the
    request leaves it out the default capped at ``max_plan_time`` (a default the service would refuse
    is no default; the served OpenAPI document shows the capped one)."""
    if "time_budget" in wire.model_fields_set:
        check_limit("max_plan_time", limits.max_plan_time, wire.time_budget)
        return wire
    return wire.model_copy(update={"time_budget": min(wire.time_budget, limits.max_plan_time)})


# ----------------------------------------------------------------------------------- robots


def _opt_int(meta: dict[str, Any], *keys: str) -> int | None:
    for k in keys:
        v = meta.get(k)
        if isinstance(v, int | float) and not isinstance(v, bool):
            return int(v)
    return None


def table_info(loaded: LoadedRobot) -> TableInfo | None:
    """The wire description of a robot's loaded table (None without one)."""
    if loaded.table is None or loaded.table_path is None:
        return None
    meta: dict[str, Any] = dict(loaded.table.metadata)
    rep = meta.get("representation")
    return TableInfo(
        file=loaded.table_path.name,
        sha256=loaded.table_sha256,
        format_version=_opt_int(meta, "format_version"),
        representation=str(rep) if rep is not None else None,
        # from the loaded arrays, not the metadata (which never carried the counts); the grid keeps
        # its resolution as float32, so 0.05 reads 0.05000000074505806 unless rounded (to 0.1 um)
        resolution=round(float(loaded.table.resolution), 7),
        voxels=int(np.prod(loaded.table.grid.shape)),
        nonempty_voxels=loaded.table.n_slots,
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
        tcp_in_tip={
            "position": {"x": tcp.position[0], "y": tcp.position[1], "z": tcp.position[2]},
            "orientation": {
                "x": tcp.orientation[0],
                "y": tcp.orientation[1],
                "z": tcp.orientation[2],
                "w": tcp.orientation[3],
            },
        },
        gripper=GripperInfo(max_opening=r.spec.gripper.max_opening, finger_depth=r.spec.gripper.finger_depth),
        model_hash=r.model_hash,
        table=table_info(loaded),
    )


def voxel_table(loaded: LoadedRobot) -> VoxelTable:
    """Every sampled voxel of the robot's table with r_v, IK attempt counts and GMM size (for pictures)."""
    table = loaded.table
    if table is None:
        raise NoTableError(loaded.name)
    attempts = np.asarray(table.voxel_attempts, dtype=np.int64)
    voxels = np.flatnonzero(attempts > 0)
    reachable = np.asarray(table.voxel_reachable, dtype=np.int64)[voxels]
    slot = table.voxel_slot[voxels]
    components = np.where(slot >= 0, table.slot_n_components[np.maximum(slot, 0)], -1)
    r_v = np.where(slot >= 0, table.slot_r[np.maximum(slot, 0)], 0.0)
    build = table.metadata.get("build")
    build = build if isinstance(build, dict) else {}
    origin = table.grid.origin
    nx, ny, nz = table.grid.shape
    return VoxelTable(
        robot=loaded.name,
        table_sha256=loaded.table_sha256,
        origin={"x": float(origin[0]), "y": float(origin[1]), "z": float(origin[2])},
        resolution=float(table.resolution),
        nx=nx,
        ny=ny,
        nz=nz,
        voxels=voxels.tolist(),
        # 4 decimals: the fractions come from at most ~1e4 attempts per voxel; halves the JSON
        r_v=np.round(r_v, 4).tolist(),
        attempts=attempts[voxels].tolist(),
        reachable=reachable.tolist(),
        components=components.tolist(),
        max_attempts=_opt_int(build, "max_attempts"),
        target_samples=_opt_int(build, "samples"),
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


# ----------------------------------------------------------------------------------- reachability


def require_table(loaded: LoadedRobot) -> ReachabilityTable:
    """The robot's table; a robot served without one raises ``NoTableError`` (409)."""
    if loaded.table is None:
        raise NoTableError(loaded.name)
    table: ReachabilityTable = loaded.table
    return table


def _grasp_limits(limits: Limits) -> grasp_domain.GraspLimits:
    return grasp_domain.GraspLimits(
        max_poses_per_request=limits.max_poses_per_request,
        max_grasps=limits.max_grasps,
        max_tsrs=limits.max_tsrs,
    )


def reachability(loaded: LoadedRobot, request: ReachabilityRequest, limits: Limits) -> ReachabilityResponse:
    """Calibrated probability, raw density and in-workspace flag of every pose (one vectorised query).

    The poses are checked once, here (count, finite, non-zero quaternions, normalised); the table's
    query takes them as ``Poses`` without checking again."""
    table = require_table(loaded)
    check_limit("max_poses_per_request", limits.max_poses_per_request, len(request.poses))
    result = _query(loaded, table, wire_poses_to_matrices(request.poses, "/poses"))
    # model_construct: the lists come straight from float64/bool arrays, nothing to validate.
    return ReachabilityResponse.model_construct(**_answer_fields(loaded.name, result))


def reachability_json_of_rows(loaded: LoadedRobot, rows: list[list[float]], limits: Limits) -> bytes:
    """The JSON of ``reachability``'s answer for up to ``SCALAR_POSES`` poses given as rows ``x, y, z,
    qx, qy, qz, qw`` of Python floats (a request's poses as the Zenoh adapter's fast way reads them,
    ``bus.fastpath``): the same checks in the same order, the same counts, and the bytes
    ``model_dump_json`` gives of the answer model, without building it (``model_construct`` alone takes
    longer than the table's query of one pose). The same bytes: tested."""
    table = require_table(loaded)
    check_limit("max_poses_per_request", limits.max_poses_per_request, len(rows))
    return reachability_json(loaded.name, _query(loaded, table, few_rows_to_matrices(rows, "/poses")))


def reachability_json(robot: str, result: ReachabilityQuery) -> bytes:
    """``ReachabilityResponse(robot, result...).model_dump_json()``'s bytes: pydantic-core's serializer of
    the same values, field by field in the model's order."""
    return pydantic_core.to_json(_answer_fields(robot, result))


def _answer_fields(robot: str, result: ReachabilityQuery) -> dict[str, Any]:
    """``ReachabilityResponse``'s fields of ``result``, in the model's order (its JSON is in this order)."""
    return {
        "robot": robot,
        "probability": result.probability.tolist(),
        "density": result.density.tolist(),
        "in_workspace": result.in_workspace.tolist(),
        "voxel": result.voxel.tolist(),
    }


def _query(loaded: LoadedRobot, table: ReachabilityTable, T_base_tcp: Poses) -> ReachabilityQuery:
    result = table.query_poses(T_base_tcp)
    metrics.labelled(metrics.POSES_QUERIED, loaded.name).inc(T_base_tcp.shape[0])
    return result


# ----------------------------------------------------------------------------------- grasps


_BOUND_NAMES = ("x", "y", "z", "roll", "pitch", "yaw")


def tsr_from_wire(tsr: TSR, pointer: str) -> grasp_domain.TSR:
    """A domain TSR from its wire form; bad bounds or zero quaternions raise naming ``pointer``."""
    intervals = [getattr(tsr.Bw, name) for name in _BOUND_NAMES]
    for name, interval in zip(_BOUND_NAMES, intervals, strict=True):
        check_interval(interval, f"{pointer}/Bw/{name}")
    Bw = np.array([[iv.lower, iv.upper] for iv in intervals], dtype=np.float64)
    T0_w = pose_to_matrix(tsr.T0_w, f"{pointer}/T0_w")
    Tw_e = pose_to_matrix(tsr.Tw_e, f"{pointer}/Tw_e")
    try:
        return grasp_domain.TSR.from_arrays(T0_w, Tw_e, Bw, name=tsr.name)
    except InvalidInputError as exc:
        raise InvalidInputError(
            f"{pointer}: {exc}", field=f"{pointer}/{exc.field or ''}".rstrip("/")
        ) from None


def _template(obj: CylinderObject | BoxObject) -> grasp_domain.ObjectTemplate:
    if isinstance(obj, CylinderObject):
        return grasp_domain.Cylinder(radius=obj.radius, height=obj.height)
    return grasp_domain.Box(size_x=obj.size_x, size_y=obj.size_y, size_z=obj.size_z)


def grasp_tsr_set(loaded: LoadedRobot, request: GraspsRequest, limits: Limits) -> grasp_domain.TSRSet:
    """The TSR set of a grasps (or plan) request: its template with the gripper, or its TSRs."""
    if (request.object is None) == (request.tsrs is None):
        raise InvalidInputError("give exactly one of 'object' (a template) or 'tsrs'", field="/object")
    if request.tsrs is not None:
        check_limit("max_tsrs", limits.max_tsrs, len(request.tsrs))
        return grasp_domain.TSRSet.from_tsrs(
            [tsr_from_wire(t, f"/tsrs/{i}") for i, t in enumerate(request.tsrs)]
        )
    assert request.object is not None
    g = request.gripper
    gripper = (
        GripperSpec(max_opening=g.max_opening, finger_depth=g.finger_depth)
        if g is not None
        else loaded.robot.spec.gripper
    )
    opts = request.template_options
    overrides: dict[str, Any] = opts.model_dump(exclude_none=True) if opts is not None else {}
    if "box_faces" in overrides:
        overrides["box_faces"] = tuple(overrides["box_faces"])
    template_options = grasp_domain.TemplateOptions(**overrides)
    return grasp_domain.template_tsr_set(_template(request.object), gripper, template_options)


#: Largest pose coordinate on the wire, in [m] (``schemas.Coordinate``).
_MAX_COORDINATE = 1e6


def _check_in_range(T: np.ndarray, pointer: str) -> None:
    """Poses composed from in-range inputs can still leave the wire's range: refuse them as input."""
    if T.size and float(np.abs(T[:, :3, 3]).max()) > _MAX_COORDINATE:
        raise InvalidInputError(
            f"{pointer}: the resulting grasp poses lie beyond {_MAX_COORDINATE:g} m of the base",
            field=pointer,
        )


def grasps(loaded: LoadedRobot, request: GraspsRequest, limits: Limits) -> GraspsResponse:
    """Sample ``n`` grasps for the object (``gmm`` by default), each with its calibrated probability."""
    table = require_table(loaded)
    check_limit("max_grasps", limits.max_grasps, request.n)
    T_base_object = pose_to_matrix(request.object_pose, "/object_pose")
    tsr_set = grasp_tsr_set(loaded, request, limits)
    samples = grasp_domain.sample_grasps(
        loaded.robot,
        table,
        T_base_object,
        tsr_set,
        request.n,
        sampler=request.sampler,
        seed=request.seed,
        limits=_grasp_limits(limits),
    )
    _check_in_range(samples.T_base_tcp, "/object_pose")
    poses = matrices_to_wire_poses(samples.T_base_tcp)
    names = [t.name for t in tsr_set.tsrs]
    out = [
        Grasp.model_construct(
            pose=pose,
            probability=p,
            density=d,
            in_workspace=w,
            tsr_index=i,
            tsr_name=names[i],
        )
        for pose, p, d, w, i in zip(
            poses,
            samples.probability.tolist(),
            samples.density.tolist(),
            samples.in_workspace.tolist(),
            samples.tsr_index.tolist(),
            strict=True,
        )
    ]
    metrics.GRASPS_SAMPLED.labels(loaded.name, request.sampler).inc(len(out))
    return GraspsResponse(
        robot=loaded.name,
        sampler=request.sampler,
        grasps=out,
        candidates=samples.n_candidates,
        fallback=samples.n_fallback,
    )


# ----------------------------------------------------------------------------------- plan


def _mesh_faces(ob: MeshObstacle, pointer: str) -> np.ndarray:
    """``(F, 3)`` int64 vertex indices; an index past the vertices (even past int64) names its triangle."""
    n = len(ob.vertices)
    faces = ob.triangles.array
    out = np.flatnonzero((faces >= n).any(axis=1))
    if out.size:
        j = int(out[0])
        where = f"{pointer}/triangles/{j}/vertex_indices"
        raise InvalidInputError(
            f"{where}: vertex index {max(ob.triangles.indices(j))} out of range for {n} vertices", field=where
        )
    return faces


def _obstacle_from_wire(ob: AnyObstacle, pointer: str, T: np.ndarray | None = None) -> collision.Obstacle:
    """One wire obstacle in the domain; ``T``: its pose already converted (a scene converts in one batch)."""
    try:
        if T is None:
            T = pose_to_matrix(ob.pose, f"{pointer}/pose")
        if isinstance(ob, BoxObstacle):
            size = np.array([ob.size["x"], ob.size["y"], ob.size["z"]])
            return collision.Box(size, T, name=ob.name)
        if isinstance(ob, SphereObstacle):
            return collision.Sphere(ob.radius, T, name=ob.name)
        if isinstance(ob, CylinderObstacle):
            return collision.Cylinder(ob.radius, ob.length, T, name=ob.name)
        vertices = ob.vertices.array
        faces = _mesh_faces(ob, pointer)
        return collision.Mesh(vertices, faces, T, name=ob.name)
    except InvalidInputError as exc:
        if exc.field and exc.field.startswith(pointer):
            raise
        raise InvalidInputError(f"{pointer}: {exc}", field=pointer) from None


def obstacle_to_wire(ob: collision.Obstacle) -> AnyObstacle:
    """The wire form of a domain obstacle (what a client would send for it; the reverse of
    ``_obstacle_from_wire``)."""
    pose = matrix_to_wire_pose(ob.T_base_obj)
    if isinstance(ob, collision.Box):
        x, y, z = (float(v) for v in ob.size)
        return BoxObstacle(type="box", name=ob.name, pose=pose, size={"x": x, "y": y, "z": z})
    if isinstance(ob, collision.Sphere):
        return SphereObstacle(type="sphere", name=ob.name, pose=pose, radius=ob.radius)
    if isinstance(ob, collision.Cylinder):
        return CylinderObstacle(type="cylinder", name=ob.name, pose=pose, radius=ob.radius, length=ob.length)
    return MeshObstacle(
        type="mesh",
        name=ob.name,
        pose=pose,
        vertices=MeshVertices(ob.vertices),
        triangles=MeshFaces(ob.faces),
    )


def scene_from_wire(
    obstacles: list[AnyObstacle], limits: Limits, target: AnyObstacle | None = None
) -> collision.Scene:
    """The domain scene; bounds on obstacles, triangles and vertices are checked before any work.

    ``max_obstacles`` counts the caller's ``obstacles`` only (the target, sent or from the template,
    is not a scene obstacle); the mesh bounds count every mesh the caller sent, ``target`` included.
    """
    check_limit("max_obstacles", limits.max_obstacles, len(obstacles))
    meshes = [ob for ob in (*obstacles, target) if isinstance(ob, MeshObstacle)]
    check_limit("max_mesh_triangles", limits.max_mesh_triangles, sum(len(m.triangles) for m in meshes))
    check_limit("max_mesh_vertices", limits.max_mesh_vertices, sum(len(m.vertices) for m in meshes))
    # every pose in one batch: per obstacle, the conversion cost more than the obstacle itself
    try:
        T_all = wire_poses_to_matrices([ob.pose for ob in obstacles], "/obstacles") if obstacles else None
    except InvalidInputError as exc:
        where = re.sub(r"^(/obstacles/\d+)", r"\1/pose", exc.field or "/obstacles")
        raise InvalidInputError(re.sub(r"^(/obstacles/\d+)", r"\1/pose", str(exc)), field=where) from None
    scene = collision.Scene(
        tuple(
            _obstacle_from_wire(ob, f"/obstacles/{i}", None if T_all is None else T_all[i])
            for i, ob in enumerate(obstacles)
        )
    )
    collision.validate_scene(scene, _scene_limits(limits, extra_obstacles=0))
    return scene


def _scene_limits(limits: Limits, extra_obstacles: int) -> collision.SceneLimits:
    """The collision layer's limits for the service's: room for ``extra_obstacles`` (the target)."""
    return collision.SceneLimits(
        max_obstacles=limits.max_obstacles + extra_obstacles,
        max_mesh_triangles=limits.max_mesh_triangles,
        max_total_triangles=limits.max_mesh_triangles,
    )


#: Longest RRT-Connect try of a cancellable plan, [s]. A try runs compiled code that reads only its
#: deadline, so it cannot be interrupted: this bounds how long a plan runs on after its caller went.
CANCELLABLE_TRY = 0.1


def _plan_options(
    request: PlanRequest, limits: Limits, cancel: threading.Event | None
) -> planning.PlanOptions:
    """The planner's options for a request: the wire options over the defaults, the service's time
    budget and scene limits, and RRT-Connect tries of at most ``CANCELLABLE_TRY`` when cancellable."""
    wire = with_time_budget(request.options or PlanOptionsWire(), limits)
    overrides: dict[str, Any] = wire.model_dump(exclude_none=True)
    overrides.update(sampler=request.sampler, seed=request.seed)
    options = planning.PlanOptions(**overrides)
    # The checker validates the scene with the target added: one more than the caller's obstacles.
    collision_options = options.collision.model_copy(update={"limits": _scene_limits(limits, 1)})
    options = options.model_copy(update={"collision": collision_options})
    if cancel is None:
        return options
    tries = {
        "planning_time_per_goal": min(options.planning_time_per_goal, CANCELLABLE_TRY),
        "max_planning_time_per_goal": min(options.max_planning_time_per_goal, CANCELLABLE_TRY),
    }
    return options.model_copy(update=tries)


def _plan_tsr_set(
    loaded: LoadedRobot, request: PlanRequest | schemas.BasePlacementRequest, limits: Limits
) -> grasp_domain.TSRSet:
    """The grasp regions of a plan (or base placement), built and limited exactly as ``/grasps`` builds
    them."""
    grasp_request = GraspsRequest(
        object_pose=request.object_pose,
        object=request.object,
        tsrs=request.tsrs,
        gripper=request.gripper,
        template_options=request.template_options,
    )
    return grasp_tsr_set(loaded, grasp_request, limits)


def _plan_target(request: PlanRequest, T_base_object: np.ndarray) -> collision.Obstacle | None:
    """The object to grasp as an obstacle: the request's ``target``, else its template's shape, else none."""
    if request.target is not None:
        return _obstacle_from_wire(request.target, "/target")
    if request.object is not None:
        return planning.target_from_template(_template(request.object), T_base_object)
    return None


def _outcome(reason: str | None, cancel: threading.Event | None) -> str:
    """The metrics label of a plan or motion result: its reason, ``success``, or ``cancelled`` when the
    caller went away before it succeeded (its reason then only says where the search was stopped)."""
    if reason is not None and cancel is not None and cancel.is_set():
        return "cancelled"
    return reason or "success"


def trajectory_to_wire(traj: DomainTrajectory) -> JointTrajectory:
    """The wire ``JointTrajectory`` of a domain one (accelerations 0 where a trajectory has none)."""
    accelerations = np.zeros_like(traj.velocities) if traj.accelerations is None else traj.accelerations
    # model_construct: the planner's own finite floats need no validation, which cost ~1.3 ms of a
    # 250-point trajectory (a tenth of a typical /motion call)
    return JointTrajectory.model_construct(
        joint_names=list(traj.joint_names),
        points=[
            JointTrajectoryPoint.model_construct(
                positions=p, velocities=v, accelerations=a, time_from_start=t
            )
            for p, v, a, t in zip(
                traj.positions.tolist(),
                traj.velocities.tolist(),
                accelerations.tolist(),
                traj.time_from_start.tolist(),
                strict=True,
            )
        ],
    )


def plan(
    loaded: LoadedRobot,
    request: PlanRequest,
    limits: Limits,
    *,
    received_at: float | None = None,
    cancel: threading.Event | None = None,
) -> PlanResponse:
    """Grasp sampling, IK, collision checks and RRT-Connect; failures are reason codes, not errors.

    ``received_at``: ``time.perf_counter()`` when the request arrived; the time budget counts from there,
    so time spent waiting for a plan worker is part of it. ``cancel``: set when the caller has gone
    (an HTTP client hung up); the plan then stops at its next clock check (counted as ``cancelled``).
    """
    robot = loaded.robot
    options = _plan_options(request, limits, cancel)
    if loaded.table is None and options.sampler != "uniform":
        raise NoTableError(loaded.name)
    start = joint_vector(request.start, robot.dof, "/start")
    T_base_object = pose_to_matrix(request.object_pose, "/object_pose")
    tsr_set = _plan_tsr_set(loaded, request, limits)
    scene = scene_from_wire(request.obstacles, limits, request.target)
    result = planning.plan_grasp(
        robot,
        loaded.table,
        scene,
        start if start is not None else robot.home,
        T_base_object,
        tsr_set,
        options,
        target=_plan_target(request, T_base_object),
        received_at=received_at,
        cancel=cancel,
    )
    metrics.PLAN_OUTCOMES.labels(robot.name, _outcome(result.reason, cancel)).inc()
    metrics.PLAN_IK_CALLS.labels(robot.name).inc(result.statistics.ik_calls)
    return plan_result_to_wire(result)


def planned_grasp_to_wire(grasp: planning.ChosenGrasp) -> PlannedGrasp:
    """The wire form of the grasp a plan chose."""
    return PlannedGrasp(
        pose=matrix_to_wire_pose(grasp.T_base_tcp),
        probability=grasp.probability,
        candidate_index=grasp.index,
        tsr_index=grasp.tsr_index,
        approach=grasp.approach,
        pregrasp_offset=grasp.pregrasp_offset,
    )


def plan_result_to_wire(result: planning.PlanResult) -> PlanResponse:
    """The wire ``PlanResponse`` of a domain plan result; ``approach_start`` indexes the trajectory's
    points where the straight approach to the grasp begins."""
    trajectory = None
    approach_start = None
    if result.trajectory is not None:
        trajectory = trajectory_to_wire(result.trajectory)
        if result.approach_index is not None:
            approach_start = int(result.trajectory.waypoint_indices[result.approach_index])
    return PlanResponse(
        success=result.success,
        reason=result.reason,
        message=result.message,
        grasp=None if result.grasp is None else planned_grasp_to_wire(result.grasp),
        goal=None if result.goal_q is None else result.goal_q.tolist(),
        pregrasp=None if result.pregrasp_q is None else result.pregrasp_q.tolist(),
        approach_start=approach_start,
        trajectory=trajectory,
        statistics=PlanStatistics(**dataclasses.asdict(result.statistics)),
    )


# ----------------------------------------------------------------------------------- motion


def _motion_options(
    request: MotionRequest, limits: Limits, with_target: bool
) -> motion_planning.MotionOptions:
    wire = with_time_budget(request.options or MotionOptionsWire(), limits)
    defaults = motion_planning.MotionOptions()
    overrides: dict[str, Any] = {"time_budget": wire.time_budget, "seed": request.seed}
    for name in ("max_goals", "goal_samples", "planning_time_per_goal"):
        value = getattr(wire, name)
        if value is not None:
            overrides[name] = value
    rrt: dict[str, Any] = {
        k: getattr(wire, k) for k in ("resolution", "range") if getattr(wire, k) is not None
    }
    if rrt:
        overrides["rrt"] = defaults.rrt.model_copy(update=rrt)
    # the checker validates the scene with the target added: one more than the caller's obstacles
    scene_limits = _scene_limits(limits, 1 if with_target else 0)
    overrides["collision"] = defaults.collision.model_copy(update={"limits": scene_limits})
    return defaults.model_copy(update=overrides)


def motion_goal_from_wire(
    goal: JointGoal | PoseGoal | TSRGoal, dof: int, limits: Limits
) -> motion_planning.MotionGoal:
    """The domain goal of a wire goal; bad vectors, poses or TSRs raise naming ``/goal/...``."""
    if isinstance(goal, JointGoal):
        q = joint_vector(goal.positions, dof, "/goal/positions")
        assert q is not None
        return motion_planning.JointGoal(q, goal.tolerance)
    if isinstance(goal, PoseGoal):
        return motion_planning.PoseGoal(
            pose_to_matrix(goal.pose, "/goal/pose"), goal.position_tolerance, goal.orientation_tolerance
        )
    check_limit("max_tsrs", limits.max_tsrs, len(goal.tsrs))
    tsr_set = grasp_domain.TSRSet.from_tsrs(
        [tsr_from_wire(t, f"/goal/tsrs/{i}") for i, t in enumerate(goal.tsrs)]
    )
    T_base_object = (
        np.eye(4) if goal.object_pose is None else pose_to_matrix(goal.object_pose, "/goal/object_pose")
    )
    return motion_planning.TSRGoal(tsr_set, T_base_object)


def motion(
    loaded: LoadedRobot,
    request: MotionRequest,
    limits: Limits,
    *,
    received_at: float | None = None,
    cancel: threading.Event | None = None,
) -> MotionResponse:
    """Goal configurations (IK for pose and TSR goals), collision checks and RRT-Connect to any of them.

    Failures are reason codes, not errors; ``received_at`` and ``cancel`` as for ``plan``.
    """
    robot = loaded.robot
    options = _motion_options(request, limits, request.target is not None)
    start = joint_vector(request.start, robot.dof, "/start")
    goal = motion_goal_from_wire(request.goal, robot.dof, limits)
    scene = scene_from_wire(request.obstacles, limits, request.target)
    target = None if request.target is None else _obstacle_from_wire(request.target, "/target")
    result = motion_planning.plan_motion(
        robot,
        start if start is not None else robot.home,
        goal,
        scene,
        options,
        target=target,
        received_at=received_at,
        cancel=cancel,
    )
    st = result.statistics
    metrics.MOTION_OUTCOMES.labels(robot.name, request.goal.type, _outcome(result.reason, cancel)).inc()
    metrics.PLAN_IK_CALLS.labels(robot.name).inc(st.ik_calls)
    return MotionResponse(
        success=result.success,
        reason=result.reason,
        message=result.message,
        goal=None if result.goal_q is None else result.goal_q.tolist(),
        trajectory=None if result.trajectory is None else trajectory_to_wire(result.trajectory),
        statistics=MotionStatistics(**dataclasses.asdict(st)),
    )


# ----------------------------------------------------------------------------------- base placement


def _region_from_wire(region: schemas.BoxRegion | schemas.PolygonRegion, limits: Limits) -> np.ndarray:
    """The region's vertices ``(V, 2)`` [m] in the map frame; bad intervals raise naming ``/region``."""
    if isinstance(region, schemas.BoxRegion):
        check_interval(region.x, "/region/x")
        check_interval(region.y, "/region/y")
        x, y = region.x, region.y
        return np.array([[x.lower, y.lower], [x.upper, y.lower], [x.upper, y.upper], [x.lower, y.upper]])
    check_limit("max_region_vertices", limits.max_region_vertices, len(region.vertices))
    return np.array([[v.x, v.y] for v in region.vertices], dtype=np.float64)


def _mobile_base(robot_spec: RobotSpec, request: schemas.BasePlacementRequest) -> MobileBaseSpec:
    """The robot spec's mobile base with the request's footprint and mount height, or the request's alone."""
    spec: MobileBaseSpec | None = robot_spec.mobile_base
    footprint = None
    if request.footprint is not None:
        footprint = FootprintSpec.model_validate(request.footprint.model_dump())
    if spec is None:
        if footprint is None or request.mount_height is None:
            raise InvalidInputError(
                f"robot {robot_spec.name!r} has no mobile_base in its spec: give footprint and mount_height",
                field="/footprint",
            )
        return MobileBaseSpec(frame="mobile_base", mount_height=request.mount_height, footprint=footprint)
    update: dict[str, Any] = {}
    if footprint is not None:
        update["footprint"] = footprint
    if request.mount_height is not None:
        update["mount_height"] = request.mount_height
    return spec.model_copy(update=update)


def _placement_options(
    request: schemas.BasePlacementRequest, limits: Limits
) -> placement_domain.PlacementOptions:
    wire = with_time_budget(request.options or schemas.BasePlacementOptionsWire(), limits)
    if wire.n_grasps is not None:
        check_limit("max_placement_grasps", limits.max_placement_grasps, wire.n_grasps)
    default_grasps = placement_domain.PlacementOptions.model_fields["n_grasps"].default
    overrides: dict[str, Any] = wire.model_dump(exclude_none=True)
    overrides.update(
        n_results=request.n,
        seed=request.seed,
        mount_height=request.mount_height,
        max_bases=limits.max_placement_bases,
    )
    overrides.setdefault("n_grasps", min(default_grasps, limits.max_placement_grasps))
    # the verification's checker holds the arm's scene to the service's bounds, with room for the
    # target (as a plan's); the floor and base body it adds are the placement's own (VERIFICATION_EXTRAS)
    verify = placement_domain.PlacementOptions().plan
    collision_options = verify.collision.model_copy(update={"limits": _scene_limits(limits, 1)})
    overrides["plan"] = verify.model_copy(update={"collision": collision_options})
    return placement_domain.PlacementOptions(**overrides)


#: Candidate grasps listed per placement.
_PLACEMENT_GRASPS = 5


def _placement_to_wire(
    p: placement_domain.Placement, result: placement_domain.PlacementResult
) -> schemas.BasePlacement:
    v = p.verification
    # the verified grasp first, then the most probable others: five in all
    order = np.arange(p.grasps.size)
    if v is not None:
        first = np.flatnonzero(p.grasps == v.grasp_index)
        order = np.concatenate([first, order[order != first[0]]]) if first.size else order
    order = order[:_PLACEMENT_GRASPS]
    best = p.grasps[order]
    poses = matrices_to_wire_poses(result.grasps_in_map[best]) if best.size else []
    grasps = [
        schemas.PlacementGrasp(
            candidate_index=int(i),
            pose=pose,
            probability=float(prob),
            tsr_index=int(result.grasp_tsr_index[i]),
        )
        for i, pose, prob in zip(best.tolist(), poses, p.probabilities[order].tolist(), strict=True)
    ]
    verification = None
    if v is not None:
        verification = schemas.PlacementVerification(
            candidate_index=v.grasp_index,
            goal=v.q_goal.tolist(),
            pregrasp=None if v.q_pregrasp is None else v.q_pregrasp.tolist(),
            approach=v.approach,
            pregrasp_offset=v.pregrasp_offset,
        )
    return schemas.BasePlacement(
        x=p.x,
        y=p.y,
        yaw=p.yaw,
        score=p.score,
        pose=matrix_to_wire_pose(p.T_map_mobile),
        arm_base_pose=matrix_to_wire_pose(p.T_map_base),
        grasps=grasps,
        verified=p.verified,
        verification=verification,
    )


def base_placement(
    loaded: LoadedRobot,
    request: schemas.BasePlacementRequest,
    limits: Limits,
    *,
    received_at: float | None = None,
    cancel: threading.Event | None = None,
) -> schemas.BasePlacementResponse:
    """Ranked mobile-base poses in a floor region from which the arm reaches a grasp of the object.

    Scores candidate bases x grasps with the table, verifies the best with IK and collision checks;
    failures are reason codes, not errors. ``received_at`` and ``cancel`` as for ``plan``.
    """
    robot = loaded.robot
    table = require_table(loaded)
    options = _placement_options(request, limits)
    check_limit("max_obstacles", limits.max_obstacles, len(request.obstacles) + len(request.floor_obstacles))
    meshes = [ob for ob in (*request.obstacles, request.target) if isinstance(ob, MeshObstacle)]
    check_limit("max_mesh_triangles", limits.max_mesh_triangles, sum(len(m.triangles) for m in meshes))
    check_limit("max_mesh_vertices", limits.max_mesh_vertices, sum(len(m.vertices) for m in meshes))
    region = _region_from_wire(request.region, limits)
    check_interval(request.yaw, "/yaw")
    mobile = _mobile_base(robot.spec, request)
    T_map_object = pose_to_matrix(request.object_pose, "/object_pose")
    tsr_set = _plan_tsr_set(loaded, request, limits)
    # map-frame obstacles are not validated as a scene here: a map may lie far from its origin; each
    # verification validates the obstacles within the arm's reach, in the arm's base frame
    floor = tuple(
        _obstacle_from_wire(ob, f"/floor_obstacles/{i}") for i, ob in enumerate(request.floor_obstacles)
    )
    obstacles = tuple(_obstacle_from_wire(ob, f"/obstacles/{i}") for i, ob in enumerate(request.obstacles))
    if request.target is not None:
        target: collision.Obstacle | None = _obstacle_from_wire(request.target, "/target")
    elif request.object is not None:
        target = planning.target_from_template(_template(request.object), T_map_object)
    else:
        target = None
    result = placement_domain.place_base(
        robot,
        table,
        T_map_object,
        tsr_set,
        region,
        (request.yaw.lower, request.yaw.upper),
        mobile_base=mobile,
        floor_obstacles=tuple(ob for ob in floor if isinstance(ob, collision.Box)),
        obstacles=obstacles,
        target=target,
        options=options,
        received_at=received_at,
        cancel=cancel,
    )
    return schemas.BasePlacementResponse(
        success=result.success,
        reason=result.reason,
        message=result.message,
        mobile_base_frame=mobile.frame,
        mount_height=result.mount_height,
        placements=[_placement_to_wire(p, result) for p in result.placements],
        grid=_grid_to_wire(result.grid) if result.grid is not None else None,
        statistics=schemas.BasePlacementStatistics(**dataclasses.asdict(result.statistics)),
    )


def _grid_to_wire(g: placement_domain.ScoreGrid) -> schemas.ScoreGridWire:
    return schemas.ScoreGridWire(
        origin_x=g.origin_x,
        origin_y=g.origin_y,
        resolution=g.resolution,
        nx=g.nx,
        ny=g.ny,
        score=g.score.tolist(),
        yaw=g.yaw.tolist(),
        free=g.free.tolist(),
    )
