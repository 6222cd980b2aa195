"""Every real answer checked against openapi.yaml: an httpx response hook for the generated client.

For each response it finds the operation (method and path template), then requires the status to be
declared, the media type to be declared for it, and a JSON body to validate (JSON Schema 2020-12, the
dialect of OpenAPI 3.1) against the declared schema. It records which operations answered, so a test
can require that every operation of the document was seen.
"""

from __future__ import annotations

import json
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import httpx
import yaml  # type: ignore[import-untyped]  # PyYAML ships no type stubs
from jsonschema import Draft202012Validator

ROOT = Path(__file__).resolve().parents[2]


def _template_regex(template: str) -> re.Pattern[str]:
    parts = re.split(r"(\{[^}]+\})", template)
    body = "".join(
        ("(.+)" if p == "{path}" else "([^/]+)") if p.startswith("{") else re.escape(p) for p in parts
    )
    return re.compile(f"^{body}$")


@dataclass
class AnswerCheck:
    """Call it with an ``httpx.Response`` (``event_hooks={"response": [check]}``)."""

    doc: dict[str, Any] = field(default_factory=lambda: yaml.safe_load((ROOT / "openapi.yaml").read_text()))
    #: (operationId, status) of every answer checked, in order
    seen: list[tuple[str, int]] = field(default_factory=list)
    _validators: dict[str, Draft202012Validator] = field(default_factory=dict)

    def operations(self) -> list[str]:
        return [op["operationId"] for item in self.doc["paths"].values() for op in item.values()]

    def answered(self) -> set[str]:
        """Operations that answered 2xx at least once."""
        return {op for op, status in self.seen if status < 300}

    def _operation(self, method: str, path: str) -> dict[str, Any]:
        # literal templates first, so /v1/robots is not taken for /v1/robots/{robot}
        items = sorted(self.doc["paths"].items(), key=lambda kv: kv[0].count("{"))
        for template, item in items:
            if method in item and _template_regex(template).match(path):
                return dict(item[method])
        raise AssertionError(f"{method.upper()} {path}: no operation of openapi.yaml")

    def _validator(self, schema: dict[str, Any]) -> Draft202012Validator:
        key = json.dumps(schema, sort_keys=True)
        if key not in self._validators:
            self._validators[key] = Draft202012Validator({**schema, "components": self.doc["components"]})
        return self._validators[key]

    def __call__(self, response: httpx.Response) -> None:
        response.read()
        request = response.request
        op = self._operation(request.method.lower(), request.url.path)
        name, status = op["operationId"], response.status_code
        declared = op["responses"].get(str(status)) or op["responses"].get("default")
        assert declared is not None, f"{name}: status {status} not declared ({sorted(op['responses'])})"
        media = response.headers.get("content-type", "").split(";")[0].strip()
        content = declared.get("content", {})
        assert media in content, f"{name} {status}: content type {media!r} not declared ({sorted(content)})"
        if media.endswith("json"):
            errors = sorted(self._validator(content[media]["schema"]).iter_errors(response.json()), key=str)
            assert not errors, f"{name} {status}: {errors[0].message} at {list(errors[0].absolute_path)}"
        self.seen.append((name, status))
