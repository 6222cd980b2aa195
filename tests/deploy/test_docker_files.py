"""The deployment files hold together without a Docker engine: compose, Dockerfile, entry points."""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import yaml
from typer.testing import CliRunner

from gmmgrasp.cli import app

from .compose_check import check_compose, dockerfile_targets

ROOT = Path(__file__).resolve().parents[2]
DOCKER = ROOT / "docker"


def test_compose_is_sound() -> None:
    assert check_compose(DOCKER / "compose.yaml") == []


def test_compose_has_the_deployment_services() -> None:
    services = yaml.safe_load((DOCKER / "compose.yaml").read_text())["services"]
    assert {"zenoh-router", "gmmgrasp", "proxy", "worker", "tests", "ray-head", "ray-worker"} <= set(services)
    assert services["gmmgrasp"]["deploy"]["replicas"] == 2
    assert services["gmmgrasp"]["environment"]["GMMGRASP_ZENOH_MODE"] == "client"
    assert services["tests"]["environment"]["GMMGRASP_URL"].startswith("http://")


def _broken_copy(tmp_path: Path, edit: str, replacement: str) -> Path:
    target = tmp_path / "docker"
    shutil.copytree(DOCKER, target)
    compose = target / "compose.yaml"
    text = compose.read_text()
    assert edit in text
    compose.write_text(text.replace(edit, replacement, 1))
    # the build context ".." must still resolve to a tree with the COPY sources
    for name in (
        "service",
        "tables",
        "tests",
        "client",
        "pyproject.toml",
        "README.md",
        "constraints.txt",
        "openapi.yaml",
    ):
        src = ROOT / name
        if src.exists():
            (tmp_path / name).symlink_to(src)
    return compose


def test_missing_file_is_caught(tmp_path: Path) -> None:
    compose = _broken_copy(tmp_path, "./nginx.conf:", "./nginx-missing.conf:")
    assert any("nginx-missing.conf" in p for p in check_compose(compose))


def test_missing_healthcheck_is_caught(tmp_path: Path) -> None:
    proxy_health = '    healthcheck:\n      test: ["CMD-SHELL", "wget'
    compose = _broken_copy(tmp_path, proxy_health, proxy_health.replace("healthcheck", "x-off"))
    assert any(p.startswith("proxy: no healthcheck") for p in check_compose(compose))


def test_missing_build_target_is_caught(tmp_path: Path) -> None:
    compose = _broken_copy(tmp_path, "target: worker", "target: nonexistent")
    assert any("nonexistent" in p for p in check_compose(compose))


def test_dockerfile_targets_and_entry_points() -> None:
    dockerfile = DOCKER / "Dockerfile"
    assert {"build", "service", "worker", "tests"} <= dockerfile_targets(dockerfile)
    text = dockerfile.read_text()
    assert 'ENTRYPOINT ["gmmgrasp"]' in text and 'CMD ["serve"]' in text
    assert 'ENTRYPOINT ["gmmgrasp", "build-table"]' in text
    assert "HEALTHCHECK" in text and "/readyz" in text
    assert "USER 10001:10001" in text
    # the entry points are real subcommands of the installed CLI
    runner = CliRunner()
    for command in ("serve", "build-table", "verify-table"):
        result = runner.invoke(app, [command, "--help"])
        assert result.exit_code == 0, result.output


def test_dockerfile_lint() -> None:
    proc = subprocess.run(
        ["hadolint", str(DOCKER / "Dockerfile")], capture_output=True, text=True, timeout=60
    )
    assert proc.returncode == 0, proc.stdout + proc.stderr
