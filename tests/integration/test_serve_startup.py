"""``gmmgrasp serve`` refuses to start on a missing, corrupt or mismatched table, naming the file; with
its warm-up in the background it is ready first and answers the same."""

from __future__ import annotations

import json
import shutil
import subprocess
import time
import urllib.request
from pathlib import Path
from typing import Any

import pytest
from service_harness import Deployment, free_port, serve_command, start_service

pytestmark = pytest.mark.integration


def _refused(tables_dir: Path, robot: str) -> str:
    cmd = serve_command(free_port(), tables_dir, "peer", listen=[f"tcp/127.0.0.1:{free_port()}"])
    cmd += ["--robot", robot]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
    assert proc.returncode == 2, proc.stdout + proc.stderr
    return proc.stderr


@pytest.fixture()
def local_tables(deployment: Deployment) -> Path:
    if not deployment.local or deployment.tables_dir is None:
        pytest.skip("start-up checks need a local deployment")
    return deployment.tables_dir


def test_missing_table(tmp_path: Path, local_tables: Path) -> None:
    err = _refused(tmp_path, "panda")
    assert str(tmp_path / "panda.npz") in err and "'exists'" in err


def test_corrupt_table(tmp_path: Path, local_tables: Path) -> None:
    data = bytearray((local_tables / "panda.npz").read_bytes())
    data[len(data) // 2] ^= 0xFF  # one flipped byte inside the compressed arrays
    (tmp_path / "panda.npz").write_bytes(bytes(data))
    err = _refused(tmp_path, "panda")
    assert str(tmp_path / "panda.npz") in err and "check '" in err


def test_truncated_table(tmp_path: Path, local_tables: Path) -> None:
    data = (local_tables / "panda.npz").read_bytes()
    (tmp_path / "panda.npz").write_bytes(data[: len(data) // 3])
    err = _refused(tmp_path, "panda")
    assert str(tmp_path / "panda.npz") in err and "check '" in err


def test_table_of_another_robot(tmp_path: Path, local_tables: Path) -> None:
    shutil.copy(local_tables / "panda.npz", tmp_path / "ur5.npz")
    err = _refused(tmp_path, "ur5")
    assert str(tmp_path / "ur5.npz") in err and "'model-hash'" in err


def _post(url: str, body: dict[str, Any]) -> dict[str, Any]:
    request = urllib.request.Request(
        url, data=json.dumps(body).encode(), headers={"content-type": "application/json"}, method="POST"
    )
    with urllib.request.urlopen(request, timeout=120) as response:
        answer: dict[str, Any] = json.loads(response.read())
        return answer


def _warm_up_done(url: str) -> bool:
    with urllib.request.urlopen(f"{url}/metrics", timeout=10) as response:
        return "gmmgrasp_warm_up_done 1.0" in response.read().decode()


def test_background_warm_up_answers_the_same(tmp_path: Path, local_tables: Path) -> None:
    """``warm_up = "background"``: ready before the warm-up, which then ends (the gauge, the log line);
    reachability, IK and grasps answered right at ready equal the answers once warm."""
    service = start_service(
        "service-background-warm-up",
        local_tables,
        tmp_path,
        zenoh_mode="peer",
        listen=[f"tcp/127.0.0.1:{free_port()}"],
        env={"GMMGRASP_WARM_UP": "background", "GMMGRASP_LOG_LEVEL": "info"},
    )
    try:
        base = f"{service.url}/v1/robots/panda"
        pose = {
            "position": {"x": 0.5, "y": 0.0, "z": 0.4},
            "orientation": {"x": 1.0, "y": 0.0, "z": 0.0, "w": 0.0},
        }
        bodies: dict[str, dict[str, Any]] = {
            "reachability": {"poses": [pose, {**pose, "position": {"x": 0.3, "y": 0.2, "z": 0.5}}]},
            "ik": {"pose": pose, "random_seed": 0},
            "grasps": {
                "object_pose": pose,
                "object": {"type": "cylinder", "radius": 0.03, "height": 0.1},
                "n": 5,
                "seed": 0,
            },
        }
        at_ready = {op: _post(f"{base}/{op}", body) for op, body in bodies.items()}
        deadline = time.monotonic() + 600
        while not _warm_up_done(service.url):
            assert service.proc.alive() and time.monotonic() < deadline, service.proc.log()[-3000:]
            time.sleep(0.2)
        warm = {op: _post(f"{base}/{op}", body) for op, body in bodies.items()}
        assert at_ready == warm
        assert len(at_ready["reachability"]["probability"]) == 2 and len(at_ready["grasps"]["grasps"]) == 5
        log = service.proc.log()  # the warm-up started after the service said it serves
        assert "warm-up done in" in log and log.index("gmmgrasp: serving") < log.index("warm-up done in")
    finally:
        service.proc.stop()
