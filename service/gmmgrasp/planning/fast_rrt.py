"""Compiled RRT-Connect: the whole search loop in one numba kernel, spheres first, coal when unsure.

OMPL's RRT-Connect (``planning.rrt``) calls back into Python for every state it checks; that call,
the NumPy conversion and coal cost ~19 us a state, and a hard MotionBenchMaker problem needs
thousands. Here the sampling, the nearest-neighbour search, the extension and connection steps, the
motion checks and the path simplification all run in one compiled kernel, and a state is checked by
the checker's sphere kernel (``collision.spheres``, ~1 us) compiled into the same loop. A state the
spheres cannot clear is "in collision" when a witness point on a robot geometry's surface lies inside
a solid obstacle (most colliding states in a cage); only the rest ("maybe": about one free state in
ten, most of them close to an obstacle or to the arm itself) goes to coal, through a numba
``objmode`` block (~4 us of overhead on top of coal). Verdicts are the checker's: the spheres
enclose the robot's collision geometry and the witnesses lie on it, so both answers are coal's.

The algorithm is OMPL's RRT-Connect (Kuffner and LaValle, 2000), as ``og.RRTConnect`` runs it, but
for which tree grows:

* two trees, one rooted at the start, one rooted at **every goal** (a multi-root tree: a path to any
  goal solves the problem; ``add_goal`` plants one more root between tries);
* each iteration samples a state uniformly in the joint box, extends the current tree towards it by
  at most ``range`` (L2; ``DEFAULT_RANGE`` unless the options set one), then grows the other tree
  towards the new state step by step until it is reached (solved) or blocked; the next iteration
  extends the tree with fewer nodes (the balanced variant of the same paper; OMPL swaps the trees
  every iteration), so a goal tree trapped in a cage or a bin is not starved;
* a motion is valid when every state on it, at most ``resolution`` [rad] apart in every joint
  (``collision.checker.interpolate``'s states), is free; its far end is checked first, then the
  interior coarse to fine.

The path is then simplified in the kernel: vertex reduction (from each vertex, the first in straight
sight of the last later vertex, the one half way there, a quarter, ...), then random shortcuts
between points on the path (as OMPL's ``shortcutPath``), each new segment checked the same way.
Finally **the checker re-checks every state of the returned path** outside the kernel
(``CollisionChecker.first_collision_on_path``: the sphere filter clears a state only when the spheres,
which provably enclose every collision mesh, keep the margin plus ``spheres.TOLERANCE``; every other
state goes to coal, the exact mesh check); a path that fails it is not returned (``verify_failed``;
never seen, it would mean a bug in the kernel). A coal-only re-check of every state was tried: it cost
~8 ms of a ~30 ms median plan and never disagreed (``coal_first_collision_on_path`` remains for tests
and the benches). Without a margin to obstacles (``FINE_CHECK_BELOW``), the path is
also checked at ``FINE_RESOLUTION`` with the checker's own verdicts: a collision thinner than the
resolution between two checked states restarts the trees (``fine_rejections``).

Trees live in the session's arrays, so ``solve(t)`` continues where the last try stopped, like
``rrt.RRTConnectSession``, which this class can replace (same ``JointPath`` answers). Random numbers
come from a per-session xorshift64* stream (``seed``), so one session's answers do not depend on any
other planner in the process. Nearest neighbours are found by a linear scan (the trees of a
problem solved in a few ms hold tens to a few thousand nodes; the scan costs ~1 us per hundred nodes).
"""

from __future__ import annotations

import dataclasses
import itertools
import math
import threading
import time
import weakref
from collections.abc import Callable
from typing import Literal

import numpy as np
import numpy.typing as npt
from numba import njit, objmode

from gmmgrasp.collision.checker import CollisionChecker
from gmmgrasp.collision.spheres import (
    _HI_G,
    _HI_O,
    _HI_P,
    _certainly_colliding,
    _certainly_free,
    _h,
    _uncertain_pairs,
)
from gmmgrasp.errors import InvalidInputError
from gmmgrasp.planning.rrt import JointPath, PathStatus, RRTConnectOptions
from gmmgrasp.robots.model import Robot

FloatArray = npt.NDArray[np.float64]

#: Nodes per tree before the session stops growing it (answers ``timeout`` from then on).
DEFAULT_CAPACITY = 50_000
#: Extension length when ``options.range`` is 0, [rad] (L2). OMPL's default, 0.2 x the joint box's
#: diagonal (2.6 rad on the Panda), took twice the time in MotionBenchMaker cages and 1.5-2x the
#: checks on shelves and tables; 0.35-0.7 were alike.
DEFAULT_RANGE = 0.6
#: Random shortcut attempts after vertex reduction.
SHORTCUT_ATTEMPTS = 32
#: Without a margin of at least this [m] between robot and obstacles, a returned path is also checked
#: at ``FINE_RESOLUTION`` [rad] (the independent validators' step): on MotionBenchMaker, 2 of 41 paths
#: planned at 0.02 rad without padding hid a collision between checked states; none with 3 mm.
FINE_CHECK_BELOW = 0.003
FINE_RESOLUTION = 0.005
#: The kernel reads the clock (an ``objmode`` call) once every this many iterations.
CLOCK_EVERY = 16

# Kernel answers.
_SOLVED = 0
_TIMEOUT = 1
_FULL = 2

# stats slots
_ST_CHECKS, _ST_COAL, _ST_ITER, _ST_SIMPLIFY_CHECKS = 0, 1, 2, 3

#: Whether a shortcut through a state the spheres cannot clear is checked by coal (True) or given up
#: (False: shortcuts keep the spheres' margin, and simplification, which tries dozens of them near
#: obstacles, costs no coal call; measured on MotionBenchMaker: simplification fell from ~5 to ~1 ms
#: of a median plan, path length within noise, see bench/mbm.py --mode motion).
SIMPLIFY_ASKS_COAL = False

# -- the coal callback, reached from the kernel through objmode -------------------------------------

#: Per live session: ``q -> free`` by coal under the session's target rule. numba cannot take a Python
#: callable as an argument of a nopython function, so the kernel passes the session's slot number
#: into an ``objmode`` block that looks the callable up here.
_COAL: dict[int, Callable[[FloatArray, npt.NDArray[np.int64] | None], bool]] = {}
_slots = itertools.count(1)


def _coal_free(slot: int, q: FloatArray, codes: npt.NDArray[np.int64], n: int) -> bool:
    return _COAL[slot](q, codes[:n] if n >= 0 else None)


def _clock() -> float:
    return time.perf_counter()


# no nogil: the objmode blocks take the GIL back anyway (numba warns that nogil is moot)
_jit = njit(cache=True, error_model="numpy")


@_jit
def _next(rng):  # type: ignore[no-untyped-def]  # numba kernel: numba infers the types
    """xorshift64* (Vigna 2016): the next float in [0, 1) from the state ``rng[0]`` (uint64)."""
    x = rng[0]
    x ^= x >> np.uint64(12)
    x ^= x << np.uint64(25)
    x ^= x >> np.uint64(27)
    rng[0] = x
    r = x * np.uint64(2685821657736338717)
    return float(r >> np.uint64(11)) * (1.0 / 9007199254740992.0)


@_jit
def _state_free(q, frec, irec, use_spheres, hand_contact, slot, stats):  # type: ignore[no-untyped-def]  # numba kernel: numba infers the types
    stats[_ST_CHECKS] += 1
    if use_spheres:
        if _certainly_free(q, frec, irec, hand_contact):
            return True
        if _certainly_colliding(frec, irec, hand_contact):  # a surface witness inside an obstacle
            return False
    if slot <= 0:  # no coal behind this check: a state the spheres cannot clear counts as blocked
        return False
    stats[_ST_COAL] += 1
    if use_spheres:  # coal on the pairs the spheres could not clear, and only those
        codes = np.empty(_h(irec, _HI_G) * _h(irec, _HI_O) + _h(irec, _HI_P), dtype=np.int64)
        n = _uncertain_pairs(frec, irec, hand_contact, codes)
    else:  # every pair
        codes = np.empty(0, dtype=np.int64)
        n = -1
    with objmode(free="boolean"):
        free = _coal_free(slot, q, codes, n)
    return free


@_jit
def _motion_free(a, b, check_a, res, frec, irec, use_spheres, hand_contact, slot, stats, q):  # type: ignore[no-untyped-def]  # numba kernel: numba infers the types
    """Every state of ``interpolate(a, b, res)`` free (``a`` itself only if ``check_a``); ``q`` scratch.

    The far end first, then the interior in bisection order (every odd multiple of ``s`` for ``s``
    halving from the largest power of two below ``n``), so a blocked middle is found early. Interior
    states are computed from the lexicographically smaller end (``checker.path_states``' rule), so a
    segment gives the same states bit for bit in either direction: the re-check of a path meets the
    states coal cleared here, goal-tree edges (walked backwards in the path) included.
    """
    dof = a.shape[0]
    dmax = 0.0
    rev = False
    decided = False
    for j in range(dof):
        dmax = max(dmax, abs(b[j] - a[j]))
        if not decided and a[j] != b[j]:
            rev = a[j] > b[j]
            decided = True
    n = max(math.ceil(dmax / res), 1)
    if not _state_free(b, frec, irec, use_spheres, hand_contact, slot, stats):
        return False
    if check_a and not _state_free(a, frec, irec, use_spheres, hand_contact, slot, stats):
        return False
    s = 1
    while s * 2 < n:
        s *= 2
    while s >= 1:
        i = s
        while i < n:
            if (i // s) % 2 == 1:
                if rev:
                    t = (n - i) / n
                    for j in range(dof):
                        q[j] = b[j] + t * (a[j] - b[j])
                else:
                    t = i / n
                    for j in range(dof):
                        q[j] = a[j] + t * (b[j] - a[j])
                if not _state_free(q, frec, irec, use_spheres, hand_contact, slot, stats):
                    return False
            i += s
        s //= 2
    return True


@_jit
def _nearest(nodes, count, q):  # type: ignore[no-untyped-def]  # numba kernel: numba infers the types
    best = 0
    best_d = np.inf
    dof = q.shape[0]
    for i in range(count):
        d = 0.0
        for j in range(dof):
            e = nodes[i, j] - q[j]
            d += e * e
            if d >= best_d:
                break
        if d < best_d:
            best_d = d
            best = i
    return best, math.sqrt(best_d)


# grow() answers
_TRAPPED = 0
_ADVANCED = 1
_REACHED = 2


@_jit
def _grow(  # type: ignore[no-untyped-def]  # numba kernel: numba infers the types
    t,
    q,
    nodes,
    parent,
    counts,
    rng_range,
    res,
    frec,
    irec,
    use_spheres,
    hand_contact,
    slot,
    stats,
    qnew,
    scratch,
):
    """Extend tree ``t`` towards ``q`` by at most ``rng_range``; the new node index in ``counts`` order."""
    cap = nodes.shape[1]
    if counts[t] >= cap:
        return _TRAPPED
    near, d = _nearest(nodes[t], counts[t], q)
    reach = d <= rng_range
    dof = q.shape[0]
    if reach:
        for j in range(dof):
            qnew[j] = q[j]
    else:
        f = rng_range / d
        for j in range(dof):
            qnew[j] = nodes[t, near, j] + f * (q[j] - nodes[t, near, j])
    if not _motion_free(
        nodes[t, near], qnew, False, res, frec, irec, use_spheres, hand_contact, slot, stats, scratch
    ):
        return _TRAPPED
    k = counts[t]
    for j in range(dof):
        nodes[t, k, j] = qnew[j]
    parent[t, k] = near
    counts[t] = k + 1
    return _REACHED if reach else _ADVANCED


@_jit
def rrt_connect_kernel(  # type: ignore[no-untyped-def]  # numba kernel: numba infers the types
    nodes,
    parent,
    counts,
    lo,
    hi,
    rng,
    rng_range,
    res,
    frec,
    irec,
    use_spheres,
    hand_contact,
    slot,
    stats,
    deadline,
    ends,
):
    """Grow both trees until they connect (``_SOLVED``, ``ends`` = the two joined nodes), the clock
    passes ``deadline`` (``_TIMEOUT``) or a tree is full (``_FULL``)."""
    dof = lo.shape[0]
    qrand = np.empty(dof)
    qnew = np.empty(dof)
    scratch = np.empty(dof)
    cap = nodes.shape[1]
    t = 0 if counts[0] <= counts[1] else 1  # the smaller tree grows (see the loop's end)
    while True:
        if stats[_ST_ITER] % CLOCK_EVERY == 0:
            with objmode(now="float64"):
                now = _clock()
            if now > deadline:
                return _TIMEOUT
        if counts[0] >= cap or counts[1] >= cap:
            return _FULL
        stats[_ST_ITER] += 1
        for j in range(dof):
            qrand[j] = lo[j] + _next(rng) * (hi[j] - lo[j])
        o = 1 - t
        if (
            _grow(
                t,
                qrand,
                nodes,
                parent,
                counts,
                rng_range,
                res,
                frec,
                irec,
                use_spheres,
                hand_contact,
                slot,
                stats,
                qnew,
                scratch,
            )
            != _TRAPPED
        ):
            new = counts[t] - 1
            target = nodes[t, new].copy()
            g = _ADVANCED
            while g == _ADVANCED:
                g = _grow(
                    o,
                    target,
                    nodes,
                    parent,
                    counts,
                    rng_range,
                    res,
                    frec,
                    irec,
                    use_spheres,
                    hand_contact,
                    slot,
                    stats,
                    qnew,
                    scratch,
                )
            if g == _REACHED:
                ends[t] = new
                ends[o] = counts[o] - 1
                return _SOLVED
        # the next iteration grows the smaller tree (Kuffner and LaValle's balanced variant): a goal
        # deep in a cage or a bin grows few nodes, and would otherwise get half the iterations but
        # reach the opening last (MBM motion: 1/3 of the checks in cages, p95 halved elsewhere)
        t = o if counts[o] == counts[t] else (0 if counts[0] < counts[1] else 1)


@_jit
def simplify_kernel(  # type: ignore[no-untyped-def]  # numba kernel: numba infers the types
    W, res, frec, irec, use_spheres, hand_contact, slot, stats, rng, attempts, deadline
):
    """Shorten the path ``W`` ``(K, dof)`` (ends fixed); returns the simplified ``(K', dof)`` copy.

        Vertex reduction, then ``attempts`` random shortcuts between points uniform in arc length
        (L2), a shortcut kept when it is shorter and free: its new segment and the two pieces it leaves of
    the segments it cuts (their states differ from the ones checked before). Stops at ``deadline``.
    """
    dof = W.shape[1]
    scratch = np.empty(dof)
    # 1. from each kept vertex, a far later vertex in straight sight: the last one, else the one half
    #    way there, a quarter, ... (O(log n) checks per vertex, not O(n): each failed check near an
    #    obstacle costs coal calls)
    keep = [0]
    i = 0
    n = W.shape[0]
    while i < n - 1:
        j = i + 1
        span = n - 1 - i
        while span >= 2:
            if _motion_free(
                W[i], W[i + span], False, res, frec, irec, use_spheres, hand_contact, slot, stats, scratch
            ):
                j = i + span
                break
            span //= 2
        keep.append(j)
        i = j
    P = np.empty((len(keep), dof))
    for k in range(len(keep)):
        P[k] = W[keep[k]]
    # 2. random shortcuts
    for it in range(attempts):
        if P.shape[0] < 3:
            break
        if it % 4 == 0:
            with objmode(now="float64"):
                now = _clock()
            if now > deadline:
                break
        m = P.shape[0]
        cum = np.zeros(m)
        for k in range(1, m):
            d = 0.0
            for j in range(dof):
                e = P[k, j] - P[k - 1, j]
                d += e * e
            cum[k] = cum[k - 1] + math.sqrt(d)
        total = cum[m - 1]
        if total <= 0.0:
            break
        s1 = _next(rng) * total
        s2 = _next(rng) * total
        if s1 > s2:
            s1, s2 = s2, s1
        a = np.searchsorted(cum, s1, side="right") - 1
        b = np.searchsorted(cum, s2, side="right") - 1
        a = min(max(a, 0), m - 2)
        b = min(max(b, 0), m - 2)
        if b <= a:  # both points on one segment: nothing to cut
            continue
        ta = (s1 - cum[a]) / max(cum[a + 1] - cum[a], 1e-300)
        tb = (s2 - cum[b]) / max(cum[b + 1] - cum[b], 1e-300)
        pa = P[a] + ta * (P[a + 1] - P[a])
        pb = P[b] + tb * (P[b + 1] - P[b])
        # the cut replaces pa -> P[a+1] ... P[b] -> pb; worth it only if shorter by a hair
        old = (cum[a + 1] - s1) + (cum[b] - cum[a + 1]) + (s2 - cum[b])
        d = 0.0
        for j in range(dof):
            e = pb[j] - pa[j]
            d += e * e
        if math.sqrt(d) >= old - 1e-6:
            continue
        if not _motion_free(pa, pb, True, res, frec, irec, use_spheres, hand_contact, slot, stats, scratch):
            continue
        # the two cut segments' own states too: they are not the states their parents were checked at,
        # and the returned path must be free at exactly the states the final verifier visits
        if not _motion_free(
            P[a], pa, False, res, frec, irec, use_spheres, hand_contact, slot, stats, scratch
        ):
            continue
        if not _motion_free(
            pb, P[b + 1], False, res, frec, irec, use_spheres, hand_contact, slot, stats, scratch
        ):
            continue
        Q = np.empty((a + 1 + 2 + (m - b - 1), dof))
        r = 0
        for k in range(a + 1):
            Q[r] = P[k]
            r += 1
        Q[r] = pa
        Q[r + 1] = pb
        r += 2
        for k in range(b + 1, m):
            Q[r] = P[k]
            r += 1
        P = Q
    return P


def _path_from_trees(
    nodes: FloatArray, parent: npt.NDArray[np.int64], ends: npt.NDArray[np.int64]
) -> tuple[FloatArray, int]:
    """Start root -> ends[0] in tree 0, then ends[1] -> its root in tree 1; and that root's index."""

    def branch(t: int, k: int) -> list[int]:
        out = [k]
        while parent[t, k] >= 0:
            k = int(parent[t, k])
            out.append(k)
        return out

    a = branch(0, int(ends[0]))[::-1]
    b = branch(1, int(ends[1]))
    # the trees met at one state, a node of each: keep it once (a zero-length segment left NaN in
    # the trajectory spline through the waypoints)
    junction = 1 if np.array_equal(nodes[0, a[-1]], nodes[1, b[0]]) else 0
    W = np.concatenate([nodes[0, a], nodes[1, b[junction:]]])
    return W, b[-1]


class CompiledRRTConnect:
    """One start to many goals: RRT-Connect compiled around ``checker``'s sphere kernel and coal.

    ``checker`` decides validity under the rule ``hand_target_contact`` (set on the checker for coal
    calls; the sphere kernel is told the same rule). ``goals`` ``(k, dof)``; ``add_goal`` adds more
    between tries. ``solve(t)`` answers a ``JointPath`` like ``RRTConnectSession.solve``; the path
    ends at one of the goals (``goal_index`` after a success). Not thread-safe (the checker is not).
    """

    def __init__(
        self,
        checker: CollisionChecker,
        q_start: FloatArray,
        goals: FloatArray,
        *,
        hand_target_contact: bool = False,
        lower: FloatArray | None = None,
        upper: FloatArray | None = None,
        options: RRTConnectOptions | None = None,
        seed: int = 1,
        capacity: int = DEFAULT_CAPACITY,
        fine_resolution: float | Literal["auto"] | None = "auto",
    ) -> None:
        robot = checker.robot
        self.opts = options or RRTConnectOptions()
        self.checker = checker
        self.rule = bool(hand_target_contact)
        self.lo = np.ascontiguousarray(robot.lower if lower is None else lower, dtype=np.float64)
        self.hi = np.ascontiguousarray(robot.upper if upper is None else upper, dtype=np.float64)
        dof = robot.dof
        self.qs = np.ascontiguousarray(q_start, dtype=np.float64).reshape(-1)
        G = (
            np.ascontiguousarray(goals, dtype=np.float64).reshape(-1, dof)
            if np.size(goals)
            else np.empty((0, dof))
        )
        if self.lo.shape != (dof,) or self.hi.shape != (dof,) or self.qs.shape != (dof,):
            raise InvalidInputError(f"bounds and start must have {dof} joints")
        self.range = self.opts.range if self.opts.range > 0.0 else DEFAULT_RANGE
        self.nodes = np.empty((2, capacity, dof))
        # written as nodes are added (roots -1): no fill of the whole capacity (~0.3 ms a session)
        self.parent = np.empty((2, capacity), dtype=np.int64)
        self.parent[0, 0] = -1  # the start
        self.counts = np.zeros(2, dtype=np.int64)
        self.root_nodes: list[int] = []  # goal-tree roots (node indices), in the order added
        self.goal_of_root: list[int] = []  # per root: its index among every goal offered
        self._n_direct = 0  # roots whose straight segment from the start was checked
        self.n_goals = 0
        self.stats = np.zeros(4, dtype=np.int64)
        self.rng = np.array([((int(seed) * 0x9E3779B97F4A7C15) | 1) & 0xFFFFFFFFFFFFFFFF], dtype=np.uint64)
        self.ends = np.zeros(2, dtype=np.int64)
        spheres = checker.sphere_filter
        self._use_spheres = spheres is not None
        if spheres is not None:
            self._frec, self._irec = spheres.packed.frec, spheres.packed.irec
        else:  # the kernel never reads them
            self._frec, self._irec = np.zeros((1, 16)), np.zeros((5, 4), dtype=np.int64)
        self.slot = next(_slots)
        rule = self.rule

        def coal_free(q: FloatArray, codes: npt.NDArray[np.int64] | None) -> bool:
            checker.set_hand_target_contact(rule)
            return checker.coal_free(q) if codes is None else checker.coal_pairs_free(q, codes)

        _COAL[self.slot] = coal_free
        weakref.finalize(self, _COAL.pop, self.slot, None)
        self._start_checked: bool | None = None
        self._result: JointPath | None = None
        self.goal_index = -1
        self.tries = 0
        #: Time spent in the final re-check of the path, [s] (part of ``JointPath.simplify_time``).
        self.verify_time = 0.0
        if fine_resolution == "auto":  # a margin below FINE_CHECK_BELOW cannot hide a thin collision
            small = checker.options.padding < FINE_CHECK_BELOW
            fine_resolution = FINE_RESOLUTION if small and self.opts.resolution > FINE_RESOLUTION else None
        #: Resolution of the extra check of a returned path, [rad] (None: none), and its rejections.
        self.fine_resolution: float | None = fine_resolution
        self.fine_rejections = 0
        for g in G:
            self.add_goal(g)

    # -- goals -------------------------------------------------------------------------------------

    def add_goal(self, q_goal: FloatArray) -> int:
        """Root one more goal in the goal tree; its index (the ``goal_index`` a path to it answers), or
        ``-1`` if it was not added (out of bounds, not free, a full tree or a solved problem)."""
        q = np.ascontiguousarray(q_goal, dtype=np.float64).reshape(self.lo.shape)
        index = self.n_goals
        self.n_goals += 1
        if self._result is not None and self._result.success:
            return -1
        if not self._within(q) or not self._free(q):
            return -1
        k = int(self.counts[1])
        if k >= self.nodes.shape[1]:
            return -1
        self.nodes[1, k] = q
        self.parent[1, k] = -1
        self.counts[1] = k + 1
        self.root_nodes.append(k)
        self.goal_of_root.append(index)
        return index

    def _within(self, q: FloatArray) -> bool:
        return bool(np.all(q >= self.lo - 1e-9) and np.all(q <= self.hi + 1e-9))

    def _free(self, q: FloatArray) -> bool:
        self.stats[_ST_CHECKS] += 1
        spheres = self.checker.sphere_filter
        verdict = 2 if spheres is None else spheres.classify(q, self.rule)
        if verdict != 2:
            return verdict == 0
        self.stats[_ST_COAL] += 1
        q = np.ascontiguousarray(q, dtype=np.float64)
        if spheres is None or not np.all(np.isfinite(q)):
            return _COAL[self.slot](q, None)
        return _COAL[self.slot](q, spheres.uncertain_pairs(q, self.rule))

    @property
    def checks(self) -> int:
        """States checked so far (spheres or coal)."""
        return int(self.stats[_ST_CHECKS])

    @property
    def coal_checks(self) -> int:
        """States the spheres could not clear, checked by coal."""
        return int(self.stats[_ST_COAL])

    # -- solving -----------------------------------------------------------------------------------

    def solve(self, time_limit: float) -> JointPath:
        """Search for at most ``time_limit`` [s] more (simplification and the final re-check included).

        With no valid goal yet it answers ``invalid_goal`` (not final: ``add_goal`` may bring one).
        """
        if not time_limit > 0.0:
            raise InvalidInputError(f"time_limit must be > 0 s, got {time_limit}", field="time_limit")
        if self._result is not None:
            return self._result
        t0 = time.perf_counter()
        deadline = t0 + time_limit
        checks0, coal0 = self.checks, self.coal_checks
        self.tries += 1
        try:
            return self._solve(t0, deadline, checks0)
        finally:  # the checker's counters include the kernel's checks (plan statistics read them)
            self.checker.n_checks += self.checks - checks0
            self.checker.n_coal_checks += self.coal_checks - coal0

    def _failed(self, status: PathStatus, t0: float, checks0: int) -> JointPath:
        dof = self.lo.shape[0]
        return JointPath(
            False, status, np.empty((0, dof)), time.perf_counter() - t0, 0.0, self.checks - checks0
        )

    def _solve(self, t0: float, deadline: float, checks0: int) -> JointPath:
        dof = self.lo.shape[0]
        if self._start_checked is None:
            self._start_checked = self._within(self.qs) and self._free(self.qs)
            if self._start_checked:
                self.nodes[0, 0] = self.qs
                self.counts[0] = 1
        if not self._start_checked:
            self._result = self._failed("invalid_start", t0, checks0)
            return self._result
        if not self.root_nodes:
            return self._failed("invalid_goal", t0, checks0)
        rule_args = (self._frec, self._irec, self._use_spheres, self.rule, self.slot, self.stats)
        # each goal's straight segment from the start, once, before any tree grows towards it
        while self.opts.try_direct and self._n_direct < len(self.root_nodes):
            if time.perf_counter() > deadline:
                return self._failed("timeout", t0, checks0)
            r = self._n_direct
            self._n_direct += 1
            q_goal = self.nodes[1, self.root_nodes[r]]
            if _motion_free(self.qs, q_goal, False, self.opts.resolution, *rule_args, np.empty(dof)):
                W = np.stack([self.qs, q_goal])
                done = self._finish(W, self.goal_of_root[r], "direct", t0, checks0, deadline)
                if done is not None:
                    return done
        while True:
            status = rrt_connect_kernel(
                self.nodes,
                self.parent,
                self.counts,
                self.lo,
                self.hi,
                self.rng,
                self.range,
                self.opts.resolution,
                *rule_args,
                deadline,
                self.ends,
            )
            if status != _SOLVED:
                return self._failed("timeout", t0, checks0)
            W, root = _path_from_trees(self.nodes, self.parent, self.ends)
            r = self.root_nodes.index(root)
            done = self._finish(W, self.goal_of_root[r], "exact", t0, checks0, deadline)
            if done is not None:
                return done
            self._restart_trees()  # the fine check found a thin collision: search afresh

    def _restart_trees(self) -> None:
        """Drop every node but the start and the goal roots (an edge of the trees let a collision through
        between its checked states)."""
        roots = self.nodes[1, self.root_nodes].copy()
        self.counts[0] = 1
        self.nodes[1, : len(roots)] = roots
        self.parent[1, : len(roots)] = -1
        self.counts[1] = len(roots)
        self.root_nodes = list(range(len(roots)))

    def _finish(
        self, W: FloatArray, goal: int, status: PathStatus, t0: float, checks0: int, deadline: float
    ) -> JointPath | None:
        """Simplify, verify and answer; ``None`` when the fine check rejects the path (search on)."""
        t_s = time.perf_counter()
        if self.opts.simplify and W.shape[0] > 2:
            # bounded by SHORTCUT_ATTEMPTS (so a seed gives one path whatever the machine's load) and
            # by the try's deadline, not by ``options.simplify_time``
            simplify_deadline = deadline
            W = simplify_kernel(
                np.ascontiguousarray(W),
                self.opts.resolution,
                self._frec,
                self._irec,
                self._use_spheres,
                self.rule,
                -self.slot if self._use_spheres and not SIMPLIFY_ASKS_COAL else self.slot,
                self.stats,
                self.rng,
                SHORTCUT_ATTEMPTS,
                simplify_deadline,
            )
        W = np.array(W)
        W[0] = self.qs
        t_v = time.perf_counter()
        self.checker.set_hand_target_contact(self.rule)
        # the re-check of the path as returned, outside the kernel: every state of every segment at
        # the resolution, by the checker (spheres that enclose the meshes clear a state only with
        # TOLERANCE to spare, coal decides the rest; a coal-only pass cost 3/4 of a typical plan)
        bad = self.checker.first_collision_on_path(W, self.opts.resolution)
        # without a margin, a collision thinner than the resolution can hide between checked states:
        # the same path at the fine resolution (the checker's own verdicts, spheres first)
        thin = bad < 0 and self.fine_resolution is not None and not self._fine_free(W)
        self.verify_time += time.perf_counter() - t_v
        if thin:
            self.fine_rejections += 1
            return None
        if bad >= 0:
            self._result = self._failed("verify_failed", t0, checks0)
            return self._result
        simplify = time.perf_counter() - t_s
        self.goal_index = goal
        self._result = JointPath(
            True, status, W, time.perf_counter() - t0 - simplify, simplify, self.checks - checks0
        )
        return self._result

    def _fine_free(self, W: FloatArray) -> bool:
        assert self.fine_resolution is not None
        return self.checker.first_collision_on_path(W, self.fine_resolution) < 0


#: First slice of ``plan_with_margin_ladder``'s alternation, [s] (slices double).
LADDER_FIRST_SLICE = 0.02
#: Longest uninterrupted try of a search that a ``cancel`` event may stop, [s] (the kernel reads only
#: its deadline).
CANCELLABLE_SLICE = 0.05
#: Padded search time after which the low-margin search joins the alternation, [s].
LADDER_BARE_AFTER = 0.1
#: The low rung's margin, [m]: small enough for narrow openings, and with the fine check it keeps
#: paths clear of contacts that fall between checked states (MotionBenchMaker: one cage path without
#: any margin touched a bar between the fine check's states, found by the python-fcl validator).
LADDER_LOW_PADDING = 0.001


class MarginLadder:
    """Compiled RRT-Connect that keeps ``checker``'s margin while it can, and drops it when it must.

    The search first keeps the padded checker's margin; once it has had ``LADDER_BARE_AFTER`` [s]
    without a path, a second search with a margin of only ``LADDER_LOW_PADDING`` joins (a narrow
    passage, such as a cage's opening, may be open only then; a goal closer than that to an obstacle
    is skipped by it) and the two alternate within every ``solve``, each keeping
    its trees, in slices of ``LADDER_FIRST_SLICE`` doubling each round, the padded one first. The
    low rung's paths pass the fine check (``FINE_RESOLUTION``). Both follow ``checker``'s
    target rule (``hand_target_contact``). Without padding it is one search. ``add_goal`` and
    ``goal_index`` as on ``CompiledRRTConnect``; ``margin`` [m] is the margin the path kept.
    """

    def __init__(
        self,
        checker: CollisionChecker,
        q_start: FloatArray,
        goals: FloatArray,
        *,
        hand_target_contact: bool,
        lower: FloatArray | None = None,
        upper: FloatArray | None = None,
        options: RRTConnectOptions | None = None,
        seed: int = 1,
    ) -> None:
        self.rule, self.lower, self.upper, self.options = hand_target_contact, lower, upper, options
        self.checker = checker
        self.q_start = q_start
        self.seed = seed
        self.goals: list[FloatArray] = []
        self.padded = self._session(checker, seed)
        self.bare: CompiledRRTConnect | None = None
        self.active: list[CompiledRRTConnect] = [self.padded]
        self.padded_time = 0.0
        self.slice = LADDER_FIRST_SLICE
        self.margin = checker.options.padding
        #: The checker (and so the margin) the returned path was found with: re-check what follows
        #: from the path (its smoothing) with it.
        self.path_checker = checker
        self.goal_index = -1
        self._result: JointPath | None = None
        for g in np.asarray(goals, dtype=np.float64).reshape(-1, checker.robot.dof):
            self.add_goal(g)

    def add_goal(self, q_goal: FloatArray) -> int:
        """Root one more goal in every search's goal tree (a search skips a goal not free under its
        margin, or out of bounds); its index, which ``goal_index`` answers when a path ends there."""
        index = len(self.goals)
        self.goals.append(np.array(q_goal, dtype=np.float64))
        for session in (self.padded, self.bare):
            if session is not None:
                session.add_goal(q_goal)
        return index

    def _session(self, checker: CollisionChecker, seed: int) -> CompiledRRTConnect:
        empty = np.empty((0, checker.robot.dof))
        return CompiledRRTConnect(
            checker, self.q_start, empty, hand_target_contact=self.rule, lower=self.lower, upper=self.upper,
            options=self.options, seed=seed,
        )  # fmt: skip

    def _join_bare(self) -> None:
        low = min(LADDER_LOW_PADDING, self.checker.options.padding)
        bare_options = self.checker.options.model_copy(
            update={"padding": low, "self_padding": min(low, self.checker.options.self_padding)}
        )
        c = self.checker
        self.bare = self._session(
            CollisionChecker(c.robot, c.scene, target=c.target, options=bare_options), self.seed + 1
        )
        for g in self.goals:
            self.bare.add_goal(g)
        self.active.append(self.bare)

    def solve(self, time_limit: float, cancel: threading.Event | None = None) -> JointPath:
        """Search for at most ``time_limit`` [s] more, alternating as the class docstring says; with a
        ``cancel`` event, in slices of at most ``CANCELLABLE_SLICE``, returning once it is set."""
        if self._result is not None:
            return self._result
        t_end = time.perf_counter() + time_limit
        checks, planning, simplify = 0, 0.0, 0.0
        path = JointPath(False, "timeout", np.empty((0, self.checker.robot.dof)), 0.0, 0.0, 0)

        def total(p: JointPath) -> JointPath:
            return dataclasses.replace(
                p, planning_time=planning, simplify_time=simplify, validity_checks=checks
            )

        padded_margin = self.checker.options.padding > 0.0
        while True:
            if self.bare is None and padded_margin and self.padded_time >= LADDER_BARE_AFTER:
                self._join_bare()
            if not self.active:
                return total(path)
            no_goal = 0
            for session in list(self.active):
                left = t_end - time.perf_counter()
                if left <= 0.0 or (cancel is not None and cancel.is_set()):
                    return total(path)
                path = session.solve(min(self.slice, left, CANCELLABLE_SLICE if cancel else left))
                checks += path.validity_checks
                planning += path.planning_time
                simplify += path.simplify_time
                if path.success:
                    self.margin = session.checker.options.padding
                    self.path_checker = session.checker
                    self.goal_index = session.goal_index
                    self._result = total(path)
                    return self._result
                if session is self.padded:
                    self.padded_time += path.planning_time + path.simplify_time
                if path.status == "invalid_goal":  # no goal free under this margin (yet)
                    no_goal += 1
                    if session is self.padded:
                        self.padded_time = max(self.padded_time, LADDER_BARE_AFTER)
                elif path.status != "timeout":  # the start is not free under it: final
                    self.active.remove(session)
            if no_goal == len(self.active) and (self.bare is not None or not padded_margin):
                return total(path)  # not final: add_goal may bring a goal
            self.slice *= 2.0


def plan_with_margin_ladder(
    checker: CollisionChecker,
    q_start: FloatArray,
    goals: FloatArray,
    time_limit: float,
    *,
    lower: FloatArray | None = None,
    upper: FloatArray | None = None,
    options: RRTConnectOptions | None = None,
    seed: int = 1,
    cancel: threading.Event | None = None,
) -> tuple[JointPath, float]:
    """One ``MarginLadder`` search to any of ``goals``: the path and the margin it kept [m]."""
    ladder = MarginLadder(
        checker, q_start, goals, hand_target_contact=checker.hand_target_contact, lower=lower, upper=upper,
        options=options, seed=seed,
    )  # fmt: skip
    path = ladder.solve(time_limit, cancel)
    return path, ladder.margin


def warm_up(robot: Robot) -> None:
    """Compile (or load from numba's on-disk cache) every kernel of this module with the argument types
    the planners use, on one small problem in an empty scene: ~12 s the first time on a fresh clone,
    well under a second once cached. Call it before serving so no request pays for it."""
    checker = CollisionChecker(robot)
    q0 = robot.home.copy()
    q1 = np.clip(q0 + 0.3, robot.lower, robot.upper)
    opts = RRTConnectOptions(try_direct=False)
    CompiledRRTConnect(checker, q0, q1[None], options=opts).solve(1.0)
    # the simplifier runs only on paths of 3 or more waypoints: call it once directly
    session = CompiledRRTConnect(checker, q0, q1[None], options=opts)
    simplify_kernel(
        np.stack([q0, 0.5 * (q0 + q1), q1]),
        opts.resolution,
        session._frec,
        session._irec,
        session._use_spheres,
        False,
        session.slot,
        session.stats,
        session.rng,
        SHORTCUT_ATTEMPTS,
        time.perf_counter() + 1.0,
    )
    # the checker's own path: the pairs the spheres cannot clear (uncertain_pairs_kernel), which only
    # states near an obstacle reach, so the empty scene above never calls it
    spheres = checker.sphere_filter
    if spheres is not None:
        spheres.uncertain_pairs(q0, False)
