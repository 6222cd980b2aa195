"""Both generated clients match openapi.yaml, and the README's examples compile against them.

The clients are regenerated into a temporary folder by the same script that writes the committed
ones (``scripts/generate_client.sh --out``) and compared file by file. The README's JSON payloads
(its curl examples) must type-check as the request bodies of their routes in the TypeScript types
(``tsc --strict``), and its TypeScript example is ``client-ts/examples/readme.ts``, which the
TypeScript tests run against a live service.
"""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[3]
TS = ROOT / "client-ts"
NODE_BIN = TS / "node_modules" / ".bin"


def _need_node_modules() -> None:
    if not (NODE_BIN / "tsc").exists() or not (NODE_BIN / "openapi-typescript").exists():
        pytest.fail("client-ts/node_modules is missing: run scripts/setup.sh dev (npm ci in client-ts)")


def _files(root: Path) -> dict[str, bytes]:
    return {
        str(p.relative_to(root)): p.read_bytes()
        for p in sorted(root.rglob("*"))
        # what pip and Python leave there (an editable install's egg-info, bytecode) is not generated
        if p.is_file() and not any(part == "__pycache__" or part.endswith(".egg-info") for part in p.parts)
    }


def test_committed_clients_match_openapi_yaml(tmp_path: Path) -> None:
    _need_node_modules()
    proc = subprocess.run(
        ["bash", "scripts/generate_client.sh", "--out", str(tmp_path)],
        cwd=ROOT, capture_output=True, text=True, timeout=300,
    )  # fmt: skip
    assert proc.returncode == 0, proc.stdout + proc.stderr
    stale = "stale: run python scripts/export_openapi.py and bash scripts/generate_client.sh"
    fresh, committed = _files(tmp_path / "client"), _files(ROOT / "client")
    assert sorted(fresh) == sorted(committed), f"client/ files differ: {stale}"
    changed = [name for name in fresh if fresh[name] != committed[name]]
    assert not changed, f"client/ {changed[:5]}: {stale}"
    ts = (tmp_path / "client-ts" / "src" / "schema.ts").read_text()
    assert ts == (TS / "src" / "schema.ts").read_text(), f"client-ts/src/schema.ts: {stale}"


def _readme() -> str:
    return (ROOT / "README.md").read_text()


def readme_payloads() -> list[tuple[str, dict[str, object]]]:
    """``(path template, body)`` of every ``curl -X POST $B/v1/robots/<robot>/<op> ... -d '<json>'``."""
    found = re.findall(r"-X POST \$B/v1/robots/[a-z0-9_]+/([a-z-]+)[^\n]*\\\n\s*-d '(.*?)'", _readme(), re.S)
    return [(f"/v1/robots/{{robot}}/{op}", json.loads(body)) for op, body in found]


def test_readme_payloads_type_check_in_typescript() -> None:
    _need_node_modules()
    payloads = readme_payloads()
    ops = {path.rsplit("/", 1)[1] for path, _ in payloads}
    assert {"reachability", "grasps", "ik", "plan", "motion"} <= ops, ops
    lines = ['import type { paths } from "../src/schema.js";', ""]
    lines.append("type Body<P extends keyof paths> = paths[P] extends { post: { requestBody?: infer B } }")
    lines.append(
        '  ? NonNullable<B> extends { content: { "application/json": infer J } } ? J : never : never;'
    )
    for i, (path, body) in enumerate(payloads):
        lines.append(f'export const payload{i}: Body<"{path}"> = {json.dumps(body)};')
    check = TS / ".readme-check"
    shutil.rmtree(check, ignore_errors=True)
    check.mkdir()
    try:
        (check / "payloads.ts").write_text("\n".join(lines) + "\n")
        (check / "tsconfig.json").write_text(
            json.dumps(
                {
                    "extends": "../tsconfig.json",
                    "include": ["payloads.ts"],
                    "compilerOptions": {"noEmit": True},
                }
            )
        )
        proc = subprocess.run(
            [str(NODE_BIN / "tsc"), "-p", str(check)], cwd=TS, capture_output=True, text=True, timeout=300
        )
        assert proc.returncode == 0, proc.stdout + proc.stderr
    finally:
        shutil.rmtree(check, ignore_errors=True)


def test_readme_typescript_example_is_the_tested_one() -> None:
    blocks = re.findall(r"```ts\n(.*?)```", _readme(), re.S)
    assert blocks, "README.md has no ```ts example"
    assert blocks[0] == (TS / "examples" / "readme.ts").read_text(), (
        "README's TypeScript example differs from client-ts/examples/readme.ts (the one the tests run)"
    )


#: Redocly's recommended rules warn here, and each warning is right to stay:
JUSTIFIED_WARNINGS = {
    # the probes take no parameters or body and are open without a key: no request to them is a 4xx
    ("operation-4xx-response", "#/paths/~1livez/get/responses"),
    ("operation-4xx-response", "#/paths/~1readyz/get/responses"),
}


def test_redocly_lint_recommended_has_no_errors_and_only_justified_warnings() -> None:
    _need_node_modules()
    env = {**os.environ, "REDOCLY_TELEMETRY": "off", "REDOCLY_SUPPRESS_UPDATE_NOTICE": "true"}
    proc = subprocess.run(
        [str(NODE_BIN / "redocly"), "lint", "openapi.yaml", "--format", "json"],
        cwd=ROOT, env=env, capture_output=True, text=True, timeout=300,
    )  # fmt: skip
    report = json.loads(proc.stdout)
    problems = {(p["ruleId"], p["severity"], p["location"][0]["pointer"]) for p in report["problems"]}
    assert report["totals"]["errors"] == 0, problems
    assert {(rule, where) for rule, _, where in problems} == JUSTIFIED_WARNINGS, problems
