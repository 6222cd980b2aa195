"""The grasp-plan pipeline: grasps -> IK -> collision-free goal -> pre-grasp and approach -> RRT-Connect.

``plan_grasp`` is domain-pure (numpy and domain types in and out, no HTTP or Zenoh types). It searches
while its time budget lasts, in rounds; each candidate grasp goes through the stages of ``Stage`` in
order, and the first that passes them all returns the plan:

1. **Grasps** (``Stage.PRECHECK`` onwards). Round ``r`` draws ``n_grasps * round_growth**r`` candidates
   (at most ``max_round_grasps``) from the object's TSR set, a fresh draw each round. ``gmm`` (default)
   orders them by calibrated reachability and skips those the table gives probability 0; a
   ``uniform_share`` of every round is drawn uniformly instead and tried whatever the table says
   (wherever the TCP lies within the arm's reach ball, also outside the table's voxels), so a false
   zero in the table costs time, never the grasp. ``uniform``: draw order, every grasp tried.
2. **Wrist pre-check** (``Stage.PRECHECK``, ``gripper_precheck``): the body rigid with the TCP (Panda:
   link 7, hand, fingers) is placed free-floating at the grasp (hand may touch the target) and at the
   pre-grasp offsets (target is an obstacle); a grasp whose wrist collides at the grasp, or at every
   offset, cannot have a free IK solution and is dropped before IK (``GripperChecker``, ~15 us a pose).
3. **IK** (``Stage.IK``), in chunks of ``ik_chunk`` grasps (one compiled batch call per chunk), seeded
   from the start configuration, with the solver's random restarts.
4. **Goal check** (``Stage.GOAL``). A solution that collides (robot vs scene, self, and arm links vs the
   target; the hand may touch the target) is re-solved from ``goal_retries`` random seeds.
5. **Pre-grasp and approach** (``Stage.APPROACH``, ``pregrasp_offset > 0``): the pre-grasp is the grasp
   moved back along the TCP's -z (``tcp``: the approach axis points from the palm into the object) or,
   failing that, straight up the base frame's +z (``vertical``: the hand comes down onto the grasp, as
   into a cage over its front bar). The offset is ``pregrasp_offset`` [m], halved while it is blocked,
   down to ``min_pregrasp_offset``. Its IK is seeded from the goal; the approach is the straight
   joint-space segment pre-grasp -> goal; its TCP must stay within ``approach_tolerance`` [m] of the
   Cartesian line and ``approach_angle_tolerance`` [rad] of the grasp orientation, else it is rebuilt
   from IK every ``approach_step`` [m] along the line. A ``tcp`` approach is checked with the hand allowed
   to touch the target (the fingers slide onto it along their length, never deeper than at the grasp);
   a ``vertical`` one with the target a full obstacle (``vertical_padding`` at ``vertical_resolution``),
   since moving across the fingers could otherwise pass through it.
6. **RRT-Connect** (``Stage.PATH``) from the start to the pre-grasp with the target as a full obstacle
   (straight segment first, ``rrt.try_direct``). A goal's first try gets ``planning_time_per_goal`` [s];
   a goal that passed every check but found no path joins a pool of at most ``goal_pool`` goals, and
   after every round each pooled goal is tried again with twice its last limit (at most
   ``max_planning_time_per_goal``), its RRT-Connect trees growing on from where the last try stopped:
   narrow passages get time, easy goals are not starved, and no search is thrown away. With the
   default ``planner="compiled"`` (``planning.fast_rrt.MarginLadder``) every goal of one target rule
   is a root of ONE goal tree, facing one start tree: each try grows both, and a path to any pooled
   goal ends the search; after 0.1 s without a path, a second search with a 1 mm margin joins and
   alternates with it (narrow openings), its paths checked again at 0.005 rad.
   ``planner="ompl"`` keeps one OMPL session per goal.
7. **Trajectory** (``smoothing.finish_trajectory``): the transit smoothed and timed by TOPP-RA,
   re-checked with the path's checker; the approach straight and rest to rest; rest to rest when
   the budget is spent.

**The target rule.** The grasped object is never in ``scene``; it is passed as ``target`` (or derived
from the object template). From the start to the pre-grasp it is an ordinary obstacle; along the final
approach and at the grasp only the hand's geometries may touch it (``RobotGeometry.hand``).
``PlanResult.approach_index`` is the waypoint where that relaxed rule starts.

**Padding.** Collision checks during planning use a margin ``collision.padding`` (default 1 cm)
between robot and obstacles so that a path checked at ``rrt.resolution`` also passes a finer check of
the unpadded geometry. A start that is free but within the margin is planned without padding.

**Time.** ``time_budget`` [s] bounds the whole call, counted from ``received_at`` when the caller gives
it (the adapters pass the request's arrival, so time spent queued for a worker counts): every stage
checks the clock, RRT-Connect gets at most what is left minus ``time_reserve``, and a call that cannot
finish in time answers ``time_budget_exceeded`` (when no candidate got anywhere) or the furthest stage
reached, with ``statistics.budget_exhausted`` set. Failures are results, not exceptions:
``PlanResult.reason`` is the furthest stage any candidate reached (``grasp_in_collision`` <
``ik_failed`` < ``goal_in_collision`` < ``approach_in_collision`` < ``planning_timeout``), or
``no_reachable_grasp`` when no IK ever succeeded and the table gives every sampled grasp probability 0,
``invalid_start`` / ``start_in_collision`` before any grasp. ``statistics`` counts the candidates that
stopped at each stage. Bad input (shapes, NaN, bad scene, over a limit) raises ``InvalidInputError`` /
``LimitExceededError``.
"""

from __future__ import annotations

import dataclasses
import enum
import itertools
import threading
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Literal

import numpy as np
import numpy.typing as npt
from pydantic import BaseModel, ConfigDict, Field

from gmmgrasp.collision.checker import CollisionChecker, CollisionOptions, interpolate
from gmmgrasp.collision.gripper import GripperChecker
from gmmgrasp.collision.scene import Box, Cylinder, Obstacle, Scene
from gmmgrasp.errors import InvalidInputError
from gmmgrasp.grasps import (
    TSR,
    GraspSamples,
    ObjectTemplate,
    SamplerName,
    SamplerOptions,
    TSRSet,
    sample_grasps,
    weighted_sample_without_replacement,
)
from gmmgrasp.grasps import Box as BoxTemplate
from gmmgrasp.grasps import Cylinder as CylinderTemplate
from gmmgrasp.grasps.queries import resolve_tsr_set
from gmmgrasp.kinematics import ArmKinematics, IKOptions, kinematics_for
from gmmgrasp.planning.clock import CallClock as _Clock
from gmmgrasp.planning.fast_rrt import FINE_CHECK_BELOW, FINE_RESOLUTION, MarginLadder
from gmmgrasp.planning.rrt import JointPath, RRTConnectOptions, RRTConnectSession, straight_line_free
from gmmgrasp.planning.smoothing import finish_trajectory
from gmmgrasp.planning.trajectory import JointTrajectory, TimingOptions
from gmmgrasp.robots.model import Robot
from gmmgrasp.se3 import as_float_array, validate_transforms
from gmmgrasp.tables.table import ReachabilityTable

FloatArray = npt.NDArray[np.float64]

PlanFailure = Literal[
    "invalid_start",
    "start_in_collision",
    "no_reachable_grasp",
    "grasp_in_collision",
    "ik_failed",
    "goal_in_collision",
    "approach_in_collision",
    "planning_timeout",
    "time_budget_exceeded",
]


ApproachName = Literal["tcp", "vertical"]


class Stage(enum.IntEnum):
    """Stages a candidate grasp passes, in order; a failure's reason is the furthest one reached."""

    PRECHECK = 0  # the wrist alone collides at the grasp or at every pre-grasp offset
    IK = 1  # no IK solution
    GOAL = 2  # every IK solution collides
    APPROACH = 3  # no free pre-grasp and straight approach
    PATH = 4  # RRT-Connect found no path to the pre-grasp in the time it had


_REASONS: dict[Stage, PlanFailure] = {
    Stage.PRECHECK: "grasp_in_collision",
    Stage.IK: "ik_failed",
    Stage.GOAL: "goal_in_collision",
    Stage.APPROACH: "approach_in_collision",
    Stage.PATH: "planning_timeout",
}


def _planning_ik() -> IKOptions:
    return IKOptions.planning(max_restarts=4, max_total_iterations=400)


def _planning_sampler() -> SamplerOptions:
    return SamplerOptions(candidates_per_grasp=4, min_candidates=64)


def _planning_collision() -> CollisionOptions:
    return CollisionOptions(padding=0.01)


class PlanOptions(BaseModel):
    """Tunables of ``plan_grasp`` (defaults in SI units)."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    time_budget: float = Field(default=2.0, gt=0.0, le=60.0, description="whole call, [s]")
    sampler: SamplerName = Field(default="gmm", description="grasp sampler: gmm, uniform or paper")
    n_grasps: int = Field(
        default=32, ge=1, le=1000, description="grasp candidates sampled in the first round"
    )
    round_growth: float = Field(
        default=2.0, ge=1.0, le=8.0, description="each later round draws this many times more candidates"
    )
    max_round_grasps: int = Field(default=512, ge=1, le=1000, description="most candidates one round draws")
    max_rounds: int = Field(
        default=64, ge=1, le=1000, description="sampling rounds (fresh draws) while the budget lasts"
    )
    uniform_share: float = Field(
        default=0.25,
        ge=0.0,
        le=1.0,
        description="gmm/paper: share of each round drawn uniformly and tried whatever the table says",
    )
    gripper_precheck: bool = Field(
        default=True, description="drop grasps whose wrist body collides at the grasp or pre-grasp, before IK"
    )
    seed: int | None = Field(default=0, ge=0, description="grasp sampling and IK restarts; None: fresh")
    skip_unreachable: bool = Field(
        default=True, description="gmm/paper: do not try grasps the table gives probability 0"
    )
    sampler_options: SamplerOptions = Field(
        default_factory=_planning_sampler,
        description="gmm: fewer candidates than the grasps endpoint draws (a plan needs the first good few)",
    )
    grasp_order: Literal["probability", "weighted"] = Field(
        default="probability",
        description="gmm/paper: by decreasing probability, or in a probability-weighted random order",
    )
    ik: IKOptions = Field(default_factory=_planning_ik)
    ik_chunk: int = Field(default=8, ge=1, le=256, description="grasps solved per batched IK call")
    late_ik: IKOptions = Field(
        default_factory=lambda: IKOptions.planning(max_restarts=16, max_total_iterations=1200),
        description="IK from the third round on, when the first rounds found nothing: grasps at the edge "
        "of the reach need more restarts",
    )
    goal_retries: int = Field(
        default=2, ge=0, le=50, description="IK re-solves from random seeds when a goal collides"
    )
    pregrasp_offset: float = Field(
        default=0.08,
        ge=0.0,
        le=0.5,
        description="pre-grasp distance back along the TCP -z axis, [m]; 0: none",
    )
    approaches: tuple[ApproachName, ...] = Field(
        default=("tcp", "vertical"),
        min_length=1,
        description="approach motions to try, in order: tcp (back along the TCP -z axis) and vertical "
        "(down onto the grasp along the base frame's -z, the target a full obstacle all the way)",
    )
    vertical_padding: float = Field(
        default=0.002,
        ge=0.0,
        description="collision margin on vertical approaches (checked at vertical_resolution), [m]",
    )
    vertical_resolution: float = Field(
        default=0.004, gt=0.0, description="joint step between checks on vertical approaches, [rad]"
    )
    min_pregrasp_offset: float = Field(
        default=0.02,
        ge=0.0,
        le=0.5,
        description="shortest pre-grasp distance tried when longer ones are blocked, [m]",
    )
    approach_step: float = Field(default=0.01, gt=0.0, description="IK spacing on the approach line, [m]")
    approach_tolerance: float = Field(
        default=0.005, gt=0.0, description="TCP deviation allowed from the approach line, [m]"
    )
    approach_angle_tolerance: float = Field(
        default=0.05, gt=0.0, description="TCP orientation deviation allowed on the approach, [rad]"
    )
    planning_time_per_goal: float = Field(
        default=0.05, gt=0.0, description="RRT-Connect time limit of a goal's first try, [s]"
    )
    max_planning_time_per_goal: float = Field(
        default=1.0, gt=0.0, description="largest RRT-Connect time limit of one try (limits double), [s]"
    )
    goal_pool: int = Field(
        default=4,
        ge=0,
        le=256,
        description="goals that passed every check kept for longer RRT tries; once this many wait, the "
        "search draws no more grasps and gives them the rest of the budget",
    )
    time_reserve: float = Field(
        default=0.002, ge=0.0, description="time kept back from RRT-Connect for the trajectory, [s]"
    )
    rrt: RRTConnectOptions = RRTConnectOptions()
    planner: Literal["compiled", "ompl"] = Field(
        default="compiled",
        description="joint-space search: compiled multi-goal RRT-Connect (planning.fast_rrt) or OMPL's",
    )
    collision: CollisionOptions = Field(default_factory=_planning_collision)
    timing: TimingOptions = TimingOptions()

    def approach_options(self) -> tuple[tuple[ApproachName, float], ...]:
        """``(approach, offset)`` pairs in the order they are tried: each approach, longest offset first."""
        return tuple((a, off) for a in self.approaches for off in self.pregrasp_offsets())

    def pregrasp_offsets(self) -> tuple[float, ...]:
        """Pre-grasp offsets to try, longest first: halving from ``pregrasp_offset`` to the minimum."""
        if self.pregrasp_offset <= 0.0:
            return (0.0,)
        out = [self.pregrasp_offset]
        while out[-1] / 2.0 >= self.min_pregrasp_offset - 1e-12 and out[-1] / 2.0 > 0.0:
            out.append(out[-1] / 2.0)
        return tuple(out)


@dataclass(frozen=True, eq=False)
class ChosenGrasp:
    """The grasp the plan ends at: ``T_base_tcp`` (4, 4) [m], its probability and candidate index."""

    T_base_tcp: FloatArray
    probability: float
    index: int  # in the sampler's order
    tsr_index: int
    round: int = 0  # which sampling round drew it
    pregrasp_offset: float = 0.0  # [m]
    approach: ApproachName = "tcp"  # how the hand moves from the pre-grasp onto the grasp


@dataclass
class PlanStatistics:
    """What the call did. Times in [s] from the call's start (``time_to_first_ik``) or as durations.

    Per stage, how many candidates stopped there: ``gripper_rejections`` (``Stage.PRECHECK``),
    ``ik_failures``, ``goals_in_collision``, ``approach_failures``, ``planner_failures`` (goals whose
    every RRT-Connect try ran out of time). ``queue_time``: from ``received_at`` to the call's start.
    """

    rounds: int = 0
    candidates_sampled: int = 0
    uniform_candidates: int = 0
    gripper_rejections: int = 0
    candidates_tried: int = 0
    ik_calls: int = 0
    ik_solutions: int = 0
    ik_failures: int = 0
    goals_in_collision: int = 0
    approach_failures: int = 0
    planner_calls: int = 0
    planner_failures: int = 0
    collision_checks: int = 0
    time_to_first_ik: float | None = None
    sampling_time: float = 0.0
    ik_time: float = 0.0
    planning_time: float = 0.0
    total_time: float = 0.0
    queue_time: float = 0.0
    budget_exhausted: bool = False
    path_status: str | None = None
    padding: float = 0.0


@dataclass(frozen=True, eq=False)
class PlanResult:
    """Outcome of ``plan_grasp``. On failure ``reason`` says why and the plan fields are ``None``.

    ``waypoints`` ``(K, dof)``: the straight joint-space segments the trajectory follows, start first;
    ``approach_index``: the waypoint where the final approach (hand may touch the target) begins.
    ``statistics`` is a copy the search no longer touches.
    """

    success: bool
    reason: PlanFailure | None
    message: str
    statistics: PlanStatistics
    grasp: ChosenGrasp | None = None
    goal_q: FloatArray | None = field(default=None, repr=False)
    pregrasp_q: FloatArray | None = field(default=None, repr=False)
    waypoints: FloatArray | None = field(default=None, repr=False)
    approach_index: int | None = None
    trajectory: JointTrajectory | None = field(default=None, repr=False)


def target_from_template(template: ObjectTemplate, T_base_object: FloatArray) -> Obstacle:
    """The scene obstacle of an object template at ``T_base_object`` (same frame conventions)."""
    if isinstance(template, CylinderTemplate):
        return Cylinder(template.radius, template.height, T_base_object, name="target")
    if isinstance(template, BoxTemplate):
        return Box(template.size, T_base_object, name="target")
    raise InvalidInputError(f"no obstacle for template {type(template).__name__}")


#: Time left [s] below which the search takes smaller steps between clock checks.
_SHORT_ON_TIME = 0.005


@dataclass
class _Candidates:
    """One round's grasps in the order they are tried; ``uniform`` marks the defensive share."""

    samples: GraspSamples
    uniform: npt.NDArray[np.bool_]
    order: npt.NDArray[np.int64]


@dataclass
class _Goal:
    """A grasp whose goal, pre-grasp and approach passed every check, waiting for a path."""

    grasp: ChosenGrasp
    q_goal: FloatArray
    approach_path: FloatArray  # (M, dof), pre-grasp first
    limit: float  # RRT-Connect time of the last try, [s]
    session: RRTConnectSession | MarginLadder | None = None  # its trees, grown by every try


class _SearchDone(Exception):  # noqa: N818  # control flow, not an error
    """Raised inside the search to return a result from any depth (a plan, or the budget's end)."""

    def __init__(self, result: PlanResult) -> None:
        self.result = result


def plan_grasp(
    robot: Robot,
    table: ReachabilityTable | None,
    scene: Scene,
    start_q: object,
    T_base_object: object,
    grasps_from: TSRSet | ObjectTemplate | Sequence[TSR],
    options: PlanOptions | None = None,
    *,
    target: Obstacle | None = None,
    received_at: float | None = None,
    cancel: threading.Event | None = None,
) -> PlanResult:
    """Plan a collision-free joint trajectory from ``start_q`` to a grasp of the object.

    ``T_base_object`` (4, 4): the object in the base frame, [m]; ``grasps_from``: its TSR set (TSRs in
    the object frame) or a template (``Cylinder``/``Box`` from ``gmmgrasp.grasps``), which also gives
    the target obstacle unless ``target`` is passed. ``scene`` must not contain the target.
    ``received_at``: ``time.perf_counter()`` when the request arrived; the budget counts from there.
    ``cancel``: once set, the call ends at its next clock check as if the budget were spent.
    """
    opts = options or PlanOptions()
    clock = _Clock(opts.time_budget, received_at, cancel)
    q0 = _start(robot, start_q)
    T_obj = validate_transforms(T_base_object, "T_base_object")
    if T_obj.shape[0] != 1:
        raise InvalidInputError("T_base_object must be a single (4, 4) pose", field="T_base_object")
    T_obj = T_obj[0]
    if target is None and isinstance(grasps_from, CylinderTemplate | BoxTemplate):
        target = target_from_template(grasps_from, T_obj)
    if table is None and opts.sampler != "uniform":
        raise InvalidInputError(f"sampler {opts.sampler!r} needs a reachability table", field="sampler")
    search = _GraspSearch(robot, table, scene, q0, T_obj, grasps_from, opts, clock, target)
    try:
        return search.run()
    except _SearchDone as done:
        return done.result


class _GraspSearch:
    """One ``plan_grasp`` call's state: checkers, counters, the goal pool; ``run`` is the search."""

    def __init__(
        self,
        robot: Robot,
        table: ReachabilityTable | None,
        scene: Scene,
        q0: FloatArray,
        T_obj: FloatArray,
        grasps_from: TSRSet | ObjectTemplate | Sequence[TSR],
        opts: PlanOptions,
        clock: _Clock,
        target: Obstacle | None,
    ) -> None:
        self.robot, self.table, self.scene, self.q0 = robot, table, scene, q0
        self.T_obj, self.grasps_from, self.opts, self.clock, self.target = (
            T_obj,
            grasps_from,
            opts,
            clock,
            target,
        )
        self.st = PlanStatistics(queue_time=clock.queued)
        self.kin = kinematics_for(robot)
        self.rng = np.random.default_rng(opts.seed)
        # (approach, offset) options; without a pre-grasp there is one: none
        self.options: tuple[tuple[ApproachName, float], ...] = (
            opts.approach_options() if opts.pregrasp_offset > 0.0 else (("tcp", 0.0),)
        )
        self.strict: Callable[[FloatArray], bool] | None = None  # vertical approaches, made when needed
        self.furthest: Stage | None = None
        self.empty_rounds = 0  # rounds in a row that offered nothing worth an IK call
        self.any_positive = False  # a candidate with probability > 0 (or no table) was seen
        self.pool: list[_Goal] = []
        self.checkers: list[CollisionChecker] = []
        self.gripper: GripperChecker | None = None
        # compiled planner: one session per target rule (hand may touch the target or not), whose
        # goal tree holds every goal tried so far (session goal index -> goal)
        self.sessions: dict[bool, MarginLadder] = {}
        self.session_goals: dict[tuple[bool, int], _Goal] = {}

    # ------------------------------------------------------------------------------ results

    def result(self, reason: PlanFailure | None, message: str, **plan: object) -> PlanResult:
        self.st.collision_checks = sum(c.n_checks for c in self.checkers) + (
            self.gripper.n_checks if self.gripper is not None else 0
        )
        self.st.total_time = self.clock.now()
        stats = dataclasses.replace(self.st)
        return PlanResult(success=reason is None, reason=reason, message=message, statistics=stats, **plan)  # type: ignore[arg-type]  # plan fields by name

    def reached(self, stage: Stage) -> None:
        if self.furthest is None or stage > self.furthest:
            self.furthest = stage

    def check_time(self) -> None:
        """End the search with the furthest stage reached when the budget is spent."""
        if self.clock.left() <= 0.0:
            self.st.budget_exhausted = True
            raise _SearchDone(self.failure())

    def failure(self) -> PlanResult:
        st, opts = self.st, self.opts
        spent = f" within the time budget of {opts.time_budget:g} s" if st.budget_exhausted else ""
        if self.furthest is None:
            if st.candidates_sampled and not self.any_positive and not st.budget_exhausted:
                return self.result(
                    "no_reachable_grasp",
                    f"none of the {st.candidates_sampled} sampled grasps is reachable according to the table",
                )
            return self.result(
                "time_budget_exceeded",
                f"time budget of {opts.time_budget:g} s spent after {st.candidates_tried} grasps"
                + (f" ({st.queue_time:.3f} s queued)" if st.queue_time > 0.001 else ""),
            )
        if self.furthest <= Stage.IK and st.ik_solutions == 0 and not self.any_positive:
            return self.result(
                "no_reachable_grasp",
                f"no IK solution for any of the {st.candidates_tried} grasps tried, and the table gives "
                f"every one of the {st.candidates_sampled} sampled grasps probability 0",
            )
        reason = _REASONS[self.furthest]
        messages = {
            "grasp_in_collision": f"the hand alone collides at every one of the {st.gripper_rejections} "
            "grasps (or at their pre-grasps) checked",
            "ik_failed": f"no IK solution for any of the {st.candidates_tried} grasps tried",
            "goal_in_collision": f"every IK solution of the {st.candidates_tried} grasps tried collides",
            "approach_in_collision": "no grasp with a collision-free pre-grasp and straight approach "
            f"({st.approach_failures} tried)",
            "planning_timeout": f"RRT-Connect found no path to any of the {st.planner_failures} goals that "
            "passed every check",
        }
        return self.result(reason, messages[reason] + spent)

    # ------------------------------------------------------------------------------ the search

    def run(self) -> PlanResult:
        robot, q0, opts = self.robot, self.q0, self.opts
        if not robot.within_limits(q0[None])[0]:
            bad = [robot.joint_names[i] for i in np.flatnonzero((q0 < robot.lower) | (q0 > robot.upper))]
            return self.result(
                "invalid_start", f"start configuration outside the joint limits: {', '.join(bad)}"
            )
        coll = opts.collision
        checker = CollisionChecker(robot, self.scene, target=self.target, options=coll)
        self.checkers.append(checker)
        if checker.in_collision(q0):
            no_pad = coll.model_copy(update={"padding": 0.0, "self_padding": 0.0})
            exact = CollisionChecker(robot, self.scene, target=self.target, options=no_pad)
            self.checkers.append(exact)
            if exact.in_collision(q0):
                names = sorted({n for p in exact.contacts(q0) for n in (p.first, p.second)})
                return self.result(
                    "start_in_collision", f"start configuration in collision: {', '.join(names)}"
                )
            coll, checker = no_pad, exact  # free, but inside the margin: plan without padding
        self.st.padding = coll.padding
        self.path_checker = checker
        self.transit = _free_fn(checker, hand_target_contact=False)
        self.approach = _free_fn(checker, hand_target_contact=True)
        if opts.gripper_precheck:
            self.gripper = GripperChecker(robot, self.scene, target=self.target, options=coll)
        for rnd in range(opts.max_rounds):
            self.check_time()
            cands = self.draw(rnd)
            # rounds draw from one distribution: two in a row with nothing worth trying end the search
            self.empty_rounds = 0 if cands.order.size else self.empty_rounds + 1
            if self.empty_rounds >= 2 and not self.pool:
                break
            c0 = 0
            while c0 < cands.order.size and not self.pool_full():
                self.check_time()
                # one IK chunk runs to its end (up to ~0.5 ms a grasp that has no solution): near the
                # deadline, smaller chunks keep the overrun small
                step = opts.ik_chunk if self.clock.left() > _SHORT_ON_TIME else min(opts.ik_chunk, 2)
                self.try_chunk(cands, cands.order[c0 : c0 + step], rnd)
                c0 += step
            self.retry_pool()
            if self.pool_full():
                # enough goals passed every check: the rest of the budget grows their trees
                while True:
                    self.retry_pool()
        return self.failure()

    def pool_full(self) -> bool:
        return self.opts.goal_pool > 0 and len(self.pool) >= self.opts.goal_pool

    def draw(self, rnd: int) -> _Candidates:
        """Round ``rnd``'s candidates: sampler order, with the defensive uniform share interleaved."""
        opts = self.opts
        n = min(round(opts.n_grasps * opts.round_growth**rnd), opts.max_round_grasps)
        seed = None if opts.seed is None else opts.seed + 7919 * rnd
        n_uniform = 0 if opts.sampler == "uniform" else round(opts.uniform_share * n)
        t = time.perf_counter()
        main = _sample(
            self.robot,
            self.table,
            self.T_obj,
            self.grasps_from,
            opts,
            max(n - n_uniform, 1),
            opts.sampler,
            seed,
        )
        order = np.arange(len(main))
        if opts.sampler != "uniform":
            if opts.skip_unreachable:
                order = order[main.probability > 0.0]
            if opts.grasp_order == "weighted" and order.size > 1:
                order = order[
                    weighted_sample_without_replacement(main.probability[order], order.size, self.rng)
                ]
        samples, uniform = main, np.zeros(len(main), dtype=bool)
        if n_uniform:
            extra = _sample(
                self.robot, self.table, self.T_obj, self.grasps_from, opts, n_uniform, "uniform",
                None if seed is None else seed + 1,
            )  # fmt: skip
            samples = _concat(main, extra)
            uniform = np.concatenate([uniform, np.ones(len(extra), dtype=bool)])
            # the uniform share is tried wherever the arm might reach (its reach ball, a sound test),
            # also outside every voxel the table models: at the edge of the reach the build's random
            # attempts miss the few reachable orientations (MotionBenchMaker: cans deep in a bin below
            # the base, reachable only at the rim, on the side nearest the shoulder), and a false zero
            # must cost time, not the grasp
            chain = self.kin.chain
            d = np.linalg.norm(extra.T_base_tcp[:, :3, 3] - chain.reach_center, axis=1)
            tryable_mask = extra.in_workspace | (d <= chain.reach_radius)
            tryable = np.flatnonzero(tryable_mask)
            order = _interleave(order, len(main) + tryable, opts.ik_chunk)
        self.st.sampling_time += time.perf_counter() - t
        self.st.rounds += 1
        self.st.candidates_sampled += len(samples)
        self.st.uniform_candidates += int(uniform.sum())
        if self.table is None or opts.sampler == "uniform" or np.any(samples.probability > 0.0):
            self.any_positive = True
        return _Candidates(samples, uniform, order.astype(np.int64))

    def precheck(self, T: FloatArray) -> npt.NDArray[np.bool_]:
        """Per grasp and approach option ``(N, len(options))``: the wrist is free at grasp and pre-grasp."""
        n = T.shape[0]
        ok = np.ones((n, len(self.options)), dtype=bool)
        if self.gripper is None:
            return ok
        at_grasp = ~self.gripper.in_collision_batch(T, hand_target_contact=True)
        ok &= at_grasp[:, None]
        todo = np.flatnonzero(at_grasp)
        columns = [j for j, (_, off) in enumerate(self.options) if off > 0.0]
        if todo.size == 0 or not columns:
            return ok
        # every pre-grasp of every grasp in one batch (a call costs ~0.5 ms before its first pose)
        T_pre = np.concatenate([_pregrasp(T[todo], *self.options[j]) for j in columns])
        free = ~self.gripper.in_collision_batch(T_pre, hand_target_contact=False)
        ok[np.ix_(todo, np.asarray(columns, dtype=np.int64))] = free.reshape(len(columns), todo.size).T
        return ok

    def try_chunk(self, cands: _Candidates, chunk: npt.NDArray[np.int64], rnd: int) -> None:
        st, opts, samples = self.st, self.opts, cands.samples
        feasible = self.precheck(samples.T_base_tcp[chunk])
        keep = feasible.any(axis=1)
        if not keep.all():
            self.reached(Stage.PRECHECK)
        st.gripper_rejections += int((~keep).sum())
        chunk, feasible = chunk[keep], feasible[keep]
        if chunk.size == 0:
            return
        t = time.perf_counter()
        ik = self.kin.ik_batch(
            samples.T_base_tcp[chunk],
            seeds=np.tile(self.q0, (chunk.size, 1)),
            options=opts.ik if rnd < 2 else opts.late_ik,
            rng=self.rng,
        )
        st.ik_time += time.perf_counter() - t
        st.ik_calls += int(chunk.size)
        st.ik_solutions += int(ik.success.sum())
        if st.time_to_first_ik is None and ik.success.any():
            st.time_to_first_ik = self.clock.now()
        for k, cand in enumerate(chunk):
            self.check_time()
            st.candidates_tried += 1
            if not ik.success[k]:
                st.ik_failures += 1
                self.reached(Stage.IK)
                continue
            T_grasp = samples.T_base_tcp[cand]
            q_goal = _free_goal(ik.q[k], T_grasp, self.approach, self.kin, opts, self.rng, st, self.robot)
            if q_goal is None:
                st.goals_in_collision += 1
                self.reached(Stage.GOAL)
                continue
            found = self.find_approach(q_goal, T_grasp, feasible[k])
            if found is None:
                st.approach_failures += 1
                self.reached(Stage.APPROACH)
                continue
            (approach, offset), approach_path = found
            grasp = ChosenGrasp(
                T_base_tcp=T_grasp.copy(),
                probability=float(samples.probability[cand]),
                index=int(cand),
                tsr_index=int(samples.tsr_index[cand]),
                round=rnd,
                pregrasp_offset=offset,
                approach=approach,
            )
            self.reached(Stage.PATH)
            self.try_path(_Goal(grasp, q_goal, approach_path, 0.0))

    def find_approach(
        self, q_goal: FloatArray, T_grasp: FloatArray, feasible: npt.NDArray[np.bool_]
    ) -> tuple[tuple[ApproachName, float], FloatArray] | None:
        """The first option whose wrist pre-check passed with a free pre-grasp and approach, and its path."""
        for j, (approach, off) in enumerate(self.options):
            if not feasible[j]:
                continue
            self.check_time()
            if approach == "vertical":
                # the hand comes down onto the grasp from above, not along its fingers: only the target as
                # a full obstacle (at a fine step, small margin) keeps the fingers from passing through it
                along, resolution = self.strict_fn(), self.opts.vertical_resolution
            else:
                along, resolution = self.approach, self.opts.rrt.resolution
            T_pre = _pregrasp(T_grasp[None], approach, off)[0]
            path = _approach(
                q_goal, T_pre, T_grasp, off, self.transit, along, resolution, self.kin, self.opts, self.st
            )
            if path is not None and path.shape[0] > 0:
                return (approach, off), path
        return None

    def strict_fn(self) -> Callable[[FloatArray], bool]:
        if self.strict is None:
            opts = self.opts.collision.model_copy(update={"padding": self.opts.vertical_padding})
            checker = CollisionChecker(self.robot, self.scene, target=self.target, options=opts)
            self.checkers.append(checker)
            self.strict = _free_fn(checker, hand_target_contact=False)
        return self.strict

    def try_path(self, goal: _Goal) -> None:
        """One RRT-Connect try at ``goal`` with twice its last limit; a plan ends the search."""
        opts = self.opts
        first = goal.limit == 0.0
        want = (
            opts.planning_time_per_goal if first else min(2.0 * goal.limit, opts.max_planning_time_per_goal)
        )
        limit = min(want, self.clock.left() - opts.time_reserve)
        if limit <= 0.0:
            if first:
                self.keep(goal)
            self.check_time()
            return
        self.st.planner_calls += 1
        q_pre = goal.approach_path[0]
        # without a pre-grasp the path ends at the object, so the hand-contact rule holds throughout
        contact = goal.grasp.pregrasp_offset <= 0.0
        if goal.session is None and opts.planner == "compiled":
            goal.session = self.sessions.get(contact)
            if goal.session is None:
                goal.session = self.sessions[contact] = MarginLadder(
                    self.path_checker,
                    self.q0,
                    np.empty((0, self.robot.dof)),
                    hand_target_contact=contact,
                    options=opts.rrt,
                    seed=int(self.rng.integers(1, 2**62)),
                )
            self.session_goals[(contact, goal.session.add_goal(q_pre))] = goal
        elif goal.session is None:
            free = self.approach if contact else self.transit
            goal.session = RRTConnectSession(
                self.robot.lower, self.robot.upper, free, self.q0, q_pre, opts.rrt
            )
        path: JointPath = goal.session.solve(limit)
        self.st.planning_time += path.planning_time + path.simplify_time
        goal.limit = want
        if path.success:
            ladder = goal.session
            if isinstance(ladder, MarginLadder):  # the path may end at another goal
                goal = self.session_goals[(contact, ladder.goal_index)]
                self.st.padding = min(self.st.padding, ladder.margin)
            raise _SearchDone(self.plan(goal, path))
        if path.status == "verify_failed":  # coal rejected a sphere-checked path (a kernel bug): OMPL
            self.sessions.pop(contact, None)
            goal.session = RRTConnectSession(
                self.robot.lower,
                self.robot.upper,
                self.approach if contact else self.transit,
                self.q0,
                q_pre,
                opts.rrt,
            )
            return
        if path.status != "timeout":  # an end in collision (cannot happen after the checks): drop it
            if goal in self.pool:
                self.pool.remove(goal)
            return
        if first:
            self.keep(goal)

    def keep(self, goal: _Goal) -> None:
        self.st.planner_failures += 1
        if len(self.pool) < self.opts.goal_pool:
            self.pool.append(goal)

    def retry_pool(self) -> None:
        """After a round: every pooled goal gets one more try, least-tried first."""
        for goal in sorted(self.pool, key=lambda g: g.limit):
            self.check_time()
            self.try_path(goal)

    def plan(self, goal: _Goal, path: JointPath) -> PlanResult:
        self.st.planner_failures -= goal in self.pool
        self.st.path_status = path.status
        waypoints = np.concatenate([path.waypoints, goal.approach_path[1:]])
        # the transit smoothed and timed (TOPP-RA), re-checked with the checker (margin) the path was
        # found with; the approach stays straight and rest to rest; rest to rest when time runs out
        ladder = goal.session
        checker = ladder.path_checker if isinstance(ladder, MarginLadder) else self.path_checker
        fine = checker.options.padding < FINE_CHECK_BELOW
        trajectory, _ = finish_trajectory(
            waypoints,
            self.robot,
            checker,
            keep_from=int(path.waypoints.shape[0] - 1),
            resolution=FINE_RESOLUTION if fine else self.opts.rrt.resolution,
            deadline=time.perf_counter() + self.clock.left(),
            options=self.opts.timing,
            hand_target_contact=goal.grasp.pregrasp_offset <= 0.0,
        )
        g = goal.grasp
        return self.result(
            None,
            f"planned to grasp {g.index} of round {g.round} (p = {g.probability:.3f}), {path.status} path"
            + (f", {g.approach} approach from {g.pregrasp_offset:g} m" if g.pregrasp_offset > 0.0 else ""),
            grasp=g,
            goal_q=goal.q_goal,
            pregrasp_q=goal.approach_path[0],
            waypoints=waypoints,
            approach_index=int(path.waypoints.shape[0] - 1) if g.pregrasp_offset > 0.0 else 0,
            trajectory=trajectory,
        )


def _pregrasp(T_grasp: FloatArray, approach: ApproachName, offset: float) -> FloatArray:
    """Pre-grasp poses ``(N, 4, 4)``: ``offset`` [m] back along each TCP's -z (``tcp``) or up the base
    frame's +z (``vertical``), orientation unchanged."""
    T = T_grasp.copy()
    if approach == "tcp":
        T[:, :3, 3] -= offset * T_grasp[:, :3, 2]
    else:
        T[:, 2, 3] += offset
    return T


def _interleave(
    first: npt.NDArray[np.int64], second: npt.NDArray[np.int64], head: int
) -> npt.NDArray[np.int64]:
    """``first[:head]``, then the rest of ``first`` and ``second`` merged evenly by relative position."""
    rest = first[head:]
    if rest.size == 0 or second.size == 0:
        return np.concatenate([first[:head], rest, second])
    keys = np.concatenate(
        [(np.arange(rest.size) + 0.5) / rest.size, (np.arange(second.size) + 0.5) / second.size]
    )
    merged = np.concatenate([rest, second])[np.argsort(keys, kind="stable")]
    return np.concatenate([first[:head], merged])


def _concat(a: GraspSamples, b: GraspSamples) -> GraspSamples:
    return GraspSamples(
        T_base_tcp=np.concatenate([a.T_base_tcp, b.T_base_tcp]),
        probability=np.concatenate([a.probability, b.probability]),
        density=np.concatenate([a.density, b.density]),
        in_workspace=np.concatenate([a.in_workspace, b.in_workspace]),
        tsr_index=np.concatenate([a.tsr_index, b.tsr_index]),
        displacement=np.concatenate([a.displacement, b.displacement]),
        sampler=a.sampler,
        n_candidates=a.n_candidates + b.n_candidates,
        n_fallback=a.n_fallback + b.n_fallback,
    )


def _free_fn(checker: CollisionChecker, *, hand_target_contact: bool) -> Callable[[FloatArray], bool]:
    """``q -> free`` under one target rule (the checker switches its rule only when it changes)."""

    def free(q: FloatArray) -> bool:
        checker.set_hand_target_contact(hand_target_contact)
        return not checker.in_collision(q)

    return free


def _start(robot: Robot, start_q: object) -> FloatArray:
    q = as_float_array(start_q, (robot.dof,), "start_q")
    if q.shape[0] != 1:
        raise InvalidInputError(f"start_q: expected {robot.dof} joint positions", field="start_q")
    return q[0].copy()


def _sample(
    robot: Robot,
    table: ReachabilityTable | None,
    T_obj: FloatArray,
    grasps_from: TSRSet | ObjectTemplate | Sequence[TSR],
    opts: PlanOptions,
    n: int,
    sampler: SamplerName,
    seed: int | None,
) -> GraspSamples:
    """``n`` grasps with ``sampler`` (probabilities from the table; NaN without one)."""
    if table is not None:
        return sample_grasps(
            robot, table, T_obj, grasps_from, n, sampler, seed=seed, options=opts.sampler_options
        )
    # No table: Berenson's uniform sampling, probabilities unknown (NaN).
    tsr_set = resolve_tsr_set(grasps_from, robot)
    rng = np.random.default_rng(seed)
    idx, d = tsr_set.sample_displacements(n, rng)
    T = tsr_set.displacements_to_transforms(idx, d, T_obj)
    n = T.shape[0]
    return GraspSamples(
        T_base_tcp=T,
        probability=np.full(n, np.nan),
        density=np.full(n, np.nan),
        in_workspace=np.ones(n, dtype=bool),
        tsr_index=idx,
        displacement=d,
        sampler="uniform",
        n_candidates=n,
    )


def _free_goal(
    q: FloatArray,
    T_grasp: FloatArray,
    free: Callable[[FloatArray], bool],
    kin: ArmKinematics,
    opts: PlanOptions,
    rng: np.random.Generator,
    st: PlanStatistics,
    robot: Robot,
) -> FloatArray | None:
    """``q`` if it is free (hand may touch the target), else a free re-solve from a random seed."""
    if free(q):
        return q
    for _ in range(opts.goal_retries):
        seed = robot.random_configurations(1, rng)[0]
        st.ik_calls += 1
        r = kin.ik(T_grasp, seed=seed, options=opts.ik, rng=rng)
        if r.success:
            st.ik_solutions += 1
            if free(r.q):
                return np.asarray(r.q)
    return None


def _approach(
    q_goal: FloatArray,
    T_pre: FloatArray,
    T_grasp: FloatArray,
    offset: float,
    transit: Callable[[FloatArray], bool],
    approach: Callable[[FloatArray], bool],
    resolution: float,
    kin: ArmKinematics,
    opts: PlanOptions,
    st: PlanStatistics,
) -> FloatArray | None:
    """Approach waypoints ``(M, dof)`` from the pre-grasp ``offset`` [m] back to ``q_goal`` (just ``q_goal``
    without one).

    ``None``: no IK solution for the pre-grasp or along the line; an empty array: in collision.
    """
    if offset <= 0.0:
        return q_goal[None]
    st.ik_calls += 1
    pre = kin.ik(T_pre, seed=q_goal, options=opts.ik.model_copy(update={"max_restarts": 0}))
    if not pre.success:
        return None
    st.ik_solutions += 1
    q_pre = np.asarray(pre.q)
    blocked = np.empty((0, q_goal.shape[0]))
    if not transit(q_pre):
        return blocked
    path = np.stack([q_pre, q_goal])
    if not _on_line(path, T_pre, T_grasp, kin, opts):
        line = _ik_line(q_pre, q_goal, T_pre, T_grasp, offset, kin, opts, st)
        if line is None or not _on_line(line, T_pre, T_grasp, kin, opts):
            return None
        path = line
    for a, b in itertools.pairwise(path):
        free, _ = straight_line_free(approach, a, b, resolution)
        if not free:
            return blocked
    return path


def _on_line(
    path: FloatArray, T_pre: FloatArray, T_grasp: FloatArray, kin: ArmKinematics, opts: PlanOptions
) -> bool:
    """Whether the TCP stays near the line ``T_pre -> T_grasp`` along the joint-space ``path``."""
    Q = np.concatenate([interpolate(a, b, opts.rrt.resolution) for a, b in itertools.pairwise(path)])
    T = kin.fk_batch(Q)
    p0, p1 = T_pre[:3, 3], T_grasp[:3, 3]
    axis = p1 - p0
    length = float(np.linalg.norm(axis))
    u = axis / length if length > 0 else axis
    rel = T[:, :3, 3] - p0
    s = np.clip(rel @ u, 0.0, length)
    dev = np.linalg.norm(rel - s[:, None] * u, axis=1)
    R_rel = np.einsum("ji,njk->nik", T_grasp[:3, :3], T[:, :3, :3])
    cos = np.clip(0.5 * (np.trace(R_rel, axis1=1, axis2=2) - 1.0), -1.0, 1.0)
    return bool(
        dev.max() <= opts.approach_tolerance and np.arccos(cos).max() <= opts.approach_angle_tolerance
    )


def _ik_line(
    q_pre: FloatArray,
    q_goal: FloatArray,
    T_pre: FloatArray,
    T_grasp: FloatArray,
    offset: float,
    kin: ArmKinematics,
    opts: PlanOptions,
    st: PlanStatistics,
) -> FloatArray | None:
    """Joint waypoints from IK every ``approach_step`` along the line, each seeded from the last."""
    n = max(int(np.ceil(offset / opts.approach_step)), 1)
    qs = [q_pre]
    ik_opts = opts.ik.model_copy(update={"max_restarts": 0})
    for k in range(1, n):
        T = T_pre.copy()
        T[:3, 3] = T_pre[:3, 3] + (T_grasp[:3, 3] - T_pre[:3, 3]) * (k / n)
        st.ik_calls += 1
        r = kin.ik(T, seed=qs[-1], options=ik_opts)
        if not r.success:
            return None
        st.ik_solutions += 1
        qs.append(np.asarray(r.q))
    qs.append(q_goal)
    return np.stack(qs)


@dataclass(frozen=True, eq=False)
class ReachedGrasp:
    """A grasp that passed the wrist pre-check, IK, the goal check and the approach (stages 2-5).

    ``index``: into the poses given; ``q_goal`` ``(dof,)``; ``approach_path`` ``(M, dof)`` from the
    pre-grasp to ``q_goal`` (just ``q_goal`` without a pre-grasp).
    """

    index: int
    q_goal: FloatArray
    approach_path: FloatArray
    approach: ApproachName
    pregrasp_offset: float  # [m]


def reach_grasp(
    robot: Robot,
    scene: Scene,
    T_base_tcp: FloatArray,
    seed_q: object,
    options: PlanOptions | None = None,
    *,
    target: Obstacle | None = None,
    clock: _Clock | None = None,
) -> tuple[ReachedGrasp | None, PlanStatistics]:
    """The first of the grasps ``T_base_tcp`` ``(N, 4, 4)`` (in order) that the arm reaches free of
    collision with a free pre-grasp and approach: ``plan_grasp``'s stages 2-5 without the transit
    path (a mobile base placement is verified before the robot drives there; there is no start).

    IK is seeded from ``seed_q`` (then the solver's restarts), in chunks of ``options.ik_chunk``.
    ``None`` when none passes or the clock runs out (``statistics.budget_exhausted``).
    """
    opts = options or PlanOptions()
    clock = clock or _Clock(opts.time_budget)
    q0 = _start(robot, seed_q)
    T = validate_transforms(T_base_tcp, "T_base_tcp")
    search = _GraspSearch(robot, None, scene, q0, np.eye(4), (), opts, clock, target)
    checker = CollisionChecker(robot, scene, target=target, options=opts.collision)
    search.checkers.append(checker)
    search.path_checker = checker
    search.transit = _free_fn(checker, hand_target_contact=False)
    search.approach = _free_fn(checker, hand_target_contact=True)
    if opts.gripper_precheck:
        search.gripper = GripperChecker(robot, scene, target=target, options=opts.collision)
    st = search.st
    try:
        for c0 in range(0, T.shape[0], opts.ik_chunk):
            search.check_time()
            chunk = T[c0 : c0 + opts.ik_chunk]
            feasible = search.precheck(chunk)
            keep = np.flatnonzero(feasible.any(axis=1))
            st.gripper_rejections += chunk.shape[0] - keep.size
            if keep.size == 0:
                continue
            t = time.perf_counter()
            ik = search.kin.ik_batch(
                chunk[keep], seeds=np.tile(q0, (keep.size, 1)), options=opts.ik, rng=search.rng
            )
            st.ik_time += time.perf_counter() - t
            st.ik_calls += int(keep.size)
            st.ik_solutions += int(ik.success.sum())
            for j, k in enumerate(keep.tolist()):
                search.check_time()
                st.candidates_tried += 1
                if not ik.success[j]:
                    st.ik_failures += 1
                    continue
                q_goal = _free_goal(
                    ik.q[j], chunk[k], search.approach, search.kin, opts, search.rng, st, robot
                )
                if q_goal is None:
                    st.goals_in_collision += 1
                    continue
                found = search.find_approach(q_goal, chunk[k], feasible[k])
                if found is None:
                    st.approach_failures += 1
                    continue
                (approach, offset), path = found
                reached = ReachedGrasp(c0 + k, q_goal, path, approach, offset)
                return reached, search.result(None, "").statistics
    except _SearchDone:
        pass  # the clock ran out: budget_exhausted is set
    return None, search.result("ik_failed", "").statistics
