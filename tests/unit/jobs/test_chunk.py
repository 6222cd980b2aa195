"""The chunk function: per-voxel determinism, sampling caps, and the build plan."""

from __future__ import annotations

import numpy as np
import pytest

from gmmgrasp.jobs.build import assemble, plan_build
from gmmgrasp.jobs.chunk import ChunkTask, collect_voxel, run_chunk, voxel_rng
from gmmgrasp.jobs.tiny import tiny_options
from gmmgrasp.kinematics import kinematics_for
from gmmgrasp.robots import Robot


def _task(index: int, voxels: np.ndarray, plan, options, robot: Robot) -> ChunkTask:  # type: ignore[no-untyped-def]  # the fixture yields an untyped (plan, options) tuple
    return ChunkTask(
        index,
        voxels,
        plan.grid.lower_corner(voxels),
        plan.grid.resolution,
        options.model_dump_json(),
        robot.model_hash,
    )


@pytest.fixture(scope="module")
def setup(panda: Robot):  # type: ignore[no-untyped-def]  # the fixture yields an untyped (plan, options) tuple
    options = tiny_options(
        "panda", samples=60, max_attempts=400, complement_samples=10, complement_max_attempts=200
    )
    plan = plan_build(panda, kinematics_for(panda), options)
    return options, plan


def test_plan_covers_candidates(setup, panda: Robot) -> None:  # type: ignore[no-untyped-def]  # the fixture yields an untyped (plan, options) tuple
    options, plan = setup
    assert np.all(plan.candidate <= plan.sampled)
    chunked = np.concatenate(plan.chunks)
    np.testing.assert_array_equal(chunked, np.flatnonzero(plan.candidate))
    assert all(len(c) <= options.chunk_size for c in plan.chunks)


def test_voxel_result_does_not_depend_on_its_chunk(setup, panda: Robot) -> None:  # type: ignore[no-untyped-def]  # the fixture yields an untyped (plan, options) tuple
    options, plan = setup
    v = np.flatnonzero(plan.candidate)[:3]
    together = run_chunk(_task(0, v, plan, options, panda))
    alone = run_chunk(_task(5, v[2:], plan, options, panda))
    for key in ("attempts", "reachable", "n_components", "weights", "means", "chol", "log_z", "ref_quat"):
        np.testing.assert_array_equal(together[key][2:], alone[key], err_msg=key)
    again = run_chunk(_task(0, v, plan, options, panda))
    for key in ("attempts", "weights", "chol", "c_weights"):
        np.testing.assert_array_equal(together[key], again[key])
    arrays, stats = assemble(plan, [together], options)
    assert stats["voxels_nonempty"] == int(np.count_nonzero(together["reachable"]))
    assert arrays["voxel_attempts"].sum() == together["attempts"].sum()


def test_collect_respects_target_and_cap(setup, panda: Robot) -> None:  # type: ignore[no-untyped-def]  # the fixture yields an untyped (plan, options) tuple
    options, _ = setup
    kin = kinematics_for(panda)
    # a voxel in front of the arm reaches the target; an unreachable one stops after the probe
    near = collect_voxel(kin, np.array([0.45, -0.05, 0.4]), 0.05, options, options.ik, voxel_rng(0, 1))
    assert near.reachable >= options.samples and near.R_reachable.shape == (options.samples, 3, 3)
    assert near.attempts <= options.max_attempts
    far = collect_voxel(kin, np.array([3.0, 0.0, 0.0]), 0.05, options, options.ik, voxel_rng(0, 2))
    assert far.reachable == 0 and far.attempts == options.probe_attempts
    capped = options.model_copy(update={"samples": 10_000})
    c = collect_voxel(kin, np.array([0.45, -0.05, 0.4]), 0.05, capped, capped.ik, voxel_rng(0, 1))
    assert c.attempts == capped.max_attempts
