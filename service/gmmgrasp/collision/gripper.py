"""A free-floating gripper check: does the body rigid with the TCP collide at a given TCP pose?

Every geometry on the TCP's parent joint (Panda: ``panda_link7``, the hand, the fingers) moves rigidly
with the TCP, so if that body collides at a grasp pose, every IK solution of the grasp collides. This
checker answers the question without IK or an arm: the body's geometries hang off a free-flyer joint
of a small pinocchio model, the scene (and target) are around it, and one broad-phase call per pose
tests them, with the same padding and the same target rule as ``CollisionChecker``: with
``hand_target_contact`` on, only the hand's geometries may touch the target (``link7`` may not).
It is a necessary condition for a free goal, never a false rejection; the planner uses it to drop
grasps (and pre-grasps) before spending IK on them.
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt
import pinocchio as pin
from scipy.spatial.transform import Rotation

from gmmgrasp.collision.checker import (
    TARGET_NAME,
    CollisionOptions,
    HandTargetSwitch,
    checked_scene,
    obstacle_to_coal,
)
from gmmgrasp.collision.robot_geometry import robot_geometry
from gmmgrasp.collision.scene import Obstacle, Scene
from gmmgrasp.robots.model import Robot
from gmmgrasp.se3 import as_float_array

FloatArray = npt.NDArray[np.float64]
BoolArray = npt.NDArray[np.bool_]


class GripperChecker(HandTargetSwitch):
    """Collision of the TCP's rigid body alone, posed by ``T_base_tcp``, against a scene and target."""

    def __init__(
        self,
        robot: Robot,
        scene: Scene | None = None,
        *,
        target: Obstacle | None = None,
        options: CollisionOptions | None = None,
    ) -> None:
        self.robot = robot
        self.options = options or CollisionOptions()
        self.scene = checked_scene(scene, target, self.options)
        geo = robot_geometry(robot, self.options.robot_geometry)
        tcp = robot.model.frames[robot.tcp_frame_id]
        body = np.flatnonzero(geo.parent_joints == tcp.parentJoint)
        T_joint_tcp = np.asarray(tcp.placement.homogeneous)
        T_tcp_joint = np.linalg.inv(T_joint_tcp)

        model = pin.Model()
        flyer = model.addJoint(0, pin.JointModelFreeFlyer(), pin.SE3.Identity(), "gmmgrasp_tcp_flyer")
        gm = pin.GeometryModel()
        src = geo.coal_model.geometryObjects  # convex meshes as coal convex shapes (GJK)
        for i in body:
            T = T_tcp_joint @ geo.joint_placements[i]
            gm.addGeometryObject(
                pin.GeometryObject(
                    geo.names[i],
                    flyer,
                    0,
                    pin.SE3(np.ascontiguousarray(T[:3, :3]), T[:3, 3].copy()),
                    src[int(i)].geometry,
                )
            )
        n_body = len(body)
        hand = geo.hand[body]
        obstacles = list(self.scene.obstacles) + ([target] if target is not None else [])
        for k, ob in enumerate(obstacles):
            name = TARGET_NAME if (target is not None and k == len(obstacles) - 1) else f"obstacle[{k}]"
            T = ob.T_base_obj
            placement = pin.SE3(np.ascontiguousarray(T[:3, :3]), T[:3, 3].copy())
            gm.addGeometryObject(pin.GeometryObject(name, 0, 0, placement, obstacle_to_coal(ob)))
        mask = np.zeros((gm.ngeoms, gm.ngeoms), dtype=bool)
        mask[:n_body, n_body:] = True
        mask = mask | mask.T
        gm.setCollisionPairs(mask, True)
        self._model = model
        self._data = model.createData()
        self._gm = gm
        self._gd = pin.GeometryData(gm)
        if self.options.padding > 0.0:
            self._gd.setSecurityMargins(gm, np.full((gm.ngeoms, gm.ngeoms), self.options.padding), True, True)
        self._hand_target_pairs = []
        if target is not None:
            t = gm.ngeoms - 1
            self._hand_target_pairs = [
                int(gm.findCollisionPair(pin.CollisionPair(int(i), t))) for i in np.flatnonzero(hand)
            ]
        self._contact_allowed = False
        self._manager = pin.BroadPhaseManager_DynamicAABBTreeCollisionManager(model, gm, self._gd)
        self.body_links = tuple(sorted({geo.link_names[i] for i in body}))
        self.n_checks = 0

    def in_collision_batch(self, T_base_tcp: object, *, hand_target_contact: bool) -> BoolArray:
        """Per pose ``(N, 4, 4)``: whether the TCP's body collides there (one coal call per pose)."""
        T = as_float_array(T_base_tcp, (4, 4), "T_base_tcp")
        self.set_hand_target_contact(hand_target_contact)
        q = np.empty((T.shape[0], 7))
        q[:, :3] = T[:, :3, 3]
        q[:, 3:] = Rotation.from_matrix(T[:, :3, :3]).as_quat()  # (x, y, z, w): pinocchio's free-flyer layout
        out = np.empty(T.shape[0], dtype=bool)
        for i in range(T.shape[0]):
            out[i] = pin.computeCollisions(self._model, self._data, self._manager, q[i], True)
        self.n_checks += T.shape[0]
        return out
