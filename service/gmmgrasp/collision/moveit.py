"""Read MoveIt ``PlanningScene`` messages (YAML or a parsed dict) into scene obstacles.

A MoveIt user keeps scenes as ``moveit_msgs/PlanningScene`` YAML (``rosrun moveit_ros_planning
moveit_publish_scene_from_text`` aside, ``rostopic echo`` and MotionBenchMaker both write it). Only the
world's collision objects matter here: ``world.collision_objects[]``, each with an ``id``, an optional
object ``pose`` (MoveIt >= 1.1; primitive and mesh poses are then relative to it), and any number of
``primitives`` / ``primitive_poses`` and ``meshes`` / ``mesh_poses``. MoveIt conventions, kept as they
are: a box's ``dimensions`` are its full edge lengths ``[x, y, z]``, a cylinder's are ``[height,
radius]`` (centred, axis along its local z), a sphere's ``[radius]``; quaternions are ``(x, y, z, w)``.
Positions and quaternions may be lists (MotionBenchMaker) or ``{x, y, z[, w]}`` maps (``rostopic echo``).

Every object must be in the robot's base frame (``header.frame_id`` empty, ``world``, or one of
``base_frames``) unless its frame is given in ``frame_transforms`` as ``T_base_frame`` (4, 4). Cones,
planes and octomaps have no obstacle type here and are refused with the object's id, never dropped.
Each primitive or mesh becomes one obstacle named ``<id>`` (or ``<id>/<k>`` when an object has more).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
import yaml  # type: ignore[import-untyped]  # PyYAML ships no type stubs
from scipy.spatial.transform import Rotation

from gmmgrasp.collision.scene import Box, Cylinder, Mesh, Obstacle, Sphere
from gmmgrasp.errors import InvalidInputError
from gmmgrasp.se3 import FloatArray

# shape_msgs/SolidPrimitive type constants
_PRIMITIVE_TYPES = {1: "box", 2: "sphere", 3: "cylinder", 4: "cone"}
_IDENTITY_FRAMES = frozenset({"", "world", "/world"})


def _vector(value: Any, keys: str, where: str) -> FloatArray:
    if isinstance(value, Mapping):
        try:
            value = [value[k] for k in keys]
        except KeyError as exc:
            raise InvalidInputError(f"{where}: missing {exc.args[0]!r}", field=where) from None
    try:
        out = np.asarray(value, dtype=np.float64).reshape(-1)
    except (TypeError, ValueError):
        raise InvalidInputError(
            f"{where}: expected {len(keys)} numbers, got {value!r}", field=where
        ) from None
    if out.shape != (len(keys),) or not np.all(np.isfinite(out)):
        raise InvalidInputError(f"{where}: expected {len(keys)} finite numbers, got {value!r}", field=where)
    return out


def _pose(value: Any, where: str) -> FloatArray:
    """``geometry_msgs/Pose`` (position, orientation as quaternion (x, y, z, w)) -> (4, 4)."""
    T = np.eye(4)
    if value is None:
        return T
    if not isinstance(value, Mapping):
        raise InvalidInputError(f"{where}: expected a pose with position and orientation", field=where)
    if value.get("position") is not None:
        T[:3, 3] = _vector(value["position"], "xyz", f"{where}/position")
    if value.get("orientation") is not None:
        quat = _vector(value["orientation"], "xyzw", f"{where}/orientation")
        if np.linalg.norm(quat) < 1e-9:
            raise InvalidInputError(f"{where}/orientation: zero quaternion", field=f"{where}/orientation")
        T[:3, :3] = Rotation.from_quat(quat).as_matrix()
    return T


def _primitive(prim: Any, T: FloatArray, name: str, where: str) -> Obstacle:
    if not isinstance(prim, Mapping):
        raise InvalidInputError(f"{where}: expected a SolidPrimitive", field=where)
    kind = prim.get("type")
    kind = _PRIMITIVE_TYPES.get(kind, kind) if isinstance(kind, int) else str(kind).lower()
    dims = np.asarray(prim.get("dimensions", []), dtype=np.float64).reshape(-1)
    need = {"box": 3, "sphere": 1, "cylinder": 2}
    if kind not in need:
        raise InvalidInputError(
            f"{where}: primitive type {kind!r} is not supported (box, sphere, cylinder)", field=where
        )
    if dims.shape[0] < need[kind]:
        raise InvalidInputError(
            f"{where}: a {kind} needs {need[kind]} dimensions, got {dims.tolist()}", field=where
        )
    if kind == "box":
        return Box(dims[:3], T, name=name)
    if kind == "sphere":
        return Sphere(float(dims[0]), T, name=name)
    return Cylinder(radius=float(dims[1]), length=float(dims[0]), T_base_obj=T, name=name)


def _mesh(mesh: Any, T: FloatArray, name: str, where: str) -> Obstacle:
    if not isinstance(mesh, Mapping):
        raise InvalidInputError(f"{where}: expected a shape_msgs/Mesh", field=where)
    vertices = np.array(
        [_vector(v, "xyz", f"{where}/vertices/{i}") for i, v in enumerate(mesh.get("vertices") or [])]
    ).reshape(-1, 3)
    rows = []
    for i, tri in enumerate(mesh.get("triangles") or []):
        idx = tri.get("vertex_indices") if isinstance(tri, Mapping) else tri
        rows.append(_vector(idx, "abc", f"{where}/triangles/{i}"))
    raw = np.array(rows).reshape(-1, 3)
    # checked as floats first: a huge or fractional index must be an error, not an integer overflow
    if np.any(raw != np.round(raw)) or np.any((raw < 0) | (raw >= max(len(vertices), 1))):
        raise InvalidInputError(
            f"{where}/triangles: indices must be integers in [0, {len(vertices)})", field=where
        )
    return Mesh(vertices, raw.astype(np.int64), T, name=name)


def obstacles_from_planning_scene(
    scene: Mapping[str, Any],
    *,
    base_frames: Sequence[str] = (),
    frame_transforms: Mapping[str, FloatArray] | None = None,
) -> list[Obstacle]:
    """The world's collision objects of a parsed ``PlanningScene`` as obstacles in the base frame."""
    world = scene.get("world") or {}
    objects = world.get("collision_objects") or [] if isinstance(world, Mapping) else None
    if not isinstance(objects, list):
        raise InvalidInputError("planning scene: world.collision_objects must be a list", field="world")
    frames = dict(frame_transforms or {})
    out: list[Obstacle] = []
    for i, obj in enumerate(objects):
        where = f"world/collision_objects/{i}"
        if not isinstance(obj, Mapping):
            raise InvalidInputError(f"{where}: expected a CollisionObject", field=where)
        oid = str(obj.get("id") or f"object{i}")
        op = obj.get("operation", 0)
        if op not in (0, "ADD", b"\x00", None):  # REMOVE / APPEND / MOVE are diffs, not scenes
            raise InvalidInputError(f"{where} ({oid}): operation {op!r} is not ADD", field=where)
        frame = str((obj.get("header") or {}).get("frame_id", "") or "")
        if frame in _IDENTITY_FRAMES or frame in base_frames:
            T_base_frame = np.eye(4)
        elif frame in frames:
            T_base_frame = np.asarray(frames[frame], dtype=np.float64)
        else:
            raise InvalidInputError(
                f"{where} ({oid}): frame {frame!r} is not the base frame; pass its transform", field=where
            )
        T_base_obj = T_base_frame @ _pose(obj.get("pose"), f"{where}/pose")
        shapes: list[tuple[str, Any, Any]] = [
            ("primitives", p, pp) for p, pp in _paired(obj, "primitives", "primitive_poses", where)
        ] + [("meshes", m, mp) for m, mp in _paired(obj, "meshes", "mesh_poses", where)]
        if obj.get("planes"):
            raise InvalidInputError(f"{where} ({oid}): planes are not supported", field=where)
        for k, (kind, shape, pose) in enumerate(shapes):
            name = oid if len(shapes) == 1 else f"{oid}/{k}"
            T = T_base_obj @ _pose(pose, f"{where}/{kind}/{k}/pose")
            build = _primitive if kind == "primitives" else _mesh
            out.append(build(shape, T, name, f"{where}/{kind}/{k}"))
    return out


def _paired(obj: Mapping[str, Any], shapes_key: str, poses_key: str, where: str) -> list[tuple[Any, Any]]:
    shapes = obj.get(shapes_key) or []
    poses = obj.get(poses_key) or []
    if len(poses) != len(shapes):
        raise InvalidInputError(
            f"{where}: {len(shapes)} {shapes_key} but {len(poses)} {poses_key}", field=f"{where}/{poses_key}"
        )
    return list(zip(shapes, poses, strict=True))


def read_planning_scene(path: str | Path, **kwargs: Any) -> list[Obstacle]:
    """``obstacles_from_planning_scene`` of a YAML file (``yaml.safe_load``; no tags are executed)."""
    with open(path, encoding="utf-8") as f:
        data = yaml.safe_load(f)
    if not isinstance(data, Mapping):
        raise InvalidInputError(f"{path}: not a PlanningScene mapping", field="scene")
    return obstacles_from_planning_scene(data, **kwargs)
