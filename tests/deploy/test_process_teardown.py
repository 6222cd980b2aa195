"""scripts/local_deploy.py's process handling: a whole group goes, even when it ignores SIGTERM."""

from __future__ import annotations

import os
import sys
import time
from pathlib import Path

import pytest

from .conftest import load_local_deploy

# A leader that ignores SIGTERM and a grandchild that sleeps: both must be gone after stop_group.
STUBBORN = """
import signal, subprocess, sys, time
signal.signal(signal.SIGTERM, signal.SIG_IGN)
child = subprocess.Popen([sys.executable, "-c", "import time; time.sleep(120)"])
print(child.pid, flush=True)
time.sleep(120)
"""


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    # a zombie (exited, not yet reaped by its new parent) counts as gone
    stat = Path(f"/proc/{pid}/stat")
    return not (stat.exists() and stat.read_text().split()[2] == "Z")


def test_stop_group_escalates_to_sigkill_and_takes_the_children(tmp_path: Path) -> None:
    local_deploy = load_local_deploy()
    proc = local_deploy.spawn("stubborn", [sys.executable, "-c", STUBBORN], tmp_path)
    deadline = time.monotonic() + 30
    while not proc.log().strip() and time.monotonic() < deadline:
        time.sleep(0.05)
    grandchild = int(proc.log().split()[0])
    assert _alive(grandchild)
    t0 = time.monotonic()
    local_deploy.stop_group(proc, timeout=0.5)
    assert time.monotonic() - t0 < 5.0
    assert not proc.alive()
    deadline = time.monotonic() + 5
    while _alive(grandchild) and time.monotonic() < deadline:
        time.sleep(0.05)
    assert not _alive(grandchild)
    local_deploy.stop_group(proc, timeout=0.5)  # idempotent


def test_stage_entrypoint_names_what_is_missing(tmp_path: Path) -> None:
    local_deploy = load_local_deploy()
    dockerfile = tmp_path / "Dockerfile"
    dockerfile.write_text(
        'FROM python:3.11 AS a\nENTRYPOINT ["x"]\nFROM a AS b\nCMD ["y"]\n'
        'FROM b AS c\nENTRYPOINT ["z", "-q"]\nFROM python:3.11 AS d\nCMD ["w"]\n'
    )
    assert local_deploy.stage_entrypoint(dockerfile, "a") == ["x"]
    assert local_deploy.stage_entrypoint(dockerfile, "b") == ["x"]  # inherited from its parent stage
    assert local_deploy.stage_entrypoint(dockerfile, "c") == ["z", "-q"]
    with pytest.raises(local_deploy.DeployError, match="stage 'd' declares no exec-form ENTRYPOINT"):
        local_deploy.stage_entrypoint(dockerfile, "d")
    with pytest.raises(local_deploy.DeployError, match="no stage named 'tests'"):
        local_deploy.stage_entrypoint(dockerfile, "tests")
