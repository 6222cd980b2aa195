"""The service's Zenoh credentials and TLS CA reach its session config (``bus.config``)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from pydantic import ValidationError

from gmmgrasp.bus.config import config_from_settings
from gmmgrasp.settings import Settings


def test_credentials_and_ca_reach_the_session_config(tmp_path: Path) -> None:
    settings = Settings(
        zenoh_mode="client",
        zenoh_connect=["tls/router.example:7447"],
        zenoh_username="gmmgrasp",
        zenoh_password="s3cret",
        zenoh_tls_root_ca=tmp_path / "ca.pem",
    )
    conf = config_from_settings(settings)
    assert json.loads(conf.get_json("transport/auth/usrpwd/user")) == "gmmgrasp"
    assert json.loads(conf.get_json("transport/auth/usrpwd/password")) == "s3cret"
    assert json.loads(conf.get_json("transport/link/tls/root_ca_certificate")) == str(tmp_path / "ca.pem")
    assert "s3cret" not in repr(settings)  # a SecretStr: never printed with the settings


def test_without_credentials_the_config_has_none() -> None:
    conf = config_from_settings(Settings())
    assert json.loads(conf.get_json("transport/auth/usrpwd/user")) is None


def test_user_and_password_come_together(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("GMMGRASP_ZENOH_USERNAME", "gmmgrasp")
    with pytest.raises(ValidationError, match="set together"):
        Settings()
    monkeypatch.setenv("GMMGRASP_ZENOH_PASSWORD", "s3cret")
    assert Settings().zenoh_password is not None
