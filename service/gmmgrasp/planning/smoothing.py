"""Trajectories a controller can run: a spline through the planned path, timed by TOPP-RA, re-checked.

**The entry point** the planners call once they have a path::

    trajectory, report = finish_trajectory(
        waypoints, robot, checker, keep_from=k, resolution=res, deadline=t_end, options=timing
    )

``waypoints`` ``(K, dof)`` [rad]: the planner's path (straight joint-space segments, each checked
collision-free at ``resolution`` [rad]) followed by the final approach; ``checker``: the
``collision.CollisionChecker`` the transit was verified with (same padding; its target rule is set to
``hand_target_contact`` for the re-checks and restored afterwards); ``deadline``: an absolute
``time.perf_counter()`` value [s]. The work stops at ``min(deadline, start + options.time_limit)``
(15 ms by default) and returns a valid trajectory by then: the rest-to-rest timing of the path, at
most ~1.5 ms late (``bench/trajectory.py`` measures it); with less than ``MIN_SMOOTHING_TIME`` left at
the call it is ``time_parameterize``'s rest-to-rest trajectory straight away. ``smooth_path`` is the
same on any batch collision test ``first_collision(Q) -> index of the first colliding row, or -1``
(tests, joint-space obstacles) and also returns the transit waypoints the spline went through. Call
``warm_up(robot)`` at start-up: the kernels below are compiled (numba, cached on disk).

Steps, for the transit part ``waypoints[: keep_from + 1]`` (~3 ms in all for a typical RRT path):

1. **Shortcutting** (``shortcut_path``, off by default: see ``ShortcutOptions``): pick two random
   points on the path (uniform in arc length, L2), and if the straight segment between them is free
   (its states at most ``resolution`` apart, tested in batches with ``first_collision``) replace the
   path between them by it. Both new vertices lie on segments that were already free, the new segment
   is checked, so the path never shortens into collision. A shortcut must gain ``MIN_SHORTCUT_GAIN``
   (tiny corner cuts only add spline knots). When any was accepted, the faster of the two paths is
   kept (``SmoothingReport.shortcut_used``).
2. **Timing.** A C2 cubic spline through the waypoints (chord-length parameter, zero end tangents, so
   it starts and ends at rest) is timed time-optimally within every joint's velocity limit
   (``robot.velocity_limits`` x ``velocity_scale``) and acceleration limit (``robot.acceleration_limits``
   x ``acceleration_scale``) by TOPP-RA (Pham & Pham 2018: backward pass of controllable sets, greedy
   forward pass, piecewise-constant path acceleration, the acceleration constraint at both ends of
   each interval: toppra's default "interpolation" scheme) on a grid at most ``GRID_STEP`` apart plus
   the knots. For box velocity and acceleration limits each stage is a 2-variable LP, solved exactly
   in a compiled kernel (~0.1 ms a path): the ``toppra`` package gives the same squared path
   velocities (``tests/unit/planning/test_smoothing.py``; 1e-8 apart on MotionBenchMaker paths) but
   spends ~15 ms a call in Python on the same grid (the old smoother ran it 2-4 times a plan). The
   path is timed rest to rest instead when that is faster (e.g. one straight segment, where the
   synchronised trapezoid is time-optimal).
3. **Re-checks.** The spline leaves the checked straight segments. Its joint range on every piece is
   computed exactly (the roots of the cubic's derivative) against the joint limits, and its states
   are checked with ``first_collision``, consecutive states (knots included) at most ``resolution``
   apart in every joint by construction (``_check_states``: the exact largest ``|dq_j/ds|`` of each
   stretch of a piece), each piece in bisection order, in batches of ``CHECK_CHUNK`` between which
   the deadline is read. Where a piece fails, the midpoint of its waypoint segment is added (it lies
   on the checked segment, so the spline is pulled towards it) and the spline is checked again, at
   most ``MAX_REFINEMENTS`` times; then the path is timed rest to rest (``"spline_in_collision"``).
4. **The controller's motion.** The timed spline is sampled every ``spline_sample_period`` with
   positions, velocities and accelerations (toppra's ``ParametrizeConstAccel``), and checked as a
   controller interpolates them: the quintic per interval matching all three at both ends, its
   velocity and acceleration peaks found exactly (``quintic_peaks``; ``validate_plan`` samples the
   same quintic every 1 ms). TOPP-RA holds the limits at its gridpoints; the quintic across a switch
   of the path acceleration overshoots a little (~6 % of an acceleration limit at the median). Then
   TOPP-RA runs again with the limits scaled down by the overshoot (at most ``MAX_RESCALES`` times),
   and what overshoot is left is removed by slowing the samples down uniformly (exact: the quintic
   scales the same), so every point and every interpolated instant is within the limits. The
   quintic's joint range is checked exactly too (near a limit: the spline touching it); a quintic
   that leaves it, which slowing down cannot change, makes the path rest to rest (``"limits"``).

**The final approach stays straight.** Waypoints from ``keep_from`` on (the pre-grasp and the
straight Cartesian approach to the grasp) are kept exactly and timed rest to rest along their straight
joint-space segments: the spline only ever sees ``waypoints[: keep_from + 1]``, whose last point
``waypoints[keep_from]`` is reached exactly, at rest, before the approach begins. The approach
segments are therefore never checked here (the planner checked them with its
hand-may-touch-the-target rule). ``keep_from=None`` smooths the whole path (a motion); ``keep_from=0``
smooths nothing.

``waypoint_indices`` keeps its meaning for the kept waypoints (0, ``keep_from`` and later: the point
at which each is reached). A transit waypoint the spline does not pass exactly maps to the nearest
point of the smoothed transit in joint space (made non-decreasing), which keeps the array monotone
and ``waypoint_indices[keep_from]`` exact.

``options.method = "rest_to_rest"`` keeps the old timing (stop at every waypoint) for comparison.
"""

from __future__ import annotations

import functools
import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Literal

import numpy as np
import numpy.typing as npt
from numba import njit

from gmmgrasp.collision.checker import CollisionChecker, bisection_order, interpolate
from gmmgrasp.errors import InvalidInputError
from gmmgrasp.planning.trajectory import (
    JointTrajectory,
    TimingOptions,
    TrajectoryBuilder,
    add_rest_to_rest,
    check_waypoints,
    kernel_input,
    rest_to_rest_duration,
)
from gmmgrasp.robots.model import Robot

FloatArray = npt.NDArray[np.float64]
#: ``first_collision(Q)``: index of the first row of ``Q`` ``(N, dof)`` in collision, or -1.
FirstCollisionFn = Callable[[FloatArray], int]

#: Midpoints added to a spline that collides or leaves the joint limits, rounds at most.
MAX_REFINEMENTS = 6
#: TOPP-RA re-runs with limits scaled down after a quintic-check overshoot, at most; an overshoot left
#: after them is removed by slowing the sampled trajectory down uniformly (exact: see _slow_down).
MAX_RESCALES = 1
#: TOPP-RA gridpoints: at most this far apart in the path parameter (L2 arc length), [rad]; at least
#: MIN_GRID intervals (finer grids cost little in the kernel and leave less overshoot to remove).
GRID_STEP = 0.02
MIN_GRID = 50
#: How far past a joint limit the spline or its quintic may go, [rad]: rounding (``validate_plan``
#: allows the points 1e-9, the interpolated motion 1e-6).
LIMIT_TOLERANCE = 1e-9
#: A shortcut must shorten the path by at least this (L2), [rad].
MIN_SHORTCUT_GAIN = 0.01
#: With less than this left at the call, [s], the path is timed rest to rest straight away.
MIN_SMOOTHING_TIME = 2e-3
#: Time kept for the rest-to-rest fallback when the deadline nears, [s] (it takes ~0.1 ms).
FALLBACK_RESERVE = 5e-4
#: Collision states per ``first_collision`` call within 4 ms of the deadline (4x that before); the
#: clock is read between calls (a state the sphere pre-filter cannot clear costs ~50 us in coal, so a
#: chunk costs at most ~0.4 ms).
CHECK_CHUNK = 8
#: Stretches per spline piece with their own joint-speed bound for the collision states (one bound per
#: piece checks 15 % more states on MBM paths; the ideal, the integral of max_j |dq_j/ds|, 12 % fewer).
CHECK_STRETCHES = 8

_Samples = tuple[FloatArray, FloatArray, FloatArray, FloatArray]  # times, positions, velocities, accels
Fallback = Literal[
    "none",
    "rest_to_rest_requested",
    "rest_to_rest_faster",
    "toppra_failed",
    "spline_in_collision",
    "limits",
    "deadline",
]


@dataclass(frozen=True)
class ShortcutReport:
    """What ``shortcut_path`` did: attempts, accepted shortcuts, L2 path lengths, time [s], checks."""

    attempts: int = 0
    accepted: int = 0
    length_before: float = 0.0
    length_after: float = 0.0
    time: float = 0.0
    checks: int = 0


@dataclass(frozen=True)
class SmoothingReport:
    """What ``finish_trajectory`` / ``smooth_path`` did; times in [s].

    ``fallback`` is ``"none"`` when TOPP-RA timed the transit, else why it is rest to rest
    (``"deadline"``: the time ran out, at the call or during the work). ``shortcut_used``: the
    shortcut path was timed faster than the original one (and is returned). ``spline_checks``:
    collision states of the spline re-checks; ``gridpoints``: TOPP-RA grid intervals of the last run.
    """

    shortcut: ShortcutReport = ShortcutReport()
    shortcut_used: bool = False
    refinements: int = 0
    rescales: int = 0
    fallback: Fallback = "none"
    spline_checks: int = 0
    gridpoints: int = 0
    shortcut_time: float = 0.0
    toppra_time: float = 0.0
    check_time: float = 0.0
    sample_time: float = 0.0
    total_time: float = 0.0


@dataclass(frozen=True, eq=False)
class SmoothingResult:
    """The trajectory, the transit waypoints the spline went through, and the report."""

    trajectory: JointTrajectory
    transit_waypoints: FloatArray = field(repr=False)
    report: SmoothingReport


def finish_trajectory(
    waypoints: FloatArray,
    robot: Robot,
    checker: CollisionChecker,
    *,
    keep_from: int | None,
    resolution: float,
    deadline: float | None,
    options: TimingOptions | None = None,
    hand_target_contact: bool = False,
) -> tuple[JointTrajectory, SmoothingReport]:
    """The trajectory of a planned path: smoothed transit, straight rest-to-rest approach (module doc).

    ``checker``: the transit's ``CollisionChecker`` (the planner's, same padding), used through its
    batch ``first_collision`` under the target rule ``hand_target_contact`` (``False``: the target is
    a full obstacle, the planner's rule up to the pre-grasp); its rule is restored afterwards.
    ``resolution`` [rad]: the planner's motion-check resolution. ``deadline``: absolute
    ``time.perf_counter()`` [s] by which the trajectory must be returned (``None``: only
    ``options.time_limit``).
    """
    previous = checker.hand_target_contact
    checker.set_hand_target_contact(hand_target_contact)
    try:
        result = smooth_path(
            waypoints,
            robot,
            checker.first_collision,
            options,
            keep_from=keep_from,
            resolution=resolution,
            deadline=deadline,
        )
    finally:
        checker.set_hand_target_contact(previous)
    return result.trajectory, result.report


def _without_repeats(W: FloatArray) -> FloatArray:
    """``W`` ``(K, dof)`` without the waypoints equal to the one before (the ends keep their values)."""
    if W.shape[0] < 2:
        return W
    return W[np.concatenate([[True], np.any(W[1:] != W[:-1], axis=1)])]


def path_length(W: FloatArray) -> float:
    """Sum of the L2 lengths of the segments of ``W`` ``(K, dof)``."""
    return float(np.linalg.norm(np.diff(W, axis=0), axis=1).sum()) if W.shape[0] > 1 else 0.0


class _Clock:
    """The work's deadline (absolute ``time.perf_counter()``, [s]) and the time kept back from it for
    what must follow (``reserve`` [s]: the rest-to-rest fallback)."""

    def __init__(self, deadline: float, reserve: float = FALLBACK_RESERVE) -> None:
        self.deadline, self.reserve = deadline, reserve

    def left(self) -> float:
        return self.deadline - time.perf_counter()

    def running(self) -> bool:
        """Whether there is time for more work."""
        return self.left() > self.reserve


@functools.lru_cache(maxsize=1024)
def _bisection(n: int) -> npt.NDArray[np.int64]:
    """``collision.bisection_order(n)``, cached (it is a Python loop)."""
    order = bisection_order(n)
    order.setflags(write=False)
    return order


def _rows_free(first_collision: FirstCollisionFn, Q: FloatArray, clock: _Clock) -> tuple[bool | None, int]:
    """Whether every row of ``Q`` is free, in chunks of ``CHECK_CHUNK`` with the clock read between
    them (``None``: the time ran out first); and the rows checked."""
    checked = 0
    while checked < Q.shape[0]:
        if not clock.running():
            return None, checked
        # big batches while the deadline is far (fewer calls), small ones near it (a late return)
        n = 4 * CHECK_CHUNK if clock.left() > clock.reserve + 4e-3 else CHECK_CHUNK
        chunk = Q[checked : checked + n]
        hit = first_collision(chunk)
        if hit >= 0:
            return False, checked + hit + 1
        checked += chunk.shape[0]
    return True, checked


def shortcut_path(
    waypoints: FloatArray,
    first_collision: FirstCollisionFn,
    resolution: float,
    *,
    max_iterations: int = 100,
    deadline: float | None = None,
    rng: np.random.Generator | int | None = 0,
    min_gain: float = MIN_SHORTCUT_GAIN,
) -> tuple[FloatArray, ShortcutReport]:
    """Random shortcuts of the polyline ``waypoints`` ``(K, dof)``; ends kept exactly.

    Every segment of the input must be free (as the planner returns it); every segment of the output
    then is: new vertices lie on input segments, new segments are checked with ``first_collision``
    (states at most ``resolution`` apart, bisection order). No attempt starts after ``deadline``
    (absolute ``time.perf_counter()``), and one that is still checking then is dropped.
    """
    W = np.array(waypoints, dtype=np.float64)
    gen = rng if isinstance(rng, np.random.Generator) else np.random.default_rng(rng)
    t0 = time.perf_counter()
    clock = _Clock(math.inf if deadline is None else deadline, reserve=0.0)
    before = path_length(W)
    attempts = accepted = checks = 0
    while attempts < max_iterations and W.shape[0] > 2 and clock.running():
        attempts += 1
        seg = np.linalg.norm(np.diff(W, axis=0), axis=1)
        cum = np.concatenate([[0.0], np.cumsum(seg)])
        total = cum[-1]
        if total <= 0.0:
            break
        s1, s2 = np.sort(gen.uniform(0.0, total, 2))
        i = min(int(np.searchsorted(cum, s1, side="right")) - 1, W.shape[0] - 2)
        j = min(int(np.searchsorted(cum, s2, side="right")) - 1, W.shape[0] - 2)
        if i == j:
            continue  # both on one straight segment: nothing to gain
        a = W[i] + (s1 - cum[i]) / max(seg[i], 1e-300) * (W[i + 1] - W[i])
        b = W[j] + (s2 - cum[j]) / max(seg[j], 1e-300) * (W[j + 1] - W[j])
        # the replaced stretch a -> W[i+1] -> ... -> W[j] -> b must be longer than the new segment by
        # min_gain: tiny corner cuts add vertices (spline knots) and gain nothing
        if np.linalg.norm(b - a) > (s2 - s1) - min_gain:
            continue
        Q = interpolate(a, b, resolution)
        ok, n = _rows_free(first_collision, Q[_bisection(Q.shape[0])], clock)
        checks += n
        if not ok:
            continue
        accepted += 1
        W = _dedupe(np.concatenate([W[: i + 1], a[None], b[None], W[j + 1 :]]))
    report = ShortcutReport(attempts, accepted, before, path_length(W), time.perf_counter() - t0, checks)
    return W, report


def _dedupe(W: FloatArray, tol: float = 1e-9) -> FloatArray:
    """Drop vertices that repeat their predecessor (ends kept)."""
    keep = np.concatenate([[True], np.max(np.abs(np.diff(W, axis=0)), axis=1) > tol])
    keep[-1] = True
    out = W[keep]
    if out.shape[0] >= 2 and np.max(np.abs(out[-1] - out[-2])) <= tol:
        out = np.delete(out, -2, axis=0)
    return out


# ------------------------------------------------------------------------------------- kernels

_jit = njit(cache=True, nogil=True, error_model="numpy")
_jit_inline = njit(cache=True, nogil=True, error_model="numpy", inline="always")

#: |coefficient| of the path acceleration below which a constraint bounds the path velocity alone.
_TINY = 1e-12


@_jit
def _spline_coefficients(ss: FloatArray, W: FloatArray) -> FloatArray:
    """The C2 cubic spline through ``W`` ``(K, dof)`` at knots ``ss`` with zero end slopes ("clamped"):
    coefficients ``(4, K - 1, dof)``, highest power first, of ``t = s - ss[k]`` on piece ``k``
    (scipy's ``CubicSpline(ss, W, bc_type="clamped").c``, without its ~0.4 ms of set-up)."""
    K, dof = W.shape
    h = np.empty(K - 1)  # (numba's np.diff alone takes seconds to compile: loops here)
    for k in range(K - 1):
        h[k] = ss[k + 1] - ss[k]
    m = np.zeros((K, dof))  # knot slopes; the tridiagonal system for the interior ones (Thomas)
    if K > 2:
        n = K - 2
        diag = np.empty(n)
        rhs = np.empty((n, dof))
        for i in range(n):
            k = i + 1
            diag[i] = 2.0 * (h[k - 1] + h[k])
            for j in range(dof):
                rhs[i, j] = 3.0 * (
                    h[k] * (W[k, j] - W[k - 1, j]) / h[k - 1] + h[k - 1] * (W[k + 1, j] - W[k, j]) / h[k]
                )
        for i in range(1, n):  # sub-diagonal of row i: h[i + 1]; super-diagonal of row i - 1: h[i - 1]
            w = h[i + 1] / diag[i - 1]
            diag[i] -= w * h[i - 1]
            for j in range(dof):
                rhs[i, j] -= w * rhs[i - 1, j]
        for j in range(dof):
            m[n, j] = rhs[n - 1, j] / diag[n - 1]
        for i in range(n - 2, -1, -1):
            for j in range(dof):
                m[i + 1, j] = (rhs[i, j] - h[i] * m[i + 2, j]) / diag[i]
    c = np.empty((4, K - 1, dof))
    for k in range(K - 1):
        for j in range(dof):
            d = (W[k + 1, j] - W[k, j]) / h[k]
            c[0, k, j] = (m[k, j] + m[k + 1, j] - 2.0 * d) / (h[k] * h[k])
            c[1, k, j] = (3.0 * d - 2.0 * m[k, j] - m[k + 1, j]) / h[k]
            c[2, k, j] = m[k, j]
            c[3, k, j] = W[k, j]
    return c


@_jit_inline
def _piece_of(ss: FloatArray, s: float) -> int:
    """The spline piece holding parameter ``s`` (the last one for ``s`` at the end): bisection."""
    lo, hi = 0, ss.shape[0] - 2
    while lo < hi:
        mid = (lo + hi + 1) // 2
        if ss[mid] <= s:
            lo = mid
        else:
            hi = mid - 1
    return lo


@_jit
def _spline_eval(c: FloatArray, ss: FloatArray, s: FloatArray, nu: int) -> FloatArray:
    """The ``nu``-th derivative (0, 1 or 2) of the spline at the parameters ``s`` ``(n,)``: ``(n, dof)``."""
    dof = c.shape[2]
    out = np.empty((s.shape[0], dof))
    for i in range(s.shape[0]):
        k = _piece_of(ss, s[i])
        t = s[i] - ss[k]
        for j in range(dof):
            c0, c1, c2, c3 = c[0, k, j], c[1, k, j], c[2, k, j], c[3, k, j]
            if nu == 0:
                out[i, j] = ((c0 * t + c1) * t + c2) * t + c3
            elif nu == 1:
                out[i, j] = (3.0 * c0 * t + 2.0 * c1) * t + c2
            else:
                out[i, j] = 6.0 * c0 * t + 2.0 * c1
    return out


@_jit
def _piece_bounds(c: FloatArray, h: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Per spline piece ``k`` (coefficients ``c[:, k, :]``, highest power first, length ``h[k]``): the
    exact smallest and largest value of every joint ``(m, dof)`` and the largest ``|dq_j/ds|`` over
    all joints ``(m,)`` (ends and interior critical points of each cubic and of its derivative)."""
    m, dof = c.shape[1], c.shape[2]
    qmin = np.empty((m, dof))
    qmax = np.empty((m, dof))
    dmax = np.zeros(m)
    for k in range(m):
        hk = h[k]
        for j in range(dof):
            c0, c1, c2, c3 = c[0, k, j], c[1, k, j], c[2, k, j], c[3, k, j]
            end = ((c0 * hk + c1) * hk + c2) * hk + c3
            lo, hi = min(c3, end), max(c3, end)
            # q' = 3 c0 t^2 + 2 c1 t + c2 = 0: at most two interior critical points
            qa, qb = 3.0 * c0, 2.0 * c1
            r0 = r1 = -1.0
            if abs(qa) > _TINY:
                disc = qb * qb - 4.0 * qa * c2
                if disc >= 0.0:
                    r = math.sqrt(disc)
                    r0, r1 = (-qb - r) / (2.0 * qa), (-qb + r) / (2.0 * qa)
            elif abs(qb) > _TINY:
                r0 = -c2 / qb
            for t in (r0, r1):
                if 0.0 < t < hk:
                    v = ((c0 * t + c1) * t + c2) * t + c3
                    lo, hi = min(lo, v), max(hi, v)
            qmin[k, j], qmax[k, j] = lo, hi
            # |q'| at the ends and where q'' = 6 c0 t + 2 c1 = 0
            d = max(abs(c2), abs((qa * hk + qb) * hk + c2))
            if abs(c0) > _TINY:
                t = -c1 / (3.0 * c0)
                if 0.0 < t < hk:
                    d = max(d, abs((qa * t + qb) * t + c2))
            dmax[k] = max(dmax[k], d)
    return qmin, qmax, dmax


@_jit
def _check_states(
    c: FloatArray, ss: FloatArray, resolution: float, sub: int
) -> tuple[FloatArray, npt.NDArray[np.int64]]:
    """Parameters of the spline states to collision-check: strictly inside each piece (its knots are
    waypoints), consecutive states (knots included) at most ``resolution`` apart in every joint. Each
    piece is cut into ``sub`` stretches, and each stretch sampled uniformly with a step of
    ``resolution`` over its exact largest ``|dq_j/ds|`` (the ends and the vertex of each quadratic).
    Returns the parameters and, per piece ``k``, where its states start (``start[k]:start[k + 1]``)."""
    m, dof = c.shape[1], c.shape[2]
    counts = np.zeros((m, sub), dtype=np.int64)
    for k in range(m):
        h = ss[k + 1] - ss[k]
        for q in range(sub):
            a, b = h * q / sub, h * (q + 1) / sub
            d = 0.0
            for j in range(dof):
                c0, c1, c2 = 3.0 * c[0, k, j], 2.0 * c[1, k, j], c[2, k, j]
                d = max(d, abs((c0 * a + c1) * a + c2), abs((c0 * b + c1) * b + c2))
                if abs(c0) > _TINY:
                    t = -c1 / (2.0 * c0)
                    if a < t < b:
                        d = max(d, abs((c0 * t + c1) * t + c2))
            counts[k, q] = max(math.ceil((b - a) * d / resolution), 1)
    start = np.zeros(m + 1, dtype=np.int64)
    for k in range(m):
        start[k + 1] = start[k] - 1  # the stretches' first points, but the knot
        for q in range(sub):
            start[k + 1] += counts[k, q]
    out = np.empty(start[m])
    for k in range(m):
        h = ss[k + 1] - ss[k]
        n = start[k]
        for q in range(sub):
            a, b = h * q / sub, h * (q + 1) / sub
            for i in range(1 if q == 0 else 0, counts[k, q]):
                out[n] = ss[k] + a + (b - a) * i / counts[k, q]
                n += 1
    return out, start


@_jit_inline
def _stage_bounds(
    A: FloatArray, B: FloatArray, i: int, d2: float, amax: FloatArray, k_next: float,
    alpha: FloatArray, beta: FloatArray, gamma: FloatArray,
) -> int:  # fmt: skip
    """Stage ``i``'s constraints ``alpha u + beta x <= gamma`` on the squared path velocity ``x`` and the
    path acceleration ``u``: every joint's acceleration at ``s_i`` and (interpolation scheme) at
    ``s_{i+1}`` with ``x_{i+1} = x + d2 u``, and ``0 <= x_{i+1} <= k_next``; their count."""
    dof = A.shape[1]
    n = 0
    for j in range(dof):
        a0, b0 = A[i, j], B[i, j]
        a1, b1 = A[i + 1, j] + d2 * B[i + 1, j], B[i + 1, j]
        alpha[n], beta[n], gamma[n] = a0, b0, amax[j]
        alpha[n + 1], beta[n + 1], gamma[n + 1] = -a0, -b0, amax[j]
        alpha[n + 2], beta[n + 2], gamma[n + 2] = a1, b1, amax[j]
        alpha[n + 3], beta[n + 3], gamma[n + 3] = -a1, -b1, amax[j]
        n += 4
    alpha[n], beta[n], gamma[n] = d2, 1.0, k_next
    alpha[n + 1], beta[n + 1], gamma[n + 1] = -d2, -1.0, 0.0
    return n + 2


@_jit
def _topp_ra(ds: FloatArray, A: FloatArray, B: FloatArray, vmax: FloatArray, amax: FloatArray) -> FloatArray:
    """TOPP-RA from rest to rest on a grid with intervals ``ds`` ``(N,)``: ``A = q'(s_i)``,
    ``B = q''(s_i)`` ``(N + 1, dof)``. Returns the squared path velocities ``x`` ``(N + 1,)``; ``x = 0``
    inside the path is a stop (at a near-cusp of the spline), two in a row a failure of the caller's
    timing (box limits always leave x = 0, u = 0 feasible, so no stage is ever infeasible)."""
    N, dof = ds.shape[0], A.shape[1]
    xv = np.full(N + 1, 1e12)  # velocity limits: x <= vmax_j^2 / q'_j^2
    for i in range(N + 1):
        for j in range(dof):
            a2 = A[i, j] * A[i, j]
            if a2 * 1e12 > vmax[j] * vmax[j]:
                xv[i] = min(xv[i], vmax[j] * vmax[j] / a2)
    m = 4 * dof + 2
    alpha, beta, gamma = np.empty(m), np.empty(m), np.empty(m)
    cl, dl, cu, du = np.empty(m), np.empty(m), np.empty(m), np.empty(m)
    K = np.zeros(N + 1)  # controllable sets [0, K[i]]: x = 0, u = 0 is always feasible
    x = np.zeros(N + 1)
    for i in range(N - 1, -1, -1):
        d2 = 2.0 * ds[i]
        n = _stage_bounds(A, B, i, d2, amax, K[i + 1], alpha, beta, gamma)
        hi = xv[i]
        nl = nu = 0
        for p in range(n):  # u >= cl + dl x (alpha < 0), u <= cu + du x (alpha > 0), beta x <= gamma
            if abs(alpha[p]) <= _TINY:
                if beta[p] > _TINY:
                    hi = min(hi, gamma[p] / beta[p])
            elif alpha[p] > 0.0:
                cu[nu], du[nu] = gamma[p] / alpha[p], -beta[p] / alpha[p]
                nu += 1
            else:
                cl[nl], dl[nl] = gamma[p] / alpha[p], -beta[p] / alpha[p]
                nl += 1
        # the largest x <= hi with max_p(cl + dl x) <= min_q(cu + du x): the gap is concave and
        # piecewise linear, so Newton steps on its active pieces reach the root in a few rounds
        for _ in range(4 * m):
            p_hi, q_lo = -np.inf, np.inf
            pa = qa = 0
            for p in range(nl):
                v = cl[p] + dl[p] * hi
                if v > p_hi:
                    p_hi, pa = v, p
            for q in range(nu):
                v = cu[q] + du[q] * hi
                if v < q_lo:
                    q_lo, qa = v, q
            if p_hi <= q_lo + 1e-12 * (1.0 + abs(q_lo)):
                break
            dd = dl[pa] - du[qa]  # > 0: the gap closes as x grows (x = 0 is feasible)
            if dd <= 0.0:
                hi = 0.0
                break
            hi = min(hi, (cu[qa] - cl[pa]) / dd)
            if hi <= 0.0:
                break
        K[i] = max(hi, 0.0)
    for i in range(N):  # forward: the largest path acceleration that stays controllable
        d2 = 2.0 * ds[i]
        n = _stage_bounds(A, B, i, d2, amax, K[i + 1], alpha, beta, gamma)
        u_hi, u_lo = np.inf, -np.inf
        for p in range(n):
            if alpha[p] > _TINY:
                u_hi = min(u_hi, (gamma[p] - beta[p] * x[i]) / alpha[p])
            elif alpha[p] < -_TINY:
                u_lo = max(u_lo, (gamma[p] - beta[p] * x[i]) / alpha[p])
        u = max(u_hi, u_lo)  # u_hi < u_lo only by rounding: the least violation
        x[i + 1] = min(max(x[i] + d2 * u, 0.0), K[i + 1])  # 0 inside: a stop (two in a row: stuck)
    return x


@_jit_inline
def _cubic(a0: float, b: float, c: float, d: float, u: float) -> float:
    return a0 + u * (b + u * (c + d * u))


@_jit_inline
def _quartic(v0: float, a0: float, c3: float, c4: float, c5: float, u: float) -> float:
    return v0 + u * (a0 + u * (3.0 * c3 + u * (4.0 * c4 + 5.0 * c5 * u)))


@_jit_inline
def _root(f_lo: float, lo: float, hi: float, p0: float, p1: float, p2: float, p3: float, p4: float) -> float:
    """The root in ``[lo, hi]`` of the polynomial ``p0 + p1 u + ... + p4 u^4``, which changes sign
    there once (``f_lo``: its value at ``lo``), by bisection to 6e-8 (the roots sought are extremes of
    its integral, flat there: the extreme's error is ~1e-15 of it)."""
    for _ in range(24):
        m = 0.5 * (lo + hi)
        if (p0 + m * (p1 + m * (p2 + m * (p3 + m * p4))) < 0.0) == (f_lo < 0.0):
            lo = m
        else:
            hi = m
    return 0.5 * (lo + hi)


@_jit
def _quintic_peaks(
    T: FloatArray, P: FloatArray, V: FloatArray, A: FloatArray, vmax: FloatArray, amax: FloatArray,
    lower: FloatArray, upper: FloatArray,
) -> tuple[float, float, float]:  # fmt: skip
    """Largest ``|velocity| / vmax`` and ``|acceleration| / amax`` of the quintic interpolation of the
    points (per interval the quintic matching positions, velocities and accelerations at both ends),
    over all joints and intervals, and how far it leaves the joint limits [rad] (0: it does not),
    exactly: the acceleration (a cubic in the interval's time) at the ends and the roots of the jerk;
    the velocity at the ends and the roots of the acceleration, one in each stretch between the
    jerk's roots where the acceleration changes sign; the position (near a limit only) at the ends and
    the roots of the velocity, one in each stretch between the acceleration's roots."""
    over_v = over_a = out_q = 0.0
    dof = P.shape[1]
    for k in range(T.shape[0] - 1):
        h = T[k + 1] - T[k]
        for j in range(dof):
            # in u = (t - T[k]) / h: q(u) = p0 + v0 u + a0 u^2 / 2 + c3 u^3 + c4 u^4 + c5 u^5
            dp = P[k + 1, j] - P[k, j]
            v0, v1 = V[k, j] * h, V[k + 1, j] * h
            a0, a1 = A[k, j] * h * h, A[k + 1, j] * h * h
            c3 = 10.0 * dp - 6.0 * v0 - 4.0 * v1 - 1.5 * a0 + 0.5 * a1
            c4 = -15.0 * dp + 8.0 * v0 + 7.0 * v1 + 1.5 * a0 - a1
            c5 = 6.0 * dp - 3.0 * v0 - 3.0 * v1 - 0.5 * a0 + 0.5 * a1
            # q'' = a0 + 6 c3 u + 12 c4 u^2 + 20 c5 u^3, its extremes where 60 c5 u^2 + 24 c4 u + 6 c3 = 0
            b, c, d = 6.0 * c3, 12.0 * c4, 20.0 * c5
            r0 = r1 = 2.0
            if abs(c5) > 1e-300:
                disc = 576.0 * c4 * c4 - 1440.0 * c5 * c3
                if disc >= 0.0:
                    r = math.sqrt(disc)
                    r0, r1 = (-24.0 * c4 - r) / (120.0 * c5), (-24.0 * c4 + r) / (120.0 * c5)
                    if r0 > r1:
                        r0, r1 = r1, r0
            elif abs(c4) > 1e-300:
                r0 = -c3 / (4.0 * c4)
            acc_peak = max(abs(a0), abs(_cubic(a0, b, c, d, 1.0)))
            vel_peak = max(abs(v0), abs(v1))
            z0 = z1 = z2 = 2.0  # the roots of q'' in (0, 1), ascending (2: none)
            lo = 0.0
            for hi in (r0, r1, 1.0):  # stretches [lo, hi] where q'' is monotone
                if hi <= lo or hi > 1.0:
                    continue
                f_lo, f_hi = _cubic(a0, b, c, d, lo), _cubic(a0, b, c, d, hi)
                acc_peak = max(acc_peak, abs(f_hi))
                if (f_lo < 0.0) != (f_hi < 0.0):  # q' has an extreme inside
                    u = _root(f_lo, lo, hi, a0, b, c, d, 0.0)
                    vel_peak = max(vel_peak, abs(_quartic(v0, a0, c3, c4, c5, u)))
                    if z0 > 1.0:
                        z0 = u
                    elif z1 > 1.0:
                        z1 = u
                    else:
                        z2 = u
                lo = hi
            over_v = max(over_v, vel_peak / (h * vmax[j]))
            over_a = max(over_a, acc_peak / (h * h * amax[j]))
            p0, p1 = P[k, j], P[k + 1, j]
            q_lo, q_hi = min(p0, p1), max(p0, p1)
            if q_lo - vel_peak >= lower[j] and q_hi + vel_peak <= upper[j]:
                continue  # |q(u) - p0| <= max |q'| over [0, 1]: far from both limits
            lo = 0.0
            for hi in (z0, z1, z2, 1.0):  # stretches where q' is monotone
                if hi <= lo or hi > 1.0:
                    continue
                g_lo, g_hi = _quartic(v0, a0, c3, c4, c5, lo), _quartic(v0, a0, c3, c4, c5, hi)
                if (g_lo < 0.0) != (g_hi < 0.0):  # q has an extreme inside
                    u = _root(g_lo, lo, hi, v0, a0, 3.0 * c3, 4.0 * c4, 5.0 * c5)
                    q = p0 + u * (v0 + u * (0.5 * a0 + u * (c3 + u * (c4 + c5 * u))))
                    q_lo, q_hi = min(q_lo, q), max(q_hi, q)
                lo = hi
            out_q = max(out_q, lower[j] - q_lo, q_hi - upper[j])
    return over_v, over_a, out_q


def quintic_peaks(
    T: FloatArray,
    P: FloatArray,
    V: FloatArray,
    A: FloatArray,
    vmax: FloatArray,
    amax: FloatArray,
    lower: FloatArray,
    upper: FloatArray,
) -> tuple[float, float, float]:
    """Of the quintic a controller runs through the points ``(T, P, V, A)``, exactly (no sampling),
    over all joints: the largest |velocity| / limit, |acceleration| / limit, and how far it leaves
    the joint limits ``[lower, upper]`` [rad] (0: it stays within)."""
    f64 = kernel_input
    over_v, over_a, out_q = _quintic_peaks(
        f64(T), f64(P), f64(V), f64(A), f64(vmax), f64(amax), f64(lower), f64(upper)
    )
    return float(over_v), float(over_a), float(out_q)


# --------------------------------------------------------------------------------- the spline


class _Spline:
    """The C2 cubic spline through waypoints ``W`` at their cumulative L2 arc length ``ss``, zero
    tangents at both ends (so a TOPP-RA timing starts and ends at rest); ``spline(s, nu)`` evaluates
    the ``nu``-th derivative ``(n, dof)``."""

    def __init__(self, W: FloatArray) -> None:
        W = kernel_input(W)
        self.ss = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(W, axis=0), axis=1))])
        self.c = _spline_coefficients(self.ss, W)

    def __call__(self, s: FloatArray, nu: int = 0) -> FloatArray:
        return _spline_eval(self.c, self.ss, kernel_input(np.reshape(s, -1)), nu)


def _spline(W: FloatArray) -> tuple[_Spline, FloatArray]:
    """The spline through ``W`` and its knot parameters."""
    spline = _Spline(W)
    return spline, spline.ss


@_jit_inline
def _grid(ss: FloatArray, n: int) -> FloatArray:
    """``n + 1`` uniform gridpoints on ``[0, ss[-1]]`` merged with the knots ``ss`` (no duplicates)."""
    L = ss[-1]
    out = np.empty(n + 1 + ss.shape[0])
    m = 0
    k = 1  # the ends are uniform points
    for i in range(n + 1):
        s = L * i / n if i < n else L
        while k < ss.shape[0] - 1 and ss[k] < s:
            if ss[k] - out[m - 1] > 1e-12:
                out[m] = ss[k]
                m += 1
            k += 1
        if m == 0 or s - out[m - 1] > 1e-12:
            out[m] = s
            m += 1
    return out[:m]


@_jit
def _time_kernel(
    c: FloatArray, ss: FloatArray, n: int, vmax: FloatArray, amax: FloatArray
) -> tuple[FloatArray, FloatArray, FloatArray]:
    """TOPP-RA of the spline on ``n`` uniform intervals plus the knots: gridpoints ``s``, squared path
    velocities ``x`` and the times ``t`` of the gridpoints (``t[-1]`` NaN when it failed)."""
    s = _grid(ss, n)
    ds = np.empty(s.shape[0] - 1)
    for i in range(ds.shape[0]):
        ds[i] = s[i + 1] - s[i]
    x = _topp_ra(ds, _spline_eval(c, ss, s, 1), _spline_eval(c, ss, s, 2), vmax, amax)
    t = np.zeros(s.shape[0])
    if not math.isfinite(x[0]):
        t[-1] = np.nan
        return s, x, t
    for i in range(ds.shape[0]):
        denom = math.sqrt(x[i]) + math.sqrt(x[i + 1])
        if denom <= 0.0:
            t[-1] = np.nan
            return s, x, t
        t[i + 1] = t[i] + 2.0 * ds[i] / denom
    return s, x, t


@_jit
def _sample_kernel(
    c: FloatArray, ss: FloatArray, s: FloatArray, x: FloatArray, t: FloatArray, period: float
) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
    """Points every ``period`` (at most) of the timed spline: times, positions, velocities and
    accelerations, with the path acceleration constant between gridpoints (toppra's
    ``ParametrizeConstAccel``); at rest at both ends."""
    T = t[-1]
    n = max(math.ceil(T / period - 1e-9), 1)
    dof = c.shape[2]
    tt = np.empty(n + 1)
    P, V, A = np.empty((n + 1, dof)), np.empty((n + 1, dof)), np.empty((n + 1, dof))
    i = 0
    for p in range(n + 1):
        tp = T * p / n if p < n else T
        tt[p] = tp
        while i < s.shape[0] - 2 and t[i + 1] <= tp:
            i += 1
        sd0 = math.sqrt(x[i])
        u = (x[i + 1] - x[i]) / (2.0 * (s[i + 1] - s[i]))
        tau = tp - t[i]
        si = min(max(s[i] + sd0 * tau + 0.5 * u * tau * tau, s[i]), s[i + 1])
        sd = max(sd0 + u * tau, 0.0)
        k = _piece_of(ss, si)
        h = si - ss[k]
        for j in range(dof):
            c0, c1, c2, c3 = c[0, k, j], c[1, k, j], c[2, k, j], c[3, k, j]
            d1 = (3.0 * c0 * h + 2.0 * c1) * h + c2
            P[p, j] = ((c0 * h + c1) * h + c2) * h + c3
            V[p, j] = d1 * sd
            A[p, j] = d1 * u + (6.0 * c0 * h + 2.0 * c1) * sd * sd
    for j in range(dof):
        V[0, j] = 0.0
        V[n, j] = 0.0
    return tt, P, V, A


@dataclass
class _Timed:
    """One spline timed by TOPP-RA: gridpoints, squared path velocities, times of the gridpoints."""

    spline: _Spline
    s: FloatArray
    x: FloatArray
    t: FloatArray

    @property
    def duration(self) -> float:
        return float(self.t[-1])


def _time_spline(spline: _Spline, vmax: FloatArray, amax: FloatArray) -> _Timed | None:
    """TOPP-RA on ``spline`` on a grid at most ``GRID_STEP`` apart (``MIN_GRID`` intervals at least)
    plus the knots; ``None`` if it fails."""
    n = max(math.ceil(spline.ss[-1] / GRID_STEP), MIN_GRID)
    s, x, t = _time_kernel(spline.c, spline.ss, int(n), kernel_input(vmax), kernel_input(amax))
    if not math.isfinite(t[-1]) or t[-1] <= 0.0:
        return None
    return _Timed(spline, s, x, t)


def _sample(timed: _Timed, period: float) -> _Samples:
    """Points every ``period`` [s] (times, positions, velocities, accelerations) of the timed spline."""
    sp = timed.spline
    return _sample_kernel(sp.c, sp.ss, timed.s, timed.x, timed.t, float(period))


def _slow_down(samples: _Samples, factor: float) -> _Samples:
    """The same motion ``factor`` (>= 1) times slower: times x factor, velocities / factor, accelerations
    / factor^2. The quintic through the points slows down identically, so its peaks scale the same."""
    t, P, V, A = samples
    k = factor * (1.0 + 1e-9)
    return t * k, P, V / k, A / (k * k)


@dataclass
class _Work:
    """Counters of one ``smooth_path`` call."""

    refinements: int = 0
    rescales: int = 0
    checks: int = 0
    gridpoints: int = 0
    toppra_time: float = 0.0
    check_time: float = 0.0
    sample_time: float = 0.0


def _bad_pieces(
    spline: _Spline,
    robot: Robot,
    first_collision: FirstCollisionFn,
    resolution: float,
    clock: _Clock,
    work: _Work,
) -> list[int] | None:
    """The spline pieces (waypoint segments) that leave the joint limits or collide; ``None`` when the
    time ran out. States at most ``resolution`` apart per joint (``_check_states``); the knots are the
    waypoints, already checked. The states of every piece within the limits go to ``first_collision``
    in path order, in chunks with the clock read between them; a hit marks its piece and the check
    goes on at the next piece (a Python loop per piece cost more than the checks of a typical path)."""
    t0 = time.perf_counter()
    qmin, qmax, _ = _piece_bounds(spline.c, np.diff(spline.ss))
    tol = LIMIT_TOLERANCE
    out = np.any(qmin < robot.lower - tol, axis=1) | np.any(qmax > robot.upper + tol, axis=1)
    bad = [int(k) for k in np.flatnonzero(out)]
    s, start = _check_states(spline.c, spline.ss, float(resolution), CHECK_STRETCHES)
    piece = np.repeat(np.arange(start.shape[0] - 1), np.diff(start))
    keep = ~out[piece]
    Q, piece = spline(s[keep]), piece[keep]
    pos = 0
    while pos < Q.shape[0]:
        if not clock.running():
            work.check_time += time.perf_counter() - t0
            return None
        # big batches while the deadline is far (fewer calls), small ones near it (a late return)
        n = 4 * CHECK_CHUNK if clock.left() > clock.reserve + 4e-3 else CHECK_CHUNK
        hit = first_collision(Q[pos : pos + n])
        if hit < 0:
            work.checks += min(n, Q.shape[0] - pos)
            pos += n
            continue
        work.checks += hit + 1
        k = int(piece[pos + hit])
        bad.append(k)
        pos = int(np.searchsorted(piece, k, side="right"))
    work.check_time += time.perf_counter() - t0
    return sorted(bad)


def _time_and_check(
    W: FloatArray,
    robot: Robot,
    first_collision: FirstCollisionFn,
    vmax: FloatArray,
    amax: FloatArray,
    resolution: float,
    period: float,
    clock: _Clock,
    work: _Work,
) -> tuple[FloatArray, _Samples | None, Fallback]:
    """Spline, TOPP-RA, re-checks and the controller check for ``W``: the waypoints used (``W`` plus
    midpoints) and the samples, or ``None`` and why the rest-to-rest fallback must be used."""
    for refinement in range(MAX_REFINEMENTS + 1):
        work.refinements = refinement
        spline = _Spline(W)
        bad = _bad_pieces(spline, robot, first_collision, resolution, clock, work)
        if bad is None:
            return W, None, "deadline"
        if not bad:
            break
        if refinement == MAX_REFINEMENTS:
            return W, None, "spline_in_collision"
        W = np.insert(W, [k + 1 for k in bad], 0.5 * (W[bad] + W[[k + 1 for k in bad]]), axis=0)
    if not clock.running():  # checked, but no time left to time it
        return W, None, "deadline"
    # TOPP-RA holds the limits at its gridpoints; the quintic a controller runs through the points
    # may overshoot where the path acceleration switches: rescale, then slow down what is left
    scale_v, scale_a = 1.0, 1.0
    for rescale in range(MAX_RESCALES + 1):
        work.rescales = rescale
        t0 = time.perf_counter()
        timed = _time_spline(spline, vmax * scale_v, amax * scale_a)
        work.toppra_time += time.perf_counter() - t0
        if timed is None:
            return W, None, "toppra_failed"
        work.gridpoints = int(timed.s.shape[0] - 1)
        t0 = time.perf_counter()
        samples = _sample(timed, period)
        over_v, over_a, out_q = quintic_peaks(*samples, vmax, amax, robot.lower, robot.upper)
        work.sample_time += time.perf_counter() - t0
        if out_q > LIMIT_TOLERANCE:  # the spline is within them, its quintic not: slowing down
            return W, None, "limits"  # keeps the quintic's shape
        if over_v <= 1.0 and over_a <= 1.0:
            return W, samples, "none"
        if rescale == MAX_RESCALES or clock.left() < clock.reserve + 1e-3:
            return W, _slow_down(samples, max(over_v, math.sqrt(over_a), 1.0)), "none"
        scale_v *= min(0.998 / over_v, 1.0)
        scale_a *= min(0.99 / over_a, 1.0)
    raise AssertionError("unreachable")  # pragma: no cover


def smooth_path(
    waypoints: FloatArray,
    robot: Robot,
    first_collision: FirstCollisionFn,
    options: TimingOptions | None = None,
    *,
    keep_from: int | None = None,
    resolution: float = 0.02,
    deadline: float | None = None,
) -> SmoothingResult:
    """``finish_trajectory`` on a batch collision test, with the transit waypoints used (module doc).

    ``first_collision(Q)``: index of the first row of ``Q`` ``(N, dof)`` that collides under the
    transit's rule (the planner's), or -1. ``resolution`` [rad]: the planner's motion-check
    resolution. ``deadline``: absolute ``time.perf_counter()`` [s], also capped at
    ``options.time_limit`` from the call.
    """
    t_start = time.perf_counter()
    opts = options or TimingOptions()
    W, vmax, amax, kf = _checked_inputs(waypoints, robot, opts, keep_from, resolution)
    clock = _Clock(min(t_start + opts.time_limit, math.inf if deadline is None else deadline))
    transit, approach = W[: kf + 1], W[kf:]
    every_transit_waypoint = transit  # repeats included: the trajectory reaches each of them
    transit = _without_repeats(transit)  # a zero-length segment makes the spline NaN
    builder = TrajectoryBuilder(W.shape[1])
    builder.start(W[0])

    def rest_to_rest(fallback: Fallback) -> SmoothingResult:
        reached = [0, *add_rest_to_rest(builder, W, vmax, amax, opts.sample_period)]
        rep = SmoothingReport(fallback=fallback, total_time=time.perf_counter() - t_start)
        return SmoothingResult(builder.trajectory(robot.joint_names, reached), transit, rep)

    if opts.method == "rest_to_rest":
        return rest_to_rest("rest_to_rest_requested")
    if transit.shape[0] < 2:
        return rest_to_rest("none")
    if transit.shape[0] == 2:  # one straight segment: the synchronised trapezoid is time-optimal on it
        return rest_to_rest("rest_to_rest_faster")
    if clock.left() < MIN_SMOOTHING_TIME:
        return rest_to_rest("deadline")

    sc = opts.shortcut
    length = path_length(transit)
    short, sc_report = transit, ShortcutReport(length_before=length, length_after=length)
    if sc.enabled and transit.shape[0] > 2:
        short, sc_report = shortcut_path(
            transit,
            first_collision,
            resolution,
            max_iterations=sc.max_iterations,
            deadline=min(clock.deadline - clock.reserve, time.perf_counter() + sc.time_limit),
            rng=sc.seed,
        )

    work = _Work()
    candidates = [short] if sc_report.accepted == 0 else [short, transit]
    best, chosen, timed_samples, fallback = _choose_timing(
        candidates, robot, first_collision, vmax, amax, resolution, opts.spline_sample_period, clock, work
    )
    if timed_samples is None:
        add_rest_to_rest(builder, chosen, vmax, amax, opts.sample_period)
    else:
        t, P, V, A = timed_samples
        P[0], P[-1] = chosen[0], chosen[-1]  # exact ends (the spline interpolates them up to rounding)
        builder.add(t, P, V, A, dwell=False)
    transit_end = builder.count - 1
    transit_points = np.concatenate(builder.positions)
    reached = [
        0,
        *_nearest_indices(transit_points, every_transit_waypoint[1:-1]),
        transit_end,
        *add_rest_to_rest(builder, approach, vmax, amax, opts.sample_period),
    ]
    report = _report(sc_report, best, fallback, work, t_start)
    return SmoothingResult(builder.trajectory(robot.joint_names, reached), chosen, report)


def _report(
    sc_report: ShortcutReport, best: int, fallback: Fallback, work: _Work, t_start: float
) -> SmoothingReport:
    """The report of a smoothed path (``best`` 0: the shortcut path was used, if it had shortcuts)."""
    return SmoothingReport(
        shortcut=sc_report,
        shortcut_used=sc_report.accepted > 0 and best == 0,
        refinements=work.refinements,
        rescales=work.rescales,
        fallback=fallback,
        spline_checks=work.checks,
        gridpoints=work.gridpoints,
        shortcut_time=sc_report.time,
        toppra_time=work.toppra_time,
        check_time=work.check_time,
        sample_time=work.sample_time,
        total_time=time.perf_counter() - t_start,
    )


def _checked_inputs(
    waypoints: FloatArray, robot: Robot, opts: TimingOptions, keep_from: int | None, resolution: float
) -> tuple[FloatArray, FloatArray, FloatArray, int]:
    """``smooth_path``'s inputs checked: the waypoints, the velocity and acceleration limits (scaled)
    and the index the kept approach starts at."""
    vmax = np.asarray(robot.velocity_limits, dtype=np.float64) * opts.velocity_scale
    amax = np.asarray(robot.acceleration_limits, dtype=np.float64) * opts.acceleration_scale
    W = check_waypoints(waypoints, vmax, robot.joint_names)
    K = W.shape[0]
    kf = K - 1 if keep_from is None else int(keep_from)
    if not 0 <= kf <= K - 1:
        raise InvalidInputError(f"keep_from must be in [0, {K - 1}], got {keep_from}", field="keep_from")
    if not resolution > 0.0:
        raise InvalidInputError(f"resolution must be > 0, got {resolution}", field="resolution")
    return W, vmax, amax, kf


def _choose_timing(
    candidates: list[FloatArray],
    robot: Robot,
    first_collision: FirstCollisionFn,
    vmax: FloatArray,
    amax: FloatArray,
    resolution: float,
    sample_period: float,
    clock: _Clock,
    work: _Work,
) -> tuple[int, FloatArray, _Samples | None, Fallback]:
    """The path of ``candidates`` (the shortcut one first) and its timing: picked by duration (TOPP-RA's,
    cheap, against rest to rest) before the re-checks (the costly part), then timed and checked
    (``_time_and_check``). Returns (index of the path, the path the samples follow, the samples or None
    for rest to rest, the fallback's reason)."""
    t0 = time.perf_counter()
    rest = [rest_to_rest_duration(c, vmax, amax) for c in candidates]
    spline_time = []
    for cand in candidates:
        timed = _time_spline(_Spline(cand), vmax, amax) if cand.shape[0] > 2 else None
        spline_time.append(math.inf if timed is None else timed.duration)
    work.toppra_time += time.perf_counter() - t0
    best = int(np.argmin([min(r, s) for r, s in zip(rest, spline_time, strict=True)]))
    chosen = candidates[best]
    if not spline_time[best] < rest[best]:
        return best, chosen, None, "rest_to_rest_faster"
    used, timed_samples, fallback = _time_and_check(
        chosen, robot, first_collision, vmax, amax, resolution, sample_period, clock, work
    )
    if timed_samples is not None and float(timed_samples[0][-1]) >= rest[best]:
        return best, chosen, None, "rest_to_rest_faster"  # slowed down below rest to rest
    if timed_samples is None:
        return best, chosen, None, fallback
    return best, used, timed_samples, fallback


def _nearest_indices(points: FloatArray, targets: FloatArray) -> list[int]:
    """For each target, the index of the nearest point, made non-decreasing."""
    if targets.shape[0] == 0:
        return []
    d = np.linalg.norm(points[None, :, :] - targets[:, None, :], axis=2)
    return [int(i) for i in np.maximum.accumulate(np.argmin(d, axis=1))]


def first_collision_of(free: Callable[[FloatArray], bool]) -> FirstCollisionFn:
    """A batch ``first_collision`` from a per-state ``free(q)`` (joint-space test obstacles; a
    ``CollisionChecker``'s own ``first_collision`` is faster: its sphere pre-filter sees every row)."""

    def first_collision(Q: FloatArray) -> int:
        for i in range(Q.shape[0]):
            if not free(Q[i]):
                return i
        return -1

    return first_collision


def smooth_trajectory(
    waypoints: FloatArray,
    robot: Robot,
    free: Callable[[FloatArray], bool],
    options: TimingOptions | None = None,
    *,
    keep_from: int | None = None,
    resolution: float = 0.02,
    deadline: float | None = None,
) -> JointTrajectory:
    """``smooth_path(...).trajectory`` with a per-state ``free(q)`` (kept for the package's export;
    planners call ``finish_trajectory``)."""
    return smooth_path(
        waypoints,
        robot,
        first_collision_of(free),
        options,
        keep_from=keep_from,
        resolution=resolution,
        deadline=deadline,
    ).trajectory


def warm_up(robot: Robot) -> None:
    """Run every compiled kernel once, with the argument types of a plan (numba compiles them, or loads
    them from its cache: ~0.5 s), so that the first plan does not pay for it: call at start-up."""
    mid, span = 0.5 * (robot.lower + robot.upper), 0.1 * (robot.upper - robot.lower)
    zigzag = np.where(np.arange(robot.dof) % 2 == 0, 1.0, -1.0)
    W = np.stack([mid - span, mid + span * zigzag, mid + span])
    opts = TimingOptions()
    vmax, amax = kernel_input(robot.velocity_limits), kernel_input(robot.acceleration_limits)
    clock = _Clock(math.inf)  # no deadline: a cold cache compiles for seconds
    _time_and_check(W, robot, lambda Q: -1, vmax, amax, 0.05, opts.spline_sample_period, clock, _Work())
    rest_to_rest_duration(W, vmax, amax)
    builder = TrajectoryBuilder(robot.dof)
    builder.start(W[0])
    add_rest_to_rest(builder, W, vmax, amax, opts.sample_period)
