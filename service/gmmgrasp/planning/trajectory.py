"""Joint trajectories from joint-space waypoints: rest-to-rest trapezoids (TOPP-RA: ``planning.smoothing``).

**Rest to rest** (``time_parameterize``, ``TimingOptions.method = "rest_to_rest"``). Each straight
segment ``q_k -> q_{k+1}`` is traversed rest to rest along the straight joint-space line
``q(t) = q_k + s(t) (q_{k+1} - q_k)`` with one scalar trapezoidal profile ``s(t)`` in [0, 1], so every
joint starts and stops together and the path stays exactly on the segment the planner checked. The
profile's peak rate and acceleration are the largest that keep every joint within its velocity limit
(``velocity_limits`` times ``velocity_scale``) and its acceleration limit (``acceleration_limits``
when given, else ``TimingOptions.acceleration_limit``, times ``acceleration_scale``). Stopping at every
waypoint is slower than a blended profile but trivially safe. ``planning.smoothing`` shortcuts the
path and times it with TOPP-RA instead (``method = "toppra"``, the default there).

**Points a controller can interpolate.** The result mirrors ``trajectory_msgs/JointTrajectory``:
``joint_names`` and points with ``positions``, ``velocities``, ``accelerations`` and
``time_from_start``, at most ``sample_period`` [s] apart. A controller given all three interpolates
each interval with the quintic polynomial matching them at both ends (ros_control's
joint_trajectory_controller does). A trapezoid's acceleration jumps (0 -> a -> 0 -> -a -> 0), and a
quintic between two points that straddle a jump overshoots the limit by up to 50 %. So the points
include every switch time, every jump sits at the border of a zero-acceleration stretch (the cruise
phase, at least ``SWITCH_DWELL`` long, or a dwell of ``SWITCH_DWELL`` at rest at each interior
waypoint), a switch point reports the non-zero side's acceleration and a point ``SWITCH_DWELL`` into
the zero stretch reports 0. Then every quintic stays within the limits: where the data are exact it
reproduces the quadratic; where one end carries the neighbouring phase's acceleration its error stays
within that acceleration (bounded analytically: the error basis ranges over [-0.374, 1]) over one
short interval. The dwells and the minimal cruise add about ``SWITCH_DWELL`` per waypoint.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Literal

import numpy as np
import numpy.typing as npt
from pydantic import BaseModel, ConfigDict, Field

from gmmgrasp.errors import InvalidInputError

FloatArray = npt.NDArray[np.float64]

#: Length of the zero-acceleration stretch that absorbs each acceleration jump, [s] (see the module doc).
SWITCH_DWELL = 1e-3

TimingMethod = Literal["toppra", "rest_to_rest"]


class ShortcutOptions(BaseModel):
    """Random shortcutting of the transit path before timing (``planning.smoothing``)."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    enabled: bool = Field(default=True, description="shortcut the transit path before timing it")
    max_iterations: int = Field(default=100, ge=0, le=100_000, description="shortcut attempts at most")
    time_limit: float = Field(
        default=0.02, gt=0.0, le=10.0, description="no shortcut attempt starts after this, [s]"
    )
    seed: int = Field(default=0, description="seed of the shortcut sampler (deterministic for a seed)")


class TimingOptions(BaseModel):
    """Limits and sampling of the time parameterisation.

    ``time_parameterize`` (always rest to rest) reads the limits and ``sample_period``;
    ``planning.smoothing.smooth_trajectory`` reads all of it.
    """

    model_config = ConfigDict(extra="forbid", frozen=True)

    method: TimingMethod = Field(
        default="toppra",
        description=(
            "smooth_trajectory: 'toppra' (shortcut, cubic spline through the waypoints, time-optimal "
            "TOPP-RA timing) or 'rest_to_rest' (trapezoids, stop at every waypoint; for comparison)"
        ),
    )
    velocity_scale: float = Field(
        default=1.0, gt=0.0, le=1.0, description="fraction of each joint's velocity limit used"
    )
    acceleration_scale: float = Field(
        default=1.0, gt=0.0, le=1.0, description="fraction of each joint's acceleration limit used"
    )
    acceleration_limit: float = Field(
        default=5.0,
        gt=0.0,
        description=(
            "time_parameterize without acceleration_limits: every joint's limit, [rad/s^2] (or [m/s^2]); "
            "smooth_trajectory uses the robot's acceleration_limits instead"
        ),
    )
    sample_period: float = Field(
        default=0.05, gt=0.0, le=1.0, description="rest to rest: largest time between trajectory points, [s]"
    )
    spline_sample_period: float = Field(
        default=0.01,
        gt=0.0,
        le=0.1,
        description="toppra: time between trajectory points, [s] (a quintic between points must stay "
        "within the limits: coarser sampling costs speed, see planning.smoothing)",
    )
    shortcut: ShortcutOptions = ShortcutOptions()


@dataclass(frozen=True, eq=False)
class JointTrajectory:
    """``P`` points: ``positions``, ``velocities``, ``accelerations`` ``(P, dof)``, ``time_from_start``
    ``(P,)`` [s].

    ``waypoint_indices`` ``(K,)``: the point at which each input waypoint is reached (first reached,
    when a dwell follows). ``accelerations`` is ``None`` only for a trajectory built elsewhere without
    them (e.g. from a wire response of an older server); everything built here fills it.
    """

    joint_names: tuple[str, ...]
    positions: FloatArray
    velocities: FloatArray
    time_from_start: FloatArray
    waypoint_indices: npt.NDArray[np.int64]
    accelerations: FloatArray | None = field(default=None)

    def __len__(self) -> int:
        return int(self.time_from_start.shape[0])

    @property
    def duration(self) -> float:
        """Time of the last point, [s]."""
        return float(self.time_from_start[-1]) if len(self) else 0.0

    def points(self) -> list[dict[str, object]]:
        """The points as ``{"positions", "velocities", "accelerations", "time_from_start"}`` dicts."""
        acc = self.accelerations if self.accelerations is not None else np.zeros_like(self.velocities)
        return [
            {
                "positions": p.tolist(),
                "velocities": v.tolist(),
                "accelerations": a.tolist(),
                "time_from_start": float(t),
            }
            for p, v, a, t in zip(self.positions, self.velocities, acc, self.time_from_start, strict=True)
        ]


def _profile(rate: float, accel: float) -> tuple[float, float, float]:
    """Unit-distance trapezoid: (accel time, cruise time, peak rate) for rate and accel bounds [1/s].

    The cruise lasts at least ``SWITCH_DWELL`` (a would-be triangle gets a slightly lower peak).
    """
    ta = rate / accel
    tc = (1.0 - rate * ta) / rate
    if tc >= SWITCH_DWELL:
        return ta, tc, rate
    # r^2 / accel + r * dwell = 1: the peak rate with a cruise of exactly SWITCH_DWELL
    d = SWITCH_DWELL
    peak = 0.5 * (-d * accel + math.sqrt((d * accel) ** 2 + 4.0 * accel))
    return peak / accel, d, peak


def _phase_times(t0: float, t1: float, period: float, pad: float) -> FloatArray:
    """Times in ``(t0, t1]`` at most ``period`` apart, with extra points ``pad`` after t0 and before t1."""
    n = max(math.ceil((t1 - t0) / period - 1e-9), 1)
    t = np.linspace(t0, t1, n + 1)[1:]
    if pad > 0.0 and t1 - t0 > 2.0 * pad:
        t = np.union1d(t, [t0 + pad, t1 - pad])
    return t


def _trapezoid_samples(
    ta: float, tc: float, peak: float, period: float
) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
    """Times, ``s``, ``s'`` and ``s''`` of one unit trapezoid: switch points included, t = 0 first.

    ``s''`` at a switch point is the acceleration phase's (the non-zero side); the cruise has extra
    points ``SWITCH_DWELL`` after its start and before its end (see the module docstring).
    """
    a = peak / ta
    T = 2.0 * ta + tc
    t = np.concatenate(
        [
            [0.0],
            _phase_times(0.0, ta, period, 0.0),
            _phase_times(ta, ta + tc, period, SWITCH_DWELL),
            _phase_times(ta + tc, T, period, 0.0),
        ]
    )
    s = np.where(
        t <= ta,
        0.5 * a * t**2,
        np.where(t < ta + tc, 0.5 * a * ta**2 + peak * (t - ta), 1.0 - 0.5 * a * (T - t) ** 2),
    )
    ds = np.where(t <= ta, a * t, np.where(t < ta + tc, peak, a * (T - t)))
    dds = np.where(t <= ta, a, np.where(t < ta + tc, 0.0, -a))
    dds[np.isclose(t, ta + tc, rtol=0.0, atol=1e-12)] = -a  # the cruise -> decel switch: the non-zero side
    s[-1], ds[-1] = 1.0, 0.0
    return t, np.clip(s, 0.0, 1.0), np.maximum(ds, 0.0), dds


def check_waypoints(
    waypoints: FloatArray, velocity_limits: FloatArray, joint_names: tuple[str, ...]
) -> FloatArray:
    """``waypoints`` as a float array ``(K >= 1, dof)``; raises ``InvalidInputError`` on bad input."""
    W = np.asarray(waypoints, dtype=np.float64)
    vmax = np.asarray(velocity_limits, dtype=np.float64)
    if W.ndim != 2 or W.shape[0] < 1 or W.shape[1] != vmax.shape[0] or len(joint_names) != W.shape[1]:
        raise InvalidInputError(
            f"waypoints must be (K >= 1, {vmax.shape[0]}) for joints {list(joint_names)}, got {W.shape}"
        )
    if not np.all(np.isfinite(W)) or not np.all(vmax > 0.0):
        raise InvalidInputError("waypoints must be finite and velocity limits > 0")
    return W


@dataclass
class TrajectoryBuilder:
    """Concatenates timed pieces that each start and end at rest, with a ``SWITCH_DWELL`` between them."""

    dof: int
    times: list[FloatArray] = field(default_factory=list)
    positions: list[FloatArray] = field(default_factory=list)
    velocities: list[FloatArray] = field(default_factory=list)
    accelerations: list[FloatArray] = field(default_factory=list)
    count: int = 0
    t_end: float = 0.0

    def start(self, q: FloatArray) -> None:
        """The first point: at rest at ``q``, t = 0."""
        self.add(np.zeros(1), q[None, :], np.zeros((1, self.dof)), np.zeros((1, self.dof)), dwell=False)

    def add(self, t: FloatArray, P: FloatArray, V: FloatArray, A: FloatArray, *, dwell: bool = True) -> None:
        """Append a piece sampled at ``t`` (from 0); its first point repeats the last one (dropped)
        unless ``dwell``, when it starts ``SWITCH_DWELL`` after the last point (at rest there)."""
        offset = self.t_end + (SWITCH_DWELL if dwell and self.count else 0.0)
        keep = slice(0, None) if (dwell or not self.count) else slice(1, None)
        self.times.append(offset + t[keep])
        self.positions.append(P[keep])
        self.velocities.append(V[keep])
        self.accelerations.append(A[keep])
        self.count += int(t[keep].shape[0])
        self.t_end = float(self.times[-1][-1])

    def trajectory(self, joint_names: tuple[str, ...], reached: list[int]) -> JointTrajectory:
        return JointTrajectory(
            joint_names=tuple(joint_names),
            positions=np.concatenate(self.positions),
            velocities=np.concatenate(self.velocities),
            time_from_start=np.concatenate(self.times),
            waypoint_indices=np.asarray(reached, dtype=np.int64),
            accelerations=np.concatenate(self.accelerations),
        )


def add_rest_to_rest(
    builder: TrajectoryBuilder, W: FloatArray, vmax: FloatArray, amax: FloatArray, period: float
) -> list[int]:
    """Append the trapezoids through ``W[1:]`` (``W[0]`` is the builder's last point); the points at
    which ``W[1:]`` are reached."""
    reached = []
    for k in range(W.shape[0] - 1):
        delta = W[k + 1] - W[k]
        dist = np.abs(delta)
        moving = dist > 1e-12
        if not np.any(moving):
            reached.append(builder.count - 1)
            continue
        rate = float(np.min(vmax[moving] / dist[moving]))
        accel = float(np.min(amax[moving] / dist[moving]))
        t, s, ds, dds = _trapezoid_samples(*_profile(rate, accel), period)
        P = W[k] + s[:, None] * delta
        P[0], P[-1] = W[k], W[k + 1]  # exact waypoints (s = 1 up to rounding)
        builder.add(t, P, ds[:, None] * delta, dds[:, None] * delta, dwell=True)
        reached.append(builder.count - 1)
    return reached


def time_parameterize(
    waypoints: FloatArray,
    velocity_limits: FloatArray,
    joint_names: tuple[str, ...],
    options: TimingOptions | None = None,
    *,
    acceleration_limits: FloatArray | None = None,
) -> JointTrajectory:
    """Time ``waypoints`` ``(K, dof)`` (K >= 1) rest to rest per segment within the limits.

    ``acceleration_limits`` ``(dof,)`` (e.g. ``robot.acceleration_limits``) overrides the scalar
    ``options.acceleration_limit``. Always rest to rest (``options.method`` is read by
    ``planning.smoothing.smooth_trajectory``).
    """
    opts = options or TimingOptions()
    vmax = np.asarray(velocity_limits, dtype=np.float64) * opts.velocity_scale
    W = check_waypoints(waypoints, vmax, joint_names)
    amax = _acceleration_limits(acceleration_limits, opts, W.shape[1])
    builder = TrajectoryBuilder(W.shape[1])
    builder.start(W[0])
    reached = [0, *add_rest_to_rest(builder, W, vmax, amax, opts.sample_period)]
    return builder.trajectory(joint_names, reached)


def _acceleration_limits(limits: FloatArray | None, opts: TimingOptions, dof: int) -> FloatArray:
    if limits is None:
        return np.full(dof, opts.acceleration_limit * opts.acceleration_scale)
    amax = np.asarray(limits, dtype=np.float64) * opts.acceleration_scale
    if amax.shape != (dof,) or not np.all(amax > 0.0) or not np.all(np.isfinite(amax)):
        raise InvalidInputError(f"acceleration_limits must be {dof} finite numbers > 0")
    return amax
