"""A peer motion planner for the MBM motion benchmark: mplib (OMPL RRT-Connect + FCL), side by side.

Issue 12: compare our joint-space planner with a peer run in the same bench, on the same problems and
the same collision rule. The peer is mplib 0.2.1 (ManiSkill's planner, PyPI). mplib needs numpy < 2,
the main venv is pinned to numpy 2 (``constraints.txt``), so mplib lives in its own venv
``.venv-peer`` (``bash bench/peers/setup_peer.sh``, pins in ``bench/requirements-peer.txt``) and runs
in **one persistent subprocess** (``_mplib_worker.py``) that talks JSON lines over stdin/stdout: its
start-up (URDF, meshes, SRDF) is paid once for all problems.

    from peers.mplib_peer import PeerProblem, solve            # bench/ on sys.path, as for bench/mbm.py
    res = solve(PeerProblem.panda(start, goal, obstacles, held=target), time_limit=2.0, seed=1)
    res.success, res.waypoints (K, 7), res.planning_time [s], res.status

**The same rule as ours** (``gmmgrasp.collision``, padding 0):

* robot geometry: the same URDF (example-robot-data's panda) and collision meshes (mplib loads them
  as BVH, not convex), fingers locked at the spec's values (0.04 m);
* self-collision: a generated SRDF disables every link pair that ``RobotGeometry.self_pairs`` does not
  check (same moving body, both static, URDF-adjacent, disabled by example-robot-data's SRDF). mplib
  otherwise checks all link pairs; after start-up the peer compares mplib's pair list with ours and
  refuses to run on any difference;
* robot vs scene: our checker tests only moving geometries against obstacles; ``panda_link0`` (static)
  is allowed to touch every obstacle in mplib's allowed collision matrix (ACM);
* held object: an obstacle named ``held``; the ACM allows it against the hand links
  (``RobotGeometry.hand_links``: panda_hand, panda_leftfinger, panda_rightfinger), every other link
  collides with it (ours: ``allow_hand_target_contact=True``);
* motion resolution: mplib does not expose OMPL's state validity checking resolution, which stays at
  OMPL's default of 1 % of the state space's extent. mplib's space is a compound of seven 1-D joint
  spaces (L1 metric), extent 33.5 for the Panda, so motions are checked every 0.335 (L1), up to
  0.335 rad in one joint, against our 0.02 rad. With ``PeerOptions.resolution = 0.02`` (default) the
  worker re-checks every returned path with mplib's own checker at most 0.02 rad apart per joint
  (our ``interpolate``'s states) and plans again, within the same time limit, when a path fails
  (``rejected_paths`` counts them); ``resolution=None`` is mplib as shipped;
* RRT range: ``range=0`` leaves OMPL's default, 0.2 x the space's extent, as ours does; but mplib's
  extent is L1 (6.7 for the Panda) and ours L2 (0.2 x 13.0 = 2.6 rad), so mplib's extension is about
  1.2x ours in L2 for a random direction (L1/L2 ~ 2.1 in 7-D). ``PeerOptions.range`` sets it (L1).
* known difference (not fixable from Python): mplib's FCL reports box-vs-cylinder contact up to
  ~0.5 mm before coal and python-fcl do (finger boxes against cans: 4 of 4200 near-goal states when
  the held can is an ordinary obstacle; none under the held rule, where the fingers may touch it).
  It is conservative: it can only make mplib fail or detour, never return a path that collides.

Times [s]: ``planning_time`` is the worker's wall clock of the planning loop: RRT-Connect
(``OMPLPlanner.plan(simplify=False)``, bounded by the time left), OMPL's ``simplifyMax`` on the path
(``OMPLPlanner.simplify_path``, exactly what ``plan(simplify=True)`` runs; it has no time bound, so a
solved problem may end past the limit), the dense re-check and any re-plans; ``rrt_time``,
``simplify_time``, ``check_time`` split it, ``planner_time`` = rrt + simplify. Scene loading, JSON
and the pipe are outside it (``wall_time`` has them). mplib's TOPP time parameterisation is not run
(``plan_qpos`` would). Seeds: ``mplib.set_global_seed(seed + 1)`` per call (std::srand, FCL);
OMPL takes only the worker's first seed, so runs are reproducible as a sequence of calls.

Robustness: a worker error, crash or hang (no answer by ``time_limit + reply_slack``) is a failed
``PeerResult`` with the message (``status`` ``peer_error`` / ``peer_crashed`` / ``peer_timeout`` /
``peer_unavailable``); a crashed or hung worker is killed and restarted on the next call.

Smoke run: ``python bench/peers/mplib_peer.py --quick`` (problems 1-3 of each scenario): success,
planning time p50/p95, and how many peer paths collide under OUR checker (``FclCollisionChecker``,
python-fcl, at 0.005 rad, hand-held contact allowed), plus an agreement check of the two rules on
random states.
"""

from __future__ import annotations

import argparse
import atexit
import collections
import hashlib
import itertools
import json
import os
import re
import selectors
import subprocess
import sys
import tempfile
import threading
import time
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import numpy.typing as npt

from gmmgrasp.collision import Box, Cylinder, Mesh, Obstacle, Scene, Sphere, interpolate, robot_geometry
from gmmgrasp.collision.fcl_checker import FclCollisionChecker
from gmmgrasp.robots import Robot, load_robot

FloatArray = npt.NDArray[np.float64]

BENCH = Path(__file__).resolve().parent.parent
ROOT = BENCH.parent
WORKER = Path(__file__).resolve().parent / "_mplib_worker.py"
DEFAULT_PYTHON = ROOT / ".venv-peer" / "bin" / "python"
HELD_NAME = "held"


# ----------------------------------------------------------------------------------------- values


@dataclass(frozen=True, eq=False)
class PeerProblem:
    """One motion problem for the peer, in the robot base frame (``panda_link0``).

    ``urdf``: the robot's URDF (``load_robot("panda").urdf_path``); ``start``/``goal``: the 7 arm joints
    [rad] (fingers stay at the robot spec's locked values); ``obstacles``: our ``Box``/``Cylinder``/
    ``Sphere``/``Mesh`` with ``T_base_obj`` poses; ``held``: an object the hand links may touch (other
    links may not), or ``None``; ``robot``: the spec name whose geometry rules are copied; ``name``: an
    id for messages.
    """

    urdf: Path
    start: FloatArray
    goal: FloatArray
    obstacles: tuple[Obstacle, ...] = ()
    held: Obstacle | None = None
    robot: str = "panda"
    name: str = ""

    def __post_init__(self) -> None:
        for attr in ("start", "goal"):
            q = np.array(getattr(self, attr), dtype=np.float64).reshape(-1)
            q.setflags(write=False)
            object.__setattr__(self, attr, q)
        object.__setattr__(self, "urdf", Path(self.urdf))
        object.__setattr__(self, "obstacles", tuple(self.obstacles))

    @classmethod
    def panda(
        cls,
        start: FloatArray,
        goal: FloatArray,
        obstacles: tuple[Obstacle, ...] | list[Obstacle] = (),
        held: Obstacle | None = None,
        name: str = "",
    ) -> PeerProblem:
        """A Panda problem (URDF from ``load_robot("panda")``)."""
        return cls(load_robot("panda").urdf_path, start, goal, tuple(obstacles), held, "panda", name)


@dataclass(frozen=True, eq=False)
class PeerResult:
    """The peer's answer. ``waypoints`` ``(K, 7)`` from start to goal (``(0, 7)`` on failure).

    ``status``: ``exact``; ``timeout`` (no path in time); ``timeout_after_rejected`` (every path found
    failed the dense re-check); ``invalid_start`` / ``invalid_goal`` (in collision under mplib's
    checker); ``peer_error`` / ``peer_crashed`` / ``peer_timeout`` / ``peer_unavailable`` (see the
    module docstring; ``message`` says why). Times in [s].
    """

    success: bool
    waypoints: FloatArray
    planning_time: float
    status: str
    message: str = ""
    planner_time: float = float("nan")
    plan_calls: int = 0
    rejected_paths: int = 0
    rrt_time: float = float("nan")
    simplify_time: float = float("nan")
    check_time: float = float("nan")
    wall_time: float = float("nan")


@dataclass(frozen=True)
class PeerOptions:
    """How the peer plans. ``range`` 0: OMPL's default; ``resolution`` [rad]: dense re-check, or None."""

    range: float = 0.0
    resolution: float | None = 0.02
    simplify: bool = True
    python: Path = field(default_factory=lambda: Path(os.environ.get("GMMGRASP_PEER_PYTHON", DEFAULT_PYTHON)))
    reply_slack: float = 30.0  # [s] past the time limit before a worker counts as hung
    startup_timeout: float = 120.0


def _failed(status: str, message: str, dof: int = 7, wall: float = float("nan")) -> PeerResult:
    return PeerResult(False, np.zeros((0, dof)), float("nan"), status, message, wall_time=wall)


# ------------------------------------------------------------------------------ robot description


@dataclass(frozen=True)
class RobotFiles:
    """What the worker is given for one robot: URDF without ``package://``, our SRDF, the rule's links."""

    urdf: Path
    srdf: Path
    move_group: str
    arm_joints: tuple[str, ...]
    fixed: dict[str, float]
    hand_links: tuple[str, ...]
    static_links: tuple[str, ...]
    allowed_pairs: frozenset[frozenset[str]]


def allowed_link_pairs(robot: Robot) -> frozenset[frozenset[str]]:
    """Link pairs our checker tests for self-collision (``RobotGeometry.self_pairs``, by link)."""
    geo = robot_geometry(robot)
    return frozenset(frozenset((geo.link_names[i], geo.link_names[j])) for i, j in geo.self_pairs)


def srdf_text(robot: Robot) -> str:
    """An SRDF that disables the link pairs ``RobotGeometry.self_pairs`` leaves out."""
    geo = robot_geometry(robot)
    links = list(dict.fromkeys(geo.link_names))
    allowed = allowed_link_pairs(robot)
    # Our rule is per link: all geometries of one link share its parent joint, so pairs of geometries
    # of two links are either all checked or all skipped.
    for i, j in itertools.combinations(range(geo.n), 2):
        same = frozenset((geo.link_names[i], geo.link_names[j]))
        if len(same) == 2 and ((i, j) in geo.self_pairs) != (same in allowed):
            raise RuntimeError(f"self-collision rule is not per link for {sorted(same)}")
    root = ET.Element("robot", {"name": robot.name})
    for a, b in itertools.combinations(links, 2):
        if frozenset((a, b)) not in allowed:
            ET.SubElement(
                root, "disable_collisions", {"link1": a, "link2": b, "reason": "gmmgrasp_self_pairs"}
            )
    ET.indent(root)
    return ET.tostring(root, encoding="unicode") + "\n"


def _resolve_packages(urdf_text: str, robot: Robot, out_dir: Path) -> str:
    """``package://`` URIs as paths relative to ``out_dir`` (mplib joins mesh paths to the URDF's folder)."""
    base = Path(robot.package_dir)
    roots = [base, base.parent, base.parent.parent]

    def repl(m: re.Match[str]) -> str:
        rel = m.group(1)
        for r in roots:
            p = r / rel
            if p.is_file():
                return os.path.relpath(p, out_dir)
        raise FileNotFoundError(f"{robot.urdf_path}: cannot resolve package://{rel}")

    return re.sub(r"package://([^\"'<>\s]+)", repl, urdf_text)


def robot_files(robot: Robot, cache_dir: Path | None = None) -> RobotFiles:
    """Write (once per model hash) the URDF copy and the SRDF the worker loads."""
    geo = robot_geometry(robot)
    srdf = srdf_text(robot)
    tag = hashlib.sha256((robot.model_hash + srdf).encode()).hexdigest()[:16]
    out = (cache_dir or Path(tempfile.gettempdir()) / "gmmgrasp-mplib-peer") / f"{robot.name}-{tag}"
    out.mkdir(parents=True, exist_ok=True)
    urdf_path, srdf_path = out / f"{robot.name}.urdf", out / f"{robot.name}.srdf"
    for path, text in (
        (urdf_path, _resolve_packages(Path(robot.urdf_path).read_text(), robot, out)),
        (srdf_path, srdf),
    ):
        if not path.is_file() or path.read_text() != text:
            tmp = path.with_suffix(path.suffix + f".{os.getpid()}.tmp")
            tmp.write_text(text)
            tmp.replace(path)
    return RobotFiles(
        urdf=urdf_path,
        srdf=srdf_path,
        move_group=robot.spec.tip_frame,
        arm_joints=tuple(robot.joint_names),
        fixed={k: float(v) for k, v in robot.spec.locked_joints.items()},
        hand_links=geo.hand_links,
        static_links=tuple(sorted({geo.link_names[i] for i in np.flatnonzero(~geo.moving)})),
        allowed_pairs=allowed_link_pairs(robot),
    )


def obstacle_json(ob: Obstacle) -> dict[str, Any]:
    """An obstacle as the worker reads it (sizes as in ``collision.scene``; ``pose`` (4, 4), base frame)."""
    pose = np.asarray(ob.T_base_obj, dtype=np.float64).tolist()
    if isinstance(ob, Box):
        return {"type": "box", "size": ob.size.tolist(), "pose": pose}
    if isinstance(ob, Sphere):
        return {"type": "sphere", "radius": float(ob.radius), "pose": pose}
    if isinstance(ob, Cylinder):
        return {"type": "cylinder", "radius": float(ob.radius), "length": float(ob.length), "pose": pose}
    if isinstance(ob, Mesh):
        return {"type": "mesh", "vertices": ob.vertices.tolist(), "faces": ob.faces.tolist(), "pose": pose}
    raise TypeError(f"unsupported obstacle {type(ob).__name__}")


# ------------------------------------------------------------------------------------- the worker


class PeerError(RuntimeError):
    def __init__(self, status: str, message: str) -> None:
        super().__init__(message)
        self.status = status


class MplibPeer:
    """One persistent mplib worker process (started on first use, restarted after a crash or hang)."""

    def __init__(self, robot: str = "panda", options: PeerOptions | None = None, seed: int = 0) -> None:
        self.robot_name = robot
        self.options = options or PeerOptions()
        self.seed = int(seed)
        self.robot: Robot | None = None
        self.files: RobotFiles | None = None
        self.info: dict[str, Any] = {}
        self._proc: subprocess.Popen[bytes] | None = None
        self._buf = b""
        self._stderr: collections.deque[str] = collections.deque(maxlen=40)
        self._lock = threading.Lock()
        self.restarts = 0

    # -- process
    def start(self) -> dict[str, Any]:
        """Start the worker (if not running) and load the robot; returns the worker's init reply."""
        if self._proc is not None and self._proc.poll() is None:
            return self.info
        if self.robot is None:
            self.robot = load_robot(self.robot_name)
            self.files = robot_files(self.robot)
        python = Path(self.options.python)
        if not python.exists():
            raise PeerError(
                "peer_unavailable", f"no peer venv python at {python} (run: bash bench/peers/setup_peer.sh)"
            )
        self._buf = b""
        self._stderr.clear()
        env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "VIRTUAL_ENV")}
        self._proc = subprocess.Popen(
            [str(python), "-u", str(WORKER)],
            stdin=subprocess.PIPE,
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            env=env,
            cwd=str(WORKER.parent),
        )
        threading.Thread(target=self._drain_stderr, args=(self._proc,), daemon=True).start()
        assert self.files is not None
        f = self.files
        reply = self._call(
            {
                "op": "init",
                "urdf": str(f.urdf),
                "srdf": str(f.srdf),
                "move_group": f.move_group,
                "arm_joints": list(f.arm_joints),
                "fixed": f.fixed,
                "seed": self.seed,
            },
            self.options.startup_timeout,
        )
        theirs = {frozenset(p) for p in reply["self_pairs"]}
        if theirs != set(f.allowed_pairs):
            extra = sorted(sorted(p) for p in theirs - f.allowed_pairs)
            missing = sorted(sorted(p) for p in f.allowed_pairs - theirs)
            self.close()
            raise PeerError(
                "peer_error",
                f"mplib's self-collision pairs differ from ours: extra {extra}, missing {missing}",
            )
        self.info = reply
        return reply

    def _drain_stderr(self, proc: subprocess.Popen[bytes]) -> None:
        assert proc.stderr is not None
        for raw in proc.stderr:
            line = raw.decode("utf-8", "replace").rstrip()
            if not line.strip():
                continue
            self._stderr.append(line)
            if os.environ.get("GMMGRASP_PEER_VERBOSE"):
                print(f"[mplib] {line}", file=sys.stderr)

    def _stderr_tail(self, n: int = 6) -> str:
        return " | ".join(list(self._stderr)[-n:])

    def _kill(self) -> None:
        proc, self._proc = self._proc, None
        if proc is None:
            return
        try:
            proc.kill()
            proc.wait(timeout=10)
        except (OSError, subprocess.TimeoutExpired):
            pass

    def close(self) -> None:
        """Ask the worker to quit; kill it if it does not."""
        proc = self._proc
        if proc is None:
            return
        try:
            if proc.poll() is None and proc.stdin is not None:
                proc.stdin.write(b'{"op": "quit"}\n')
                proc.stdin.flush()
                proc.wait(timeout=5)
        except (OSError, subprocess.TimeoutExpired, ValueError):
            pass
        self._kill()

    def __enter__(self) -> MplibPeer:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def _call(self, req: dict[str, Any], timeout: float) -> dict[str, Any]:
        proc = self._proc
        if proc is None or proc.poll() is not None or proc.stdin is None or proc.stdout is None:
            raise PeerError("peer_crashed", f"worker not running; stderr: {self._stderr_tail()}")
        try:
            proc.stdin.write((json.dumps(req) + "\n").encode())
            proc.stdin.flush()
        except (BrokenPipeError, OSError) as exc:
            self._kill()
            raise PeerError(
                "peer_crashed", f"worker pipe closed ({exc}); stderr: {self._stderr_tail()}"
            ) from exc
        deadline = time.monotonic() + timeout
        fd = proc.stdout.fileno()
        sel = selectors.DefaultSelector()
        sel.register(fd, selectors.EVENT_READ)
        try:
            while b"\n" not in self._buf:
                left = deadline - time.monotonic()
                if left <= 0:
                    self._kill()
                    raise PeerError("peer_timeout", f"no answer from the worker in {timeout:.1f} s (killed)")
                if not sel.select(timeout=left):
                    continue
                chunk = os.read(fd, 1 << 20)
                if not chunk:
                    code = proc.wait(timeout=10)
                    self._proc = None
                    raise PeerError(
                        "peer_crashed", f"worker exited with code {code}; stderr: {self._stderr_tail()}"
                    )
                self._buf += chunk
        finally:
            sel.close()
        line, _, self._buf = self._buf.partition(b"\n")
        reply = json.loads(line)
        if not reply.get("ok"):
            raise PeerError("peer_error", str(reply.get("error")))
        return reply

    # -- requests
    def _scene(self, problem: PeerProblem) -> dict[str, Any]:
        assert self.files is not None
        return {
            "obstacles": [obstacle_json(ob) for ob in problem.obstacles],
            "held": obstacle_json(problem.held) if problem.held is not None else None,
            "touch_links": list(self.files.hand_links),
            "static_links": list(self.files.static_links),
        }

    def solve(self, problem: PeerProblem, time_limit: float, seed: int) -> PeerResult:
        """Plan ``problem`` within ``time_limit`` [s]; never raises (a failure is a failed result)."""
        t0 = time.perf_counter()
        with self._lock:
            try:
                if self._proc is None or self._proc.poll() is not None:
                    if self._proc is not None or self.info:
                        self.restarts += 1
                    self._kill()
                    self.seed = int(seed)  # OMPL takes the seed of the worker's first call only
                    self.start()
                if problem.robot != self.robot_name:
                    raise PeerError(
                        "peer_error", f"peer runs {self.robot_name!r}, problem is {problem.robot!r}"
                    )
                if Path(problem.urdf).resolve() != Path(self.robot.urdf_path).resolve():  # type: ignore[union-attr]  # set in setup(), which runs before every call
                    raise PeerError("peer_error", f"problem URDF {problem.urdf} is not the robot's")
                dof = len(self.files.arm_joints)  # type: ignore[union-attr]  # set in setup(), which runs before every call
                for what, q in (("start", problem.start), ("goal", problem.goal)):
                    if q.shape != (dof,) or not np.all(np.isfinite(q)):
                        raise PeerError(
                            "peer_error", f"{what}: expected {dof} finite joint values, got {q.shape}"
                        )
                req = {
                    "op": "solve",
                    "seed": int(seed),
                    "start": problem.start.tolist(),
                    "goal": problem.goal.tolist(),
                    "time_limit": float(time_limit),
                    "range": float(self.options.range),
                    "resolution": self.options.resolution,
                    "simplify": bool(self.options.simplify),
                    **self._scene(problem),
                }
                r = self._call(req, float(time_limit) + self.options.reply_slack)
            except PeerError as exc:
                return _failed(exc.status, str(exc), len(problem.start), time.perf_counter() - t0)
            except Exception as exc:  # the bench goes on whatever the peer does
                return _failed(
                    "peer_error", f"{type(exc).__name__}: {exc}", len(problem.start), time.perf_counter() - t0
                )
        W = np.asarray(r["waypoints"], dtype=np.float64).reshape(-1, len(problem.start))
        msg = r.get("mplib_status", "")
        return PeerResult(
            success=bool(r["success"]),
            waypoints=W,
            planning_time=float(r["planning_time"]),
            status=str(r["status"]),
            message=f"mplib: {msg}" if msg else "",
            planner_time=float(r["planner_time"]),
            plan_calls=int(r["plan_calls"]),
            rejected_paths=int(r["rejected_paths"]),
            rrt_time=float(r.get("rrt_time", 0.0)),
            simplify_time=float(r.get("simplify_time", 0.0)),
            check_time=float(r.get("check_time", 0.0)),
            wall_time=time.perf_counter() - t0,
        )

    def in_collision(self, problem: PeerProblem, states: FloatArray) -> npt.NDArray[np.bool_]:
        """mplib's verdict on each row of ``states`` ``(N, 7)`` in ``problem``'s scene (raises PeerError)."""
        with self._lock:
            self.start()
            r = self._call(
                {"op": "check", "states": np.asarray(states).tolist(), **self._scene(problem)}, 300.0
            )
        return np.asarray(r["colliding"], dtype=bool)

    def contacts(self, problem: PeerProblem, states: FloatArray) -> list[list[tuple[str, str, str]]]:
        """mplib's colliding pairs ``(type, name1, name2)`` at each state (diagnostics; raises PeerError)."""
        with self._lock:
            self.start()
            r = self._call(
                {"op": "contacts", "states": np.asarray(states).tolist(), **self._scene(problem)}, 300.0
            )
        return [[tuple(c) for c in cs] for cs in r["contacts"]]


_DEFAULT: MplibPeer | None = None


def default_peer() -> MplibPeer:
    """The process-wide peer ``solve`` uses (closed at exit)."""
    global _DEFAULT
    if _DEFAULT is None:
        _DEFAULT = MplibPeer()
        atexit.register(_DEFAULT.close)
    return _DEFAULT


def solve(problem: PeerProblem, time_limit: float, seed: int) -> PeerResult:
    """Plan ``problem`` with mplib within ``time_limit`` [s] (see the module docstring). Never raises."""
    return default_peer().solve(problem, time_limit, seed)


# ---------------------------------------------------------------------------------- our validation


def our_checker(robot: Robot, problem: PeerProblem) -> FclCollisionChecker:
    """Our independent checker (python-fcl) for ``problem``: held object touchable by the hand only."""
    if problem.held is None:
        return FclCollisionChecker(robot, Scene(obstacles=problem.obstacles))
    return FclCollisionChecker(
        robot, Scene(obstacles=problem.obstacles), target=problem.held, allow_hand_target_contact=True
    )


def validate_path(
    robot: Robot,
    problem: PeerProblem,
    waypoints: FloatArray,
    step: float = 0.005,
    checker: FclCollisionChecker | None = None,
) -> tuple[bool, str]:
    """Whether a peer path is valid under OUR rule: ends, joint limits, every state ``step`` apart free."""
    W = np.asarray(waypoints, dtype=np.float64)
    if W.ndim != 2 or len(W) < 2 or W.shape[1] != len(problem.start):
        return False, f"bad waypoints shape {W.shape}"
    if not np.allclose(W[0], problem.start, atol=1e-6) or not np.allclose(W[-1], problem.goal, atol=1e-6):
        return False, "path does not start at start / end at goal"
    tol = 1e-9
    if np.any(robot.lower - tol > W) or np.any(robot.upper + tol < W):
        return False, "waypoint outside joint limits"
    chk = checker or our_checker(robot, problem)
    for k, (a, b) in enumerate(itertools.pairwise(W)):
        Q = interpolate(a, b, step)
        hit = np.flatnonzero(chk.in_collision_batch(Q))
        if hit.size:
            return False, f"segment {k}: state {int(hit[0])}/{len(Q) - 1} in collision"
    return True, ""


# ------------------------------------------------------------------------------------- smoke run


def _pct(values: list[float], q: float) -> float:
    return float(np.percentile(values, q)) if values else float("nan")


def main(argv: list[str] | None = None) -> int:
    if str(BENCH) not in sys.path:
        sys.path.insert(0, str(BENCH))
    from common import machine_info, print_table, write_json  # bench/common.py
    from gmmgrasp.registry import load_registry
    from mbm import DEFAULT_PROBLEMS, SCENARIOS, held_object, load_problems, parse_range

    ap = argparse.ArgumentParser(description="mplib peer on MBM motion problems (start -> goal joints)")
    ap.add_argument("--quick", action="store_true", help="problems 1-3 of each scenario")
    ap.add_argument("--problems", default=None, help="problem numbers, e.g. 1-10,17")
    ap.add_argument("--scenarios", nargs="+", default=list(SCENARIOS), choices=SCENARIOS)
    ap.add_argument("--problems-file", type=Path, default=DEFAULT_PROBLEMS)
    ap.add_argument("--time-limit", type=float, default=2.0, help="per problem [s]")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--raw", action="store_true", help="mplib as shipped: no dense re-check at 0.02 rad")
    ap.add_argument(
        "--range", type=float, default=0.0, help="RRT range (mplib's L1 metric); 0: OMPL's default"
    )
    ap.add_argument("--agree", type=int, default=200, help="random states per problem to compare the rules")
    ap.add_argument("--tables-dir", type=Path, default=ROOT / "tables")
    ap.add_argument("--json", type=Path, default=None, help="write the records here")
    ap.add_argument("--verbose", action="store_true")
    args = ap.parse_args(argv)
    if not args.problems_file.is_file():
        print(f"no MBM problems at {args.problems_file}", file=sys.stderr)
        return 2
    indices = parse_range(args.problems) or (set(range(1, 4)) if args.quick else None)
    loaded = load_registry(args.tables_dir, ["panda"]).get("panda")
    robot = load_robot("panda")
    problems = load_problems(args.problems_file, args.scenarios, indices)
    options = PeerOptions(range=args.range, resolution=None if args.raw else 0.02)
    rng = np.random.default_rng(args.seed)
    records: list[dict[str, Any]] = []
    agree: dict[str, Any] = {"states": 0, "disagree": 0, "examples": []}
    with MplibPeer("panda", options, seed=args.seed) as peer:
        try:
            info = peer.start()
        except PeerError as exc:
            print(f"peer unavailable: {exc}", file=sys.stderr)
            return 3
        print(
            f"mplib {info.get('mplib_version')} worker up in {info['setup_s']:.2f} s; "
            f"{len(info['self_pairs'])} self-collision link pairs (= ours); resolution "
            f"{'as shipped (OMPL 1% of extent)' if args.raw else '0.02 rad re-check'}"
        )
        for i, p in enumerate(problems):
            k = held_object(loaded, p)
            others = tuple(ob for j, ob in enumerate(p.obstacles) if j != k)
            prob = PeerProblem(robot.urdf_path, p.start, p.goal, others, p.obstacles[k], "panda", p.id)
            res = peer.solve(prob, args.time_limit, args.seed + i)
            chk = our_checker(robot, prob)
            valid, why = validate_path(robot, prob, res.waypoints, checker=chk) if res.success else (None, "")
            rec = {
                "id": p.id,
                "scenario": p.scenario,
                "success": res.success,
                "status": res.status,
                "message": res.message,
                "planning_time": res.planning_time,
                "planner_time": res.planner_time,
                "rrt_time": res.rrt_time,
                "simplify_time": res.simplify_time,
                "check_time": res.check_time,
                "wall_time": res.wall_time,
                "plan_calls": res.plan_calls,
                "rejected_paths": res.rejected_paths,
                "waypoints": len(res.waypoints),
                "valid": valid,
                "invalid_reason": why,
                "ours_start_free": not chk.in_collision(p.start),
                "ours_goal_free": not chk.in_collision(p.goal),
            }
            if args.agree:
                lo, hi = robot.lower, robot.upper
                Q = lo + rng.random((args.agree, len(lo))) * (hi - lo)
                # half uniform; a quarter near the start, a quarter near the goal (hand at the held object)
                n4 = args.agree // 4
                Q[:n4] = np.clip(p.start + rng.normal(0, 0.1, (n4, len(lo))), lo, hi)
                Q[n4 : 2 * n4] = np.clip(p.goal + rng.normal(0, 0.03, (n4, len(lo))), lo, hi)
                try:
                    theirs = peer.in_collision(prob, Q)
                    ours = chk.in_collision_batch(Q)
                    bad = np.flatnonzero(theirs != ours)
                    agree["states"] += len(Q)
                    agree["disagree"] += int(bad.size)
                    for b in bad[:2]:
                        agree["examples"].append(
                            {"id": p.id, "q": Q[b].tolist(), "mplib": bool(theirs[b]), "ours": bool(ours[b])}
                        )
                    rec["agree_states"], rec["agree_diff"] = len(Q), int(bad.size)
                except PeerError as exc:
                    rec["agree_error"] = str(exc)
            records.append(rec)
            if args.verbose:
                print(
                    f"{p.id}: {res.status} {res.planning_time * 1e3:.1f} ms"
                    f" (rrt {res.rrt_time * 1e3:.1f}, simplify {res.simplify_time * 1e3:.1f},"
                    f" check {res.check_time * 1e3:.1f}; {res.plan_calls} calls,"
                    f" {res.rejected_paths} rejected) valid={valid} {why} {res.message}"
                    f"{'' if 'agree_diff' not in rec else ' rule diff ' + str(rec['agree_diff'])}",
                    flush=True,
                )
    rows = []
    summary: dict[str, Any] = {}
    for s in [*args.scenarios, "overall"]:
        rs = [r for r in records if s == "overall" or r["scenario"] == s]
        if not rs:
            continue
        ok = [r for r in rs if r["success"]]
        times = [r["planning_time"] * 1e3 for r in rs if np.isfinite(r["planning_time"])]
        invalid = sum(1 for r in ok if not r["valid"])
        g = {
            "problems": len(rs),
            "peer_success": len(ok),
            "valid_under_our_rule": len(ok) - invalid,
            "invalid_paths": invalid,
            "plan_ms_p50": _pct(times, 50),
            "plan_ms_p95": _pct(times, 95),
            "search_ms_p50_solved": _pct([r["rrt_time"] * 1e3 for r in ok], 50),
            "simplify_ms_p50_solved": _pct([r["simplify_time"] * 1e3 for r in ok], 50),
            "solved_past_time_limit": sum(1 for r in ok if r["planning_time"] > args.time_limit),
            "rejected_paths": sum(r["rejected_paths"] for r in rs),
            "failures": dict(collections.Counter(r["status"] for r in rs if not r["success"])),
        }
        summary[s] = g
        rows.append(
            [
                s,
                f"{g['peer_success']}/{g['problems']}",
                f"{100 * g['peer_success'] / g['problems']:.1f} %",
                g["plan_ms_p50"],
                g["plan_ms_p95"],
                g["search_ms_p50_solved"],
                g["simplify_ms_p50_solved"],
                g["solved_past_time_limit"],
                g["invalid_paths"],
                g["rejected_paths"],
                ", ".join(f"{k} {v}" for k, v in sorted(g["failures"].items())),
            ]
        )
    mode = "mplib as shipped" if args.raw else "mplib + 0.02 rad re-check"
    print_table(
        [
            "scenario",
            "solved",
            "success",
            "p50 ms",
            "p95 ms",
            "search p50",
            "simplify p50",
            "past limit",
            "invalid (ours)",
            "rejected",
            "failures",
        ],
        rows,
        title=f"mplib peer, MBM start->goal joints ({mode}, time limit {args.time_limit:g} s)",
    )
    print(
        "p50/p95: planning_time of all problems; search/simplify p50: solved ones; past limit: solved"
        " after the time limit (simplifyMax is unbounded); invalid (ours): peer paths that collide under our"
        " FclCollisionChecker at 0.005 rad; rejected: paths the 0.02 rad re-check sent back"
    )
    if args.agree:
        n, d = agree["states"], agree["disagree"]
        print(f"rule agreement, mplib vs our checker on random states: {n - d}/{n} same verdict ({d} differ)")
    if args.json:
        path = write_json(
            args.json,
            {
                "benchmark": "mbm-peer-mplib",
                "mode": mode,
                "time_limit": args.time_limit,
                "machine": machine_info(),
                "summary": summary,
                "agreement": agree,
                "records": records,
            },
        )
        print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
