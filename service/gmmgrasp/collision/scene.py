"""Scene model: obstacle primitives and triangle meshes posed in the robot's base frame, validated.

Every obstacle is an immutable value with its pose ``T_base_obj`` ((4, 4) homogeneous, [m]): the
obstacle frame expressed in the robot's base frame. Shape conventions (the same as URDF and coal):

* ``Box(size)``: full edge lengths ``(x, y, z)`` in [m], centred on the obstacle frame;
* ``Sphere(radius)``: [m], centred on the obstacle frame;
* ``Cylinder(radius, length)``: [m], axis along the obstacle frame's z, centred (length is the full
  height, the can of the paper is ``Cylinder(0.033, 0.115)``);
* ``Mesh(vertices, faces)``: vertices ``(V, 3)`` in [m] in the obstacle frame, faces ``(F, 3)`` vertex
  indices (any winding).

Intrinsic validity (finite numbers, positive sizes, proper rotations, in-range indices, no zero-area
triangles) is checked on construction; size bounds that are service policy (how many obstacles and
triangles, how large a coordinate) live in ``SceneLimits`` and are checked by ``validate_scene``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import numpy.typing as npt
from pydantic import BaseModel, ConfigDict, Field

from gmmgrasp.errors import InvalidInputError, LimitExceededError
from gmmgrasp.se3 import ORTHONORMAL_TOLERANCE, as_float_array, validate_transforms

FloatArray = npt.NDArray[np.float64]
IntArray = npt.NDArray[np.int64]

#: A triangle whose area is at or below this, in [m^2], is degenerate (collinear or repeated vertices).
MIN_TRIANGLE_AREA = 1e-12


def _identity() -> FloatArray:
    return np.eye(4)


def _pose(value: object, name: str) -> FloatArray:
    if isinstance(value, np.ndarray) and value.shape == (4, 4) and _rigid(value):
        out = np.array(value, dtype=np.float64)  # a pose already converted (scenes convert in one batch)
    else:  # anything else: the general check, with its messages
        T = validate_transforms(value, name)
        if T.shape[0] != 1:
            raise InvalidInputError(f"{name}: expected one (4, 4) transform, got {T.shape[0]}", field=name)
        out = T[0].copy()
    out.setflags(write=False)
    return out


def _rigid(T: FloatArray) -> bool:
    """``validate_transforms``' test of one ``(4, 4)`` matrix (finite, orthonormal with det > 0, last row
    0 0 0 1) on plain floats: ~3 us instead of ~60 us of small-array NumPy calls, which made a shelf's
    obstacles cost more than its collision checker."""
    (a, b, c, x), (d, e, f, y), (g, h, i, z), last = T.tolist()
    if not all(math.isfinite(v) for v in (a, b, c, d, e, f, g, h, i, x, y, z)):
        return False
    if last != [0.0, 0.0, 0.0, 1.0]:
        return False
    tol = ORTHONORMAL_TOLERANCE
    gram = (
        a * a + d * d + g * g - 1.0,
        b * b + e * e + h * h - 1.0,
        c * c + f * f + i * i - 1.0,
        a * b + d * e + g * h,
        a * c + d * f + g * i,
        b * c + e * f + h * i,
    )
    det = a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g)
    return all(abs(v) <= tol for v in gram) and det > 0.0


def _positive(value: object, name: str) -> float:
    try:
        v = float(value)  # type: ignore[arg-type]  # validated right here
    except (TypeError, ValueError) as exc:
        raise InvalidInputError(f"{name}: not a number ({value!r})", field=name) from exc
    if not np.isfinite(v) or v <= 0.0:
        raise InvalidInputError(f"{name}: must be a finite number > 0, got {v!r}", field=name)
    return v


@dataclass(frozen=True, eq=False)
class Box:
    """An axis-aligned box in its own frame: full edge lengths ``size`` ``(x, y, z)`` in [m]."""

    size: FloatArray
    T_base_obj: FloatArray = field(default_factory=_identity, repr=False)
    name: str = ""

    def __post_init__(self) -> None:
        size = as_float_array(self.size, (3,), "box.size")
        if size.shape[0] != 1:
            raise InvalidInputError("box.size: expected 3 numbers", field="box.size")
        size = size[0].copy()
        if np.any(size <= 0.0):
            raise InvalidInputError(
                f"box.size: edge lengths must be > 0 m, got {size.tolist()}", field="box.size"
            )
        size.setflags(write=False)
        object.__setattr__(self, "size", size)
        object.__setattr__(self, "T_base_obj", _pose(self.T_base_obj, "box.T_base_obj"))

    @property
    def bounding_radius(self) -> float:
        """Radius of the smallest sphere around the obstacle frame origin that contains it, in [m]."""
        return float(np.linalg.norm(self.size) / 2.0)


@dataclass(frozen=True, eq=False)
class Sphere:
    """A sphere of ``radius`` [m] centred on its frame."""

    radius: float
    T_base_obj: FloatArray = field(default_factory=_identity, repr=False)
    name: str = ""

    def __post_init__(self) -> None:
        object.__setattr__(self, "radius", _positive(self.radius, "sphere.radius"))
        object.__setattr__(self, "T_base_obj", _pose(self.T_base_obj, "sphere.T_base_obj"))

    @property
    def bounding_radius(self) -> float:
        return float(self.radius)


@dataclass(frozen=True, eq=False)
class Cylinder:
    """A solid cylinder, ``radius`` and full ``length`` in [m], axis along its frame's z, centred."""

    radius: float
    length: float
    T_base_obj: FloatArray = field(default_factory=_identity, repr=False)
    name: str = ""

    def __post_init__(self) -> None:
        object.__setattr__(self, "radius", _positive(self.radius, "cylinder.radius"))
        object.__setattr__(self, "length", _positive(self.length, "cylinder.length"))
        object.__setattr__(self, "T_base_obj", _pose(self.T_base_obj, "cylinder.T_base_obj"))

    @property
    def bounding_radius(self) -> float:
        return float(np.hypot(self.radius, self.length / 2.0))


@dataclass(frozen=True, eq=False)
class Mesh:
    """A triangle mesh: ``vertices`` ``(V, 3)`` in [m] (obstacle frame), ``faces`` ``(F, 3)`` indices."""

    vertices: FloatArray = field(repr=False)
    faces: IntArray = field(repr=False)
    T_base_obj: FloatArray = field(default_factory=_identity, repr=False)
    name: str = ""

    def __post_init__(self) -> None:
        v = as_float_array(self.vertices, (3,), "mesh.vertices")
        if v.shape[0] < 3:
            raise InvalidInputError(
                f"mesh.vertices: need at least 3 vertices, got {v.shape[0]}", field="mesh.vertices"
            )
        f_raw = np.asarray(self.faces)
        if f_raw.ndim != 2 or f_raw.shape[1] != 3 or f_raw.shape[0] < 1:
            raise InvalidInputError(
                f"mesh.faces: expected shape (F, 3), F >= 1, got {f_raw.shape}", field="mesh.faces"
            )
        if not np.issubdtype(f_raw.dtype, np.integer):
            # Integral floats (from JSON) are fine; anything else is a caller bug.
            if not np.issubdtype(f_raw.dtype, np.floating) or not np.all(np.isfinite(f_raw)):
                raise InvalidInputError("mesh.faces: indices must be integers", field="mesh.faces")
            if np.any(f_raw != np.round(f_raw)):
                raise InvalidInputError("mesh.faces: indices must be integers", field="mesh.faces")
        faces = f_raw.astype(np.int64)
        bad = np.flatnonzero(np.any((faces < 0) | (faces >= v.shape[0]), axis=1))
        if bad.size:
            i = int(bad[0])
            raise InvalidInputError(
                f"mesh.faces: face {i} {faces[i].tolist()} has an index outside [0, {v.shape[0]})",
                field="mesh.faces",
            )
        a, b, c = v[faces[:, 0]], v[faces[:, 1]], v[faces[:, 2]]
        area = 0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1)
        degenerate = np.flatnonzero(area <= MIN_TRIANGLE_AREA)
        if degenerate.size:
            i = int(degenerate[0])
            raise InvalidInputError(
                f"mesh.faces: {degenerate.size} degenerate (zero-area) triangle(s), first is face {i} "
                f"{faces[i].tolist()} with area {area[i]:.3g} m^2",
                field="mesh.faces",
            )
        v = v.copy()
        v.setflags(write=False)
        faces.setflags(write=False)
        object.__setattr__(self, "vertices", v)
        object.__setattr__(self, "faces", faces)
        object.__setattr__(self, "T_base_obj", _pose(self.T_base_obj, "mesh.T_base_obj"))

    @property
    def bounding_radius(self) -> float:
        return float(np.linalg.norm(self.vertices, axis=1).max())


Obstacle = Box | Sphere | Cylinder | Mesh


class SceneLimits(BaseModel):
    """Bounds on a scene (service policy; over a bound is a ``LimitExceededError``)."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    max_obstacles: int = Field(default=256, ge=0, description="obstacles per scene")
    max_mesh_triangles: int = Field(default=100_000, ge=1, description="triangles in one mesh")
    max_total_triangles: int = Field(default=250_000, ge=1, description="triangles over all meshes")
    max_extent: float = Field(
        default=50.0,
        gt=0.0,
        description="largest distance of any obstacle point from the base origin, [m] (catches mm-for-m)",
    )


@dataclass(frozen=True, eq=False)
class Scene:
    """An immutable collection of obstacles, all posed in the robot's base frame."""

    obstacles: tuple[Obstacle, ...] = ()

    def __post_init__(self) -> None:
        obstacles = tuple(self.obstacles)
        for i, ob in enumerate(obstacles):
            if not isinstance(ob, Box | Sphere | Cylinder | Mesh):
                raise InvalidInputError(
                    f"scene.obstacles[{i}]: expected Box, Sphere, Cylinder or Mesh, got {type(ob).__name__}",
                    field=f"obstacles[{i}]",
                )
        object.__setattr__(self, "obstacles", obstacles)

    def __len__(self) -> int:
        return len(self.obstacles)

    def with_obstacles(self, *extra: Obstacle) -> Scene:
        """A new scene with ``extra`` appended."""
        return Scene(self.obstacles + tuple(extra))


def validate_scene(scene: Scene, limits: SceneLimits | None = None) -> None:
    """Raise ``LimitExceededError`` when ``scene`` is over a bound of ``limits``."""
    lim = limits or SceneLimits()
    if len(scene.obstacles) > lim.max_obstacles:
        raise LimitExceededError("max_obstacles", lim.max_obstacles, len(scene.obstacles))
    total = 0
    for ob in scene.obstacles:
        if isinstance(ob, Mesh):
            n = int(ob.faces.shape[0])
            if n > lim.max_mesh_triangles:
                raise LimitExceededError("max_mesh_triangles", lim.max_mesh_triangles, n)
            total += n
        reach = float(np.linalg.norm(ob.T_base_obj[:3, 3])) + ob.bounding_radius
        if reach > lim.max_extent:
            raise LimitExceededError("max_extent", lim.max_extent, reach)
    if total > lim.max_total_triangles:
        raise LimitExceededError("max_total_triangles", lim.max_total_triangles, total)


def pose_matrix(position: object, rotation: object | None = None) -> FloatArray:
    """A ``(4, 4)`` pose from a position ``(3,)`` in [m] and an optional rotation matrix ``(3, 3)``."""
    p = as_float_array(position, (3,), "position")[0]
    T = np.eye(4)
    if rotation is not None:
        T[:3, :3] = as_float_array(rotation, (3, 3), "rotation")[0]
    T[:3, 3] = p
    return _pose(T, "pose")
