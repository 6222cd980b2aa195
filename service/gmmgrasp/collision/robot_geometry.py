"""A robot's collision geometry: URDF collision shapes on the reduced model, self-collision pair rules.

Built once per robot (cached by model hash) from the URDF's ``<collision>`` elements through pinocchio's
``buildGeomFromUrdf`` (meshes loaded by coal). Which geometry pairs are checked for self-collision:

* not two geometries on the same moving body (same parent joint: they move rigidly together);
* not two geometries that are both static (on the universe: locked parts, torso, pedestal);
* not links joined directly by a URDF joint (adjacent links touch at the joint by construction);
* not pairs the SRDF disables (``<disable_collisions link1= link2=>``), parsed here with ``xml.etree``.

The **hand** is every geometry on the TCP's parent joint except the link that joint moves directly
(Panda: ``panda_hand`` and the fingers, not ``panda_link7``). The pipeline lets the hand touch the
grasp target at the grasp and along the final approach, nowhere else.

``representation="capsules"`` replaces each mesh by the smallest axis-aligned-to-PCA capsule containing
all its vertices (conservative); primitives (boxes, cylinders, spheres) are kept as they are.
"""

from __future__ import annotations

import functools
import itertools
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path
from typing import Literal

import coal
import numpy as np
import numpy.typing as npt
import pinocchio as pin

from gmmgrasp.errors import RobotSpecError
from gmmgrasp.robots.model import Robot

FloatArray = npt.NDArray[np.float64]
BoolArray = npt.NDArray[np.bool_]
IntArray = npt.NDArray[np.int64]

GeometryRepresentation = Literal["mesh", "capsules"]


@dataclass(frozen=True, eq=False)
class RobotGeometry:
    """Collision shapes of one robot, indexed ``0..n-1`` like ``geometry_model.geometryObjects``.

    ``geometry_model`` holds only the robot (no pairs), its meshes as the URDF gives them (BVH models:
    the sphere cover, the surface witnesses and the python-fcl validator read them). ``coal_model`` is
    the same objects in the same order with every convex mesh as a coal convex shape, which coal tests
    by GJK (a few us) instead of triangle by triangle; checkers copy it and add obstacles and pairs.
    Placements of geometry ``i`` are ``oMi[parent_joints[i]] * joint_placements[i]`` in pinocchio's
    world frame.
    """

    robot_name: str
    model_hash: str
    representation: GeometryRepresentation
    geometry_model: pin.GeometryModel = field(repr=False)
    coal_model: pin.GeometryModel = field(repr=False)
    names: tuple[str, ...]
    link_names: tuple[str, ...]
    parent_joints: IntArray = field(repr=False)
    joint_placements: FloatArray = field(repr=False)  # (n, 4, 4), geometry in its parent joint frame
    moving: BoolArray = field(repr=False)  # parent joint is an arm joint
    hand: BoolArray = field(repr=False)  # may touch the grasp target at the grasp
    self_pairs: tuple[tuple[int, int], ...] = field(repr=False)
    disabled_link_pairs: frozenset[frozenset[str]] = field(repr=False)

    @property
    def n(self) -> int:
        return len(self.names)

    @property
    def hand_links(self) -> tuple[str, ...]:
        return tuple(sorted({self.link_names[i] for i in np.flatnonzero(self.hand)}))


def robot_geometry(robot: Robot, representation: GeometryRepresentation = "mesh") -> RobotGeometry:
    """The collision geometry of ``robot`` (cached per model hash and representation)."""
    return _robot_geometry_cached(robot.model_hash, representation, robot)


@functools.lru_cache(maxsize=16)
def _robot_geometry_cached(
    model_hash: str, representation: GeometryRepresentation, robot: Robot
) -> RobotGeometry:
    return build_robot_geometry(robot, representation)


def _package_dirs(robot: Robot) -> list[str]:
    # example-robot-data's URDFs say package://example-robot-data/robots/...: the package root is the
    # folder that *contains* example-robot-data/, two levels above robots/. Pass both so either works.
    base = Path(robot.package_dir)
    return [str(p) for p in (base, base.parent, base.parent.parent)]


def disabled_link_pairs_from_srdf(srdf_path: Path | None) -> frozenset[frozenset[str]]:
    """Link pairs an SRDF disables (``<disable_collisions link1=... link2=...>``); empty without SRDF."""
    if srdf_path is None:
        return frozenset()
    try:
        root = ET.parse(srdf_path).getroot()
    except (OSError, ET.ParseError) as exc:
        raise RobotSpecError(srdf_path, f"SRDF does not parse: {exc}") from exc
    out = set()
    for el in root.iter("disable_collisions"):
        a, b = el.get("link1"), el.get("link2")
        if a and b:
            out.add(frozenset((a, b)))
    return frozenset(out)


def urdf_adjacent_link_pairs(urdf_path: Path) -> frozenset[frozenset[str]]:
    """Link pairs joined directly by a URDF joint (of any type)."""
    try:
        root = ET.parse(urdf_path).getroot()
    except (OSError, ET.ParseError) as exc:
        raise RobotSpecError(urdf_path, f"URDF does not parse: {exc}") from exc
    out = set()
    for j in root.iter("joint"):
        parent, child = j.find("parent"), j.find("child")
        if parent is not None and child is not None:
            out.add(frozenset((parent.get("link", ""), child.get("link", ""))))
    return frozenset(out)


def build_robot_geometry(robot: Robot, representation: GeometryRepresentation = "mesh") -> RobotGeometry:
    """Load the URDF collision geometry onto ``robot.model`` and work out the self-collision pairs."""
    model = robot.model
    try:
        gm = pin.buildGeomFromUrdf(
            model, str(robot.urdf_path), pin.GeometryType.COLLISION, package_dirs=_package_dirs(robot)
        )
    except (ValueError, RuntimeError) as exc:  # pinocchio: missing mesh, bad URDF
        raise RobotSpecError(robot.urdf_path, f"collision geometry does not load: {exc}") from exc
    if gm.ngeoms == 0:
        raise RobotSpecError(robot.urdf_path, "URDF has no <collision> geometry")
    if representation == "capsules":
        gm = _capsule_model(gm)

    objs = list(gm.geometryObjects)
    names = tuple(o.name for o in objs)
    links = tuple(model.frames[o.parentFrame].name for o in objs)
    parent_joints = np.array([o.parentJoint for o in objs], dtype=np.int64)
    joint_placements = np.array([o.placement.homogeneous for o in objs])
    moving = parent_joints > 0

    # The hand: on the TCP's joint, but not the body that joint moves directly (its frame's parent is
    # the joint frame itself); everything else on that joint hangs off fixed joints (hand, fingers).
    tcp_joint = int(model.frames[robot.tcp_frame_id].parentJoint)
    hand = np.zeros(len(objs), dtype=bool)
    for i, o in enumerate(objs):
        if o.parentJoint != tcp_joint:
            continue
        body = model.frames[o.parentFrame]
        prev = model.frames[body.parentFrame]
        hand[i] = not (prev.type == pin.FrameType.JOINT and prev.parentJoint == tcp_joint)

    disabled = disabled_link_pairs_from_srdf(robot.srdf_path)
    adjacent = urdf_adjacent_link_pairs(robot.urdf_path)
    pairs: list[tuple[int, int]] = []
    for i, j in itertools.combinations(range(len(objs)), 2):
        if parent_joints[i] == parent_joints[j]:
            continue
        if not (moving[i] or moving[j]):
            continue
        link_pair = frozenset((links[i], links[j]))
        if links[i] == links[j] or link_pair in adjacent or link_pair in disabled:
            continue
        pairs.append((i, j))

    joint_placements.setflags(write=False)
    for arr in (parent_joints, moving, hand):
        arr.setflags(write=False)
    return RobotGeometry(
        robot_name=robot.name,
        model_hash=robot.model_hash,
        representation=representation,
        geometry_model=gm,
        coal_model=_convex_model(gm),
        names=names,
        link_names=links,
        parent_joints=parent_joints,
        joint_placements=joint_placements,
        moving=moving,
        hand=hand,
        self_pairs=tuple(pairs),
        disabled_link_pairs=disabled,
    )


def mesh_arrays(geometry: object) -> tuple[FloatArray, IntArray]:
    """Vertices ``(V, 3)`` and triangles ``(F, 3)`` of a coal BVH model."""
    v = np.array(geometry.vertices(), dtype=np.float64)  # type: ignore[attr-defined]  # coal BVHModel
    n = int(geometry.num_tris)  # type: ignore[attr-defined]  # coal BVHModel: no stubs
    tris = np.empty((n, 3), dtype=np.int64)
    for k in range(n):  # build time only, a few hundred triangles per link
        t = geometry.tri_indices(k)  # type: ignore[attr-defined]  # coal BVHModel: no stubs
        tris[k] = (t[0], t[1], t[2])
    return v, tris


def fit_capsule(vertices: FloatArray) -> tuple[float, float, FloatArray]:
    """The capsule (radius, segment length, pose ``(4, 4)``; axis z) that contains every vertex.

    Axis: the principal direction of the vertices. Radius: the largest distance from that axis. Each end
    of the segment is pulled in as far as the hemispherical cap still covers every vertex.
    """
    centre = vertices.mean(axis=0)
    d = vertices - centre
    _, _, vt = np.linalg.svd(d, full_matrices=False)
    axis = vt[0]
    s = d @ axis
    radial = np.linalg.norm(d - s[:, None] * axis, axis=1)
    radius = float(radial.max()) * (1.0 + 1e-9) + 1e-9
    # Vertex i is inside the capsule over segment [a, b] iff a <= s_i + slack_i and b >= s_i - slack_i.
    slack = np.sqrt(np.maximum(radius**2 - radial**2, 0.0))
    a = float(np.min(s + slack))
    b = float(np.max(s - slack))
    if a > b:  # any segment point in [b, a] works: a sphere-like capsule of zero length
        a = b = 0.5 * (a + b)
    z = axis
    x = np.cross(z, [1.0, 0.0, 0.0])
    if np.linalg.norm(x) < 1e-6:
        x = np.cross(z, [0.0, 1.0, 0.0])
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    T = np.eye(4)
    T[:3, :3] = np.column_stack([x, y, z])
    T[:3, 3] = centre + 0.5 * (a + b) * axis
    return radius, b - a, T


#: A mesh counts as convex when every vertex lies within this distance [m] of its convex hull's
#: boundary and its volume is within ``CONVEX_VOLUME_TOLERANCE`` of the hull's: the hull then is the
#: mesh's solid to well under the sphere filter's ``TOLERANCE`` (panda's collision meshes: 0 m, 0.03 %).
CONVEX_VERTEX_TOLERANCE = 1e-6
CONVEX_VOLUME_TOLERANCE = 1e-3


def convex_hull_of_convex_mesh(geometry: coal.BVHModelBase) -> coal.ConvexBase | None:
    """The coal convex shape of a BVH mesh that is convex (see ``CONVEX_VERTEX_TOLERANCE``), else None.

    Not every URDF mesh is convex (ur5's links are not, by up to 2.7 cm): those stay BVH models. The
    hull contains the mesh, so a convex shape never misses a contact the mesh has.
    """
    from scipy.spatial import ConvexHull, QhullError  # scipy: a robust hull (qhull), build time only

    V, F = mesh_arrays(geometry)
    if V.shape[0] < 4 or F.shape[0] < 4:
        return None
    try:
        hull = ConvexHull(V)
    except QhullError:  # flat or degenerate
        return None
    # the volume first (O(faces)): it turns down most non-convex meshes before the vertex test, whose
    # cost is vertices x hull facets (a detailed visual-grade mesh: 10^4 x 10^4)
    a, b, c = V[F[:, 0]], V[F[:, 1]], V[F[:, 2]]
    volume = abs(float(np.einsum("ij,ij->i", a, np.cross(b, c)).sum()) / 6.0)  # closed meshes only
    if abs(volume - hull.volume) > CONVEX_VOLUME_TOLERANCE * hull.volume:
        return None
    E = hull.equations
    for i in range(0, V.shape[0], 1024):  # in blocks: bounded memory
        depth = -(V[i : i + 1024] @ E[:, :3].T + E[:, 3]).max(axis=1)
        if depth.max() > CONVEX_VERTEX_TOLERANCE:
            return None
    if not geometry.buildConvexHull(False, "Qt"):
        return None
    return geometry.convex


def _convex_model(gm: pin.GeometryModel) -> pin.GeometryModel:
    """``gm`` with every convex BVH mesh replaced by its coal convex shape (same names, order, frames)."""
    out = pin.GeometryModel()
    for o in gm.geometryObjects:
        geo = o.geometry
        hull = convex_hull_of_convex_mesh(geo) if isinstance(geo, coal.BVHModelBase) else None
        if hull is None:
            out.addGeometryObject(pin.GeometryObject(o))
        else:
            out.addGeometryObject(pin.GeometryObject(o.name, o.parentJoint, o.parentFrame, o.placement, hull))
    return out


def _capsule_model(gm: pin.GeometryModel) -> pin.GeometryModel:
    out = pin.GeometryModel()
    for o in gm.geometryObjects:
        geo = o.geometry
        if isinstance(geo, coal.BVHModelBase):
            v, _ = mesh_arrays(geo)
            radius, length, T_geom_cap = fit_capsule(v)
            placement = o.placement * pin.SE3(T_geom_cap[:3, :3].copy(), T_geom_cap[:3, 3].copy())
            new = pin.GeometryObject(
                o.name, o.parentJoint, o.parentFrame, placement, coal.Capsule(radius, length)
            )
            out.addGeometryObject(new)
        else:
            out.addGeometryObject(pin.GeometryObject(o))
    return out
