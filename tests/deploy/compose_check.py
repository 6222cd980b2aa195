"""Static checks of docker/compose.yaml and docker/Dockerfile, for machines without a Docker engine.

What a `docker compose up` would trip over first: a file that is not there, a build target the
Dockerfile lacks, a service without a healthcheck (`up --wait` relies on them), a COPY source that is
missing or excluded by .dockerignore, a healthcheck script the service's image does not contain, an
image only another profile builds.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml  # type: ignore[import-untyped]  # PyYAML ships no type stubs

_FROM_RE = re.compile(r"^FROM\s+(?:--\S+\s+)*(\S+)(?:\s+AS\s+(\S+))?\s*$", re.IGNORECASE)
_COPY_RE = re.compile(r"^(?:COPY|ADD)\s+((?:--\S+\s+)*)(.+)$", re.IGNORECASE)
_FROM_FLAG_RE = re.compile(r"--from=(\S+)")


@dataclass
class Copy:
    """One COPY line: its sources (context paths, or paths in another stage) and destination."""

    sources: list[str]
    dest: str
    from_stage: str | None

    def container_paths(self) -> set[str]:
        """Paths this COPY creates in the image (a directory destination gets each source's name)."""
        if self.dest.endswith("/") or len(self.sources) > 1:
            return {self.dest.rstrip("/") + "/" + Path(s).name for s in self.sources} | {
                self.dest.rstrip("/")
            }
        return {self.dest}


@dataclass
class Stage:
    """One build stage: the stage (or image) it starts from and its COPY lines."""

    name: str
    base: str
    copies: list[Copy] = field(default_factory=list)


def parse_dockerfile(dockerfile: Path) -> dict[str, Stage]:
    """Stages by name (unnamed stages get their index), in file order."""
    stages: dict[str, Stage] = {}
    current: Stage | None = None
    for raw in dockerfile.read_text().splitlines():
        line = raw.strip()
        if m := _FROM_RE.match(line):
            current = Stage(name=m.group(2) or str(len(stages)), base=m.group(1))
            stages[current.name] = current
        elif current is not None and (m := _COPY_RE.match(line)):
            flags, words = m.group(1), m.group(2).split()
            src_stage = _FROM_FLAG_RE.search(flags)
            current.copies.append(Copy(words[:-1], words[-1], src_stage.group(1) if src_stage else None))
    return stages


def stage_chain(stages: dict[str, Stage], name: str) -> list[Stage]:
    """``name`` and the stages it is built ``FROM``, nearest first."""
    chain: list[Stage] = []
    while name in stages and stages[name] not in chain:
        chain.append(stages[name])
        name = stages[name].base
    return chain


def image_paths(stages: dict[str, Stage], target: str) -> set[str]:
    """Every path the COPY lines of ``target`` (and the stages under it) put into the image."""
    return {p for stage in stage_chain(stages, target) for c in stage.copies for p in c.container_paths()}


def dockerfile_targets(dockerfile: Path) -> set[str]:
    return {name for name in parse_dockerfile(dockerfile) if not name.isdigit()}


def dockerfile_copy_sources(dockerfile: Path) -> list[str]:
    """COPY sources taken from the build context (not ``--from`` another stage)."""
    return [
        s
        for st in parse_dockerfile(dockerfile).values()
        for c in st.copies
        if c.from_stage is None
        for s in c.sources
    ]


def read_dockerignore(context: Path) -> list[str]:
    path = context / ".dockerignore"
    if not path.is_file():
        return []
    lines = (line.strip() for line in path.read_text().splitlines())
    return [line for line in lines if line and not line.startswith("#")]


def _pattern_re(pattern: str) -> re.Pattern[str]:
    out = ""
    i = 0
    p = pattern.strip("/")
    while i < len(p):
        if p.startswith("**/", i):
            out += "(?:.*/)?"
            i += 3
        elif p.startswith("**", i):
            out += ".*"
            i += 2
        elif p[i] == "*":
            out += "[^/]*"
            i += 1
        elif p[i] == "?":
            out += "[^/]"
            i += 1
        else:
            out += re.escape(p[i])
            i += 1
    return re.compile(out + "(?:/.*)?$")  # a matched directory excludes everything under it


def dockerignored(patterns: list[str], relpath: str) -> bool:
    """Whether .dockerignore ``patterns`` exclude ``relpath`` (last match wins; ``!`` re-includes)."""
    excluded = False
    for pattern in patterns:
        negate = pattern.startswith("!")
        if _pattern_re(pattern.lstrip("!")).match(relpath.strip("/")):
            excluded = not negate
    return excluded


def _build_target(svc: dict[str, Any]) -> str | None:
    build = svc.get("build")
    return build.get("target") if isinstance(build, dict) else None


def _profiles(svc: dict[str, Any]) -> set[str]:
    return set(svc.get("profiles") or [])


def check_compose(compose_path: Path) -> list[str]:
    """Every problem found in ``compose_path`` (empty when it is sound)."""
    problems: list[str] = []
    base = compose_path.parent
    doc: dict[str, Any] = yaml.safe_load(compose_path.read_text())
    services: dict[str, Any] = doc.get("services") or {}
    if not services:
        return [f"{compose_path}: no services"]
    builders: dict[str, list[str]] = {}  # image name -> services that build it
    for name, svc in services.items():
        if svc.get("build") and svc.get("image"):
            builders.setdefault(svc["image"], []).append(name)
    stages_by_image: dict[str, tuple[dict[str, Stage], str]] = {}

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
                stages = parse_dockerfile(dockerfile)
                target = build.get("target") or list(stages)[-1]
                if target not in stages:
                    problems.append(f"{name}: build target {target!r} not in {dockerfile}")
                ignore = read_dockerignore(context)
                for src in dockerfile_copy_sources(dockerfile):
                    if not any(context.glob(src)):
                        problems.append(f"{name}: COPY source {src!r} missing under {context}")
                    elif dockerignored(ignore, src):
                        problems.append(f"{name}: COPY source {src!r} is excluded by .dockerignore")
                if svc.get("image"):
                    stages_by_image[svc["image"]] = (stages, target)
        elif svc.get("image") in builders:
            mine = _profiles(svc)
            # a builder runs whenever this service does: it has no profile, or every profile of ours
            active = [
                b for b in builders[svc["image"]] if not (p := _profiles(services[b])) or (mine and mine <= p)
            ]
            if not active:
                problems.append(
                    f"{name}: image {svc['image']!r} is built only by {builders[svc['image']]}, "
                    f"which the profiles {sorted(_profiles(svc))} do not enable"
                )
        for volume in svc.get("volumes", []):
            source = volume.split(":")[0] if isinstance(volume, str) else volume.get("source", "")
            if source.startswith((".", "/")) and not (base / source).exists():
                problems.append(f"{name}: volume source {source!r} does not exist")
            elif not source.startswith((".", "/")) and source not in (doc.get("volumes") or {}):
                problems.append(f"{name}: named volume {source!r} is not declared")
        for dep in svc.get("depends_on", {}) or {}:
            if dep not in services:
                problems.append(f"{name}: depends on unknown service {dep!r}")

    for name, svc in services.items():
        health = svc.get("healthcheck")
        if not health or health.get("disable") or not health.get("test"):
            problems.append(f"{name}: no healthcheck")
            continue
        test = health["test"]
        words = test if isinstance(test, list) else test.split()
        if isinstance(test, list) and test[0] not in ("CMD", "CMD-SHELL", "NONE"):
            problems.append(f"{name}: healthcheck test must start with CMD or CMD-SHELL, got {test[0]!r}")
        built = stages_by_image.get(svc.get("image", ""))
        paths = image_paths(*built) if built else set()
        for word in words:
            if word.startswith("/opt/gmmgrasp/") and word not in paths:
                problems.append(f"{name}: healthcheck uses {word}, which its image does not COPY")
    return problems
