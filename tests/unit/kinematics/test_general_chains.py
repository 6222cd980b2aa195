"""A hand-written URDF exercises what the shipped arms do not: prismatic and unaligned axes, a base
frame away from the world origin, a locked joint folded into a placement, a TCP offset with rotation,
and an actuated joint on a side branch that does not move the TCP."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

from gmmgrasp.kinematics import ArmKinematics, IKOptions, kinematics_for
from gmmgrasp.kinematics.chain import PRISMATIC, REVOLUTE
from gmmgrasp.robots import Robot, build_robot
from gmmgrasp.robots.spec import RobotSpec

URDF = """<?xml version="1.0"?>
<robot name="odd_arm">
  <link name="world"/>
  <link name="base"/>
  <link name="l1"/><link name="l2"/><link name="l3"/><link name="l4"/><link name="l5"/><link name="l6"/>
  <link name="tip"/><link name="side"/><link name="locked_link"/>
  <joint name="mount" type="fixed"><parent link="world"/><child link="base"/>
    <origin xyz="0.3 -0.2 0.5" rpy="0.1 0.2 0.3"/></joint>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 0 1"/><limit lower="-2.9" upper="2.9" effort="1" velocity="1"/>
    </joint>
  <joint name="slide" type="prismatic"><parent link="l1"/><child link="l2"/>
    <origin xyz="0 0 0.2"/><axis xyz="1 1 0"/><limit lower="-0.2" upper="0.3" effort="1" velocity="1"/>
    </joint>
  <joint name="side_joint" type="revolute"><parent link="l2"/><child link="side"/>
    <origin xyz="0 0.1 0"/><axis xyz="1 0 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/>
    </joint>
  <joint name="j3" type="revolute"><parent link="l2"/><child link="l3"/>
    <origin xyz="0.05 0 0.3" rpy="0.4 0 0"/><axis xyz="0.3 0.5 0.8"/>
    <limit lower="-2.5" upper="2.5" effort="1" velocity="1"/>
    </joint>
  <joint name="locked" type="revolute"><parent link="l3"/><child link="locked_link"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/>
    </joint>
  <joint name="j4" type="revolute"><parent link="locked_link"/><child link="l4"/>
    <origin xyz="0 0 0.25"/><axis xyz="0 1 0"/><limit lower="-2.5" upper="2.5" effort="1" velocity="1"/>
    </joint>
  <joint name="j5" type="revolute"><parent link="l4"/><child link="l5"/>
    <origin xyz="0 0 0.2"/><axis xyz="0 0 1"/><limit lower="-2.9" upper="2.9" effort="1" velocity="1"/>
    </joint>
  <joint name="j6" type="revolute"><parent link="l5"/><child link="l6"/>
    <origin xyz="0 0 0.1"/><axis xyz="-1 0 0"/><limit lower="-2.0" upper="2.0" effort="1" velocity="1"/>
    </joint>
  <joint name="j7" type="prismatic"><parent link="l6"/><child link="tip"/>
    <origin xyz="0 0 0.05"/><axis xyz="0 0 1"/><limit lower="0" upper="0.1" effort="1" velocity="1"/>
    </joint>
</robot>
"""


@pytest.fixture(scope="module")
def odd(tmp_path_factory: pytest.TempPathFactory) -> Robot:
    path: Path = tmp_path_factory.mktemp("odd") / "odd_arm.urdf"
    path.write_text(URDF)
    spec = RobotSpec.model_validate(
        {
            "name": "odd_arm",
            "urdf": str(path),
            "base_frame": "base",
            "tip_frame": "tip",
            "joints": ["j1", "slide", "j3", "j4", "j5", "j6", "j7", "side_joint"],  # depth-first URDF order
            "locked_joints": {"locked": 0.3},
            "tcp": {"position": [0.01, 0.02, 0.05], "orientation": [0.0, 0.3826834, 0.0, 0.9238795]},
        }
    )
    return build_robot(spec)


def test_chain_extraction(odd: Robot) -> None:
    chain = kinematics_for(odd).chain
    assert odd.dof == 8
    assert list(chain.joint_type) == [
        REVOLUTE,
        PRISMATIC,
        REVOLUTE,
        REVOLUTE,
        REVOLUTE,
        REVOLUTE,
        PRISMATIC,
        REVOLUTE,
    ]
    assert list(chain.on_path) == [1, 1, 1, 1, 1, 1, 1, 0]  # side_joint is on a branch
    assert chain.parent[2] == 1 and chain.parent[7] == 1  # j3 and side_joint both hang on the slide
    np.testing.assert_allclose(np.linalg.norm(chain.axis, axis=1), 1.0)


def test_fk_and_jacobian_match_pinocchio(odd: Robot) -> None:
    kin = kinematics_for(odd)
    model, data = odd.model, odd.model.createData()
    T_base_world = np.linalg.inv(odd.T_world_base)
    assert not np.allclose(T_base_world, np.eye(4))  # the base is really away from the world origin
    Q = odd.random_configurations(30, np.random.default_rng(0))
    T = kin.fk_batch(Q)
    # the reach ball (used to give up on far poses at once) contains every reachable TCP position
    reach = np.linalg.norm(
        kin.fk_batch(odd.random_configurations(2000, np.random.default_rng(3)))[:, :3, 3]
        - kin.chain.reach_center,
        axis=1,
    )
    assert reach.max() <= kin.chain.reach_radius
    for i, q in enumerate(Q):
        pin.framesForwardKinematics(model, data, q)
        np.testing.assert_allclose(T[i], T_base_world @ data.oMf[odd.tcp_frame_id].homogeneous, atol=1e-12)
        pin.computeJointJacobians(model, data, q)
        J_world = pin.getFrameJacobian(model, data, odd.tcp_frame_id, pin.LOCAL_WORLD_ALIGNED)
        R = T_base_world[:3, :3]
        np.testing.assert_allclose(kin.jacobian(q), np.vstack([R @ J_world[:3], R @ J_world[3:]]), atol=1e-12)
    assert np.all(kin.jacobian(Q[0])[:, 7] == 0.0)


def test_ik_on_the_odd_chain(odd: Robot) -> None:
    kin = kinematics_for(odd)
    rng = np.random.default_rng(1)
    Q = odd.random_configurations(100, rng)
    T = kin.fk_batch(Q)
    opts = IKOptions()
    res = kin.ik_batch(T, options=opts, rng=2)
    assert res.success.mean() >= 0.95
    data = odd.model.createData()
    T_base_world = np.linalg.inv(odd.T_world_base)
    for i in np.flatnonzero(res.success):
        pin.framesForwardKinematics(odd.model, data, res.q[i])
        dp, dr = ArmKinematics.pose_error(T_base_world @ data.oMf[odd.tcp_frame_id].homogeneous, T[i])
        assert dp[0] <= opts.position_tolerance and dr[0] <= opts.orientation_tolerance
    assert np.all(odd.within_limits(res.q, tol=0.0))
    # the branch joint does not move the TCP: it stays where the first attempt put it (home, clipped)
    first_try = res.success & (res.restarts == 0)
    np.testing.assert_allclose(res.q[first_try, 7], odd.home[7])
