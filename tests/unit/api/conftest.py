"""Fixtures for the HTTP adapter's unit tests: the real app on real robots, driven in-process."""

from __future__ import annotations

from collections.abc import Iterator

import pytest
from fastapi.testclient import TestClient

from gmmgrasp.api.app import create_app
from gmmgrasp.registry import Registry, load_registry
from gmmgrasp.settings import Limits, Settings


@pytest.fixture(scope="session")
def registry_without_tables() -> Registry:
    """panda and ur5 served for IK and info only (no table files needed)."""
    s = Settings(robots=["panda", "ur5"], require_tables=False, zenoh_enabled=False)
    return load_registry(s.tables_dir, s.robots, require_tables=False)


def make_client(registry: Registry, **settings: object) -> TestClient:
    s = Settings(robots=registry.names, require_tables=False, zenoh_enabled=False, **settings)  # type: ignore[arg-type]
    return TestClient(create_app(s, registry), raise_server_exceptions=False)


@pytest.fixture()
def client(registry_without_tables: Registry) -> Iterator[TestClient]:
    with make_client(registry_without_tables) as c:
        yield c


@pytest.fixture()
def small_limits_client(registry_without_tables: Registry) -> Iterator[TestClient]:
    with make_client(registry_without_tables, limits=Limits(max_body_bytes=2048)) as c:
        yield c
