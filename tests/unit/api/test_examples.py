"""The OpenAPI examples are real: every request example succeeds on the shipped panda table, and every
example (request and answer) validates against its schema in the committed document."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
import yaml  # type: ignore[import-untyped]  # PyYAML ships no type stubs
from fastapi.testclient import TestClient
from jsonschema import Draft202012Validator

from gmmgrasp.api.app import create_app
from gmmgrasp.api.examples import REQUESTS
from gmmgrasp.serve import load_for_serving
from gmmgrasp.settings import Settings

ROOT = Path(__file__).resolve().parents[3]


@pytest.fixture(scope="module")
def doc() -> dict[str, Any]:
    loaded: dict[str, Any] = yaml.safe_load((ROOT / "openapi.yaml").read_text())
    return loaded


@pytest.fixture(scope="module")
def shipped() -> Iterator[TestClient]:
    settings = Settings(robots=["panda"], zenoh_enabled=False)
    with TestClient(create_app(settings, load_for_serving(settings))) as client:
        yield client


def _operations(doc: dict[str, Any]) -> Iterator[tuple[str, str, dict[str, Any]]]:
    for path, item in doc["paths"].items():
        for method, op in item.items():
            yield path, method, op


def _valid(doc: dict[str, Any], schema: dict[str, Any], value: Any) -> list[str]:
    validator = Draft202012Validator({**schema, "components": doc["components"]})
    return [f"{list(e.absolute_path)}: {e.message}" for e in validator.iter_errors(value)]


def test_every_body_and_json_answer_has_examples_that_validate(doc: dict[str, Any]) -> None:
    for path, method, op in _operations(doc):
        body = op.get("requestBody", {}).get("content", {}).get("application/json")
        if body is not None:
            assert body.get("examples"), f"{method} {path}: request body without examples"
            for name, ex in body["examples"].items():
                assert not _valid(doc, body["schema"], ex["value"]), (op["operationId"], name)
        for status, response in op["responses"].items():
            for media, content in response.get("content", {}).items():
                examples = [e["value"] for e in content.get("examples", {}).values()]
                if status == "200" and media == "application/json":
                    assert examples, f"{method} {path}: 200 without examples"
                if media.endswith("json") and not examples:  # a problem: its schema carries the example
                    ref = content["schema"].get("$ref", "")
                    named = doc["components"]["schemas"][ref.rsplit("/", 1)[-1]] if ref else content["schema"]
                    examples = named.get("examples", [])
                    assert examples or status != "200", f"{method} {path} {status}: no example"
                for value in examples:
                    assert not _valid(doc, content["schema"], value), (op["operationId"], status)


@pytest.mark.parametrize(
    ("operation", "name"), [(op, name) for op, examples in REQUESTS.items() for name in examples]
)
def test_request_examples_succeed_on_the_shipped_panda(
    shipped: TestClient, doc: dict[str, Any], operation: str, name: str
) -> None:
    path, method, op = next(p for p in _operations(doc) if p[2]["operationId"] == operation)
    r = shipped.request(method, path.replace("{robot}", "panda"), json=REQUESTS[operation][name][1])
    assert r.status_code == 200, r.text[:500]
    assert r.json().get("success", True) is True, r.text[:500]
    assert not _valid(doc, op["responses"]["200"]["content"]["application/json"]["schema"], r.json())
