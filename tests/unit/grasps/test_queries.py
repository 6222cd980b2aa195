"""The domain calls the adapters use: ``reachability`` and ``sample_grasps`` (validation, limits)."""

from __future__ import annotations

import numpy as np
import pytest

from gmmgrasp.errors import InvalidInputError, LimitExceededError, TableError
from gmmgrasp.grasps import PAPER_CAN, TSR, Box, GraspLimits, reachability, sample_grasps
from gmmgrasp.robots import Robot, load_robot
from gmmgrasp.tables import ReachabilityTable


def test_reachability_matches_the_table_and_lifts_one_pose(
    can_table: ReachabilityTable, can_pose: np.ndarray
) -> None:
    T = np.tile(can_pose, (5, 1, 1))
    T[:, 2, 3] += np.linspace(-0.05, 0.05, 5)
    q = reachability(can_table, T)
    ref = can_table.query(T)
    np.testing.assert_array_equal(q.probability, ref.probability)
    np.testing.assert_array_equal(q.in_workspace, ref.in_workspace)
    one = reachability(can_table, T[0])
    assert one.probability.shape == (1,) and one.probability[0] == q.probability[0]


def test_reachability_rejects_bad_poses_and_enforces_the_limit(can_table: ReachabilityTable) -> None:
    T = np.tile(np.eye(4), (3, 1, 1))
    T[1, 0, 3] = np.nan
    with pytest.raises(InvalidInputError, match="NaN"):
        reachability(can_table, T)
    T = np.tile(np.eye(4), (3, 1, 1))
    T[2, :3, :3] *= 2.0
    with pytest.raises(InvalidInputError, match="pose 2 has a rotation block that is not a rotation"):
        reachability(can_table, T)
    T = np.tile(np.eye(4), (3, 1, 1))
    T[0, 3, 0] = 1.0
    with pytest.raises(InvalidInputError, match="last row"):
        reachability(can_table, T)
    with pytest.raises(InvalidInputError, match=r"expected shape \(N, 4, 4\)"):
        reachability(can_table, np.zeros((3, 3)))
    with pytest.raises(LimitExceededError, match="max_poses_per_request is limited to 2, got 3"):
        reachability(can_table, np.tile(np.eye(4), (3, 1, 1)), GraspLimits(max_poses_per_request=2))


def test_sample_grasps_from_a_template_is_deterministic_and_ordered(
    panda: Robot, can_table: ReachabilityTable, can_pose: np.ndarray
) -> None:
    a = sample_grasps(panda, can_table, can_pose, PAPER_CAN, 40, seed=3)
    b = sample_grasps(panda, can_table, can_pose, PAPER_CAN, 40, seed=3)
    np.testing.assert_array_equal(a.T_base_tcp, b.T_base_tcp)
    assert a.sampler == "gmm" and np.all(np.diff(a.probability) <= 0.0)
    u = sample_grasps(panda, can_table, can_pose, PAPER_CAN, 40, sampler="uniform", seed=3)
    assert u.sampler == "uniform" and len(u) == 40
    p = sample_grasps(panda, can_table, can_pose, PAPER_CAN, 10, sampler="paper", seed=3)
    assert p.sampler == "paper"


def test_sample_grasps_from_tsr_list_and_box(
    panda: Robot, can_table: ReachabilityTable, can_pose: np.ndarray
) -> None:
    Bw = np.array([[0, 0], [0, 0], [-0.02, 0.02], [0, 0], [0, 0], [-np.pi, np.pi]])
    tsr = TSR.from_arrays(np.eye(4), np.diag([-1.0, 1.0, -1.0, 1.0]), Bw)
    g = sample_grasps(panda, can_table, can_pose, [tsr], 5, seed=0)
    assert (g.tsr_index == 0).all()
    g = sample_grasps(panda, can_table, can_pose, Box(0.05, 0.05, 0.1), 5, seed=0)
    assert len(g) == 5


def test_sample_grasps_rejects_bad_requests(
    panda: Robot, can_table: ReachabilityTable, can_pose: np.ndarray
) -> None:
    with pytest.raises(InvalidInputError, match="unknown sampler 'best'"):
        sample_grasps(panda, can_table, can_pose, PAPER_CAN, 5, sampler="best")  # type: ignore[arg-type]  # a wrong value on purpose: the test checks it is refused
    with pytest.raises(InvalidInputError, match="integer >= 1"):
        sample_grasps(panda, can_table, can_pose, PAPER_CAN, 0)
    with pytest.raises(LimitExceededError, match="max_grasps"):
        sample_grasps(panda, can_table, can_pose, PAPER_CAN, 11, limits=GraspLimits(max_grasps=10))
    tsr = TSR.from_arrays(np.eye(4), np.eye(4), np.zeros((6, 2)))
    with pytest.raises(LimitExceededError, match="max_tsrs"):
        sample_grasps(panda, can_table, can_pose, [tsr] * 3, 5, limits=GraspLimits(max_tsrs=2))
    with pytest.raises(InvalidInputError, match="TSR set is empty"):
        sample_grasps(panda, can_table, can_pose, [], 5)
    with pytest.raises(InvalidInputError, match="no grasp for this gripper"):
        sample_grasps(panda, can_table, can_pose, Box(0.3, 0.3, 0.3), 5)
    bad = can_pose.copy()
    bad[:3, :3] = np.diag([1.0, 1.0, -1.0])  # a reflection
    with pytest.raises(InvalidInputError, match="T_base_object"):
        sample_grasps(panda, can_table, bad, PAPER_CAN, 5)
    with pytest.raises(InvalidInputError, match="single"):
        sample_grasps(panda, can_table, np.tile(can_pose, (2, 1, 1)), PAPER_CAN, 5)
    with pytest.raises(InvalidInputError, match="TSRSet, a list of TSRs or an object template"):
        sample_grasps(panda, can_table, can_pose, "can", 5)  # type: ignore[arg-type]  # a wrong value on purpose: the test checks it is refused


def test_sample_grasps_refuses_another_robots_table(
    can_table: ReachabilityTable, can_pose: np.ndarray
) -> None:
    with pytest.raises(TableError, match="model-hash"):
        sample_grasps(load_robot("ur5"), can_table, can_pose, PAPER_CAN, 5)
