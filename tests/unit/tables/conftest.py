"""A tiny real table, built once per session by the real job (see ``gmmgrasp.jobs.tiny``)."""

from __future__ import annotations

from pathlib import Path

import pytest

from gmmgrasp.jobs.tiny import build_tiny_table


@pytest.fixture(scope="session")
def tiny_table_path(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return build_tiny_table(tmp_path_factory.mktemp("tiny_table"), "panda")
