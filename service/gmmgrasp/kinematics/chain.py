"""The kinematic chain of a ``Robot`` as flat float64/int64 arrays, the input of the numba kernels.

Layout (``dof`` joints, in configuration order, which pinocchio keeps topological):

* ``M_parent_joint``: ``(dof, 4, 4)``, the fixed placement of joint ``j`` in its parent joint's frame
  (``model.jointPlacements``; locked joints are already folded in by ``buildReducedModel``);
* ``axis``: ``(dof, 3)``, the unit joint axis in the joint's own frame;
* ``joint_type``: ``(dof,)``, ``0`` revolute (q in [rad]) or ``1`` prismatic (q in [m]);
* ``parent``: ``(dof,)``, the parent joint's index, ``-1`` for a joint attached to the world;
* ``T_base_world``: ``(4, 4)``, so that every result is ``T_base_tcp``;
* ``T_ee_tcp``: ``(4, 4)``, the TCP frame's placement in the frame of the joint it hangs on (``ee``);
* ``on_path``: ``(dof,)``, 1 for the joints that move the TCP.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from gmmgrasp.errors import RobotSpecError
from gmmgrasp.robots.model import Robot
from gmmgrasp.se3 import invert_transforms, se3_to_matrix

FloatArray = npt.NDArray[np.float64]
IntArray = npt.NDArray[np.int64]

REVOLUTE = 0
PRISMATIC = 1


@dataclass(frozen=True, eq=False)
class Chain:
    """The arrays the kernels run on (see the module docstring); all C-contiguous and writeable.

    Writeable on purpose: numba types read-only arrays differently, which would compile a second
    specialisation of every kernel.
    """

    M_parent_joint: FloatArray
    axis: FloatArray
    joint_type: IntArray
    parent: IntArray
    T_base_world: FloatArray
    T_ee_tcp: FloatArray
    ee: int
    #: ``(dof,)``, 1 where the joint moves the TCP (is ``ee`` or one of its ancestors).
    on_path: IntArray
    lower: FloatArray
    upper: FloatArray
    home: FloatArray
    #: Centre (base frame, [m]) and radius ([m]) of a ball the TCP can never leave.
    reach_center: FloatArray
    reach_radius: float

    @property
    def dof(self) -> int:
        return int(self.axis.shape[0])


def robot_chain(robot: Robot) -> Chain:
    """``extract_chain(robot)``, once per robot (every collision checker packs it; ~0.2 ms a time).
    Shared: callers read it, never write it."""
    return _robot_chain_cached(robot.model_hash, robot)


@functools.lru_cache(maxsize=16)
def _robot_chain_cached(model_hash: str, robot: Robot) -> Chain:
    return extract_chain(robot)


def extract_chain(robot: Robot) -> Chain:
    """Read the serial (or tree) chain out of the reduced pinocchio model; unsupported joints raise."""
    model = robot.model
    dof = robot.dof
    if model.njoints != dof + 1 or model.nq != dof or model.nv != dof:
        raise RobotSpecError(robot.name, f"kinematics needs {dof} one-DOF joints, model has nq={model.nq}")
    M = np.zeros((dof, 4, 4))
    axis = np.zeros((dof, 3))
    joint_type = np.zeros(dof, dtype=np.int64)
    parent = np.zeros(dof, dtype=np.int64)
    for k in range(dof):
        jid = k + 1
        jm = model.joints[jid]
        if jm.nq != 1 or jm.nv != 1 or jm.idx_q != k:
            raise RobotSpecError(robot.name, f"joint {model.names[jid]!r} is not a 1-DOF joint in order")
        M[k] = se3_to_matrix(model.jointPlacements[jid])
        parent[k] = int(model.parents[jid]) - 1
        jd = jm.createData()
        jm.calc(jd, np.zeros(1))
        S = np.asarray(jd.S, dtype=np.float64).reshape(6)  # motion subspace [v; w] in the joint frame
        lin, ang = S[:3], S[3:]
        if np.linalg.norm(ang) > 1e-9 and np.linalg.norm(lin) < 1e-9:
            joint_type[k] = REVOLUTE
            axis[k] = ang / np.linalg.norm(ang)
        elif np.linalg.norm(lin) > 1e-9 and np.linalg.norm(ang) < 1e-9:
            joint_type[k] = PRISMATIC
            axis[k] = lin / np.linalg.norm(lin)
        else:
            raise RobotSpecError(robot.name, f"joint {model.names[jid]!r} ({jm.shortname()}) is unsupported")
    frame = model.frames[robot.tcp_frame_id]
    ee = int(frame.parentJoint) - 1
    if ee < 0:
        raise RobotSpecError(robot.name, "the TCP frame does not move with any arm joint")
    T_base_world = invert_transforms(np.asarray(robot.T_world_base, dtype=np.float64)[None])[0]

    path = []  # joints (0-based) from the root down to the TCP's joint
    k = ee
    while k >= 0:
        path.append(k)
        k = int(parent[k])
    path.reverse()
    on_path = np.zeros(dof, dtype=np.int64)
    on_path[path] = 1

    T_ee_tcp = se3_to_matrix(frame.placement)
    # The ball the TCP cannot leave, centred on the first joint's origin before its motion (fixed,
    # since that joint hangs on the world): each rigid link adds its length, each prismatic joint
    # its largest travel.
    lower = np.array(robot.lower, dtype=np.float64)
    upper = np.array(robot.upper, dtype=np.float64)
    radius = float(np.linalg.norm(T_ee_tcp[:3, 3]))
    radius += sum(float(np.linalg.norm(M[k, :3, 3])) for k in path[1:])
    radius += sum(max(abs(lower[k]), abs(upper[k])) for k in path if joint_type[k] == PRISMATIC)
    reach_center = (T_base_world @ np.append(M[path[0], :3, 3], 1.0))[:3].copy()

    return Chain(
        M_parent_joint=np.ascontiguousarray(M),
        axis=np.ascontiguousarray(axis),
        joint_type=joint_type,
        parent=parent,
        T_base_world=np.ascontiguousarray(T_base_world),
        T_ee_tcp=np.ascontiguousarray(T_ee_tcp),
        ee=ee,
        on_path=on_path,
        lower=lower,
        upper=upper,
        home=np.array(robot.home, dtype=np.float64),
        reach_center=reach_center,
        reach_radius=radius,
    )
