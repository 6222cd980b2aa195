"""From a URDF the repository does not ship (Unitree Z1, example-robot-data) to a served plan, with the
documented commands only: ``gmmgrasp new-robot``, ``check``, a small ``build-table``, ``verify-table``,
``serve`` (the new robot beside a shipped one) and ``POST /plan``. README: "A new robot in ten minutes".
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import time
import urllib.request
from pathlib import Path

import pytest
from service_harness import free_port

from gmmgrasp.robots import example_robot_data_dir

pytestmark = [pytest.mark.integration, pytest.mark.slow]

GMMGRASP = str(Path(sys.executable).with_name("gmmgrasp"))  # the venv's console script
Z1_URDF = example_robot_data_dir() / "z1_description" / "urdf" / "z1.urdf"
REGION = "0.15,0.45,-0.15,0.15,0.0,0.3"  # [m], around the object below: 27 voxels of 0.1 m


def _run(args: list[str], cwd: Path, timeout: float, env: dict[str, str] | None = None) -> str:
    proc = subprocess.run(
        [GMMGRASP, *args], cwd=cwd, capture_output=True, text=True, timeout=timeout, env=env
    )
    assert proc.returncode == 0, f"gmmgrasp {' '.join(args)}: {proc.returncode}\n{proc.stdout}{proc.stderr}"
    return proc.stdout + proc.stderr


def _get(url: str) -> tuple[int, bytes]:
    try:
        with urllib.request.urlopen(url, timeout=5) as r:
            return r.status, r.read()
    except OSError:
        return 0, b""


def test_z1_from_urdf_to_a_served_plan(tmp_path: Path) -> None:
    started = time.monotonic()
    drafted = _run(["new-robot", str(Z1_URDF), "--out", "specs/z1.toml"], tmp_path, 300)
    # the reasoning is printed; the duplicated gripperStator name is avoided, the gripper found
    assert "tip 'gripperStator' is also a joint's name" in drafted and "revolute jaw locked" in drafted
    spec = (tmp_path / "specs" / "z1.toml").read_text()
    assert 'tip_frame = "link06"' in spec and "jointGripper" in spec

    checked = _run(["check", "specs/z1.toml"], tmp_path, 300)
    assert "0 error(s)" in checked

    built = _run(
        ["build-table", "--robot", "specs/z1.toml", "--out", "tables/z1.npz", "--resolution", "0.1",
         "--samples", "60", "--region", REGION, "--max-attempts", "600", "--accuracy-poses", "300",
         "--selection", "bic", "--max-components", "2", "--workers", "1", "--no-progress"],
        tmp_path, 600,
    )  # fmt: skip
    assert "wrote tables/z1.npz" in built and "95 % intervals" in built
    verified = _run(["verify-table", "tables/z1.npz", "--robot", "specs/z1.toml"], tmp_path, 300)
    assert "all passed" in verified and "WARNING: only" in verified  # 300 test poses: few reachable

    port = free_port()
    env = {**os.environ, "GMMGRASP_ROBOT_SPECS_DIR": str(tmp_path / "specs")}
    cmd = [GMMGRASP, "serve", "--tables-dir", "tables", "--robot", "z1", "--robot", "ur5",
           "--port", str(port), "--zenoh-listen", f"tcp/127.0.0.1:{free_port()}"]  # fmt: skip
    log = (tmp_path / "serve.log").open("w")
    proc = subprocess.Popen(cmd, cwd=tmp_path, env=env, stdout=log, stderr=subprocess.STDOUT)
    base = f"http://127.0.0.1:{port}"
    try:
        deadline = time.monotonic() + 300
        while _get(f"{base}/readyz")[0] != 200:
            assert proc.poll() is None, (tmp_path / "serve.log").read_text()
            assert time.monotonic() < deadline, (tmp_path / "serve.log").read_text()
            time.sleep(0.5)
        robots = json.loads(_get(f"{base}/v1/robots")[1])["robots"]
        assert {r["name"] for r in robots} == {"z1", "ur5"}  # the new table beside a shipped one
        z1 = next(r for r in robots if r["name"] == "z1")
        assert z1["table"]["resolution"] == 0.1 and z1["table"]["nonempty_voxels"] > 0

        body = {
            "object_pose": {"position": {"x": 0.3, "y": 0.0, "z": 0.1},
                            "orientation": {"x": 0, "y": 0, "z": 0, "w": 1}},
            "object": {"type": "cylinder", "radius": 0.025, "height": 0.1},
            "options": {"time_budget": 5.0},
        }  # fmt: skip
        req = urllib.request.Request(
            f"{base}/v1/robots/z1/plan", json.dumps(body).encode(), {"content-type": "application/json"}
        )
        with urllib.request.urlopen(req, timeout=60) as r:
            plan = json.loads(r.read())
        assert plan["success"], plan
        assert plan["trajectory"]["joint_names"] == [f"joint{i}" for i in range(1, 7)]
        assert len(plan["trajectory"]["points"]) >= 2
    finally:
        proc.terminate()
        proc.wait(timeout=30)
        log.close()
    print(f"URDF -> served plan: {time.monotonic() - started:.0f} s")
