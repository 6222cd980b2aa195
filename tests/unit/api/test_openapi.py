"""The OpenAPI contract: committed file in sync, stable operationIds, named schemas, no tuples."""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[3]
sys.path.insert(0, str(ROOT / "scripts"))

import export_openapi  # noqa: E402  # the script lives outside the package


def _walk(node: Any) -> Any:
    if isinstance(node, dict):
        yield node
        for v in node.values():
            yield from _walk(v)
    elif isinstance(node, list):
        for v in node:
            yield from _walk(v)


def test_committed_openapi_yaml_matches_the_app() -> None:
    committed = (ROOT / "openapi.yaml").read_text()
    assert committed == export_openapi.render(export_openapi.openapi_document()), (
        "openapi.yaml is stale: run python scripts/export_openapi.py (and scripts/generate_client.sh)"
    )


def test_contract_rules() -> None:
    doc = export_openapi.openapi_document()
    assert not any("prefixItems" in n for n in _walk(doc)), "tuple-typed field in the wire models"
    ids = [op["operationId"] for path in doc["paths"].values() for op in path.values()]
    assert len(ids) == len(set(ids))
    assert {"list_robots", "get_robot", "solve_ik", "livez", "readyz", "metrics"} <= set(ids)
    for path, item in doc["paths"].items():
        for method, op in item.items():
            body = op.get("requestBody")
            if body:
                schema = body["content"]["application/json"]["schema"]
                assert "$ref" in schema, f"{method} {path}: request body is not a named schema"
            for status, resp in op["responses"].items():
                if status.startswith(("4", "5")) and path.startswith("/v1"):
                    assert list(resp["content"]) == ["application/problem+json"], (path, status)
    assert "HTTPValidationError" not in doc["components"]["schemas"]
