"""``operations``: the contract both adapters call (HTTP routes and Zenoh queryables), tested directly.

Real robots and the shipped panda table, no adapter in between: what an operation answers here is
what either door answers (the adapters only decode the body and encode the answer or the problem).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from gmmgrasp import operations
from gmmgrasp.errors import InvalidInputError, LimitExceededError, NoTableError, UnknownRobotError
from gmmgrasp.kinematics import IKOptions, kinematics_for
from gmmgrasp.registry import Registry, load_registry
from gmmgrasp.schemas import (
    CylinderObject,
    GraspsRequest,
    IKRequest,
    Quaternion,
    ReachabilityRequest,
    make_pose,
)
from gmmgrasp.se3 import poses_to_matrices
from gmmgrasp.settings import Limits

SHIPPED = Path(__file__).resolve().parents[2] / "tables"
DOWN: Quaternion = {"x": 1.0, "y": 0.0, "z": 0.0, "w": 0.0}  # the TCP z axis pointing down
LIMITS = Limits()


@pytest.fixture(scope="module")
def registry(tmp_path_factory: pytest.TempPathFactory) -> Registry:
    """panda with its shipped table; ur5 without one (its table folder is empty)."""
    with_table = load_registry(SHIPPED, ["panda"])
    without = load_registry(tmp_path_factory.mktemp("none"), ["ur5"], require_tables=False)
    return Registry({**with_table.robots, **without.robots})


def test_robot_list_and_table_info(registry: Registry) -> None:
    names = [r.name for r in operations.list_robots(registry).robots]
    assert names == ["panda", "ur5"]
    panda = registry.get("panda")
    info = operations.table_info(panda)
    assert panda.table is not None and info is not None
    assert info.voxels == int(np.prod(panda.table.grid.shape)) and info.nonempty_voxels == panda.table.n_slots
    assert operations.table_info(registry.get("ur5")) is None
    with pytest.raises(UnknownRobotError, match="panda"):  # the valid names are listed
        registry.get("nope")


def test_reachability_is_the_tables_answer(registry: Registry) -> None:
    panda = registry.get("panda")
    assert panda.table is not None
    rng = np.random.default_rng(16)
    p = rng.uniform([0.2, -0.4, 0.0], [0.7, 0.4, 0.8], size=(50, 3))
    q = rng.normal(size=(50, 4)) * rng.uniform(0.1, 10.0, size=(50, 1))  # any non-zero norm
    poses = [
        make_pose(pi[0], pi[1], pi[2], orientation={"x": qi[0], "y": qi[1], "z": qi[2], "w": qi[3]})
        for pi, qi in zip(p.tolist(), q.tolist(), strict=True)
    ]
    answer = operations.reachability(panda, ReachabilityRequest(poses=poses), LIMITS)
    expected = panda.table.query(poses_to_matrices(p, q))
    assert np.allclose(answer.probability, expected.probability, rtol=0, atol=1e-12)
    assert answer.in_workspace == expected.in_workspace.tolist()
    assert answer.voxel == expected.voxel.tolist()
    assert any(answer.in_workspace) and 0.0 < max(answer.probability) <= 1.0


def test_reachability_bad_input_names_the_field_and_the_bound(registry: Registry) -> None:
    panda = registry.get("panda")
    zero = make_pose(0.4, 0.0, 0.3, orientation={"x": 0.0, "y": 0.0, "z": 0.0, "w": 0.0})
    with pytest.raises(InvalidInputError) as info:
        operations.reachability(panda, ReachabilityRequest(poses=[make_pose(0.4, 0.0, 0.3), zero]), LIMITS)
    assert info.value.field == "/poses/1/orientation"
    few = Limits(max_poses_per_request=2)
    with pytest.raises(LimitExceededError, match="max_poses_per_request"):
        operations.reachability(panda, ReachabilityRequest(poses=[make_pose(0.4, 0.0, 0.3)] * 3), few)
    with pytest.raises(NoTableError):
        operations.reachability(
            registry.get("ur5"), ReachabilityRequest(poses=[make_pose(0.4, 0.0, 0.3)]), LIMITS
        )


def test_ik_answer_reaches_the_pose(registry: Registry) -> None:
    panda = registry.get("panda")
    target = make_pose(0.45, 0.1, 0.35, orientation=DOWN)
    answer = operations.ik(panda, IKRequest(pose=target, random_seed=1), LIMITS)
    assert answer.success and answer.joint_names == list(panda.robot.joint_names)
    T = kinematics_for(panda.robot).fk(np.asarray(answer.positions))
    error = float(np.linalg.norm(T[:3, 3] - [0.45, 0.1, 0.35]))
    assert error == pytest.approx(answer.position_error, abs=1e-9)
    assert error <= IKOptions().position_tolerance  # the default tolerance, 1 mm
    assert T[2, 2] < -0.999  # z down


def test_grasps_are_seeded_ordered_and_bounded(registry: Registry) -> None:
    panda = registry.get("panda")
    request = GraspsRequest(
        object_pose=make_pose(0.5, 0.0, 0.2),
        object=CylinderObject(type="cylinder", radius=0.033, height=0.115),
        n=20,
        seed=3,
    )
    first = operations.grasps(panda, request, LIMITS)
    again = operations.grasps(panda, request, LIMITS)
    assert len(first.grasps) == 20 and first.model_dump() == again.model_dump()
    p = [g.probability for g in first.grasps]
    assert p == sorted(p, reverse=True) and p[0] > 0.0  # gmm: most probable first
    with pytest.raises(LimitExceededError, match="max_grasps"):
        operations.grasps(panda, request, Limits(max_grasps=10))
