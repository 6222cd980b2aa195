"""Motion to any goal: joint, pose or TSR goal -> goal configurations -> a path to any of them -> trajectory.

``plan_motion`` is MoveIt's ``MotionPlanRequest`` with one goal constraint, domain-pure (numpy and domain
types in and out). The goal is one of

* ``JointGoal``: a configuration (MoveIt joint constraints). A goal outside the joint limits by at most
  ``tolerance`` [rad] is moved onto them; further out it is ``goal_out_of_limits``.
* ``PoseGoal``: a TCP pose in the base frame with position [m] and orientation [rad] tolerances (MoveIt
  position and orientation constraints, a ball and an angle). Its goal configurations are IK solutions
  (``kinematics.ArmKinematics.ik_batch``, the first seeded from the start, the rest from random seeds,
  each with the solver's restarts) within those tolerances.
* ``TSRGoal``: a TSR set (Berenson; TSRs in the frame ``T_base_object``): poses drawn uniformly from the
  set, each solved by IK seeded from the start.

Every goal configuration is collision-checked; the distinct free ones nearest the start (at most
``max_goals``) are the goal set, and the joint-space search goes to **any** of them (``_joint_path``).
Pose and TSR goals draw ``goal_samples`` IK problems per round, for up to ``goal_rounds`` rounds while no
free goal configuration has been found (a pose goal stops after a round without any IK solution).

**The held object rule.** ``target`` is an optional object the hand may touch (a part being held or about
to be grasped, e.g. the can between the fingers of MotionBenchMaker's goals), checked with
``CollisionChecker(..., allow_hand_target_contact=True)`` over the *whole* motion: the hand's geometries
(``RobotGeometry.hand``) are not tested against it, every other link is. That is MoveIt's allowed
collision matrix with hand-vs-object entries allowed; the object does not move with the hand (there are
no attached objects here). ``scene`` must not contain it.

**Padding, time, reasons** as in ``planning.pipeline``: checks use ``collision.padding`` (default 1 cm); a
start, or a goal set, that is free only without it makes the whole problem be planned without it
(``statistics.padding`` says which). ``time_budget`` [s] bounds the call from ``received_at`` (queue wait
included). Failures are results: ``invalid_start``, ``start_in_collision``, ``goal_out_of_limits``,
``ik_failed`` (no IK solution for the pose or any TSR sample), ``goal_in_collision`` (every goal
configuration collides), ``planning_timeout`` (RRT-Connect found no path in time),
``time_budget_exceeded`` (the budget ended before any goal was planned to). Bad input (shapes, NaN, bad
scene, over a limit) raises ``InvalidInputError`` / ``LimitExceededError``.

**Seams** (one call site each, so faster implementations swap in without touching the rest):
``_joint_path`` is the joint-space search (the compiled multi-goal RRT-Connect; OMPL on request);
``_timed`` turns the waypoints into a trajectory (``smoothing.finish_trajectory``).
"""

from __future__ import annotations

import dataclasses
import threading
import time
from dataclasses import dataclass, field
from typing import Literal

import numpy as np
import numpy.typing as npt
from pydantic import BaseModel, ConfigDict, Field

from gmmgrasp.collision.checker import CollisionChecker, CollisionOptions
from gmmgrasp.collision.scene import Obstacle, Scene
from gmmgrasp.errors import InvalidInputError
from gmmgrasp.grasps import TSRSet
from gmmgrasp.kinematics import ArmKinematics, IKOptions, kinematics_for
from gmmgrasp.planning.clock import CallClock as _Clock
from gmmgrasp.planning.fast_rrt import FINE_CHECK_BELOW, FINE_RESOLUTION, plan_with_margin_ladder
from gmmgrasp.planning.rrt import JointPath, RRTConnectOptions, RRTConnectSession
from gmmgrasp.planning.smoothing import finish_trajectory
from gmmgrasp.planning.trajectory import JointTrajectory, TimingOptions
from gmmgrasp.robots.model import Robot
from gmmgrasp.se3 import as_float_array, validate_transforms

FloatArray = npt.NDArray[np.float64]

MotionFailure = Literal[
    "invalid_start",
    "start_in_collision",
    "goal_out_of_limits",
    "ik_failed",
    "goal_in_collision",
    "planning_timeout",
    "time_budget_exceeded",
]


# ----------------------------------------------------------------------------------- goals


@dataclass(frozen=True, eq=False)
class JointGoal:
    """A goal configuration ``q`` ``(dof,)`` [rad] or [m], ``robot.joint_names`` order.

    ``tolerance`` [rad]: how far outside the joint limits the goal may lie and still be accepted (it is
    then moved onto them; MoveIt's joint constraint tolerance). The path ends exactly at the result.
    """

    q: FloatArray
    tolerance: float = 0.0


@dataclass(frozen=True, eq=False)
class PoseGoal:
    """A TCP pose ``T_base_tcp`` (4, 4) [m] in the base frame, reached within ``position_tolerance`` [m]
    (distance of the TCP origins) and ``orientation_tolerance`` [rad] (angle of the relative rotation)."""

    T_base_tcp: FloatArray
    position_tolerance: float = 1e-3
    orientation_tolerance: float = 1e-2


@dataclass(frozen=True, eq=False)
class TSRGoal:
    """Any TCP pose inside the TSR set, whose TSRs are in the frame ``T_base_object`` (4, 4) (default: the
    base frame). Reached within the IK tolerances of ``MotionOptions.ik``."""

    tsr_set: TSRSet
    T_base_object: FloatArray = field(default_factory=lambda: np.eye(4))


MotionGoal = JointGoal | PoseGoal | TSRGoal


# ----------------------------------------------------------------------------------- options and results


def _motion_ik() -> IKOptions:
    return IKOptions.planning(max_restarts=4, max_total_iterations=400)


def _motion_collision() -> CollisionOptions:
    return CollisionOptions(padding=0.01)


class MotionOptions(BaseModel):
    """Tunables of ``plan_motion`` (defaults in SI units)."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    time_budget: float = Field(default=2.0, gt=0.0, le=60.0, description="whole call, [s]")
    seed: int | None = Field(default=0, ge=0, description="IK seeds, restarts and TSR samples; None: fresh")
    goal_samples: int = Field(
        default=16, ge=1, le=256, description="pose and TSR goals: IK problems per goal-sampling round"
    )
    goal_rounds: int = Field(
        default=4, ge=1, le=100, description="goal-sampling rounds at most, while no goal is free"
    )
    max_goals: int = Field(
        default=4, ge=1, le=64, description="free goal configurations searched for at once, nearest first"
    )
    distinct_goal_distance: float = Field(
        default=0.01, gt=0.0, description="goal configurations closer than this in every joint are one, [rad]"
    )
    ik_chunk: int = Field(default=8, ge=1, le=256, description="IK problems per batched call")
    ik: IKOptions = Field(
        default_factory=_motion_ik, description="IK budget (a pose goal's tolerances replace its own)"
    )
    planning_time_per_goal: float = Field(
        default=0.05, gt=0.0, description="each goal's RRT-Connect time in the first round, [s]"
    )
    max_planning_time_per_goal: float = Field(
        default=1.0, gt=0.0, description="largest per-goal time of one round (rounds double it), [s]"
    )
    time_reserve: float = Field(
        default=0.002, ge=0.0, description="time kept back from RRT-Connect for the trajectory, [s]"
    )
    rrt: RRTConnectOptions = RRTConnectOptions()
    planner: Literal["compiled", "ompl"] = Field(
        default="compiled",
        description="joint-space search: compiled multi-goal RRT-Connect (planning.fast_rrt) or OMPL's",
    )
    collision: CollisionOptions = Field(default_factory=_motion_collision)
    timing: TimingOptions = TimingOptions()


@dataclass
class MotionStatistics:
    """What the call did. Times in [s]: from the call's start (``time_to_first_goal``) or durations.

    ``goal_candidates``: distinct goal configurations found (1 for a joint goal, IK solutions for pose and
    TSR goals), ``goals_in_collision`` of them collide, ``goals`` free ones the search went to.
    ``queue_time``: from ``received_at`` to the call's start.
    """

    goal_rounds: int = 0
    ik_calls: int = 0
    ik_solutions: int = 0
    goal_candidates: int = 0
    goals_in_collision: int = 0
    goals: int = 0
    collision_checks: int = 0
    time_to_first_goal: float | None = None
    ik_time: float = 0.0
    planning_time: float = 0.0
    total_time: float = 0.0
    queue_time: float = 0.0
    budget_exhausted: bool = False
    path_status: str | None = None
    padding: float = 0.0


@dataclass(frozen=True, eq=False)
class MotionResult:
    """Outcome of ``plan_motion``; on failure ``reason`` says why and the path fields are ``None``.

    ``goal_q``: the goal configuration reached (one of ``goals`` ``(k, dof)``, the goal set searched for);
    ``waypoints`` ``(K, dof)``: the straight joint-space segments the trajectory follows, start first.
    """

    success: bool
    reason: MotionFailure | None
    message: str
    statistics: MotionStatistics
    goal_q: FloatArray | None = field(default=None, repr=False)
    goals: FloatArray | None = field(default=None, repr=False)
    waypoints: FloatArray | None = field(default=None, repr=False)
    trajectory: JointTrajectory | None = field(default=None, repr=False)


class _Done(Exception):  # noqa: N818  # control flow, not an error
    def __init__(self, result: MotionResult) -> None:
        self.result = result


# ----------------------------------------------------------------------------------- the seams


def _joint_path(
    checker: CollisionChecker,
    lower: FloatArray,
    upper: FloatArray,
    q_start: FloatArray,
    goals: FloatArray,
    time_limit: float,
    options: MotionOptions,
    cancel: threading.Event | None = None,
) -> tuple[JointPath, float]:
    """A collision-free joint-space path from ``q_start`` to **any** row of ``goals`` ``(k, dof)``, and
    the robot-obstacle margin it keeps [m].

    The seam of the joint-space search; its contract, for any implementation:

    * states are free iff ``not checker.in_collision(q)`` under the checker's current rule and padding
      (the caller has set both), or, when the padding closes every path, free without padding (the
      margin answered is then 0); ``lower``/``upper`` ``(dof,)`` bound every state;
    * ``q_start`` and every goal are free and within bounds (checked by the caller), goals nearest first;
    * motions are checked at most ``options.rrt.resolution`` [rad] apart in every joint;
    * returns within ``time_limit`` [s] (plus one simplification step); on success ``waypoints[0]`` is
      ``q_start`` and ``waypoints[-1]`` exactly one of the goals; ``status`` is ``direct`` / ``exact``,
      else ``timeout``.

    ``options.planner = "compiled"`` (default): ``fast_rrt.plan_with_margin_ladder``, compiled
    RRT-Connect with one goal tree rooted at every goal, the padded and a 1 mm margin search alternating
    (seeded from ``options.seed``). ``"ompl"``: ``_ompl_path`` (padded only).
    """
    if options.planner == "compiled":
        seed = options.seed if options.seed is not None else int(np.random.default_rng().integers(1, 2**62))
        return plan_with_margin_ladder(
            checker,
            q_start,
            goals,
            time_limit,
            lower=lower,
            upper=upper,
            options=options.rrt,
            seed=seed + 1,
            cancel=cancel,
        )
    return _ompl_path(checker, lower, upper, q_start, goals, time_limit, options), checker.options.padding


def _ompl_path(
    checker: CollisionChecker,
    lower: FloatArray,
    upper: FloatArray,
    q_start: FloatArray,
    goals: FloatArray,
    time_limit: float,
    options: MotionOptions,
) -> JointPath:
    """``_joint_path`` on OMPL: one ``RRTConnectSession`` per goal (straight segment first), the time
    shared round-robin: round ``r`` gives each goal ``planning_time_per_goal * 2**r`` [s] (at most
    ``max_planning_time_per_goal``), its trees growing on from the last round."""
    t0 = time.perf_counter()
    deadline = t0 + time_limit

    def free(q: FloatArray) -> bool:
        return not checker.in_collision(q)

    sessions = [RRTConnectSession(lower, upper, free, q_start, g, options.rrt) for g in goals]
    checks, planning, simplify = 0, 0.0, 0.0
    slice_ = options.planning_time_per_goal
    while sessions and time.perf_counter() < deadline:
        for session in list(sessions):
            left = deadline - time.perf_counter()
            if left <= 0.0:
                break
            path = session.solve(min(slice_, left))
            checks += path.validity_checks
            planning += path.planning_time
            simplify += path.simplify_time
            if path.success:
                return dataclasses.replace(
                    path, planning_time=planning, simplify_time=simplify, validity_checks=checks
                )
            if path.status != "timeout":  # an end in collision (cannot happen after the checks)
                sessions.remove(session)
        slice_ = min(2.0 * slice_, options.max_planning_time_per_goal)
    return JointPath(False, "timeout", np.empty((0, q_start.shape[0])), planning, simplify, checks)


def _timed(
    robot: Robot,
    waypoints: FloatArray,
    checker: CollisionChecker,
    deadline: float,
    options: MotionOptions,
) -> JointTrajectory:
    """The trajectory through ``waypoints`` ``(K, dof)`` (the one call site of the timing):
    ``smoothing.finish_trajectory``, a TOPP-RA-timed spline within the robot's velocity and
    acceleration limits, re-checked with ``checker`` (the path's margin or less), rest to rest per
    straight segment when ``deadline`` comes first. The held object's rule: the hand may touch it."""
    fine = checker.options.padding < FINE_CHECK_BELOW
    trajectory, _ = finish_trajectory(
        waypoints,
        robot,
        checker,
        keep_from=None,
        resolution=FINE_RESOLUTION if fine else options.rrt.resolution,
        deadline=deadline,
        options=options.timing,
        hand_target_contact=True,
    )
    return trajectory


# ----------------------------------------------------------------------------------- plan_motion


def plan_motion(
    robot: Robot,
    start: object,
    goal: MotionGoal,
    scene: Scene,
    options: MotionOptions | None = None,
    *,
    target: Obstacle | None = None,
    received_at: float | None = None,
    cancel: threading.Event | None = None,
) -> MotionResult:
    """Plan a collision-free joint trajectory from ``start`` ``(dof,)`` to ``goal`` (module docstring).

    ``target``: the held object, which the hand (only) may touch; not part of ``scene``.
    ``received_at``: ``time.perf_counter()`` when the request arrived; the budget counts from there.
    ``cancel``: once set, the call ends at its next clock check as if the budget were spent.
    """
    opts = options or MotionOptions()
    clock = _Clock(opts.time_budget, received_at, cancel)
    q0 = _configuration(robot, start, "start")
    goal = _checked_goal(robot, goal)
    search = _MotionSearch(robot, scene, target, opts, clock)
    try:
        return search.run(q0, goal)
    except _Done as done:
        return done.result


def _configuration(robot: Robot, q: object, name: str) -> FloatArray:
    arr = as_float_array(q, (robot.dof,), name)
    if arr.shape[0] != 1:
        raise InvalidInputError(f"{name}: expected {robot.dof} joint positions", field=name)
    return arr[0].copy()


def _positive(value: float, name: str) -> None:
    if not (np.isfinite(value) and value > 0.0):
        raise InvalidInputError(f"{name} must be finite and > 0, got {value}", field=name)


def _checked_goal(robot: Robot, goal: MotionGoal) -> MotionGoal:
    """``goal`` with its arrays validated (shapes, finite, rigid transforms); raises ``InvalidInputError``."""
    if isinstance(goal, JointGoal):
        if not (np.isfinite(goal.tolerance) and goal.tolerance >= 0.0):
            raise InvalidInputError(f"goal tolerance must be >= 0, got {goal.tolerance}", field="tolerance")
        return JointGoal(_configuration(robot, goal.q, "goal"), float(goal.tolerance))
    if isinstance(goal, PoseGoal):
        _positive(goal.position_tolerance, "position_tolerance")
        _positive(goal.orientation_tolerance, "orientation_tolerance")
        T = validate_transforms(goal.T_base_tcp, "T_base_tcp")
        if T.shape[0] != 1:
            raise InvalidInputError("T_base_tcp must be a single (4, 4) pose", field="T_base_tcp")
        return PoseGoal(T[0], float(goal.position_tolerance), float(goal.orientation_tolerance))
    if isinstance(goal, TSRGoal):
        T = validate_transforms(goal.T_base_object, "T_base_object")
        if T.shape[0] != 1:
            raise InvalidInputError("T_base_object must be a single (4, 4) pose", field="T_base_object")
        return TSRGoal(goal.tsr_set, T[0])
    raise InvalidInputError(f"unsupported goal type {type(goal).__name__}", field="goal")


class _MotionSearch:
    """One ``plan_motion`` call's state: checker, kinematics, counters."""

    def __init__(
        self, robot: Robot, scene: Scene, target: Obstacle | None, opts: MotionOptions, clock: _Clock
    ) -> None:
        self.robot, self.scene, self.target, self.opts, self.clock = robot, scene, target, opts, clock
        self.st = MotionStatistics(queue_time=clock.queued)
        self.kin: ArmKinematics = kinematics_for(robot)
        self.rng = np.random.default_rng(opts.seed)
        self.checkers: list[CollisionChecker] = []
        self.exact: CollisionChecker | None = None
        #: every distinct goal configuration found, free or not
        self.candidates: FloatArray = np.empty((0, robot.dof))

    # ------------------------------------------------------------------------------ results

    def result(self, reason: MotionFailure | None, message: str, **fields: object) -> MotionResult:
        self.st.collision_checks = sum(c.n_checks for c in self.checkers)
        self.st.total_time = self.clock.now()
        stats = dataclasses.replace(self.st)
        return MotionResult(
            success=reason is None,
            reason=reason,
            message=message,
            statistics=stats,
            **fields,  # type: ignore[arg-type]  # the path fields, by name
        )

    def check_time(self, what: str) -> None:
        if self.clock.left() <= 0.0:
            self.st.budget_exhausted = True
            raise _Done(
                self.result(
                    "time_budget_exceeded",
                    f"time budget of {self.opts.time_budget:g} s spent {what}"
                    + (f" ({self.st.queue_time:.3f} s queued)" if self.st.queue_time > 0.001 else ""),
                )
            )

    def checker(self, padding: float) -> CollisionChecker:
        coll = self.opts.collision
        if padding != coll.padding:
            update = {"padding": padding, "self_padding": min(coll.self_padding, padding)}
            coll = coll.model_copy(update=update)
        checker = CollisionChecker(
            self.robot, self.scene, target=self.target, allow_hand_target_contact=True, options=coll
        )
        self.checkers.append(checker)
        return checker

    def contact_names(self, checker: CollisionChecker, q: FloatArray) -> str:
        return ", ".join(sorted({n for p in checker.contacts(q) for n in (p.first, p.second)}))

    # ------------------------------------------------------------------------------ the search

    def run(self, q0: FloatArray, goal: MotionGoal) -> MotionResult:
        robot, opts, st = self.robot, self.opts, self.st
        if not robot.within_limits(q0[None])[0]:
            bad = [robot.joint_names[i] for i in np.flatnonzero((q0 < robot.lower) | (q0 > robot.upper))]
            return self.result(
                "invalid_start", f"start configuration outside the joint limits: {', '.join(bad)}"
            )
        checker = self.checker(opts.collision.padding)
        if checker.in_collision(q0):
            exact = self.exact_checker()
            if exact.in_collision(q0):
                return self.result(
                    "start_in_collision",
                    f"start configuration in collision: {self.contact_names(exact, q0)}",
                )
            checker = exact  # free, but inside the margin: plan without padding
        free, checker = self.goal_set(goal, q0, checker)
        st.goals_in_collision = int(self.candidates.shape[0] - free.shape[0])
        if not free.shape[0]:
            return self.no_goal(goal)
        nearest_first = np.argsort(np.linalg.norm(free - q0, axis=1), kind="stable")
        goals = np.asarray(free[nearest_first[: opts.max_goals]])
        st.goals = int(goals.shape[0])
        st.padding = checker.options.padding
        self.check_time("before planning")
        limit = self.clock.left() - opts.time_reserve
        if limit <= 0.0:
            st.budget_exhausted = True
            return self.result("time_budget_exceeded", "no time left for RRT-Connect", goals=goals)
        path, st.padding = _joint_path(
            checker, robot.lower, robot.upper, q0, goals, limit, opts, self.clock.cancel
        )
        st.planning_time += path.planning_time + path.simplify_time
        if not path.success:
            st.budget_exhausted = self.clock.left() <= opts.time_reserve
            to = (
                "the goal configuration"
                if goals.shape[0] == 1
                else f"any of the {goals.shape[0]} goal configurations"
            )
            return self.result(
                "planning_timeout",
                f"RRT-Connect found no path to {to} within {st.planning_time:.3f} s",
                goals=goals,
            )
        st.path_status = path.status
        k = int(np.argmin(np.abs(goals - path.waypoints[-1]).max(axis=1)))
        smooth_checker = checker if st.padding >= checker.options.padding else self.exact_checker()
        trajectory = _timed(
            robot, path.waypoints, smooth_checker, time.perf_counter() + self.clock.left(), opts
        )
        return self.result(
            None,
            f"planned to goal configuration {k + 1} of {goals.shape[0]}, {path.status} path, "
            f"{trajectory.duration:.2f} s long",
            goal_q=goals[k].copy(),
            goals=goals,
            waypoints=path.waypoints,
            trajectory=trajectory,
        )

    def exact_checker(self) -> CollisionChecker:
        """The checker without padding (made once, when a start or goal needs it)."""
        if self.exact is None:
            self.exact = self.checker(0.0)
        return self.exact

    # ------------------------------------------------------------------------------ goals

    def goal_set(
        self, goal: MotionGoal, q0: FloatArray, checker: CollisionChecker
    ) -> tuple[FloatArray, CollisionChecker]:
        """Every free goal configuration found ``(m, dof)`` and the checker they are free under.

        Free with ``checker`` (padded unless the start forced it off) if any is; else free without
        padding (the whole problem is then planned without it). ``self.candidates`` holds every distinct
        goal configuration found, free or not.
        """
        robot = self.robot
        if isinstance(goal, JointGoal):
            lo, hi = robot.lower - goal.tolerance, robot.upper + goal.tolerance
            out = (goal.q < lo - 1e-9) | (goal.q > hi + 1e-9)
            if np.any(out):
                bad = [
                    f"{robot.joint_names[i]} = {goal.q[i]:.4f} not in [{robot.lower[i]:.4f}, "
                    f"{robot.upper[i]:.4f}]"
                    for i in np.flatnonzero(out)
                ]
                raise _Done(
                    self.result("goal_out_of_limits", f"goal outside the joint limits: {'; '.join(bad)}")
                )
            self.candidates = np.clip(goal.q, robot.lower, robot.upper)[None]
            self.st.goal_candidates = 1
            return self.free_goals(self.candidates, checker)
        free = np.empty((0, robot.dof))
        for rnd in range(self.opts.goal_rounds):
            self.check_time("sampling goal configurations")
            found = self.solve_round(goal, q0, rnd)
            self.st.goal_rounds += 1
            new = self.distinct(found)
            self.candidates = np.concatenate([self.candidates, new])
            self.st.goal_candidates = int(self.candidates.shape[0])
            if new.shape[0]:
                free, checker = self.free_goals(self.candidates, checker)
            if free.shape[0] or (isinstance(goal, PoseGoal) and found.shape[0] == 0):
                break  # a pose that no IK problem of a round solved is out of reach
        return free, checker

    def free_goals(self, Q: FloatArray, checker: CollisionChecker) -> tuple[FloatArray, CollisionChecker]:
        """The rows of ``Q`` free under ``checker``, or (none free, padded) without padding."""
        free = Q[~checker.in_collision_batch(Q)]
        if not free.shape[0] and checker.options.padding > 0.0:
            exact = self.exact_checker()
            free_exact = Q[~exact.in_collision_batch(Q)]
            if free_exact.shape[0]:
                return free_exact, exact
        if free.shape[0] and self.st.time_to_first_goal is None:
            self.st.time_to_first_goal = self.clock.now()
        return free, checker

    def solve_round(self, goal: PoseGoal | TSRGoal, q0: FloatArray, rnd: int) -> FloatArray:
        """One round of IK problems; the solutions ``(m, dof)``."""
        opts, robot = self.opts, self.robot
        n = opts.goal_samples
        if isinstance(goal, PoseGoal):
            T = np.broadcast_to(goal.T_base_tcp, (n, 4, 4)).copy()
            seeds = robot.random_configurations(n, self.rng)
            if rnd == 0:
                seeds[0] = q0  # the solution nearest the start first, then other branches
            ik = opts.ik.model_copy(
                update={
                    "position_tolerance": goal.position_tolerance,
                    "orientation_tolerance": goal.orientation_tolerance,
                }
            )
        else:
            T, _ = goal.tsr_set.sample(n, self.rng, goal.T_base_object)
            seeds = np.tile(q0, (n, 1))
            ik = opts.ik
        solutions = []
        for c0 in range(0, n, opts.ik_chunk):
            if c0:
                self.check_time("sampling goal configurations")
            chunk = slice(c0, min(c0 + opts.ik_chunk, n))
            t = time.perf_counter()
            r = self.kin.ik_batch(T[chunk], seeds=seeds[chunk], options=ik, rng=self.rng)
            self.st.ik_time += time.perf_counter() - t
            self.st.ik_calls += int(r.success.shape[0])
            self.st.ik_solutions += int(r.success.sum())
            solutions.append(r.q[r.success])
        return np.concatenate(solutions)

    def distinct(self, Q: FloatArray) -> FloatArray:
        """Rows of ``Q`` farther than ``distinct_goal_distance`` (in some joint) from every known goal."""
        tol = self.opts.distinct_goal_distance
        keep = list(self.candidates)
        n_known = len(keep)
        for q in Q:
            if not any(np.abs(k - q).max() < tol for k in keep):
                keep.append(q)
        return np.array(keep[n_known:]).reshape(-1, self.robot.dof)

    def no_goal(self, goal: MotionGoal) -> MotionResult:
        st = self.st
        if st.goal_candidates == 0:
            what = "the goal pose" if isinstance(goal, PoseGoal) else "any pose drawn from the TSR set"
            return self.result(
                "ik_failed",
                f"no IK solution for {what} ({st.ik_calls} IK problems, {st.goal_rounds} sampling rounds)",
            )
        if isinstance(goal, JointGoal):
            checker = self.exact_checker()
            q = self.candidates[0]
            return self.result(
                "goal_in_collision", f"goal configuration in collision: {self.contact_names(checker, q)}"
            )
        return self.result(
            "goal_in_collision",
            f"every one of the {st.goal_candidates} goal configurations found by IK collides",
        )
