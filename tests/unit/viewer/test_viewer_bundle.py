"""The committed viewer bundle is what ``viewer/src`` builds to (esbuild, from viewer/package-lock.json)."""

from __future__ import annotations

import os
import shutil
import subprocess
from pathlib import Path

import pytest

from gmmgrasp.viewer import STATIC_DIR

ROOT = Path(__file__).resolve().parents[3]
VIEWER = ROOT / "viewer"


def _need_node_modules() -> None:
    """Skip on a developer machine without node or ``npm ci``; fail in CI (scripts/test.sh installs both)."""
    missing = shutil.which("node") is None or not (VIEWER / "node_modules" / "esbuild").is_dir()
    if missing:
        message = "node and viewer/node_modules are needed (bash scripts/setup_viewer.sh)"
        if os.environ.get("CI"):
            pytest.fail(message)
        pytest.skip(message)


def test_committed_bundle_is_the_build_of_the_sources(tmp_path: Path) -> None:
    _need_node_modules()
    out = tmp_path / "viewer.js"
    subprocess.run(["node", "build.mjs", str(out)], cwd=VIEWER, check=True, timeout=120)
    built = out.read_bytes()
    committed = (STATIC_DIR / "viewer.js").read_bytes()
    assert built == committed, "the bundle is stale: run scripts/build_viewer.sh and commit it"


def test_bundle_has_no_network_dependencies() -> None:
    # the page works offline: no CDN, no remote import in the page or the bundle
    page = (STATIC_DIR / "index.html").read_text()
    assert "http://" not in page and "https://" not in page
    bundle = (STATIC_DIR / "viewer.js").read_text()
    for needle in ('import("http', 'from"http', "https://cdn", "unpkg.com", "jsdelivr"):
        assert needle not in bundle
