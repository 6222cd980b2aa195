"""Joint trajectories from joint-space waypoints: per-segment trapezoidal timing, synchronised joints.

Each straight segment ``q_k -> q_{k+1}`` is traversed rest to rest along the straight joint-space line
``q(t) = q_k + s(t) (q_{k+1} - q_k)`` with one scalar trapezoidal profile ``s(t)`` in [0, 1], so every
joint starts and stops together and the path stays exactly on the segment the planner checked. The
profile's peak rate and acceleration are the largest that keep every joint within its velocity limit
(``robot.velocity_limits`` times ``velocity_scale``) and the acceleration limit. Stopping at every
waypoint is slower than a blended profile but trivially safe; simplified paths have few waypoints.

The result mirrors ``trajectory_msgs/JointTrajectory``: ``joint_names`` and points with ``positions``,
``velocities`` and ``time_from_start``, sampled every ``sample_period`` [s] and at every waypoint.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt
from pydantic import BaseModel, ConfigDict, Field

from gmmgrasp.errors import InvalidInputError

FloatArray = npt.NDArray[np.float64]


class TimingOptions(BaseModel):
    """Limits and sampling of the time parameterisation."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    velocity_scale: float = Field(
        default=1.0, gt=0.0, le=1.0, description="fraction of each joint's velocity limit used"
    )
    acceleration_limit: float = Field(
        default=5.0, gt=0.0, description="per-joint acceleration limit, [rad/s^2] (or [m/s^2])"
    )
    sample_period: float = Field(
        default=0.05, gt=0.0, le=1.0, description="largest time between trajectory points, [s]"
    )


@dataclass(frozen=True, eq=False)
class JointTrajectory:
    """``P`` points: ``positions`` and ``velocities`` ``(P, dof)``, ``time_from_start`` ``(P,)`` [s].

    ``waypoint_indices`` ``(K,)``: the point at which each input waypoint is reached.
    """

    joint_names: tuple[str, ...]
    positions: FloatArray
    velocities: FloatArray
    time_from_start: FloatArray
    waypoint_indices: npt.NDArray[np.int64]

    def __len__(self) -> int:
        return int(self.time_from_start.shape[0])

    @property
    def duration(self) -> float:
        """Time of the last point, [s]."""
        return float(self.time_from_start[-1]) if len(self) else 0.0

    def points(self) -> list[dict[str, object]]:
        """The points as ``{"positions", "velocities", "time_from_start"}`` dicts (lists of floats)."""
        return [
            {"positions": p.tolist(), "velocities": v.tolist(), "time_from_start": float(t)}
            for p, v, t in zip(self.positions, self.velocities, self.time_from_start, strict=True)
        ]


def _profile(rate: float, accel: float) -> tuple[float, float, float]:
    """Unit-distance trapezoid: (accel time, cruise time, peak rate) for rate and accel bounds [1/s]."""
    if rate * rate / accel >= 1.0:  # never reaches the cruise rate: a triangle
        ta = math.sqrt(1.0 / accel)
        return ta, 0.0, accel * ta
    ta = rate / accel
    return ta, (1.0 - rate * ta) / rate, rate


def _sample(ta: float, tc: float, peak: float, t: FloatArray) -> tuple[FloatArray, FloatArray]:
    """``s(t)`` and ``s'(t)`` of the trapezoid at times ``t`` (in [0, 2 ta + tc])."""
    a = peak / ta
    T = 2.0 * ta + tc
    s = np.where(
        t < ta,
        0.5 * a * t**2,
        np.where(t < ta + tc, 0.5 * a * ta**2 + peak * (t - ta), 1.0 - 0.5 * a * (T - t) ** 2),
    )
    ds = np.where(t < ta, a * t, np.where(t < ta + tc, peak, a * (T - t)))
    return np.clip(s, 0.0, 1.0), np.maximum(ds, 0.0)


def time_parameterize(
    waypoints: FloatArray,
    velocity_limits: FloatArray,
    joint_names: tuple[str, ...],
    options: TimingOptions | None = None,
) -> JointTrajectory:
    """Time ``waypoints`` ``(K, dof)`` (K >= 1) rest to rest per segment within the limits."""
    opts = options or TimingOptions()
    W = np.asarray(waypoints, dtype=np.float64)
    vmax = np.asarray(velocity_limits, dtype=np.float64) * opts.velocity_scale
    if W.ndim != 2 or W.shape[0] < 1 or W.shape[1] != vmax.shape[0] or len(joint_names) != W.shape[1]:
        raise InvalidInputError(
            f"waypoints must be (K >= 1, {vmax.shape[0]}) for joints {list(joint_names)}, got {W.shape}"
        )
    if not np.all(np.isfinite(W)) or not np.all(vmax > 0.0):
        raise InvalidInputError("waypoints must be finite and velocity limits > 0")
    positions = [W[:1]]
    velocities = [np.zeros((1, W.shape[1]))]
    times = [np.zeros(1)]
    reached = [0]
    count = 1
    t0 = 0.0
    for k in range(W.shape[0] - 1):
        delta = W[k + 1] - W[k]
        dist = np.abs(delta)
        moving = dist > 1e-12
        if not np.any(moving):
            reached.append(count - 1)
            continue
        rate = float(np.min(vmax[moving] / dist[moving]))
        accel = float(np.min(opts.acceleration_limit / dist[moving]))
        ta, tc, peak = _profile(rate, accel)
        T = 2.0 * ta + tc
        n = max(math.ceil(T / opts.sample_period), 1)
        t = np.linspace(0.0, T, n + 1)[1:]
        s, ds = _sample(ta, tc, peak, t)
        s[-1], ds[-1] = 1.0, 0.0
        positions.append(W[k] + s[:, None] * delta)
        velocities.append(ds[:, None] * delta)
        times.append(t0 + t)
        t0 += T
        count += n
        positions[-1][-1] = W[k + 1]  # exact waypoint (s = 1 up to rounding)
        reached.append(count - 1)
    pos = np.concatenate(positions)
    return JointTrajectory(
        joint_names=tuple(joint_names),
        positions=pos,
        velocities=np.concatenate(velocities),
        time_from_start=np.concatenate(times),
        waypoint_indices=np.asarray(reached, dtype=np.int64),
    )
