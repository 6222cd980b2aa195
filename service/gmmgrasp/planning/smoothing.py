"""Trajectories a controller can run: shortcut the transit path, then time it with TOPP-RA.

``smooth_trajectory(waypoints, robot, free, options, keep_from=...)`` turns the planner's waypoints
(straight joint-space segments, each checked collision-free at the planner's resolution) into a
``JointTrajectory`` in three steps:

1. **Shortcutting** (``shortcut_path``) of the transit part ``waypoints[: keep_from + 1]``: pick two
   random points on the path (uniform in arc length, L2), and if the straight segment between them is
   free (``rrt.straight_line_free`` with the caller's ``free`` at ``resolution``) replace the path
   between them by it. Both new vertices lie on segments that were already free, the new segment is
   checked, so the path never shortens into collision. A shortcut must gain ``MIN_SHORTCUT_GAIN``
   (tiny corner cuts only add spline knots). Bounded by ``ShortcutOptions.max_iterations`` and
   ``time_limit``; deterministic for ``ShortcutOptions.seed``. OMPL's simplification has usually
   shortened the path already, and the extra vertices a shortcut adds can make the spline slower
   (``bench/trajectory.py``: median 5 % slower on RRT paths): when any shortcut was accepted, both
   paths are timed and the faster kept (``SmoothingReport.shortcut_used``).
2. **TOPP-RA** (``toppra`` 0.6): a cubic spline through the shortcut waypoints (chord-length
   parameter, zero end tangents, so it starts and ends at rest), timed time-optimally within every
   joint's velocity limit (``robot.velocity_limits`` x ``velocity_scale``) and acceleration limit
   (``robot.acceleration_limits`` x ``acceleration_scale``), sampled every ``spline_sample_period``.
3. **Re-checks and fallback.** The spline leaves the checked straight segments. It is re-checked
   densely with ``free`` (consecutive states at most ``resolution`` apart in every joint) and against
   the joint limits; where it fails, the midpoint of the offending segment is added as a waypoint (it
   lies on the checked segment, so the spline is pulled towards it) and it is timed again, at most
   ``MAX_REFINEMENTS`` times. The sampled points are checked as a controller interpolates them (a
   quintic per interval from positions, velocities and accelerations, every 1 ms); if a limit is
   exceeded, TOPP-RA runs once more with limits scaled down by the overshoot, and what overshoot is
   left is removed by slowing the samples down uniformly. If all that fails, the shortcut path is
   timed rest to rest (``trajectory.add_rest_to_rest``, always valid: it stays on checked segments).
   So it is, without TOPP-RA, when the transit is one straight segment (the synchronised trapezoid
   is time-optimal on a line) or when rest to rest turns out faster. ``SmoothingReport.fallback``
   says which happened.

**The final approach stays straight.** Waypoints from ``keep_from`` on (the pre-grasp and the
straight Cartesian approach to the grasp) are kept exactly and timed rest to rest along their straight
joint-space segments: shortcutting and the spline only ever see ``waypoints[: keep_from + 1]``, whose
last point ``waypoints[keep_from]`` is reached exactly, at rest, before the approach begins. The
approach segments are therefore never checked by ``free`` here (the planner checked them with its
hand-may-touch-the-target rule). ``keep_from=None`` smooths the whole path; ``keep_from=0`` smooths
nothing.

``waypoint_indices`` keeps its meaning for the kept waypoints (0, ``keep_from`` and later: the point
at which each is reached). A transit waypoint that shortcutting removed is not reached; it maps to the
nearest point of the smoothed transit in joint space (made non-decreasing), which keeps the array
monotone and ``waypoint_indices[keep_from]`` exact.

``options.method = "rest_to_rest"`` keeps the old timing (no shortcut, stop at every waypoint) for
comparison; ``options.shortcut.enabled = False`` times the unshortcut path with TOPP-RA.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Literal

import numpy as np
import numpy.typing as npt
import toppra
import toppra.algorithm
import toppra.constraint

from gmmgrasp.errors import InvalidInputError
from gmmgrasp.planning.rrt import straight_line_free
from gmmgrasp.planning.trajectory import (
    JointTrajectory,
    TimingOptions,
    TrajectoryBuilder,
    add_rest_to_rest,
    check_waypoints,
)
from gmmgrasp.robots.model import Robot

FloatArray = npt.NDArray[np.float64]
FreeFn = Callable[[FloatArray], bool]

#: Midpoints added to a spline that collides or leaves the joint limits, rounds at most.
MAX_REFINEMENTS = 6
#: TOPP-RA re-runs with limits scaled down after a quintic-check overshoot, at most; an overshoot left
#: after them is removed by slowing the sampled trajectory down uniformly (exact: see _slow_down).
MAX_RESCALES = 1
#: TOPP-RA gridpoints: at most this far apart in the path parameter (L2 arc length), [rad]; at least
#: MIN_GRID intervals.
GRID_STEP = 0.04
MIN_GRID = 50
#: A shortcut must shorten the path by at least this (L2), [rad].
MIN_SHORTCUT_GAIN = 0.01
#: Interpolation step of the quintic self-check, [s].
CHECK_PERIOD = 1e-3

_Samples = tuple[FloatArray, FloatArray, FloatArray, FloatArray]  # times, positions, velocities, accels
Fallback = Literal[
    "none", "rest_to_rest_requested", "rest_to_rest_faster", "toppra_failed", "spline_in_collision", "limits"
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
    """What ``smooth_path`` did; times in [s]. ``fallback`` is ``"none"`` when TOPP-RA timed the transit;
    ``shortcut_used``: the shortcut path was timed faster than the original one (and is returned)."""

    shortcut: ShortcutReport = ShortcutReport()
    shortcut_used: bool = False
    refinements: int = 0
    rescales: int = 0
    fallback: Fallback = "none"
    spline_checks: int = 0
    shortcut_time: float = 0.0
    toppra_time: float = 0.0
    check_time: float = 0.0
    total_time: float = 0.0


@dataclass(frozen=True, eq=False)
class SmoothingResult:
    """The trajectory, the transit waypoints the spline went through, and the report."""

    trajectory: JointTrajectory
    transit_waypoints: FloatArray = field(repr=False)
    report: SmoothingReport


def path_length(W: FloatArray) -> float:
    """Sum of the L2 lengths of the segments of ``W`` ``(K, dof)``."""
    return float(np.linalg.norm(np.diff(W, axis=0), axis=1).sum()) if W.shape[0] > 1 else 0.0


def shortcut_path(
    waypoints: FloatArray,
    free: FreeFn,
    resolution: float,
    *,
    max_iterations: int = 100,
    time_limit: float = 0.02,
    rng: np.random.Generator | int | None = 0,
    min_gain: float = MIN_SHORTCUT_GAIN,
) -> tuple[FloatArray, ShortcutReport]:
    """Random shortcuts of the polyline ``waypoints`` ``(K, dof)``; ends kept exactly.

    Every segment of the input must be free (as the planner returns it); every segment of the output
    then is: new vertices lie on input segments, new segments are checked with ``free`` at
    ``resolution``.
    """
    W = np.array(waypoints, dtype=np.float64)
    gen = rng if isinstance(rng, np.random.Generator) else np.random.default_rng(rng)
    t0 = time.perf_counter()
    before = path_length(W)
    attempts = accepted = checks = 0
    while attempts < max_iterations and time.perf_counter() - t0 < time_limit and W.shape[0] > 2:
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
        ok, n = straight_line_free(free, a, b, resolution)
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


def _spline(W: FloatArray) -> tuple[toppra.SplineInterpolator, FloatArray]:
    """Cubic spline through ``W`` at its cumulative L2 arc length, zero tangents at both ends."""
    ss = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(W, axis=0), axis=1))])
    return toppra.SplineInterpolator(ss, W, bc_type="clamped"), ss


def _dense_path(
    path: toppra.SplineInterpolator, ss: FloatArray, resolution: float
) -> tuple[FloatArray, FloatArray]:
    """Parameters and states of the spline, consecutive states at most ``resolution`` apart per joint."""
    n = max(math.ceil(float(np.max(np.abs(np.diff(path(ss), axis=0)), axis=1).sum()) / resolution), 8)
    for _ in range(8):
        s = np.linspace(0.0, ss[-1], n + 1)
        Q = np.asarray(path(s))
        step = float(np.max(np.abs(np.diff(Q, axis=0)))) if Q.shape[0] > 1 else 0.0
        if step <= resolution:
            return s, Q
        n = math.ceil(n * step / resolution * 1.1)
    return s, Q  # pragma: no cover (the spline's speed is bounded; 8 rounds always suffice)


def _first_bad_segments(
    path: toppra.SplineInterpolator,
    ss: FloatArray,
    free: FreeFn,
    robot: Robot,
    resolution: float,
) -> tuple[set[int], int]:
    """Indices of the waypoint segments on which the spline collides or leaves the limits; checks."""
    s, Q = _dense_path(path, ss, resolution)
    bad: set[int] = set()
    seg = np.clip(np.searchsorted(ss, s, side="right") - 1, 0, ss.shape[0] - 2)
    out = ~robot.within_limits(Q, tol=1e-9)
    bad.update(int(k) for k in np.unique(seg[out]))
    checks = 0
    for k in range(ss.shape[0] - 1):
        if k in bad:
            continue
        idx = np.flatnonzero(seg == k)
        for i in idx:
            checks += 1
            if not free(Q[i]):
                bad.add(k)
                break
    return bad, checks


def quintic_peaks(
    T: FloatArray, P: FloatArray, V: FloatArray, A: FloatArray, dt: float
) -> tuple[FloatArray, FloatArray]:
    """Largest |velocity| and |acceleration| per joint of the quintic interpolation of the points."""
    h = np.diff(T)[:, None, None]
    m = max(math.ceil(float(h.max()) / dt), 2)
    u = np.linspace(0.0, 1.0, m + 1)[None, :, None]
    dp = (P[1:] - P[:-1])[:, None, :]
    v0, v1 = V[:-1, None, :] * h, V[1:, None, :] * h
    a0, a1 = A[:-1, None, :] * h**2, A[1:, None, :] * h**2
    c3 = 10.0 * dp - 6.0 * v0 - 4.0 * v1 - 1.5 * a0 + 0.5 * a1
    c4 = -15.0 * dp + 8.0 * v0 + 7.0 * v1 + 1.5 * a0 - a1
    c5 = 6.0 * dp - 3.0 * v0 - 3.0 * v1 - 0.5 * a0 + 0.5 * a1
    vel = (v0 + a0 * u + 3.0 * c3 * u**2 + 4.0 * c4 * u**3 + 5.0 * c5 * u**4) / h
    acc = (a0 + 6.0 * c3 * u + 12.0 * c4 * u**2 + 20.0 * c5 * u**3) / h**2
    return np.abs(vel).max(axis=(0, 1)), np.abs(acc).max(axis=(0, 1))


def _gridpoints(ss: FloatArray) -> FloatArray:
    """TOPP-RA's grid: uniform, at most ``GRID_STEP`` apart (and at least ``MIN_GRID`` intervals), plus
    the waypoints' parameters (toppra's ``propose_gridpoints`` costs ~80 ms here; this is as fine)."""
    n = max(math.ceil(ss[-1] / GRID_STEP), MIN_GRID)
    return np.union1d(np.linspace(0.0, ss[-1], n + 1), ss)


def _toppra_samples(
    path: toppra.SplineInterpolator,
    gridpoints: FloatArray,
    vmax: FloatArray,
    amax: FloatArray,
    period: float,
) -> _Samples | None:
    """TOPP-RA from rest to rest; points every ``period`` (times, positions, velocities, accelerations)."""
    constraints = [
        toppra.constraint.JointVelocityConstraint(np.stack([-vmax, vmax], axis=1)),
        toppra.constraint.JointAccelerationConstraint(np.stack([-amax, amax], axis=1)),
    ]
    try:
        algo = toppra.algorithm.TOPPRA(
            constraints, path, gridpoints=gridpoints, parametrizer="ParametrizeConstAccel"
        )
        traj = algo.compute_trajectory(0.0, 0.0)
    except Exception:  # toppra raises plain exceptions on degenerate paths
        return None
    if traj is None or not math.isfinite(traj.duration) or traj.duration <= 0.0:
        return None
    n = max(math.ceil(traj.duration / period - 1e-9), 1)
    t = np.linspace(0.0, float(traj.duration), n + 1)
    P = np.asarray(traj(t), dtype=np.float64)
    V = np.asarray(traj(t, 1), dtype=np.float64)
    A = np.asarray(traj(t, 2), dtype=np.float64)
    V[0], V[-1] = 0.0, 0.0
    return t, P, V, A


def smooth_path(
    waypoints: FloatArray,
    robot: Robot,
    free: FreeFn,
    options: TimingOptions | None = None,
    *,
    keep_from: int | None = None,
    resolution: float = 0.02,
    time_limit: float | None = None,
) -> SmoothingResult:
    """``smooth_trajectory`` with the transit waypoints used and a report (see the module docstring).

    ``free(q)``: the collision rule of the transit (the one the planner used for it). ``resolution``
    [rad]: the planner's motion-check resolution. ``time_limit`` [s] caps the shortcutting budget.
    """
    t_start = time.perf_counter()
    opts = options or TimingOptions()
    vmax = np.asarray(robot.velocity_limits, dtype=np.float64) * opts.velocity_scale
    amax = np.asarray(robot.acceleration_limits, dtype=np.float64) * opts.acceleration_scale
    W = check_waypoints(waypoints, vmax, robot.joint_names)
    K = W.shape[0]
    kf = K - 1 if keep_from is None else int(keep_from)
    if not 0 <= kf <= K - 1:
        raise InvalidInputError(f"keep_from must be in [0, {K - 1}], got {keep_from}", field="keep_from")
    if not resolution > 0.0:
        raise InvalidInputError(f"resolution must be > 0, got {resolution}", field="resolution")
    transit, approach = W[: kf + 1], W[kf:]
    builder = TrajectoryBuilder(W.shape[1])
    builder.start(W[0])

    if opts.method == "rest_to_rest" or transit.shape[0] < 2:
        reached = [0, *add_rest_to_rest(builder, W, vmax, amax, opts.sample_period)]
        fallback: Fallback = "rest_to_rest_requested" if opts.method == "rest_to_rest" else "none"
        report = SmoothingReport(fallback=fallback, total_time=time.perf_counter() - t_start)
        return SmoothingResult(builder.trajectory(robot.joint_names, reached), transit, report)

    sc = opts.shortcut
    short, sc_report = (
        transit,
        ShortcutReport(length_before=path_length(transit), length_after=path_length(transit)),
    )
    if sc.enabled and transit.shape[0] > 2:
        budget = sc.time_limit if time_limit is None else max(min(sc.time_limit, time_limit), 0.0)
        short, sc_report = shortcut_path(
            transit, free, resolution, max_iterations=sc.max_iterations, time_limit=budget, rng=sc.seed
        )

    t_top = time.perf_counter()
    candidates = [short] if sc_report.accepted == 0 else [short, transit]
    best: tuple[float, FloatArray, _Samples | None, int, int, Fallback, int] | None = None
    checks = 0
    check_time = 0.0
    for index, cand in enumerate(candidates):
        if cand.shape[0] == 2:  # one straight segment: the synchronised trapezoid is time-optimal on it
            timed, refinements, rescales, fallback = None, 0, 0, "rest_to_rest_faster"
            used = cand
        else:
            used, timed, refinements, rescales, n, fallback, dt = _time_transit(
                cand, robot, free, vmax, amax, resolution, opts.spline_sample_period
            )
            checks += n
            check_time += dt
        rest = _rest_to_rest_duration(used, vmax, amax)
        if timed is not None and rest <= float(timed[0][-1]):
            timed, fallback = None, "rest_to_rest_faster"  # e.g. nearly one straight segment
        duration = rest if timed is None else float(timed[0][-1])
        if best is None or duration < best[0]:
            best = (duration, used, timed, refinements, rescales, fallback, index)
    assert best is not None
    _, short, timed, refinements, rescales, fallback, best_index = best
    toppra_time = time.perf_counter() - t_top - check_time
    if timed is None:
        add_rest_to_rest(builder, short, vmax, amax, opts.sample_period)
    else:
        t, P, V, A = timed
        P[0], P[-1] = short[0], short[-1]  # exact ends (the spline interpolates them up to rounding)
        builder.add(t, P, V, A, dwell=False)
    transit_end = builder.count - 1
    transit_points = np.concatenate(builder.positions)
    reached_transit = _nearest_indices(transit_points, transit[1:-1])
    reached = [
        0,
        *reached_transit,
        transit_end,
        *add_rest_to_rest(builder, approach, vmax, amax, opts.sample_period),
    ]
    report = SmoothingReport(
        shortcut=sc_report,
        shortcut_used=sc_report.accepted > 0 and best_index == 0,
        refinements=refinements,
        rescales=rescales,
        fallback=fallback,
        spline_checks=checks,
        shortcut_time=sc_report.time,
        toppra_time=toppra_time,
        check_time=check_time,
        total_time=time.perf_counter() - t_start,
    )
    return SmoothingResult(builder.trajectory(robot.joint_names, reached), short, report)


def _rest_to_rest_duration(W: FloatArray, vmax: FloatArray, amax: FloatArray) -> float:
    """Duration of the rest-to-rest timing of the polyline ``W`` (dwells included)."""
    b = TrajectoryBuilder(W.shape[1])
    b.start(W[0])
    add_rest_to_rest(b, W, vmax, amax, 1.0)
    return b.t_end


def _nearest_indices(points: FloatArray, targets: FloatArray) -> list[int]:
    """For each target, the index of the nearest point, made non-decreasing."""
    if targets.shape[0] == 0:
        return []
    d = np.linalg.norm(points[None, :, :] - targets[:, None, :], axis=2)
    return [int(i) for i in np.maximum.accumulate(np.argmin(d, axis=1))]


def _time_transit(
    W: FloatArray,
    robot: Robot,
    free: FreeFn,
    vmax: FloatArray,
    amax: FloatArray,
    resolution: float,
    period: float,
) -> tuple[FloatArray, _Samples | None, int, int, int, Fallback, float]:
    """Spline + TOPP-RA + re-checks for ``W``: the waypoints used (``W`` plus midpoints), the samples or
    ``None`` (and why) when the fallback must be used, refinements, rescales, checks, check time [s]."""
    checks = 0
    check_time = 0.0
    for refinement in range(MAX_REFINEMENTS + 1):
        path, ss = _spline(W)
        t_chk = time.perf_counter()
        bad, n = _first_bad_segments(path, ss, free, robot, resolution)
        check_time += time.perf_counter() - t_chk
        checks += n
        if not bad:
            break
        if refinement == MAX_REFINEMENTS:
            return W, None, refinement, 0, checks, "spline_in_collision", check_time
        mids = [(k, 0.5 * (W[k] + W[k + 1])) for k in sorted(bad)]
        for k, q in reversed(mids):
            W = np.insert(W, k + 1, q, axis=0)
    gridpoints = _gridpoints(ss)
    # TOPP-RA enforces the limits at its gridpoints and the acceleration jumps between them; the
    # quintic a controller runs through the points may overshoot (by up to ~25 % at 10 ms): rescale
    scale_v, scale_a = 1.0, 1.0
    for rescale in range(MAX_RESCALES + 1):
        samples = _toppra_samples(path, gridpoints, vmax * scale_v, amax * scale_a, period)
        if samples is None:
            return W, None, refinement, rescale, checks, "toppra_failed", check_time
        t, P, V, A = samples
        peak_v, peak_a = quintic_peaks(t, P, V, A, CHECK_PERIOD)
        over_v, over_a = float(np.max(peak_v / vmax)), float(np.max(peak_a / amax))
        if over_v <= 1.0 and over_a <= 1.0:
            return W, samples, refinement, rescale, checks, "none", check_time
        if rescale == MAX_RESCALES:
            return (
                W,
                _slow_down(samples, max(over_v, math.sqrt(over_a))),
                refinement,
                rescale,
                checks,
                "none",
                check_time,
            )
        scale_v *= min(0.998 / over_v, 1.0)
        scale_a *= min(0.99 / over_a, 1.0)
    raise AssertionError("unreachable")  # pragma: no cover


def _slow_down(samples: _Samples, factor: float) -> _Samples:
    """The same motion ``factor`` (>= 1) times slower: times x factor, velocities / factor, accelerations
    / factor^2. The quintic through the points slows down identically, so its peaks scale the same."""
    t, P, V, A = samples
    k = factor * (1.0 + 1e-9)
    return t * k, P, V / k, A / (k * k)


def smooth_trajectory(
    waypoints: FloatArray,
    robot: Robot,
    free: FreeFn,
    options: TimingOptions | None = None,
    *,
    keep_from: int | None = None,
    resolution: float = 0.02,
    time_limit: float | None = None,
) -> JointTrajectory:
    """Shortcut the transit ``waypoints[: keep_from + 1]`` and time it with TOPP-RA; the rest (the
    final approach) stays exactly on its straight segments, timed rest to rest. See the module doc."""
    return smooth_path(
        waypoints, robot, free, options, keep_from=keep_from, resolution=resolution, time_limit=time_limit
    ).trajectory
