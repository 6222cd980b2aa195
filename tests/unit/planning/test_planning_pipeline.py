"""plan_grasp end to end on a real table: success re-validated independently; every failure a reason."""

from __future__ import annotations

import numpy as np
import pytest

from gmmgrasp.collision import Box, Cylinder, Scene, Sphere
from gmmgrasp.collision.scene import pose_matrix
from gmmgrasp.errors import InvalidInputError, LimitExceededError
from gmmgrasp.grasps import PAPER_CAN, TSR, TSRSet, template_tsr_set
from gmmgrasp.planning.pipeline import PlanFailure, PlanOptions, PlanResult, plan_grasp, target_from_template
from gmmgrasp.planning.validation import tcp_pose_pinocchio, validate_plan
from gmmgrasp.robots import Robot
from gmmgrasp.tables import ReachabilityTable

FOLDED = np.array([0.0, 0.0, 0.0, -3.0, 0.0, 0.5, 0.0])


def _top_grasp_tsr(can_height: float) -> TSRSet:
    """One fixed top-down grasp, TCP 2 cm below the can's top (a hand-built TSR, no template)."""
    Tw_e = np.eye(4)
    Tw_e[:3, :3] = np.diag([-1.0, 1.0, -1.0])  # approach (TCP z) straight down
    return TSRSet.from_tsrs(
        [TSR.from_arrays(pose_matrix([0, 0, can_height / 2 - 0.02]), Tw_e, np.zeros((6, 2)))]
    )


def _check_valid(robot: Robot, scene: Scene, T_obj: np.ndarray, tsr_set: TSRSet, res: PlanResult) -> None:
    assert res.success and res.reason is None, res.message
    assert res.trajectory is not None and res.grasp is not None and res.goal_q is not None
    target = target_from_template(PAPER_CAN, T_obj)
    report = validate_plan(robot, scene, robot.home, T_obj, tsr_set, res, target=target)
    assert report.valid, report.problems
    assert report.states_checked > 10


def test_gmm_plan_on_a_table_is_valid(
    panda: Robot, plan_table: ReachabilityTable, table_scene: Scene, can_pose: np.ndarray
) -> None:
    res = plan_grasp(panda, plan_table, table_scene, panda.home, can_pose, PAPER_CAN)
    _check_valid(panda, table_scene, can_pose, template_tsr_set(PAPER_CAN, panda.spec.gripper), res)
    s = res.statistics
    assert s.candidates_sampled == 32 and 1 <= s.candidates_tried <= 32
    assert s.ik_calls >= s.candidates_tried and s.time_to_first_ik is not None
    assert 0.0 < s.time_to_first_ik <= s.total_time and s.collision_checks > 0
    assert res.grasp is not None and res.grasp.probability > 0.0 and res.trajectory is not None
    # the trajectory ends at the grasp: pinocchio FK of the goal is the grasp pose (IK tolerance)
    T = tcp_pose_pinocchio(panda, res.trajectory.positions[-1])
    assert np.linalg.norm(T[:3, 3] - res.grasp.T_base_tcp[:3, 3]) < 1.5e-3
    # the final approach is a straight line along the TCP's z, pregrasp_offset long
    assert res.approach_index is not None and res.waypoints is not None and res.pregrasp_q is not None
    T_pre = tcp_pose_pinocchio(panda, res.pregrasp_q)
    assert np.linalg.norm(T_pre[:3, 3] - T[:3, 3]) == pytest.approx(0.08, abs=3e-3)


def test_deterministic_for_a_seed(
    panda: Robot, plan_table: ReachabilityTable, table_scene: Scene, can_pose: np.ndarray
) -> None:
    a = plan_grasp(panda, plan_table, table_scene, panda.home, can_pose, PAPER_CAN, PlanOptions(seed=5))
    b = plan_grasp(panda, plan_table, table_scene, panda.home, can_pose, PAPER_CAN, PlanOptions(seed=5))
    assert a.success and b.success and a.grasp is not None and b.grasp is not None
    assert a.goal_q is not None and b.goal_q is not None
    assert a.grasp.index == b.grasp.index and np.array_equal(a.goal_q, b.goal_q)


def test_plan_around_obstacles_with_a_hand_built_tsr(
    panda: Robot, table_top: Box, can_pose: np.ndarray
) -> None:
    """No table (uniform sampling), a fixed top grasp, boxes around the can; the path stays valid."""
    tsr_set = _top_grasp_tsr(PAPER_CAN.height)
    p = can_pose[:3, 3]
    boxes = tuple(
        Box(
            np.array([0.04, 0.04, 0.25]),
            pose_matrix(p + np.array([0.15 * np.cos(a), 0.15 * np.sin(a), 0.07])),
        )
        for a in (0.5, 2.5, 4.5)
    )
    scene = Scene((table_top, *boxes, Box(np.array([0.3, 0.05, 0.4]), pose_matrix([0.3, 0.4, 0.3]))))
    res = plan_grasp(
        panda, None, scene, panda.home, can_pose, tsr_set, PlanOptions(sampler="uniform", n_grasps=4),
        target=target_from_template(PAPER_CAN, can_pose),
    )  # fmt: skip
    _check_valid(panda, scene, can_pose, tsr_set, res)


def test_start_in_collision(
    panda: Robot, plan_table: ReachabilityTable, table_scene: Scene, can_pose: np.ndarray
) -> None:
    res = plan_grasp(panda, plan_table, table_scene, FOLDED, can_pose, PAPER_CAN)
    assert not res.success and res.reason == "start_in_collision" and "panda_hand" in res.message
    assert res.trajectory is None and res.grasp is None
    on_box = Scene((Sphere(0.1, pose_matrix(tcp_pose_pinocchio(panda, panda.home)[:3, 3])),))
    assert (
        plan_grasp(panda, plan_table, on_box, panda.home, can_pose, PAPER_CAN).reason == "start_in_collision"
    )


def test_start_outside_limits(
    panda: Robot, plan_table: ReachabilityTable, table_scene: Scene, can_pose: np.ndarray
) -> None:
    q = panda.home.copy()
    q[3] = 0.5
    res = plan_grasp(panda, plan_table, table_scene, q, can_pose, PAPER_CAN)
    assert res.reason == "invalid_start" and "panda_joint4" in res.message


def test_unreachable_object(panda: Robot, plan_table: ReachabilityTable, table_scene: Scene) -> None:
    far = pose_matrix([2.5, 0.0, 0.06])
    res = plan_grasp(panda, plan_table, table_scene, panda.home, far, PAPER_CAN)
    assert not res.success and res.reason == "no_reachable_grasp"
    # the table answered: every grasp is outside the modelled workspace, so not even the defensive
    # uniform share is worth an IK call, and the search stops after two empty rounds
    assert res.statistics.ik_calls == 0 and res.statistics.rounds == 2
    assert res.statistics.uniform_candidates > 0 and not res.statistics.budget_exhausted
    res = plan_grasp(
        panda,
        plan_table,
        table_scene,
        panda.home,
        far,
        PAPER_CAN,
        PlanOptions(sampler="uniform", n_grasps=8, max_rounds=3),
    )
    # uniform tries every grasp: rounds of 8, 16 and 32 (round_growth 2)
    assert res.reason == "ik_failed" and res.statistics.ik_calls == 56 and res.statistics.rounds == 3
    assert res.statistics.ik_failures == 56


def test_goal_in_collision(
    panda: Robot, plan_table: ReachabilityTable, table_top: Box, can_pose: np.ndarray
) -> None:
    # the can is inside it
    cage = Box(np.array([0.25, 0.25, 0.3]), pose_matrix(can_pose[:3, 3] + [0.0, 0.0, 0.1]))
    res = plan_grasp(panda, plan_table, Scene((table_top, cage)), panda.home, can_pose, PAPER_CAN)
    assert not res.success and res.reason == "grasp_in_collision"
    # the wrist body alone hits the cage at every grasp: no IK is spent at all, and the reason says so
    st = res.statistics
    assert st.gripper_rejections > 0 and st.ik_calls == 0 and st.planner_calls == 0
    # every candidate the table does not rule out was pre-checked, over every round the budget allowed
    assert 0 < st.gripper_rejections <= st.candidates_sampled and st.candidates_tried == 0
    assert "hand alone collides" in res.message
    # without the pre-check the same answer comes from IK and the full goal check
    res = plan_grasp(
        panda, plan_table, Scene((table_top, cage)), panda.home, can_pose, PAPER_CAN,
        PlanOptions(gripper_precheck=False, max_rounds=1),
    )  # fmt: skip
    assert res.reason == "goal_in_collision" and res.statistics.goals_in_collision > 0


def test_approach_in_collision(panda: Robot, table_top: Box, can_pose: np.ndarray) -> None:
    """A ball on the approach line, above the grasp: the goal is free, the way down is not."""
    tsr_set = _top_grasp_tsr(PAPER_CAN.height)
    T_grasp_z = can_pose[2, 3] + PAPER_CAN.height / 2 - 0.02
    ball = Sphere(0.02, pose_matrix([can_pose[0, 3], can_pose[1, 3], T_grasp_z + 0.35]))
    target = target_from_template(PAPER_CAN, can_pose)
    # one pre-grasp offset only (no shorter ones tried), two rounds
    opts = PlanOptions(
        sampler="uniform", n_grasps=4, pregrasp_offset=0.3, min_pregrasp_offset=0.3, max_rounds=2
    )
    res = plan_grasp(
        panda, None, Scene((table_top, ball)), panda.home, can_pose, tsr_set, opts, target=target
    )
    assert not res.success and res.reason == "grasp_in_collision"
    st = res.statistics
    assert st.gripper_rejections == st.candidates_sampled and st.ik_calls == 0  # the wrist at the pre-grasp
    no_precheck = opts.model_copy(update={"gripper_precheck": False, "max_rounds": 1})
    res = plan_grasp(
        panda, None, Scene((table_top, ball)), panda.home, can_pose, tsr_set, no_precheck, target=target
    )
    assert res.reason == "approach_in_collision" and res.statistics.approach_failures == 4
    ok = plan_grasp(panda, None, Scene((table_top,)), panda.home, can_pose, tsr_set, opts, target=target)
    assert ok.success


def test_planning_timeout_and_budget(panda: Robot, table_top: Box, can_pose: np.ndarray) -> None:
    """A ball on the straight way from home to the pre-grasp: RRT-Connect needs more than 1 us."""
    tsr_set = _top_grasp_tsr(PAPER_CAN.height)
    target = target_from_template(PAPER_CAN, can_pose)
    scene = Scene((table_top, Sphere(0.05, pose_matrix([0.42, 0.05, 0.25]))))
    # 1 us per try, and retries never longer: every goal that passes its checks runs out of time
    opts = PlanOptions(
        sampler="uniform",
        n_grasps=2,
        planning_time_per_goal=1e-6,
        max_planning_time_per_goal=1e-6,
        max_rounds=3,
    )
    res = plan_grasp(panda, None, scene, panda.home, can_pose, tsr_set, opts, target=target)
    assert not res.success and res.reason == "planning_timeout", res.message
    st = res.statistics
    assert st.planner_calls > st.planner_failures >= 1  # pooled goals were tried again
    # with retries allowed to grow (doubling from 1 us), the same search finds the path
    grown = plan_grasp(
        panda, None, scene, panda.home, can_pose, tsr_set,
        opts.model_copy(update={"max_planning_time_per_goal": 1.0, "max_rounds": 64}), target=target,
    )  # fmt: skip
    assert grown.success, grown.message
    _check_valid(panda, scene, can_pose, tsr_set, grown)
    ok = plan_grasp(
        panda,
        None,
        scene,
        panda.home,
        can_pose,
        tsr_set,
        opts.model_copy(update={"planning_time_per_goal": 2.0}),
        target=target,
    )
    assert ok.success and ok.statistics.path_status == "exact"
    _check_valid(panda, scene, can_pose, tsr_set, ok)
    res = plan_grasp(
        panda,
        None,
        scene,
        panda.home,
        can_pose,
        tsr_set,
        opts.model_copy(update={"time_budget": 1e-6}),
        target=target,
    )
    assert res.reason == "time_budget_exceeded"


def test_without_pregrasp(
    panda: Robot, plan_table: ReachabilityTable, table_scene: Scene, can_pose: np.ndarray
) -> None:
    res = plan_grasp(
        panda, plan_table, table_scene, panda.home, can_pose, PAPER_CAN, PlanOptions(pregrasp_offset=0.0)
    )
    _check_valid(panda, table_scene, can_pose, template_tsr_set(PAPER_CAN, panda.spec.gripper), res)
    assert res.approach_index == 0


def test_bad_input_raises(
    panda: Robot, plan_table: ReachabilityTable, table_scene: Scene, can_pose: np.ndarray
) -> None:
    with pytest.raises(InvalidInputError):
        plan_grasp(panda, plan_table, table_scene, np.zeros(3), can_pose, PAPER_CAN)
    with pytest.raises(InvalidInputError):
        plan_grasp(panda, plan_table, table_scene, np.full(7, np.nan), can_pose, PAPER_CAN)
    with pytest.raises(InvalidInputError):
        plan_grasp(panda, plan_table, table_scene, panda.home, np.eye(3), PAPER_CAN)
    with pytest.raises(InvalidInputError):
        plan_grasp(panda, None, table_scene, panda.home, can_pose, PAPER_CAN)  # gmm needs a table
    with pytest.raises(InvalidInputError):
        Scene((Cylinder(-1.0, 0.1),))
    from gmmgrasp.collision import CollisionOptions, SceneLimits

    tight = PlanOptions(collision=CollisionOptions(padding=0.01, limits=SceneLimits(max_obstacles=0)))
    with pytest.raises(LimitExceededError):
        plan_grasp(panda, plan_table, table_scene, panda.home, can_pose, PAPER_CAN, tight)


def test_validation_catches_bad_plans(
    panda: Robot, plan_table: ReachabilityTable, table_scene: Scene, table_top: Box, can_pose: np.ndarray
) -> None:
    """The re-validator is not vacuous: a moved start, a new obstacle, a moved object all fail it."""
    res = plan_grasp(panda, plan_table, table_scene, panda.home, can_pose, PAPER_CAN)
    assert res.success and res.trajectory is not None
    tsr_set = template_tsr_set(PAPER_CAN, panda.spec.gripper)
    target = target_from_template(PAPER_CAN, can_pose)
    assert validate_plan(panda, table_scene, panda.home, can_pose, tsr_set, res, target=target).valid
    other_start = panda.home + 0.1
    report = validate_plan(panda, table_scene, other_start, can_pose, tsr_set, res, target=target)
    assert not report.valid and any("first point" in p for p in report.problems)
    mid = res.trajectory.positions[len(res.trajectory) // 3]
    blocker = Sphere(0.05, pose_matrix(tcp_pose_pinocchio(panda, mid)[:3, 3]))
    report = validate_plan(
        panda, Scene((table_top, blocker)), panda.home, can_pose, tsr_set, res, target=target
    )
    assert not report.valid and any("collision" in p for p in report.problems)
    moved = can_pose.copy()
    moved[0, 3] += 0.05
    report = validate_plan(panda, table_scene, panda.home, moved, tsr_set, res, target=target)
    assert not report.valid and any("TSR" in p for p in report.problems)
    failed = plan_grasp(panda, plan_table, table_scene, FOLDED, can_pose, PAPER_CAN)
    assert not validate_plan(panda, table_scene, FOLDED, can_pose, tsr_set, failed).valid


def test_a_blocked_pregrasp_falls_back_to_a_shorter_one(
    panda: Robot, table_top: Box, can_pose: np.ndarray
) -> None:
    """A ball above the grasp blocks the wrist at the 8 cm pre-grasp; at 4 cm it is free."""
    tsr_set = _top_grasp_tsr(PAPER_CAN.height)
    T_grasp_z = can_pose[2, 3] + PAPER_CAN.height / 2 - 0.02
    ball = Sphere(0.02, pose_matrix([can_pose[0, 3], can_pose[1, 3], T_grasp_z + 0.24]))
    target = target_from_template(PAPER_CAN, can_pose)
    scene = Scene((table_top, ball))
    opts = PlanOptions(sampler="uniform", n_grasps=4, max_rounds=1, time_budget=10.0, goal_pool=0)
    assert opts.pregrasp_offsets() == (0.08, 0.04, 0.02)
    res = plan_grasp(panda, None, scene, panda.home, can_pose, tsr_set, opts, target=target)
    # every grasp passes the wrist pre-check on its 4 cm pre-grasp and goes on to IK
    assert res.statistics.gripper_rejections == 0 and res.statistics.candidates_tried == 4
    if res.success:
        _check_valid(panda, scene, can_pose, tsr_set, res)
        assert res.grasp is not None and res.grasp.pregrasp_offset == pytest.approx(0.04)
    only_long = plan_grasp(
        panda, None, scene, panda.home, can_pose, tsr_set,
        opts.model_copy(update={"min_pregrasp_offset": 0.08}), target=target,
    )  # fmt: skip
    assert only_long.reason == "grasp_in_collision" and only_long.statistics.gripper_rejections == 4


def test_time_queued_before_the_call_counts_against_the_budget(
    panda: Robot, plan_table: ReachabilityTable, table_scene: Scene, can_pose: np.ndarray
) -> None:
    import time

    opts = PlanOptions(time_budget=0.5)
    late = plan_grasp(
        panda, plan_table, table_scene, panda.home, can_pose, PAPER_CAN, opts,
        received_at=time.perf_counter() - 0.6,
    )  # fmt: skip
    assert not late.success and late.reason == "time_budget_exceeded"
    assert late.statistics.queue_time >= 0.6 and late.statistics.budget_exhausted
    assert late.statistics.ik_calls == 0 and "queued" in late.message
    ok = plan_grasp(
        panda, plan_table, table_scene, panda.home, can_pose, PAPER_CAN, opts,
        received_at=time.perf_counter() - 0.01,
    )  # fmt: skip
    assert ok.success and 0.01 <= ok.statistics.queue_time < 0.5


def test_every_candidate_is_counted_at_the_stage_it_stopped(
    panda: Robot, plan_table: ReachabilityTable, table_top: Box, can_pose: np.ndarray
) -> None:
    cage = Box(np.array([0.25, 0.25, 0.3]), pose_matrix(can_pose[:3, 3] + [0.0, 0.0, 0.1]))
    res = plan_grasp(
        panda, plan_table, Scene((table_top, cage)), panda.home, can_pose, PAPER_CAN,
        PlanOptions(gripper_precheck=False, max_rounds=2),
    )  # fmt: skip
    st = res.statistics
    assert st.candidates_tried == st.ik_failures + st.goals_in_collision + st.approach_failures + (
        st.planner_failures
    )
    assert st.goals_in_collision > 0 and res.reason == "goal_in_collision"


def test_wire_statistics_mirror_the_domain_record() -> None:
    """operations.plan copies the record field for field; a field added on one side only fails here."""
    import dataclasses
    import typing

    from gmmgrasp import schemas
    from gmmgrasp.planning import PlanStatistics

    assert set(schemas.PlanStatistics.model_fields) == {f.name for f in dataclasses.fields(PlanStatistics)}
    assert set(typing.get_args(schemas.PlanReason)) == set(typing.get_args(PlanFailure))


def test_the_uniform_share_is_tried_outside_the_table_within_the_reach() -> None:
    """A false zero of the table costs time, not the grasp: a round's uniform share is tried wherever the
    arm might reach (its reach ball), also where the table has no model at all, from the first round on
    (MotionBenchMaker bins: cans below the base reachable only at the rim nearest the shoulder, where the
    build found nothing). Grasps beyond the reach ball are never tried."""
    from gmmgrasp.collision import Scene
    from gmmgrasp.grasps import Cylinder as CylinderTemplate
    from gmmgrasp.planning.clock import CallClock
    from gmmgrasp.planning.pipeline import PlanOptions, _GraspSearch
    from gmmgrasp.registry import load_registry
    from gmmgrasp.settings import DEFAULT_TABLES_DIR

    loaded = load_registry(DEFAULT_TABLES_DIR, ["panda"]).get("panda")
    robot, table = loaded.robot, loaded.table
    chain = loaded.kinematics.chain
    T_obj = np.eye(4)
    # a can whose grasps straddle the edge of the reach: some within the reach ball, some beyond it
    T_obj[:3, 3] = chain.reach_center + np.array([chain.reach_radius - 0.02, 0.0, 0.0])
    opts = PlanOptions(n_grasps=400, max_round_grasps=400)
    can = CylinderTemplate(0.03, 0.14)
    search = _GraspSearch(robot, table, Scene(), robot.home.copy(), T_obj, can, opts, CallClock(2.0), None)
    cands = search.draw(0)
    tried = np.zeros(len(cands.samples.probability), dtype=bool)
    tried[cands.order] = True
    d = np.linalg.norm(cands.samples.T_base_tcp[:, :3, 3] - chain.reach_center, axis=1)
    uniform, outside = cands.uniform, ~cands.samples.in_workspace
    assert np.any(uniform & outside & (d <= chain.reach_radius)), "the draw offers the case"
    assert np.all(tried[uniform & (d <= chain.reach_radius)])  # in the ball: tried, modelled or not
    assert not np.any(tried[uniform & outside & (d > chain.reach_radius)])  # beyond it: never

