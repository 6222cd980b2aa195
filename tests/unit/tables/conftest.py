"""Tiny real tables, built once per session by the real job (see ``gmmgrasp.jobs.tiny``)."""

from __future__ import annotations

from pathlib import Path

import pytest

from gmmgrasp.jobs.tiny import build_tiny_table


@pytest.fixture(scope="session")
def tiny_table_path(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """Format 2 (no post-model): the tests of the maps, the interpolation and format 1 edit its arrays."""
    return build_tiny_table(tmp_path_factory.mktemp("tiny_table"), "panda", post_model_poses=0)


@pytest.fixture(scope="session")
def tiny_post_table_path(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """Format 3: the tiny build with its post-model (``gmmgrasp.tables.postmodel``)."""
    return build_tiny_table(tmp_path_factory.mktemp("tiny_post_table"), "panda")
