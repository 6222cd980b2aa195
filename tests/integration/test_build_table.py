"""``gmmgrasp build-table`` end to end through the CLI: local pool, a real Ray head, kill and resume.

Every build uses the same options and seed, so every backend and every interrupted-then-resumed
run must produce arrays identical to the uninterrupted in-process build.
"""

from __future__ import annotations

import json
import os
import shutil
import signal
import subprocess
import sys
import time
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pytest

from gmmgrasp.tables import read_table_file
from gmmgrasp.testing import free_port

pytestmark = [pytest.mark.integration, pytest.mark.slow]

TINY_ARGS = [
    "--robot", "panda", "--resolution", "0.25", "--samples", "150",
    "--region", "0.25,0.75,-0.25,0.25,0.0,0.75", "--max-attempts", "1500",
    "--selection", "bic", "--max-components", "3", "--accuracy-poses", "300", "--seed", "3",
]  # fmt: skip


def _cli(*args: str) -> list[str]:
    return [sys.executable, "-m", "gmmgrasp.cli", *args]


def _env() -> dict[str, str]:
    env = dict(os.environ)
    env["RAY_USAGE_STATS_ENABLED"] = "0"
    env.setdefault("OMP_NUM_THREADS", "1")
    return env


def _build(out: Path, *extra: str, timeout: float = 240) -> subprocess.CompletedProcess[str]:
    res = subprocess.run(
        _cli("build-table", *TINY_ARGS, "--out", str(out), *extra),
        capture_output=True,
        text=True,
        timeout=timeout,
        env=_env(),
    )
    assert res.returncode == 0, res.stdout + res.stderr
    return res


def _arrays(path: Path) -> dict[str, np.ndarray]:
    arrays, _ = read_table_file(path)
    return {k: v for k, v in arrays.items() if k not in ("metadata", "metadata_sha256")}


def _assert_same_arrays(a: Path, b: Path) -> None:
    x, y = _arrays(a), _arrays(b)
    assert x.keys() == y.keys()
    for name in x:
        assert x[name].dtype == y[name].dtype and x[name].shape == y[name].shape, name
        assert x[name].tobytes() == y[name].tobytes(), f"array {name!r} differs"


def _verify(path: Path) -> dict:  # type: ignore[type-arg]  # the verify-table JSON report: any JSON
    res = subprocess.run(
        _cli("verify-table", str(path), "--json"), capture_output=True, text=True, timeout=120
    )
    assert res.returncode == 0, res.stdout + res.stderr
    return json.loads(res.stdout)  # type: ignore[no-any-return]  # json.loads is Any


@pytest.fixture(scope="module")
def reference(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The uninterrupted in-process build every other build must equal."""
    out = tmp_path_factory.mktemp("reference") / "panda.npz"
    _build(out, "--workers", "1", "--no-progress", "--no-report")
    return out


def test_local_pool_build_verifies_and_matches(reference: Path, tmp_path: Path) -> None:
    out = tmp_path / "pool.npz"
    # progress bar on: exercise it; the report drawn next to the table, small (its figures, not its curves)
    res = _build(out, "--workers", "2", "--chunk-size", "3", "--report-poses", "100", "--report-grasps", "10")
    assert "voxel/s" in res.stderr and "IK/s" in res.stderr
    meta = _verify(out)
    assert meta["verify"]["ok"] and meta["robot_name"] == "panda"
    assert meta["accuracy"]["n_poses"] == 300
    assert 0.0 <= meta["accuracy"]["precision_at_recall_90"] <= 1.0
    groups = meta["accuracy"]["by_voxel_sampling"]["groups"]
    assert sum(g["n_poses"] for g in groups.values()) == 300
    assert set(groups) == {"at_target", "capped_below_target", "no_model"}
    manifest = json.loads((tmp_path / "pool.manifest.json").read_text())
    assert manifest["seed"] == 3 and "build-table" in manifest["command"]
    assert manifest["machine"]["cpu_count"] >= 1 and manifest["wall_seconds_this_run"] > 0
    assert manifest["report"] == "pool.report/index.html"
    assert 'src="reachability_slices.png"' in (tmp_path / manifest["report"]).read_text()
    assert f"report: {tmp_path / 'pool.report' / 'index.html'}" in res.stdout
    _assert_same_arrays(out, reference)


@pytest.fixture
def ray_head(tmp_path: Path) -> Iterator[str]:
    """A real single-node Ray head on loopback, owned by this test (its process group)."""
    pytest.importorskip("ray")
    port = free_port()
    temp_dir = Path("/tmp") / f"gmmgrasp-ray-{os.getpid()}-{port}"  # short: Ray's socket paths are bounded
    ray_bin = Path(sys.executable).with_name("ray")
    log = open(tmp_path / "ray_head.log", "w")  # noqa: SIM115  # closed in teardown
    proc = subprocess.Popen(
        [
            str(ray_bin), "start", "--head", "--block", "--port", str(port),
            "--node-ip-address", "127.0.0.1", "--num-cpus", "1", "--include-dashboard=false",
            "--disable-usage-stats", "--temp-dir", str(temp_dir),
        ],
        stdout=log,
        stderr=subprocess.STDOUT,
        env=_env(),
        start_new_session=True,
    )  # fmt: skip
    try:
        deadline = time.monotonic() + 90
        while time.monotonic() < deadline:
            assert proc.poll() is None, (tmp_path / "ray_head.log").read_text()
            if "Ray runtime started" in (tmp_path / "ray_head.log").read_text():
                break
            time.sleep(0.5)
        else:
            pytest.fail("Ray head did not start within 90 s")
        yield f"127.0.0.1:{port}"
    finally:
        # stop exactly the processes this test started: the head's process group
        for sig, wait in ((signal.SIGTERM, 20), (signal.SIGKILL, 10)):
            try:
                os.killpg(proc.pid, sig)
            except ProcessLookupError:
                break
            try:
                proc.wait(timeout=wait)
                time.sleep(0.5)
                os.killpg(proc.pid, 0)  # children left in the group?
            except (subprocess.TimeoutExpired, ProcessLookupError, PermissionError):
                pass
        log.close()
        shutil.rmtree(temp_dir, ignore_errors=True)


def test_ray_head_build_matches_local(reference: Path, ray_head: str, tmp_path: Path) -> None:
    out = tmp_path / "ray.npz"
    res = _build(
        out, "--ray-address", ray_head, "--chunk-size", "4", "--no-progress", "--no-report", timeout=300
    )
    assert "wrote" in res.stdout
    manifest = json.loads((tmp_path / "ray.manifest.json").read_text())
    assert manifest["backend"]["ray_address"] == ray_head
    assert _verify(out)["verify"]["ok"]
    _assert_same_arrays(out, reference)


def test_sigkill_then_resume_redoes_nothing(reference: Path, tmp_path: Path) -> None:
    out = tmp_path / "resumed.npz"
    ckpt = tmp_path / "chunks"
    args = [
        "--out",
        str(out),
        "--workers",
        "1",
        "--chunk-size",
        "1",
        "--checkpoint-dir",
        str(ckpt),
        "--no-progress",
        "--no-report",
    ]
    proc = subprocess.Popen(
        _cli("build-table", *TINY_ARGS, *args),
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        env=_env(),
        start_new_session=True,
    )
    deadline = time.monotonic() + 180
    while time.monotonic() < deadline and proc.poll() is None:
        if len(list(ckpt.glob("chunk_*.npz"))) >= 3:
            break
        time.sleep(0.02)
    assert proc.poll() is None, "build finished before it could be killed"
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait(timeout=30)
    assert not out.exists()
    done = {p.name: (p.stat().st_ino, p.stat().st_mtime_ns) for p in ckpt.glob("chunk_*.npz")}
    total = json.loads((ckpt / "build.json").read_text())["n_chunks"]
    assert 3 <= len(done) < total

    res = subprocess.run(
        _cli("build-table", *TINY_ARGS, *args), capture_output=True, text=True, timeout=240, env=_env()
    )
    assert res.returncode == 0, res.stdout + res.stderr
    for name, stamp in done.items():
        p = ckpt / name
        assert (p.stat().st_ino, p.stat().st_mtime_ns) == stamp, f"{name} was recomputed"
    manifest = json.loads((tmp_path / "resumed.manifest.json").read_text())
    assert manifest["chunks"]["resumed_from_checkpoints"] == len(done)
    assert manifest["chunks"]["computed_this_run"] == total - len(done)
    _assert_same_arrays(out, reference)
