"""The viewer in a real browser: headless Chromium (Debian's) driven by playwright-core against a live
``gmmgrasp serve`` on the shipped panda table (28,526 non-empty voxels).

``viewer/test/viewer_check.mjs`` drives the page and writes screenshots and ``result.json``; this test
asserts on them: robot loaded, the full table drawn, N grasp glyphs, a plan and a motion whose
trajectories play, a MoveIt PlanningScene YAML drawn as obstacles, the service's problem detail for a
malformed scene and an unreachable object, the page's for a malformed YAML, no console errors, and
screenshots that are pictures (not blank).
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from PIL import Image
from service_harness import ROOT, Proc, free_port, serve_command, wait_ready

pytestmark = [pytest.mark.integration, pytest.mark.slow]

VIEWER = ROOT / "viewer"
CHROMIUM = os.environ.get("CHROMIUM") or shutil.which("chromium")
N_GRASPS = 30  # what viewer_check.mjs asks for
PANDA_VOXELS = 28_526  # non-empty voxels of tables/panda.npz
START_TIMEOUT = 400.0  # [s]


def _need_browser() -> str:
    """Skip on a developer machine without chromium or ``npm ci``; fail in CI, where
    scripts/setup_viewer.sh installs both."""
    missing = [
        what
        for what, ok in (
            ("chromium", CHROMIUM is not None),
            ("node", shutil.which("node") is not None),
            ("viewer/node_modules", (VIEWER / "node_modules" / "playwright-core").is_dir()),
        )
        if not ok
    ]
    if missing:
        message = f"missing {', '.join(missing)} (bash scripts/setup_viewer.sh)"
        if os.environ.get("CI"):
            pytest.fail(message)
        pytest.skip(message)
    assert CHROMIUM is not None
    return CHROMIUM


@pytest.fixture(scope="module")
def viewer_run(tmp_path_factory: pytest.TempPathFactory) -> tuple[dict[str, Any], Path]:
    chromium = _need_browser()
    logs = tmp_path_factory.mktemp("viewer-logs")
    out = tmp_path_factory.mktemp("viewer-shots")
    port = free_port()
    cmd = serve_command(port, ROOT / "tables", "peer", listen=[f"tcp/127.0.0.1:{free_port()}"])
    log_path = logs / "viewer-service.log"
    env = {**os.environ, "GMMGRASP_ROBOTS": '["panda"]', "GMMGRASP_LOG_LEVEL": "warning"}
    with log_path.open("wb") as log:
        popen = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT, env=env, cwd=ROOT)
    service = Proc("viewer-service", popen, log_path)
    url = f"http://127.0.0.1:{port}"
    try:
        # a first start in a fresh clone compiles the numba kernels: minutes on a busy machine
        wait_ready(url, service, timeout=START_TIMEOUT)
        run = subprocess.run(
            ["node", str(VIEWER / "test" / "viewer_check.mjs"), url, str(out), "panda"],
            cwd=VIEWER,
            env={**os.environ, "CHROMIUM": chromium},
            capture_output=True,
            text=True,
            timeout=540,
        )
    finally:
        service.stop()
    assert run.returncode == 0, f"viewer_check.mjs failed:\n{run.stdout}\n{run.stderr}"
    result = json.loads((out / "result.json").read_text())
    return result, out


def _step(result: dict[str, Any], name: str) -> dict[str, Any]:
    step: dict[str, Any] = result["steps"][name]
    assert step["ok"], f"step {name}: {step.get('error')}"
    return step


def _assert_picture(path: Path) -> None:
    """A screenshot that shows something: the 3-D view (right of the 330 px panel) has many colours
    and real contrast, not one flat background."""
    image = np.asarray(Image.open(path).convert("RGB"), dtype=np.int16)
    view = image[:, 360:, :]
    colours = np.unique(view.reshape(-1, 3)[::7], axis=0)
    assert len(colours) > 200, f"{path.name}: {len(colours)} colours in the 3-D view"
    assert float(view.std()) > 10.0, f"{path.name}: nearly uniform (std {view.std():.1f})"


def test_page_loads_the_robot_and_the_full_table(viewer_run: tuple[dict[str, Any], Path]) -> None:
    result, out = viewer_run
    load = _step(result, "load")
    assert load["state"]["robotLoaded"] is True and load["state"]["robot"] == "panda"
    assert load["state"]["voxelsShown"] == PANDA_VOXELS
    assert load["fps"] > 0.5, f"page unresponsive with the full table: {load['fps']:.2f} frames/s"
    _assert_picture(out / "viewer-table.png")
    sliced = _step(result, "slice")
    assert 0 < sliced["state"]["voxelsShown"] < PANDA_VOXELS
    _assert_picture(out / "viewer-slice.png")


def test_grasps_are_drawn_as_glyphs(viewer_run: tuple[dict[str, Any], Path]) -> None:
    result, out = viewer_run
    grasps = _step(result, "grasps")
    assert grasps["state"]["graspGlyphs"] == N_GRASPS
    assert f"{N_GRASPS} grasps (gmm)" in grasps["status"]
    _assert_picture(out / "viewer-grasps.png")


def test_plan_and_motion_trajectories_play(viewer_run: tuple[dict[str, Any], Path]) -> None:
    result, out = viewer_run
    plan = _step(result, "plan")
    assert plan["state"]["lastPlan"] == {"kind": "plan", "success": True, "reason": None}, plan["status"]
    assert plan["state"]["obstacles"] and plan["state"]["trajectoryPoints"] > 1
    assert plan["playingWhileChecked"] is True
    assert plan["state"]["trajectoryFramesDrawn"] > 1  # at least the start and the end
    _assert_picture(out / "viewer-plan.png")
    motion = _step(result, "motion")
    assert motion["state"]["lastPlan"]["kind"] == "motion"
    assert motion["state"]["lastPlan"]["success"] is True, motion["status"]
    assert motion["state"]["trajectoryFramesDrawn"] > 1


def test_a_moveit_scene_yaml_is_drawn(viewer_run: tuple[dict[str, Any], Path]) -> None:
    result, out = viewer_run
    moveit = _step(result, "moveit_scene")
    obstacles = moveit["state"]["obstacles"]
    assert [o["name"] for o in obstacles] == ["table", "bin/0", "bin/1", "bin/2"]
    assert [o["type"] for o in obstacles] == ["box", "cylinder", "sphere", "mesh"]
    assert obstacles[1]["radius"] == 0.05 and obstacles[1]["length"] == 0.2  # MoveIt: [height, radius]
    assert obstacles[2]["pose"]["position"] == {"x": 0.4, "y": -0.4, "z": pytest.approx(0.35)}
    assert moveit["state"]["obstaclesDrawn"] == 4 and "scene.yaml: 4 obstacles" in moveit["status"]
    _assert_picture(out / "viewer-moveit-scene.png")


def test_bad_input_shows_the_problem_detail(viewer_run: tuple[dict[str, Any], Path]) -> None:
    result, out = viewer_run
    bad = _step(result, "bad_scene")
    assert bad["problemVisible"] is True
    problem = bad["state"]["lastProblem"]
    assert problem["status"] == 422 and problem["type"] == "urn:gmmgrasp:problem:invalid-input"
    # the schema's bound on a box edge (BoxSize), named with its JSON pointer
    assert "/obstacles/0/box/size/x" in bad["problemText"] and "greater than 0" in bad["problemText"]
    _assert_picture(out / "viewer-bad-scene.png")
    not_json = _step(result, "not_json")
    assert "is not JSON" in not_json["problemText"]
    not_yaml = _step(result, "not_yaml")
    assert not_yaml["problemVisible"] is True
    assert "scene.yaml is not YAML" in not_yaml["problemText"] and "(3:1)" in not_yaml["problemText"]
    assert not_yaml["state"]["obstacles"] == [] and not_yaml["state"]["obstaclesDrawn"] == 0
    unreachable = _step(result, "unreachable")
    assert unreachable["state"]["lastPlan"]["success"] is False
    assert "no_reachable_grasp" in unreachable["problemText"]


def test_no_console_errors(viewer_run: tuple[dict[str, Any], Path]) -> None:
    result, _ = viewer_run
    assert result["pageErrors"] == []
    errors = [c for c in result["console"] if c["type"] == "error"]
    # the only error Chromium logs is the failed request of the bad scene, which the page shows
    happy = [c for c in errors if c["phase"] != "bad-input"]
    assert happy == [], happy
    for c in errors:
        assert "status of 422" in c["text"], c
    assert [r for r in result["failedRequests"] if r["phase"] != "bad-input"] == []
