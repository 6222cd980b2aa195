"""The wrist-reach rejection test before IK: sound (no reachable pose rejected), tight, and useful."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

from gmmgrasp.jobs.build import plan_build
from gmmgrasp.jobs.chunk import collect_voxel, voxel_rng
from gmmgrasp.jobs.options import BuildOptions
from gmmgrasp.jobs.tiny import tiny_options
from gmmgrasp.kinematics import IKOptions, kinematics_for
from gmmgrasp.reachability.prefilter import _span2_max, wrist_reach
from gmmgrasp.reachability.sampling import haar_rotations, random_poses_in_boxes
from gmmgrasp.robots import Robot, load_robot

ROOT = Path(__file__).resolve().parents[3]


def test_span_maximum_matches_a_dense_scan() -> None:
    rng = np.random.default_rng(3)
    for _ in range(200):
        b, u = rng.normal(size=3), rng.normal(size=3)
        axis = rng.normal(size=3)
        axis /= np.linalg.norm(axis)
        lo = rng.uniform(-4.0, 2.0)
        hi = lo + rng.uniform(0.05, 7.0)
        q = np.linspace(lo, hi, 20001)
        k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
        R = np.eye(3)[None] + np.sin(q)[:, None, None] * k + (1 - np.cos(q))[:, None, None] * (k @ k)
        scan = np.linalg.norm(b + R @ u, axis=1).max()
        exact = _span2_max(b, u, axis, lo, hi)
        assert exact >= scan - 1e-12  # an upper bound ...
        assert exact <= scan + 1e-6  # ... and the maximum itself


def test_no_configuration_is_rejected(any_robot: Robot) -> None:
    """Soundness on the FK of random configurations: the bound holds for every one, and it is tight
    (within 1 cm of the largest wrist distance seen), so a wrong bound would reject some."""
    kin = kinematics_for(any_robot)
    wr = wrist_reach(kin)
    T = kin.fk_batch(any_robot.random_configurations(300_000, np.random.default_rng(11)))
    d = wr.distance(T)
    assert d.max() <= wr.radius
    assert wr.radius - d.max() < 0.01
    assert not wr.beyond(T, IKOptions.table_build()).any()
    assert wr.radius < wr.tcp_radius - float(np.linalg.norm(wr.w_tcp)) + 1e-9
    assert wr.elbow is not None
    assert wr.elbow_distance(T).max() <= wr.elbow.radius
    # the circle's nearest point is no farther than the joint origin that moves on it
    e = wr.elbow
    assert e.radius < wr.radius and abs(float(np.linalg.norm(e.a_tcp)) - 1.0) < 1e-12


def test_a_solution_within_tolerance_is_never_rejected(panda: Robot) -> None:
    """A pose IK may accept (within its tolerances of a reached pose) stays tryable: the margin."""
    kin = kinematics_for(panda)
    wr = wrist_reach(kin)
    ik = IKOptions.table_build()
    rng = np.random.default_rng(5)
    T = kin.fk_batch(panda.random_configurations(200_000, rng))
    T = T[np.argsort(-wr.distance(T))[:2000]]  # the configurations farthest out
    # move each by the full tolerances, outwards from the centre, and turn it by the angle tolerance
    out = T[:, :3, 3] - wr.center
    T[:, :3, 3] += 0.999 * ik.position_tolerance * out / np.linalg.norm(out, axis=1, keepdims=True)
    axis = haar_rotations(T.shape[0], rng)[:, :, 0]
    th = 0.999 * ik.orientation_tolerance
    K = np.zeros((T.shape[0], 3, 3))
    K[:, 0, 1], K[:, 0, 2], K[:, 1, 2] = -axis[:, 2], axis[:, 1], -axis[:, 0]
    K -= np.transpose(K, (0, 2, 1))
    dR = np.eye(3)[None] + math.sin(th) * K + (1 - math.cos(th)) * (K @ K)
    T[:, :3, :3] = dR @ T[:, :3, :3]
    assert not wr.beyond(T, ik).any()


@pytest.mark.parametrize("name", ["panda", "baxter_left"])
def test_rejected_build_poses_are_unreachable_for_the_oracle(name: str) -> None:
    """Poses drawn as the build draws them: a large share is rejected, and the thorough IK (40
    restarts) solves none of the rejected ones."""
    robot = load_robot(name)
    kin = kinematics_for(robot)
    wr = wrist_reach(kin)
    plan = plan_build(robot, kin, BuildOptions(robot=name, resolution=0.1, seed=1, fk_prepass_samples=50_000))
    rng = np.random.default_rng(2)
    v = rng.choice(np.flatnonzero(plan.candidate), size=4000)
    T = random_poses_in_boxes(plan.grid.lower_corner(v), plan.grid.resolution, rng)
    build_ik = IKOptions.table_build(max_restarts=4, max_total_iterations=250, max_iterations=50)
    rejected = wr.beyond(T, build_ik)
    assert rejected.mean() > 0.2
    assert rejected.mean() > (wr.distance(T) > wr.radius + wr.margin(build_ik)).mean()  # the elbow adds
    oracle = kin.ik_batch(T[rejected][:400], options=IKOptions.planning(), rng=3)
    assert not oracle.success.any()


def test_voxel_counts_with_rejection_match_without(panda: Robot) -> None:
    """Same voxels, same sampling: the rejection changes which IK streams the survivors get, not
    what is reachable, so the reachable fractions agree within sampling noise."""
    kin = kinematics_for(panda)
    opts = tiny_options("panda", samples=400, max_attempts=3000, complement_samples=0)
    plan = plan_build(panda, kin, opts)
    r_off = r_on = n_off = n_on = 0
    for v in np.flatnonzero(plan.candidate)[:6]:
        lower = plan.grid.lower_corner(np.array([v]))[0]
        a = collect_voxel(kin, lower, plan.grid.resolution, opts, opts.ik, voxel_rng(1, int(v)))
        on = opts.model_copy(update={"wrist_rejection": True})
        b = collect_voxel(kin, lower, plan.grid.resolution, on, on.ik, voxel_rng(1, int(v)))
        r_off, n_off = r_off + a.reachable, n_off + a.attempts
        r_on, n_on = r_on + b.reachable, n_on + b.attempts
    p_off, p_on = r_off / n_off, r_on / n_on
    se = math.sqrt(p_off * (1 - p_off) / n_off + p_on * (1 - p_on) / n_on)
    assert abs(p_off - p_on) < 4 * se + 1e-3


@pytest.mark.parametrize("robot", ["panda", "baxter_left", "ur5"])
def test_off_keeps_the_shipped_tables_hashes(robot: str) -> None:
    """The option defaults off and is left out of the hash when off: every table built before it keeps
    its content hash (its checkpoints resume); flipped, the hash differs (baxter_left is built with it)."""
    manifest = json.loads((ROOT / "tables" / f"{robot}.manifest.json").read_text())
    build = dict(manifest["build"])
    stored = build.pop("content_hash")
    options = BuildOptions.model_validate(build)
    # the hash a build keyed its checkpoints with (a later model-hash restamp left the arrays alone)
    model_hash = manifest.get("model_hash_restamped", {}).get("from", manifest["model_hash"])
    assert options.content_hash(model_hash) == stored
    assert ("wrist_rejection" in build) == options.wrist_rejection  # off: not in the stored options
    flipped = options.model_copy(update={"wrist_rejection": not options.wrist_rejection})
    assert flipped.content_hash(model_hash) != stored
