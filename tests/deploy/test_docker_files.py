"""The deployment files hold together without a Docker engine: compose, Dockerfile, entry points, configs.

Each assumption compose makes about the code is checked against the code itself: the settings the
replicas get, the CLI options the worker and Ray build pass, the ``ray start`` flags, the router config,
the proxy's upstream, the command the ``tests`` service runs.
"""

from __future__ import annotations

import ast
import copy
import json
import os
import re
import shlex
import shutil
import subprocess
import sys
import time
import tomllib
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest
import typer.main
import yaml  # type: ignore[import-untyped]  # PyYAML ships no type stubs
import zenoh
from typer.testing import CliRunner

from gmmgrasp.bus.config import config_from_settings
from gmmgrasp.cli import app
from gmmgrasp.settings import Limits, Settings

from .compose_check import (
    check_compose,
    dockerfile_targets,
    dockerignored,
    read_dockerignore,
)
from .conftest import load_local_deploy

ROOT = Path(__file__).resolve().parents[2]
DOCKER = ROOT / "docker"
DOCKERFILE = DOCKER / "Dockerfile"
COMPOSE: dict[str, Any] = yaml.safe_load((DOCKER / "compose.yaml").read_text())
SERVICES: dict[str, Any] = COMPOSE["services"]


def test_compose_is_sound() -> None:
    assert check_compose(DOCKER / "compose.yaml") == []


def test_compose_has_the_deployment_services() -> None:
    assert {
        "zenoh-router",
        "gmmgrasp",
        "proxy",
        "worker",
        "tests",
        "ray-head",
        "ray-worker",
        "ray-build",
    } <= set(SERVICES)
    assert SERVICES["gmmgrasp"]["deploy"]["replicas"] == 2
    assert (
        "container_name" not in SERVICES["gmmgrasp"] and "ports" not in SERVICES["gmmgrasp"]
    )  # --scale works
    assert SERVICES["gmmgrasp"]["environment"]["GMMGRASP_ZENOH_MODE"] == "client"
    assert SERVICES["tests"]["environment"]["GMMGRASP_URL"].startswith("http://")
    assert SERVICES["zenoh-router"]["image"].startswith("eclipse/zenoh:")


# ------------------------------------------------------------------------- broken copies are caught
def _broken_copy(
    tmp_path: Path, mutate: Callable[[dict[str, Any]], None], dockerignore_extra: str = ""
) -> Path:
    """docker/ copied under ``tmp_path`` with ``mutate`` applied to compose; the context links to the repo."""
    target = tmp_path / "docker"
    shutil.copytree(DOCKER, target)
    doc = copy.deepcopy(COMPOSE)
    mutate(doc)
    compose = target / "compose.yaml"
    compose.write_text(yaml.safe_dump(doc, sort_keys=False))
    # the build context ".." must still resolve to a tree with the COPY sources
    for name in (
        "service",
        "tables",
        "kernels",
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
    (tmp_path / ".dockerignore").write_text((ROOT / ".dockerignore").read_text() + dockerignore_extra)
    return compose


def test_the_unbroken_copy_is_sound(tmp_path: Path) -> None:
    assert check_compose(_broken_copy(tmp_path, lambda doc: None)) == []


def test_missing_file_is_caught(tmp_path: Path) -> None:
    def mutate(doc: dict[str, Any]) -> None:
        doc["services"]["proxy"]["volumes"] = ["./nginx-missing.conf:/etc/nginx/nginx.conf:ro"]

    assert any("nginx-missing.conf" in p for p in check_compose(_broken_copy(tmp_path, mutate)))


def test_missing_healthcheck_is_caught(tmp_path: Path) -> None:
    compose = _broken_copy(tmp_path, lambda doc: doc["services"]["proxy"].pop("healthcheck"))
    assert check_compose(compose) == ["proxy: no healthcheck"]


def test_disabled_healthcheck_is_caught(tmp_path: Path) -> None:
    compose = _broken_copy(
        tmp_path, lambda doc: doc["services"]["gmmgrasp"]["healthcheck"].update(disable=True)
    )
    assert check_compose(compose) == ["gmmgrasp: no healthcheck"]


def test_missing_build_target_is_caught(tmp_path: Path) -> None:
    compose = _broken_copy(
        tmp_path, lambda doc: doc["services"]["worker"]["build"].update(target="nonexistent")
    )
    assert any("nonexistent" in p for p in check_compose(compose))


def test_healthcheck_script_missing_from_the_image_is_caught(tmp_path: Path) -> None:
    def mutate(doc: dict[str, Any]) -> None:
        doc["services"]["gmmgrasp"]["healthcheck"]["test"] = ["CMD", "python", "/opt/gmmgrasp/docker/nope.py"]

    assert any("nope.py" in p for p in check_compose(_broken_copy(tmp_path, mutate)))


def test_copy_source_excluded_by_dockerignore_is_caught(tmp_path: Path) -> None:
    compose = _broken_copy(tmp_path, lambda doc: None, dockerignore_extra="\ntables\n")
    assert any("'tables' is excluded by .dockerignore" in p for p in check_compose(compose))


def test_image_built_only_by_another_profile_is_caught(tmp_path: Path) -> None:
    def mutate(doc: dict[str, Any]) -> None:
        for name in ("ray-head", "ray-worker", "ray-build"):
            doc["services"][name].pop("build")  # left to the `worker` profile's build: absent under `cluster`

    problems = check_compose(_broken_copy(tmp_path, mutate))
    assert any(p.startswith("ray-head: image 'gmmgrasp-worker:latest' is built only by") for p in problems)


# ------------------------------------------------------------------------- Dockerfile
def test_dockerfile_targets_and_entry_points() -> None:
    assert {"build", "service", "worker", "tests"} <= dockerfile_targets(DOCKERFILE)
    text = DOCKERFILE.read_text()
    assert 'ENTRYPOINT ["gmmgrasp"]' in text and 'CMD ["serve"]' in text
    assert 'ENTRYPOINT ["gmmgrasp", "build-table"]' in text
    assert "HEALTHCHECK" in text and "service_health.py" in text
    assert "USER 10001:10001" in text
    # the entry points are real subcommands of the installed CLI
    runner = CliRunner()
    for command in ("serve", "build-table", "verify-table"):
        result = runner.invoke(app, [command, "--help"])
        assert result.exit_code == 0, result.output


def test_dockerfile_lint() -> None:
    hadolint = shutil.which("hadolint") or str(Path(sys.executable).with_name("hadolint"))
    proc = subprocess.run([hadolint, str(DOCKERFILE)], capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0, proc.stdout + proc.stderr


def _requirement_name(spec: str) -> str:
    return re.split(r"[\[<>=!~; ]", spec.strip().strip('"'), maxsplit=1)[0].lower().replace("_", "-")


def _requirements(*args: str) -> list[str]:
    proc = subprocess.run(
        [sys.executable, str(DOCKER / "requirements.py"), str(ROOT / "pyproject.toml"), *args],
        capture_output=True,
        text=True,
        timeout=60,
        check=True,
    )
    return proc.stdout.split()


def test_dockerfile_installs_what_pyproject_declares() -> None:
    """The images install pyproject's own lists: the service its base dependencies (no Ray, no dev
    tools), the worker those plus the `ray` extra, the tests image the `build` extra and dev's test tools."""
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    optional = project["optional-dependencies"]
    assert _requirements() == project["dependencies"]
    names = {_requirement_name(r) for r in _requirements("--extras-only", "ray")}
    assert "ray" in names and names >= {_requirement_name(r) for r in optional["build"]}  # ray = build + Ray
    assert "gmmgrasp" not in names  # the self-reference `gmmgrasp[build]` is expanded, not installed
    service = {_requirement_name(r) for r in project["dependencies"]}
    assert not service & {"ray", "pytest", "ruff", "mypy", "hypothesis", "scikit-learn"}
    text = DOCKERFILE.read_text().replace("\\\n", " ")
    stages = {m.group(1): m.start() for m in re.finditer(r"^FROM \S+ AS (\S+)$", text, re.MULTILINE)}

    def stage(name: str) -> str:
        start = stages[name]
        ends = [s for s in stages.values() if s > start]
        return text[start : min(ends) if ends else len(text)]

    assert "/src/requirements.py /src/pyproject.toml > /reqs/service.txt" in stage("requirements")
    assert "--extras-only ray > /reqs/ray.txt" in stage("requirements")
    assert "pip install -r /reqs/service.txt" in stage("deps")
    assert "pip install -r /reqs/build.txt -r /reqs/ray.txt" in stage("build-ray")
    assert "COPY --from=service-venv /opt/venv /opt/venv" in stage("service")
    assert "build-ray" not in stage("service") and "slim_venv.py" in stage("deps")
    # the service's code only after the dependency installs: its edits keep Ray's and dev's layers cached
    for name in ("build-ray", "tests"):
        assert stage(name).startswith(f"FROM deps AS {name}")
    assert "COPY service ./service" not in stage("deps") + stage("build-ray")
    tests = stage("tests")
    assert tests.index("pip install -r /reqs/dev.txt") < tests.index("COPY service")
    assert "COPY --from=build-ray /opt/overlay/ /opt/venv/" in stage("worker")
    assert "--extras-only dev > /reqs/dev.txt" in stage("requirements-dev")
    assert "pip install -r /reqs/dev.txt" in stage("tests")  # the suite's environment is scripts/test.sh's
    assert {"pytest", "pytest-timeout", "httpx"} <= {_requirement_name(r) for r in optional["dev"]}


def test_requirements_expands_self_references(tmp_path: Path) -> None:
    pyproject = tmp_path / "pyproject.toml"
    pyproject.write_text(
        '[project]\nname = "Demo_Pkg"\ndependencies = ["a>=1"]\n[project.optional-dependencies]\n'
        'x = ["b"]\ny = ["demo-pkg[x]", "c<2"]\nz = ["demo_pkg[y,x]", "b"]\n'
    )
    run = [sys.executable, str(DOCKER / "requirements.py"), str(pyproject)]
    out = subprocess.run([*run, "z"], capture_output=True, text=True, check=True, timeout=60).stdout.split()
    assert out == ["a>=1", "b", "c<2"]
    only = subprocess.run([*run, "--extras-only", "y"], capture_output=True, text=True, timeout=60)
    assert only.stdout.split() == ["b", "c<2"]
    bad = subprocess.run([*run, "nope"], capture_output=True, text=True, timeout=60)
    assert bad.returncode != 0 and "no extra 'nope'" in bad.stderr


def test_dockerignore_keeps_the_context_small_and_the_sources_in() -> None:
    patterns = read_dockerignore(ROOT)
    for heavy in (
        ".venv",
        ".git",
        "service/gmmgrasp/__pycache__/x.pyc",
        "tables/panda.npz.chunks/chunk_0.npz",
    ):
        assert dockerignored(patterns, heavy), heavy
    for needed in ("service/gmmgrasp/cli.py", "tables/panda.npz", "tests/integration/conftest.py", "client"):
        assert not dockerignored(patterns, needed), needed


def test_shipped_tables_exist_for_the_image() -> None:
    assert sorted(p.name for p in (ROOT / "tables").glob("*.npz")), "the service image ships no table"


# ------------------------------------------------------------------------- the tests service's command
def test_tests_service_runs_the_integration_marker() -> None:
    """The image runs ``-m integration``: the marker is declared and every module applies it."""
    local_deploy = load_local_deploy()
    cmd = local_deploy.stage_entrypoint(DOCKERFILE, "tests")
    assert cmd[:7] == ["python", "-m", "pytest", "-q", "tests/integration", "-m", "integration"]
    # left out: the two modules that test the checkout (README commands, client-ts under node), and the
    # Ray head test (Ray listens on every interface, and the image runs on the host's network)
    ignored = sorted(a.removeprefix("--ignore=") for a in cmd[7:] if a.startswith("--ignore="))
    assert ignored == ["tests/integration/test_readme.py", "tests/integration/test_ts_client.py"], cmd
    assert all((ROOT / path).is_file() for path in ignored)
    deselected = [a.removeprefix("--deselect=") for a in cmd[7:] if a.startswith("--deselect=")]
    assert deselected == ["tests/integration/test_build_table.py::test_ray_head_build_matches_local"], cmd
    path, name = deselected[0].split("::")
    assert f"def {name}(" in (ROOT / path).read_text()
    assert len(ignored) + len(deselected) == len(cmd) - 7, cmd
    assert not {"command", "entrypoint"} & set(SERVICES["tests"])  # compose runs the image's command as is
    markers = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["pytest"]["ini_options"]["markers"]
    assert any(m.startswith("integration:") for m in markers)
    modules = sorted((ROOT / "tests" / "integration").glob("test_*.py"))
    assert modules
    for module in modules:
        tree = ast.parse(module.read_text())
        marks = [
            ast.unparse(node.value)
            for node in tree.body
            if isinstance(node, ast.Assign)
            and any(getattr(t, "id", None) == "pytestmark" for t in node.targets)
        ]
        assert any("pytest.mark.integration" in m for m in marks), (
            f"{module.name} lacks pytestmark integration"
        )


# ------------------------------------------------------------------------- compose vs the code
def test_replica_environment_reaches_the_settings(monkeypatch: pytest.MonkeyPatch) -> None:
    """What compose sets on the replicas is what ``gmmgrasp serve`` ends up with (env only, no flags)."""
    for key in list(os.environ):
        if key.startswith("GMMGRASP_"):
            monkeypatch.delenv(key)
    env = {k: str(v) for k, v in SERVICES["gmmgrasp"]["environment"].items()}
    for key, value in env.items():
        monkeypatch.setenv(key, value)
    # the env_file (docker/secrets/zenoh.env, made by scripts/make_secrets.py) adds the password
    assert SERVICES["gmmgrasp"]["env_file"] == "./secrets/zenoh.env"
    monkeypatch.setenv("GMMGRASP_ZENOH_PASSWORD", "from-the-env-file")
    settings = Settings()
    assert settings.zenoh_mode == "client"
    assert settings.zenoh_listen == []
    assert settings.zenoh_connect == ["tls/zenoh-router:7447"]
    assert settings.zenoh_username == "gmmgrasp"
    assert str(settings.zenoh_tls_root_ca) == "/run/secrets/zenoh_ca"
    assert "zenoh_ca" in SERVICES["gmmgrasp"]["secrets"]
    assert settings.host == "0.0.0.0" and settings.port == 8000
    mount = next(v for v in SERVICES["gmmgrasp"]["volumes"] if v.startswith("tables:"))
    assert str(settings.tables_dir) == mount.split(":")[1] == "/opt/gmmgrasp/tables"
    assert "GMMGRASP_TABLES_DIR=/opt/gmmgrasp/tables" in DOCKERFILE.read_text()
    conf = config_from_settings(settings)
    assert json.loads(conf.get_json("mode")) == "client"
    assert json.loads(conf.get_json("connect/endpoints")) == ["tls/zenoh-router:7447"]
    assert json.loads(conf.get_json("transport/auth/usrpwd/user")) == "gmmgrasp"
    assert json.loads(conf.get_json("scouting/multicast/enabled")) is False
    # the local deployment configures its replicas the same way
    local = load_local_deploy().replica_env(1234, "tcp/127.0.0.1:7447", ROOT / "tables")
    for key in ("GMMGRASP_ZENOH_MODE", "GMMGRASP_ZENOH_LISTEN"):
        assert local[key] == env[key]


def _build_table_context(args: list[str]) -> dict[str, Any]:
    """Parse ``args`` exactly as ``gmmgrasp build-table`` would (raises on an unknown option)."""
    group = typer.main.get_command(app)
    command = group.commands["build-table"]  # type: ignore[attr-defined]  # typer's Group is a click Group at run time
    return dict(command.make_context("build-table", list(args)).params)


def test_worker_and_ray_build_commands_parse_against_the_cli() -> None:
    worker = _build_table_context(SERVICES["worker"]["command"])
    assert str(worker["out"]).startswith("/data/tables/") and worker["ray_address"] is None
    assert "tables:/data/tables" in SERVICES["worker"]["volumes"]
    worker_stage = DOCKERFILE.read_text().split(" AS worker\n", 1)[1].split("\nFROM ", 1)[0]
    cmd_line = re.search(r"^CMD (\[.*\])$", worker_stage, re.MULTILINE)
    assert cmd_line, "the worker stage has no exec-form CMD"
    assert str(_build_table_context(json.loads(cmd_line.group(1)))["out"]).startswith("/data/tables/")
    ray_build = SERVICES["ray-build"]
    params = _build_table_context(ray_build["command"])
    assert params["ray_address"] == "ray-head:6379"
    # the entrypoint joins the cluster (a Ray driver needs a local raylet), then runs the same build
    script = ray_build["entrypoint"][2]
    assert ray_build["entrypoint"][:2] == ["sh", "-c"]
    assert 'exec gmmgrasp build-table "$$@"' in script  # $$: compose's escape for a literal $
    assert "ray start --address=ray-head:6379" in script


# ray.scripts imports ray.serve, whose pydantic models warn about deprecated Field arguments
@pytest.mark.filterwarnings("ignore::DeprecationWarning")
def test_ray_start_flags_are_valid() -> None:
    from ray.scripts.scripts import start, status

    head = SERVICES["ray-head"]["entrypoint"]
    assert head[:2] == ["ray", "start"]
    params = start.make_context("start", head[2:]).params
    assert params["head"] and params["block"] and params["port"] == 6379
    worker = SERVICES["ray-worker"]["entrypoint"]
    assert start.make_context("start", worker[2:]).params["address"] == f"ray-head:{params['port']}"
    join = shlex.split(SERVICES["ray-build"]["entrypoint"][2].split("&&")[0])
    assert start.make_context("start", join[2:]).params["num_cpus"] == 0
    for name in ("ray-head", "ray-worker"):
        test = SERVICES[name]["healthcheck"]["test"]
        assert test[:3] == ["CMD", "ray", "status"]
        status.make_context("status", test[3:])


def test_router_config_is_a_router_on_the_published_port() -> None:
    """compose runs the secure router (TLS, usrpwd, ACL) by default; its files are the router's secrets."""
    assert "./zenoh-router.secure.json5:/zenoh/router.json5:ro" in SERVICES["zenoh-router"]["volumes"]
    assert SERVICES["zenoh-router"]["command"] == ["-c", "/zenoh/router.json5"]
    conf = zenoh.Config.from_file(str(DOCKER / "zenoh-router.secure.json5"))
    assert json.loads(conf.get_json("mode")) == "router"
    assert json.loads(conf.get_json("scouting/multicast/enabled")) is False
    assert json.loads(conf.get_json("listen/endpoints")) == ["tls/0.0.0.0:7447"]
    assert json.loads(conf.get_json("access_control/enabled")) is True
    assert json.loads(conf.get_json("access_control/default_permission")) == "deny"
    assert "7447:7447" in SERVICES["zenoh-router"]["ports"]
    files = [
        json.loads(conf.get_json("transport/link/tls/listen_certificate")),
        json.loads(conf.get_json("transport/link/tls/listen_private_key")),
        json.loads(conf.get_json("transport/auth/usrpwd/dictionary_file")),
    ]
    for path in files:
        assert path.startswith("/run/secrets/")
        assert path.rsplit("/", 1)[1] in SERVICES["zenoh-router"]["secrets"]
    for client, user in (("gmmgrasp", "gmmgrasp"), ("tests", "gmmgrasp-tests")):
        env = SERVICES[client]["environment"]
        assert env["GMMGRASP_ZENOH_CONNECT"] == "tls/zenoh-router:7447"
        assert env["GMMGRASP_ZENOH_USERNAME"] == user
        ca = env["GMMGRASP_ZENOH_TLS_ROOT_CA"]
        assert ca.startswith("/run/secrets/") and ca.rsplit("/", 1)[1] in SERVICES[client]["secrets"]
    # each client's user is a subject of the router's access control
    subjects = json.loads(conf.get_json("access_control/subjects"))
    users = {u for s in subjects for u in s.get("usernames", [])}
    assert {"gmmgrasp", "gmmgrasp-tests"} <= users
    open_conf = zenoh.Config.from_file(str(DOCKER / "zenoh-router.json5"))  # the documented open alternative
    assert json.loads(open_conf.get_json("listen/endpoints")) == ["tcp/0.0.0.0:7447"]


def test_proxy_config_matches_the_service() -> None:
    text = (DOCKER / "nginx.conf").read_text()
    code = re.sub(r"#.*", "", text)
    assert code.count("{") == code.count("}")
    server = re.search(r"upstream gmmgrasp \{[^}]*server (\S+):(\d+) ([^;]*);", code)
    assert server and server.group(1) == "gmmgrasp" and int(server.group(2)) == 8000
    assert SERVICES["gmmgrasp"]["environment"]["GMMGRASP_PORT"] == server.group(2)
    if "resolve" in server.group(3).split():  # open-source nginx has `resolve` since 1.27.3; it needs both
        assert re.search(r"^\s*zone gmmgrasp \d+k;", code, re.MULTILINE)
        assert re.search(r"^\s*resolver 127\.0\.0\.11\b", code, re.MULTILINE)  # Docker's embedded DNS
        version = re.match(r"nginx:(\d+)\.(\d+)", SERVICES["proxy"]["image"])
        assert version and (int(version.group(1)), int(version.group(2))) >= (1, 28)
    body = re.search(r"client_max_body_size (\d+)m;", code)
    assert body and int(body.group(1)) * 1024 * 1024 == Limits().max_body_bytes
    read_timeout = re.search(r"proxy_read_timeout (\d+)s;", code)
    assert read_timeout and int(read_timeout.group(1)) > Limits().max_plan_time
    assert "wget" in SERVICES["proxy"]["healthcheck"]["test"][1]  # busybox wget: the image is alpine
    assert SERVICES["proxy"]["image"].endswith("-alpine")


def test_proxy_config_passes_nginx_t(tmp_path: Path) -> None:
    """``nginx -t`` where nginx is installed; `gmmgrasp` (Docker DNS) becomes 127.0.0.1 to parse offline."""
    nginx = shutil.which("nginx") or ("/usr/sbin/nginx" if Path("/usr/sbin/nginx").exists() else None)
    if nginx is None:
        pytest.skip("nginx is not installed here (the compose proxy image runs it)")
    version = subprocess.run([nginx, "-v"], capture_output=True, text=True, timeout=30).stderr
    m = re.search(r"nginx/(\d+)\.(\d+)\.(\d+)", version)
    assert m, version
    text = (DOCKER / "nginx.conf").read_text().replace("server gmmgrasp:8000", "server 127.0.0.1:8000")
    if tuple(int(g) for g in m.groups()) < (1, 27, 3):  # older open-source nginx lacks `resolve`
        text = text.replace(" resolve ", " ")
    conf = tmp_path / "nginx.conf"
    conf.write_text(text)
    proc = subprocess.run(
        [
            nginx,
            "-t",
            "-c",
            str(conf),
            "-e",
            str(tmp_path / "error.log"),
            "-g",
            f"pid {tmp_path / 'nginx.pid'};",
        ],
        capture_output=True,
        text=True,
        timeout=30,
    )
    assert proc.returncode == 0, proc.stderr


# ------------------------------------------------------------------------- healthcheck scripts
def _worker_health(directory: Path) -> int:
    proc = subprocess.run(
        [sys.executable, str(DOCKER / "worker_health.py"), str(directory)], capture_output=True, timeout=30
    )
    return proc.returncode


def test_worker_health_follows_checkpoint_writes(tmp_path: Path) -> None:
    assert _worker_health(tmp_path) == 0  # nothing written yet, but the folder is new
    chunk = tmp_path / "panda.npz.chunks" / "chunk_00000.npz"
    chunk.parent.mkdir()
    chunk.write_bytes(b"x")
    assert _worker_health(tmp_path) == 0
    old = time.time() - 3600
    os.utime(chunk, (old, old))
    assert _worker_health(tmp_path) == 1  # an hour without a checkpoint: stuck


def test_tests_image_healthcheck_imports_the_client() -> None:
    test = SERVICES["tests"]["healthcheck"]["test"]
    assert test[:3] == ["CMD", "python", "-c"]
    env = {**os.environ, "PYTHONPATH": str(ROOT / "client")}
    assert subprocess.run([sys.executable, "-c", test[3]], env=env, timeout=60).returncode == 0


# ------------------------------------------------------------------------- what compose exposes
#: Host ports compose may publish on every interface; the README names each (issue #13).
PUBLIC_PORTS = {"8080": "HTTP API through nginx", "7447": "Zenoh router (robots connect here)"}
LOOPBACK = ("127.0.0.1", "::1", "[::1]", "localhost")
RAY_SERVICES = ("ray-head", "ray-worker", "ray-build")


def _published(svc: dict[str, Any]) -> list[tuple[str, str]]:
    """``(host address, host port)`` of every port a service publishes (short and long syntax)."""
    out = []
    for entry in svc.get("ports", []):
        if isinstance(entry, dict):
            if "published" in entry:
                out.append((str(entry.get("host_ip", "0.0.0.0")), str(entry["published"])))
            continue
        parts = str(entry).split("/")[0].rsplit(":", 2)
        if len(parts) == 3:
            out.append((parts[0], parts[1]))
        elif len(parts) == 2:
            out.append(("0.0.0.0", parts[0]))
        # a bare container port publishes on a random host port: refused below
        else:
            out.append(("0.0.0.0", "random"))
    return out


def test_compose_publishes_only_what_the_readme_names() -> None:
    readme = (ROOT / "README.md").read_text()
    published = {name: _published(svc) for name, svc in SERVICES.items()}
    assert published["proxy"] == [("0.0.0.0", "8080")] and published["zenoh-router"] == [("0.0.0.0", "7447")]
    for name, ports in published.items():
        for address, port in ports:
            assert re.search(rf"\b{port}\b", readme), (
                f"{name} publishes {port}, which the README does not name"
            )
            if address not in LOOPBACK:
                assert port in PUBLIC_PORTS, (
                    f"{name} publishes {port} on {address}: only {sorted(PUBLIC_PORTS)}"
                )
    for svc in SERVICES.values():
        assert svc.get("network_mode") != "host" and not svc.get("privileged")
        assert "expose" not in svc  # (compose-internal, but keep what is reachable explicit)


def test_ray_is_reachable_from_the_host_loopback_and_its_own_network_only() -> None:
    assert _published(SERVICES["ray-head"]) == [("127.0.0.1", "8265")]
    for name in RAY_SERVICES:
        assert SERVICES[name].get("networks") == ["ray"], name
        if name != "ray-head":
            assert not SERVICES[name].get("ports"), name
    for name, svc in SERVICES.items():
        if name not in RAY_SERVICES:
            assert "ray" not in (svc.get("networks") or ["default"]), f"{name} can reach Ray's job API"
    assert "ray" in COMPOSE["networks"] and not COMPOSE["networks"]["ray"].get("external")


def test_the_replicas_require_api_keys_from_a_secret(monkeypatch: pytest.MonkeyPatch) -> None:
    from gmmgrasp.api.auth import auth_required

    assert "GMMGRASP_AUTH__REQUIRED=true" in DOCKERFILE.read_text()
    replicas = SERVICES["gmmgrasp"]
    keys_file = replicas["environment"]["GMMGRASP_AUTH__KEYS_FILE"]
    assert keys_file.startswith("/run/secrets/") and keys_file.rsplit("/", 1)[1] in replicas["secrets"]
    for key in list(os.environ):
        if key.startswith("GMMGRASP_"):
            monkeypatch.delenv(key)
    for key, value in {**replicas["environment"], "GMMGRASP_AUTH__REQUIRED": "true"}.items():
        monkeypatch.setenv(key, str(value))
    monkeypatch.setenv("GMMGRASP_ZENOH_PASSWORD", "from-the-env-file")
    assert auth_required(Settings())
    # the secrets are files the operator makes; they are kept out of git and out of the build context
    for secret in COMPOSE["secrets"].values():
        source = (DOCKER / secret["file"]).resolve().relative_to(ROOT)
        assert str(source).startswith("docker/secrets/")
        assert dockerignored(read_dockerignore(ROOT), str(source))
    assert "docker/secrets/" in (ROOT / ".gitignore").read_text().splitlines()
    tests_env = SERVICES["tests"]["environment"]
    assert tests_env["GMMGRASP_API_KEY_FILE"].rsplit("/", 1)[1] in SERVICES["tests"]["secrets"]
