"""Zenoh session configuration from ``Settings``: mode, listen/connect endpoints, scouting."""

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
    return zenoh_config(
        settings.zenoh_mode,
        settings.zenoh_listen,
        settings.zenoh_connect,
        multicast_scouting=settings.zenoh_multicast_scouting,
        base=base,
    )
