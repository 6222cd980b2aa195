"""The files a robot's URDF draws with: its mesh URIs, resolved, as the only files the model route serves.

``package://<pkg>/<rest>`` resolves to ``<package_dir>/<pkg>/<rest>`` (as ``Robot.package_dir`` does for
pinocchio); a relative filename resolves against the URDF's folder and is served under the URDF's own
package-relative path. Only files named by a ``<mesh filename=...>`` that exist are served, so the
route can never read anything else on the machine (no ``..``, no absolute paths from the client).
"""

from __future__ import annotations

import functools
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path, PurePosixPath

from gmmgrasp.robots.model import Robot

PACKAGE_SCHEME = "package://"


@dataclass(frozen=True)
class ModelAssets:
    """A robot's URDF text and its mesh files: ``files`` maps a package-relative path
    (``example-robot-data/robots/panda_description/meshes/visual/link0.dae``) to the file on disk."""

    urdf_text: str
    files: dict[str, Path]


def _package_relative(filename: str, urdf_path: Path, package_dir: Path) -> str | None:
    if filename.startswith(PACKAGE_SCHEME):
        rel = PurePosixPath(filename[len(PACKAGE_SCHEME) :])
    else:
        try:
            rel = PurePosixPath((urdf_path.parent / filename).resolve().relative_to(package_dir.resolve()))
        except ValueError:
            return None  # a mesh outside the package folder is not served
    if rel.is_absolute() or ".." in rel.parts:
        return None
    return str(rel)


@functools.lru_cache(maxsize=16)
def model_assets(robot: Robot) -> ModelAssets:
    """The URDF and the mesh files it references (cached per robot: the files do not change)."""
    text = robot.urdf_path.read_text()
    files: dict[str, Path] = {}
    for mesh in ET.fromstring(text).iter("mesh"):
        filename = mesh.get("filename")
        if not filename:
            continue
        rel = _package_relative(filename, robot.urdf_path, robot.package_dir)
        if rel is None:
            continue
        path = robot.package_dir / rel
        if path.is_file():
            files[rel] = path
    return ModelAssets(urdf_text=text, files=files)
