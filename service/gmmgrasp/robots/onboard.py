"""Adding an arm: a spec drafted from its URDF (``gmmgrasp new-robot``), a spec's checks (``gmmgrasp check``).

Both read the hand's collision geometry in the tip frame. The TCP convention the grasp templates
assume (``RobotSpec``): z is the approach (palm towards the object), y the closing direction of the
jaws, the origin between the fingertips.
"""

from __future__ import annotations

import math
import re
import tempfile
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import numpy.typing as npt

from gmmgrasp.errors import GmmGraspError, RobotSpecError
from gmmgrasp.robots.model import Robot, build_robot, example_robot_data_dir
from gmmgrasp.robots.spec import RobotSpec

FloatArray = npt.NDArray[np.float64]

#: Names that mark a joint or link as part of the gripper, not the arm.
_GRIPPER_WORDS = re.compile(r"finger|gripper|jaw|mover|claw|grip|hand_joint|knuckle", re.IGNORECASE)
#: Preferred names for the tool flange of an arm without a gripper.
_TOOL_WORDS = re.compile(r"tool0|flange|tcp|tool|ee_link|end_effector", re.IGNORECASE)
#: How far behind the shorter jaw's tip the TCP goes, [m] (Panda: its TCP is 10 mm behind the tips).
TIP_SETBACK = 0.01
#: Half-thickness of the slab across the jaws where the opening is measured, [m].
SLAB = 0.006


@dataclass(frozen=True)
class _Joint:
    name: str
    type: str
    parent: str
    child: str
    axis: tuple[float, float, float]
    lower: float
    upper: float
    mimic: bool

    @property
    def movable(self) -> bool:
        return self.type in ("revolute", "continuous", "prismatic")


def _parse_urdf(path: Path) -> tuple[list[str], dict[str, _Joint]]:
    try:
        root = ET.parse(path).getroot()
    except (OSError, ET.ParseError) as exc:
        raise RobotSpecError(path, f"URDF does not parse: {exc}") from exc
    links = [e.get("name", "") for e in root.findall("link")]
    joints: dict[str, _Joint] = {}
    for e in root.findall("joint"):
        axis_el, limit_el = e.find("axis"), e.find("limit")
        axis = tuple(
            float(x) for x in (axis_el.get("xyz", "1 0 0") if axis_el is not None else "1 0 0").split()
        )
        lim = limit_el if limit_el is not None else ET.Element("limit")
        parent, child = e.find("parent"), e.find("child")
        joints[e.get("name", "")] = _Joint(
            name=e.get("name", ""),
            type=e.get("type", "fixed"),
            parent=parent.get("link", "") if parent is not None else "",
            child=child.get("link", "") if child is not None else "",
            axis=(axis[0], axis[1], axis[2]) if len(axis) == 3 else (1.0, 0.0, 0.0),
            lower=float(lim.get("lower", "0")),
            upper=float(lim.get("upper", "0")),
            mimic=e.find("mimic") is not None,
        )
    return links, joints


class _Tree:
    def __init__(self, links: list[str], joints: dict[str, _Joint]) -> None:
        self.links, self.joints = links, joints
        self.children: dict[str, list[_Joint]] = {n: [] for n in links}
        self.parent_joint: dict[str, _Joint] = {}
        for j in joints.values():
            self.children.setdefault(j.parent, []).append(j)
            self.parent_joint[j.child] = j
        roots = [n for n in links if n not in self.parent_joint]
        self.root = roots[0] if roots else links[0]
        names = [*links, *joints]
        self.ambiguous = {n for n in names if names.count(n) > 1}

    def movable_below(self, link: str) -> list[_Joint]:
        out: list[_Joint] = []
        for j in self.children.get(link, []):
            out += ([j] if j.movable else []) + self.movable_below(j.child)
        return out

    def path(self, top: str, bottom: str) -> list[_Joint]:
        chain: list[_Joint] = []
        link = bottom
        while link != top:
            if link not in self.parent_joint:
                raise RobotSpecError(top, f"{bottom!r} is not below {top!r} in the URDF")
            j = self.parent_joint[link]
            chain.append(j)
            link = j.parent
        return chain[::-1]


@dataclass
class Draft:
    """A drafted spec: its TOML text, the values, and one line of reasoning per inferred value."""

    spec: RobotSpec
    reasons: list[str] = field(default_factory=list)

    def toml(self) -> str:
        return spec_toml(self.spec, self.reasons)


def _is_gripper(tree: _Tree, j: _Joint) -> bool:
    """A movable joint at the end of the chain (nothing movable below it) named like a gripper part."""
    return (
        j.movable
        and not tree.movable_below(j.child)
        and bool(_GRIPPER_WORDS.search(j.name) or _GRIPPER_WORDS.search(j.child))
    )


def _walk_arm(tree: _Tree, base: str, reasons: list[str]) -> tuple[list[_Joint], str, list[_Joint]]:
    """From ``base`` down the chain: (arm joints, hand link, gripper joints)."""
    arm: list[_Joint] = []
    link = base
    while True:
        kids = tree.children.get(link, [])
        branches = [j for j in kids if j.movable or tree.movable_below(j.child)]
        fingers = [j for j in kids if _is_gripper(tree, j)]
        if len(branches) >= 2 and all(not tree.movable_below(j.child) for j in branches):
            reasons.append(f"{link}: {len(branches)} end joints side by side -> the gripper's fingers")
            return arm, link, [j for j in branches if j.movable]
        if fingers and len(branches) == len(fingers):
            reasons.append(
                f"{link}: {', '.join(j.name for j in fingers)} named like a gripper part -> gripper"
            )
            return arm, link, fingers
        if not branches:
            return arm, link, []
        if len(branches) > 1:
            counts = {j.name: len(tree.movable_below(j.child)) + int(j.movable) for j in branches}
            best = max(branches, key=lambda j: counts[j.name])
            reasons.append(
                f"{link}: {len(branches)} chains "
                f"({', '.join(f'{k}: {v} joints' for k, v in counts.items())}); "
                f"followed the longest, {best.name} (--tip picks another)"
            )
            branches = [best]
        j = branches[0]
        if j.movable:
            arm.append(j)
        link = j.child


def _flange(tree: _Tree, link: str) -> str:
    """Below the last arm link: a fixed child named like a tool flange, else the link itself."""
    named = [
        j.child
        for j in tree.children.get(link, [])
        if j.type == "fixed" and _TOOL_WORDS.search(j.child) and j.child not in tree.ambiguous
    ]
    if named:  # tool0 before flange before tcp ... (the order of _TOOL_WORDS)
        words = _TOOL_WORDS.pattern.split("|")
        return min(named, key=lambda n: min(i for i, w in enumerate(words) if re.search(w, n, re.I)))
    for j in tree.children.get(link, []):
        if j.type == "fixed":
            found = _flange(tree, j.child)
            if found != j.child or _TOOL_WORDS.search(found):
                return found
    return link


def _spec_ref(urdf: Path, out_dir: Path | None) -> str:
    try:
        return "example-robot-data:" + str(urdf.resolve().relative_to(example_robot_data_dir().resolve()))
    except (ValueError, RobotSpecError):
        pass
    if out_dir is not None:
        try:
            return str(Path(urdf.resolve()).relative_to(out_dir.resolve()))
        except ValueError:
            pass
    return str(urdf.resolve())


def _find_srdf(urdf: Path) -> Path | None:
    """The SRDF beside the URDF (``../srdf/`` or its own folder): ``<urdf stem>*.srdf`` first, else the
    one named for the whole robot that the URDF is a part of (``talos.srdf`` for
    ``talos_left_arm.urdf``: same link names, so its disabled collision pairs hold)."""
    folders = [urdf.parent.parent / "srdf", urdf.parent]
    for folder in folders:
        match = next(iter(sorted(folder.glob(f"{urdf.stem}*.srdf"))), None)
        if match is not None:
            return match
    whole = [p for folder in folders for p in folder.glob("*.srdf") if urdf.stem.startswith(p.stem + "_")]
    return max(whole, key=lambda p: len(p.stem), default=None)


def _srdf_homes(srdf: Path | None, arm: list[str]) -> list[tuple[str, list[float]]]:
    """The SRDF's group states that set every arm joint, "home" and "ready" first."""
    if srdf is None:
        return []
    try:
        root = ET.parse(srdf).getroot()
    except (OSError, ET.ParseError):
        return []
    out = []
    for state in root.findall("group_state"):
        values = {}
        for j in state.findall("joint"):
            try:
                values[j.get("name")] = float(j.get("value", "0"))
            except ValueError:  # a multi-DOF joint ("0 0 1.02 0 0 0 1": a humanoid's free flyer)
                continue
        if all(n in values for n in arm):
            out.append((state.get("name", ""), [values[n] for n in arm]))
    return sorted(out, key=lambda s: s[0] not in ("home", "ready"))


def _free_home(robot: Robot, homes: list[tuple[str, list[float]]], reasons: list[str]) -> list[float]:
    """The first collision-free of: the SRDF states, the middle of the ranges, seeded random draws."""
    from gmmgrasp.collision.checker import CollisionChecker

    checker = CollisionChecker(robot)
    middle = ((robot.lower + robot.upper) / 2.0).tolist()
    rng = np.random.default_rng(0)
    candidates = [(f"SRDF state {n!r}", q) for n, q in homes] + [("the middle of every joint range", middle)]
    candidates += [
        ("a random configuration (seed 0)", robot.random_configurations(1, rng)[0].tolist())
        for _ in range(200)
    ]
    failed: dict[str, list[str]] = {}  # label -> the first contact of each try (random draws: many)
    free = None
    for label, q in candidates:
        q = np.clip(q, robot.lower, robot.upper).tolist()
        contacts = checker.contacts(np.asarray(q))
        if not contacts:
            free = (label, [round(float(v), 4) for v in q])
            break
        failed.setdefault(label, []).append(f"{contacts[0].first} touches {contacts[0].second}")
    for label, hits in failed.items():
        reasons.append(f"home: not {label}: {hits[0]}" + (f" ({len(hits)} tried)" if len(hits) > 1 else ""))
    if free is not None:
        reasons.append(f"home: {free[0]}, free of self-collision")
        return free[1]
    reasons.append("home: every candidate is in self-collision: the middle of the ranges; set home by hand")
    return middle


def draft_spec(
    urdf: Path,
    *,
    name: str | None = None,
    base: str | None = None,
    tip: str | None = None,
    opening: float = 0.08,
    out_dir: Path | None = None,
) -> Draft:
    """Draft a spec for the arm in ``urdf``: base, tip, arm and locked joints, home, TCP and gripper.

    ``opening`` [m] is the jaw opening wanted at the TCP when a revolute jaw has to be locked at some
    angle; prismatic fingers are locked fully open. Raises ``RobotSpecError`` when no arm is found.
    """
    links, joints = _parse_urdf(urdf)
    tree = _Tree(links, joints)
    reasons: list[str] = []
    base = base if base is not None else _draft_base(tree, reasons)
    if base not in tree.children:
        raise RobotSpecError(urdf, f"base frame {base!r} is not a link of the URDF")
    if tip is not None:
        arm = [j for j in tree.path(base, tip) if j.movable]
        hand, grippers = tip, tree.movable_below(tip)
    else:
        arm, hand, grippers = _walk_arm(tree, base, reasons)
    if not arm:
        raise RobotSpecError(urdf, f"no movable joint below {base!r}: not an arm")
    reasons.append(f"joints: {len(arm)} movable joints from {base!r} to {hand!r}")
    tip_frame = _draft_tip(tree, hand if (grippers or tip is not None) else _flange(tree, hand), reasons)
    reasons.append(
        f"tip_frame {tip_frame!r}" + (" (no gripper found: TCP at the flange)" if not grippers else "")
    )
    locked, revolute_jaws = _lock_fingers_open(grippers, reasons)

    srdf = _find_srdf(urdf)
    homes = _srdf_homes(srdf, [j.name for j in arm])
    robot_name = name or re.sub(r"[^a-z0-9_]", "_", urdf.stem.lower()).strip("_") or "my_arm"
    if not re.match(r"^[a-z]", robot_name):
        robot_name = "arm_" + robot_name
    base_spec = RobotSpec(
        name=robot_name,
        description=f"drafted by gmmgrasp new-robot from {urdf.name}",
        urdf=_spec_ref(urdf, out_dir),
        srdf=_spec_ref(srdf, out_dir) if srdf is not None else None,
        base_frame=base,
        tip_frame=tip_frame,
        joints=[j.name for j in arm],
        locked_joints=locked,
    )
    if srdf is not None:
        reasons.append(f"srdf {srdf.name}: its disabled collision pairs and group states")

    for j in revolute_jaws:
        angle, gap = _open_revolute_jaw(urdf, base_spec, j, opening)
        locked[j.name] = angle
        reasons.append(
            f"{j.name}: revolute jaw locked at {angle:.3f} rad, where the jaws are {gap * 1000:.0f} mm apart "
            f"at the TCP (asked for {opening * 1000:.0f} mm, --opening)"
        )
    spec = base_spec.model_copy(update={"locked_joints": dict(locked)})
    robot = _build(spec, urdf)
    spec = spec.model_copy(update={"home": _free_home(robot, homes, reasons)})
    robot = _build(spec, urdf)
    hand_points = hand_points_in(robot, robot.spec.tip_frame)
    finger_points = {j.child: hand_points_in(robot, robot.spec.tip_frame, links={j.child}) for j in grippers}
    tcp = infer_tcp(hand_points, finger_points, grippers, robot, reasons)
    if tcp is not None:
        spec = RobotSpec.model_validate({**spec.model_dump(), **tcp})
        spec = _depth_within_palm(spec, hand_points, reasons)
    return Draft(spec, reasons)


def _depth_within_palm(spec: RobotSpec, hand: FloatArray, reasons: list[str]) -> RobotSpec:
    """``finger_depth`` no deeper than the palm as ``check`` measures it in the TCP frame (jaws that
    close in a V, like Talos's, leave the hand between them sooner than the slab at the TCP shows).
    ``hand``: the hand's points in the tip frame, moved here into the spec's TCP frame."""
    from gmmgrasp.se3 import quaternions_xyzw_to_matrices

    R = quaternions_xyzw_to_matrices(np.asarray([spec.tcp.orientation], dtype=np.float64))[0]
    palm = palm_behind_tcp((hand - np.asarray(spec.tcp.position)) @ R)
    if palm is None or spec.gripper.finger_depth <= palm:
        return spec
    depth = max(round(palm, 3), 0.005)
    reasons.append(
        f"gripper: finger_depth {spec.gripper.finger_depth} -> {depth} m: the hand lies between the jaws "
        f"{palm * 1000:.0f} mm behind the TCP"
    )
    return spec.model_copy(update={"gripper": spec.gripper.model_copy(update={"finger_depth": depth})})


def _draft_base(tree: _Tree, reasons: list[str]) -> str:
    """From the URDF root down fixed joints to the link the first movable joint hangs from."""
    link = tree.root
    while True:
        kids = tree.children.get(link, [])
        if len(kids) != 1 or kids[0].movable:
            break
        link = kids[0].child
    reasons.append(f"base_frame {link!r}: the link the first arm joint hangs from (URDF root {tree.root!r})")
    return link


def _draft_tip(tree: _Tree, tip_frame: str, reasons: list[str]) -> str:
    """``tip_frame``, or up fixed joints to a link whose name no joint shares (pinocchio frames)."""
    while tip_frame in tree.ambiguous and tip_frame in tree.parent_joint:
        up = tree.parent_joint[tip_frame]
        if up.movable:
            break
        reasons.append(
            f"tip {tip_frame!r} is also a joint's name (ambiguous in pinocchio): using {up.parent!r}"
        )
        tip_frame = up.parent
    return tip_frame


def _lock_fingers_open(grippers: list[_Joint], reasons: list[str]) -> tuple[dict[str, float], list[_Joint]]:
    """Prismatic and mimic fingers locked fully open; the revolute jaws, whose angle needs the model."""
    locked: dict[str, float] = {}
    revolute_jaws = []
    for j in grippers:
        if j.mimic:
            continue
        if j.type == "prismatic":
            locked[j.name] = j.upper if abs(j.upper) >= abs(j.lower) else j.lower
            reasons.append(f"{j.name}: prismatic finger locked open at {locked[j.name]:g} m")
        else:
            revolute_jaws.append(j)
    for j in grippers:
        if j.mimic:  # a mimic finger follows its leader in the real robot; lock it open like one
            locked[j.name] = j.upper if abs(j.upper) >= abs(j.lower) else j.lower
    return locked, revolute_jaws


def _build(spec: RobotSpec, urdf: Path) -> Robot:
    # build_robot resolves relative URDF paths against the spec's folder: give it the real one
    if spec.urdf.startswith("example-robot-data:") or Path(spec.urdf).is_absolute():
        return build_robot(spec)
    return build_robot(spec.model_copy(update={"urdf": str(urdf.resolve()), "srdf": None}))


def _open_revolute_jaw(urdf: Path, spec: RobotSpec, j: _Joint, opening: float) -> tuple[float, float]:
    """The angle in the jaw's range whose opening at the TCP is closest to ``opening`` (21 angles).

    The hand is loaded once; the jaw's points are turned about the joint axis for each angle."""
    lo, hi = (j.lower, j.upper) if j.lower < j.upper else (-math.pi / 2, math.pi / 2)
    ref = float(np.clip(0.0, lo, hi))
    trial = spec.model_copy(update={"locked_joints": {**spec.locked_joints, j.name: ref}})
    robot = _build(trial, urdf)
    jaw = hand_points_in(robot, trial.tip_frame, links={j.child})
    hand = hand_points_in(robot, trial.tip_frame)
    static = hand[~np.isin(hand, jaw).all(axis=1)] if jaw.size else hand
    tip = robot.model.frames[robot.frame_id(trial.tip_frame)]
    child = robot.model.frames[robot.frame_id(j.child)]
    T_tip_child = np.linalg.inv(np.asarray(tip.placement.homogeneous)) @ child.placement.homogeneous
    origin, axis = np.asarray(T_tip_child)[:3, 3], _joint_axis_in_tip(robot, j)
    from scipy.spatial.transform import Rotation

    best = (ref, -1.0, math.inf)
    for angle in np.linspace(lo, hi, 21):
        R = Rotation.from_rotvec(axis * (angle - ref)).as_matrix()
        turned = (jaw - origin) @ R.T + origin
        frame = _tcp_frame(np.concatenate([static, turned]), {j.child: turned}, [j], robot)
        if frame is not None and abs(frame[3] - opening) < best[2]:
            best = (float(angle), frame[3], abs(frame[3] - opening))
    return best[0], max(best[1], 0.0)


def _surface_points(geometry: object) -> FloatArray:
    """Points on a coal collision geometry, in its own frame (vertices of meshes, sampled primitives)."""
    import coal

    from gmmgrasp.collision.robot_geometry import mesh_arrays

    g = geometry
    u = np.linspace(-1.0, 1.0, 9)
    if isinstance(g, coal.Box):
        h = np.asarray(g.halfSide, dtype=np.float64)
        a, b = np.meshgrid(u, u)
        faces = []
        for axis in range(3):
            for side in (-1.0, 1.0):
                p = np.zeros((a.size, 3))
                others = [k for k in range(3) if k != axis]
                p[:, axis] = side
                p[:, others[0]], p[:, others[1]] = a.ravel(), b.ravel()
                faces.append(p)
        return np.concatenate(faces) * h
    if isinstance(g, coal.Sphere | coal.Cylinder | coal.Capsule):
        r = float(g.radius)
        half = float(getattr(g, "halfLength", 0.0))
        t = np.linspace(0.0, 2.0 * np.pi, 24, endpoint=False)
        rings = [np.c_[r * np.cos(t), r * np.sin(t), np.full(t.size, z)] for z in half * u]
        caps = [
            np.c_[s * r * np.cos(t), s * r * np.sin(t), np.full(t.size, z)]
            for s in u[4:]
            for z in (-half, half)
        ]
        return np.concatenate(rings + caps)
    if hasattr(g, "vertices"):
        # vertices alone leave big flat faces empty (a palm plate has its vertices at the corners):
        # add points spread over the triangles, area-weighted, from a fixed seed
        v, tris = mesh_arrays(g)
        if tris.size == 0:
            return v
        a, b, c = v[tris[:, 0]], v[tris[:, 1]], v[tris[:, 2]]
        area = 0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1)
        if area.sum() <= 0:
            return v
        rng = np.random.default_rng(0)
        k = rng.choice(len(tris), size=4000, p=area / area.sum())
        r1, r2 = rng.random((2, 4000, 1))
        s1 = np.sqrt(r1)
        on = (1 - s1) * a[k] + s1 * (1 - r2) * b[k] + s1 * r2 * c[k]
        return np.concatenate([v, on])
    if hasattr(g, "points"):
        return np.asarray(g.points(), dtype=np.float64)
    return np.zeros((0, 3))


def _jaw_links(robot: Robot) -> set[str]:
    """The links that the locked gripper joints below the tip move (each jaw and what hangs off it)."""
    tree = _Tree(*_parse_urdf(robot.urdf_path))
    out: set[str] = set()
    todo = [j.child for j in tree.movable_below(robot.spec.tip_frame) if j.name not in robot.spec.joints]
    while todo:
        link = todo.pop()
        out.add(link)
        todo.extend(k.child for k in tree.children.get(link, []))
    return out


def hand_points_in(robot: Robot, frame: str, links: set[str] | None = None) -> FloatArray:
    """Points on the hand's collision geometry (or only ``links``'), in ``frame`` (a URDF frame on the
    hand's joint, or the TCP frame ``gmmgrasp_tcp``).

    The hand is the geometry on the last arm joint less the link that joint moves directly; when that
    leaves only the locked jaws (the SO-101's fixed jaw is part of its wrist link), the wrist link's
    geometry is the hand's fixed side and is included."""
    from gmmgrasp.collision.robot_geometry import robot_geometry

    geo = robot_geometry(robot)
    fid = robot.frame_id(frame) if frame != "gmmgrasp_tcp" else robot.tcp_frame_id
    f = robot.model.frames[fid]
    T_frame_joint = np.linalg.inv(np.asarray(f.placement.homogeneous))
    objs = list(geo.geometry_model.geometryObjects)
    on_joint = [i for i in range(geo.n) if objs[i].parentJoint == f.parentJoint]
    hand = {i for i in on_joint if geo.hand[i]}
    if links is None and hand and {geo.link_names[i] for i in hand} <= _jaw_links(robot):
        hand = set(on_joint)
    out = []
    for i in on_joint:
        if links is not None and geo.link_names[i] not in links:
            continue
        if links is None and i not in hand:
            continue
        T = T_frame_joint @ np.asarray(objs[i].placement.homogeneous)
        p = _surface_points(objs[i].geometry)
        out.append(p @ T[:3, :3].T + T[:3, 3])
    return np.concatenate(out) if out else np.zeros((0, 3))


def _snap(v: FloatArray) -> FloatArray:
    """``v`` normalised, and snapped onto the nearest frame axis when within 20 degrees of it."""
    v = v / np.linalg.norm(v)
    k = int(np.argmax(np.abs(v)))
    if abs(v[k]) >= math.cos(math.radians(20.0)):
        out = np.zeros(3)
        out[k] = math.copysign(1.0, v[k])
        return out
    return v


def _largest_gap(values: FloatArray) -> tuple[float, float]:
    """The widest empty interval between sorted ``values``: (low end, high end)."""
    s = np.sort(values)
    if s.size < 2:
        return (0.0, 0.0)
    k = int(np.argmax(np.diff(s)))
    return float(s[k]), float(s[k + 1])


def _tcp_frame(
    hand: FloatArray, fingers: dict[str, FloatArray], grippers: list[_Joint], robot: Robot
) -> tuple[FloatArray, FloatArray, FloatArray, float, float] | None:
    """(approach z, closing y, TCP position, jaw opening at the TCP, depth to the palm), tip frame."""
    moving = [p for p in fingers.values() if p.size]
    if hand.size == 0 or not moving:
        return None
    all_fingers = np.concatenate(moving)
    z = _snap(all_fingers.mean(axis=0))  # the fingers stick out of the palm along the approach
    if len(moving) == 1 and grippers[0].type in ("revolute", "continuous") and abs(np.max(np.abs(z))) < 1.0:
        z = _furthest_across(hand, _joint_axis_in_tip(robot, grippers[0]))
    if len(moving) >= 2:
        d = moving[1].mean(axis=0) - moving[0].mean(axis=0)
    else:
        j = grippers[0]
        axis = np.asarray(j.axis, dtype=np.float64)
        if j.type == "revolute" or j.type == "continuous":
            axis = _joint_axis_in_tip(robot, j)
            d = np.cross(z, axis)
        else:
            d = _joint_axis_in_tip(robot, j)
    d = d - (d @ z) * z
    k = int(np.argmax(np.abs(d)))
    y = _snap(d if d[k] > 0 else -d)  # the closing line has no sign: point y along a + axis
    y = y - (y @ z) * z
    y /= np.linalg.norm(y)
    x = np.cross(y, z)
    # the TCP's depth: TIP_SETBACK behind the shorter jaw's tip (both jaws reach that far)
    reach = min(float(np.max(p @ z)) for p in (moving if len(moving) >= 2 else [*moving, hand]))
    palm = float(np.min(all_fingers @ z))
    depth = reach - min(TIP_SETBACK, 0.25 * max(reach - palm, 0.0))
    slab = hand[np.abs(hand @ z - depth) <= SLAB]
    if slab.shape[0] < 2:
        return None
    lo, hi = _largest_gap(slab @ y)
    centre_x = float(np.mean([np.min(slab @ x), np.max(slab @ x)]))
    position = depth * z + 0.5 * (lo + hi) * y + centre_x * x
    between = hand[np.abs(hand @ y - 0.5 * (lo + hi)) < 0.5 * (hi - lo) - 1e-4]
    behind = between[(between @ z) < depth - 1e-4]
    palm_depth = depth - float(np.max(behind @ z)) if behind.size else reach - palm
    return np.c_[x, y, z], y, position, hi - lo, palm_depth


def _furthest_across(hand: FloatArray, axis: FloatArray) -> FloatArray:
    """The direction across a revolute jaw's ``axis`` along which the hand reaches furthest, snapped.

    One jaw swinging beside a fixed one (SO-101): the jaw's own centre lies off to its side, so the mean
    of its points is no approach; both jaws' tips are furthest out along it, and it is across the axis
    the jaw turns about."""
    a = axis / np.linalg.norm(axis)
    u = np.cross(a, [1.0, 0.0, 0.0] if abs(a[0]) < 0.9 else [0.0, 1.0, 0.0])
    u /= np.linalg.norm(u)
    v = np.cross(a, u)
    t = np.linspace(0.0, 2.0 * np.pi, 360, endpoint=False)
    dirs = np.outer(np.cos(t), u) + np.outer(np.sin(t), v)
    reach = (hand @ dirs.T).max(axis=0)
    return _snap(dirs[int(np.argmax(reach))])


def _joint_axis_in_tip(robot: Robot, j: _Joint) -> FloatArray:
    """A locked joint's axis in the tip frame (the joint is gone from the reduced model: use its child
    link's frame, whose orientation is the joint's)."""
    tip = robot.model.frames[robot.frame_id(robot.spec.tip_frame)]
    child = robot.model.frames[robot.frame_id(j.child)] if robot.model.existFrame(j.child) else tip
    R = np.asarray(tip.placement.rotation).T @ np.asarray(child.placement.rotation)
    return R @ np.asarray(j.axis, dtype=np.float64)


def infer_tcp(
    hand: FloatArray,
    fingers: dict[str, FloatArray],
    grippers: list[_Joint],
    robot: Robot,
    reasons: list[str],
) -> dict[str, object] | None:
    """The ``tcp`` and ``gripper`` spec values from the hand geometry (None: keep the tip frame)."""
    frame = _tcp_frame(hand, fingers, grippers, robot)
    if frame is None:
        reasons.append(
            "tcp: no finger geometry found: TCP = tip frame; set [tcp] so z points out of the tool"
        )
        return None
    R, _, position, opening, palm_depth = frame
    from scipy.spatial.transform import Rotation

    quat = Rotation.from_matrix(R).as_quat()  # (x, y, z, w)
    names = ["x", "y", "z"]
    z_axis, y_axis = R[:, 2], R[:, 1]

    def axis_name(v: FloatArray) -> str:
        k = int(np.argmax(np.abs(v)))
        return ("+" if v[k] > 0 else "-") + names[k] if abs(v[k]) > 0.999 else str(np.round(v, 3).tolist())

    reasons.append(
        f"tcp: approach z = tip {axis_name(z_axis)} (the fingers stick out that way), closing y = tip "
        f"{axis_name(y_axis)}, origin {TIP_SETBACK * 1000:.0f} mm behind the jaw tips, between the jaws: "
        f"{np.round(position, 4).tolist()} m"
    )
    finger_depth = max(round(palm_depth, 3), 0.005)
    max_opening = max(round(opening, 3), 0.005)
    reasons.append(
        f"gripper: max_opening {max_opening} m (jaw gap at the TCP), "
        f"finger_depth {finger_depth} m (TCP to palm)"
    )
    return {
        "tcp": {
            "position": [round(float(v), 4) for v in position],
            "orientation": [round(float(v), 6) for v in quat],
        },
        "gripper": {"max_opening": max_opening, "finger_depth": finger_depth},
    }


def _toml_value(v: object) -> str:
    if isinstance(v, str):
        return '"' + v.replace("\\", "\\\\").replace('"', '\\"') + '"'
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return repr(round(v, 6))
    if isinstance(v, int):
        return str(v)
    if isinstance(v, list):
        return "[" + ", ".join(_toml_value(x) for x in v) + "]"
    if isinstance(v, dict):
        return "{ " + ", ".join(f"{k} = {_toml_value(x)}" for k, x in v.items()) + " }"
    raise TypeError(type(v))


def spec_toml(spec: RobotSpec, reasons: list[str] | None = None) -> str:
    """The spec as a TOML file, with the drafting reasons as comments."""
    data = spec.model_dump(mode="json", exclude_none=True)
    tcp, gripper = data.pop("tcp"), data.pop("gripper")
    data.pop("mobile_base", None)
    lines = ["# Robot spec drafted by `gmmgrasp new-robot`; check it with `gmmgrasp check <this file>`."]
    lines += [f"# {r}" for r in reasons or []]
    lines.append("")
    for key in (
        "name",
        "description",
        "urdf",
        "srdf",
        "base_frame",
        "tip_frame",
        "joints",
        "locked_joints",
        "home",
    ):
        if key in data and data[key] not in ({}, None):
            lines.append(f"{key} = {_toml_value(data[key])}")
    lines += [
        "",
        "[tcp]  # in the tip frame: z = approach (palm to object), y = closing, origin between the tips",
        f"position = {_toml_value(tcp['position'])}  # [m]",
        f"orientation = {_toml_value(tcp['orientation'])}  # quaternion (x, y, z, w)",
        "",
        "[gripper]  # used at query time by the grasp templates (not in the model hash: no rebuild)",
        f"max_opening = {_toml_value(gripper['max_opening'])}  # [m], jaw gap along TCP y",
        f"finger_depth = {_toml_value(gripper['finger_depth'])}  # [m], from the TCP back to the palm",
        "",
    ]
    return "\n".join(lines)


# ---------------------------------------------------------------------------------------------- check


@dataclass(frozen=True)
class Problem:
    """One finding of ``check_spec``: ``error`` fails the check, ``warning`` does not."""

    level: str
    message: str

    def __str__(self) -> str:
        return f"{self.level}: {self.message}"


def check_spec(ref: str | Path) -> tuple[Robot | None, list[Problem]]:
    """Validate a spec (a name or a file): it loads (unique frames, joints, limits, home in limits),
    velocity limits, home free of self-collision, IK at home, and the TCP against the hand geometry."""
    from gmmgrasp.robots.model import load_robot

    try:
        robot = load_robot(ref)
    except GmmGraspError as exc:
        return None, [Problem("error", str(exc))]
    problems: list[Problem] = []
    spec = robot.spec
    if robot.spec_path is not None and robot.spec_path.stem != spec.name:
        problems.append(
            Problem(
                "warning",
                f"file {robot.spec_path.name} holds robot {spec.name!r}: the lookup by name "
                f"uses the file name, so name them alike",
            )
        )
    if len(spec.joints) < 6:
        problems.append(
            Problem(
                "warning",
                f"{len(spec.joints)} arm joints: the TCP reaches a {len(spec.joints)}-dimensional set of "
                "poses, so a grasp at a given position and orientation is almost never reachable (tables, "
                "IK and the grasp templates need 6 or more)",
            )
        )
    velocity = np.asarray(robot.model.velocityLimit)
    for name, v in zip(robot.joint_names, velocity, strict=True):
        if not (math.isfinite(v) and v > 0):
            problems.append(Problem("warning", f"joint {name}: no velocity limit in the URDF (1.0 is used)"))
    try:
        from gmmgrasp.collision.checker import CollisionChecker

        checker = CollisionChecker(robot)
        contacts = checker.contacts(robot.home)
    except GmmGraspError as exc:
        problems.append(Problem("error", f"collision geometry: {exc}"))
        contacts = []
    for c in contacts:
        problems.append(
            Problem(
                "error",
                f"home is in self-collision: {c.first} touches {c.second} (change home, or "
                "disable the pair in the SRDF if they always touch)",
            )
        )
    from gmmgrasp.kinematics import kinematics_for

    kin = kinematics_for(robot)
    T = kin.fk(robot.home)
    ik = kin.ik(T)
    if not ik.success:
        problems.append(Problem("error", f"IK does not recover the home pose ({ik.position_error:.2e} m)"))
    problems += _check_tcp(robot)
    return robot, problems


def _check_tcp(robot: Robot) -> list[Problem]:
    spec = robot.spec
    tree = _Tree(*_parse_urdf(robot.urdf_path))
    jaws = [j for j in tree.movable_below(spec.tip_frame) if j.name not in spec.joints]
    if spec.tip_frame in tree.children and not jaws:
        return [
            Problem(
                "warning",
                f"no gripper joint below {spec.tip_frame!r} (a tool flange): the TCP is not "
                "checked against fingers; the grasp templates assume z = approach, y = closing",
            )
        ]
    pts = hand_points_in(robot, "gmmgrasp_tcp")
    if pts.size == 0:
        return [
            Problem(
                "warning",
                "no hand geometry on the tip's link: the TCP cannot be checked; the grasp "
                "templates assume z = approach, y = closing, origin between the fingertips",
            )
        ]
    out: list[Problem] = []
    centroid = pts.mean(axis=0)
    if centroid[2] > 0.0:
        out.append(
            Problem(
                "error",
                f"the hand lies in front of the TCP (its centre at z = {centroid[2]:+.3f} m in "
                "the TCP frame): z must point from the palm towards the object",
            )
        )
    slab = pts[np.abs(pts[:, 2]) <= SLAB]
    if slab.shape[0] == 0:
        out.append(
            Problem(
                "error",
                "no finger geometry within 6 mm of the TCP along z: the TCP is past the "
                "fingertips or inside the palm (move it along z to between the fingertips)",
            )
        )
        return out
    near = slab[np.abs(slab[:, 0]) < 0.02]  # the jaws' faces in line with the TCP along y
    if near.size == 0:
        x_off = float(np.mean(np.abs(slab[:, 0])))
        out.append(
            Problem(
                "error",
                f"no jaw beside the TCP along y (the hand is {x_off * 1000:.0f} mm off along x): y is not "
                "the closing direction (turn the TCP about z)",
            )
        )
        return out
    return out + _check_jaws(spec, pts, near)


def palm_behind_tcp(pts: FloatArray) -> float | None:
    """How far behind the TCP the hand first lies between the jaws (``pts``: the hand's points in the
    TCP frame), within 2 cm of it along x: the deepest an object may enter. None: no jaws beside it."""
    near = pts[(np.abs(pts[:, 2]) <= SLAB) & (np.abs(pts[:, 0]) < 0.02)]
    left, right = near[near[:, 1] > 0], near[near[:, 1] < 0]
    if left.size == 0 or right.size == 0:
        return None
    lo, hi = float(np.max(right[:, 1])), float(np.min(left[:, 1]))
    centre, half = 0.5 * (lo + hi), 0.5 * (hi - lo)  # the gap's middle: a few mm off the TCP at most
    between = pts[(np.abs(pts[:, 1] - centre) < half - 1e-4) & (np.abs(pts[:, 0]) < 0.02) & (pts[:, 2] < 0)]
    return -float(np.max(between[:, 2])) if between.size else None


def _check_jaws(spec: RobotSpec, pts: FloatArray, near: FloatArray) -> list[Problem]:
    """The jaws on both sides of the TCP along y, and ``max_opening`` / ``finger_depth`` against them
    (``pts``: the hand's points in the TCP frame; ``near``: those in line with the TCP along y)."""
    out: list[Problem] = []
    left, right = near[near[:, 1] > 0], near[near[:, 1] < 0]
    if left.size == 0 or right.size == 0:
        side = "+y" if left.size == 0 else "-y"
        out.append(
            Problem(
                "error",
                f"no jaw on the {side} side of the TCP: y is not the closing direction or the TCP is not "
                "between the jaws (turn the TCP about z, or move it along y)",
            )
        )
        return out
    inside = near[np.abs(near[:, 1]) < 0.002]
    if inside.size:
        out.append(Problem("error", "the TCP is inside the hand geometry (points within 2 mm of it along y)"))
    gap = float(np.min(left[:, 1]) - np.max(right[:, 1])) if not inside.size else 0.0
    if not inside.size and abs(np.min(left[:, 1]) + np.max(right[:, 1])) > 0.25 * gap:
        out.append(
            Problem(
                "warning",
                f"the TCP is {0.5 * (np.min(left[:, 1]) + np.max(right[:, 1])) * 1000:+.0f} mm "
                "off the middle of the jaws along y",
            )
        )
    if spec.gripper.max_opening > gap + 0.005:
        out.append(
            Problem(
                "error",
                f"gripper.max_opening {spec.gripper.max_opening} m is wider than the jaw gap at "
                f"the TCP ({gap:.3f} m): the templates would offer grasps the jaws cannot take",
            )
        )
    palm = palm_behind_tcp(pts)
    if palm is not None and spec.gripper.finger_depth > palm + 0.005:
        out.append(
            Problem(
                "error",
                f"gripper.finger_depth {spec.gripper.finger_depth} m reaches past the palm "
                f"({palm:.3f} m behind the TCP)",
            )
        )
    return out


def write_draft(draft: Draft, out: Path) -> None:
    """Write the drafted spec atomically; the URDF path is re-based on ``out``'s folder."""
    out.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.NamedTemporaryFile("w", dir=out.parent, delete=False, suffix=".tmp") as f:
        f.write(draft.toml())
    Path(f.name).replace(out)


__all__ = ["Draft", "Problem", "check_spec", "draft_spec", "hand_points_in", "spec_toml", "write_draft"]
