"""``gmmgrasp report``: the figures and page of a real (small) table, through the command line, and the
report ``build-table`` draws next to the table it builds."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import numpy as np
import pytest
from PIL import Image
from typer.testing import CliRunner

import gmmgrasp.report
from gmmgrasp.cli import app
from gmmgrasp.jobs.options import ReportOptions
from gmmgrasp.jobs.tiny import build_small_table
from gmmgrasp.report.figures import precision_recall, reliability

FIGURES = ("reachability_slices", "probability_slices", "accuracy", "voxel_samples", "grasps")
#: The build's own report, small: its figures, not its curves, are what is checked here.
SMALL_REPORT = ReportOptions(poses=100, grasps_per_position=10)


@pytest.fixture(scope="module")
def tables_dir(tmp_path_factory: pytest.TempPathFactory) -> Path:
    d = tmp_path_factory.mktemp("tables")
    build_small_table(d, "panda", report=SMALL_REPORT)
    return d


def test_build_draws_the_report_next_to_the_table_and_links_it(tables_dir: Path) -> None:
    manifest = json.loads((tables_dir / "panda.manifest.json").read_text())
    assert manifest["report"] == "panda.report/index.html"
    page = (tables_dir / manifest["report"]).read_text()
    for name in FIGURES:
        assert f'src="{name}.png"' in page and (tables_dir / "panda.report" / f"{name}.png").stat().st_size
    numbers = json.loads((tables_dir / "panda.report" / "report.json").read_text())
    assert numbers["fresh"]["uniform"]["poses"] == 100


def test_a_report_that_fails_warns_and_the_build_still_succeeds(
    tables_dir: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    # the same build resumed from the fixture's checkpoints (no chunk is recomputed), over a stale report
    shutil.copytree(tables_dir / "panda.npz.chunks", tmp_path / "panda.npz.chunks")
    shutil.copytree(tables_dir / "panda.report", tmp_path / "panda.report")

    def broken(*args: object, **kwargs: object) -> None:
        raise RuntimeError("no figures today")

    monkeypatch.setattr(gmmgrasp.report, "write_table_report", broken)
    out = build_small_table(tmp_path, "panda", report=SMALL_REPORT)
    assert out.is_file()
    assert "report was not drawn (RuntimeError: no figures today)" in capsys.readouterr().err
    assert json.loads((tmp_path / "panda.manifest.json").read_text())["report"] is None
    assert not (tmp_path / "panda.report").exists()  # the stale report described another build


def test_report_writes_the_page_and_every_figure(tables_dir: Path, tmp_path: Path) -> None:
    out = tmp_path / "report"
    result = CliRunner().invoke(
        app, ["report", "panda", "--out", str(out), "--tables-dir", str(tables_dir), "--poses", "300",
              "--grasps", "30"],
    )  # fmt: skip
    assert result.exit_code == 0, result.output
    page = (out / "index.html").read_text()
    for name in FIGURES:
        png = out / f"{name}.png"
        assert f'src="{name}.png"' in page
        image = np.asarray(Image.open(png).convert("L"), dtype=np.float64)
        assert image.shape[0] > 300 and image.shape[1] > 600
        assert image.std() > 5.0, f"{name}.png is blank"
    numbers = json.loads((out / "report.json").read_text())
    assert numbers["robot"] == "panda"
    assert numbers["fresh"]["uniform"]["poses"] == 300
    assert numbers["fresh"]["grasp region"]["poses"] == 6 * 30  # five named positions and the control
    assert set(numbers["positions"]) == {"near", "far", "left", "right", "high", "center"}


def test_report_of_a_robot_without_a_table_fails_naming_the_file(tmp_path: Path) -> None:
    result = CliRunner().invoke(
        app, ["report", "panda", "--out", str(tmp_path), "--tables-dir", str(tmp_path)]
    )
    assert result.exit_code != 0
    assert "panda.npz" in str(result.exception) or "panda.npz" in result.output


def test_precision_recall_and_reliability_on_known_scores() -> None:
    p = np.array([0.9, 0.8, 0.8, 0.3, 0.1])
    y = np.array([True, True, False, True, False])
    precision, recall = precision_recall(p, y)
    # thresholds 0.9, 0.8, 0.3, 0.1: one point per distinct score
    np.testing.assert_allclose(precision, [1.0, 2 / 3, 3 / 4, 3 / 5])
    np.testing.assert_allclose(recall, [1 / 3, 2 / 3, 1.0, 1.0])
    bins = reliability(p, y, bins=2)
    assert bins == [
        {"mean_predicted": pytest.approx(0.2), "observed": 0.5, "count": 2.0},
        {"mean_predicted": pytest.approx(2.5 / 3), "observed": pytest.approx(2 / 3), "count": 3.0},
    ]
