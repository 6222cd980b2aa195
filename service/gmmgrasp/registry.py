"""What a service process serves: robots with their kinematics and reachability tables, loaded once.

Loading fails at start-up, not at the first request: a served robot whose table is missing (when
tables are required), unreadable, corrupt or built for another robot model raises ``TableError``
naming the file and the failed check.
"""

from __future__ import annotations

import hashlib
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

from gmmgrasp.errors import TableError, UnknownRobotError
from gmmgrasp.kinematics import ArmKinematics, kinematics_for
from gmmgrasp.robots import Robot, available_robots, load_robot
from gmmgrasp.tables import ReachabilityTable, load_table

TABLE_SUFFIX = ".npz"


@dataclass(frozen=True, eq=False)
class LoadedRobot:
    """A served robot: model, kinematics and (optionally) its reachability table."""

    robot: Robot
    kinematics: ArmKinematics
    table: ReachabilityTable | None
    table_path: Path | None
    table_sha256: str | None

    @property
    def name(self) -> str:
        return self.robot.name


@dataclass(frozen=True)
class Registry:
    """Name -> ``LoadedRobot`` for every served robot; read-only after start-up."""

    robots: Mapping[str, LoadedRobot]

    def get(self, name: str) -> LoadedRobot:
        """The served robot ``name``; an unknown name raises with the valid names."""
        try:
            return self.robots[name]
        except KeyError:
            raise UnknownRobotError(name, self.robots) from None

    def __iter__(self) -> Iterator[LoadedRobot]:
        return iter(self.robots.values())

    def __len__(self) -> int:
        return len(self.robots)

    @property
    def names(self) -> list[str]:
        return list(self.robots)

    @property
    def tables_loaded(self) -> int:
        return sum(1 for r in self.robots.values() if r.table is not None)


def _file_sha256(path: Path) -> str:
    h = hashlib.sha256()
    with path.open("rb") as f:
        for chunk in iter(lambda: f.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()


def load_robot_table(robot: Robot, path: Path) -> ReachabilityTable:
    """Load and verify ``path`` for ``robot``; every failure is a ``TableError`` naming the file."""
    if not path.is_file():
        raise TableError(path, "exists", "table file not found")
    # load_table checks readability, format version, checksums, robot name and model hash.
    return load_table(path, robot=robot)


def _load_stable(robot: Robot, path: Path, tries: int = 3) -> tuple[ReachabilityTable, str]:
    """The table at ``path`` and the sha256 of the very file it was read from.

    The file is hashed before and after loading: a file replaced in between (a deploy copying a new
    table while the service starts) would otherwise report one file's sha256 for another's arrays.
    A half-written file never loads (its trailer checksum fails); a replaced one is read again.
    """
    for _ in range(tries):
        before = _file_sha256(path) if path.is_file() else None
        table = load_robot_table(robot, path)
        if before is not None and _file_sha256(path) == before:
            return table, before
    raise TableError(path, "stable", f"the file changed while it was being read, {tries} times")


def _as_dirs(tables_dir: Path | Sequence[Path]) -> list[Path]:
    return [tables_dir] if isinstance(tables_dir, Path) else list(dict.fromkeys(tables_dir))


def find_table(tables_dirs: Sequence[Path], name: str) -> Path | None:
    """``<name>.npz`` in the first folder that has it (None when none has)."""
    for d in tables_dirs:
        if (d / f"{name}{TABLE_SUFFIX}").is_file():
            return d / f"{name}{TABLE_SUFFIX}"
    return None


def served_robot_names(
    tables_dir: Path | Sequence[Path], robots: list[str] | None, specs_dir: Path | None
) -> list[str]:
    """Robots to serve: the configured list (names or spec files), or every known robot with a table
    in one of the folders."""
    if robots is not None:
        return list(dict.fromkeys(robots))
    dirs = _as_dirs(tables_dir)
    return [name for name in available_robots(specs_dir) if find_table(dirs, name) is not None]


def load_registry(
    tables_dir: Path | Sequence[Path],
    robots: list[str] | None = None,
    *,
    require_tables: bool = True,
    specs_dir: Path | None = None,
) -> Registry:
    """Load every served robot with its kinematics and table (see the module docstring).

    ``tables_dir`` may be several folders: a robot's table is the first ``<robot>.npz`` found, so a
    user's folder listed before the shipped one adds robots and shadows a shipped table."""
    dirs = _as_dirs(tables_dir)
    names = served_robot_names(dirs, robots, specs_dir)
    if not names:
        where = ", ".join(str(d) for d in dirs)
        raise TableError(where, "exists", f"no robot table (<robot>{TABLE_SUFFIX}) in this folder")
    loaded: dict[str, LoadedRobot] = {}
    for name in names:
        robot = load_robot(name, specs_dir)  # a name or a spec file
        path = find_table(dirs, robot.name) or dirs[0] / f"{robot.name}{TABLE_SUFFIX}"
        table: ReachabilityTable | None = None
        sha: str | None = None
        if path.exists() or require_tables:
            table, sha = _load_stable(robot, path)
        loaded[robot.name] = LoadedRobot(
            robot=robot,
            kinematics=kinematics_for(robot),
            table=table,
            table_path=path if table is not None else None,
            table_sha256=sha,
        )
    return Registry(robots=loaded)
