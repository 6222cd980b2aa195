"""HTTP API keys on a live ``gmmgrasp serve`` (real uvicorn), through the generated client (issue #13).

The service requires keys (``GMMGRASP_AUTH__REQUIRED``) and reads them from a keys file made by
``gmmgrasp keys create``: one key with the ``query`` scope, one with every scope.
"""

from __future__ import annotations

import os
import subprocess
import sys
from collections.abc import Iterator
from dataclasses import dataclass

import httpx
import pytest
from gmmgrasp_client import AuthenticatedClient, Client
from gmmgrasp_client.api.health import livez
from gmmgrasp_client.api.kinematics import solve_ik
from gmmgrasp_client.api.planning import plan_grasp
from gmmgrasp_client.api.robots import list_robots
from gmmgrasp_client.models import (
    CylinderObject,
    IKRequest,
    IKResponse,
    PlanOptionsWire,
    PlanRequest,
    PlanResponse,
    Pose,
    Problem,
    Quaternion,
    RobotList,
    Vector3,
)
from service_harness import ROOT, Service, free_port, start_service

from gmmgrasp.jobs.tiny import build_small_table

pytestmark = pytest.mark.integration

POSE = Pose(position=Vector3(x=0.45, y=0.0, z=0.25), orientation=Quaternion(x=0.0, y=0.0, z=0.0, w=1.0))


@dataclass
class Secured:
    service: Service
    query_key: str
    full_key: str


def _create_key(name: str, scopes: str, keys_file: os.PathLike[str]) -> str:
    """``gmmgrasp keys create``: appends the key line to ``keys_file``, prints the key."""
    cmd = [sys.executable, "-m", "gmmgrasp.cli", "keys", "create", "--name", name, "--scopes", scopes]
    out = subprocess.run([*cmd, "--keys-file", str(keys_file)], capture_output=True, text=True, check=True)
    return out.stdout.strip()


@pytest.fixture(scope="module")
def secured(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Secured]:
    tables = tmp_path_factory.mktemp("auth-tables")
    build_small_table(tables, "panda")
    keys_file = tmp_path_factory.mktemp("auth-keys") / "api_keys"
    query_key = _create_key("reader", "query", keys_file)
    full_key = _create_key("cell-3", "*", keys_file)
    assert query_key not in keys_file.read_text() and full_key not in keys_file.read_text()
    svc = start_service(
        "service-auth",
        tables,
        tmp_path_factory.mktemp("auth-logs"),
        zenoh_mode="peer",
        env={
            "GMMGRASP_ZENOH_ENABLED": "false",
            "GMMGRASP_AUTH__REQUIRED": "true",
            "GMMGRASP_AUTH__KEYS_FILE": str(keys_file),
        },
    )
    try:
        yield Secured(svc, query_key, full_key)
    finally:
        svc.proc.stop()


def _client(s: Secured, key: str | None) -> Client | AuthenticatedClient:
    timeout = httpx.Timeout(30.0)
    if key is None:
        return Client(base_url=s.service.url, timeout=timeout)
    return AuthenticatedClient(base_url=s.service.url, token=key, timeout=timeout)


def test_the_authenticated_client_is_served(secured: Secured) -> None:
    with _client(secured, secured.full_key) as api:
        robots = list_robots.sync(client=api)
        assert isinstance(robots, RobotList) and [r.name for r in robots.robots] == ["panda"]
        body = PlanRequest(
            object_pose=POSE,
            object_=CylinderObject(type_="cylinder", radius=0.033, height=0.115),
            seed=0,
            options=PlanOptionsWire(time_budget=2.0),
        )
        plan = plan_grasp.sync(robot="panda", client=api, body=body)
        assert isinstance(plan, PlanResponse) and plan.success, plan


def test_no_key_is_a_401_problem(secured: Secured) -> None:
    with _client(secured, None) as api:
        r = list_robots.sync_detailed(client=api)
        assert r.status_code == 401 and isinstance(r.parsed, Problem)
        assert r.parsed.code == "unauthorized"
        assert r.headers["www-authenticate"].startswith("Bearer")
        assert (
            isinstance(livez.sync(client=api), object) and livez.sync_detailed(client=api).status_code == 200
        )


def test_a_wrong_key_is_a_401_problem(secured: Secured) -> None:
    with _client(secured, secured.full_key[:-2] + "xx") as api:
        r = list_robots.sync_detailed(client=api)
        assert r.status_code == 401 and isinstance(r.parsed, Problem) and r.parsed.code == "invalid-api-key"


def test_a_key_without_the_plan_scope_is_a_403_problem(secured: Secured) -> None:
    with _client(secured, secured.query_key) as api:
        ik = solve_ik.sync(robot="panda", client=api, body=IKRequest(pose=POSE))
        assert isinstance(ik, IKResponse)
        can = CylinderObject(type_="cylinder", radius=0.033, height=0.115)
        body = PlanRequest(object_pose=POSE, object_=can)
        r = plan_grasp.sync_detailed(robot="panda", client=api, body=body)
        assert r.status_code == 403 and isinstance(r.parsed, Problem)
        assert r.parsed.code == "forbidden" and "insufficient_scope" in r.headers["www-authenticate"]


def test_metrics_and_docs_are_behind_the_key(secured: Secured) -> None:
    url = secured.service.url
    assert httpx.get(f"{url}/metrics").status_code == 401
    assert httpx.get(f"{url}/openapi.json").status_code == 401
    auth = {"Authorization": f"Bearer {secured.full_key}"}
    metrics = httpx.get(f"{url}/metrics", headers=auth)
    assert metrics.status_code == 200 and "gmmgrasp_http_requests_total" in metrics.text
    assert httpx.get(
        f"{url}/openapi.json", headers={"Authorization": f"Bearer {secured.query_key}"}
    ).is_success
    # refused requests are counted, without their keys anywhere in the output
    assert secured.full_key not in metrics.text and secured.full_key not in secured.service.proc.log()


def test_serving_off_loopback_without_keys_is_refused() -> None:
    """Bound to every interface with no key configured, ``serve`` stops before loading anything."""
    env = {k: v for k, v in os.environ.items() if not k.startswith("GMMGRASP_AUTH__")}
    cmd = [
        sys.executable,
        "-m",
        "gmmgrasp.cli",
        "serve",
        "--host",
        "0.0.0.0",
        "--port",
        str(free_port()),
        "--no-zenoh",
    ]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=60, env=env, cwd=ROOT)
    assert proc.returncode == 2, proc.stdout + proc.stderr
    assert "no API key is configured" in proc.stderr and "gmmgrasp keys create" in proc.stderr
