"""The integration tests' deployment: local processes (``gmmgrasp.testing``) or an external one.

The loopback helpers (free ports, ``gmmgrasp serve`` waited on ``/readyz``, a Zenoh router, metrics
parsing) live in ``gmmgrasp.testing``, shared with ``bench/`` and ``scripts/``; this module adds what
only the tests need: ``GMMGRASP_URL`` / ``GMMGRASP_ZENOH_CONNECT`` point the same tests at an external
deployment instead (the containers use that), with its API key.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

from gmmgrasp.testing import (
    START_TIMEOUT,
    Proc,
    Service,
    free_port,
    metric_samples,
    serve_command,
    server_errors,
    start_router,
    start_service,
    wait_for_queryable,
    wait_ready,
    zenoh_session,
)

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]

__all__ = [
    "ROOT",
    "START_TIMEOUT",
    "Deployment",
    "Proc",
    "Service",
    "api_headers",
    "free_port",
    "metric_samples",
    "serve_command",
    "server_errors",
    "start_router",
    "start_service",
    "wait_for_queryable",
    "wait_ready",
    "zenoh_session",
]


@dataclass
class Deployment:
    """Where the tests send traffic: HTTP base URLs and, per Zenoh topology, how to connect."""

    http_urls: list[str]
    zenoh: dict[str, tuple[str, list[str]]]  # topology -> (session mode, connect endpoints)
    local: bool
    tables_dir: Path | None


def api_headers() -> dict[str, str]:
    """The bearer key of an external deployment that requires one: ``GMMGRASP_API_KEY``, or the file
    ``GMMGRASP_API_KEY_FILE`` names (the compose ``tests`` profile); empty for the local services,
    which bind loopback (no keys needed)."""
    key = os.environ.get("GMMGRASP_API_KEY", "").strip()
    path = os.environ.get("GMMGRASP_API_KEY_FILE")
    if not key and path:
        key = Path(path).read_text().strip()
    return {"Authorization": f"Bearer {key}"} if key else {}
