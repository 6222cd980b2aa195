"""``gmmgrasp serve`` refuses to start on a missing, corrupt or mismatched table, naming the file."""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import pytest
from service_harness import Deployment, free_port, serve_command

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
