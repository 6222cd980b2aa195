"""Collision checking: scene model (boxes, spheres, cylinders, meshes) and robot geometry on coal/fcl."""

from gmmgrasp.collision.checker import (
    TARGET_NAME,
    CollisionChecker,
    CollisionOptions,
    ContactPair,
    bisection_order,
    interpolate,
)
from gmmgrasp.collision.moveit import obstacles_from_planning_scene, read_planning_scene
from gmmgrasp.collision.robot_geometry import RobotGeometry, robot_geometry
from gmmgrasp.collision.scene import (
    Box,
    Cylinder,
    Mesh,
    Obstacle,
    Scene,
    SceneLimits,
    Sphere,
    pose_matrix,
    validate_scene,
)

__all__ = [
    "TARGET_NAME",
    "Box",
    "CollisionChecker",
    "CollisionOptions",
    "ContactPair",
    "Cylinder",
    "Mesh",
    "Obstacle",
    "RobotGeometry",
    "Scene",
    "SceneLimits",
    "Sphere",
    "bisection_order",
    "interpolate",
    "obstacles_from_planning_scene",
    "pose_matrix",
    "read_planning_scene",
    "robot_geometry",
    "validate_scene",
]
