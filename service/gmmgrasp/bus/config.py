"""Zenoh session configuration from ``Settings``: mode, endpoints, scouting, TLS and credentials."""

from __future__ import annotations

import json
from collections.abc import Sequence

import zenoh

from gmmgrasp.settings import Settings


def zenoh_config(
    mode: str,
    listen: Sequence[str] = (),
    connect: Sequence[str] = (),
    *,
    multicast_scouting: bool = False,
    base: zenoh.Config | None = None,
) -> zenoh.Config:
    """A ``zenoh.Config``: ``mode`` peer/client/router, explicit endpoints, multicast scouting off.

    Clients do not listen; peers and routers listen on ``listen``. With multicast off, peers still
    find each other through ``connect`` endpoints and gossip, which is what loopback tests want.
    """
    conf = base if base is not None else zenoh.Config()
    conf.insert_json5("mode", json.dumps(mode))
    if listen and mode != "client":
        conf.insert_json5("listen/endpoints", json.dumps(list(listen)))
    if connect:
        conf.insert_json5("connect/endpoints", json.dumps(list(connect)))
    conf.insert_json5("scouting/multicast/enabled", json.dumps(multicast_scouting))
    return conf


def config_from_settings(settings: Settings) -> zenoh.Config:
    """The service's session config (a config file, if set, is the base that settings refine)."""
    base = zenoh.Config.from_file(str(settings.zenoh_config_file)) if settings.zenoh_config_file else None
    conf = zenoh_config(
        settings.zenoh_mode,
        settings.zenoh_listen,
        settings.zenoh_connect,
        multicast_scouting=settings.zenoh_multicast_scouting,
        base=base,
    )
    if settings.zenoh_tls_root_ca is not None:
        conf.insert_json5(
            "transport/link/tls/root_ca_certificate", json.dumps(str(settings.zenoh_tls_root_ca))
        )
    if settings.zenoh_username is not None and settings.zenoh_password is not None:
        conf.insert_json5("transport/auth/usrpwd/user", json.dumps(settings.zenoh_username))
        conf.insert_json5(
            "transport/auth/usrpwd/password", json.dumps(settings.zenoh_password.get_secret_value())
        )
    return conf
