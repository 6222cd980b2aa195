"""Fixtures for the planning tests: a small real panda table around a can on a table top."""

from __future__ import annotations

import numpy as np
import pytest

from gmmgrasp.collision import Box, Scene
from gmmgrasp.collision.scene import pose_matrix
from gmmgrasp.jobs.build import build_table
from gmmgrasp.jobs.options import BuildOptions, RunOptions
from gmmgrasp.kinematics import kinematics_for
from gmmgrasp.reachability.gmm import GMMOptions
from gmmgrasp.robots import Robot
from gmmgrasp.tables import ReachabilityTable, load_table

#: The can's centroid, [m] in panda_link0: standing on the table top (z = 0), in front and to the left.
CAN_POSITION = (0.5, 0.15, 0.0575)


@pytest.fixture(scope="session")
def plan_table(tmp_path_factory: pytest.TempPathFactory, panda: Robot) -> ReachabilityTable:
    """A real panda table over the voxels holding the can's grasps (IK-labelled, GMMs fitted)."""
    out = tmp_path_factory.mktemp("plan_tables") / "panda_plan.npz"
    options = BuildOptions(
        robot=panda.name,
        samples=60,
        region=(0.45, 0.55, 0.10, 0.20, 0.0, 0.15),
        gmm=GMMOptions(selection="bic", max_components=2, domain_mc_samples=300),
        accuracy_poses=0,
        fk_prepass_samples=0,
        post_model_poses=0,  # the pipeline tests pin the grasp this table's format-2 P picks
        seed=3,
    )
    build_table(options, out, RunOptions(workers=1, progress=False))
    kinematics_for(panda).warmup()
    return load_table(out, panda)


@pytest.fixture()
def can_pose() -> np.ndarray:
    return pose_matrix(CAN_POSITION)


@pytest.fixture()
def table_top() -> Box:
    """The table: top face 1 mm below the robot's base plane."""
    return Box(np.array([1.0, 1.4, 0.05]), pose_matrix([0.45, 0.0, -0.026]), name="table")


@pytest.fixture()
def table_scene(table_top: Box) -> Scene:
    return Scene((table_top,))
