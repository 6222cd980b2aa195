"""Joint-space RRT-Connect on OMPL 2.x (nanobind bindings): bounds, motion resolution, simplification.

OMPL facts this module relies on (checked against ompl 2.0.1):

* Motions are validated by OMPL's discrete motion validator at ``fraction * max_extent`` of the state
  space (L2 distance). With ``fraction = resolution / max_extent`` consecutive checked states are at
  most ``resolution`` apart in L2, hence at most ``resolution`` [rad] apart in every joint.
* **Seeding.** ``ou.RNG.setSeed`` works only before OMPL creates its first random generator; after
  that it is ignored (with an error message). ``configure_ompl`` seeds once per process, when the
  first OMPL session is set up (OMPL itself is imported only then: a process that plans with the
  compiled planner, as a serving one does by default, never loads it), so a process that makes the
  same calls in the same order gets the same paths. A single call is not reproducible in isolation
  (every planner draws its seed from the process-wide sequence); time limits also cut the search at
  wall-clock points. This is as far as OMPL allows.
* **Leak warnings.** nanobind reports OMPL objects still alive at interpreter exit ("nanobind: leaked
  N instances"). The bindings expose no ``set_leak_warnings``, so we do not leak instead: every OMPL
  object lives in an ``RRTConnectSession`` (allocated states are owned by their Python wrappers), which
  the caller drops when the plan is done; nothing is cached across calls.
  ``tests/unit/planning`` checks a fresh interpreter's stderr for the message.
* Log output is set to errors only (OMPL logs every solve at Info level by default).
"""

from __future__ import annotations

import os
import time
from collections.abc import Callable
from dataclasses import dataclass
from types import ModuleType
from typing import TYPE_CHECKING, Literal

import numpy as np
import numpy.typing as npt
from pydantic import BaseModel, ConfigDict, Field

from gmmgrasp.collision.checker import bisection_order, interpolate
from gmmgrasp.errors import InvalidInputError

if TYPE_CHECKING:
    from ompl import base as ob
    from ompl import geometric as og

FloatArray = npt.NDArray[np.float64]

#: Seed of OMPL's process-wide generator (``GMMGRASP_OMPL_SEED`` overrides; set before the first import).
DEFAULT_OMPL_SEED = 42

_configured = False


def configure_ompl(seed: int | None = None) -> None:
    """Quiet OMPL's logs and seed its process-wide generator. Idempotent; only the first call seeds."""
    global _configured
    if _configured:
        return
    from ompl import util as ou

    ou.setLogLevel(ou.LogLevel.LOG_ERROR)
    if seed is None:
        seed = int(os.environ.get("GMMGRASP_OMPL_SEED", DEFAULT_OMPL_SEED))
    ou.RNG.setSeed(int(seed))
    _configured = True


def _ompl() -> tuple[ModuleType, ModuleType]:
    """OMPL's ``base`` and ``geometric`` modules, configured (``configure_ompl``) before first use."""
    from ompl import base, geometric

    configure_ompl()
    return base, geometric


PathStatus = Literal["direct", "exact", "timeout", "invalid_start", "invalid_goal", "verify_failed"]


class RRTConnectOptions(BaseModel):
    """Tunables of the joint-space planner."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    resolution: float = Field(
        default=0.02, gt=0.0, le=0.5, description="largest joint change between checked states, [rad]"
    )
    range: float = Field(
        default=0.0,
        ge=0.0,
        description="RRT-Connect extension length, [rad] (L2); 0: the planner's default (OMPL's: 0.2 x the "
        "joint box's diagonal; the compiled planner's: fast_rrt.DEFAULT_RANGE)",
    )
    try_direct: bool = Field(
        default=True, description="first check the straight joint-space segment; skip OMPL if free"
    )
    simplify: bool = Field(
        default=True, description="shorten the path (OMPL: reduce vertices, rope shortcut, reduce again)"
    )
    simplify_time: float = Field(
        default=0.02,
        gt=0.0,
        description="no simplification step starts after this, [s] (also capped by the time left)",
    )


@dataclass(frozen=True, eq=False)
class JointPath:
    """A planned joint-space path: ``waypoints`` ``(K, dof)`` from start to goal (straight segments).

    ``status``: ``direct`` (straight segment free), ``exact`` (RRT-Connect solved), ``timeout`` (no
    path within the time limit), ``invalid_start`` / ``invalid_goal`` (an end is in collision or out of
    bounds). ``planning_time`` and ``simplify_time`` in [s]; ``validity_checks`` counts calls to
    ``is_free``.
    """

    success: bool
    status: PathStatus
    waypoints: FloatArray
    planning_time: float
    simplify_time: float
    validity_checks: int


def straight_line_free(
    is_free: Callable[[FloatArray], bool], q_from: FloatArray, q_to: FloatArray, resolution: float
) -> tuple[bool, int]:
    """Whether every state on the segment (at most ``resolution`` apart per joint) is free; and checks."""
    free, checks = _segment_free(is_free, q_from, q_to, resolution, None)
    return bool(free), checks


def _segment_free(
    is_free: Callable[[FloatArray], bool],
    q_from: FloatArray,
    q_to: FloatArray,
    resolution: float,
    deadline: float | None,
) -> tuple[bool | None, int]:
    """``straight_line_free`` that gives up (``None``) once ``time.perf_counter()`` passes ``deadline``."""
    Q = interpolate(q_from, q_to, resolution)
    checks = 0
    for i in bisection_order(Q.shape[0]):
        if deadline is not None and checks % 16 == 15 and time.perf_counter() > deadline:
            return None, checks
        checks += 1
        if not is_free(Q[i]):
            return False, checks
    return True, checks


def plan_rrt_connect(
    lower: FloatArray,
    upper: FloatArray,
    is_free: Callable[[FloatArray], bool],
    q_start: FloatArray,
    q_goal: FloatArray,
    time_limit: float,
    options: RRTConnectOptions | None = None,
) -> JointPath:
    """Plan from ``q_start`` to ``q_goal`` in the box ``[lower, upper]`` with states ``is_free``.

    ``time_limit`` [s] bounds the search (simplification gets at most ``options.simplify_time`` more,
    and never more than the time the search left unused). Both ends must be free and within bounds.
    One try of an ``RRTConnectSession``.
    """
    return RRTConnectSession(lower, upper, is_free, q_start, q_goal, options).solve(time_limit)


class RRTConnectSession:
    """One start-goal problem whose RRT-Connect trees survive between tries.

    ``solve(t)`` searches for at most ``t`` [s]; when it fails, the next ``solve`` continues growing the
    same two trees (OMPL planners keep their data until cleared), so a caller that shares its time
    between several goals loses no work by coming back to one. The first try checks both ends and the
    straight segment (``options.try_direct``). The OMPL objects live as long as the session (drop it to
    free them; see the module docstring on leaks at exit).
    """

    def __init__(
        self,
        lower: FloatArray,
        upper: FloatArray,
        is_free: Callable[[FloatArray], bool],
        q_start: FloatArray,
        q_goal: FloatArray,
        options: RRTConnectOptions | None = None,
    ) -> None:
        self.opts = options or RRTConnectOptions()
        self.lo = np.asarray(lower, dtype=np.float64)
        self.hi = np.asarray(upper, dtype=np.float64)
        self.qs = np.asarray(q_start, dtype=np.float64)
        self.qg = np.asarray(q_goal, dtype=np.float64)
        dof = self.lo.shape[0]
        if any(a.shape != (dof,) for a in (self.hi, self.qs, self.qg)):
            raise InvalidInputError(f"bounds, start and goal must all have {dof} joints")
        self.is_free = is_free
        self.checks = 0
        self.tries = 0
        self._ss: og.SimpleSetup | None = None
        self._errors: list[BaseException] = []
        self._result: JointPath | None = None  # a final answer (solved, or an invalid end)
        self._ends_checked = False
        self._direct_pending = self.opts.try_direct

    def _counted(self, q: FloatArray) -> bool:
        self.checks += 1
        return bool(self.is_free(q))

    def solve(self, time_limit: float) -> JointPath:
        """Search for at most ``time_limit`` [s] more; a solved or invalid problem answers at once."""
        if not time_limit > 0.0:
            raise InvalidInputError(f"time_limit must be > 0 s, got {time_limit}", field="time_limit")
        if self._result is not None:
            return self._result
        t0 = time.perf_counter()
        dof = self.lo.shape[0]
        checks0 = self.checks

        def failed(status: PathStatus) -> JointPath:
            return JointPath(
                False, status, np.empty((0, dof)), time.perf_counter() - t0, 0.0, self.checks - checks0
            )

        self.tries += 1
        if not self._ends_checked:
            self._ends_checked = True
            tol = 1e-9
            qs, qg, lo, hi = self.qs, self.qg, self.lo, self.hi
            if np.any(qs < lo - tol) or np.any(qs > hi + tol) or not self._counted(qs):
                self._result = failed("invalid_start")
                return self._result
            if np.any(qg < lo - tol) or np.any(qg > hi + tol) or not self._counted(qg):
                self._result = failed("invalid_goal")
                return self._result
        if self._direct_pending:
            # the straight segment, checked while this try's time lasts (finished by the next try)
            free, n = _segment_free(self.is_free, self.qs, self.qg, self.opts.resolution, t0 + time_limit)
            self.checks += n
            self._direct_pending = free is None
            if free:
                path = np.stack([self.qs, self.qg])
                self._result = JointPath(
                    True, "direct", path, time.perf_counter() - t0, 0.0, self.checks - checks0
                )
                return self._result
        remaining = time_limit - (time.perf_counter() - t0)
        if remaining <= 0.0:
            return failed("timeout")
        waypoints, solved, simplify_time = self._solve(remaining)
        elapsed = time.perf_counter() - t0
        if not solved:
            return JointPath(False, "timeout", np.empty((0, dof)), elapsed, 0.0, self.checks - checks0)
        self._result = JointPath(
            True, "exact", waypoints, elapsed - simplify_time, simplify_time, self.checks - checks0
        )
        return self._result

    def _setup(self) -> og.SimpleSetup:
        lo, hi, opts = self.lo, self.hi, self.opts
        dof = lo.shape[0]
        base, geometric = _ompl()
        space = base.RealVectorStateSpace(dof)
        bounds = base.RealVectorBounds(dof)
        for i in range(dof):
            # OMPL rejects empty intervals; a locked joint (lo == hi) gets a hair of width
            bounds.setLow(i, float(lo[i]))
            bounds.setHigh(i, float(max(hi[i], lo[i] + 1e-9)))
        space.setBounds(bounds)
        ss = geometric.SimpleSetup(space)
        errors = self._errors

        def valid(state: ob.State) -> bool:
            self.checks += 1
            try:
                return bool(self.is_free(np.array(state[0:dof], dtype=np.float64)))
            except Exception as exc:  # an exception must not unwind through OMPL's C++ frames
                errors.append(exc)
                return False

        ss.setStateValidityChecker(valid)
        si = ss.getSpaceInformation()
        si.setStateValidityCheckingResolution(opts.resolution / space.getMaximumExtent())
        planner = geometric.RRTConnect(si)
        if opts.range > 0.0:
            planner.setRange(opts.range)
        ss.setPlanner(planner)
        # The wrappers returned by allocState own their states (freeing them by hand is a double free).
        start, goal = si.allocState(), si.allocState()
        for i in range(dof):
            start[i] = float(self.qs[i])
            goal[i] = float(self.qg[i])
        ss.setStartAndGoalStates(start, goal)
        return ss

    def _solve(self, time_limit: float) -> tuple[FloatArray, bool, float]:
        """One more OMPL solve on the session's trees; simplification as documented on the options."""
        if self._ss is None:
            self._ss = self._setup()
        ss, opts, dof = self._ss, self.opts, self.lo.shape[0]
        t_solve = time.perf_counter()
        status = ss.solve(float(time_limit))
        used = time.perf_counter() - t_solve
        if self._errors:
            raise self._errors[0]
        solved = bool(status) and ss.haveExactSolutionPath()
        simplify_time = 0.0
        path = ss.getSolutionPath() if solved else None
        if path is not None and opts.simplify:
            # OMPL's all-in-one simplify() overruns its time limit by far (it polls the limit only between
            # rounds); these three steps measured 5-15 ms on the Panda and get the path within a few
            # percent of the full simplifier's length. Rope shortcutting is deterministic.
            budget = min(opts.simplify_time, max(time_limit - used, 0.0))
            simplifier = ss.getPathSimplifier()
            t_simp = time.perf_counter()
            for step in (simplifier.reduceVertices, simplifier.ropeShortcutPath, simplifier.reduceVertices):
                if time.perf_counter() - t_simp >= budget:
                    break
                step(path)
            simplify_time = time.perf_counter() - t_simp
            if self._errors:
                raise self._errors[0]
        waypoints = np.empty((0, dof))
        if path is not None:
            waypoints = np.array(
                [path.getState(i)[0:dof] for i in range(path.getStateCount())], dtype=np.float64
            )
            waypoints[0], waypoints[-1] = (
                self.qs,
                self.qg,
            )  # exact ends (OMPL copies them; this drops float noise)
        return waypoints, solved, simplify_time
