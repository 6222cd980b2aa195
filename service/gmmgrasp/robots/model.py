"""Load a robot spec into a ``Robot``: reduced pinocchio model, frames, TCP, limits, model hash."""

from __future__ import annotations

import functools
import hashlib
import itertools
import json
import sys
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import numpy.typing as npt
import pinocchio as pin

from gmmgrasp.errors import RobotSpecError, UnknownFrameError, UnknownJointError, UnknownRobotError
from gmmgrasp.robots.spec import (
    DEFAULT_ACCELERATION_LIMIT,
    RobotSpec,
    available_robots,
    load_spec_file,
    user_specs_dir,
)
from gmmgrasp.se3 import quaternions_xyzw_to_matrices

ERD_PREFIX = "example-robot-data:"
TCP_FRAME = "gmmgrasp_tcp"
BASE_FRAME_ALIAS = "gmmgrasp_base"

FloatArray = npt.NDArray[np.float64]


def example_robot_data_dir() -> Path:
    """The ``robots/`` folder of the ``example-robot-data`` PyPI package (data only, no loader)."""
    for entry in sys.path:
        candidate = Path(entry) / "cmeel.prefix" / "share" / "example-robot-data" / "robots"
        if candidate.is_dir():
            return candidate
    raise RobotSpecError("example-robot-data", "package not installed (pip install example-robot-data)")


def resolve_asset(ref: str, spec_path: Path | None) -> Path:
    """A spec path: ``example-robot-data:<rel>``, absolute, or relative to the spec file."""
    if ref.startswith(ERD_PREFIX):
        return example_robot_data_dir() / ref[len(ERD_PREFIX) :]
    p = Path(ref)
    if not p.is_absolute() and spec_path is not None:
        p = spec_path.parent / p
    return p


@dataclass(frozen=True, eq=False)
class Robot:
    """An arm ready for kinematics. Immutable; share one instance per process.

    ``model`` is reduced to the ``dof`` arm joints (``joint_names`` order = configuration order).
    The frame ``TCP_FRAME`` is the tool centre point; every pose this package returns is
    ``T_base_tcp``: the TCP pose expressed in ``base_frame``.
    """

    name: str
    spec: RobotSpec
    spec_path: Path | None
    urdf_path: Path
    srdf_path: Path | None
    package_dir: Path  # resolves the URDF's package:// mesh URIs (for a user URDF: its folder)
    model: pin.Model = field(repr=False)
    joint_names: tuple[str, ...]
    lower: FloatArray = field(repr=False)  # joint lower limits, [rad] or [m]
    upper: FloatArray = field(repr=False)
    velocity_limits: FloatArray = field(repr=False)  # [rad/s] or [m/s]
    acceleration_limits: FloatArray = field(repr=False)  # [rad/s^2] or [m/s^2], from the spec
    home: FloatArray = field(repr=False)
    base_frame_id: int
    tcp_frame_id: int
    T_world_base: FloatArray = field(repr=False)  # constant: no arm joint moves the base frame
    T_tip_tcp: FloatArray = field(repr=False)
    model_hash: str

    @property
    def dof(self) -> int:
        return len(self.joint_names)

    @property
    def frame_names(self) -> list[str]:
        return [f.name for f in self.model.frames]

    def frame_id(self, name: str) -> int:
        """Frame index in ``model``; an unknown name raises with the valid names."""
        if not self.model.existFrame(name):
            raise UnknownFrameError(name, self.frame_names)
        return int(self.model.getFrameId(name))

    def joint_index(self, name: str) -> int:
        """Index of an arm joint in the configuration vector."""
        try:
            return self.joint_names.index(name)
        except ValueError:
            raise UnknownJointError(name, self.joint_names) from None

    def random_configurations(self, n: int, rng: np.random.Generator) -> FloatArray:
        """``n`` configurations uniform within the joint limits, shape ``(n, dof)``."""
        return rng.uniform(self.lower, self.upper, size=(n, self.dof))

    def within_limits(self, q: FloatArray, tol: float = 1e-9) -> npt.NDArray[np.bool_]:
        """Per row of ``q`` (``(N, dof)``): all joints within limits (with ``tol``)."""
        ok: npt.NDArray[np.bool_] = np.all((q >= self.lower - tol) & (q <= self.upper + tol), axis=-1)
        return ok

    def reach_radius(self) -> float:
        """Upper bound on the TCP's distance from the first joint's axis origin, in [m]."""
        return _reach_radius(self)


#: Spec fields a reachability table does not depend on, left out of the model hash. A table holds
#: which TCP poses in the base frame the arm reaches: the gripper's opening and finger depth shape the
#: grasp templates at query time; acceleration limits only time trajectories; the mobile base only
#: places the arm; the table build checks no collisions (srdf) and seeds IK at random (home); the
#: description is text. Changing any of them needs no rebuild.
MODEL_HASH_EXCLUDES = frozenset(
    {"description", "gripper", "acceleration_limits", "mobile_base", "srdf", "home"}
)


def _model_hash(urdf_text: str, spec: RobotSpec, lower: FloatArray, upper: FloatArray) -> str:
    """sha256 over what a table depends on: the URDF text, the spec's name, urdf, frames, joints,
    locked joints and TCP, and the joint limits."""
    h = hashlib.sha256()
    h.update(urdf_text.encode())
    spec_json = spec.model_dump(mode="json", exclude=set(MODEL_HASH_EXCLUDES))
    h.update(json.dumps(spec_json, sort_keys=True).encode())
    h.update(np.round(lower, 9).tobytes())
    h.update(np.round(upper, 9).tobytes())
    return h.hexdigest()


def _require_unique_frame(model: pin.Model, field_name: str, frame: str, where: Path | str) -> None:
    """Refuse a frame name that the URDF gives to several frames (a fixed joint and its child link
    often share one): pinocchio cannot tell which is meant."""
    matches = [f for f in model.frames if f.name == frame]
    if len(matches) > 1:
        kinds = " and ".join(str(f.type).rsplit(".", 1)[-1].lower().replace("_", " ") for f in matches)
        up = matches[0]
        while up.name == frame and up.parentFrame != 0 and up.parentFrame < len(model.frames):
            up = model.frames[up.parentFrame]
        hint = f", e.g. {up.name!r} with a [tcp] offset" if up.name != frame else ""
        raise RobotSpecError(
            where,
            f"{field_name} {frame!r} names {len(matches)} frames in the URDF ({kinds}); "
            f"use a frame whose name is unique{hint}",
        )


def build_robot(spec: RobotSpec, spec_path: Path | None = None) -> Robot:
    """Build a ``Robot`` from a validated spec (``spec_path`` resolves relative asset paths)."""
    where = spec_path or spec.name
    urdf_path = resolve_asset(spec.urdf, spec_path)
    if not urdf_path.is_file():
        raise RobotSpecError(where, f"URDF not found: {urdf_path}")
    srdf_path = resolve_asset(spec.srdf, spec_path) if spec.srdf else None
    if srdf_path is not None and not srdf_path.is_file():
        raise RobotSpecError(where, f"SRDF not found: {srdf_path}")
    urdf_text = urdf_path.read_text()
    try:
        full = pin.buildModelFromXML(urdf_text)
    except Exception as exc:  # pinocchio raises plain RuntimeError/ValueError on parse errors
        raise RobotSpecError(where, f"URDF does not parse: {exc}") from exc

    model = _arm_model(full, spec, where)
    joint_names = tuple(model.names[1:])
    T_tip_tcp, base_id, tcp_id = _add_tcp_frame(model, spec, where)
    T_world_base = _fixed_base(model, base_id, spec.base_frame, where)
    lower, upper, vel, acc, home = _limits(model, spec, where)
    for arr in (lower, upper, vel, acc, home, T_world_base, T_tip_tcp):
        arr.setflags(write=False)
    return Robot(
        name=spec.name,
        spec=spec,
        spec_path=spec_path,
        urdf_path=urdf_path,
        srdf_path=srdf_path,
        # example-robot-data's URDFs say package://example-robot-data/robots/...: the package root is
        # the folder that contains example-robot-data/, two levels above robots/.
        package_dir=(
            example_robot_data_dir().parent.parent if spec.urdf.startswith(ERD_PREFIX) else urdf_path.parent
        ),
        model=model,
        joint_names=joint_names,
        lower=lower,
        upper=upper,
        velocity_limits=vel,
        acceleration_limits=acc,
        home=home,
        base_frame_id=int(base_id),
        tcp_frame_id=int(tcp_id),
        T_world_base=T_world_base,
        T_tip_tcp=T_tip_tcp,
        model_hash=_model_hash(urdf_text, spec, lower, upper),
    )


def _arm_model(full: pin.Model, spec: RobotSpec, where: Path | str) -> pin.Model:
    """The URDF model reduced to the spec's arm joints (every other joint locked at its value)."""
    all_joints = [n for n in full.names[1:]]
    for j in list(spec.joints) + list(spec.locked_joints):
        if j not in all_joints:
            raise UnknownJointError(j, all_joints)
    q0 = pin.neutral(full)
    lock_ids = []
    for jid in range(1, full.njoints):
        jname = full.names[jid]
        if jname in spec.joints:
            continue
        lock_ids.append(jid)
        jm = full.joints[jid]
        if jm.nq != 1:
            raise RobotSpecError(where, f"cannot lock joint {jname!r} with nq={jm.nq}")
        value = spec.locked_joints.get(jname, 0.0)
        lo, hi = full.lowerPositionLimit[jm.idx_q], full.upperPositionLimit[jm.idx_q]
        q0[jm.idx_q] = float(np.clip(value, lo, hi)) if lo <= hi else value
    model = pin.buildReducedModel(full, lock_ids, q0) if lock_ids else full
    joint_names = list(model.names[1:])
    if joint_names != list(spec.joints):
        # buildReducedModel keeps URDF tree order; we require the spec to list joints in that order
        raise RobotSpecError(where, f"joints must be listed in chain order: {joint_names}")
    if model.nq != len(joint_names):
        raise RobotSpecError(where, "only 1-DOF (revolute or prismatic) arm joints are supported")
    return model


def _add_tcp_frame(model: pin.Model, spec: RobotSpec, where: Path | str) -> tuple[FloatArray, int, int]:
    """Add the TCP frame (``spec.tcp`` in the tip frame) to ``model``: ``T_tip_tcp``, the base frame's
    and the TCP frame's ids."""
    for field_name, frame in (("base_frame", spec.base_frame), ("tip_frame", spec.tip_frame)):
        if not model.existFrame(frame):
            raise UnknownFrameError(frame, sorted({f.name for f in model.frames}))
        _require_unique_frame(model, field_name, frame, where)
    tip_id = model.getFrameId(spec.tip_frame)
    tip = model.frames[tip_id]
    T_tip_tcp = np.eye(4)
    T_tip_tcp[:3, :3] = quaternions_xyzw_to_matrices(spec.tcp.orientation)[0]
    T_tip_tcp[:3, 3] = spec.tcp.position
    tcp_placement = tip.placement * pin.SE3(T_tip_tcp[:3, :3].copy(), T_tip_tcp[:3, 3].copy())
    tcp_frame = pin.Frame(TCP_FRAME, tip.parentJoint, tip_id, tcp_placement, pin.FrameType.OP_FRAME)
    tcp_id = model.addFrame(tcp_frame)
    return T_tip_tcp, int(model.getFrameId(spec.base_frame)), int(tcp_id)


def _fixed_base(model: pin.Model, base_id: int, base_frame: str, where: Path | str) -> FloatArray:
    """``T_world_base``; the base must not move with the arm (checked with a second configuration)."""
    data = model.createData()
    pin.framesForwardKinematics(model, data, pin.neutral(model))
    T_world_base = np.array(data.oMf[base_id].homogeneous)
    q_rand = np.random.default_rng(0).uniform(-1.0, 1.0, model.nq)
    q_rand = np.clip(q_rand, model.lowerPositionLimit, model.upperPositionLimit)
    pin.framesForwardKinematics(model, data, q_rand)
    if not np.allclose(data.oMf[base_id].homogeneous, T_world_base, atol=1e-9):
        raise RobotSpecError(where, f"base frame {base_frame!r} moves with the arm joints")
    return T_world_base


def _limits(
    model: pin.Model, spec: RobotSpec, where: Path | str
) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray, FloatArray]:
    """Joint ``lower``, ``upper`` [rad or m], velocity, acceleration limits and ``home``, checked."""
    lower = np.array(model.lowerPositionLimit, dtype=np.float64)
    upper = np.array(model.upperPositionLimit, dtype=np.float64)
    if np.any(lower > upper) or not np.all(np.isfinite(lower)) or not np.all(np.isfinite(upper)):
        raise RobotSpecError(where, "arm joints need finite limits with lower <= upper")
    home = np.asarray(spec.home if spec.home is not None else (lower + upper) / 2.0, dtype=np.float64)
    if home.shape != lower.shape:
        raise RobotSpecError(where, f"home has {home.size} values for {lower.size} joints")
    if np.any(home < lower) or np.any(home > upper):
        raise RobotSpecError(where, "home configuration is outside the joint limits")
    vel = np.array(model.velocityLimit, dtype=np.float64)
    vel = np.where((vel > 0) & np.isfinite(vel), vel, 1.0)
    acc = np.asarray(
        spec.acceleration_limits
        if spec.acceleration_limits is not None
        else [DEFAULT_ACCELERATION_LIMIT] * lower.size,
        dtype=np.float64,
    )
    if acc.shape != lower.shape:
        raise RobotSpecError(where, f"acceleration_limits has {acc.size} values for {lower.size} joints")
    return lower, upper, vel, acc, home


def load_robot(name_or_path: str | Path, specs_dir: Path | None = None) -> Robot:
    """Load a robot by spec name (``"panda"``: ``specs_dir``, else ``$GMMGRASP_ROBOT_SPECS_DIR``, then
    the shipped specs) or by spec file path (``"my_arm.toml"``)."""
    p = Path(name_or_path)
    if p.suffix == ".toml":
        return build_robot(load_spec_file(p), p.resolve())
    return _load_named(str(name_or_path), user_specs_dir(specs_dir))


@functools.lru_cache(maxsize=32)
def _load_named(name: str, specs_dir: Path | None) -> Robot:
    specs = available_robots(specs_dir)
    if name not in specs:
        raise UnknownRobotError(name, specs)
    path = specs[name]
    return build_robot(load_spec_file(path), path)


@functools.lru_cache(maxsize=32)
def _reach_radius_cached(model_hash: str, robot: Robot) -> float:
    # Sum of link lengths along the chain from the first joint: a safe bound on reach.
    data = robot.model.createData()
    pin.framesForwardKinematics(robot.model, data, pin.neutral(robot.model))
    points = [np.array(data.oMi[j].translation) for j in range(1, robot.model.njoints)]
    points.append(np.array(data.oMf[robot.tcp_frame_id].translation))
    return float(sum(np.linalg.norm(b - a) for a, b in itertools.pairwise(points)))


def _reach_radius(robot: Robot) -> float:
    return _reach_radius_cached(robot.model_hash, robot)
