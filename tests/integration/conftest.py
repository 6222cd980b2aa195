"""Live deployment for the integration suite: local processes, or an external one from the environment.

Local (default): a Zenoh router process; service A (HTTP + Zenoh client of the router) and service B
(HTTP + Zenoh peer listening on loopback), both ``gmmgrasp serve`` on a small real table. External:
``GMMGRASP_URL`` (HTTP base URL) and ``GMMGRASP_ZENOH_CONNECT`` (comma-separated router endpoints).
"""

from __future__ import annotations

import os
import sys
from collections.abc import Iterator

import pytest
import zenoh
from service_harness import (
    ROOT,
    Deployment,
    free_port,
    start_router,
    start_service,
    wait_for_queryable,
    zenoh_session,
)

from gmmgrasp.jobs.tiny import build_small_table

sys.path.insert(0, str(ROOT / "client"))  # the generated client, as a user would install it

EXTERNAL_URL = os.environ.get("GMMGRASP_URL")
EXTERNAL_ZENOH = [e.strip() for e in os.environ.get("GMMGRASP_ZENOH_CONNECT", "").split(",") if e.strip()]


@pytest.fixture(scope="session")
def deployment(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Deployment]:
    if EXTERNAL_URL:
        zenoh_targets = {"external": ("client", EXTERNAL_ZENOH)} if EXTERNAL_ZENOH else {}
        yield Deployment([EXTERNAL_URL.rstrip("/")], zenoh_targets, local=False, tables_dir=None)
        return
    tables = tmp_path_factory.mktemp("tables")
    build_small_table(tables, "panda")
    logs = tmp_path_factory.mktemp("logs")
    router_ep = f"tcp/127.0.0.1:{free_port()}"
    peer_ep = f"tcp/127.0.0.1:{free_port()}"
    procs = []
    try:
        router = start_router(router_ep, logs)
        procs.append(router)
        a = start_service("service-a", tables, logs, zenoh_mode="client", connect=[router_ep])
        procs.append(a.proc)
        b = start_service("service-b", tables, logs, zenoh_mode="peer", listen=[peer_ep])
        procs.append(b.proc)
        yield Deployment(
            [a.url, b.url],
            {"router": ("client", [router_ep]), "peer": ("peer", [peer_ep])},
            local=True,
            tables_dir=tables,
        )
    finally:
        for p in reversed(procs):
            p.stop()


@pytest.fixture(scope="session")
def http_url(deployment: Deployment) -> str:
    return deployment.http_urls[0]


def pytest_generate_tests(metafunc: pytest.Metafunc) -> None:
    if "topology" in metafunc.fixturenames:
        names = ["external"] if EXTERNAL_URL else ["router", "peer"]
        if EXTERNAL_URL and not EXTERNAL_ZENOH:
            names = []
        metafunc.parametrize("topology", names, scope="session")


@pytest.fixture(scope="session")
def bus_session(deployment: Deployment, topology: str) -> Iterator[zenoh.Session]:
    """A test client's Zenoh session for one topology (router: client of the router; peer: P2P)."""
    mode, connect = deployment.zenoh[topology]
    with zenoh_session(mode, connect) as session:
        wait_for_queryable(session, "gmmgrasp/v1/robots")
        yield session
