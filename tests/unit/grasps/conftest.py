"""Fixtures for the grasp tests: a small real table (built by the table job) around a can position."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from gmmgrasp.jobs.build import build_table
from gmmgrasp.jobs.options import BuildOptions, RunOptions
from gmmgrasp.reachability.gmm import GMMOptions
from gmmgrasp.robots import Robot
from gmmgrasp.tables import ReachabilityTable, load_table

#: The can's centroid for the sampler tests, [m] in panda_link0: far in front, where the Panda reaches
#: only part of the can's grasps (about 2 in 3 uniform grasps have an IK solution).
CAN_POSITION = (0.725, 0.025, 0.10)


@pytest.fixture(scope="session")
def can_table_path(tmp_path_factory: pytest.TempPathFactory, panda: Robot) -> Path:
    """A real panda table over the 8 voxels around ``CAN_POSITION`` (IK-labelled, GMMs fitted), ~2 s."""
    out = tmp_path_factory.mktemp("tables") / "panda_can.npz"
    options = BuildOptions(
        robot=panda.name,
        samples=150,
        region=(0.70, 0.75, 0.0, 0.05, 0.05, 0.20),
        gmm=GMMOptions(selection="bic", max_components=3, domain_mc_samples=1000),
        accuracy_poses=100,
        fk_prepass_samples=0,
        post_model_poses=2000,
        seed=7,
    )
    build_table(options, out, RunOptions(workers=1, progress=False))
    return out


@pytest.fixture(scope="session")
def can_table(can_table_path: Path, panda: Robot) -> ReachabilityTable:
    return load_table(can_table_path, panda)


@pytest.fixture()
def can_pose() -> np.ndarray:
    """The can upright at ``CAN_POSITION``, turned 0.3 rad about its axis."""
    T = np.eye(4)
    c, s = np.cos(0.3), np.sin(0.3)
    T[:3, :3] = [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]
    T[:3, 3] = CAN_POSITION
    return T
