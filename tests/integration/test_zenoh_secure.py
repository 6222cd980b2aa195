"""Zenoh with TLS, user/password authentication and access control, against a real router process.

The router runs ``docker/zenoh-router.secure.json5`` as shipped, with only the listen port, the
certificate paths (a CA and certificate made for this run) and the credentials file replaced. The
service is a ``gmmgrasp serve`` client of it (user ``gmmgrasp``); agents are test sessions (user
``panda-agent``). Refusals are checked against a positive control in the same test wherever the
refused thing is an absence (a sample that never arrives, a reply that is not sent).
"""

from __future__ import annotations

import json
import secrets
import threading
import time
from collections.abc import Iterator
from dataclasses import dataclass

import httpx
import pytest
import zenoh
from service_harness import ROOT, Proc, Service, free_port, start_router, start_service, wait_for_queryable
from tls_certs import TLSFiles, make_tls_files

from gmmgrasp.jobs.tiny import build_small_table

pytestmark = pytest.mark.integration

CONFIG = ROOT / "docker" / "zenoh-router.secure.json5"
IK = json.dumps(
    {"pose": {"position": {"x": 0.4, "y": 0.0, "z": 0.4}, "orientation": {"x": 1, "y": 0, "z": 0, "w": 0}}}
)
SETTLE = 1.0  # [s] for declarations to reach the router and samples to arrive (a refusal is silence)


@dataclass
class Secure:
    endpoint: str
    tls: TLSFiles
    passwords: dict[str, str]
    router: Proc
    service: Service


@pytest.fixture(scope="module")
def secure(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Secure]:
    work = tmp_path_factory.mktemp("zenoh-secure")
    tls = make_tls_files(work)
    passwords = {user: secrets.token_urlsafe(16) for user in ("gmmgrasp", "panda-agent", "visitor")}
    credentials = work / "credentials.txt"
    credentials.write_text("".join(f"{u}:{p}\n" for u, p in passwords.items()))
    credentials.chmod(0o600)
    endpoint = f"tls/localhost:{free_port()}"
    overrides = {
        "transport/link/tls/listen_certificate": str(tls.certificate),
        "transport/link/tls/listen_private_key": str(tls.private_key),
        "transport/auth/usrpwd/dictionary_file": str(credentials),
    }
    logs = tmp_path_factory.mktemp("zenoh-secure-logs")
    router = start_router(endpoint, logs, CONFIG, overrides)
    tables = tmp_path_factory.mktemp("zenoh-secure-tables")
    build_small_table(tables, "panda")
    try:
        service = start_service(
            "service-zenoh-secure",
            tables,
            logs,
            zenoh_mode="client",
            connect=[endpoint],
            env={
                "GMMGRASP_ZENOH_USERNAME": "gmmgrasp",
                "GMMGRASP_ZENOH_PASSWORD": passwords["gmmgrasp"],
                "GMMGRASP_ZENOH_TLS_ROOT_CA": str(tls.ca),
            },
        )
    except BaseException:
        router.stop()
        raise
    try:
        yield Secure(endpoint, tls, passwords, router, service)
    finally:
        service.proc.stop()
        router.stop()


def _open(s: Secure, user: str | None, password: str | None = None, *, ca: bool = True) -> zenoh.Session:
    conf = zenoh.Config()
    conf.insert_json5("mode", '"client"')
    conf.insert_json5("connect/endpoints", json.dumps([s.endpoint]))
    conf.insert_json5("scouting/multicast/enabled", "false")
    if ca:
        conf.insert_json5("transport/link/tls/root_ca_certificate", json.dumps(str(s.tls.ca)))
    if user is not None:
        conf.insert_json5("transport/auth/usrpwd/user", json.dumps(user))
        conf.insert_json5("transport/auth/usrpwd/password", json.dumps(password or s.passwords[user]))
    return zenoh.open(conf)


@pytest.fixture()
def agent(secure: Secure) -> Iterator[zenoh.Session]:
    with _open(secure, "panda-agent") as session:
        wait_for_queryable(session, "gmmgrasp/v1/panda/info")
        yield session


def _replies(session: zenoh.Session, key: str, payload: str | None = None) -> list[bytes]:
    return [
        r.ok.payload.to_bytes() for r in session.get(key, payload=payload, timeout=5.0) if r.ok is not None
    ]


class _Inbox:
    """Samples of one subscriber, waited for with a deadline."""

    def __init__(self) -> None:
        self.samples: list[tuple[str, bytes]] = []
        self._event = threading.Event()

    def __call__(self, sample: zenoh.Sample) -> None:
        self.samples.append((str(sample.key_expr), sample.payload.to_bytes()))
        self._event.set()

    def wait(self, timeout: float = 10.0) -> bool:
        return self._event.wait(timeout)


# ------------------------------------------------------------------------------ who gets in


def test_the_service_is_up_through_the_secure_router(secure: Secure) -> None:
    ready = httpx.get(f"{secure.service.url}/readyz", timeout=5.0)
    assert ready.status_code == 200 and ready.json()["checks"]["bus_up"] is True


@pytest.mark.parametrize(
    ("user", "password", "ca"),
    [(None, None, True), ("panda-agent", "not-the-password", True), ("stranger", "guess", True)],
    ids=["no-credentials", "wrong-password", "unknown-user"],
)
def test_a_session_without_valid_credentials_is_refused(
    secure: Secure, user: str | None, password: str | None, ca: bool
) -> None:
    with pytest.raises(zenoh.ZError):
        _open(secure, user, password, ca=ca)
    with _open(secure, "panda-agent"):  # the control: the right password gets in
        pass


def test_a_client_that_cannot_verify_the_router_is_refused(secure: Secure) -> None:
    with pytest.raises(zenoh.ZError):
        _open(secure, "panda-agent", ca=False)


def test_a_user_without_a_policy_reaches_nothing(secure: Secure, agent: zenoh.Session) -> None:
    with _open(secure, "visitor") as visitor:
        time.sleep(SETTLE)
        assert _replies(visitor, "gmmgrasp/v1/robots") == []
    assert len(_replies(agent, "gmmgrasp/v1/robots")) == 1


# ------------------------------------------------------------------------------ what the agent may do


def test_the_agent_queries_its_robot(agent: zenoh.Session) -> None:
    (info,) = _replies(agent, "gmmgrasp/v1/panda/info")
    assert json.loads(info)["name"] == "panda"
    (ik,) = _replies(agent, "gmmgrasp/v1/panda/ik", IK)
    assert "positions" in json.loads(ik)


def test_wildcard_queries_are_not_served(agent: zenoh.Session) -> None:
    for key in ("gmmgrasp/v1/*/info", "gmmgrasp/v1/**", "gmmgrasp/**"):
        assert _replies(agent, key) == [], key


def test_the_agent_gets_the_results_of_its_own_requests(secure: Secure, agent: zenoh.Session) -> None:
    inbox = _Inbox()
    with agent.declare_subscriber("gmmgrasp/v1/panda/results/panda-agent-$*", inbox):
        time.sleep(SETTLE)
        agent.put("gmmgrasp/v1/panda/requests/ik/panda-agent-1", IK)
        assert inbox.wait(), "no result for the agent's own request"
    key, body = inbox.samples[0]
    assert key == "gmmgrasp/v1/panda/results/panda-agent-1" and "positions" in json.loads(body)


def test_requests_under_another_id_are_not_delivered(secure: Secure, agent: zenoh.Session) -> None:
    def pubsub_ik() -> float:
        text = httpx.get(f"{secure.service.url}/metrics", timeout=5.0).text
        line = next((ln for ln in text.splitlines() if ln.startswith("gmmgrasp_zenoh_requests_total{")
                     and 'op="ik"' in ln and 'transport="pubsub"' in ln), "x 0")  # fmt: skip
        return float(line.rsplit(" ", 1)[1])

    before = pubsub_ik()
    agent.put("gmmgrasp/v1/panda/requests/ik/someone-else-1", IK)  # not the agent's id prefix
    time.sleep(SETTLE)
    assert pubsub_ik() == before
    agent.put("gmmgrasp/v1/panda/requests/ik/panda-agent-2", IK)  # the control
    deadline = time.monotonic() + 10.0
    while pubsub_ik() == before and time.monotonic() < deadline:
        time.sleep(0.1)
    assert pubsub_ik() == before + 1


def test_the_agent_cannot_publish_a_result(secure: Secure, agent: zenoh.Session) -> None:
    """A fake result from one agent session never reaches another subscribed to that result key."""
    inbox = _Inbox()
    with (
        _open(secure, "panda-agent") as victim,
        victim.declare_subscriber("gmmgrasp/v1/panda/results/panda-agent-$*", inbox),
    ):
        time.sleep(SETTLE)
        agent.put("gmmgrasp/v1/panda/results/panda-agent-7", b'{"success": true, "fake": true}')
        time.sleep(SETTLE)
        assert inbox.samples == []
        victim.put("gmmgrasp/v1/panda/requests/ik/panda-agent-7", IK)  # the control: the real one
        assert inbox.wait()
    assert all(b"fake" not in body for _, body in inbox.samples)


def test_the_agent_cannot_serve_a_queryable(secure: Secure, agent: zenoh.Session) -> None:
    def fake(query: zenoh.Query) -> None:
        query.reply(str(query.key_expr), b'{"fake": true}')

    with (
        agent.declare_queryable("gmmgrasp/v1/panda/ik", fake),
        agent.declare_queryable("gmmgrasp/v1/panda/spoofed", fake),
        _open(secure, "panda-agent") as other,
    ):
        time.sleep(SETTLE)
        replies = _replies(other, "gmmgrasp/v1/panda/ik", IK)
        assert replies and all(b"fake" not in r for r in replies)
        assert _replies(other, "gmmgrasp/v1/panda/spoofed") == []


def test_the_agent_cannot_read_other_agents_results(secure: Secure, agent: zenoh.Session) -> None:
    broad, own = _Inbox(), _Inbox()
    with (
        agent.declare_subscriber("gmmgrasp/v1/panda/results/**", broad),
        agent.declare_subscriber("gmmgrasp/v1/panda/results/panda-agent-$*", own),
    ):
        time.sleep(SETTLE)
        with _open(secure, "gmmgrasp") as service_like:  # results the service would publish for others
            service_like.put("gmmgrasp/v1/panda/results/other-agent-1", b"{}")
            service_like.put("gmmgrasp/v1/panda/results/panda-agent-9", b"{}")  # the control
            assert own.wait()
            time.sleep(SETTLE)
    assert [k for k, _ in own.samples] == ["gmmgrasp/v1/panda/results/panda-agent-9"]
    assert all(not k.endswith("other-agent-1") for k, _ in broad.samples)


def test_the_router_config_is_tls_only_with_acl_default_deny() -> None:
    conf = zenoh.Config.from_file(str(CONFIG))
    assert all(e.startswith("tls/") for e in json.loads(conf.get_json("listen/endpoints")))
    acl = json.loads(conf.get_json("access_control"))
    assert acl["enabled"] is True and acl["default_permission"] == "deny"
    assert json.loads(conf.get_json("transport/auth/usrpwd/dictionary_file"))
    for rule in acl["rules"]:
        if rule["id"] == "service":
            continue
        # an agent sends (ingress) queries, requests, subscriptions; it never serves or publishes results
        sent = set(rule["messages"]) if "ingress" in rule["flows"] else set()
        assert not sent & {"declare_queryable", "reply", "liveliness_token", "delete"}, rule["id"]
        if "put" in sent:
            assert all("/requests/" in k for k in rule["key_exprs"]), rule["id"]
