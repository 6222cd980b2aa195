"""Served tables: a folder of your own beside the shipped ones; the table facts GET /v1/robots shows."""

from __future__ import annotations

import shutil
from pathlib import Path

from gmmgrasp.operations import table_info
from gmmgrasp.registry import load_registry
from gmmgrasp.serve import served_tables_dirs
from gmmgrasp.settings import DEFAULT_TABLES_DIR, Settings


def test_own_tables_are_served_with_the_shipped_ones(tmp_path: Path) -> None:
    shutil.copy(DEFAULT_TABLES_DIR / "ur5.npz", tmp_path / "ur5.npz")
    dirs = served_tables_dirs(Settings(tables_dir=tmp_path, zenoh_enabled=False))
    assert dirs == [tmp_path, DEFAULT_TABLES_DIR]
    registry = load_registry(dirs, ["ur5", "panda"])
    assert registry.names == ["ur5", "panda"]
    assert registry.get("ur5").table_path == tmp_path / "ur5.npz"  # yours shadows the shipped one
    assert registry.get("panda").table_path == DEFAULT_TABLES_DIR / "panda.npz"
    only_mine = Settings(tables_dir=tmp_path, shipped_tables=False, zenoh_enabled=False)
    assert served_tables_dirs(only_mine) == [tmp_path]
    assert served_tables_dirs(Settings(zenoh_enabled=False)) == [DEFAULT_TABLES_DIR]


def test_table_info_counts_voxels_and_rounds_the_resolution() -> None:
    loaded = load_registry(DEFAULT_TABLES_DIR, ["ur5"]).get("ur5")
    info = table_info(loaded)
    assert info is not None and loaded.table is not None
    grid = loaded.table.grid
    assert grid.resolution != 0.05  # the grid stores float32 0.05 = 0.0500000007...
    assert info.resolution == 0.05  # the wire says what the build was asked for
    assert info.voxels == 50 * 50 * 51 == grid.size
    assert info.nonempty_voxels == loaded.table.n_slots > 1000
