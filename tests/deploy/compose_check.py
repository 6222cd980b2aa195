"""Static checks of docker/compose.yaml and docker/Dockerfile, for machines without a Docker engine.

What a `docker compose up` would trip over first: a file that is not there, a build target the
Dockerfile lacks, a service without a healthcheck (`up --wait` relies on them), a COPY source missing.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any

import yaml

_FROM_RE = re.compile(r"^FROM\s+\S+(?:\s+AS\s+(\S+))?", re.IGNORECASE | re.MULTILINE)
_COPY_RE = re.compile(r"^COPY\s+(?!--from)(?:--\S+\s+)*(.+)$", re.IGNORECASE | re.MULTILINE)


def dockerfile_targets(dockerfile: Path) -> set[str]:
    return {m.group(1) for m in _FROM_RE.finditer(dockerfile.read_text()) if m.group(1)}


def dockerfile_copy_sources(dockerfile: Path) -> list[str]:
    sources: list[str] = []
    for m in _COPY_RE.finditer(dockerfile.read_text()):
        parts = m.group(1).split()
        sources.extend(parts[:-1])  # the last word is the destination
    return sources


def dockerfile_container_paths(dockerfile: Path) -> set[str]:
    """Destinations of COPY lines: the paths a healthcheck in compose may rely on."""
    dests: set[str] = set()
    for m in _COPY_RE.finditer(dockerfile.read_text()):
        dests.add(m.group(1).split()[-1])
    return dests


def check_compose(compose_path: Path) -> list[str]:
    """Every problem found in ``compose_path`` (empty when it is sound)."""
    problems: list[str] = []
    base = compose_path.parent
    doc: dict[str, Any] = yaml.safe_load(compose_path.read_text())
    services: dict[str, Any] = doc.get("services") or {}
    if not services:
        return [f"{compose_path}: no services"]
    copied_paths: set[str] = set()
    for name, svc in services.items():
        build = svc.get("build")
        if isinstance(build, dict):
            context = (base / build.get("context", ".")).resolve()
            dockerfile = context / build.get("dockerfile", "Dockerfile")
            if not context.is_dir():
                problems.append(f"{name}: build context {context} does not exist")
            elif not dockerfile.is_file():
                problems.append(f"{name}: Dockerfile {dockerfile} does not exist")
            else:
                target = build.get("target")
                if target and target not in dockerfile_targets(dockerfile):
                    problems.append(f"{name}: build target {target!r} not in {dockerfile}")
                for src in dockerfile_copy_sources(dockerfile):
                    if not any(context.glob(src)):
                        problems.append(f"{name}: COPY source {src!r} missing under {context}")
                copied_paths |= dockerfile_container_paths(dockerfile)
        for volume in svc.get("volumes", []):
            source = volume.split(":")[0] if isinstance(volume, str) else volume.get("source", "")
            if source.startswith((".", "/")) and not (base / source).exists():
                problems.append(f"{name}: volume source {source!r} does not exist")
            elif not source.startswith((".", "/")) and source not in (doc.get("volumes") or {}):
                problems.append(f"{name}: named volume {source!r} is not declared")
        health = svc.get("healthcheck")
        if not health or health.get("disable") or not health.get("test"):
            problems.append(f"{name}: no healthcheck")
        else:
            test = health["test"]
            words = test if isinstance(test, list) else test.split()
            for word in words:
                if word.startswith("/opt/gmmgrasp/") and word not in copied_paths:
                    problems.append(f"{name}: healthcheck uses {word}, which no image COPYs")
        for dep in svc.get("depends_on", {}) or {}:
            if dep not in services:
                problems.append(f"{name}: depends on unknown service {dep!r}")
    return problems
