"""Format 2: per-class score calibration, interpolation between voxel centres, the grasp region,
recalibrate-table.

The query kernels are checked against a numpy re-implementation of the class bands and the simplex
interpolation (the per-pose class scores come from ``calibration.class_scores``), on a tiny table built
by the real job and recalibrated by the real command.
"""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import numpy as np
import pytest

from gmmgrasp.errors import TableError
from gmmgrasp.jobs.recalibrate import recalibrate_table
from gmmgrasp.kinematics import IKOptions, kinematics_for
from gmmgrasp.reachability import _kernels as K  # noqa: N812  # K reads as the kernels' namespace
from gmmgrasp.reachability.sampling import haar_rotations
from gmmgrasp.robots import load_robot
from gmmgrasp.tables import load_table, read_table_file, regions, write_table_file
from gmmgrasp.tables.calibration import (
    class_scores,
    fit_interpolated_maps,
    fit_score_calibration,
    simplex_corners,
    uncalibrated,
)
from gmmgrasp.tables.evaluate import labelled_sets, side_by_approach
from gmmgrasp.tables.table import ReachabilityTable


@pytest.fixture(scope="module")
def recalibrated(tiny_table_path: Path, tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("recal") / tiny_table_path.name
    shutil.copy(tiny_table_path, out)
    manifest = tiny_table_path.with_name(tiny_table_path.stem + ".manifest.json")
    shutil.copy(manifest, out.with_name(manifest.name))
    recalibrate_table(out, uniform_poses=1500, region_poses_per_kind=600, report_poses=600,
                      post_model_poses=0, command="test")  # fmt: skip
    return out


def _poses(table: ReachabilityTable, n: int, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    T = np.zeros((n, 4, 4))
    lo = table.grid.origin
    T[:, :3, 3] = rng.uniform(lo, lo + table.resolution * np.asarray(table.grid.shape), size=(n, 3))
    T[:, :3, :3] = haar_rotations(n, rng)
    T[:, 3, 3] = 1.0
    return T


def _reference_point(table: ReachabilityTable, T: np.ndarray) -> np.ndarray:
    """Score-mode P of each pose from its own voxel: numpy interpolation of the class bands."""
    cls, score = class_scores(uncalibrated(*read_table_file(table.path)) if table.path else table, T)
    z = np.clip(score, -K.SCORE_SPAN, K.SCORE_SPAN) + np.maximum(cls, 0) * K.SCORE_BAND
    p = np.interp(z, table.calib_x, table.calib_y)
    return np.where(cls >= 0, p, 0.0)


def _reference_simplex(table: ReachabilityTable, T: np.ndarray) -> np.ndarray:
    """Linear interpolation on the Kuhn simplex of the cell of voxel centres around each pose."""
    f = (T[:, :3, 3] - table.grid.origin) / table.resolution - 0.5
    i0 = np.floor(f)
    w = f - i0
    order = np.argsort(-w, axis=1, kind="stable")
    ws = np.take_along_axis(w, order, axis=1)
    weights = np.c_[1.0 - ws[:, 0], ws[:, 0] - ws[:, 1], ws[:, 1] - ws[:, 2], ws[:, 2]]
    corner = i0.copy()
    out = np.zeros(T.shape[0])
    rows = np.arange(T.shape[0])
    for k in range(4):
        if k > 0:
            corner[rows, order[:, k - 1]] += 1
        T2 = T.copy()
        T2[:, :3, 3] = table.grid.origin + (corner + 0.5) * table.resolution
        out += weights[:, k] * _reference_point(table, T2)
    return out


def test_recalibrated_table_is_format_2_and_verifies(recalibrated: Path) -> None:
    table = load_table(recalibrated)
    assert table.metadata["format_version"] == 2 and table.interpolate
    assert table.calib_x[0] < 0  # score mode
    rec = table.metadata["recalibration"]
    assert rec["method"] == rec["previous"]["method"] == "class-score least squares through the interpolation"
    acc = table.metadata["accuracy"]
    assert acc["n_poses"] == 400 and "before_recalibration" in acc
    reg = acc["regions"]
    assert {"uniform", "grasp_region", "false_zeros_fk_region"} <= set(reg)
    assert set(reg["grasp_region"]["by_kind"]) == {"top", "side"}
    manifest = json.loads(recalibrated.with_name(recalibrated.stem + ".manifest.json").read_text())
    assert manifest["arrays_sha256"] == table.metadata["arrays_sha256"]
    assert manifest["file_bytes"] == recalibrated.stat().st_size
    assert manifest["recalibration"]["command"] == "test"


def test_query_matches_the_numpy_reference(recalibrated: Path) -> None:
    table = load_table(recalibrated)
    T = _poses(table, 3000, 1)
    q = table.query(T)
    np.testing.assert_allclose(q.probability, _reference_simplex(table, T), atol=1e-9)
    assert np.all((q.probability >= 0) & (q.probability <= 1))
    # the same table without interpolation answers from the pose's own voxel
    arrays, meta = read_table_file(recalibrated)
    meta.pop("query")
    point = ReachabilityTable(arrays, meta, None)
    np.testing.assert_allclose(point.query(T).probability, _reference_point(table, T), atol=1e-9)


def test_query_from_frames_agrees_with_query(recalibrated: Path) -> None:
    table = load_table(recalibrated)
    rng = np.random.default_rng(3)
    Tb = np.tile(np.eye(4), (4, 1, 1))
    Tb[:, :3, 3] = rng.uniform(-0.05, 0.05, size=(4, 3))
    Tt = _poses(table, 200, 4)
    P = table.query_from_frames(Tb, Tt)
    for n in range(4):
        np.testing.assert_allclose(P[n], table.query(np.linalg.inv(Tb[n]) @ Tt).probability, atol=1e-9)


def test_a_format_1_table_still_loads_and_answers_as_before(tiny_table_path: Path, tmp_path: Path) -> None:
    """A format-1 table (an isotonic map of the clipped Bayes probability, no interpolation) answers
    ``interp(P_bayes, calib_x, calib_y)`` from the pose's own voxel, as format-1 readers did."""
    arrays, meta = read_table_file(tiny_table_path)
    a = dict(arrays)
    a["calib_x"] = np.array([0.0, 0.2, 0.6, 1.0], np.float32)
    a["calib_y"] = np.array([0.01, 0.1, 0.9, 0.99], np.float32)
    v1 = tmp_path / "v1.npz"
    write_table_file(v1, a, {**{k: v for k, v in meta.items() if k != "query"}, "format_version": 1})
    old = load_table(v1)
    assert not old.interpolate and old.calib_x[0] >= 0
    T = _poses(old, 500, 2)
    q = uncalibrated(arrays, meta).query(T)
    want = np.where(q.in_workspace, np.interp(q.probability, a["calib_x"], a["calib_y"]), 0.0)
    np.testing.assert_allclose(old.query(T).probability, want, atol=1e-6)
    assert np.ptp(want[q.in_workspace]) > 0.5  # the map is really applied across its range


def test_build_writes_format_2_as_recalibrate_table_fits_it(tiny_table_path: Path, tmp_path: Path) -> None:
    """A build's table is format 2 already, and recalibrate-table with the build's fit pose counts
    refits the very same maps (one calibration code path, one seed stream)."""
    built = load_table(tiny_table_path)
    assert built.metadata["format_version"] == 2 and built.interpolate and built.calib_x[0] < 0
    rec = built.metadata["recalibration"]
    assert rec["method"] == "class-score least squares through the interpolation"
    assert rec["fit_poses"] == {"uniform": 300, "region_top": 150, "region_side": 150}
    regions_report = built.metadata["accuracy"]["regions"]
    assert set(regions_report["grasp_region"]["by_kind"]) == {"top", "side"}
    out = tmp_path / tiny_table_path.name
    recalibrate_table(
        tiny_table_path, out, uniform_poses=300, region_poses_per_kind=150, report_poses=100, command="t"
    )
    again = load_table(out)
    np.testing.assert_array_equal(again.calib_x, built.calib_x)
    np.testing.assert_array_equal(again.calib_y, built.calib_y)
    # other fit poses give other maps: the comparison above can fail
    recalibrate_table(
        tiny_table_path, out, uniform_poses=300, region_poses_per_kind=150, seed=99, report_poses=100,
        command="t",
    )  # fmt: skip
    other = load_table(out)
    assert other.calib_x.shape != built.calib_x.shape or not np.array_equal(other.calib_y, built.calib_y)


def test_score_mode_maps_need_format_2_and_their_bands(recalibrated: Path, tmp_path: Path) -> None:
    arrays, meta = read_table_file(recalibrated)
    bad = tmp_path / "bad.npz"
    write_table_file(bad, arrays, {**meta, "format_version": 1})
    with pytest.raises(TableError, match="format version >= 2"):
        load_table(bad)
    a = dict(arrays)
    a["calib_x"] = np.r_[arrays["calib_x"], np.float32(9 * K.SCORE_BAND)].astype(np.float32)
    a["calib_y"] = np.r_[arrays["calib_y"], np.float32(1.0)].astype(np.float32)
    write_table_file(bad, a, meta)
    with pytest.raises(TableError, match="outside the class bands"):
        load_table(bad)


def test_the_grasp_region_is_derived_from_the_spec() -> None:
    assert regions.grasp_region(load_robot("panda")).z_table == pytest.approx(0.75 - 0.45)
    assert regions.grasp_region(load_robot("baxter_left")).z_table == pytest.approx(0.75 - 0.93)
    assert regions.grasp_region(load_robot("ur5")).z_table == 0.0


@pytest.mark.parametrize("kind", ["top", "side"])
def test_region_poses_are_grasps_of_their_kind(kind: str) -> None:
    robot = load_robot("panda")
    region = regions.grasp_region(robot)
    T = regions.region_poses(region, 500, kind, np.random.default_rng(0))
    assert T.shape == (500, 4, 4)
    assert np.all(regions.classify(region, T) == regions.KINDS[kind])
    np.testing.assert_allclose(
        T[:, :3, :3] @ T[:, :3, :3].transpose(0, 2, 1), np.tile(np.eye(3), (500, 1, 1)), atol=1e-9
    )
    np.testing.assert_allclose(np.linalg.det(T[:, :3, :3]), 1.0, atol=1e-9)
    # a pose turned upside down is not a grasp of either kind
    flipped = T.copy()
    flipped[:, :3, 2] *= -1
    flipped[:, :3, 1] *= -1
    if kind == "top":
        assert np.all(regions.classify(region, flipped) != regions.TOP)


def test_fk_region_poses_are_reachable_grasps() -> None:
    robot = load_robot("panda")
    kin = kinematics_for(robot)
    region = regions.grasp_region(robot)
    fk = regions.fk_region_poses(robot, kin, region, 50, np.random.default_rng(0))
    for kind, T in fk.items():
        assert T.shape == (50, 4, 4)
        assert np.all(regions.classify(region, T) == regions.KINDS[kind])
        assert kin.ik_batch(T, rng=0).success.mean() > 0.9  # FK poses: the planning IK finds them


def test_simplex_corners_are_what_the_interpolating_query_reads(recalibrated: Path) -> None:
    """The fit's view of a pose (corner weights, classes, scores) reproduces the kernel's answer."""
    table = load_table(recalibrated)
    T = _poses(table, 2000, 6)
    w, cls, z = simplex_corners(uncalibrated(*read_table_file(recalibrated)), T)
    np.testing.assert_allclose(w.sum(axis=1), 1.0, atol=1e-12)
    mapped = np.interp(z + np.maximum(cls, 0) * K.SCORE_BAND, table.calib_x, table.calib_y)
    want = np.sum(np.where(cls >= 0, w * mapped, 0.0), axis=1)
    np.testing.assert_allclose(table.query(T).probability, want, atol=1e-9)
    assert np.ptp(want) > 0.5  # the comparison spans low and high P


def test_maps_fitted_through_the_interpolation_serve_a_lower_brier(tiny_table_path: Path) -> None:
    """On its fit poses, the served (interpolated) P of the least-squares maps has a lower Brier score
    than the per-voxel isotonic maps interpolated the same way; both maps are monotone in [0, 1]."""
    arrays, meta = read_table_file(tiny_table_path)
    robot = load_robot("panda")
    sets = labelled_sets(
        robot, uncalibrated(arrays, meta), kinematics_for(robot), IKOptions.planning(max_restarts=40), 1500,
        600, np.random.default_rng(11),
    )  # fmt: skip
    T = np.concatenate([t for t, _ in sets.values()])
    y = np.concatenate([v for _, v in sets.values()])
    served = {}
    for name, interpolate in (("least squares", True), ("isotonic", False)):
        cx, cy, _ = fit_score_calibration(arrays, meta, T, y, interpolate=interpolate)
        a = {**arrays, "calib_x": cx, "calib_y": cy}
        m = {**meta, "format_version": 2, "query": {"position": "simplex"}}
        served[name] = ReachabilityTable(a, m, None).query(T).probability
    brier = {k: float(np.mean((p - y) ** 2)) for k, p in served.items()}
    assert brier["least squares"] < brier["isotonic"], brier
    w, cls, z = simplex_corners(uncalibrated(arrays, meta), T)
    maps, _ = fit_interpolated_maps(w, cls, z, y)
    for xs, ys in maps:
        assert np.all(np.diff(xs) > 0) and np.all(np.diff(ys) >= 0)
        assert ys.min() >= 0.0 and ys.max() <= 1.0


def test_side_by_approach_bins_side_grasps_by_their_approach() -> None:
    robot = load_robot("panda")
    region = regions.grasp_region(robot)
    T = regions.region_poses(region, 400, "side", np.random.default_rng(7))
    p = np.linspace(0.0, 1.0, 400)
    y = np.arange(400) % 3 == 0
    rows = side_by_approach(region, T, p, y)
    assert sum(r["n_poses"] for r in rows) == 400  # side grasps: within 60 deg of radial, 15 deg of level
    # a hand pointing straight out from the first joint's axis, level: the first azimuth bin, mid elevation
    radial = T[:1].copy()
    d = radial[0, :2, 3] - region.center[:2]
    a = np.r_[d / np.linalg.norm(d), 0.0]
    c = np.r_[-a[1], a[0], 0.0]
    radial[0, :3, :3] = np.column_stack([np.cross(c, a), c, a])
    one = side_by_approach(region, radial, np.array([0.7]), np.array([True]))
    hit = [r for r in one if r["n_poses"]]
    assert len(hit) == 1 and hit[0]["azimuth_deg"] == [0.0, 10.0] and hit[0]["elevation_deg"] == [-5.0, 5.0]
    assert hit[0]["observed"] == 1.0 and hit[0]["mean_predicted"] == pytest.approx(0.7)


def test_the_recalibrate_command_sizes_its_report(tiny_table_path: Path, tmp_path: Path) -> None:
    """``recalibrate-table --report-poses N``: N uniform poses, N / 2 per grasp kind and N / 5 per kind
    of FK-generated reachable ones in the stored grasp-region report; the command's default is the job's."""
    import inspect

    from typer.testing import CliRunner

    from gmmgrasp.cli import app, recalibrate_table_command
    from gmmgrasp.jobs.recalibrate import REPORT_POSES

    assert inspect.signature(recalibrate_table_command).parameters["report_poses"].default == REPORT_POSES

    out = tmp_path / tiny_table_path.name
    args = ["recalibrate-table", str(tiny_table_path), "--out", str(out), "--uniform-poses", "300",
            "--region-poses", "150", "--post-model-poses", "0", "--report-poses", "120"]  # fmt: skip
    result = CliRunner().invoke(app, args)
    assert result.exit_code == 0, result.output
    report = load_table(out).metadata["accuracy"]["regions"]
    assert report["uniform"]["n_poses"] == 120 and report["grasp_region"]["n_poses"] == 120
    assert {k: v["n_poses"] for k, v in report["false_zeros_fk_region"].items()} == {
        "top": 24, "side": 24, "all": 48
    }  # fmt: skip
    bad = CliRunner().invoke(app, [*args[:-1], "10"])
    assert bad.exit_code != 0 and "report-poses" in bad.output
