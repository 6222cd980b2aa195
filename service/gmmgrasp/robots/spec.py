"""Robot spec files (TOML): what a user writes to add an arm. Parsed into a validated pydantic model."""

from __future__ import annotations

import math
import os
import tomllib
from pathlib import Path
from typing import Literal

from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator, model_validator

from gmmgrasp.errors import RobotSpecError

#: Specs shipped with the package; a user adds more with ``GMMGRASP_ROBOT_SPECS_DIR`` or a path.
BUILTIN_SPECS_DIR = Path(__file__).resolve().parent / "specs"

#: The environment variable naming the user's spec folder; every command and the service read it.
SPECS_DIR_ENV = "GMMGRASP_ROBOT_SPECS_DIR"

#: Acceleration limit of every joint of a spec without ``acceleration_limits``, [rad/s^2] or [m/s^2]
#: (a cautious value below every shipped arm's datasheet; the old trajectory default).
DEFAULT_ACCELERATION_LIMIT = 5.0


class TcpOffset(BaseModel):
    """Pose of the tool centre point (TCP) in the tip frame: ``T_tip_tcp``.

    The TCP frame's axes are the convention every grasp template builds its grasps in
    (``grasps/templates.py``, README "Adding a robot"):

    * z: the approach direction, from the palm into the object;
    * y: the fingers' closing direction (either sign: the jaws are symmetric);
    * x: y x z (right-handed);
    * origin: between the fingertips (``GripperSpec.finger_depth`` is measured back from it).

    ``gmmgrasp check`` measures the hand's collision geometry in this frame and says when it does
    not fit the convention.
    """

    model_config = ConfigDict(extra="forbid", frozen=True)

    position: list[float] = Field(default=[0.0, 0.0, 0.0], description="in the tip frame, [m]")
    orientation: list[float] = Field(
        default=[0.0, 0.0, 0.0, 1.0], description="quaternion (x, y, z, w), normalised on load"
    )

    @field_validator("position")
    @classmethod
    def _three(cls, v: list[float]) -> list[float]:
        if len(v) != 3 or not all(math.isfinite(x) for x in v):
            raise ValueError("position must be 3 finite numbers [m]")
        return v

    @field_validator("orientation")
    @classmethod
    def _quat(cls, v: list[float]) -> list[float]:
        if len(v) != 4 or not all(math.isfinite(x) for x in v) or math.hypot(*v) < 1e-9:
            raise ValueError("orientation must be a non-zero quaternion (x, y, z, w)")
        n = math.hypot(*v)
        return [x / n for x in v]


class GripperSpec(BaseModel):
    """Parallel-jaw gripper parameters used by the object templates (at query time: not in the model
    hash, so changing them needs no table rebuild)."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    max_opening: float = Field(
        default=0.08, gt=0.0, description="largest jaw opening, fingertip to fingertip along TCP y, [m]"
    )
    finger_depth: float = Field(
        default=0.04,
        gt=0.0,
        description="how far an object may enter between the fingers, from the TCP towards the palm, [m]",
    )


class FootprintSpec(BaseModel):
    """The mobile base's outline on the floor, centred on the mobile base frame: a circle or a box."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    type: Literal["circle", "box"]
    radius: float | None = Field(default=None, gt=0.0, le=10.0, description="circle radius, [m]")
    size_x: float | None = Field(default=None, gt=0.0, le=20.0, description="box length along x, [m]")
    size_y: float | None = Field(default=None, gt=0.0, le=20.0, description="box width along y, [m]")

    @model_validator(mode="after")
    def _dimensions(self) -> FootprintSpec:
        if self.type == "circle" and (self.radius is None or self.size_x or self.size_y):
            raise ValueError("a circle footprint takes radius only")
        if self.type == "box" and (self.size_x is None or self.size_y is None or self.radius):
            raise ValueError("a box footprint takes size_x and size_y only")
        return self

    @property
    def bounding_radius(self) -> float:
        """Radius of the smallest circle around the mobile base frame that holds the footprint, [m]."""
        if self.type == "circle":
            assert self.radius is not None
            return self.radius
        assert self.size_x is not None and self.size_y is not None
        return math.hypot(self.size_x, self.size_y) / 2.0


class MobileBaseSpec(BaseModel):
    """The arm on a mobile base: where the arm's base frame sits over the floor (base placement).

    The mobile base frame (``frame``) lies on the floor, z up; a base pose is its ``(x, y, yaw)`` in
    the map. The arm's base frame (``RobotSpec.base_frame``) is ``mount_xy`` and ``mount_height``
    from it, turned ``mount_yaw`` about z.
    """

    model_config = ConfigDict(extra="forbid", frozen=True)

    frame: str = Field(min_length=1, description="name of the mobile base frame (on the floor, z up)")
    mount_height: float = Field(gt=0.0, le=5.0, description="arm base frame over the floor, [m]")
    mount_xy: list[float] = Field(
        default=[0.0, 0.0], description="arm base frame in the mobile base frame, x and y, [m]"
    )
    mount_yaw: float = Field(default=0.0, ge=-math.pi, le=math.pi, description="arm base yaw, [rad]")
    footprint: FootprintSpec

    @field_validator("mount_xy")
    @classmethod
    def _two(cls, v: list[float]) -> list[float]:
        if len(v) != 2 or not all(math.isfinite(x) and abs(x) <= 5.0 for x in v):
            raise ValueError("mount_xy must be 2 finite numbers within 5 m [m]")
        return v


class RobotSpec(BaseModel):
    """One arm: URDF, chain frames, actuated joints, TCP. Paths may be ``example-robot-data:<rel>``.

    The TCP convention (what the grasp templates assume): the tool centre point sits between the
    fingertips, its z axis is the approach direction (palm towards the object), its y axis the
    closing direction of the jaws. ``gmmgrasp new-robot`` infers it from the hand's collision
    geometry; ``gmmgrasp check`` verifies it.
    """

    model_config = ConfigDict(extra="forbid", frozen=True)

    name: str = Field(pattern=r"^[a-z][a-z0-9_]{0,63}$", description="robot name: lowercase, [a-z0-9_]")
    description: str = ""
    urdf: str = Field(description="URDF: relative to the spec file, absolute, or example-robot-data:<rel>")
    srdf: str | None = Field(default=None, description="optional SRDF (disabled self-collision pairs)")
    base_frame: str = Field(description="URDF frame poses are expressed in; unique in the URDF")
    tip_frame: str = Field(description="URDF frame the TCP offset is given in; unique in the URDF")
    joints: list[str] = Field(min_length=1, description="actuated arm joints, in chain order")
    locked_joints: dict[str, float] = Field(
        default_factory=dict, description="other joints and the value they are locked at; unlisted: 0"
    )
    home: list[float] | None = Field(default=None, description="home configuration, [rad] or [m]")
    acceleration_limits: list[float] | None = Field(
        default=None,
        description=(
            "per-joint acceleration limits for trajectory timing, [rad/s^2] or [m/s^2], in ``joints`` "
            f"order; unset: {DEFAULT_ACCELERATION_LIMIT:g} for every joint (URDFs carry no acceleration "
            "limits). Not part of the model hash: tables do not depend on it"
        ),
    )
    tcp: TcpOffset = Field(default=TcpOffset(), description="the TCP in the tip frame (see the convention)")
    gripper: GripperSpec = GripperSpec()
    mobile_base: MobileBaseSpec | None = Field(
        default=None,
        description="the mobile base the arm stands on, for base placement; not part of the model hash",
    )

    @field_validator("acceleration_limits")
    @classmethod
    def _positive(cls, v: list[float] | None) -> list[float] | None:
        if v is not None and not all(math.isfinite(x) and x > 0.0 for x in v):
            raise ValueError("acceleration_limits must be finite numbers > 0")
        return v


def load_spec_file(path: Path) -> RobotSpec:
    """Parse and validate one spec file; errors name the file."""
    try:
        data = tomllib.loads(path.read_text())
    except OSError as exc:
        raise RobotSpecError(path, f"cannot read: {exc}") from exc
    except tomllib.TOMLDecodeError as exc:
        raise RobotSpecError(path, f"not valid TOML: {exc}") from exc
    try:
        return RobotSpec.model_validate(data)
    except ValidationError as exc:
        raise RobotSpecError(path, str(exc)) from exc


def user_specs_dir(extra: Path | None = None) -> Path | None:
    """The user's spec folder: ``extra`` when given, else ``$GMMGRASP_ROBOT_SPECS_DIR`` (or None)."""
    if extra is not None:
        return extra
    env = os.environ.get(SPECS_DIR_ENV)
    return Path(env) if env else None


def spec_dirs(extra: Path | None = None) -> list[Path]:
    """Directories searched for ``<name>.toml``: the user's first, then the shipped ones."""
    user = user_specs_dir(extra)
    return ([user] if user is not None else []) + [BUILTIN_SPECS_DIR]


def available_robots(extra: Path | None = None) -> dict[str, Path]:
    """Map robot name -> spec path over all spec directories (a user spec shadows a shipped one).

    The one robot lookup of every command and the service: ``extra``, else
    ``$GMMGRASP_ROBOT_SPECS_DIR``, then the shipped specs; a spec file path works wherever a name does
    (``load_robot``)."""
    found: dict[str, Path] = {}
    for d in reversed(spec_dirs(extra)):
        if d.is_dir():
            for p in sorted(d.glob("*.toml")):
                found[p.stem] = p
    return found
