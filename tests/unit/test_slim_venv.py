"""docker/slim_venv.py's removals on a real folder tree: everything named goes, nothing else, and the
robot data the specs name stays."""

from __future__ import annotations

import importlib.util
import os
import sys
from pathlib import Path
from types import ModuleType

ROOT = Path(__file__).resolve().parents[2]


def _slim() -> ModuleType:
    spec = importlib.util.spec_from_file_location("slim_venv", ROOT / "docker" / "slim_venv.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    sys.modules["slim_venv"] = module
    spec.loader.exec_module(module)
    return module


def _tree(root: Path, depth: int, width: int) -> int:
    """Folders ``width`` wide and ``depth`` deep, two files in each; the bytes written."""
    written = 0
    for i in range(width):
        folder = root / f"d{i}"
        folder.mkdir(parents=True)
        for name in ("a.h", "b.txt"):
            (folder / name).write_bytes(b"x" * (i + 1))
            written += i + 1
        if depth > 1:
            written += _tree(folder, depth - 1, width)
    return written


def test_remove_takes_a_whole_tree_with_its_symlinks_and_leaves_what_is_outside(tmp_path: Path) -> None:
    slim = _slim()
    doomed = tmp_path / "include"
    written = _tree(doomed, depth=3, width=4)  # 84 folders
    outside = tmp_path / "keep"
    outside.mkdir()
    (outside / "f").write_text("kept")
    os.symlink(outside, doomed / "d0" / "link_to_folder")  # not followed: the target stays
    os.symlink(outside / "f", doomed / "d1" / "link_to_file")
    assert slim._remove(doomed) == written
    assert not doomed.exists()
    assert (outside / "f").read_text() == "kept"
    assert slim._remove(tmp_path / "absent") == 0


def test_robot_data_keeps_the_files_the_specs_name_and_their_folders(tmp_path: Path) -> None:
    slim = _slim()
    robots = tmp_path / "site" / "cmeel.prefix" / "share" / "example-robot-data" / "robots"
    kept = robots / "panda_description" / "urdf" / "panda.urdf"
    kept.parent.mkdir(parents=True)
    mesh = robots / "panda_description" / "meshes" / "link0.stl"
    mesh.parent.mkdir(parents=True)
    mesh.write_bytes(b"mesh")
    kept.write_text(
        '<robot><mesh filename="package://example-robot-data/robots/panda_description/meshes/link0.stl"/>'
    )
    (robots / "panda_description" / "meshes" / "unused.stl").write_bytes(b"12345")
    _tree(robots / "talos_data", depth=2, width=3)
    (robots / "empty" / "deeper").mkdir(parents=True)
    specs = tmp_path / "specs"
    specs.mkdir()
    (specs / "panda.toml").write_text('urdf = "example-robot-data:panda_description/urdf/panda.urdf"\n')
    assert slim.robot_data(tmp_path / "site", specs) > 0
    left = sorted(p.relative_to(robots).as_posix() for p in robots.rglob("*"))
    assert left == [
        "panda_description",
        "panda_description/meshes",
        "panda_description/meshes/link0.stl",
        "panda_description/urdf",
        "panda_description/urdf/panda.urdf",
    ]
