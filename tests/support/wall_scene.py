"""The planning tests' wall problem: ``from wall_scene import wall_problem`` (tests/support: on sys.path)."""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from gmmgrasp.collision import Box, Scene
from gmmgrasp.collision.scene import pose_matrix
from gmmgrasp.robots import Robot


def wall_problem(robot: Robot) -> tuple[Scene, np.ndarray, np.ndarray]:
    """Swing joint 1 from -1.2 to 1.2 rad with a wall where the hand passes at joint 1 = 0."""
    data = robot.model.createData()
    pin.framesForwardKinematics(robot.model, data, robot.home)
    p = data.oMf[robot.tcp_frame_id].translation
    wall = Box(np.array([0.3, 0.05, 0.6]), pose_matrix([p[0], 0.0, p[2]]))
    floor = Box(np.array([2.0, 2.0, 0.05]), pose_matrix([0.0, 0.0, -0.03]))
    q0, q1 = robot.home.copy(), robot.home.copy()
    q0[0], q1[0] = -1.2, 1.2
    return Scene((wall, floor)), q0, q1
