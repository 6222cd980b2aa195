"""A sound rejection test before IK: poses whose wrist point lies beyond the arm's reach.

The origin of the TCP's joint (the "wrist point" ``w``, e.g. the panda's joint 7, baxter's ``w2``) is
rigidly attached to the TCP frame: ``w = p + R w_tcp`` with ``w_tcp = -R_et^T t_et`` (``T_ee_tcp`` =
``(R_et, t_et)``). Every configuration keeps ``|w - c| <= radius``, ``c`` the first joint's origin
(the IK kernel's reach centre), where ``radius`` is bounded by the triangle inequality over the joint
origins along the chain, tighter than the TCP's reach ball by the tool length and the links' offsets:

* one joint ``j -> k``: ``|p_k - p_j| = |t_k|`` (joint ``j`` turns about an axis through ``p_j``);
* two joints ``j -> k -> l`` (``k`` revolute): ``|p_l - p_j|`` depends on ``q_k`` alone and is
  ``sqrt(|b|^2 + |u|^2 + 2 (b.u_par + B cos q_k + C sin q_k))``, maximised in closed form over
  ``q_k``'s limits (the limits only shrink the set, so a wider interval stays sound);
* the bound is the least sum over chains of such spans from ``c`` to ``w`` (dynamic programming).

The same holds one joint up: the origin of the TCP joint's parent joint lies, in the TCP frame, on a
circle about the TCP joint's axis (a point when it lies on the axis, as baxter's ``w1``), so a pose
whose whole circle lies beyond that origin's own bound is unreachable too (panda: 50 -> 53 % of a
build's poses rejected, baxter_left 33 -> 50 %).

A pose that IK could solve within its tolerances has a wrist point within
``position_tolerance + orientation_tolerance * |w_tcp|`` of one a configuration reaches, so a pose with
``|w - c| > radius + position_tolerance + orientation_tolerance * |w_tcp|`` is unreachable for IK:
skipping it changes no label (``tests/unit/reachability/test_prefilter.py`` checks FK samples of every
shipped arm and the IK on rejected poses). A prismatic joint on the chain falls back to the TCP ball's
sum (links plus largest travel) less the tool length.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from gmmgrasp.kinematics import ArmKinematics, IKOptions
from gmmgrasp.kinematics.chain import REVOLUTE, Chain

FloatArray = npt.NDArray[np.float64]
BoolArray = npt.NDArray[np.bool_]


@dataclass(frozen=True)
class ElbowCircle:
    """Where the origin of the TCP joint's parent joint can be, in the TCP frame: on the circle of
    radius ``rho`` about the axis ``a_tcp`` (unit) through ``o_tcp`` (the TCP joint's axis; ``rho`` 0
    when that origin lies on the axis, as baxter's ``w1``), [m]; ``radius`` bounds its distance from the
    reach centre."""

    o_tcp: FloatArray
    a_tcp: FloatArray
    rho: float
    radius: float


@dataclass(frozen=True)
class WristReach:
    """The wrist point in the TCP frame ``w_tcp`` [m], the reach centre ``center`` (base frame) and the
    bound ``radius`` on ``|w - center|`` [m]; ``elbow``: the same test one joint up (None when the TCP
    joint or a joint on the chain is prismatic); ``tcp_radius`` is the IK kernel's TCP ball."""

    w_tcp: FloatArray
    center: FloatArray
    radius: float
    tcp_radius: float
    elbow: ElbowCircle | None = None

    def margin(self, ik: IKOptions) -> float:
        """How far past ``radius`` a pose that IK accepts can put its wrist point, [m]."""
        return ik.position_tolerance + ik.orientation_tolerance * float(np.linalg.norm(self.w_tcp)) + 1e-9

    def distance(self, T: FloatArray) -> FloatArray:
        """``|w - center|`` of poses ``T`` ``(N, 4, 4)``, [m]."""
        w = T[:, :3, 3] + T[:, :3, :3] @ self.w_tcp
        return np.asarray(np.linalg.norm(w - self.center, axis=1), dtype=np.float64)

    def elbow_distance(self, T: FloatArray) -> FloatArray:
        """The least distance of the elbow circle of poses ``T`` from the reach centre, [m]."""
        e = self.elbow
        if e is None:
            return np.zeros(T.shape[0])
        centre = T[:, :3, 3] + T[:, :3, :3] @ e.o_tcp
        A = T[:, :3, :3] @ e.a_tcp
        d = self.center - centre
        along = np.einsum("ni,ni->n", d, A)
        across = np.linalg.norm(d - along[:, None] * A, axis=1)
        return np.asarray(np.hypot(along, across - e.rho), dtype=np.float64)

    def beyond(self, T: FloatArray, ik: IKOptions) -> BoolArray:
        """Poses ``T`` ``(N, 4, 4)`` that ``ik`` cannot solve: the wrist point, or every point of the
        elbow circle, beyond its reach."""
        out = self.distance(T) > self.radius + self.margin(ik)
        e = self.elbow
        if e is not None:
            # every point of the circle is fixed in the TCP frame, at most |o_tcp| + rho from its origin
            reach = float(np.linalg.norm(e.o_tcp)) + e.rho
            margin = ik.position_tolerance + ik.orientation_tolerance * reach + 1e-9
            out |= self.elbow_distance(T) > e.radius + margin
        return np.asarray(out, dtype=np.bool_)


def _span2_max(b: FloatArray, u: FloatArray, axis: FloatArray, lo: float, hi: float) -> float:
    """max over ``q`` in ``[lo, hi]`` of ``|b + Rot(axis, q) u|`` (closed form)."""
    u_par = float(axis @ u) * axis
    u_perp = u - u_par
    B = float(b @ u_perp)
    C = float(b @ np.cross(axis, u_perp))
    A = math.hypot(B, C)
    if hi - lo >= 2.0 * math.pi or A == 0.0:
        best = A
    else:
        phi = math.atan2(C, B)
        k = math.ceil((lo - phi) / (2.0 * math.pi))  # the first phi + 2 pi k >= lo
        best = A if phi + 2.0 * math.pi * k <= hi else max(A * math.cos(lo - phi), A * math.cos(hi - phi))
    sq = float(b @ b + u @ u) + 2.0 * (float(b @ u_par) + best)
    return math.sqrt(max(sq, 0.0))


def wrist_reach_of(chain: Chain) -> WristReach:
    """The ``WristReach`` of ``chain`` (see the module docstring)."""
    path = []
    k = chain.ee
    while k >= 0:
        path.append(k)
        k = int(chain.parent[k])
    path.reverse()
    M = chain.M_parent_joint
    R_et, t_et = chain.T_ee_tcp[:3, :3], chain.T_ee_tcp[:3, 3]
    w_tcp = np.asarray(-(R_et.T @ t_et), dtype=np.float64)
    if np.any(chain.joint_type[path] != REVOLUTE):
        radius = chain.reach_radius - float(np.linalg.norm(t_et))
        return WristReach(w_tcp, chain.reach_center.copy(), radius, chain.reach_radius)
    n = len(path)
    best = [0.0] * n  # best[i]: bound on |p_path[i] - p_path[0]|
    for i in range(1, n):
        best[i] = best[i - 1] + float(np.linalg.norm(M[path[i], :3, 3]))
        if i >= 2:
            j, mid, l_ = path[i - 2], path[i - 1], path[i]
            del j
            b = M[mid, :3, :3].T @ M[mid, :3, 3]
            u = M[l_, :3, 3]
            span = _span2_max(b, u, chain.axis[mid], float(chain.lower[mid]), float(chain.upper[mid]))
            best[i] = min(best[i], best[i - 2] + span)
    elbow = None
    if n >= 2:
        # the parent joint's origin in the TCP joint's frame: Rot(axis, -q) v, a circle about the axis
        ee = path[-1]
        axis = chain.axis[ee]
        v = -(M[ee, :3, :3].T @ M[ee, :3, 3])
        along = float(axis @ v)
        a_tcp = R_et.T @ axis
        rho = float(np.linalg.norm(v - along * axis))
        elbow = ElbowCircle(w_tcp + along * a_tcp, a_tcp, rho, float(best[-2]))
    return WristReach(w_tcp, chain.reach_center.copy(), float(best[-1]), chain.reach_radius, elbow)


@functools.lru_cache(maxsize=16)
def _cached(model_hash: str, kin: ArmKinematics) -> WristReach:
    return wrist_reach_of(kin.chain)


def wrist_reach(kin: ArmKinematics) -> WristReach:
    """``wrist_reach_of(kin.chain)``, once per robot model."""
    return _cached(kin.robot.model_hash, kin)
