"""Settings from GMMGRASP_* environment variables: lists, nested limits, defaults."""

from __future__ import annotations

import pytest

from gmmgrasp.settings import Settings


def test_defaults_are_peer_on_loopback_with_multicast_off(monkeypatch: pytest.MonkeyPatch) -> None:
    for key in ("GMMGRASP_ZENOH_MODE", "GMMGRASP_ZENOH_LISTEN", "GMMGRASP_ZENOH_CONNECT"):
        monkeypatch.delenv(key, raising=False)
    s = Settings()
    assert s.zenoh_mode == "peer"
    assert all(e.startswith("tcp/127.0.0.1:") for e in s.zenoh_listen)
    assert s.zenoh_multicast_scouting is False
    assert s.host == "127.0.0.1"


def test_env_lists_and_nested_limits(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("GMMGRASP_ROBOTS", "panda, ur5")
    monkeypatch.setenv("GMMGRASP_ZENOH_CONNECT", '["tcp/127.0.0.1:7000"]')
    monkeypatch.setenv("GMMGRASP_LIMITS__MAX_GRASPS", "17")
    monkeypatch.setenv("GMMGRASP_POOLS__PLAN_WORKERS", "3")
    s = Settings()
    assert s.robots == ["panda", "ur5"]
    assert s.zenoh_connect == ["tcp/127.0.0.1:7000"]
    assert s.limits.max_grasps == 17
    assert s.pools.plan_workers == 3


def test_bad_values_fail_at_start_up(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("GMMGRASP_ZENOH_MODE", "satellite")
    with pytest.raises(ValueError, match="zenoh_mode"):
        Settings()
