"""Print pyproject.toml's requirements for the image being built, one per line (pip's -r format).

    python requirements.py PYPROJECT [EXTRA ...]            dependencies + the extras' requirements
    python requirements.py PYPROJECT --extras-only EXTRA ...  the extras' requirements alone

An extra that names the project itself (``gmmgrasp[build]``) is expanded in place. The Dockerfile
runs this in a stage of its own and copies only the printed list onward, so the heavy install layer
is rebuilt when the requirements change, not when any other line of pyproject.toml does. Standard
library only: it runs in the bare base image, before anything is installed.
"""

from __future__ import annotations

import re
import sys
import tomllib
from pathlib import Path

_SELF = re.compile(r"^\s*([A-Za-z0-9_.-]+)\s*\[([^\]]*)\]\s*$")


def _normalise(name: str) -> str:
    return re.sub(r"[-_.]+", "-", name).lower()


def requirements(pyproject: Path, extras: list[str], *, extras_only: bool = False) -> list[str]:
    """The requirement strings of ``extras`` (and the base dependencies unless ``extras_only``)."""
    project = tomllib.loads(pyproject.read_text())["project"]
    name = _normalise(project["name"])
    optional: dict[str, list[str]] = project.get("optional-dependencies", {})
    out: list[str] = [] if extras_only else list(project.get("dependencies", []))
    seen: set[str] = set()

    def add(extra: str) -> None:
        if extra in seen:
            return
        if extra not in optional:
            raise SystemExit(f"{pyproject}: no extra {extra!r} (have {sorted(optional)})")
        seen.add(extra)
        for req in optional[extra]:
            m = _SELF.match(req)
            if m and _normalise(m.group(1)) == name:
                for inner in m.group(2).split(","):
                    add(inner.strip())
            elif req not in out:
                out.append(req)

    for extra in extras:
        add(extra)
    return out


def main(argv: list[str]) -> int:
    if not argv:
        print(__doc__, file=sys.stderr)
        return 2
    pyproject, rest = Path(argv[0]), argv[1:]
    extras_only = "--extras-only" in rest
    extras = [a for a in rest if a != "--extras-only"]
    print("\n".join(requirements(pyproject, extras, extras_only=extras_only)))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
