"""Fixtures for the HTTP adapter's unit tests: the real app on real robots, driven in-process."""

from __future__ import annotations

from collections.abc import Callable, Iterator
from pathlib import Path

import pytest
from fastapi.testclient import TestClient

from gmmgrasp.api.app import create_app
from gmmgrasp.jobs.tiny import build_small_table
from gmmgrasp.registry import Registry, load_registry
from gmmgrasp.settings import Limits, Settings


@pytest.fixture(scope="session")
def registry_without_tables(tmp_path_factory: pytest.TempPathFactory) -> Registry:
    """panda and ur5 served for IK and info only, from an empty tables folder."""
    return load_registry(tmp_path_factory.mktemp("no-tables"), ["panda", "ur5"], require_tables=False)


def make_client(registry: Registry, **settings: object) -> TestClient:
    s = Settings(robots=registry.names, require_tables=False, zenoh_enabled=False, **settings)  # type: ignore[arg-type]  # pydantic validates the overrides at run time
    return TestClient(create_app(s, registry), raise_server_exceptions=False)


@pytest.fixture()
def client(registry_without_tables: Registry) -> Iterator[TestClient]:
    with make_client(registry_without_tables) as c:
        yield c


@pytest.fixture()
def small_limits_client(registry_without_tables: Registry) -> Iterator[TestClient]:
    with make_client(registry_without_tables, limits=Limits(max_body_bytes=2048)) as c:
        yield c


@pytest.fixture(scope="session")
def tables_dir(tmp_path_factory: pytest.TempPathFactory) -> Path:
    d = tmp_path_factory.mktemp("tables")
    build_small_table(d, "panda")
    return d


@pytest.fixture(scope="session")
def registry_with_table(tables_dir: Path) -> Registry:
    return load_registry(tables_dir, ["panda"])


@pytest.fixture()
def table_client(registry_with_table: Registry) -> Iterator[TestClient]:
    with make_client(registry_with_table, limits=Limits(max_poses_per_request=50, max_grasps=40)) as c:
        yield c


@pytest.fixture()
def client_factory() -> Callable[..., TestClient]:
    """``make_client(registry, **settings)`` for tests that need their own settings."""
    return make_client
