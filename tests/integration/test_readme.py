"""The README's code blocks, run verbatim in order against a live service (issue 19).

Every ```bash and ```python block runs, except those listed in ``NOT_RUN`` with the reason; a block
that starts a service (``scripts/serve.sh``, ``gmmgrasp serve``) is started in the background, the
test waits for ``/readyz`` and stops it before the next service block and at the end. Blocks run in
a scratch folder that links the repository's ``.venv``, ``scripts``, ``tables`` and ``client`` (so
the walk-through's files land there), with ``GMMGRASP_PORT`` / ``GMMGRASP_ZENOH_LISTEN`` pointing the
service at free loopback ports and ``GMMGRASP_URL`` / ``GMMGRASP_ZENOH_ENDPOINT`` telling the
snippets where it is (the README's defaults are 8000 and 7447). ```toml blocks that describe a robot
spec are validated as one.
"""

from __future__ import annotations

import os
import re
import signal
import subprocess
import sys
import time
import tomllib
import urllib.request
from dataclasses import dataclass
from pathlib import Path

import pytest
from service_harness import free_port

from gmmgrasp.robots.spec import RobotSpec

pytestmark = [pytest.mark.integration, pytest.mark.slow]

ROOT = Path(__file__).resolve().parents[2]
README = ROOT / "README.md"

#: Blocks not run, by a command they contain: each needs what a test machine does not have.
NOT_RUN = {
    "scripts/test.sh": "the command this test runs inside",
    "gmmgrasp motion --robot panda --scene scene.yaml": "needs your MoveIt scene and request files",
    "gmmgrasp build-table --robot panda --resolution 0.05": "a 30 min build, and a Ray cluster",
    "docker compose": "needs a Docker engine (tests/deploy checks the compose files)",
    "gmmgrasp keys create": "writes /etc/gmmgrasp and binds 0.0.0.0",
    "GMMGRASP_ZENOH_MODE=client GMMGRASP_ZENOH_CONNECT=tls": "needs a TLS Zenoh router",
}


@dataclass(frozen=True)
class Block:
    lang: str
    line: int
    text: str

    @property
    def first(self) -> str:
        return next((ln for ln in self.text.splitlines() if ln.strip() and not ln.startswith("#")), "")

    @property
    def starts_service(self) -> bool:
        return self.lang == "bash" and bool(
            re.match(r"(\S+=\S+ )*(scripts/serve\.sh|\S*gmmgrasp serve)", self.first)
        )


def readme_blocks() -> list[Block]:
    text = README.read_text()
    out = []
    for m in re.finditer(r"^```(\w*)[^\n]*\n(.*?)^```", text, re.MULTILINE | re.DOTALL):
        out.append(Block(m.group(1), text.count("\n", 0, m.start()) + 1, m.group(2)))
    return out


def _skipped(block: Block) -> str | None:
    return next((why for command, why in NOT_RUN.items() if command in block.text), None)


def test_not_run_list_matches_the_readme() -> None:
    texts = [b.text for b in readme_blocks()]
    for command in NOT_RUN:
        assert any(command in t for t in texts), f"NOT_RUN names a block the README no longer has: {command}"


def test_toml_spec_blocks_are_valid_specs() -> None:
    specs = [b for b in readme_blocks() if b.lang == "toml" and re.search(r"^urdf\s*=", b.text, re.MULTILINE)]
    assert specs
    for b in specs:
        RobotSpec.model_validate(tomllib.loads(b.text))


class _Service:
    def __init__(self, block: Block, cwd: Path, env: dict[str, str], log: Path) -> None:
        self.log = log
        self.out = log.open("w")
        self.proc = subprocess.Popen(
            ["bash", "-c", block.text], cwd=cwd, env=env, stdout=self.out, stderr=subprocess.STDOUT,
            start_new_session=True,  # its own process group: stopped with everything it started
        )  # fmt: skip

    def wait_ready(self, url: str, timeout: float) -> None:
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            assert self.proc.poll() is None, self.log.read_text()
            try:
                with urllib.request.urlopen(f"{url}/readyz", timeout=2) as r:
                    if r.status == 200:
                        return
            except OSError:
                pass
            time.sleep(0.5)
        raise AssertionError(f"not ready in {timeout:.0f} s:\n{self.log.read_text()}")

    def stop(self) -> None:
        if self.proc.poll() is None:
            os.killpg(self.proc.pid, signal.SIGTERM)
            try:
                self.proc.wait(timeout=30)
            except subprocess.TimeoutExpired:
                os.killpg(self.proc.pid, signal.SIGKILL)
                self.proc.wait(timeout=10)
        self.out.close()


def test_readme_blocks_run_verbatim(tmp_path: Path) -> None:
    for name in (".venv", "scripts", "tables", "client"):
        (tmp_path / name).symlink_to(ROOT / name)
    port, zenoh_port = free_port(), free_port()
    env = {
        **os.environ,
        "GMMGRASP_PORT": str(port),
        "GMMGRASP_ZENOH_LISTEN": f"tcp/127.0.0.1:{zenoh_port}",
        "GMMGRASP_URL": f"http://127.0.0.1:{port}",
        "GMMGRASP_ZENOH_ENDPOINT": f"tcp/127.0.0.1:{zenoh_port}",
    }
    env.pop("GMMGRASP_ROBOT_SPECS_DIR", None)
    service: _Service | None = None
    ran: list[int] = []
    try:
        for block in readme_blocks():
            if block.lang not in ("bash", "python") or _skipped(block):
                continue
            where = f"README.md line {block.line} ({block.lang}: {block.first[:60]!r})"
            if block.starts_service:
                if service is not None:
                    service.stop()
                service = _Service(block, tmp_path, env, tmp_path / f"service-{block.line}.log")
                service.wait_ready(env["GMMGRASP_URL"], 600)
                ran.append(block.line)
                continue
            cmd = (
                ["bash", "-eu", "-c", block.text]  # no pipefail, as in a shell: `curl | head` is fine
                if block.lang == "bash"
                else [sys.executable, "-"]
            )
            proc = subprocess.run(
                cmd, cwd=tmp_path, env=env, capture_output=True, text=True, timeout=600,
                input=block.text if block.lang == "python" else None,
            )  # fmt: skip
            output = proc.stdout + proc.stderr
            assert proc.returncode == 0, f"{where} exited {proc.returncode}:\n{output[-4000:]}"
            # an answer the README shows must be an answer, not an error problem
            assert "urn:gmmgrasp:problem" not in output, f"{where} got a problem answer:\n{output[-4000:]}"
            ran.append(block.line)
    finally:
        if service is not None:
            service.stop()
    assert len(ran) >= 8, ran  # quick start, curl, Zenoh, client, library, the walk-through's steps
