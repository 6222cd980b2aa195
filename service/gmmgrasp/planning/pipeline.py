"""The grasp-plan pipeline: grasps -> IK -> collision-free goal -> pre-grasp and approach -> RRT-Connect.

``plan_grasp`` is domain-pure (numpy and domain types in and out, no HTTP or Zenoh types). Steps:

1. **Grasps.** ``n_grasps`` per round from the object's TSR set with the chosen sampler (``gmm`` by
   default: ordered by calibrated reachability, zero-probability grasps skipped; ``uniform``: draw
   order, every grasp tried, the paper's baseline). A new round (fresh draw) starts when a round's
   grasps are used up, at most ``max_rounds``. Without a table only ``uniform`` is possible.
2. **Wrist pre-check** (``gripper_precheck``): the body rigid with the TCP (Panda: link 7, hand,
   fingers) is placed free-floating at the grasp (hand may touch the target) and at the pre-grasp
   (target is an obstacle); a grasp whose wrist collides cannot have a free IK solution and is dropped
   before IK (``GripperChecker``, ~15 us a pose). Done per IK chunk, lazily.
3. **IK**, in chunks of ``ik_chunk`` grasps (one compiled batch call per chunk), seeded from the start
   configuration, with the solver's random restarts. ``time_to_first_ik`` is measured from the call's
   start to the return of the chunk holding the first solution.
4. **Goal check.** A solution that collides (robot vs scene, self, and arm links vs the target; the
   hand may touch the target) is re-solved from ``goal_retries`` random seeds before the grasp is
   dropped.
5. **Pre-grasp and approach** (``pregrasp_offset > 0``): the pre-grasp pose is the grasp moved back
   ``pregrasp_offset`` [m] along the TCP's -z (the approach axis points from the palm into the object).
   Its IK is seeded from the goal. The approach is the straight joint-space segment pre-grasp -> goal,
   checked for collision (hand may touch the target) at ``rrt.resolution``; its TCP must stay within
   ``approach_tolerance`` [m] of the Cartesian line and ``approach_angle_tolerance`` [rad] of the grasp
   orientation. If the joint-space segment strays, the approach is rebuilt from IK solutions every
   ``approach_step`` [m] along the line (each seeded from the previous) and checked again.
6. **RRT-Connect** from the start to the pre-grasp with the target as a full obstacle, at most
   ``planning_time_per_goal`` [s] (and never past the budget); the straight joint-space segment is
   tried first (``rrt.try_direct``). Without a pre-grasp (``pregrasp_offset = 0``) it plans straight
   to the goal and the hand may touch the target anywhere.
7. **Trajectory**: waypoints (planner path + approach) timed rest-to-rest per segment.

**The target rule.** The grasped object is never in ``scene``; it is passed as ``target`` (or derived
from the object template). From the start to the pre-grasp it is an ordinary obstacle; along the final
approach and at the grasp only the hand's geometries may touch it (``RobotGeometry.hand``).
``PlanResult.approach_index`` is the waypoint where that relaxed rule starts.

**Padding.** Collision checks during planning use a margin ``collision.padding`` (default 1 cm)
between robot and obstacles so that a path checked at ``rrt.resolution`` also passes a finer check of
the unpadded geometry. A start that is free but within the margin is planned without padding.

A time budget ``time_budget`` [s] bounds the whole call (checked between steps; one IK chunk or one
collision check may overrun it by a fraction of a millisecond). Failures are results, not exceptions:
``PlanResult.reason`` is one of ``PlanFailure``, the furthest stage any grasp reached (``ik_failed`` <
``goal_in_collision`` < ``approach_in_collision`` < ``planning_timeout``), or ``no_reachable_grasp``
when the table gives every sampled grasp probability 0, ``invalid_start`` / ``start_in_collision``
before any grasp, ``time_budget_exceeded`` when the budget ends the search. Bad input (shapes, NaN,
bad scene, over a limit) raises ``InvalidInputError`` / ``LimitExceededError``.
"""

from __future__ import annotations

import itertools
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
from gmmgrasp.kinematics.se3 import as_float_array, validate_transforms
from gmmgrasp.planning.rrt import JointPath, RRTConnectOptions, plan_rrt_connect, straight_line_free
from gmmgrasp.planning.trajectory import JointTrajectory, TimingOptions, time_parameterize
from gmmgrasp.robots.model import Robot
from gmmgrasp.tables.table import ReachabilityTable

FloatArray = npt.NDArray[np.float64]

PlanFailure = Literal[
    "invalid_start",
    "start_in_collision",
    "no_reachable_grasp",
    "ik_failed",
    "goal_in_collision",
    "approach_in_collision",
    "planning_timeout",
    "time_budget_exceeded",
]

#: Failure stages in order of progress; the reported reason is the furthest any grasp got.
_STAGES: tuple[PlanFailure, ...] = (
    "ik_failed",
    "goal_in_collision",
    "approach_in_collision",
    "planning_timeout",
)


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
    n_grasps: int = Field(default=32, ge=1, le=1000, description="grasp candidates sampled per round")
    max_rounds: int = Field(
        default=4, ge=1, le=100, description="sampling rounds (fresh draws) while no grasp has worked"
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
    goal_retries: int = Field(
        default=2, ge=0, le=50, description="IK re-solves from random seeds when a goal collides"
    )
    pregrasp_offset: float = Field(
        default=0.08,
        ge=0.0,
        le=0.5,
        description="pre-grasp distance back along the TCP -z axis, [m]; 0: none",
    )
    approach_step: float = Field(default=0.01, gt=0.0, description="IK spacing on the approach line, [m]")
    approach_tolerance: float = Field(
        default=0.005, gt=0.0, description="TCP deviation allowed from the approach line, [m]"
    )
    approach_angle_tolerance: float = Field(
        default=0.05, gt=0.0, description="TCP orientation deviation allowed on the approach, [rad]"
    )
    planning_time_per_goal: float = Field(
        default=0.5, gt=0.0, description="RRT-Connect time limit for one goal, [s]"
    )
    rrt: RRTConnectOptions = RRTConnectOptions()
    collision: CollisionOptions = Field(default_factory=_planning_collision)
    timing: TimingOptions = TimingOptions()


@dataclass(frozen=True, eq=False)
class ChosenGrasp:
    """The grasp the plan ends at: ``T_base_tcp`` (4, 4) [m], its probability and candidate index."""

    T_base_tcp: FloatArray
    probability: float
    index: int  # in the sampler's order
    tsr_index: int
    round: int = 0  # which sampling round drew it


@dataclass(frozen=True)
class PlanStatistics:
    """What the call did. Times in [s] from the call's start (``time_to_first_ik``) or as durations."""

    rounds: int = 0
    candidates_sampled: int = 0
    gripper_rejections: int = 0
    candidates_tried: int = 0
    ik_calls: int = 0
    ik_solutions: int = 0
    goals_in_collision: int = 0
    approach_failures: int = 0
    planner_calls: int = 0
    collision_checks: int = 0
    time_to_first_ik: float | None = None
    sampling_time: float = 0.0
    ik_time: float = 0.0
    planning_time: float = 0.0
    total_time: float = 0.0
    path_status: str | None = None
    padding: float = 0.0


@dataclass(frozen=True, eq=False)
class PlanResult:
    """Outcome of ``plan_grasp``. On failure ``reason`` says why and the plan fields are ``None``.

    ``waypoints`` ``(K, dof)``: the straight joint-space segments the trajectory follows, start first;
    ``approach_index``: the waypoint where the final approach (hand may touch the target) begins.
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


class _Clock:
    def __init__(self, budget: float) -> None:
        self.t0 = time.perf_counter()
        self.deadline = self.t0 + budget

    def now(self) -> float:
        return time.perf_counter() - self.t0

    def left(self) -> float:
        return self.deadline - time.perf_counter()


@dataclass
class _Stats:
    rounds: int = 0
    candidates_sampled: int = 0
    gripper_rejections: int = 0
    candidates_tried: int = 0
    ik_calls: int = 0
    ik_solutions: int = 0
    goals_in_collision: int = 0
    approach_failures: int = 0
    planner_calls: int = 0
    time_to_first_ik: float | None = None
    sampling_time: float = 0.0
    ik_time: float = 0.0
    planning_time: float = 0.0
    path_status: str | None = None
    padding: float = 0.0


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
) -> PlanResult:
    """Plan a collision-free joint trajectory from ``start_q`` to a grasp of the object.

    ``T_base_object`` (4, 4): the object in the base frame, [m]; ``grasps_from``: its TSR set (TSRs in
    the object frame) or a template (``Cylinder``/``Box`` from ``gmmgrasp.grasps``), which also gives
    the target obstacle unless ``target`` is passed. ``scene`` must not contain the target.
    """
    opts = options or PlanOptions()
    clock = _Clock(opts.time_budget)
    st = _Stats()
    q0 = _start(robot, start_q)
    T_obj = validate_transforms(T_base_object, "T_base_object")
    if T_obj.shape[0] != 1:
        raise InvalidInputError("T_base_object must be a single (4, 4) pose", field="T_base_object")
    T_obj = T_obj[0]
    if target is None and isinstance(grasps_from, CylinderTemplate | BoxTemplate):
        target = target_from_template(grasps_from, T_obj)
    if table is None and opts.sampler != "uniform":
        raise InvalidInputError(f"sampler {opts.sampler!r} needs a reachability table", field="sampler")

    def result(reason: PlanFailure | None, message: str, checks: int, **plan: object) -> PlanResult:
        stats = PlanStatistics(**st.__dict__, collision_checks=checks, total_time=clock.now())
        return PlanResult(success=reason is None, reason=reason, message=message, statistics=stats, **plan)  # type: ignore[arg-type]  # plan fields by name

    if not robot.within_limits(q0[None])[0]:
        bad = [robot.joint_names[i] for i in np.flatnonzero((q0 < robot.lower) | (q0 > robot.upper))]
        return result("invalid_start", f"start configuration outside the joint limits: {', '.join(bad)}", 0)

    coll = opts.collision
    checker = CollisionChecker(robot, scene, target=target, options=coll)
    checkers = [checker]
    if checker.in_collision(q0):
        exact = CollisionChecker(
            robot, scene, target=target, options=coll.model_copy(update={"padding": 0.0, "self_padding": 0.0})
        )
        checkers.append(exact)
        if exact.in_collision(q0):
            names = sorted({n for p in exact.contacts(q0) for n in (p.first, p.second)})
            return result(
                "start_in_collision",
                f"start configuration in collision: {', '.join(names)}",
                _checks(checkers),
            )
        coll = exact.options  # free, but inside the margin: plan without padding
        checker = exact
    st.padding = coll.padding
    transit = _free_fn(checker, hand_target_contact=False)
    approach = _free_fn(checker, hand_target_contact=True)

    gripper = GripperChecker(robot, scene, target=target, options=coll) if opts.gripper_precheck else None
    kin = kinematics_for(robot)
    rng = np.random.default_rng(opts.seed)
    furthest = -1
    any_reachable = False
    off = np.eye(4)
    off[2, 3] = -opts.pregrasp_offset
    for rnd in range(opts.max_rounds):
        if clock.left() <= 0.0:
            return result("time_budget_exceeded", _budget_message(opts, st), _checks(checkers))
        # 1. grasps (a fresh draw per round)
        t = time.perf_counter()
        samples = _sample(
            robot, table, T_obj, grasps_from, opts, None if opts.seed is None else opts.seed + 7919 * rnd
        )
        st.sampling_time += time.perf_counter() - t
        st.rounds += 1
        st.candidates_sampled += len(samples)
        order = np.arange(len(samples))
        if opts.sampler != "uniform" and opts.skip_unreachable:
            order = order[samples.probability > 0.0]
        if opts.sampler != "uniform" and opts.grasp_order == "weighted" and order.size > 1:
            keys = weighted_sample_without_replacement(samples.probability[order], order.size, rng)
            order = order[keys]
        if order.size == 0:
            continue
        any_reachable = True
        for c0 in range(0, order.size, opts.ik_chunk):
            if clock.left() <= 0.0:
                return result("time_budget_exceeded", _budget_message(opts, st), _checks(checkers))
            chunk = order[c0 : c0 + opts.ik_chunk]
            # 1b. drop grasps whose wrist body (rigid with the TCP) collides at the grasp or the
            # pre-grasp: no IK solution of theirs can be free (checked per chunk, lazily)
            if gripper is not None:
                n_chunk = chunk.size
                hit = gripper.in_collision_batch(samples.T_base_tcp[chunk], hand_target_contact=True)
                if hit.any():
                    furthest = max(furthest, 1)
                chunk = chunk[~hit]
                if opts.pregrasp_offset > 0.0 and chunk.size:
                    T_pre = samples.T_base_tcp[chunk] @ off
                    hit = gripper.in_collision_batch(T_pre, hand_target_contact=False)
                    if hit.any():
                        furthest = max(furthest, 2)
                    chunk = chunk[~hit]
                st.gripper_rejections += n_chunk - chunk.size
                if chunk.size == 0:
                    continue
            # 2. IK, one batch per chunk, seeded from the start
            t = time.perf_counter()
            ik = kin.ik_batch(
                samples.T_base_tcp[chunk], seeds=np.tile(q0, (chunk.size, 1)), options=opts.ik, rng=rng
            )
            st.ik_time += time.perf_counter() - t
            st.ik_calls += int(chunk.size)
            st.ik_solutions += int(ik.success.sum())
            if st.time_to_first_ik is None and ik.success.any():
                st.time_to_first_ik = clock.now()
            for k, cand in enumerate(chunk):
                if clock.left() <= 0.0:
                    return result("time_budget_exceeded", _budget_message(opts, st), _checks(checkers))
                st.candidates_tried += 1
                T_grasp = samples.T_base_tcp[cand]
                if not ik.success[k]:
                    furthest = max(furthest, 0)
                    continue
                # 3. a collision-free goal
                q_goal = _free_goal(ik.q[k], T_grasp, approach, kin, opts, rng, st, robot)
                if q_goal is None:
                    st.goals_in_collision += 1
                    furthest = max(furthest, 1)
                    continue
                # 4. pre-grasp and straight approach
                approach_path = _approach(q_goal, T_grasp @ off, T_grasp, transit, approach, kin, opts, st)
                if approach_path is None:  # no IK for the pre-grasp or the approach line
                    furthest = max(furthest, 0)
                    continue
                if approach_path.shape[0] == 0:  # pre-grasp or approach in collision
                    st.approach_failures += 1
                    furthest = max(furthest, 2)
                    continue
                q_pre = approach_path[0]
                limit = min(opts.planning_time_per_goal, clock.left())
                if limit <= 0.0:
                    return result("time_budget_exceeded", _budget_message(opts, st), _checks(checkers))
                # 5. RRT-Connect; without a pre-grasp the path ends at the object, so the hand-contact
                # rule holds throughout
                st.planner_calls += 1
                path: JointPath = plan_rrt_connect(
                    robot.lower,
                    robot.upper,
                    transit if opts.pregrasp_offset > 0.0 else approach,
                    q0,
                    q_pre,
                    limit,
                    opts.rrt,
                )
                st.planning_time += path.planning_time + path.simplify_time
                if not path.success:
                    furthest = max(furthest, 3)
                    continue
                # 6. trajectory
                st.path_status = path.status
                waypoints = np.concatenate([path.waypoints, approach_path[1:]])
                trajectory = time_parameterize(
                    waypoints, robot.velocity_limits, robot.joint_names, opts.timing
                )
                grasp = ChosenGrasp(
                    T_base_tcp=T_grasp.copy(),
                    probability=float(samples.probability[cand]),
                    index=int(cand),
                    tsr_index=int(samples.tsr_index[cand]),
                    round=rnd,
                )
                return result(
                    None,
                    f"planned to grasp {int(cand)} of round {rnd} (p = {grasp.probability:.3f}), "
                    f"{path.status} path",
                    _checks(checkers, gripper),
                    grasp=grasp,
                    goal_q=q_goal,
                    pregrasp_q=q_pre,
                    waypoints=waypoints,
                    approach_index=int(path.waypoints.shape[0] - 1) if opts.pregrasp_offset > 0.0 else 0,
                    trajectory=trajectory,
                )
    if not any_reachable:
        return result(
            "no_reachable_grasp",
            f"none of the {st.candidates_sampled} sampled grasps is reachable according to the table",
            _checks(checkers, gripper),
        )
    reason = _STAGES[furthest] if furthest >= 0 else "ik_failed"
    messages = {
        "ik_failed": f"no IK solution for any of the {st.candidates_tried} grasps tried",
        "goal_in_collision": f"every IK solution of the {st.candidates_tried} grasps tried is in collision",
        "approach_in_collision": "no grasp with a collision-free pre-grasp and straight approach",
        "planning_timeout": f"RRT-Connect found no path within {opts.planning_time_per_goal:g} s per goal",
    }
    return result(reason, messages[reason], _checks(checkers, gripper))


def _free_fn(checker: CollisionChecker, *, hand_target_contact: bool) -> Callable[[FloatArray], bool]:
    """``q -> free`` under one target rule (the checker switches its rule only when it changes)."""

    def free(q: FloatArray) -> bool:
        checker.set_hand_target_contact(hand_target_contact)
        return not checker.in_collision(q)

    return free


def _checks(checkers: list[CollisionChecker], gripper: GripperChecker | None = None) -> int:
    return sum(c.n_checks for c in checkers) + (gripper.n_checks if gripper is not None else 0)


def _budget_message(opts: PlanOptions, st: _Stats) -> str:
    return f"time budget of {opts.time_budget:g} s spent after {st.candidates_tried} grasps"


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
    seed: int | None,
) -> GraspSamples:
    if table is not None:
        return sample_grasps(
            robot,
            table,
            T_obj,
            grasps_from,
            opts.n_grasps,
            opts.sampler,
            seed=seed,
            options=opts.sampler_options,
        )
    # No table: Berenson's uniform sampling, probabilities unknown (NaN).
    tsr_set = resolve_tsr_set(grasps_from, robot)
    rng = np.random.default_rng(seed)
    idx, d = tsr_set.sample_displacements(opts.n_grasps, rng)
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
    st: _Stats,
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
    transit: Callable[[FloatArray], bool],
    approach: Callable[[FloatArray], bool],
    kin: ArmKinematics,
    opts: PlanOptions,
    st: _Stats,
) -> FloatArray | None:
    """Approach waypoints ``(M, dof)`` from the pre-grasp to ``q_goal`` (just ``q_goal`` without one).

    ``None``: no IK solution for the pre-grasp or along the line; an empty array: in collision.
    """
    if opts.pregrasp_offset <= 0.0:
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
        line = _ik_line(q_pre, q_goal, T_pre, T_grasp, kin, opts, st)
        if line is None or not _on_line(line, T_pre, T_grasp, kin, opts):
            return None
        path = line
    for a, b in itertools.pairwise(path):
        free, _ = straight_line_free(approach, a, b, opts.rrt.resolution)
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
    kin: ArmKinematics,
    opts: PlanOptions,
    st: _Stats,
) -> FloatArray | None:
    """Joint waypoints from IK every ``approach_step`` along the line, each seeded from the last."""
    n = max(int(np.ceil(opts.pregrasp_offset / opts.approach_step)), 1)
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
