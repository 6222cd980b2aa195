"""``topup-table``: re-sample the grasp-region voxels of a built table, splice, refit, re-measure."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from gmmgrasp.errors import InvalidInputError
from gmmgrasp.jobs.build import plan_build
from gmmgrasp.jobs.options import BuildOptions, RunOptions
from gmmgrasp.jobs.tiny import build_tiny_table
from gmmgrasp.jobs.topup import region_voxels, topup_table
from gmmgrasp.kinematics import kinematics_for
from gmmgrasp.robots import Robot
from gmmgrasp.tables.format import read_table_file
from gmmgrasp.tables.regions import grasp_region, in_region
from gmmgrasp.tables.verify import verify_table

RUN = RunOptions(workers=1, progress=False)
MIXTURE = ("slot_n_components", "weights", "means", "chol", "slot_ref_quat", "slot_voxel")


@pytest.fixture(scope="module")
def tiny(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return build_tiny_table(tmp_path_factory.mktemp("topup"), "panda")


def test_no_change_reproduces_the_arrays(tiny: Path) -> None:
    """Each voxel draws from the build's own stream: re-running with the build's options gives the
    build's arrays bit for bit (so a top-up changes only what its overrides change)."""
    out = tiny.with_name("same.npz")
    record = topup_table(tiny, out, {}, run=RUN, recalibrate=False)
    a, _ = read_table_file(tiny)
    b, meta = read_table_file(out)
    assert record["voxels"] > 0
    for k in a:
        if k not in ("metadata", "metadata_sha256"):
            np.testing.assert_array_equal(a[k], b[k], err_msg=k)
    assert meta["topups"][-1]["overrides"] == {}


def test_more_complement_samples(tiny: Path) -> None:
    out = tiny.with_name("more.npz")
    record = topup_table(
        tiny, out, {"complement_samples": 120}, run=RUN, uniform_poses=300, region_poses_per_kind=150,
        post_model_poses=2000,
    )  # fmt: skip
    a, meta_a = read_table_file(tiny)
    b, meta = read_table_file(out)
    for k in MIXTURE:  # the reachable class is sampled and fitted as before
        np.testing.assert_array_equal(a[k], b[k], err_msg=k)
    assert record["ik_attempts"] > record["ik_attempts_before"]  # more unreachable samples were drawn
    assert int(b["voxel_attempts"].sum()) > int(a["voxel_attempts"].sum())
    assert not np.array_equal(a["c_means"], b["c_means"])
    assert meta["topups"][-1]["overrides"] == {"complement_samples": 120}
    assert meta["recalibration"]["utc"] != meta_a["recalibration"]["utc"]  # refitted and re-measured
    assert meta["accuracy"]["regions"]["grasp_region"]["n_poses"] > 0
    manifest = json.loads(out.with_name("more.manifest.json").read_text())
    assert manifest["topups"][-1]["voxels"] == record["voxels"]
    assert manifest["arrays_sha256"] == meta["arrays_sha256"]
    verify_table(out)
    assert out.with_name("more.npz.topup").is_dir()  # checkpointed: a rerun resumes
    again = topup_table(tiny, tiny.with_name("more2.npz"), {"complement_samples": 120}, run=RUN,
                        checkpoint_dir=out.with_name("more.npz.topup"), recalibrate=False)  # fmt: skip
    assert again["ik_attempts"] == record["ik_attempts"]


def test_refuses_options_that_are_not_sample_counts(tiny: Path) -> None:
    for bad in ({"seed": 3}, {"resolution": 0.1}, {"ik": {"max_restarts": 9}}):
        with pytest.raises(InvalidInputError, match="cannot change"):
            topup_table(tiny, tiny.with_name("bad.npz"), bad, run=RUN)
    assert not tiny.with_name("bad.npz").exists()
    with pytest.raises(InvalidInputError, match="another --out"):
        topup_table(tiny, tiny, {"complement_samples": 50}, run=RUN)


def test_region_voxels_cover_the_region(panda: Robot) -> None:
    """Nearly every point of the grasp region lies in a voxel the lattice probe selects (a voxel met
    only by a sliver thinner than the lattice is missed), and every one once grown by 1 voxel (the
    interpolation reads the neighbours too)."""
    kin = kinematics_for(panda)
    plan = plan_build(panda, kin, BuildOptions(robot="panda", resolution=0.1, fk_prepass_samples=50_000))
    region = grasp_region(panda)
    sel0 = region_voxels(plan, region, dilation=0)
    sel1 = region_voxels(plan, region, dilation=1)
    rng = np.random.default_rng(0)
    p = np.column_stack(
        [rng.uniform(-1, 1, 200_000), rng.uniform(-1, 1, 200_000), rng.uniform(0, 1, 200_000)]
    )
    p = p[in_region(region, p)]
    v = plan.grid.index_of(p)
    v = v[plan.candidate[v]]
    assert np.isin(v, sel0).mean() > 0.99
    assert np.isin(v, sel1).all()
    assert set(sel0) < set(sel1)


def test_cli_needs_an_option_to_change(tiny: Path) -> None:
    from typer.testing import CliRunner

    from gmmgrasp.cli import app

    result = CliRunner().invoke(app, ["topup-table", str(tiny), "--out", str(tiny.with_name("cli.npz"))])
    assert result.exit_code == 2
    assert "give at least one option" in result.output
    assert not tiny.with_name("cli.npz").exists()


def test_a_tiny_build_with_the_rejection(tmp_path: Path, panda: Robot) -> None:
    """build-table's --wrist-rejection: the table builds and verifies, its options record it, and its
    voxels' reachable fractions agree with the build without it."""
    on = build_tiny_table(tmp_path, "panda", wrist_rejection=True)
    _, meta = read_table_file(on)
    assert meta["build"]["wrist_rejection"] is True
    verify_table(on)
    off = build_tiny_table(tmp_path / "off", "panda")
    a, _ = read_table_file(off)
    b, _ = read_table_file(on)
    np.testing.assert_array_equal(a["voxel_slot"] >= 0, b["voxel_slot"] >= 0)
    r_a = a["voxel_reachable"].sum() / a["voxel_attempts"].sum()
    r_b = b["voxel_reachable"].sum() / b["voxel_attempts"].sum()
    assert abs(r_a - r_b) < 0.03
