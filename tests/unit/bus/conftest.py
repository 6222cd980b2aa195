"""Fixtures for the Zenoh adapter's unit tests: a real bus in-process and a peer on loopback."""

from __future__ import annotations

import time
from collections.abc import Callable, Iterator

import pytest
import zenoh

from gmmgrasp.bus.config import zenoh_config
from gmmgrasp.bus.service import ZenohBus
from gmmgrasp.pools import WorkPools
from gmmgrasp.registry import Registry, load_registry
from gmmgrasp.settings import Settings
from gmmgrasp.testing import free_port as _free_port


@pytest.fixture(name="free_port")
def free_port_fixture() -> Callable[[], int]:
    """A function returning a currently free loopback TCP port."""
    return _free_port


@pytest.fixture(scope="module")
def bus_registry(tmp_path_factory: pytest.TempPathFactory) -> Registry:
    """panda without a table (an empty tables folder): the bus is tested apart from the tables."""
    return load_registry(tmp_path_factory.mktemp("no-tables"), ["panda"], require_tables=False)


@pytest.fixture(scope="module")
def bus(bus_registry: Registry) -> Iterator[ZenohBus]:
    port = _free_port()
    settings = Settings(
        robots=["panda"], require_tables=False, zenoh_listen=[f"tcp/127.0.0.1:{port}"], zenoh_mode="peer"
    )
    pools = WorkPools(settings.pools)
    b = ZenohBus(settings, bus_registry, pools, table_status_period=0.2).start()
    yield b
    b.close()
    pools.shutdown()


@pytest.fixture(scope="module")
def peer(bus: ZenohBus) -> Iterator[zenoh.Session]:
    endpoint = bus.settings.zenoh_listen[0]
    with zenoh.open(zenoh_config("peer", connect=[endpoint])) as session:
        deadline = time.monotonic() + 5.0
        while not list(session.get("gmmgrasp/v1/robots", timeout=0.5)) and time.monotonic() < deadline:
            time.sleep(0.05)
        yield session
