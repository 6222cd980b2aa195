"""schemathesis with all its checks against a live service: no 5xx, every answer as documented, every
request valid per the contract accepted (2xx) and every invalid one refused (4xx).

The schema is the service's own ``/openapi.json`` (openapi.yaml with the served limits: the fuzzed
service runs with small plan limits so the run stays bounded, and its document says so). The rules
JSON Schema cannot state are kept by the hooks in ``fuzz_hooks.py``; ``schemathesis.toml`` adds 413
to the statuses that count as a refusal. ``GMMGRASP_FUZZ_EXAMPLES`` examples per operation (100 by
default, as in CI).
"""

from __future__ import annotations

import os
import subprocess
import sys
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import pytest
from service_harness import ROOT, Deployment, Service, api_headers, free_port, start_service

# 100 examples of 14 operations with every check: several minutes on a loaded 2-core machine, over the
# suite's 600 s per-test default (the schemathesis run itself is bounded by its subprocess timeout)
pytestmark = [pytest.mark.integration, pytest.mark.slow, pytest.mark.timeout(1800)]

HERE = Path(__file__).resolve().parent
MAX_EXAMPLES = int(os.environ.get("GMMGRASP_FUZZ_EXAMPLES", "100"))
SEED = os.environ.get("GMMGRASP_FUZZ_SEED", "1")
#: Every check runs; schemathesis' positive_data_acceptance through ``fuzz_hooks``'
#: ``positive_data_acceptance_but_geometry``, which calls it and lets pass exactly the refusals of
#: schema-valid requests that openapi.yaml documents and JSON Schema cannot state
#: (``fuzz_hooks.GEOMETRIC_REFUSALS``).
EXCLUDED = ["--exclude-checks", "positive_data_acceptance"]


@dataclass
class Target:
    url: str
    headers: dict[str, str]


@pytest.fixture(scope="module")
def fuzz_target(deployment: Deployment, tmp_path_factory: pytest.TempPathFactory) -> Iterator[Target]:
    if not deployment.local or deployment.tables_dir is None:
        yield Target(deployment.http_urls[0], api_headers())
        return
    # API keys required (as in the container image), so the auth checks see 401s without the key
    keys_file = tmp_path_factory.mktemp("fuzz-keys") / "api_keys"
    create = [sys.executable, "-m", "gmmgrasp.cli", "keys", "create", "--name", "fuzz", "--scopes", "*"]
    key = subprocess.run(
        [*create, "--keys-file", str(keys_file)], capture_output=True, text=True, check=True
    ).stdout.strip()
    # Every shipped robot, as the container image and a default `gmmgrasp serve` serve them: the
    # served document's robot enum then holds ur5 (6 DOF, no mobile base in its spec) and baxter_left
    # too, so the rules that depend on the robot are fuzzed here as against the containers.
    service: Service = start_service(
        "service-fuzz",
        deployment.tables_dir,
        tmp_path_factory.mktemp("fuzz-logs"),
        shipped_tables=True,
        zenoh_mode="peer",
        listen=[f"tcp/127.0.0.1:{free_port()}"],
        env={
            "GMMGRASP_LIMITS__MAX_PLAN_TIME": "0.5",
            "GMMGRASP_LIMITS__MAX_GRASPS": "200",
            "GMMGRASP_LIMITS__MAX_POSES_PER_REQUEST": "2000",
            "GMMGRASP_AUTH__REQUIRED": "true",
            "GMMGRASP_AUTH__KEYS_FILE": str(keys_file),
            "GMMGRASP_AUTH__OPEN_DOCS": "true",  # schemathesis reads /openapi.json without the key
        },
    )
    try:
        yield Target(service.url, {"Authorization": f"Bearer {key}"})
    finally:
        service.proc.stop()
        log = service.proc.log()
        assert "Traceback" not in log, f"the fuzzed service logged a traceback:\n{log[-4000:]}"


def test_schemathesis_finds_nothing(fuzz_target: Target, tmp_path: Path) -> None:
    # One worker: with two (threads), hypothesis's lambda descriptions call ast.parse concurrently and
    # CPython 3.11.7 fails with "SystemError: AST constructor recursion depth mismatch" (CPython
    # gh-106905, fixed in 3.11.8): seen twice this session, after every generated case had passed.
    cmd = [
        sys.executable, "-m", "schemathesis.cli", "--config-file", str(HERE / "schemathesis.toml"),
        "run", f"{fuzz_target.url}/openapi.json", "--url", fuzz_target.url,
        "--checks", "all", *EXCLUDED, "--max-examples", str(MAX_EXAMPLES), "--seed", SEED, "--workers", "1",
        "--request-timeout", "30", "--no-shrink", "--phases", "examples,coverage,fuzzing",
        "--output-truncate", "false",
        "--report", "junit", "--report-dir", str(tmp_path),
    ]  # fmt: skip
    for name, value in fuzz_target.headers.items():
        cmd += ["--header", f"{name}: {value}"]
    env = {**os.environ, "SCHEMATHESIS_HOOKS": "fuzz_hooks", "PYTHONPATH": str(HERE)}
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=1500, cwd=ROOT, env=env)
    out = proc.stdout + proc.stderr
    (tmp_path / "schemathesis.log").write_text(out)
    start = out.find(" FAILURES ")  # the failures, then the summary
    assert proc.returncode == 0, out[start if start >= 0 else -8000 :][:30_000]
    print(out[out.find(" SUMMARY ") :])  # with -s or -rP: operations, phases, cases, time
