"""Fitted mesh covers kept on disk (``GMMGRASP_KERNEL_CACHE_DIR``): read back equal, refitted when absent,
unreadable or for other inputs, and never written without the variable. A real Panda link mesh."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from gmmgrasp import kernel_cache
from gmmgrasp.collision import spheres
from gmmgrasp.collision.robot_geometry import mesh_arrays, robot_geometry
from gmmgrasp.robots import Robot


@pytest.fixture
def link_mesh(panda: Robot) -> tuple[np.ndarray, np.ndarray]:
    geo = robot_geometry(panda)
    return mesh_arrays(geo.geometry_model.geometryObjects[1].geometry)  # link1, a mesh


def _covers(folder: Path) -> list[Path]:
    return sorted(folder.rglob("mesh-cover-*.npz"))


def test_a_cover_is_read_back_without_fitting(
    link_mesh: tuple[np.ndarray, np.ndarray], tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setenv(kernel_cache.ENV, str(tmp_path))
    fitted = spheres.fit_mesh_spheres(*link_mesh)
    assert len(_covers(tmp_path)) == 1
    digest = kernel_cache.file_digest(spheres.__file__)
    assert _covers(tmp_path)[0].parent == tmp_path / "data" / "collision" / digest

    def no_fit(*_: object) -> None:
        raise AssertionError("fitted again although the cover is on disk")

    monkeypatch.setattr(spheres, "_fit_mesh_spheres", no_fit)
    again = spheres.fit_mesh_spheres(*link_mesh)
    np.testing.assert_array_equal(again[0], fitted[0])
    np.testing.assert_array_equal(again[1], fitted[1])
    with pytest.raises(AssertionError, match="fitted again"):  # other inputs: another key
        spheres.fit_mesh_spheres(*link_mesh, max_spheres=3)


def test_the_cached_cover_is_the_fitted_one(
    link_mesh: tuple[np.ndarray, np.ndarray], tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.delenv(kernel_cache.ENV, raising=False)
    plain = spheres.fit_mesh_spheres(*link_mesh)
    monkeypatch.setenv(kernel_cache.ENV, str(tmp_path))
    spheres.fit_mesh_spheres(*link_mesh)
    cached = spheres.fit_mesh_spheres(*link_mesh)
    np.testing.assert_array_equal(cached[0], plain[0])
    np.testing.assert_array_equal(cached[1], plain[1])


def test_no_variable_no_file(
    link_mesh: tuple[np.ndarray, np.ndarray], tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.delenv(kernel_cache.ENV, raising=False)
    monkeypatch.chdir(tmp_path)
    spheres.fit_mesh_spheres(*link_mesh)
    assert _covers(tmp_path) == []


@pytest.mark.parametrize("content", [b"", b"not an npz", None])
def test_an_unreadable_cover_is_fitted_again_and_replaced(
    content: bytes | None,
    link_mesh: tuple[np.ndarray, np.ndarray],
    tmp_path: Path,
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    monkeypatch.setenv(kernel_cache.ENV, str(tmp_path))
    fitted = spheres.fit_mesh_spheres(*link_mesh)
    (path,) = _covers(tmp_path)
    if content is None:  # a readable npz of the wrong shapes
        np.savez(path, centres=np.zeros(4), radii=np.zeros(2))
    else:
        path.write_bytes(content)
    again = spheres.fit_mesh_spheres(*link_mesh)
    np.testing.assert_array_equal(again[1], fitted[1])
    with np.load(path) as f:
        np.testing.assert_array_equal(f["radii"], fitted[1])


def test_a_read_only_cache_still_fits(
    link_mesh: tuple[np.ndarray, np.ndarray], tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    blocked = tmp_path / "file"
    blocked.write_text("a file where the cache folder would be")
    monkeypatch.setenv(kernel_cache.ENV, str(blocked))
    centres, radii = spheres.fit_mesh_spheres(*link_mesh)
    assert centres.shape == (radii.shape[0], 3) and radii.shape[0] >= 1
