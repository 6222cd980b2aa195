"""The same collision test on python-fcl: an independent implementation, used to re-validate plans.

Shapes come from the same URDF collision geometry and the same pair rules (``RobotGeometry``), but
placements are computed here from pinocchio's joint placements, every shape is converted to an fcl
object (BVH from the mesh's vertices and triangles), and the narrow phase runs in fcl, not coal.

Broad phase: one ``DynamicAABBTreeCollisionManager`` for the moving robot geometries against one for
the scene; self-collision through a few manager-vs-manager calls, one per biclique of a cover of the
allowed self-collision pairs (computed once: a greedy cover of the "may collide" graph by complete
bipartite blocks A x B, so that every block's pairs are exactly allowed pairs and no Python loop runs
over pairs). The Panda needs 2 blocks, the UR5 3, Baxter's left arm 10.
"""

from __future__ import annotations

import coal
import fcl
import numpy as np
import numpy.typing as npt
import pinocchio as pin

from gmmgrasp.collision.checker import CollisionOptions, checked_scene
from gmmgrasp.collision.robot_geometry import mesh_arrays, robot_geometry
from gmmgrasp.collision.scene import Box, Cylinder, Mesh, Obstacle, Scene, Sphere
from gmmgrasp.errors import InvalidInputError
from gmmgrasp.robots.model import Robot

FloatArray = npt.NDArray[np.float64]


def _bvh(vertices: FloatArray, faces: npt.NDArray[np.int64]) -> fcl.BVHModel:
    m = fcl.BVHModel()
    m.beginModel(int(faces.shape[0]), int(vertices.shape[0]))
    m.addSubModel(vertices, faces)
    m.endModel()
    return m


def coal_to_fcl(geo: object) -> fcl.CollisionGeometry:
    """An fcl shape equal to a coal shape (boxes, spheres, cylinders, capsules, BVH meshes)."""
    if isinstance(geo, coal.Box):
        return fcl.Box(*(2.0 * np.asarray(geo.halfSide)).tolist())
    if isinstance(geo, coal.Sphere):
        return fcl.Sphere(float(geo.radius))
    if isinstance(geo, coal.Cylinder):
        return fcl.Cylinder(float(geo.radius), 2.0 * float(geo.halfLength))
    if isinstance(geo, coal.Capsule):
        return fcl.Capsule(float(geo.radius), 2.0 * float(geo.halfLength))
    if isinstance(geo, coal.BVHModelBase):
        return _bvh(*mesh_arrays(geo))
    raise InvalidInputError(f"no fcl equivalent for collision geometry {type(geo).__name__}")


def obstacle_to_fcl(ob: Obstacle) -> fcl.CollisionGeometry:
    """The fcl shape of an obstacle, in the obstacle frame."""
    if isinstance(ob, Box):
        return fcl.Box(*ob.size.tolist())
    if isinstance(ob, Sphere):
        return fcl.Sphere(ob.radius)
    if isinstance(ob, Cylinder):
        return fcl.Cylinder(ob.radius, ob.length)
    if isinstance(ob, Mesh):
        return _bvh(np.asarray(ob.vertices), np.asarray(ob.faces))
    raise InvalidInputError(f"unsupported obstacle type {type(ob).__name__}")


def biclique_cover(pairs: list[tuple[int, int]]) -> list[tuple[list[int], list[int]]]:
    """Blocks ``(A, B)`` whose products ``A x B`` together cover ``pairs`` exactly (greedy).

    Each block is grown from the node with the most uncovered pairs: ``B`` its uncovered neighbours,
    ``A`` every node adjacent (uncovered) to all of ``B``. Only uncovered allowed pairs are ever put in
    a block, so no disallowed pair is checked; a pair may be covered twice (harmless).
    """
    allowed = {frozenset(p) for p in pairs}
    remaining = set(allowed)
    blocks: list[tuple[list[int], list[int]]] = []
    while remaining:
        nbr: dict[int, set[int]] = {}
        for p in remaining:
            i, j = tuple(p)
            nbr.setdefault(i, set()).add(j)
            nbr.setdefault(j, set()).add(i)
        seed = max(sorted(nbr), key=lambda k: len(nbr[k]))
        B = set(nbr[seed])
        A = {seed}
        for k in sorted(nbr, key=lambda k: -len(nbr[k])):
            if k in A or k in B:
                continue
            if all(frozenset((k, b)) in allowed for b in B):
                A.add(k)
        blocks.append((sorted(A), sorted(B)))
        remaining -= {frozenset((a, b)) for a in A for b in B}
    return blocks


def _transform(T: FloatArray) -> fcl.Transform:
    return fcl.Transform(np.ascontiguousarray(T[:3, :3]), np.ascontiguousarray(T[:3, 3]))


class FclCollisionChecker:
    """``CollisionChecker``'s test on python-fcl (same geometry, same pair rules, same target rule)."""

    def __init__(
        self,
        robot: Robot,
        scene: Scene | None = None,
        *,
        target: Obstacle | None = None,
        allow_hand_target_contact: bool = False,
        options: CollisionOptions | None = None,
    ) -> None:
        self.robot = robot
        self.options = options or CollisionOptions()
        self.scene = checked_scene(scene, target, self.options)
        geo = robot_geometry(robot, self.options.robot_geometry)
        self.geometry = geo
        self._model = robot.model
        self._data = robot.model.createData()
        self._T_base_world = np.linalg.inv(robot.T_world_base)
        objs = [
            fcl.CollisionObject(coal_to_fcl(o.geometry), fcl.Transform())
            for o in geo.geometry_model.geometryObjects
        ]
        self._objs = objs
        self._moving = np.flatnonzero(geo.moving)
        self._moving_objs = [objs[i] for i in self._moving]
        self._pj = geo.parent_joints[self._moving]
        self._Tj_g = geo.joint_placements[self._moving]
        for i in np.flatnonzero(~geo.moving):
            objs[i].setTransform(_transform(self._T_base_world @ geo.joint_placements[i]))

        def manager(items: list[fcl.CollisionObject]) -> fcl.DynamicAABBTreeCollisionManager:
            m = fcl.DynamicAABBTreeCollisionManager()
            if items:
                m.registerObjects(items)
            m.setup()
            return m

        # Robot vs scene: the whole moving robot, or (with hand contact allowed) the hand separately.
        scene_objs = [
            fcl.CollisionObject(obstacle_to_fcl(ob), _transform(ob.T_base_obj)) for ob in self.scene.obstacles
        ]
        self._scene_mgr = manager(scene_objs)
        self._robot_mgr = manager(self._moving_objs)
        self._target_mgr = None
        self._target_vs = None
        if target is not None:
            self._target_mgr = manager(
                [fcl.CollisionObject(obstacle_to_fcl(target), _transform(target.T_base_obj))]
            )
            rows = np.flatnonzero(geo.moving & ~geo.hand) if allow_hand_target_contact else self._moving
            self._target_vs = manager([objs[i] for i in rows])
        self._blocks = []
        if self.options.self_collision:
            for A, B in biclique_cover(list(geo.self_pairs)):
                self._blocks.append((manager([objs[i] for i in A]), manager([objs[i] for i in B])))
        self._all_managers = [self._robot_mgr] + [m for blk in self._blocks for m in blk]
        if self._target_vs is not None:
            self._all_managers.append(self._target_vs)
        self.n_checks = 0

    def in_collision(self, q: FloatArray) -> bool:
        """Whether configuration ``q`` ``(dof,)`` [rad] touches an obstacle, the target or itself."""
        self.n_checks += 1
        pin.forwardKinematics(self._model, self._data, np.asarray(q, dtype=np.float64))
        oMi = self._data.oMi
        J = np.array([oMi[j].homogeneous for j in range(self._model.njoints)])
        T = self._T_base_world @ J[self._pj] @ self._Tj_g
        for k, obj in enumerate(self._moving_objs):
            obj.setTransform(_transform(T[k]))
        for m in self._all_managers:
            m.update()
        cd = fcl.CollisionData()
        self._robot_mgr.collide(self._scene_mgr, cd, fcl.defaultCollisionCallback)
        if cd.result.is_collision:
            return True
        if self._target_mgr is not None and self._target_vs is not None:
            self._target_vs.collide(self._target_mgr, cd, fcl.defaultCollisionCallback)
            if cd.result.is_collision:
                return True
        for ma, mb in self._blocks:
            ma.collide(mb, cd, fcl.defaultCollisionCallback)
            if cd.result.is_collision:
                return True
        return False

    def in_collision_batch(self, Q: FloatArray) -> npt.NDArray[np.bool_]:
        """Per row of ``Q`` ``(N, dof)``: in collision."""
        return np.fromiter((self.in_collision(q) for q in Q), dtype=bool, count=len(Q))
