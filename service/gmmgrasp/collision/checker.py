"""Collision checking of robot configurations against a scene, one call into coal per state.

The robot's URDF collision geometry and the scene's obstacles live in one pinocchio ``GeometryModel``;
a pinocchio broad-phase manager (coal's dynamic AABB tree) runs forward kinematics, places every
geometry and tests only the pairs in the model's pair list (robot vs obstacles, plus the allowed
self-collision pairs of ``RobotGeometry``), stopping at the first contact. Measured on the Panda with a
table and 8 boxes: 15-21 us per state from Python (~50k states/s); the same checks through python-fcl
objects and managers (``FclCollisionChecker``, kept as the independent re-validator) cost 65-125 us,
because every link's pose must cross into fcl from Python one object at a time. Capsules fitted to
the meshes save only ~25 % per check (the cost is the call, not the narrow phase) and nearly double
the colliding fraction of random states, so meshes are the default (``bench/plan.py`` reports both).

Before coal, a compiled **sphere pre-filter** (``collision.spheres``, option ``sphere_prefilter``, on
by default) tests spheres that enclose every robot geometry against the same pairs with the same
margins and target rule; when they clear everything the answer is "free" without coal; when a
witness point on a robot geometry's surface lies inside a solid obstacle (or within its margin) it
is "in collision" without coal (``spheres.surface_witnesses``); otherwise coal answers as before, so
verdicts are identical. On RRT-Connect's states in a MotionBenchMaker
bookshelf nearly every check ends there (``bench/collision.py``); ``n_coal_checks`` counts the rest.

The grasp **target** is an obstacle like any other, except that while ``hand_target_contact`` is on
(constructor flag ``allow_hand_target_contact`` or ``set_hand_target_contact``) the hand's geometries
are not tested against it (the fingers must close around the object at the grasp). The planner turns
it on only for the goal configuration and the final straight approach; everywhere else the target is
a full obstacle.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import coal
import numpy as np
import numpy.typing as npt
import pinocchio as pin
from pydantic import BaseModel, ConfigDict, Field

from gmmgrasp.collision.robot_geometry import GeometryRepresentation, RobotGeometry, robot_geometry
from gmmgrasp.collision.scene import Box, Cylinder, Mesh, Obstacle, Scene, SceneLimits, Sphere, validate_scene
from gmmgrasp.collision.spheres import SphereFilter, UnsupportedGeometryError
from gmmgrasp.errors import InvalidInputError
from gmmgrasp.robots.model import Robot
from gmmgrasp.se3 import as_float_array

FloatArray = npt.NDArray[np.float64]
BoolArray = npt.NDArray[np.bool_]

# SphereFilter.classify verdicts
_CERTAINLY_FREE = 0
_COLLIDING = 1
_ASK_COAL = 2

#: Name given to the grasp target's geometry in the checker's geometry model.
TARGET_NAME = "gmmgrasp_target"


class CollisionOptions(BaseModel):
    """How the robot is modelled for collision checking."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    robot_geometry: GeometryRepresentation = Field(
        default="mesh", description="URDF collision meshes, or conservative capsules fitted to them"
    )
    self_collision: bool = Field(default=True, description="check the allowed self-collision pairs")
    padding: float = Field(
        default=0.0,
        ge=0.0,
        le=0.5,
        description="robot vs obstacle: closer than this counts as a collision, [m] (coal security margin)",
    )
    self_padding: float = Field(
        default=0.0, ge=0.0, le=0.5, description="the same margin for self-collision pairs, [m]"
    )
    sphere_prefilter: bool = Field(
        default=True,
        description="answer 'free' without coal when spheres around the robot clear every pair by more "
        "than its margin (conservative: verdicts are unchanged, only faster; see collision.spheres)",
    )
    limits: SceneLimits = SceneLimits()


def checked_scene(scene: Scene | None, target: Obstacle | None, options: CollisionOptions) -> Scene:
    """The scene a checker works on (empty for ``None``), validated with the target against the limits."""
    scene = scene if scene is not None else Scene()
    validate_scene(scene if target is None else scene.with_obstacles(target), options.limits)
    return scene


class HandTargetSwitch:
    """The target rule of the coal checkers: their hand-vs-target pairs, switched on and off in place.

    The subclass fills ``_gd`` (its ``pin.GeometryData``) and ``_hand_target_pairs`` (collision pair
    indices, active at first) and sets ``_contact_allowed = False``.
    """

    _gd: pin.GeometryData
    _hand_target_pairs: list[int]
    _contact_allowed: bool

    def set_hand_target_contact(self, allowed: bool) -> None:
        """Switch the target rule: ``True`` stops testing the hand's geometries against the target."""
        if allowed == self._contact_allowed:
            return
        for k in self._hand_target_pairs:
            if allowed:
                self._gd.deactivateCollisionPair(k)
            else:
                self._gd.activateCollisionPair(k)
        self._contact_allowed = allowed


def obstacle_to_coal(ob: Obstacle) -> coal.CollisionGeometry:
    """The coal shape of an obstacle, in the obstacle frame."""
    if isinstance(ob, Box):
        return coal.Box(*ob.size.tolist())
    if isinstance(ob, Sphere):
        return coal.Sphere(ob.radius)
    if isinstance(ob, Cylinder):
        return coal.Cylinder(ob.radius, ob.length)
    if isinstance(ob, Mesh):
        bvh = coal.BVHModelOBBRSS()
        bvh.beginModel(int(ob.faces.shape[0]), int(ob.vertices.shape[0]))
        bvh.addVertices(np.ascontiguousarray(ob.vertices))
        bvh.addTriangles(np.ascontiguousarray(ob.faces))
        bvh.endModel()
        return bvh
    raise InvalidInputError(f"unsupported obstacle type {type(ob).__name__}")


@dataclass(frozen=True)
class ContactPair:
    """Two geometries in contact: robot geometry or link names, or ``obstacle[i]`` / the target."""

    first: str
    second: str


class CollisionChecker(HandTargetSwitch):
    """Robot-vs-scene and self-collision tests for one robot and one scene. Not thread-safe: one per plan.

    ``scene`` obstacles and the optional ``target`` are posed in the robot's base frame. Joint vectors
    follow ``robot.joint_names``; a configuration outside the joint limits is *not* a collision (check
    limits separately with ``robot.within_limits``).
    """

    def __init__(
        self,
        robot: Robot,
        scene: Scene | None = None,
        *,
        target: Obstacle | None = None,
        allow_hand_target_contact: bool = False,
        options: CollisionOptions | None = None,
    ) -> None:
        self.robot = robot
        self.options = options or CollisionOptions()
        self.scene = checked_scene(scene, target, self.options)
        self.geometry: RobotGeometry = robot_geometry(robot, self.options.robot_geometry)
        self.target = target
        obstacles: list[Obstacle] = list(self.scene.obstacles) + ([target] if target is not None else [])
        self._gm, self._labels = self._geometry_model(obstacles)
        mask = self._pair_mask()
        self._gm.setCollisionPairs(mask, True)  # upper triangle of a symmetric mask
        # pair ids by geometry indices: pinocchio adds the upper triangle's pairs in row-major order
        # (``test_pair_ids_match_pinocchio`` holds it to that)
        self._pair_id = np.full(mask.shape, -1, dtype=np.int64)
        ij = np.argwhere(np.triu(mask, 1))
        self._pair_id[ij[:, 0], ij[:, 1]] = np.arange(ij.shape[0])
        self._gd = pin.GeometryData(self._gm)
        self._set_margins()
        # Pairs hand x target: switched off while the hand may touch the target (one GeometryData, so
        # the planner's two rules cost one checker).
        self._hand_target_pairs: list[int] = []
        if target is not None:
            t = self._gm.ngeoms - 1
            for i in np.flatnonzero(self.geometry.moving & self.geometry.hand):
                self._hand_target_pairs.append(int(self._gm.findCollisionPair(pin.CollisionPair(int(i), t))))
        self._contact_allowed = False
        self._data = robot.model.createData()
        self._manager = pin.BroadPhaseManager_DynamicAABBTreeCollisionManager(robot.model, self._gm, self._gd)
        self.set_hand_target_contact(allow_hand_target_contact)
        self.n_pairs = len(self._gm.collisionPairs)
        # The sphere pre-filter tests the same pairs with the same margins and target rule.
        self._spheres = self._sphere_filter(obstacles)
        # the coal pair of each code of ``SphereFilter.uncertain_pairs``
        self._code_pair = self._code_pairs(len(obstacles))
        self.n_checks = 0
        #: How many of the ``n_checks`` went to coal (the rest the sphere pre-filter answered "free").
        self.n_coal_checks = 0
        #: ``coal_pairs_free``'s free verdicts: state and pair codes, as bytes
        self._coal_free_states: set[bytes] = set()

    def _geometry_model(self, obstacles: list[Obstacle]) -> tuple[pin.GeometryModel, list[str]]:
        """The robot's coal model (convex meshes as coal convex shapes, GJK) with the obstacles (the
        target last) added in the world frame, and every geometry's label."""
        robot, target = self.robot, self.target
        gm = self.geometry.coal_model.copy()
        T_world_base = pin.SE3(
            np.ascontiguousarray(robot.T_world_base[:3, :3]), robot.T_world_base[:3, 3].copy()
        )
        labels: list[str] = list(self.geometry.names)
        for k, ob in enumerate(obstacles):
            is_target = target is not None and k == len(obstacles) - 1
            name = TARGET_NAME if is_target else f"obstacle[{k}]" + (f":{ob.name}" if ob.name else "")
            placement = T_world_base * pin.SE3(
                np.ascontiguousarray(ob.T_base_obj[:3, :3]), ob.T_base_obj[:3, 3].copy()
            )
            gm.addGeometryObject(pin.GeometryObject(name, 0, 0, placement, obstacle_to_coal(ob)))
            labels.append(name)
        return gm, labels

    def _pair_mask(self) -> npt.NDArray[np.bool_]:
        """The symmetric mask of tested pairs: self pairs (if asked for) and moving links x obstacles."""
        geo, n = self.geometry, self._gm.ngeoms
        mask = np.zeros((n, n), dtype=bool)
        if self.options.self_collision and geo.self_pairs:
            ij = np.asarray(geo.self_pairs)
            mask[ij[:, 0], ij[:, 1]] = True
        mask[np.ix_(np.flatnonzero(geo.moving), np.arange(geo.n, n))] = True
        return mask | mask.T

    def _set_margins(self) -> None:
        if self.options.padding > 0.0 or self.options.self_padding > 0.0:
            # pinocchio's broad phase inflates each object's AABB by its pairs' margins, so the margin
            # holds through the broad phase too
            margins = np.full((self._gm.ngeoms, self._gm.ngeoms), self.options.padding)
            margins[: self.geometry.n, : self.geometry.n] = self.options.self_padding
            self._gd.setSecurityMargins(self._gm, margins, True, True)

    def _sphere_filter(self, obstacles: list[Obstacle]) -> SphereFilter | None:
        if not self.options.sphere_prefilter:
            return None
        geo = self.geometry
        try:
            return SphereFilter(
                self.robot,
                geo,
                obstacles,
                len(obstacles) - 1 if self.target is not None else -1,
                list(geo.self_pairs) if self.options.self_collision else [],
                self.options.padding,
                self.options.self_padding,
            )
        except UnsupportedGeometryError:  # a geometry type without a sphere cover: coal alone
            return None

    def _code_pairs(self, n_obs: int) -> npt.NDArray[np.int64]:
        """The coal pair id of each code of ``SphereFilter.uncertain_pairs`` (empty without a filter):
        codes >= 0 index geometry x obstacle, -(m + 1) the filter's self pair m (from the end)."""
        if self._spheres is None:
            return np.zeros(0, dtype=np.int64)
        n_robot = self.geometry.n
        g_k = np.arange(n_robot * n_obs)
        ids = self._pair_id[g_k // max(n_obs, 1), n_robot + g_k % max(n_obs, 1)] if n_obs else g_k
        a_b = np.asarray(self._spheres.pairs, dtype=np.int64).reshape(-1, 2)
        self_ids = self._pair_id[np.minimum(a_b[:, 0], a_b[:, 1]), np.maximum(a_b[:, 0], a_b[:, 1])]
        return np.concatenate([ids, self_ids[::-1]])

    @property
    def hand_target_contact(self) -> bool:
        """Whether the hand may currently touch the target (the rule at the grasp and on the approach)."""
        return self._contact_allowed

    # -- single states -----------------------------------------------------------------------------

    @property
    def sphere_prefilter(self) -> bool:
        """Whether the sphere pre-filter runs (asked for in the options and every geometry covered)."""
        return self._spheres is not None

    def in_collision(self, q: FloatArray) -> bool:
        """Whether configuration ``q`` ``(dof,)`` [rad] touches an obstacle or itself (no validation)."""
        self.n_checks += 1
        if self._spheres is not None:
            verdict = self._spheres.classify(q, self._contact_allowed)
            if verdict != _ASK_COAL:
                return verdict == _COLLIDING
            return self._coal_pairs_collide(q)
        return self._coal_in_collision(q)

    def _coal_in_collision(self, q: FloatArray) -> bool:
        self.n_coal_checks += 1
        return bool(pin.computeCollisions(self.robot.model, self._data, self._manager, q, True))

    def _coal_pairs_collide(self, q: FloatArray) -> bool:
        """Coal on the pairs the spheres cannot clear at ``q`` (a state they did not clear; with the
        filter only). Exact like ``_coal_in_collision``: every other pair is certainly free."""
        assert self._spheres is not None
        if not np.all(np.isfinite(q)):
            return self._coal_in_collision(q)
        return not self.coal_pairs_free(q, self._spheres.uncertain_pairs(q, self._contact_allowed))

    def coal_pairs_free(self, q: FloatArray, codes: npt.NDArray[np.int64]) -> bool:
        """Coal's verdict on the pairs ``codes`` (``SphereFilter.uncertain_pairs`` of a finite float64
        ``q``, under the current target rule) and nothing else; counted as one coal check.

        One narrow-phase call per pair (~2 us each) after the placements (~2 us), instead of the broad
        phase over every geometry (~20 us): a state the spheres could not clear has one or two such
        pairs in a typical scene.

        Free verdicts are remembered by state and pairs (bit for bit): coal's answer is a function of
        them, and the re-check of a returned path visits the very states the planner sent here
        (``path_states``), so it reads them back instead of asking coal again (a third of a cage
        plan's coal time). Only computed verdicts count in ``n_coal_checks``."""
        key = q.tobytes() + codes.tobytes()
        if key in self._coal_free_states:
            return True
        self.n_coal_checks += 1
        model, data, gm, gd = self.robot.model, self._data, self._gm, self._gd
        pin.forwardKinematics(model, data, q)
        pin.updateGeometryPlacements(model, data, gm, gd)
        pair = self._code_pair
        free = not any(pin.computeCollision(gm, gd, int(pair[c])) for c in codes.tolist())
        if free:
            self._coal_free_states.add(key)
        return free

    @property
    def sphere_filter(self) -> SphereFilter | None:
        """The sphere pre-filter (its packed arrays feed compiled planners), or None without one."""
        return self._spheres

    def coal_free(self, q: FloatArray) -> bool:
        """Coal's verdict alone (no sphere filter, not counted): ``q`` a float64 ``(dof,)`` array."""
        return not pin.computeCollisions(self.robot.model, self._data, self._manager, q, True)

    def coal_first_collision_on_path(self, waypoints: FloatArray, max_step: float) -> int:
        """Index of the first segment of ``waypoints`` ``(K, dof)`` with a state in collision by coal
        alone (every state ``interpolate`` gives at ``max_step``, ends included), or ``-1``.

        The exact verifier of planned paths: it does not trust the sphere pre-filter.
        """
        return self._first_bad_segment(waypoints, max_step, self._coal_first_collision)

    def first_collision_on_path(self, waypoints: FloatArray, max_step: float) -> int:
        """Index of the first segment of ``waypoints`` ``(K, dof)`` with a state in collision (every
        state ``interpolate`` gives at ``max_step``, ends included, the checker's verdicts), or ``-1``."""
        return self._first_bad_segment(waypoints, max_step, self.first_collision)

    def _first_bad_segment(
        self, waypoints: FloatArray, max_step: float, first_hit: Callable[[FloatArray], int]
    ) -> int:
        """The segment loop of both path checks: every state of every segment at once (a vertex shared
        by two segments once, counted in the first) goes to ``first_hit`` (first colliding row or -1);
        rows are in path order, so the first hit names the first bad segment."""
        Q, segment = path_states(np.ascontiguousarray(waypoints, dtype=np.float64), max_step)
        hit = first_hit(Q) if Q.shape[0] else -1
        return -1 if hit < 0 else int(segment[hit])

    def _coal_first_collision(self, Q: FloatArray) -> int:
        """``first_collision`` by coal alone, row by row."""
        for i in range(Q.shape[0]):
            self.n_checks += 1
            if self._coal_in_collision(Q[i]):
                return i
        return -1

    def _certainly_free(self, Q: FloatArray) -> BoolArray:
        """Per row of ``Q``: the sphere pre-filter's "certainly free" (all False without the filter)."""
        if self._spheres is None:
            return np.zeros(Q.shape[0], dtype=bool)
        return self._spheres.certainly_free_batch(Q, self._contact_allowed)

    def _classify(self, Q: FloatArray) -> npt.NDArray[np.int8]:
        """Per row of ``Q``: 0 certainly free, 1 certainly colliding, 2 ask coal (all 2 without filter)."""
        if self._spheres is None:
            return np.full(Q.shape[0], _ASK_COAL, dtype=np.int8)
        return self._spheres.classify_batch(Q, self._contact_allowed)

    def is_free(self, q: object) -> bool:
        """Validated ``not in_collision(q)``: ``q`` must be a finite ``(dof,)`` vector."""
        return not self.in_collision(self._configuration(q))

    def in_collision_batch(self, Q: object) -> BoolArray:
        """Per row of ``Q`` ``(N, dof)``: in collision. One coal call per row."""
        arr = as_float_array(Q, (self.robot.dof,), "configurations")
        verdict = self._classify(arr)
        self.n_checks += arr.shape[0]
        out = verdict == _COLLIDING
        for i in np.flatnonzero(verdict == _ASK_COAL):
            out[i] = self._coal_ask(arr[i])
        return out

    def first_collision(self, Q: FloatArray) -> int:
        """Index of the first row of ``Q`` in collision, or ``-1`` if every row is free."""
        verdict = self._classify(Q)  # the filter on every row at once: ~0.1-1 us a row
        for i in np.flatnonzero(verdict != _CERTAINLY_FREE).tolist():  # rows the filter did not clear
            if verdict[i] == _COLLIDING or self._coal_ask(Q[i]):
                self.n_checks += i + 1
                return i
        self.n_checks += Q.shape[0]
        return -1

    def _coal_ask(self, q: FloatArray) -> bool:
        """Coal's verdict on a state the filter could not decide (or, without a filter, any state)."""
        return self._coal_in_collision(q) if self._spheres is None else self._coal_pairs_collide(q)

    # -- motions -----------------------------------------------------------------------------------

    def motion_free(self, q_from: FloatArray, q_to: FloatArray, max_step: float) -> bool:
        """Whether the straight joint-space motion is free, checking states at most ``max_step`` [rad]
        apart in every joint (both ends included). States are visited coarse-to-fine (bisection order)
        so that a collision in the middle is found early."""
        Q = interpolate(q_from, q_to, max_step)
        order = bisection_order(Q.shape[0])
        return self.first_collision(Q[order]) < 0

    # -- diagnostics -------------------------------------------------------------------------------

    def contacts(self, q: object) -> list[ContactPair]:
        """Every pair in contact at ``q`` under the current rule (slow path, for diagnostics and tests)."""
        qq = self._configuration(q)
        data = self.robot.model.createData()
        pin.computeCollisions(self.robot.model, data, self._gm, self._gd, qq, False)
        out = []
        for k, cp in enumerate(self._gm.collisionPairs):
            if self._gd.activeCollisionPairs[k] and self._gd.collisionResults[k].isCollision():
                out.append(ContactPair(self._label(cp.first), self._label(cp.second)))
        return out

    def _label(self, i: int) -> str:
        if i < self.geometry.n:
            return self.geometry.link_names[i]
        return self._labels[i]

    def _configuration(self, q: object) -> FloatArray:
        arr = as_float_array(q, (self.robot.dof,), "q")
        if arr.shape[0] != 1:
            raise InvalidInputError(f"q: expected one configuration of {self.robot.dof} joints", field="q")
        return arr[0]


def interpolate(q_from: FloatArray, q_to: FloatArray, max_step: float) -> FloatArray:
    """States on the straight joint-space segment, at most ``max_step`` apart per joint, ends included."""
    if not max_step > 0.0:
        raise InvalidInputError(f"max_step must be > 0, got {max_step}", field="max_step")
    delta = np.asarray(q_to, dtype=np.float64) - np.asarray(q_from, dtype=np.float64)
    n = max(int(np.ceil(np.max(np.abs(delta)) / max_step)), 1)
    t = np.linspace(0.0, 1.0, n + 1)
    return np.asarray(q_from, dtype=np.float64) + t[:, None] * delta


def path_states(W: FloatArray, max_step: float) -> tuple[FloatArray, npt.NDArray[np.int64]]:
    """Every state ``interpolate`` gives on each segment of ``W`` ``(K, dof)``, each shared vertex once,
    in path order ``(N, dof)``, and the segment each state is checked for ``(N,)`` (a shared vertex: the
    segment it ends). ``K < 2`` gives no states.

    One vectorised pass rather than ``interpolate`` per segment: a path's re-check is a few hundred
    states, and a Python loop over its segments cost more than the checks themselves.
    """
    dof = W.shape[1]
    if W.shape[0] < 2:
        return np.empty((0, dof)), np.empty(0, dtype=np.int64)
    if not max_step > 0.0:
        raise InvalidInputError(f"max_step must be > 0, got {max_step}", field="max_step")
    D = np.diff(W, axis=0)
    steps = np.maximum(np.ceil(np.abs(D).max(axis=1) / max_step).astype(np.int64), 1)
    # interior states from the lexicographically smaller end, as the compiled planner computes them
    # (``fast_rrt._motion_free``): the same states bit for bit whichever way a segment is walked
    differs = D != 0.0
    lead = np.argmax(differs, axis=1)
    rows = np.arange(D.shape[0])
    rev = differs[rows, lead] & (D[rows, lead] < 0.0)
    base = np.where(rev[:, None], W[1:], W[:-1])
    span = np.where(rev[:, None], -D, D)
    seg = np.repeat(rows, steps)
    first = np.cumsum(steps) - steps
    i = np.arange(seg.shape[0]) - first[seg]
    t = np.where(rev[seg], steps[seg] - i, i) / steps[seg]
    Q = np.empty((seg.shape[0] + 1, dof))
    Q[:-1] = base[seg] + t[:, None] * span[seg]
    Q[:-1][i == 0] = W[seg[i == 0]]  # the vertices themselves
    Q[-1] = W[-1]
    segment = np.append(np.where((i == 0) & (seg > 0), seg - 1, seg), D.shape[0] - 1)
    return Q, segment


def bisection_order(n: int) -> npt.NDArray[np.int64]:
    """Indices ``0..n-1`` with both ends first, then midpoints of ever finer halvings (van der Corput)."""
    if n <= 2:
        return np.arange(n, dtype=np.int64)
    order = [0, n - 1]
    seen = np.zeros(n, dtype=bool)
    seen[[0, n - 1]] = True
    segments = [(0, n - 1)]
    while segments:
        nxt = []
        for a, b in segments:
            if b - a < 2:
                continue
            m = (a + b) // 2
            if not seen[m]:
                seen[m] = True
                order.append(m)
            nxt.append((a, m))
            nxt.append((m, b))
        segments = nxt
    return np.asarray(order, dtype=np.int64)
