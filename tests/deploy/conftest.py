"""Shared helpers for the deployment tests: the local-deployment script, imported as a module."""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path
from types import ModuleType

SCRIPT = Path(__file__).resolve().parents[2] / "scripts" / "local_deploy.py"


def load_local_deploy() -> ModuleType:
    """``scripts/local_deploy.py`` (not a package), loaded once and registered as ``local_deploy``."""
    if "local_deploy" in sys.modules:
        return sys.modules["local_deploy"]
    spec = importlib.util.spec_from_file_location("local_deploy", SCRIPT)
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    sys.modules["local_deploy"] = module  # dataclasses resolve their annotations through sys.modules
    spec.loader.exec_module(module)
    return module
