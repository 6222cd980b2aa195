"""HTTP bearer API keys: stored as sha256 hashes, checked by a pure ASGI middleware before any routing.

A key is a random token (``gmg_`` + 43 URL-safe characters, 256 bits) that only its holder knows; the
service keeps a **key line** per key, ``<name> <scopes> sha256:<hex digest of the token>``, from the
settings (``auth.keys``) or a keys file (``auth.keys_file``, one line each, ``#`` comments). A token
of that entropy needs no slow password hash: sha256 is preimage-resistant, and a stolen keys file
gives away no key. ``gmmgrasp keys create`` makes a key and prints its line.

Scopes: ``query`` (robots, reachability, grasps, IK), ``plan`` (plan, motion: the expensive ones) and
``metrics``; ``*`` is all three. ``/livez``, ``/readyz`` and the static ``/viewer`` page (no data) are
always open; ``/metrics`` needs the ``metrics`` scope and the API docs any valid key, unless
``auth.open_metrics`` / ``auth.open_docs``.
No key: 401 ``unauthorized``; a key the service does not hold: 401 ``invalid-api-key``; a key without
the scope: 403 ``forbidden``, each a problem+json with ``WWW-Authenticate: Bearer`` (RFC 6750).
"""

from __future__ import annotations

import hashlib
import hmac
import ipaddress
import re
import secrets
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path
from typing import Literal

from starlette.types import ASGIApp, Receive, Scope, Send

from gmmgrasp.api.middleware import send_problem
from gmmgrasp.boundary import catalog
from gmmgrasp.boundary.problems import problem_from_error
from gmmgrasp.errors import AuthenticationError, InvalidAPIKeyError, PermissionDeniedError
from gmmgrasp.settings import Settings

ScopeName = Literal["query", "plan", "metrics"]
SCOPES: tuple[ScopeName, ...] = ("query", "plan", "metrics")
#: The scheme's name in openapi.yaml (``components.securitySchemes``).
SCHEME = "bearerAuth"
REALM = "gmmgrasp"
TOKEN_PREFIX = "gmg_"
#: Paths that never need a key (liveness and readiness probes carry no credentials).
OPEN_PATHS = frozenset({"/livez", "/readyz"})
#: The browser viewer: a static page and its bundle, no data (it asks the API for that, with a key).
VIEWER_PATH = "/viewer"
#: Scope key under which the middleware leaves the caller's key name (for logs).
KEY_NAME = "gmmgrasp.api_key"

_NAME = re.compile(r"[A-Za-z0-9_.@-]{1,64}")
_HASH = re.compile(r"sha256:([0-9a-f]{64})")


class KeyConfigError(ValueError):
    """The key settings cannot be used (a malformed key line, or keys required but none given)."""


@dataclass(frozen=True)
class APIKey:
    """One accepted key: its ``name`` (for logs), its ``scopes`` and the sha256 hex digest of the token."""

    name: str
    scopes: frozenset[ScopeName]
    sha256: str

    def line(self) -> str:
        """The key line that configures this key."""
        scopes = "*" if set(self.scopes) == set(SCOPES) else ",".join(s for s in SCOPES if s in self.scopes)
        return f"{self.name} {scopes} sha256:{self.sha256}"


def hash_token(token: str) -> str:
    """The sha256 hex digest a key line stores for ``token``."""
    return hashlib.sha256(token.encode()).hexdigest()


def new_token() -> str:
    """A fresh random key (256 bits)."""
    return TOKEN_PREFIX + secrets.token_urlsafe(32)


def parse_scopes(text: str) -> frozenset[ScopeName]:
    """``query,plan`` -> the scopes; ``*`` is all of them; unknown names raise ``KeyConfigError``."""
    if text.strip() == "*":
        return frozenset(SCOPES)
    names = [s.strip() for s in text.split(",") if s.strip()]
    bad = [s for s in names if s not in SCOPES]
    if bad or not names:
        raise KeyConfigError(
            f"unknown scope(s) {', '.join(bad) or repr(text)}; valid: *, {', '.join(SCOPES)}"
        )
    return frozenset(s for s in SCOPES if s in names)


def key_line(name: str, scopes: str, token: str) -> str:
    """The key line of ``token`` for a holder ``name`` with ``scopes`` (``query,plan``, ``*``, ...)."""
    if not _NAME.fullmatch(name):
        raise KeyConfigError(f"key name {name!r} is not 1-64 of [A-Za-z0-9_.@-]")
    return APIKey(name, parse_scopes(scopes), hash_token(token)).line()


def parse_key_line(line: str, where: str = "key line") -> APIKey:
    """One key line ``<name> <scopes> sha256:<hex>``; ``where`` names it in the error (never the hash)."""
    parts = line.split()
    if len(parts) != 3:
        raise KeyConfigError(
            f"{where}: expected '<name> <scopes> sha256:<64 hex digits>', got {len(parts)} fields"
        )
    name, scopes, digest = parts
    if not _NAME.fullmatch(name):
        raise KeyConfigError(f"{where}: key name {name!r} is not 1-64 of [A-Za-z0-9_.@-]")
    m = _HASH.fullmatch(digest)
    if m is None:
        raise KeyConfigError(f"{where}: the third field must be sha256:<64 lowercase hex digits>")
    try:
        parsed = parse_scopes(scopes)
    except KeyConfigError as exc:
        raise KeyConfigError(f"{where}: {exc}") from None
    return APIKey(name, parsed, m.group(1))


def read_keys_file(path: Path) -> list[APIKey]:
    """Every key line of ``path`` (blank lines and ``#`` comments skipped)."""
    try:
        text = path.read_text()
    except OSError as exc:
        raise KeyConfigError(f"cannot read the API keys file {path}: {exc.strerror or exc}") from None
    keys = []
    for i, raw in enumerate(text.splitlines(), start=1):
        line = raw.split("#", 1)[0].strip()
        if line:
            keys.append(parse_key_line(line, f"{path}:{i}"))
    return keys


class KeyRing:
    """The accepted keys; ``verify`` finds the key of a token in time independent of where it matches."""

    def __init__(self, keys: Iterable[APIKey]) -> None:
        self.keys = tuple(keys)
        names = [k.name for k in self.keys]
        dup = sorted({n for n in names if names.count(n) > 1})
        if dup:
            raise KeyConfigError(f"API key names must be unique; repeated: {', '.join(dup)}")

    def __len__(self) -> int:
        return len(self.keys)

    def verify(self, token: str) -> APIKey | None:
        digest = hash_token(token)
        found = None
        for key in self.keys:  # no early exit: every comparison runs
            if hmac.compare_digest(digest, key.sha256):
                found = key
        return found


def is_loopback(host: str) -> bool:
    """Whether an HTTP bind address reaches only this machine (``localhost``, 127.0.0.0/8, ``::1``)."""
    if host == "localhost":
        return True
    try:
        return ipaddress.ip_address(host.strip("[]")).is_loopback
    except ValueError:
        return False  # a host name or an empty string (every interface): not loopback


def auth_required(settings: Settings) -> bool:
    """``auth.required``, or by default: required unless the service is bound to loopback only."""
    required = settings.auth.required
    return not is_loopback(settings.host) if required is None else required


def key_ring(settings: Settings) -> KeyRing | None:
    """The keys to check, or ``None`` when HTTP is open; raises ``KeyConfigError`` on bad or missing keys."""
    if not auth_required(settings):
        return None
    keys = [parse_key_line(line, f"auth.keys[{i}]") for i, line in enumerate(settings.auth.keys)]
    if settings.auth.keys_file is not None:
        keys += read_keys_file(settings.auth.keys_file)
    if not keys:
        why = (
            "GMMGRASP_AUTH__REQUIRED is set"
            if settings.auth.required
            else f"the HTTP address {settings.host!r} is not loopback"
        )
        raise KeyConfigError(
            f"HTTP authentication is required ({why}) but no API key is configured: create one with "
            "`gmmgrasp keys create --name NAME` and put its line in GMMGRASP_AUTH__KEYS_FILE or "
            "GMMGRASP_AUTH__KEYS, or set GMMGRASP_AUTH__REQUIRED=false to serve without keys"
        )
    return KeyRing(keys)


def required_scope(path: str) -> ScopeName | Literal["any"] | None:
    """The scope a request to ``path`` needs when keys are required: ``None`` (open), ``"any"`` (any valid
    key) or a scope name. ``/metrics`` and the docs are decided by the middleware's settings."""
    if path in OPEN_PATHS or path == VIEWER_PATH or path.startswith(VIEWER_PATH + "/"):
        return None
    if path == "/metrics":
        return "metrics"
    if path.startswith("/v1/"):
        # the operations on the plan pool (plan, motion, base placement) need the plan scope
        planned = tuple(f"/{op.name}" for op in catalog.OPERATIONS if op.pool == "plan")
        return "plan" if path.rstrip("/").endswith(planned) else "query"
    return "any"


class AuthMiddleware:
    """Refuse HTTP requests without a valid key for their path's scope (401/403 problems), before routing
    and before any body is read. ``keys=None``: everything open."""

    def __init__(
        self,
        app: ASGIApp,
        keys: KeyRing | None,
        *,
        open_metrics: bool = False,
        open_docs: bool = False,
        docs_paths: Iterable[str] = (),
    ) -> None:
        self.app = app
        self.keys = keys
        self.open_metrics = open_metrics
        self.open_docs = open_docs
        self.docs_paths = frozenset(docs_paths)

    def _needs(self, path: str) -> ScopeName | Literal["any"] | None:
        if path in self.docs_paths:
            return None if self.open_docs else "any"
        if path == "/metrics" and self.open_metrics:
            return None
        return required_scope(path)

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http" or self.keys is None:
            await self.app(scope, receive, send)
            return
        need = self._needs(scope.get("path", ""))
        if need is None:
            await self.app(scope, receive, send)
            return
        token = _bearer_token(scope)
        if token is None:
            await _refuse(scope, send, AuthenticationError(), f'Bearer realm="{REALM}"')
            return
        key = self.keys.verify(token)
        if key is None:
            await _refuse(scope, send, InvalidAPIKeyError(), f'Bearer realm="{REALM}", error="invalid_token"')
            return
        if need != "any" and need not in key.scopes:
            challenge = f'Bearer realm="{REALM}", error="insufficient_scope", scope="{need}"'
            await _refuse(scope, send, PermissionDeniedError(key.name, need), challenge)
            return
        scope[KEY_NAME] = key.name
        await self.app(scope, receive, send)


def _bearer_token(scope: Scope) -> str | None:
    for name, value in scope.get("headers", ()):
        if name == b"authorization":
            scheme, _, token = bytes(value).decode("latin-1").strip().partition(" ")
            if scheme.lower() == "bearer" and token.strip():
                return token.strip()
            return None
    return None


async def _refuse(
    scope: Scope, send: Send, error: AuthenticationError | PermissionDeniedError, challenge: str
) -> None:
    problem = problem_from_error(error, instance=scope.get("path"))
    await send_problem(send, problem, (b"www-authenticate", challenge.encode()))
