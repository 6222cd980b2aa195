"""Joint trajectories from joint-space waypoints: rest-to-rest trapezoids (TOPP-RA: ``planning.smoothing``).

**Rest to rest** (``time_parameterize``, ``TimingOptions.method = "rest_to_rest"``). Each straight
segment ``q_k -> q_{k+1}`` is traversed rest to rest along the straight joint-space line
``q(t) = q_k + s(t) (q_{k+1} - q_k)`` with one scalar trapezoidal profile ``s(t)`` in [0, 1], so every
joint starts and stops together and the path stays exactly on the segment the planner checked. The
profile's peak rate and acceleration are the largest that keep every joint within its velocity limit
(``velocity_limits`` times ``velocity_scale``) and its acceleration limit (``acceleration_limits``
when given, else ``TimingOptions.acceleration_limit``, times ``acceleration_scale``). Stopping at every
waypoint is slower than a blended profile but trivially safe. ``planning.smoothing`` times a spline
through the path with TOPP-RA instead (``method = "toppra"``, the default there), and falls back to
this timing when its time is up: one compiled kernel samples every segment (~0.07 ms for a plan).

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
from numba import njit
from pydantic import BaseModel, ConfigDict, Field

from gmmgrasp.errors import InvalidInputError

FloatArray = npt.NDArray[np.float64]

#: Length of the zero-acceleration stretch that absorbs each acceleration jump, [s] (see the module doc).
SWITCH_DWELL = 1e-3

TimingMethod = Literal["toppra", "rest_to_rest"]


class ShortcutOptions(BaseModel):
    """Random shortcutting of the transit path before timing (``planning.smoothing``).

    Off by default: the planners' paths come shortcut already (``fast_rrt``: vertex reduction and
    random shortcuts; OMPL's ``simplifySolution``), and on 50 MotionBenchMaker RRT paths 1 ms more of
    it shortened the trajectories by 0.7 % in total, 4 ms by 2.9 %, for 2-5 ms more smoothing time
    (``bench/trajectory.py`` measures the smoother with the defaults).
    """

    model_config = ConfigDict(extra="forbid", frozen=True)

    enabled: bool = Field(default=False, description="shortcut the transit path before timing it")
    max_iterations: int = Field(default=100, ge=0, le=100_000, description="shortcut attempts at most")
    time_limit: float = Field(
        default=0.002, gt=0.0, le=10.0, description="no shortcut attempt starts after this, [s]"
    )
    seed: int = Field(
        default=0,
        description="seed of the shortcut sampler (deterministic for a seed while max_iterations, not "
        "time_limit, ends it)",
    )


class TimingOptions(BaseModel):
    """Limits and sampling of the time parameterisation.

    ``time_parameterize`` (always rest to rest) reads the limits and ``sample_period``;
    ``planning.smoothing.finish_trajectory`` reads all of it.
    """

    model_config = ConfigDict(extra="forbid", frozen=True)

    method: TimingMethod = Field(
        default="toppra",
        description=(
            "finish_trajectory: 'toppra' (shortcut, cubic spline through the waypoints, time-optimal "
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
            "finish_trajectory uses the robot's acceleration_limits instead"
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
    time_limit: float = Field(
        default=0.015,
        gt=0.0,
        le=10.0,
        description="planning.smoothing.finish_trajectory: smoothing stops and times the path rest to rest "
        "once this much has passed (or the caller's deadline is near), [s]",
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


_jit = njit(cache=True, nogil=True, error_model="numpy")


def kernel_input(x: object) -> FloatArray:
    """``x`` as a float64, C-contiguous, writeable array: numba compiles one variant of a kernel per
    layout and read-only flag (a robot's limits are read-only), and a variant first met during a plan
    costs seconds of compiling; copying a small input costs ~1 us."""
    a = np.asarray(x)
    if a.dtype == np.float64 and a.flags.c_contiguous and a.flags.writeable:
        return a
    return np.array(a, dtype=np.float64, order="C")


@_jit
def _profiles(W: FloatArray, vmax: FloatArray, amax: FloatArray) -> FloatArray:
    """Per segment of ``W`` ``(K, dof)``: its unit-distance trapezoid ``(accel time, cruise time, peak
    rate)`` ``(K - 1, 3)`` from the largest rate and acceleration [1/s], [1/s^2] every joint allows,
    zeros for a segment that does not move. The cruise lasts at least ``SWITCH_DWELL`` (a would-be
    triangle gets a slightly lower peak)."""
    out = np.zeros((W.shape[0] - 1, 3))
    d = SWITCH_DWELL
    for k in range(W.shape[0] - 1):
        rate = accel = np.inf
        for j in range(W.shape[1]):
            dist = abs(W[k + 1, j] - W[k, j])
            if dist > 1e-12:
                rate = min(rate, vmax[j] / dist)
                accel = min(accel, amax[j] / dist)
        if rate == np.inf:
            continue
        ta = rate / accel
        tc = (1.0 - rate * ta) / rate
        if tc < d:
            # r^2 / accel + r * dwell = 1: the peak rate with a cruise of exactly SWITCH_DWELL
            rate = 0.5 * (-d * accel + math.sqrt((d * accel) ** 2 + 4.0 * accel))
            ta, tc = rate / accel, d
        out[k, 0], out[k, 1], out[k, 2] = ta, tc, rate
    return out


@_jit
def _phase_count(t0: float, t1: float, period: float) -> int:
    return max(math.ceil((t1 - t0) / period - 1e-9), 1)


@_jit
def _rest_to_rest_kernel(
    W: FloatArray, prof: FloatArray, period: float, t_start: float
) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray, npt.NDArray[np.int64]]:
    """The trapezoids through ``W`` (see ``add_rest_to_rest``), segment ``k`` starting ``t_start`` plus
    the earlier segments' durations and a ``SWITCH_DWELL`` before each: times, positions, velocities,
    accelerations, and per segment the index of its last point (-1: it does not move)."""
    K, dof = W.shape
    d = SWITCH_DWELL
    count = 0
    for k in range(K - 1):
        ta, tc = prof[k, 0], prof[k, 1]
        if ta > 0.0:
            count += 1 + _phase_count(0.0, ta, period) + _phase_count(ta, ta + tc, period)
            count += _phase_count(ta + tc, 2.0 * ta + tc, period) + (2 if tc > 2.0 * d else 0)
    t = np.empty(count)
    seg = np.empty(count, dtype=np.int64)
    n = 0
    for k in range(K - 1):  # every phase's times (each phase's end exact), the segment's t = 0 and the
        ta, tc = prof[k, 0], prof[k, 1]  # cruise points SWITCH_DWELL after its start and before its end
        if ta <= 0.0:
            continue
        T = 2.0 * ta + tc
        t[n], seg[n] = 0.0, k
        n += 1
        for phase in range(3):  # accelerate, cruise (with its two pads), decelerate
            t0 = 0.0 if phase == 0 else (ta if phase == 1 else ta + tc)
            t1 = ta if phase == 0 else (ta + tc if phase == 1 else T)
            pads = 2 if phase == 1 and tc > 2.0 * d else 0
            m = _phase_count(t0, t1, period)
            p = 0
            for i in range(1, m + 1):
                ti = t1 if i == m else t0 + (t1 - t0) * (i / m)
                while p < pads:
                    tp = t0 + d if p == 0 else t1 - d
                    if tp > ti:
                        break
                    if tp < ti:  # a pad on a sample point is that point
                        t[n], seg[n] = tp, k
                        n += 1
                    p += 1
                t[n], seg[n] = ti, k
                n += 1
    t, seg = t[:n], seg[:n]
    P, V, A = np.empty((n, dof)), np.empty((n, dof)), np.empty((n, dof))
    last = np.full(K - 1, -1, dtype=np.int64)
    offset = t_start
    for i in range(n):
        k = seg[i]
        ta, tc, peak = prof[k, 0], prof[k, 1], prof[k, 2]
        a = peak / ta
        T = 2.0 * ta + tc
        ti = t[i]
        if ti <= ta:
            s, ds, dds = 0.5 * a * ti * ti, a * ti, a
        elif ti < ta + tc:
            s, ds, dds = 0.5 * a * ta * ta + peak * (ti - ta), peak, 0.0
        else:
            s, ds, dds = 1.0 - 0.5 * a * (T - ti) ** 2, a * (T - ti), -a
        if abs(ti - (ta + tc)) <= 1e-12:
            dds = -a  # a switch point reports the non-zero side's acceleration (module docstring)
        first, end = i == 0 or seg[i - 1] != k, i == n - 1 or seg[i + 1] != k
        if first:
            offset += d  # the dwell at rest before the segment (after the last point so far)
            s, ds = 0.0, 0.0
        if end:
            s, ds = 1.0, 0.0
            last[k] = i
        s, ds = min(max(s, 0.0), 1.0), max(ds, 0.0)
        for j in range(dof):
            delta = W[k + 1, j] - W[k, j]
            P[i, j] = W[k, j] if first else (W[k + 1, j] if end else W[k, j] + s * delta)
            V[i, j] = ds * delta
            A[i, j] = dds * delta
        t[i] = offset + ti
        if end:
            offset += T
    return t, P, V, A, last


def rest_to_rest_duration(W: FloatArray, vmax: FloatArray, amax: FloatArray) -> float:
    """Duration of ``add_rest_to_rest`` through ``W`` ``(K, dof)`` after a start point, [s] (dwells
    included), without sampling it."""
    if W.shape[0] < 2:
        return 0.0
    prof = _profiles(kernel_input(W), kernel_input(vmax), kernel_input(amax))
    moving = prof[:, 0] > 0.0
    return float(np.sum(2.0 * prof[moving, 0] + prof[moving, 1]) + SWITCH_DWELL * np.count_nonzero(moving))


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

    def append(self, t: FloatArray, P: FloatArray, V: FloatArray, A: FloatArray) -> None:
        """Append points at absolute times ``t`` (after ``t_end``), all kept."""
        self.times.append(t)
        self.positions.append(P)
        self.velocities.append(V)
        self.accelerations.append(A)
        self.count += int(t.shape[0])
        self.t_end = float(t[-1])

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
    """Append the trapezoids through ``W[1:]`` (``W[0]`` is the builder's last point), each segment
    starting ``SWITCH_DWELL`` after the last point; the points at which ``W[1:]`` are reached.

    One compiled kernel samples every segment: this is also the fallback of ``planning.smoothing``
    when its time is up, so it must stay cheap (~20 us for 10 segments).
    """
    if W.shape[0] < 2:
        return []
    W = kernel_input(W)
    prof = _profiles(W, kernel_input(vmax), kernel_input(amax))
    # the first segment's dwell follows the builder's last point (none before the very first point)
    t_start = builder.t_end - (0.0 if builder.count else SWITCH_DWELL)
    t, P, V, A, last = _rest_to_rest_kernel(W, prof, float(period), t_start)
    before = builder.count
    if t.shape[0]:
        builder.append(t, P, V, A)
    reached = np.where(last >= 0, before + last, before - 1)
    return [int(r) for r in np.maximum.accumulate(reached)]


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
    ``planning.smoothing.finish_trajectory``).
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
