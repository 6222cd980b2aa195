"""FK, Jacobian and IK of ``ArmKinematics`` checked against pinocchio on every shipped robot."""

from __future__ import annotations

from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pinocchio as pin
import pytest
from pydantic import ValidationError
from scipy.spatial.transform import Rotation

from gmmgrasp.errors import InvalidInputError
from gmmgrasp.kinematics import ArmKinematics, IKOptions, kinematics_for
from gmmgrasp.robots import Robot


def pin_fk(robot: Robot, Q: np.ndarray) -> np.ndarray:
    """The oracle: pinocchio frame FK of the TCP, moved from world into the base frame."""
    data = robot.model.createData()
    T_base_world = np.linalg.inv(robot.T_world_base)
    out = np.empty((len(Q), 4, 4))
    for i, q in enumerate(Q):
        pin.framesForwardKinematics(robot.model, data, q)
        out[i] = T_base_world @ data.oMf[robot.tcp_frame_id].homogeneous
    return out


def assert_solutions_valid(robot: Robot, T_target: np.ndarray, q: np.ndarray, opts: IKOptions) -> None:
    T = pin_fk(robot, q)
    dp, dr = ArmKinematics.pose_error(T, T_target)
    assert np.all(dp <= opts.position_tolerance), dp.max()
    assert np.all(dr <= opts.orientation_tolerance), dr.max()
    assert np.all(robot.within_limits(q, tol=0.0))


@pytest.fixture(scope="module")
def kin_any(any_robot: Robot) -> ArmKinematics:
    return kinematics_for(any_robot)


def test_fk_batch_equals_single_equals_pinocchio(any_robot: Robot, kin_any: ArmKinematics) -> None:
    Q = any_robot.random_configurations(64, np.random.default_rng(0))
    Q[0] = any_robot.home
    T_batch = kin_any.fk_batch(Q)
    T_single = np.stack([kin_any.fk(q) for q in Q])
    np.testing.assert_allclose(T_batch, T_single, atol=1e-14)
    np.testing.assert_allclose(T_batch, pin_fk(any_robot, Q), atol=1e-12)


def test_jacobian_matches_pinocchio_and_finite_differences(any_robot: Robot, kin_any: ArmKinematics) -> None:
    model = any_robot.model
    data = model.createData()
    R_base_world = np.linalg.inv(any_robot.T_world_base)[:3, :3]
    eps = 1e-6
    for q in any_robot.random_configurations(10, np.random.default_rng(1)):
        J = kin_any.jacobian(q)
        assert J.shape == (6, any_robot.dof)
        pin.computeJointJacobians(model, data, q)
        pin.updateFramePlacements(model, data)
        J_world = pin.getFrameJacobian(model, data, any_robot.tcp_frame_id, pin.LOCAL_WORLD_ALIGNED)
        J_pin = np.vstack([R_base_world @ J_world[:3], R_base_world @ J_world[3:]])
        np.testing.assert_allclose(J, J_pin, atol=1e-12)
        # Finite differences: linear rows from the position, angular rows from log(R+ R-^T)/2eps.
        for k in range(any_robot.dof):
            dq = np.zeros(any_robot.dof)
            dq[k] = eps
            Tp, Tm = kin_any.fk(q + dq), kin_any.fk(q - dq)
            np.testing.assert_allclose((Tp[:3, 3] - Tm[:3, 3]) / (2 * eps), J[:3, k], atol=1e-7)
            w = Rotation.from_matrix(Tp[:3, :3] @ Tm[:3, :3].T).as_rotvec() / (2 * eps)
            np.testing.assert_allclose(w, J[3:, k], atol=1e-7)


def test_ik_batch_reaches_fk_targets_within_tolerance_and_limits(
    any_robot: Robot, kin_any: ArmKinematics
) -> None:
    rng = np.random.default_rng(2)
    Q = any_robot.random_configurations(200, rng)
    T = kin_any.fk_batch(Q)
    opts = IKOptions()
    res = kin_any.ik_batch(T, options=opts, rng=3)  # seeds: home, then random; never the true q
    assert len(res) == 200
    assert res.success.mean() >= 0.98
    assert_solutions_valid(any_robot, T[res.success], res.q[res.success], opts)
    assert np.all(res.position_error[res.success] <= opts.position_tolerance)
    assert np.all(any_robot.within_limits(res.q, tol=0.0))  # failed rows too
    assert np.all(res.iterations <= opts.max_total_iterations)
    assert np.all(res.restarts <= opts.max_restarts)


def test_single_ik_matches_tolerances_and_reports_errors(any_robot: Robot, kin_any: ArmKinematics) -> None:
    rng = np.random.default_rng(4)
    opts = IKOptions(position_tolerance=1e-5, orientation_tolerance=1e-4)
    for q_true in any_robot.random_configurations(10, rng):
        T = kin_any.fk(q_true)
        r = kin_any.ik(T, options=opts, rng=rng)
        assert r.success
        assert r.q.shape == (any_robot.dof,)
        assert_solutions_valid(any_robot, T[None], r.q[None], opts)
        dp, dr = ArmKinematics.pose_error(pin_fk(any_robot, r.q[None]), T)
        assert r.position_error == pytest.approx(dp[0], abs=1e-9)
        assert r.orientation_error == pytest.approx(dr[0], abs=1e-9)


def test_seed_near_the_solution_converges_in_a_few_iterations(
    any_robot: Robot, kin_any: ArmKinematics
) -> None:
    rng = np.random.default_rng(5)
    q_true = any_robot.random_configurations(1, rng)[0]
    q_true = np.clip(q_true, any_robot.lower + 0.2, any_robot.upper - 0.2)
    T = kin_any.fk(q_true)
    r = kin_any.ik(T, seed=q_true + 0.05)
    assert r.success and r.restarts == 0 and r.iterations <= 10
    # a seed that is already a solution costs no iteration
    r0 = kin_any.ik(T, seed=q_true)
    assert r0.success and r0.iterations == 0
    np.testing.assert_array_equal(r0.q, q_true)
    rb = kin_any.ik_batch(np.stack([T, T]), seeds=np.stack([q_true, q_true + 0.05]))
    assert rb.success.all() and rb.iterations[0] == 0


def test_seed_outside_the_limits_is_clipped(panda: Robot) -> None:
    kin = kinematics_for(panda)
    T = kin.fk(panda.home)
    r = kin.ik(T, seed=panda.upper + 1.0, rng=0)
    assert r.success
    assert panda.within_limits(r.q[None], tol=0.0)[0]


def test_kinematics_cached_per_model_hash(any_robot: Robot) -> None:
    kin = kinematics_for(any_robot)
    assert kin.robot is any_robot and kin.dof == any_robot.dof
    assert kinematics_for(any_robot) is kin


def test_ik_is_deterministic_for_a_seed(panda: Robot) -> None:
    kin = kinematics_for(panda)
    T = kin.fk_batch(panda.random_configurations(50, np.random.default_rng(6)))
    a = kin.ik_batch(T, rng=11)
    b = kin.ik_batch(T, rng=11)
    np.testing.assert_array_equal(a.q, b.q)
    np.testing.assert_array_equal(a.iterations, b.iterations)
    g1 = kin.ik_batch(T, rng=np.random.default_rng(7))
    g2 = kin.ik_batch(T, rng=np.random.default_rng(7))
    np.testing.assert_array_equal(g1.q, g2.q)
    # pose i's answer depends on (seed, i) only: the single solve of row 0 agrees with the batch
    s = kin.ik(T[0], rng=11)
    np.testing.assert_array_equal(s.q, a.q[0])
    # restarts do draw from the seed: a hard pose solved from a random-only start differs by seed
    hard = kin.ik_batch(T, seeds=np.tile(panda.lower, (50, 1)), rng=1)
    other = kin.ik_batch(T, seeds=np.tile(panda.lower, (50, 1)), rng=2)
    assert not np.array_equal(hard.q, other.q)


def test_threads_share_one_instance_safely(panda: Robot) -> None:
    kin = kinematics_for(panda)
    assert kinematics_for(panda) is kin
    T = kin.fk_batch(panda.random_configurations(40, np.random.default_rng(8)))
    serial = [kin.ik_batch(T[i::4], rng=i).q for i in range(4)]
    with ThreadPoolExecutor(max_workers=4) as pool:
        threaded = list(pool.map(lambda i: kin.ik_batch(T[i::4], rng=i).q, range(4)))
    for a, b in zip(serial, threaded, strict=True):
        np.testing.assert_array_equal(a, b)


def test_unreachable_poses_fail_within_the_budget(any_robot: Robot, kin_any: ArmKinematics) -> None:
    far = np.eye(4)
    far[:3, 3] = kin_any.chain.reach_center + np.array([3.0 * any_robot.reach_radius(), 0.0, 0.0])
    r = kin_any.ik(far)
    assert not r.success and r.iterations == 0  # outside the reach ball: no iteration spent
    assert any_robot.within_limits(r.q[None], tol=0.0)[0]
    # So far away that the squared error overflows: still a configuration within the limits.
    absurd = np.eye(4)
    absurd[0, 3] = 1e290
    r = kin_any.ik(absurd)
    assert not r.success and any_robot.within_limits(r.q[None], tol=0.0)[0]

    # Random poses inside the reach ball: many unreachable; each stops within the hard budget.
    rng = np.random.default_rng(9)
    n = 100
    d = rng.normal(size=(n, 3))
    d *= (any_robot.reach_radius() * rng.uniform(0.8, 1.0, size=n) / np.linalg.norm(d, axis=1))[:, None]
    T = np.tile(np.eye(4), (n, 1, 1))
    T[:, :3, 3] = kin_any.chain.reach_center + d
    T[:, :3, :3] = Rotation.random(n, random_state=10).as_matrix()
    cheap = IKOptions.table_build()
    res = kin_any.ik_batch(T, options=cheap, rng=0)
    assert (~res.success).sum() > n // 2
    assert np.all(res.iterations <= cheap.max_total_iterations)
    assert np.all(res.restarts <= cheap.max_restarts)
    assert np.all(res.position_error[~res.success] > 0)
    ok = res.success
    if ok.any():
        assert_solutions_valid(any_robot, T[ok], res.q[ok], cheap)


def test_empty_batch(panda: Robot) -> None:
    kin = kinematics_for(panda)
    res = kin.ik_batch(np.zeros((0, 4, 4)))
    assert len(res) == 0 and res.q.shape == (0, panda.dof)
    assert kin.fk_batch(np.zeros((0, panda.dof))).shape == (0, 4, 4)


def _bad_rotation() -> np.ndarray:
    T = np.eye(4)
    T[0, 0] = 1.1
    return T


@pytest.mark.parametrize(
    ("call", "match"),
    [
        (lambda k: k.ik(np.full((4, 4), np.nan)), "NaN"),
        (lambda k: k.ik(np.eye(3)), "shape"),
        (lambda k: k.ik(np.eye(4)[None]), "shape"),
        (lambda k: k.ik(_bad_rotation()), "not a rotation"),
        (lambda k: k.ik(np.diag([1.0, 1.0, -1.0, 1.0])), "not a rotation"),
        (lambda k: k.ik(np.eye(4), seed=np.zeros(3)), "seed"),
        (lambda k: k.ik(np.eye(4), seed=np.full(7, np.inf)), "seed"),
        (lambda k: k.ik(np.eye(4), rng="abc"), "rng"),
        (lambda k: k.ik_batch(np.ones((2, 4, 4))), "rotation"),
        (lambda k: k.ik_batch(np.tile(np.eye(4), (2, 1, 1)), seeds=np.zeros((3, 7))), "seeds"),
        (lambda k: k.ik_batch(np.tile(np.eye(4), (2, 1, 1)), seeds=np.zeros((2, 6))), "seeds"),
        (lambda k: k.fk(np.zeros(6)), "shape"),
        (lambda k: k.fk([np.nan] * 7), "NaN"),
        (lambda k: k.fk_batch(np.zeros((2, 8))), "shape"),
        (lambda k: k.jacobian("abc"), "numeric"),
        (lambda k: k.pose_error(np.eye(4), np.zeros((2, 4, 4))), "differ"),
    ],
)
def test_bad_input_raises_invalid_input(panda: Robot, call: object, match: str) -> None:
    kin = kinematics_for(panda)
    with pytest.raises(InvalidInputError, match=match):
        call(kin)  # type: ignore[operator]  # the parametrised callable is typed object


def test_options_validate() -> None:
    with pytest.raises(ValidationError):
        IKOptions(position_tolerance=0.0)
    with pytest.raises(ValidationError):
        IKOptions(min_damping=1.0, initial_damping=0.1)
    with pytest.raises(ValidationError):
        IKOptions(max_restart=3)  # type: ignore[call-arg]  # typo: extra fields are refused
    cheap = IKOptions.table_build()
    assert cheap.max_total_iterations < IKOptions.planning().max_total_iterations
    assert IKOptions.table_build(max_restarts=2).max_restarts == 2
