"""HTTP API keys: key lines, settings defaults, and the middleware's 401/403 answers on the real app."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import pytest
from fastapi.testclient import TestClient

from gmmgrasp.api.app import create_app
from gmmgrasp.api.auth import (
    KeyConfigError,
    KeyRing,
    auth_required,
    hash_token,
    is_loopback,
    key_line,
    key_ring,
    new_token,
    parse_key_line,
    read_keys_file,
)
from gmmgrasp.registry import Registry
from gmmgrasp.settings import Auth, Settings

QUERY_KEY = new_token()
FULL_KEY = new_token()
LINES = [key_line("reader", "query", QUERY_KEY), key_line("cell-3", "*", FULL_KEY)]
IK = {"pose": {"position": {"x": 0.4, "y": 0.0, "z": 0.4}, "orientation": {"x": 1, "y": 0, "z": 0, "w": 0}}}


def _bearer(key: str) -> dict[str, str]:
    return {"Authorization": f"Bearer {key}"}


@pytest.fixture()
def secured(registry_without_tables: Registry, client_factory: Callable[..., TestClient]) -> TestClient:
    return client_factory(registry_without_tables, auth=Auth(required=True, keys=LINES))


# ------------------------------------------------------------------------------ keys and settings


def test_a_key_line_round_trips_and_stores_only_the_hash() -> None:
    line = key_line("cell-3", "plan,query", FULL_KEY)
    assert FULL_KEY not in line and hash_token(FULL_KEY) in line
    key = parse_key_line(line)
    assert key.name == "cell-3" and key.scopes == {"query", "plan"} and key.line() == line
    assert parse_key_line(key_line("ops", "*", QUERY_KEY)).scopes == {"query", "plan", "metrics"}


@pytest.mark.parametrize(
    "line",
    [
        "only two",
        "bad/name query sha256:" + "0" * 64,
        "name nope sha256:" + "0" * 64,
        "name query md5:" + "0" * 32,
        "name query sha256:" + "0" * 63,
    ],
)
def test_bad_key_lines_are_refused(line: str) -> None:
    with pytest.raises(KeyConfigError):
        parse_key_line(line)


def test_a_keys_file_names_the_bad_line(tmp_path: Path) -> None:
    path = tmp_path / "keys"
    path.write_text(f"# operators\n{LINES[0]}\n\n{LINES[1]}  # the robot cell\n")
    assert [k.name for k in read_keys_file(path)] == ["reader", "cell-3"]
    path.write_text(f"{LINES[0]}\nbroken line\n")
    with pytest.raises(KeyConfigError, match=f"{path}:2"):
        read_keys_file(path)
    with pytest.raises(KeyConfigError, match="cannot read"):
        read_keys_file(tmp_path / "missing")


def test_key_names_are_unique_and_verify_finds_the_key() -> None:
    ring = KeyRing(parse_key_line(line) for line in LINES)
    assert ring.verify(FULL_KEY) is not None and ring.verify(FULL_KEY).name == "cell-3"  # type: ignore[union-attr]  # verify() was just asserted not None
    assert ring.verify(FULL_KEY + "x") is None
    with pytest.raises(KeyConfigError, match="unique"):
        KeyRing([parse_key_line(LINES[0]), parse_key_line(LINES[0])])


@pytest.mark.parametrize(
    ("host", "loopback"),
    [("127.0.0.1", True), ("127.3.0.1", True), ("::1", True), ("localhost", True), ("0.0.0.0", False),
     ("::", False), ("10.0.0.5", False), ("gmmgrasp.example", False), ("", False)],
)  # fmt: skip
def test_keys_are_required_off_loopback_by_default(host: str, loopback: bool) -> None:
    assert is_loopback(host) is loopback
    assert auth_required(Settings(host=host)) is not loopback
    assert auth_required(Settings(host=host, auth=Auth(required=False))) is False
    assert auth_required(Settings(host=host, auth=Auth(required=True))) is True


def test_keys_required_but_missing_refuse_the_app(registry_without_tables: Registry) -> None:
    with pytest.raises(KeyConfigError, match=r"0\.0\.0\.0.*gmmgrasp keys create"):
        create_app(Settings(host="0.0.0.0", zenoh_enabled=False), registry_without_tables)
    assert key_ring(Settings(host="0.0.0.0", auth=Auth(keys=LINES))) is not None
    assert key_ring(Settings()) is None  # loopback: open


def test_keys_from_the_environment(monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> None:
    (tmp_path / "keys").write_text(LINES[1] + "\n")
    monkeypatch.setenv("GMMGRASP_AUTH__REQUIRED", "true")
    monkeypatch.setenv("GMMGRASP_AUTH__KEYS", f'["{LINES[0]}"]')
    monkeypatch.setenv("GMMGRASP_AUTH__KEYS_FILE", str(tmp_path / "keys"))
    ring = key_ring(Settings())
    assert ring is not None and [k.name for k in ring.keys] == ["reader", "cell-3"]


# ------------------------------------------------------------------------------ the middleware


def test_no_key_is_401_with_a_bearer_challenge(secured: TestClient) -> None:
    r = secured.get("/v1/robots")
    assert r.status_code == 401
    assert r.headers["content-type"] == "application/problem+json"
    assert r.headers["www-authenticate"] == 'Bearer realm="gmmgrasp"'
    assert r.json()["code"] == "unauthorized" and r.json()["type"] == "urn:gmmgrasp:problem:unauthorized"
    assert secured.post("/v1/robots/panda/plan", content=b"{}").status_code == 401  # before the body
    assert secured.get("/v1/robots", headers={"Authorization": f"Basic {FULL_KEY}"}).status_code == 401


def test_an_unknown_key_is_401_invalid_token(secured: TestClient) -> None:
    r = secured.get("/v1/robots", headers=_bearer(FULL_KEY[:-1]))
    assert r.status_code == 401 and r.json()["code"] == "invalid-api-key"
    assert 'error="invalid_token"' in r.headers["www-authenticate"]


def test_a_key_without_the_scope_is_403(secured: TestClient) -> None:
    assert secured.post("/v1/robots/panda/ik", json=IK, headers=_bearer(QUERY_KEY)).status_code == 200
    r = secured.post("/v1/robots/panda/plan", json={}, headers=_bearer(QUERY_KEY))
    assert r.status_code == 403 and r.json()["code"] == "forbidden" and r.json()["scope"] == "plan"
    assert 'error="insufficient_scope", scope="plan"' in r.headers["www-authenticate"]
    assert secured.post("/v1/robots/panda/motion", json={}, headers=_bearer(QUERY_KEY)).status_code == 403
    # the full key passes the check (and then gets the body's own answer: 422 for an empty plan)
    assert secured.post("/v1/robots/panda/plan", json={}, headers=_bearer(FULL_KEY)).status_code == 422


def test_probes_are_open_metrics_and_docs_need_keys(secured: TestClient) -> None:
    assert secured.get("/livez").status_code == 200
    assert secured.get("/readyz").status_code in (200, 503)
    assert secured.get("/metrics").status_code == 401
    assert secured.get("/metrics", headers=_bearer(QUERY_KEY)).status_code == 403
    assert secured.get("/metrics", headers=_bearer(FULL_KEY)).status_code == 200
    for path in ("/docs", "/redoc", "/openapi.json"):
        assert secured.get(path).status_code == 401
        assert secured.get(path, headers=_bearer(QUERY_KEY)).status_code == 200
    assert secured.get("/nowhere", headers=_bearer(QUERY_KEY)).status_code == 404
    assert secured.get("/nowhere").status_code == 401  # no probing of paths without a key


def test_metrics_and_docs_can_be_opened(
    registry_without_tables: Registry, client_factory: Callable[..., TestClient]
) -> None:
    c = client_factory(
        registry_without_tables, auth=Auth(required=True, keys=LINES, open_metrics=True, open_docs=True)
    )
    assert c.get("/metrics").status_code == 200 and c.get("/openapi.json").status_code == 200
    assert c.get("/v1/robots").status_code == 401


def test_open_on_loopback_by_default(client: TestClient) -> None:
    assert client.get("/v1/robots").status_code == 200
    assert client.get("/metrics").status_code == 200
    # a key sent to an open service is ignored, not checked
    assert client.get("/v1/robots", headers=_bearer("not-a-key")).status_code == 200


def test_the_openapi_document_declares_the_scheme(client: TestClient) -> None:
    doc = client.get("/openapi.json").json()
    scheme = doc["components"]["securitySchemes"]["bearerAuth"]
    assert scheme["type"] == "http" and scheme["scheme"] == "bearer"
    assert doc["security"] == [{"bearerAuth": []}]
    assert doc["paths"]["/livez"]["get"]["security"] == []
    assert doc["paths"]["/v1/robots/{robot}/plan"]["post"]["x-gmmgrasp-scope"] == "plan"
    assert doc["paths"]["/v1/robots/{robot}/ik"]["post"]["x-gmmgrasp-scope"] == "query"
    assert {"401", "403"} <= set(doc["paths"]["/v1/robots"]["get"]["responses"])
