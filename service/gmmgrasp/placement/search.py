"""Base placement: where a mobile base should stand so that its arm can grasp an object.

``place_base`` is domain-pure (numpy and domain types in and out). All poses are in one map frame
(z up, the floor at z = 0); a base pose is the mobile base frame's ``(x, y, yaw)`` on the floor, and
the arm's base frame sits on it as the robot spec's ``mobile_base`` says (``mount_xy``,
``mount_height``, ``mount_yaw``).

1. **Grasps.** ``n_grasps`` candidates drawn uniformly from the object's TSR set (seeded), posed in
   the map; the same set for every base.
2. **Bases.** A coarse grid over the region (cell centres ``coarse_resolution`` [m] apart, only those
   inside the region) times ``yaw_steps`` yaws over the yaw range. A base whose footprint (grown by
   ``footprint_padding``) overlaps a floor obstacle's shadow is dropped; obstacles whose bottom lies
   above the mount height (a table top the base fits under) do not block the base.
3. **Scores.** Every free base x every grasp in ONE batched lookup
   (``OrientationLookup.query_from_frames``: each grasp moved into each base's arm frame, no IK; the
   voxel exact, the orientation interpolated between the table's precomputed 30 deg ZYZ grid nodes,
   ~0.01 mean absolute error per pair, see ``tables.lookup``), then the ``RESCORE_BASES`` best bases
   again with the exact table query (``ReachabilityTable.query_from_frames``, a mixture evaluation per
   pair); every later step (the refinement's seeds, the fine bases, the ranking, the verification
   order) uses exact probabilities only, so the approximation can only change which coarse bases are
   looked at, never an answer's score. Where the lookup says no grasp is reachable from any base, or
   none of the re-scored bases is, the exact query scores every base (the lookup rounds probabilities
   under 1/510 to 0). The score map (``grid``) shows exact scores for the re-scored bases, the
   lookup's elsewhere. A base's score combines its grasps' calibrated probabilities: ``max``
   (default) or ``any`` = ``1 - prod(1 - p)``. ``max`` because the candidates are neighbouring poses
   of one object and far from independent: ``any`` would treat 64 grasps of probability 0.1 as a
   near-certain base (0.999) and rank it over a base with one grasp of 0.9, while what a placement
   needs is one grasp that works; ``max`` is exact when the grasps are perfectly correlated and a
   lower bound of P(some grasp reachable) otherwise.
4. **Coarse to fine.** The ``refine`` best (exactly re-scored) coarse bases are searched again on a
   grid of ``fine_resolution`` [m] and ``fine_yaw_steps`` yaws over their coarse cell.
5. **Ranking.** The exactly scored bases (re-scored coarse and fine) by score, each at least
   ``min_separation`` [m] away from, or turned at least ``min_yaw_separation`` [rad] from, every
   better one (the next answer is another place, not the same one shifted by a centimetre: if the
   first is blocked in a way the table cannot see, its neighbours likely are too).
6. **Verification** (``verify``): in rank order, at most ``verify_candidates`` bases, the best grasps
   at that base (by probability) go through the planning pipeline's IK, goal collision and approach
   checks (``planning.pipeline.reach_grasp``) against the floor obstacles, the arm's scene obstacles,
   the floor and the robot's own mobile base, with the object itself as the target. The first base
   that passes becomes the first answer, so the top answer is a placement that works.

Failures are results with a reason (``empty_region``, ``region_blocked``, ``out_of_reach``,
``not_verified``, ``time_budget_exceeded`` when the budget ends during the scoring, which checks the
clock every ``SCORE_BLOCK`` bases); bad input raises ``InvalidInputError`` / ``LimitExceededError``.
"""

from __future__ import annotations

import dataclasses
import math
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Literal

import numpy as np
import numpy.typing as npt
from pydantic import BaseModel, ConfigDict, Field

from gmmgrasp.collision.scene import Box, Cylinder, Obstacle, Scene
from gmmgrasp.errors import InvalidInputError, LimitExceededError
from gmmgrasp.grasps import TSRSet
from gmmgrasp.placement.floor import (
    box_bottom,
    box_outline,
    footprint_collides,
    points_in_polygon,
    polygon_area,
)
from gmmgrasp.planning.clock import CallClock
from gmmgrasp.planning.pipeline import PlanOptions, reach_grasp
from gmmgrasp.robots.model import Robot
from gmmgrasp.robots.spec import MobileBaseSpec
from gmmgrasp.tables.table import ReachabilityTable

FloatArray = npt.NDArray[np.float64]
IntArray = npt.NDArray[np.int64]

PlacementFailure = Literal[
    "empty_region", "region_blocked", "out_of_reach", "not_verified", "time_budget_exceeded"
]
Combine = Literal["max", "any"]

#: A region with less area than this is empty, [m^2] (a polygon of collinear vertices).
MIN_REGION_AREA = 1e-6
#: Height of the robot's own mobile base body below the arm mount, as an obstacle for the arm, [m].
BODY_GAP = 0.03
#: Obstacles ``verification_scene`` adds to the caller's: the floor slab and the mobile base's body.
VERIFICATION_EXTRAS = 2
#: Bases scored per table query between clock checks (64 grasps: ~20-40 ms a block on this machine
#: exact, ~4 ms with the lookup).
SCORE_BLOCK = 1024
#: Coarse bases re-scored with the exact query after the lookup (64 grasps: ~5-10 ms); enough that the
#: refinement seeds, ``n_results`` separated answers and the verification candidates come from them.
RESCORE_BASES = 256


class _OutOfTime(Exception):  # noqa: N818  # control flow, not an error
    """The time budget ran out while scoring."""


def _verify_plan_options() -> PlanOptions:
    return PlanOptions(ik_chunk=8)


class PlacementOptions(BaseModel):
    """Tunables of ``place_base`` (SI units)."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    n_results: int = Field(default=5, ge=1, le=100, description="placements returned")
    n_grasps: int = Field(default=64, ge=1, le=65_536, description="candidate grasps scored at every base")
    combine: Combine = Field(default="max", description="grasp scores -> base score: max or 1 - prod(1 - p)")
    coarse_resolution: float = Field(default=0.15, ge=0.01, le=5.0, description="coarse grid step, [m]")
    yaw_steps: int = Field(default=12, ge=1, le=360, description="coarse yaws over a full turn")
    refine: int = Field(default=8, ge=0, le=100, description="coarse bases searched again finely")
    fine_resolution: float = Field(default=0.05, ge=0.005, le=5.0, description="fine grid step, [m]")
    fine_yaw_steps: int = Field(default=3, ge=1, le=36, description="fine yaws over one coarse yaw step")
    min_separation: float = Field(
        default=0.25, ge=0.0, le=10.0, description="ranked bases at least this far apart (or turned), [m]"
    )
    min_yaw_separation: float = Field(
        default=math.pi / 4, ge=0.0, le=math.pi, description="... or turned at least this much, [rad]"
    )
    footprint_padding: float = Field(
        default=0.05, ge=0.0, le=1.0, description="clearance kept between footprint and floor obstacles, [m]"
    )
    mount_height: float | None = Field(
        default=None, gt=0.0, le=5.0, description="arm base over the floor, [m]; None: the spec's"
    )
    verify: bool = Field(default=True, description="check the best bases with IK and collision checks")
    verify_candidates: int = Field(default=5, ge=1, le=100, description="bases verified at most")
    verify_grasps: int = Field(default=16, ge=1, le=256, description="grasps tried per verified base")
    time_budget: float = Field(default=2.0, gt=0.0, le=60.0, description="whole call, [s]")
    max_bases: int = Field(
        default=20_000, ge=1, description="most coarse bases (cells x yaws) a call may score"
    )
    grid: bool = Field(default=False, description="return the coarse score map")
    seed: int | None = Field(default=0, ge=0, description="grasp draw and IK restarts; None: fresh")
    plan: PlanOptions = Field(default_factory=_verify_plan_options, description="verification stages")


@dataclass(frozen=True, eq=False)
class Verification:
    """The pipeline's answer at one base: the grasp (index into the candidates) and its joint goal."""

    grasp_index: int
    q_goal: FloatArray
    q_pregrasp: FloatArray | None
    approach: Literal["tcp", "vertical"]
    pregrasp_offset: float  # [m]


@dataclass(frozen=True, eq=False)
class Placement:
    """One ranked base pose: ``(x, y)`` [m], ``yaw`` [rad] of the mobile base frame in the map.

    ``T_map_mobile`` / ``T_map_base``: the mobile base frame and the arm's base frame in the map
    ``(4, 4)``; ``grasps``: indices of its best candidate grasps, most probable first, and their
    ``probabilities``; ``verified``: None when not checked, else whether the pipeline passed.
    """

    x: float
    y: float
    yaw: float
    score: float
    T_map_mobile: FloatArray
    T_map_base: FloatArray
    grasps: IntArray
    probabilities: FloatArray
    verified: bool | None = None
    verification: Verification | None = None


@dataclass(frozen=True, eq=False)
class ScoreGrid:
    """The coarse score map: cell ``(ix, iy)`` at ``origin + (ix, iy) * resolution`` [m], row-major in y
    (``index = iy * nx + ix``). ``score``: best over yaws of the free bases there (0 where none);
    ``yaw``: that best yaw [rad]; ``free``: the cell lies in the region and some yaw is free there."""

    origin_x: float
    origin_y: float
    resolution: float
    nx: int
    ny: int
    score: FloatArray
    yaw: FloatArray
    free: npt.NDArray[np.bool_]


@dataclass
class PlacementStatistics:
    """What the call did; times in [s]."""

    grasps: int = 0
    coarse_bases: int = 0
    free_bases: int = 0
    fine_bases: int = 0
    pairs_scored: int = 0
    verified_bases: int = 0
    ik_calls: int = 0
    scoring_time: float = 0.0
    verification_time: float = 0.0
    total_time: float = 0.0
    queue_time: float = 0.0
    budget_exhausted: bool = False


@dataclass(frozen=True, eq=False)
class PlacementResult:
    success: bool
    reason: PlacementFailure | None
    message: str
    placements: list[Placement]
    grasps_in_map: FloatArray  # (K, 4, 4) the candidate grasps, TCP poses in the map
    grasp_tsr_index: IntArray
    grid: ScoreGrid | None
    statistics: PlacementStatistics
    mount_height: float = 0.0
    candidates: list[Placement] = field(default_factory=list, repr=False)


def _yaw_matrix(yaw: FloatArray) -> FloatArray:
    c, s = np.cos(yaw), np.sin(yaw)  # about z, (N,) -> (N, 3, 3)
    R = np.zeros((yaw.shape[0], 3, 3))
    R[:, 0, 0], R[:, 0, 1], R[:, 1, 0], R[:, 1, 1], R[:, 2, 2] = c, -s, s, c, 1.0
    return R


def mobile_poses(xy: FloatArray, yaw: FloatArray) -> FloatArray:
    """``T_map_mobile`` ``(N, 4, 4)`` of bases at ``xy`` ``(N, 2)`` [m], ``yaw`` ``(N,)`` [rad]."""
    T = np.zeros((xy.shape[0], 4, 4))
    T[:, :3, :3] = _yaw_matrix(yaw)
    T[:, :2, 3] = xy
    T[:, 3, 3] = 1.0
    return T


def mount_transform(base: MobileBaseSpec, mount_height: float) -> FloatArray:
    """``T_mobile_base``: the arm's base frame in the mobile base frame ``(4, 4)``."""
    T = np.eye(4)
    T[:3, :3] = _yaw_matrix(np.array([base.mount_yaw]))[0]
    T[:3, 3] = [base.mount_xy[0], base.mount_xy[1], mount_height]
    return T


def _cells(lo: float, hi: float, step: float) -> int:
    """How many cells of ``step`` [m] cover ``[lo, hi]`` (at least one)."""
    return max(1, math.ceil((hi - lo) / step - 1e-9))


def _axis_centres(lo: float, hi: float, step: float) -> FloatArray:
    """Cell centres ``step`` [m] apart covering ``[lo, hi]``, centred on it."""
    n = _cells(lo, hi, step)
    out = np.asarray((lo + hi) / 2.0 + (np.arange(n) - (n - 1) / 2.0) * step, dtype=np.float64)
    return out


def _yaws(lo: float, hi: float, steps_per_turn: int) -> tuple[FloatArray, float]:
    """Coarse yaws over ``[lo, hi]`` [rad] and their spacing; a full turn does not repeat its end."""
    width = hi - lo
    if width >= 2.0 * math.pi - 1e-9:
        step = 2.0 * math.pi / steps_per_turn
        full = np.asarray(lo + np.arange(steps_per_turn) * step, dtype=np.float64)
        return full, step
    n = max(1, math.ceil(steps_per_turn * width / (2.0 * math.pi) - 1e-9))
    step = width / n
    part = np.asarray(lo + (np.arange(n) + 0.5) * step, dtype=np.float64)
    return part, step


def _wrap(a: FloatArray) -> FloatArray:
    out: FloatArray = (a + math.pi) % (2.0 * math.pi) - math.pi
    return out


@dataclass(frozen=True, eq=False)
class _Problem:
    robot: Robot
    table: ReachabilityTable
    base: MobileBaseSpec
    T_mobile_base: FloatArray
    region: FloatArray  # (V, 2)
    yaw_range: tuple[float, float]
    blockers: list[FloatArray]  # floor outlines that block the base
    T_map_tcp: FloatArray  # (K, 4, 4)
    options: PlacementOptions
    clock: CallClock

    def free(self, xy: FloatArray, yaw: FloatArray) -> npt.NDArray[np.bool_]:
        ok = np.ones(xy.shape[0], dtype=bool)
        for outline in self.blockers:
            ok &= ~footprint_collides(self.base.footprint, xy, yaw, outline, self.options.footprint_padding)
        return ok

    def score(
        self, xy: FloatArray, yaw: FloatArray, st: PlacementStatistics, fast: bool = False
    ) -> FloatArray:
        """Per-grasp probabilities ``(N, K)`` of bases at ``xy``, ``yaw``, in blocks of ``SCORE_BLOCK``
        bases with a clock check before each (``_OutOfTime`` once the budget is spent); ``fast``: from
        the table's orientation lookup (exact where its rows are not built yet), else exact."""
        t = time.perf_counter()
        T_map_base = mobile_poses(xy, yaw) @ self.T_mobile_base
        P = np.empty((xy.shape[0], self.T_map_tcp.shape[0]))
        lookup = self.table.orientation_lookup() if fast else None
        if lookup is not None:
            # built on first use, in the background (once; unbuilt voxels are scored exactly meanwhile):
            # at start-up it would cost every served robot 30-50 s of a core whether or not anyone asks
            lookup.start_build()
        try:
            for b0 in range(0, xy.shape[0], SCORE_BLOCK):
                if self.clock.left() <= 0.0:
                    st.budget_exhausted = True
                    raise _OutOfTime
                block = slice(b0, b0 + SCORE_BLOCK)
                if lookup is not None:
                    P[block] = lookup.query_from_frames(T_map_base[block], self.T_map_tcp)[0]
                else:
                    P[block] = self.table.query_from_frames(T_map_base[block], self.T_map_tcp)
                st.pairs_scored += P[block].size
        finally:
            st.scoring_time += time.perf_counter() - t
        return P


def warm_up(table: ReachabilityTable, build_lookup: bool = True) -> None:
    """Load (or compile, on a fresh clone) the scoring kernels, so a first request does not wait for
    them, and with ``build_lookup`` start building the table's orientation lookup in a background
    thread (~30-50 s of one core; until it is done, scoring evaluates the missing voxels exactly)."""
    table.query_from_frames(np.eye(4)[None], np.eye(4)[None])
    lookup = table.orientation_lookup()
    lookup.query_from_frames(np.eye(4)[None], np.eye(4)[None])
    if build_lookup:
        lookup.start_build()


def combine_scores(P: FloatArray, how: Combine) -> FloatArray:
    """Base scores ``(N,)`` from per-grasp probabilities ``(N, K)``: ``max`` or ``1 - prod(1 - p)``."""
    if P.shape[1] == 0:
        return np.zeros(P.shape[0])
    if how == "max":
        out: FloatArray = P.max(axis=1)
        return out
    any_of: FloatArray = -np.expm1(np.log1p(-np.clip(P, 0.0, 1.0 - 1e-12)).sum(axis=1))
    return any_of


def place_base(
    robot: Robot,
    table: ReachabilityTable,
    T_map_object: FloatArray,
    tsr_set: TSRSet,
    region: FloatArray,
    yaw_range: tuple[float, float] = (-math.pi, math.pi),
    *,
    mobile_base: MobileBaseSpec | None = None,
    floor_obstacles: tuple[Box, ...] = (),
    obstacles: tuple[Obstacle, ...] = (),
    target: Obstacle | None = None,
    options: PlacementOptions | None = None,
    received_at: float | None = None,
    cancel: threading.Event | None = None,
) -> PlacementResult:
    """Ranked base poses in ``region`` ``(V, 2)`` (a polygon on the floor, map frame, [m]) from which the
    arm reaches a grasp of the object at ``T_map_object`` ``(4, 4)`` (its TSRs in the object frame).

    ``floor_obstacles`` block the base and the arm; ``obstacles`` only the arm; ``target`` is the
    object's own shape (the hand may touch it), all in the map frame. ``mobile_base`` defaults to the
    robot spec's. ``received_at`` / ``cancel`` as for ``plan_grasp``.
    """
    opts = options or PlacementOptions()
    clock = CallClock(opts.time_budget, received_at, cancel)
    st = PlacementStatistics(queue_time=clock.queued)
    base = mobile_base or robot.spec.mobile_base
    if base is None:
        raise InvalidInputError(
            f"robot {robot.name!r} has no mobile_base in its spec (footprint, mount height)",
            field="mobile_base",
        )
    region, (lo, hi) = _checked_region(region, yaw_range)
    mount = opts.mount_height if opts.mount_height is not None else base.mount_height
    T_mobile_base = mount_transform(base, mount)

    rng = np.random.default_rng(opts.seed)
    tsr_index, displacement = tsr_set.sample_displacements(opts.n_grasps, rng)
    T_map_tcp = tsr_set.displacements_to_transforms(tsr_index, displacement, np.asarray(T_map_object))
    st.grasps = T_map_tcp.shape[0]

    def result(reason: PlacementFailure | None, message: str, **kw: object) -> PlacementResult:
        st.total_time = clock.now()
        fields: dict[str, object] = {"placements": [], "grid": None, **kw}
        return PlacementResult(
            success=reason is None,
            reason=reason,
            message=message,
            grasps_in_map=T_map_tcp,
            grasp_tsr_index=tsr_index,
            statistics=dataclasses.replace(st),
            mount_height=mount,
            **fields,  # type: ignore[arg-type]  # placements, grid, candidates by name
        )

    if polygon_area(region) < MIN_REGION_AREA:
        return result("empty_region", f"the region has no area (< {MIN_REGION_AREA:g} m^2): nowhere to stand")

    xy, yaw, cell_of, axes = _coarse_bases(region, lo, hi, opts)
    st.coarse_bases = xy.shape[0]

    blockers = [box_outline(b) for b in floor_obstacles if box_bottom(b) < mount]
    problem = _Problem(robot, table, base, T_mobile_base, region, (lo, hi), blockers, T_map_tcp, opts, clock)
    try:
        return _search(problem, xy, yaw, cell_of, axes, T_map_object, floor_obstacles,
                       obstacles, target, mount, st, result)  # fmt: skip
    except _OutOfTime:
        return result(
            "time_budget_exceeded",
            f"time budget of {opts.time_budget:g} s spent scoring {st.pairs_scored} base x grasp pairs"
            + (f" ({st.queue_time:.3f} s queued)" if st.queue_time > 0.001 else ""),
        )


def _coarse_bases(
    region: FloatArray, lo: float, hi: float, opts: PlacementOptions
) -> tuple[FloatArray, FloatArray, IntArray, tuple[FloatArray, FloatArray, float]]:
    """The coarse grid's bases inside ``region``: ``xy`` (N, 2) [m], ``yaw`` (N,) [rad], each one's cell,
    and the grid's axes ``(xs, ys, yaw_step)``. Counted before anything is allocated: a large region
    at a fine step is a 413 (``max_placement_bases``), not a MemoryError."""
    (x0, y0), (x1, y1) = region.min(axis=0), region.max(axis=0)
    yaws, yaw_step = _yaws(lo, hi, opts.yaw_steps)
    n_coarse = _cells(float(x0), float(x1), opts.coarse_resolution)
    n_coarse *= _cells(float(y0), float(y1), opts.coarse_resolution) * yaws.size
    if n_coarse > opts.max_bases:
        raise LimitExceededError("max_placement_bases", opts.max_bases, n_coarse)
    per_cell = _cells(0.0, opts.coarse_resolution, opts.fine_resolution) ** 2 * opts.fine_yaw_steps
    n_fine = per_cell * opts.refine
    if n_fine > opts.max_bases:  # the fine search: refine x (coarse / fine step)^2 x fine yaws
        raise LimitExceededError("max_placement_bases", opts.max_bases, n_fine)
    xs = _axis_centres(float(x0), float(x1), opts.coarse_resolution)
    ys = _axis_centres(float(y0), float(y1), opts.coarse_resolution)
    gx, gy = np.meshgrid(xs, ys)  # (ny, nx): index iy * nx + ix
    cells = np.stack([gx.ravel(), gy.ravel()], axis=1)
    cell_index = np.flatnonzero(points_in_polygon(cells, region))
    if cell_index.size == 0:  # a region thinner than a cell: stand at its centroid
        centroid = region.mean(axis=0)[None]
        cells, cell_index = np.concatenate([cells, centroid]), np.array([cells.shape[0]])
    xy = np.repeat(cells[cell_index], yaws.size, axis=0)
    yaw = np.tile(yaws, cell_index.size)
    return xy, yaw, np.repeat(cell_index, yaws.size), (xs, ys, yaw_step)


def _checked_region(
    region: FloatArray, yaw_range: tuple[float, float]
) -> tuple[FloatArray, tuple[float, float]]:
    """The region ``(V >= 3, 2)`` and yaw range ``lower <= upper`` (at most one turn), or a 422."""
    region = np.asarray(region, dtype=np.float64)
    if region.ndim != 2 or region.shape[1] != 2 or region.shape[0] < 3 or not np.isfinite(region).all():
        raise InvalidInputError("region: expected (V >= 3, 2) finite vertices", field="region")
    lo, hi = float(yaw_range[0]), float(yaw_range[1])
    if not (math.isfinite(lo) and math.isfinite(hi) and lo <= hi):
        raise InvalidInputError(f"yaw range: lower {lo} > upper {hi}", field="yaw")
    return region, (lo, min(hi, lo + 2.0 * math.pi))


def _search(
    problem: _Problem,
    xy: FloatArray,
    yaw: FloatArray,
    cell_of: IntArray,
    axes: tuple[FloatArray, FloatArray, float],
    T_map_object: FloatArray,
    floor_obstacles: tuple[Box, ...],
    obstacles: tuple[Obstacle, ...],
    target: Obstacle | None,
    mount: float,
    st: PlacementStatistics,
    result: Callable[..., PlacementResult],
) -> PlacementResult:
    """Steps 2-6 of the module docstring from the coarse bases on (see ``place_base``)."""
    opts, base = problem.options, problem.base
    xs, ys, yaw_step = axes
    free = problem.free(xy, yaw)
    st.free_bases = int(free.sum())
    if not free.any():
        return result(
            "region_blocked",
            f"every one of the {xy.shape[0]} base poses in the region overlaps a floor obstacle with the "
            f"footprint ({base.footprint.type}, {opts.footprint_padding:g} m clearance)",
        )
    xy, yaw, cell_of = xy[free], yaw[free], cell_of[free]
    scores, exact, P_exact = _coarse_scores(problem, xy, yaw, st)
    grid = None
    if opts.grid:
        grid = _score_grid(xs, ys, opts.coarse_resolution, cell_of, scores, yaw)
    if not (scores[exact] > 0.0).any():
        distance = float(np.min(np.linalg.norm(xy - np.asarray(T_map_object)[:2, 3], axis=1)))
        return result(
            "out_of_reach",
            f"no grasp of the object is reachable from any of the {xy.shape[0]} free base poses (the "
            f"nearest stands {distance:.2f} m from the object, mount height {mount:g} m)",
            grid=grid,
        )

    # ------------------------------------------------------------------ coarse to fine
    # from here on only exactly scored bases: the re-scored coarse ones and the fine ones
    xy, yaw, scores = xy[exact], yaw[exact], scores[exact]
    fine_xy, fine_yaw, fine_P = _refine(problem, xy, yaw, scores, yaw_step, st)
    all_xy, all_yaw = np.concatenate([xy, fine_xy]), np.concatenate([yaw, fine_yaw])
    all_P = np.concatenate([P_exact, fine_P])
    all_scores = combine_scores(all_P, opts.combine)

    # ------------------------------------------------------------------ ranking
    chosen = _separated(all_xy, all_yaw, all_scores, opts.min_separation, opts.min_yaw_separation,
                        max(opts.n_results, opts.verify_candidates if opts.verify else 0))  # fmt: skip
    placements = [_placement(problem, all_xy[i], all_yaw[i], all_scores[i], all_P[i]) for i in chosen]

    if not opts.verify:
        message = f"{min(len(placements), opts.n_results)} placements ranked (not verified)"
        return result(None, message, placements=placements[: opts.n_results], grid=grid)

    # ------------------------------------------------------------------ verification
    t = time.perf_counter()
    verified_at = _verify_in_order(problem, placements, floor_obstacles, obstacles, target, mount, st)
    st.verification_time = time.perf_counter() - t
    if verified_at is None:
        tried = st.verified_bases
        spent = " (time budget spent)" if st.budget_exhausted else ""
        return result(
            "not_verified",
            f"none of the {tried} best base poses passed IK and collision checks{spent}; the ranked "
            "placements are the table's estimate",
            placements=placements[: opts.n_results],
            grid=grid,
        )
    best = placements.pop(verified_at)
    placements.insert(0, best)
    message = "the best placement passed IK, goal collision and approach checks"
    if verified_at:
        message += f" (the {verified_at} ranked before it did not)"
    return result(None, message, placements=placements[: opts.n_results], grid=grid)


def _coarse_scores(
    problem: _Problem, xy: FloatArray, yaw: FloatArray, st: PlacementStatistics
) -> tuple[FloatArray, IntArray, FloatArray]:
    """Every free coarse base scored by the orientation lookup, the best ``RESCORE_BASES`` again
    exactly: ``(scores, exact, P_exact)``, the indices scored exactly and their probabilities."""
    combine = problem.options.combine
    scores = combine_scores(problem.score(xy, yaw, st, fast=True), combine)
    if (scores > 0.0).any():
        exact = np.argsort(-scores, kind="stable")[:RESCORE_BASES]
    else:  # nothing above the lookup's rounding: the exact query says whether it is out of reach
        exact = np.arange(xy.shape[0])
    P_exact = problem.score(xy[exact], yaw[exact], st)
    scores[exact] = combine_scores(P_exact, combine)
    if not (scores[exact] > 0.0).any() and exact.size < xy.shape[0]:
        exact = np.arange(xy.shape[0])  # the lookup's best are all unreachable: ask about every base
        P_exact = problem.score(xy, yaw, st)
        scores = combine_scores(P_exact, combine)
    return scores, exact, P_exact


def _refine(
    problem: _Problem,
    xy: FloatArray,
    yaw: FloatArray,
    scores: FloatArray,
    yaw_step: float,
    st: PlacementStatistics,
) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Fine bases around the ``refine`` best coarse ones (inside the region, free), scored exactly:
    ``(xy (F, 2), yaw (F,), P (F, K))``, ``F`` possibly 0."""
    opts, region, (lo, hi) = problem.options, problem.region, problem.yaw_range
    none = (np.zeros((0, 2)), np.zeros(0), np.zeros((0, problem.T_map_tcp.shape[0])))
    top = np.argsort(-scores, kind="stable")[: opts.refine]
    top = top[scores[top] > 0.0]
    if not top.size:
        return none
    fx = _axis_centres(-opts.coarse_resolution / 2, opts.coarse_resolution / 2, opts.fine_resolution)
    fyaw = (np.arange(opts.fine_yaw_steps) + 0.5) / opts.fine_yaw_steps * yaw_step - yaw_step / 2
    ox, oy, oa = (g.ravel() for g in np.meshgrid(fx, fx, fyaw, indexing="ij"))
    fine_xy = (xy[top][:, None, :] + np.stack([ox, oy], axis=1)[None]).reshape(-1, 2)
    fine_yaw = (yaw[top][:, None] + oa[None]).ravel()
    # a partial range's coarse yaws lie in [lo, hi] unwrapped: its fine ones stay inside it
    fine_yaw = _wrap(fine_yaw) if hi - lo >= 2.0 * math.pi - 1e-9 else np.clip(fine_yaw, lo, hi)
    keep = points_in_polygon(fine_xy, region) & problem.free(fine_xy, fine_yaw)
    fine_xy, fine_yaw = fine_xy[keep], fine_yaw[keep]
    st.fine_bases = fine_xy.shape[0]
    if not fine_xy.shape[0]:
        return none
    return fine_xy, fine_yaw, problem.score(fine_xy, fine_yaw, st)


def _verify_in_order(
    problem: _Problem,
    placements: list[Placement],
    floor_obstacles: tuple[Box, ...],
    obstacles: tuple[Obstacle, ...],
    target: Obstacle | None,
    mount: float,
    st: PlacementStatistics,
) -> int | None:
    """Verify the ranked placements best first until one passes (each is replaced by its checked
    copy); its rank, or None when none did within ``verify_candidates`` and the time budget."""
    for rank, placement in enumerate(placements[: problem.options.verify_candidates]):
        if problem.clock.left() <= 0.0:
            st.budget_exhausted = True
            return None
        checked = _verify(problem, placement, floor_obstacles, obstacles, target, mount, problem.clock, st)
        placements[rank] = checked
        if checked.verified:
            return rank
    return None


def _separated(
    xy: FloatArray, yaw: FloatArray, scores: FloatArray, min_sep: float, yaw_sep: float, n: int
) -> list[int]:
    """Indices of up to ``n`` bases by decreasing score, each ``min_sep`` [m] or ``yaw_sep`` [rad] from
    those before it; bases of score 0 are never chosen."""
    order = np.argsort(-scores, kind="stable")
    order = order[scores[order] > 0.0]
    chosen: list[int] = []
    for i in order.tolist():
        if chosen:
            c = np.asarray(chosen)
            near = np.linalg.norm(xy[c] - xy[i], axis=1) < min_sep
            same = np.abs(_wrap(yaw[c] - yaw[i])) < yaw_sep
            if (near & same).any():
                continue
        chosen.append(i)
        if len(chosen) >= n:
            break
    return chosen


def _placement(problem: _Problem, xy: FloatArray, yaw: float, score: float, P: FloatArray) -> Placement:
    T_map_mobile = mobile_poses(xy[None], np.array([yaw]))[0]
    order = np.argsort(-P, kind="stable")
    order = order[P[order] > 0.0]
    return Placement(
        x=float(xy[0]),
        y=float(xy[1]),
        yaw=float(_wrap(np.array([yaw]))[0]),
        score=float(score),
        T_map_mobile=T_map_mobile,
        T_map_base=T_map_mobile @ problem.T_mobile_base,
        grasps=order.astype(np.int64),
        probabilities=P[order],
    )


def _moved(ob: Obstacle, T: FloatArray) -> Obstacle:
    """``ob`` with its pose premultiplied by ``T`` (map -> arm base frame)."""
    return dataclasses.replace(ob, T_base_obj=T @ ob.T_base_obj)


def verification_scene(
    base: MobileBaseSpec,
    T_map_mobile: FloatArray,
    T_map_base: FloatArray,
    mount_height: float,
    obstacles: tuple[Obstacle, ...],
    reach: float | None = None,
) -> Scene:
    """The arm's scene at one base, in its base frame: ``obstacles`` (map frame), the floor under the
    base (a slab whose top is z = 0) and the mobile base's own body (its footprint up to
    ``BODY_GAP`` below the mount). With ``reach`` [m], obstacles wholly farther than that from the
    arm's base are left out (they cannot touch the arm, and a map holds far more than one base sees)."""
    T_base_map = np.asarray(np.linalg.inv(T_map_base), dtype=np.float64)
    if reach is not None:
        p = T_map_base[:3, 3]
        obstacles = tuple(
            ob for ob in obstacles if np.linalg.norm(ob.T_base_obj[:3, 3] - p) - ob.bounding_radius <= reach
        )
    floor = np.eye(4)
    floor[:3, 3] = [T_map_mobile[0, 3], T_map_mobile[1, 3], -0.05]
    extra: list[Obstacle] = [Box(np.array([6.0, 6.0, 0.1]), floor, name="floor")]
    height = mount_height - BODY_GAP
    if height > 0.0:
        body = T_map_mobile.copy()
        body[2, 3] = height / 2.0
        fp = base.footprint
        if fp.type == "circle":
            assert fp.radius is not None
            extra.append(Cylinder(fp.radius, height, body, name="mobile_base"))
        else:
            assert fp.size_x is not None and fp.size_y is not None
            extra.append(Box(np.array([fp.size_x, fp.size_y, height]), body, name="mobile_base"))
    return Scene(tuple(_moved(ob, T_base_map) for ob in (*obstacles, *extra)))


def _verify(
    problem: _Problem,
    placement: Placement,
    floor_obstacles: tuple[Box, ...],
    obstacles: tuple[Obstacle, ...],
    target: Obstacle | None,
    mount: float,
    clock: CallClock,
    st: PlacementStatistics,
) -> Placement:
    opts = problem.options
    scene = verification_scene(
        problem.base,
        placement.T_map_mobile,
        placement.T_map_base,
        mount,
        (*floor_obstacles, *obstacles),
        reach=problem.robot.reach_radius() + 0.1,
    )
    T_base_map = np.asarray(np.linalg.inv(placement.T_map_base), dtype=np.float64)
    grasps = placement.grasps[: opts.verify_grasps]
    T_base_tcp = T_base_map[None] @ problem.T_map_tcp[grasps]
    target_here = None if target is None else _moved(target, T_base_map)
    # the scene's floor slab and base body are this function's, not the caller's: room for them in the
    # bound the checker holds the scene to (the caller's obstacles alone are bounded by the caller)
    limits = opts.plan.collision.limits
    own = limits.model_copy(update={"max_obstacles": limits.max_obstacles + VERIFICATION_EXTRAS})
    collision_opts = opts.plan.collision.model_copy(update={"limits": own})
    plan_opts = opts.plan.model_copy(update={"seed": opts.seed, "collision": collision_opts})
    reached, pst = reach_grasp(
        problem.robot, scene, T_base_tcp, problem.robot.home, plan_opts, target=target_here, clock=clock
    )
    st.verified_bases += 1
    st.ik_calls += pst.ik_calls
    st.budget_exhausted |= pst.budget_exhausted
    if reached is None:
        return dataclasses.replace(placement, verified=False)
    path = reached.approach_path
    verification = Verification(
        grasp_index=int(grasps[reached.index]),
        q_goal=reached.q_goal,
        q_pregrasp=path[0] if path.shape[0] > 1 else None,
        approach=reached.approach,
        pregrasp_offset=reached.pregrasp_offset,
    )
    return dataclasses.replace(placement, verified=True, verification=verification)


def _score_grid(
    xs: FloatArray, ys: FloatArray, res: float, cell_of: IntArray, scores: FloatArray, yaw: FloatArray
) -> ScoreGrid:
    n = xs.size * ys.size
    best = np.zeros(n)
    best_yaw = np.zeros(n)
    free = np.zeros(n, dtype=bool)
    in_grid = cell_of < n  # the centroid stand-in of a thin region is not a grid cell
    cells, sc, yw = cell_of[in_grid], scores[in_grid], yaw[in_grid]
    order = np.lexsort((sc, cells))  # by cell, then by score: each cell's best is its last entry
    last = order[np.r_[cells[order][1:] != cells[order][:-1], True]] if order.size else order
    best[cells[last]], best_yaw[cells[last]], free[cells[last]] = sc[last], yw[last], True
    return ScoreGrid(float(xs[0]), float(ys[0]), res, xs.size, ys.size, best, _wrap(best_yaw), free)
