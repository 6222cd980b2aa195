"""Fixtures for the base-placement tests: the shipped tables and a can on a table in a room."""

from __future__ import annotations

import numpy as np
import pytest
from placement_scene import CAN, TABLE_HEIGHT

from gmmgrasp import placement
from gmmgrasp.collision import Box, CollisionChecker, Scene
from gmmgrasp.collision.gripper import GripperChecker
from gmmgrasp.collision.scene import pose_matrix
from gmmgrasp.kinematics import kinematics_for
from gmmgrasp.robots import Robot, load_robot
from gmmgrasp.settings import DEFAULT_TABLES_DIR
from gmmgrasp.tables import ReachabilityTable, load_table


@pytest.fixture(scope="session")
def panda_table(panda: Robot) -> ReachabilityTable:
    """The shipped table, its scoring kernels loaded (compiled on a fresh clone) as at service start-up;
    its orientation lookup not built (~30 s of CPU): rows the tests need are built by the tests."""
    table = load_table(DEFAULT_TABLES_DIR / "panda.npz", panda)
    placement.warm_up(table, build_lookup=False)
    return table


@pytest.fixture(scope="session")
def baxter() -> Robot:
    """baxter_left with its IK kernels and collision models ready, as the service warms it at start-up."""
    robot = load_robot("baxter_left")
    kinematics_for(robot).warmup()
    CollisionChecker(robot, Scene((Box(np.ones(3), pose_matrix([2.0, 0.0, 0.0])),)))
    GripperChecker(robot, Scene())
    return robot


@pytest.fixture(scope="session")
def baxter_table(baxter: Robot) -> ReachabilityTable:
    return load_table(DEFAULT_TABLES_DIR / "baxter_left.npz", baxter)


@pytest.fixture()
def table_box() -> Box:
    """A 0.6 x 1.0 m table from the floor to ``TABLE_HEIGHT``, centred at (0.2, 0) in the map."""
    return Box(np.array([0.6, 1.0, TABLE_HEIGHT]), pose_matrix([0.2, 0.0, TABLE_HEIGHT / 2]), name="table")


@pytest.fixture()
def can_on_table() -> np.ndarray:
    """The can standing on the table top near its -x edge, [m] in the map."""
    return pose_matrix([0.0, 0.0, TABLE_HEIGHT + CAN.height / 2 + 0.001])


@pytest.fixture()
def room() -> np.ndarray:
    """A 3 x 3 m floor region around the table, counter-clockwise vertices [m]."""
    return np.array([[-1.5, -1.5], [1.5, -1.5], [1.5, 1.5], [-1.5, 1.5]])
