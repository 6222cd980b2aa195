"""The browser viewer: a static page and its bundle (built from ``viewer/`` by scripts/build_viewer.sh)."""

from pathlib import Path

#: Folder of index.html and the built bundle, shipped as package data.
STATIC_DIR = Path(__file__).resolve().parent / "static"

__all__ = ["STATIC_DIR"]
