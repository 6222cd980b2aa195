"""The grasp region of a robot: top and side grasps at table height in front of it, from its spec.

Where grasps are asked for, a table must be right, and a uniform pose set hardly samples there. The
region is derived from the robot alone, so every table (and every new robot) gets the same kind of set:

* **table height** ``z_table`` in the base frame: a 0.75 m table top under a mobile base's mount
  (``mobile_base.mount_height`` of the spec: panda 0.75 - 0.45 = +0.30 m, baxter_left 0.75 - 0.93 =
  -0.18 m); an arm without a mobile base stands on its work surface (``z_table = 0``);
* **object positions** (the grasp point): ``z_table + [0.02, 0.15]`` m, in front of the first joint
  (azimuth within +-75 deg of the base's +x), at a horizontal distance from the first joint's axis of
  ``[0.2, 0.9]`` of the reach radius at that height (``robot.reach_radius()``, a bound);
* **top grasps**: the approach axis (TCP z) within 15 deg of straight down, any yaw;
* **side grasps**: the approach axis within 15 deg of horizontal and within 60 deg of the direction from
  the first joint to the object (the hand comes from the robot's side), the closing axis (TCP y)
  within 20 deg of horizontal (an upright object held across).

``region_poses`` draws such poses uniformly (the labelled set, labelled by an IK oracle);
``fk_region_poses`` keeps the forward kinematics of random configurations that satisfy the same
predicates (``classify``), so every one of them is reachable by construction: the false-zero set.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from gmmgrasp.kinematics import ArmKinematics
from gmmgrasp.robots import Robot

FloatArray = npt.NDArray[np.float64]
IntArray = npt.NDArray[np.int64]

TABLE_TOP_OVER_FLOOR = 0.75  # [m]
OBJECT_HEIGHT = (0.02, 0.15)  # grasp point over the table top, [m]
AZIMUTH_HALF = np.deg2rad(75.0)
RADIAL = (0.2, 0.9)  # fraction of the reach radius at the object's height
TOP_TILT = np.deg2rad(15.0)
SIDE_TILT = np.deg2rad(15.0)
SIDE_AZIMUTH = np.deg2rad(60.0)
SIDE_ROLL = np.deg2rad(20.0)

TOP, SIDE, NEITHER = 0, 1, -1
KINDS = {"top": TOP, "side": SIDE}


@dataclass(frozen=True)
class GraspRegion:
    """The region's geometry in the base frame, [m]: see the module docstring."""

    center: FloatArray  # the first joint's origin (the reach ball's centre)
    radius: float  # reach radius bound
    z_table: float

    @property
    def z_range(self) -> tuple[float, float]:
        return self.z_table + OBJECT_HEIGHT[0], self.z_table + OBJECT_HEIGHT[1]

    def radial_range(self, z: FloatArray) -> tuple[FloatArray, FloatArray]:
        """Horizontal distance bounds from the first joint's axis at heights ``z`` ``(N,)``."""
        dz = z - self.center[2]
        r = np.sqrt(np.maximum(self.radius**2 - dz**2, 0.0))
        return RADIAL[0] * r, RADIAL[1] * r

    def describe(self) -> dict[str, object]:
        return {
            "z_table": self.z_table,
            "object_height_over_table": list(OBJECT_HEIGHT),
            "azimuth_half_deg": float(np.rad2deg(AZIMUTH_HALF)),
            "radial_fraction_of_reach": list(RADIAL),
            "top_tilt_deg": float(np.rad2deg(TOP_TILT)),
            "side_tilt_deg": float(np.rad2deg(SIDE_TILT)),
            "side_azimuth_deg": float(np.rad2deg(SIDE_AZIMUTH)),
            "side_roll_deg": float(np.rad2deg(SIDE_ROLL)),
        }


def grasp_region(robot: Robot) -> GraspRegion:
    """The robot's grasp region (module docstring)."""
    from gmmgrasp.jobs.build import reach_center

    mb = robot.spec.mobile_base
    z_table = TABLE_TOP_OVER_FLOOR - mb.mount_height if mb is not None else 0.0
    return GraspRegion(reach_center(robot), float(robot.reach_radius()), float(z_table))


def wrap_angle(a: FloatArray) -> FloatArray:
    """Angles ``a`` [rad] wrapped into ``[-pi, pi)``."""
    return np.asarray((a + np.pi) % (2.0 * np.pi) - np.pi, dtype=np.float64)


def in_region(region: GraspRegion, p: FloatArray) -> npt.NDArray[np.bool_]:
    """Positions ``(N, 3)`` inside the region's volume."""
    z0, z1 = region.z_range
    d = p[:, :2] - region.center[:2]
    rho = np.hypot(d[:, 0], d[:, 1])
    lo, hi = region.radial_range(p[:, 2])
    az = np.arctan2(d[:, 1], d[:, 0])
    ok = (p[:, 2] >= z0) & (p[:, 2] <= z1) & (rho >= lo) & (rho <= hi) & (np.abs(az) <= AZIMUTH_HALF)
    return np.asarray(ok, dtype=np.bool_)


def classify(region: GraspRegion, T: FloatArray) -> IntArray:
    """``TOP``, ``SIDE`` or ``NEITHER`` per pose ``(N, 4, 4)`` (position in the region and the grasp
    predicates of the module docstring)."""
    p = T[:, :3, 3]
    a = T[:, :3, 2]  # approach
    c = T[:, :3, 1]  # closing
    out = np.full(T.shape[0], NEITHER, dtype=np.int64)
    inside = in_region(region, p)
    top = a[:, 2] <= -np.cos(TOP_TILT)
    d = p[:, :2] - region.center[:2]
    obj_az = np.arctan2(d[:, 1], d[:, 0])
    app_az = np.arctan2(a[:, 1], a[:, 0])
    side = (
        (np.abs(a[:, 2]) <= np.sin(SIDE_TILT))
        & (np.abs(wrap_angle(app_az - obj_az)) <= SIDE_AZIMUTH)
        & (np.abs(c[:, 2]) <= np.sin(SIDE_ROLL))
    )
    out[inside & top] = TOP
    out[inside & side] = SIDE
    return out


def _positions(region: GraspRegion, n: int, rng: np.random.Generator) -> FloatArray:
    """``n`` positions uniform in the region's volume (by rejection from its bounding box)."""
    z0, z1 = region.z_range
    _, hi = region.radial_range(np.array([z0, z1]))
    rmax = float(hi.max())
    out: list[FloatArray] = []
    got = 0
    while got < n:
        m = max(4 * (n - got), 64)
        p = np.empty((m, 3))
        p[:, 0] = region.center[0] + rng.uniform(0.0, rmax, m)
        p[:, 1] = region.center[1] + rng.uniform(-rmax, rmax, m)
        p[:, 2] = rng.uniform(z0, z1, m)
        p = p[in_region(region, p)]
        out.append(p)
        got += p.shape[0]
    return np.concatenate(out)[:n]


def _rot_z(t: FloatArray) -> FloatArray:
    c, s = np.cos(t), np.sin(t)
    R = np.zeros((t.size, 3, 3))
    R[:, 0, 0], R[:, 0, 1], R[:, 1, 0], R[:, 1, 1], R[:, 2, 2] = c, -s, s, c, 1.0
    return R


def _rot_axis(axis: FloatArray, t: FloatArray) -> FloatArray:
    """Rotations by angles ``t`` ``(N,)`` about unit axes ``(N, 3)`` (Rodrigues)."""
    k = axis / np.linalg.norm(axis, axis=1, keepdims=True)
    Kx = np.zeros((t.size, 3, 3))
    Kx[:, 0, 1], Kx[:, 0, 2], Kx[:, 1, 2] = -k[:, 2], k[:, 1], -k[:, 0]
    Kx[:, 1, 0], Kx[:, 2, 0], Kx[:, 2, 1] = k[:, 2], -k[:, 1], k[:, 0]
    s, c = np.sin(t)[:, None, None], np.cos(t)[:, None, None]
    return np.eye(3)[None] + s * Kx + (1.0 - c) * (Kx @ Kx)


def region_poses(region: GraspRegion, n: int, kind: str, rng: np.random.Generator) -> FloatArray:
    """``n`` poses ``(n, 4, 4)`` of one ``kind`` (``"top"`` / ``"side"``), position uniform in the
    region, orientation uniform over the kind's angle ranges; every pose satisfies ``classify``."""
    code = KINDS[kind]
    out: list[FloatArray] = []
    got = 0
    while got < n:
        m = max(2 * (n - got), 64)
        p = _positions(region, m, rng)
        R = np.empty((m, 3, 3))
        if code == TOP:
            # approach down: R = Rz(yaw) Rx(pi), then tilt about a random horizontal axis
            base = np.diag([1.0, -1.0, -1.0])
            R0 = _rot_z(rng.uniform(-np.pi, np.pi, m)) @ base
            tilt_axis = np.zeros((m, 3))
            phi = rng.uniform(-np.pi, np.pi, m)
            tilt_axis[:, 0], tilt_axis[:, 1] = np.cos(phi), np.sin(phi)
            tilt = np.arccos(rng.uniform(np.cos(TOP_TILT), 1.0, m))  # uniform on the cap
            R = _rot_axis(tilt_axis, tilt) @ R0
        else:
            d = p[:, :2] - region.center[:2]
            az = np.arctan2(d[:, 1], d[:, 0]) + rng.uniform(-SIDE_AZIMUTH, SIDE_AZIMUTH, m)
            el = rng.uniform(-SIDE_TILT, SIDE_TILT, m)
            a = np.stack([np.cos(el) * np.cos(az), np.cos(el) * np.sin(az), np.sin(el)], axis=1)
            h = np.stack([-np.sin(az), np.cos(az), np.zeros(m)], axis=1)  # horizontal, normal to a
            roll = rng.uniform(-SIDE_ROLL, SIDE_ROLL, m) + np.pi * rng.integers(0, 2, m)
            c = np.cos(roll)[:, None] * h + np.sin(roll)[:, None] * np.cross(a, h)
            R[:, :, 2] = a
            R[:, :, 1] = c
            R[:, :, 0] = np.cross(c, a)
        T = np.zeros((m, 4, 4))
        T[:, :3, :3] = R
        T[:, :3, 3] = p
        T[:, 3, 3] = 1.0
        T = T[classify(region, T) == code]  # the tilt ranges' edges
        out.append(T)
        got += T.shape[0]
    return np.concatenate(out)[:n]


def fk_region_poses(
    robot: Robot,
    kin: ArmKinematics,
    region: GraspRegion,
    n_per_kind: int,
    rng: np.random.Generator,
    max_configurations: int = 20_000_000,
) -> dict[str, FloatArray]:
    """``n_per_kind`` reachable poses of each kind: the TCP poses of random configurations (uniform in
    the joint limits) that ``classify`` as that kind; fewer if ``max_configurations`` runs out."""
    got: dict[str, list[FloatArray]] = {k: [] for k in KINDS}
    counts = dict.fromkeys(KINDS, 0)
    tried = 0
    while min(counts.values()) < n_per_kind and tried < max_configurations:
        T = kin.fk_batch(robot.random_configurations(200_000, rng))
        tried += 200_000
        cls = classify(region, T)
        for k, code in KINDS.items():
            sel = T[cls == code][: max(n_per_kind - counts[k], 0)]
            got[k].append(sel)
            counts[k] += sel.shape[0]
    return {k: np.concatenate(v) if v else np.zeros((0, 4, 4)) for k, v in got.items()}
