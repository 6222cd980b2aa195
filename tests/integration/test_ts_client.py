"""The TypeScript client (client-ts/) against a live ``gmmgrasp serve``: its node:test suite, run here.

``npm test`` type-checks the client, its tests and the README example with ``tsc --strict``, then
runs them with node's test runner against the deployment's first HTTP service (a loopback
``gmmgrasp serve`` on a free port, started by the integration conftest). Every answer is checked
against openapi.yaml there, and every operation of the document must have been answered.
"""

from __future__ import annotations

import os
import re
import subprocess

import pytest
from service_harness import ROOT, api_headers

pytestmark = pytest.mark.integration

TS = ROOT / "client-ts"


def test_typescript_client_against_the_live_service(http_url: str) -> None:
    if not (TS / "node_modules" / ".bin" / "tsc").exists():
        pytest.fail("client-ts/node_modules is missing: run scripts/setup.sh dev (npm ci in client-ts)")
    key = api_headers().get("Authorization", "").removeprefix("Bearer ")
    env = {**os.environ, "GMMGRASP_URL": http_url, "GMMGRASP_API_KEY": key}
    proc = subprocess.run(["npm", "test"], cwd=TS, env=env, capture_output=True, text=True, timeout=600)
    out = proc.stdout + proc.stderr
    assert proc.returncode == 0, out[-8000:]
    passed = re.search(r"^# pass (\d+)$", out, re.M)
    failed = re.search(r"^# fail (\d+)$", out, re.M)
    assert passed and failed and int(passed.group(1)) >= 15 and failed.group(1) == "0", out[-4000:]
