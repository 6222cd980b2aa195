"""Samplers on a real table: poses inside their TSRs, determinism, probabilities, gmm beats uniform."""

from __future__ import annotations

import numpy as np
import pytest

from gmmgrasp.grasps import (
    PAPER_CAN,
    SamplerOptions,
    TSRSet,
    sample_gmm,
    sample_paper,
    sample_uniform,
    weighted_sample_without_replacement,
)
from gmmgrasp.grasps.samplers import GraspSamples
from gmmgrasp.kinematics import IKOptions, kinematics_for
from gmmgrasp.robots import Robot
from gmmgrasp.se3 import invert_transforms
from gmmgrasp.tables import ReachabilityTable

SAMPLERS = {"uniform": sample_uniform, "gmm": sample_gmm, "paper": sample_paper}


def _draw(
    name: str, tsrs: TSRSet, T_obj: np.ndarray, n: int, table: ReachabilityTable, seed: int
) -> GraspSamples:
    return SAMPLERS[name](tsrs, T_obj, n, table, np.random.default_rng(seed))


@pytest.fixture(scope="module")
def can_tsrs(panda: Robot) -> TSRSet:
    return PAPER_CAN.tsr_set(panda.spec.gripper)


@pytest.mark.parametrize("name", list(SAMPLERS))
def test_sampled_poses_lie_inside_their_tsr(
    name: str, can_tsrs: TSRSet, can_table: ReachabilityTable, can_pose: np.ndarray
) -> None:
    g = _draw(name, can_tsrs, can_pose, 300, can_table, 0)
    assert len(g) == 300 and g.sampler == name
    T_obj_tcp = invert_transforms(can_pose[None])[0] @ g.T_base_tcp
    for k, tsr in enumerate(can_tsrs.tsrs):
        sel = g.tsr_index == k
        assert tsr.contains(T_obj_tcp[sel]).all()
    # the displacement reproduces the pose
    np.testing.assert_allclose(
        can_tsrs.displacements_to_transforms(g.tsr_index, g.displacement, can_pose),
        g.T_base_tcp,
        atol=1e-12,
    )


@pytest.mark.parametrize("name", list(SAMPLERS))
def test_samplers_are_deterministic_for_a_seed(
    name: str, can_tsrs: TSRSet, can_table: ReachabilityTable, can_pose: np.ndarray
) -> None:
    a = _draw(name, can_tsrs, can_pose, 50, can_table, 11)
    b = _draw(name, can_tsrs, can_pose, 50, can_table, 11)
    c = _draw(name, can_tsrs, can_pose, 50, can_table, 12)
    np.testing.assert_array_equal(a.T_base_tcp, b.T_base_tcp)
    np.testing.assert_array_equal(a.probability, b.probability)
    np.testing.assert_array_equal(a.tsr_index, b.tsr_index)
    assert not np.array_equal(a.T_base_tcp, c.T_base_tcp)


@pytest.mark.parametrize("name", list(SAMPLERS))
def test_probabilities_are_the_tables_and_lie_in_unit_interval(
    name: str, can_tsrs: TSRSet, can_table: ReachabilityTable, can_pose: np.ndarray
) -> None:
    g = _draw(name, can_tsrs, can_pose, 200, can_table, 3)
    assert np.all((g.probability >= 0.0) & (g.probability <= 1.0))
    q = can_table.query(g.T_base_tcp)
    np.testing.assert_allclose(g.probability, q.probability)
    np.testing.assert_allclose(g.density, q.density)
    assert g.in_workspace.all()


def test_gmm_orders_reachable_first_and_beats_uniform(
    panda: Robot, can_tsrs: TSRSet, can_table: ReachabilityTable, can_pose: np.ndarray
) -> None:
    uni = sample_uniform(can_tsrs, can_pose, 300, can_table, np.random.default_rng(5))
    gmm = sample_gmm(can_tsrs, can_pose, 300, can_table, np.random.default_rng(5))
    assert np.all(np.diff(gmm.probability) <= 0.0)
    assert gmm.n_candidates == 300 * SamplerOptions().candidates_per_grasp
    assert gmm.probability.mean() > uni.probability.mean() + 0.1
    # the point of it all, judged by IK (the oracle), not by the table
    kin = kinematics_for(panda)
    ok_uni = kin.ik_batch(uni.T_base_tcp, options=IKOptions.planning(), rng=0).success
    ok_gmm = kin.ik_batch(gmm.T_base_tcp, options=IKOptions.planning(), rng=0).success
    assert 0.3 < ok_uni.mean() < 0.9, "the test position should be partly reachable"
    assert ok_gmm.mean() > ok_uni.mean() + 0.1
    # reachable first: the first tenth of the gmm grasps solves at least as often as the whole draw
    assert ok_gmm[:30].mean() >= ok_gmm.mean()


def test_gmm_candidate_count_is_bounded(
    can_tsrs: TSRSet, can_table: ReachabilityTable, can_pose: np.ndarray
) -> None:
    opts = SamplerOptions(candidates_per_grasp=50, min_candidates=10, max_candidates=1000)
    g = sample_gmm(can_tsrs, can_pose, 100, can_table, np.random.default_rng(0), opts)
    assert g.n_candidates == 1000 and len(g) == 100
    g = sample_gmm(can_tsrs, can_pose, 3, can_table, np.random.default_rng(0), opts)
    assert g.n_candidates == 150
    # more grasps than the candidate cap: every candidate is returned
    g = sample_gmm(
        can_tsrs, can_pose, 30, can_table, np.random.default_rng(0), SamplerOptions(max_candidates=1)
    )
    assert g.n_candidates == 30 and len(np.unique(g.T_base_tcp.reshape(30, 16), axis=0)) == 30


def test_weighted_sampling_without_replacement() -> None:
    rng = np.random.default_rng(0)
    w = np.array([0.0, 1.0, 2.0, 3.0, 4.0, 0.0])
    firsts = np.array([weighted_sample_without_replacement(w, 1, rng)[0] for _ in range(20000)])
    freq = np.bincount(firsts, minlength=6) / firsts.size
    np.testing.assert_allclose(freq, w / w.sum(), atol=0.015)
    picks = weighted_sample_without_replacement(w, 6, rng)
    assert sorted(picks.tolist()) == list(range(6))
    assert set(picks[:4].tolist()) == {1, 2, 3, 4}  # zero weights only after every positive one
    zeros = [weighted_sample_without_replacement(np.zeros(10), 3, rng).tolist() for _ in range(5)]
    assert len({tuple(z) for z in zeros}) > 1  # all-zero weights: a random choice, not a fixed one


def test_paper_sampler_draws_from_the_object_voxel_and_falls_back_outside(
    can_tsrs: TSRSet, can_table: ReachabilityTable, can_pose: np.ndarray
) -> None:
    g = sample_paper(can_tsrs, can_pose, 100, can_table, np.random.default_rng(0))
    assert g.n_fallback == 0 and g.n_candidates > 0
    far = can_pose.copy()
    far[:3, 3] = [0.2, -0.5, 0.9]  # outside this table's grid: no mixture to draw from
    g = sample_paper(can_tsrs, far, 20, can_table, np.random.default_rng(0))
    assert g.n_fallback == 20 and not g.in_workspace.any()
    np.testing.assert_array_equal(g.probability, 0.0)
    tight = SamplerOptions(paper_angle_tolerance=1e-6, paper_max_rounds=1, paper_draws_per_round=50)
    g = sample_paper(can_tsrs, can_pose, 20, can_table, np.random.default_rng(0), tight)
    assert g.n_fallback == 20


def test_probability_exponent_tempers_towards_reachable(
    can_tsrs: TSRSet, can_table: ReachabilityTable, can_pose: np.ndarray
) -> None:
    def mean_p(exponent: float) -> float:
        opts = SamplerOptions(probability_exponent=exponent)
        return float(
            sample_gmm(can_tsrs, can_pose, 200, can_table, np.random.default_rng(9), opts).probability.mean()
        )

    flat, proportional, tempered = mean_p(0.0), mean_p(1.0), mean_p(4.0)
    assert flat + 0.05 < proportional < tempered
