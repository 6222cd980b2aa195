"""The shipped tables in ``tables/``: they verify, match their manifests and meet the shipped targets.

A guard on the product's asset: replacing a table with a coarser, less accurate, oversized or
unsigned one, or forgetting to update its manifest, fails here.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from gmmgrasp.robots import load_robot
from gmmgrasp.tables.verify import verify_table

TABLES = Path(__file__).resolve().parents[3] / "tables"
SHIPPED = sorted(p.stem for p in TABLES.glob("*.npz"))
#: tables that ship at the full resolution with >= 1000 reachable orientations as the voxel target
FULL_RESOLUTION = ("panda", "baxter_left")


def test_the_full_resolution_tables_ship() -> None:
    assert set(FULL_RESOLUTION) <= set(SHIPPED), SHIPPED


@pytest.mark.parametrize("name", SHIPPED)
def test_shipped_table_verifies_and_matches_its_manifest(name: str) -> None:
    path = TABLES / f"{name}.npz"
    table, passed = verify_table(path, load_robot(name))  # raises, naming the check, on any failure
    assert {"checksum", "model-hash", "format-version"} <= set(passed), passed
    meta = table.metadata
    manifest = json.loads((TABLES / f"{name}.manifest.json").read_text())
    assert manifest["arrays_sha256"] == meta["arrays_sha256"]
    assert manifest["model_hash"] == meta["model_hash"] == load_robot(name).model_hash
    assert manifest["file_bytes"] == path.stat().st_size <= 20 * 2**20
    assert (
        manifest["command"].startswith("gmmgrasp build-table")
        and f"--out tables/{name}.npz" in manifest["command"]
    )
    assert manifest["build"] == meta["build"]
    assert meta["accuracy"]["n_poses"] >= 5000


@pytest.mark.parametrize("name", FULL_RESOLUTION)
def test_full_resolution_tables(name: str) -> None:
    table, _ = verify_table(TABLES / f"{name}.npz", load_robot(name))
    build = table.metadata["build"]
    assert build["resolution"] == pytest.approx(0.05) and build["samples"] >= 1000
    # every voxel with r_v >= samples / max_attempts reached the target (the rest stop at the cap)
    r, a = table.voxel_reachable, table.voxel_attempts
    reaches = (r > 0) & (r * build["max_attempts"] >= build["samples"] * a)
    assert (r[reaches] >= build["samples"]).all()


def test_panda_table_accuracy() -> None:
    table, _ = verify_table(TABLES / "panda.npz", load_robot("panda"))
    acc = table.metadata["accuracy"]
    assert acc["precision_at_recall_90"] >= 0.90 and acc["recall_at_recall_90"] >= 0.90


@pytest.mark.parametrize("name", SHIPPED)
def test_shipped_tables_serve_the_format_2_calibration(name: str) -> None:
    """Issue 15: recalibrated (score maps, interpolation), with a grasp-region report on fresh poses that
    keeps false zeros rare and does not lose Brier against the build's own calibration."""
    table, _ = verify_table(TABLES / f"{name}.npz", load_robot(name))
    meta = table.metadata
    assert meta["format_version"] >= 2 and table.interpolate and table.calib_x[0] < 0
    acc = meta["accuracy"]
    assert acc["brier"] <= acc["before_recalibration"]["brier"]
    # a recalibration may move the cut by a pose or two (ur5: 0.9793 -> 0.9786 of 1,574 reachable poses),
    # well inside the 95 % interval (about +-0.008 here); a real loss is larger
    assert acc["precision_at_recall_90"] >= acc["before_recalibration"]["precision_at_recall_90"] - 0.005
    reg = acc["regions"]
    assert reg["seed"] != meta["recalibration"]["fit_seed"]  # reported on other poses than the fit's
    fz = reg["false_zeros_fk_region"]["all"]
    assert fz["n_poses"] >= 2000 and fz["rate"] <= 0.001
    assert reg["uniform"]["n_poses"] >= 5000 and reg["grasp_region"]["n_poses"] >= 5000


@pytest.mark.parametrize("name", SHIPPED)
def test_shipped_tables_carry_a_post_model(name: str) -> None:
    """Issue 15: format 3, the trees fitted on poses of their own stream, and the stored grasp-region
    report (fresh poses of another seed) ranks top and side grasps alike."""
    table, _ = verify_table(TABLES / f"{name}.npz", load_robot(name))
    meta = table.metadata
    assert meta["format_version"] == 3 and table.post_model is not None
    fit = meta["post_model"]["fit"]
    assert fit["fit_stream"] != meta["recalibration"]["fit_stream"] and fit["fit_poses"] >= 100_000
    by_kind = meta["accuracy"]["regions"]["grasp_region"]["by_kind"]
    assert by_kind["top"]["auc"] >= 0.95 and by_kind["side"]["auc"] >= 0.95
