"""schemathesis over openapi.yaml against a live service: no 5xx, every response as documented.

Every operation gets >= 100 generated examples (positive and negative). The fuzzed service runs
with small plan limits so the run stays bounded (a plan asking for more time is a documented 413).
"""

from __future__ import annotations

import os
import subprocess
import sys
from collections.abc import Iterator
from pathlib import Path

import pytest
from service_harness import ROOT, Deployment, Service, free_port, start_service

pytestmark = [pytest.mark.integration, pytest.mark.slow]

CHECKS = "not_a_server_error,response_schema_conformance,content_type_conformance,status_code_conformance"
MAX_EXAMPLES = int(os.environ.get("GMMGRASP_FUZZ_EXAMPLES", "100"))
SEED = os.environ.get("GMMGRASP_FUZZ_SEED", "1")


@pytest.fixture(scope="module")
def fuzz_target(deployment: Deployment, tmp_path_factory: pytest.TempPathFactory) -> Iterator[str]:
    if not deployment.local or deployment.tables_dir is None:
        yield deployment.http_urls[0]
        return
    service: Service = start_service(
        "service-fuzz",
        deployment.tables_dir,
        tmp_path_factory.mktemp("fuzz-logs"),
        zenoh_mode="peer",
        listen=[f"tcp/127.0.0.1:{free_port()}"],
        env={
            "GMMGRASP_LIMITS__MAX_PLAN_TIME": "0.5",
            "GMMGRASP_LIMITS__MAX_GRASPS": "200",
            "GMMGRASP_LIMITS__MAX_POSES_PER_REQUEST": "2000",
        },
    )
    try:
        yield service.url
    finally:
        service.proc.stop()
        log = service.proc.log()
        assert "Traceback" not in log, f"the fuzzed service logged a traceback:\n{log[-4000:]}"


def test_schemathesis_finds_nothing(fuzz_target: str, tmp_path: Path) -> None:
    # One worker: with two (threads), hypothesis's lambda descriptions call ast.parse concurrently and
    # CPython 3.11.7 fails with "SystemError: AST constructor recursion depth mismatch" (CPython
    # gh-106905, fixed in 3.11.8): seen twice this session, after every generated case had passed.
    cmd = [
        sys.executable, "-m", "schemathesis.cli", "run", str(ROOT / "openapi.yaml"), "--url", fuzz_target,
        "--checks", CHECKS, "--max-examples", str(MAX_EXAMPLES), "--seed", SEED, "--workers", "1",
        "--request-timeout", "30", "--no-shrink", "--phases", "examples,coverage,fuzzing",
        "--output-truncate", "false",
        "--report", "junit", "--report-dir", str(tmp_path),
    ]  # fmt: skip
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=500, cwd=ROOT)
    out = proc.stdout + proc.stderr
    assert proc.returncode == 0, out[-8000:]
