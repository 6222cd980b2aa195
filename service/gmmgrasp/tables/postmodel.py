"""A table's post-model (format 3): boosted trees that correct the interpolated P by where the pose is.

The per-voxel mixtures cannot resolve every orientation boundary, and one monotone map per voxel class
cannot fix what they miss: panda's side grasps have a thin unreachable slab in orientation (a hand
pointing straight out from the first joint, level or a little up) that every voxel there smooths over
(side-grasp AUC 0.89, 2 % of P >= 0.9 unreachable), and the maps leave reliability bins 0.12-0.39 off
the diagonal because the right map differs by region and approach. The information is in the pose:
where it is relative to the arm's first joint and how the hand points there. A post-model is a
gradient-boosted classifier (scikit-learn's ``HistGradientBoostingClassifier``) over

* ``logit(P)``, the calibrated, interpolated P of format 2 (clipped to ``[LOGIT_CLIP, 1 - LOGIT_CLIP]``),
  with a monotone increasing constraint: a higher table P never lowers the answer;
* the position in cylinder coordinates about the first joint's origin ``center``: horizontal distance,
  height over it, azimuth;
* the TCP frame's three axes in the local (radial, tangential, up) frame at that azimuth;
* the wrist point's (``reachability.prefilter``: the TCP joint's origin, rigid in the TCP frame) margin
  to its reach bound, the cosines of the TCP axes with the direction from the reach centre to it, that
  direction's elevation, and the elbow circle's margin to its own bound. Trees split on one feature at
  a time, and these are products of position and orientation that they could only approximate in many
  splits; the reach of the arm as folded or stretched is in them (baxter_left, one trial, the same
  120,000 fit poses: uniform Brier 0.0131 -> 0.0096, P >= 0.9 unreachable 7/513 -> 5/550),

fitted with log-loss on fresh oracle-labelled poses (uniform and grasp region, their own seed stream:
never the maps' fit poses nor a report's), then a monotone map of its probability fitted on a fifth of
those poses held out of the trees (``tables.calibration.fit_table_post_model``: boosting is more
confident on its own poses than on fresh ones). ``map(sigmoid(raw))`` is served, except that P below
``SKIP_BELOW`` (0 where no corner has a model) stays as it is and a corrected P is never below
``min(P, LOW_KEEP)``, that is never below ``SKIP_BELOW`` when P is not (so that the answer stays
monotone in P across the skip). Base placement's coarse orientation lookup
(``tables.lookup``) stores the format-2 P; its exact re-scoring (``query_from_frames``) is corrected.

The model is stored as three arrays, evaluated by the compiled kernels below (the same answers as
scikit-learn's ``predict_proba`` to rounding: ``tests/unit/tables/test_postmodel.py``):

* ``post_nodes`` float64 ``(M, 5)``: per node ``feature`` (-1 for a leaf), ``threshold`` (go left when
  ``x[feature] <= threshold``), ``left``, ``right`` (node indices into the whole array) and the leaf's
  ``value``;
* ``post_roots`` int32 ``(n_trees,)``: each tree's root node; a tree's nodes run from its root to the
  next root, children after their parent (checked at load, so that a walk always ends);
* ``post_map`` float64 ``(K, 2)``: the map's knots, ascending from 0 to 1, and its non-decreasing values.

``metadata["post_model"]`` holds ``center``, ``wrist`` (the geometry of the wrist features, from the
robot's chain when fitted: ``wrist_metadata``), ``features`` (a reader serves only its own list),
``baseline`` (the raw score before any tree) and the fit's record.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, TypeGuard

import numba as nb
import numpy as np
import numpy.typing as npt

from gmmgrasp.reachability._kernels import interp_one

if TYPE_CHECKING:
    from gmmgrasp.reachability.prefilter import WristReach

FloatArray = npt.NDArray[np.float64]
BoolArray = npt.NDArray[np.bool_]
IntArray = npt.NDArray[np.int32]
Int64Array = npt.NDArray[np.int64]

FEATURES = (
    "logit_p",
    "radius",
    "height",
    "azimuth",
    *(f"{axis}_{part}" for axis in "xyz" for part in ("radial", "tangential", "up")),
    "wrist_margin",
    *(f"{axis}_along_wrist" for axis in "zxy"),
    "wrist_elevation",
    "elbow_margin",
)
N_FEATURES = len(FEATURES)
LOGIT_CLIP = 1e-6
#: P below this is served as it is, and such poses are not fitted: nearly every pose outside the reach
#: (two thirds of a uniform set) costs no tree walk. Monotone across it: a corrected P is at least
#: ``min(P, LOW_KEEP)``, never below ``SKIP_BELOW`` when P is not.
SKIP_BELOW = 1e-3
#: A corrected P is never below ``min(P, LOW_KEEP)``. It was 0.05, the maps' false-zero guard
#: (``tables.calibration.LOW_KEEP``), and that floor was the one miscalibrated bin left: poses the
#: maps rate 0.01-0.05 that the trees know to be out of reach were served up to 0.05, so the lowest
#: reliability bin predicted 0.006-0.031 where 0.0000-0.0010 were reachable (calibration test chi2
#: 89-194 on 4-10 bins; the three shipped tables, 20,000 fresh uniform and 20,000 grasp-region poses
#: each). At the skip the bin predicts 0.0005-0.0014, chi2 5-29, and FK-generated reachable
#: grasp-region poses under P 0.05 went 0 -> 0 (panda, ur5) and 6 -> 9 of 20,000 (baxter_left,
#: 0.045 %; the target is 0.1 %); no MotionBenchMaker goal or start hand pose is under 0.05 with
#: either (``bench/post_floor.py``).
LOW_KEEP = SKIP_BELOW
NODE_FIELDS = 5  # feature, threshold, left, right, value
POST_ARRAYS = ("post_nodes", "post_roots", "post_map")
#: The wrist geometry as the kernels read it (``wrist_vector``): the wrist point in the TCP frame (3), the
#: reach centre (3), the wrist bound, 1.0 when there is an elbow circle else 0.0, its centre in the TCP
#: frame (3), its unit axis in the TCP frame (3), its radius and its bound, [m].
WRIST_FIELDS = 16

#: The fit (``fit_post_model``): log-loss boosting, at most ``MAX_TREES`` trees of ``MAX_LEAVES`` leaves,
#: early stopping on a tenth of the fit poses held out. Few deep trees: a query walks every tree, and
#: 60 x 63 leaves (~480 node visits a pose) scored as 400 x 31 (~2,700) on fresh panda and baxter_left
#: poses (precision at 90 % recall, Brier and AUC within 0.003 of each other).
MAX_TREES = 60
MAX_LEAVES = 63
MAX_DEPTH = 8
#: A loaded table's trees may be at most this deep: ``complete_trees`` gives each ``2^(depth + 1)`` slots.
MAX_SERVED_DEPTH = 12
LEARNING_RATE = 0.3
MIN_LEAF_POSES = 40
L2 = 1.0


@nb.njit(cache=True, inline="always")
def _features(T: FloatArray, p: float, center: FloatArray, wrist: FloatArray, f: FloatArray) -> None:
    """The ``FEATURES`` of pose ``T`` ``(4, 4)`` with table probability ``p`` into ``f``; ``wrist``: the
    ``WRIST_FIELDS`` vector. The wrist point and the elbow circle's distance are
    ``WristReach.distance`` and ``WristReach.elbow_distance`` one pose at a time (the tests hold them to
    those)."""
    dx = T[0, 3] - center[0]
    dy = T[1, 3] - center[1]
    phi = math.atan2(dy, dx)
    c, s = math.cos(phi), math.sin(phi)
    pc = min(max(p, LOGIT_CLIP), 1.0 - LOGIT_CLIP)
    f[0] = math.log(pc) - math.log1p(-pc)
    f[1] = math.sqrt(dx * dx + dy * dy)
    f[2] = T[2, 3] - center[2]
    f[3] = phi
    for k in range(3):
        vx, vy = T[0, k], T[1, k]
        f[4 + 3 * k] = c * vx + s * vy
        f[5 + 3 * k] = c * vy - s * vx
        f[6 + 3 * k] = T[2, k]
    # the wrist point w = p + R w_tcp, its offset d from the reach centre
    d0 = T[0, 3] + T[0, 0] * wrist[0] + T[0, 1] * wrist[1] + T[0, 2] * wrist[2] - wrist[3]
    d1 = T[1, 3] + T[1, 0] * wrist[0] + T[1, 1] * wrist[1] + T[1, 2] * wrist[2] - wrist[4]
    d2 = T[2, 3] + T[2, 0] * wrist[0] + T[2, 1] * wrist[1] + T[2, 2] * wrist[2] - wrist[5]
    dn = math.sqrt(d0 * d0 + d1 * d1 + d2 * d2)
    inv = 1.0 / max(dn, 1e-9)
    f[13] = dn - wrist[6]
    for j, k in enumerate((2, 0, 1)):
        f[14 + j] = (T[0, k] * d0 + T[1, k] * d1 + T[2, k] * d2) * inv
    f[17] = d2 * inv
    f[18] = 0.0
    if wrist[7] > 0.0:
        # the elbow circle's centre o = p + R o_tcp and axis a = R a_tcp; e = reach centre - o
        e0 = wrist[3] - (T[0, 3] + T[0, 0] * wrist[8] + T[0, 1] * wrist[9] + T[0, 2] * wrist[10])
        e1 = wrist[4] - (T[1, 3] + T[1, 0] * wrist[8] + T[1, 1] * wrist[9] + T[1, 2] * wrist[10])
        e2 = wrist[5] - (T[2, 3] + T[2, 0] * wrist[8] + T[2, 1] * wrist[9] + T[2, 2] * wrist[10])
        a0 = T[0, 0] * wrist[11] + T[0, 1] * wrist[12] + T[0, 2] * wrist[13]
        a1 = T[1, 0] * wrist[11] + T[1, 1] * wrist[12] + T[1, 2] * wrist[13]
        a2 = T[2, 0] * wrist[11] + T[2, 1] * wrist[12] + T[2, 2] * wrist[13]
        along = e0 * a0 + e1 * a1 + e2 * a2
        q0, q1, q2 = e0 - along * a0, e1 - along * a1, e2 - along * a2
        across = math.sqrt(q0 * q0 + q1 * q1 + q2 * q2)
        f[18] = math.hypot(along, across - wrist[14]) - wrist[15]


@nb.njit(cache=True, inline="always")
def _walk_block(
    F: FloatArray, n: int, feature: IntArray, threshold: FloatArray, leaf: FloatArray, baseline: float,
    map_x: FloatArray, map_y: FloatArray, idx: Int64Array, out: FloatArray,
) -> None:  # fmt: skip
    """``out[r] = map(sigmoid(raw score))`` of feature rows ``F[:n]``. Each tree is a complete binary tree
    of the same depth ``D`` (``complete_trees``: node ``i``'s children at ``2 i + 1`` and ``2 i + 2``,
    a leaf above depth ``D`` carried down its left side by nodes that always go left), walked ``D``
    steps for the ``n`` rows together, the child picked by arithmetic rather than by a branch or a
    load. A walk one pose at a time stalls on a mispredicted branch at most steps (~10 ns a node visit
    here); ``BLOCK`` independent walks keep the core busy."""
    first_leaf = leaf.shape[1] - 1
    depth, w = 0, leaf.shape[1]
    while w > 1:  # leaf.shape[1] = 2^D
        w >>= 1
        depth += 1
    for r in range(n):
        out[r] = baseline
    for t in range(feature.shape[0]):
        for r in range(n):
            idx[r] = 0
        for _ in range(depth):
            for r in range(n):
                i = idx[r]
                idx[r] = 2 * i + 1 + (F[r, feature[t, i]] > threshold[t, i])
        for r in range(n):
            out[r] += leaf[t, idx[r] - first_leaf]
    for r in range(n):
        out[r] = interp_one(1.0 / (1.0 + math.exp(-out[r])), map_x, map_y)


#: Poses walked together (``_walk_block``).
BLOCK = 16


@nb.njit(cache=True, inline="always")
def _flush(
    F: FloatArray, n: int, at: npt.NDArray[np.int64], flat: FloatArray, feature: IntArray,
    threshold: FloatArray, leaf: FloatArray, baseline: float, map_x: FloatArray, map_y: FloatArray,
    idx: Int64Array, q: FloatArray,
) -> None:  # fmt: skip
    """Walk the block's ``n`` rows and write each corrected P to ``flat[at[r]]``, never below
    ``min(P, LOW_KEEP)``."""
    _walk_block(F, n, feature, threshold, leaf, baseline, map_x, map_y, idx, q)
    for r in range(n):
        p = flat[at[r]]
        flat[at[r]] = max(q[r], min(p, LOW_KEEP))


@nb.njit(cache=True)
def features_kernel(T: FloatArray, p: FloatArray, center: FloatArray, wrist: FloatArray) -> FloatArray:
    """``FEATURES`` ``(N, N_FEATURES)`` of poses ``T`` ``(N, 4, 4)`` with table probabilities ``p``."""
    out = np.empty((T.shape[0], N_FEATURES))
    for i in range(T.shape[0]):
        _features(T[i], p[i], center, wrist, out[i])
    return out


@nb.njit(cache=True, nogil=True)
def correct_kernel(
    T: FloatArray, probability: FloatArray, center: FloatArray, wrist: FloatArray, feature: IntArray,
    threshold: FloatArray, leaf: FloatArray, baseline: float, map_x: FloatArray, map_y: FloatArray,
) -> None:  # fmt: skip
    """``probability[i]`` of pose ``T[i]`` corrected in place (module docstring)."""
    F = np.empty((BLOCK, N_FEATURES))
    at = np.empty(BLOCK, dtype=np.int64)
    idx = np.empty(BLOCK, dtype=np.int64)
    q = np.empty(BLOCK)
    n = 0
    N = T.shape[0]
    for i in range(N + 1):
        if i < N and probability[i] >= SKIP_BELOW:
            _features(T[i], probability[i], center, wrist, F[n])
            at[n] = i
            n += 1
        if n == BLOCK or (i == N and n > 0):
            _flush(F, n, at, probability, feature, threshold, leaf, baseline, map_x, map_y, idx, q)
            n = 0


@nb.njit(cache=True)
def raw_kernel(
    T: FloatArray, probability: FloatArray, center: FloatArray, wrist: FloatArray, feature: IntArray,
    threshold: FloatArray, leaf: FloatArray, baseline: float, map_x: FloatArray, map_y: FloatArray,
) -> None:  # fmt: skip
    """``probability[i]``: the mapped trees' output for pose ``T[i]`` at that table P (no skip, no floor;
    for fitting the map)."""
    F = np.empty((1, N_FEATURES))
    idx = np.empty(1, dtype=np.int64)
    q = np.empty(1)
    for i in range(T.shape[0]):
        _features(T[i], probability[i], center, wrist, F[0])
        _walk_block(F, 1, feature, threshold, leaf, baseline, map_x, map_y, idx, q)
        probability[i] = q[0]


@nb.njit(cache=True, nogil=True)
def correct_frames_kernel(
    Tb: FloatArray, Tt: FloatArray, probability: FloatArray, center: FloatArray, wrist: FloatArray,
    feature: IntArray, threshold: FloatArray, leaf: FloatArray, baseline: float, map_x: FloatArray,
    map_y: FloatArray,
) -> None:  # fmt: skip
    """``probability[n, k]`` of ``T_base_tcp = Tb[n]^-1 @ Tt[k]`` (both rigid, one frame) corrected in
    place, without the ``(N, K, 4, 4)`` temporary."""
    F = np.empty((BLOCK, N_FEATURES))
    at = np.empty(BLOCK, dtype=np.int64)
    idx = np.empty(BLOCK, dtype=np.int64)
    q = np.empty(BLOCK)
    T = np.zeros((4, 4))
    T[3, 3] = 1.0
    flat = probability.reshape(-1)
    K = Tt.shape[0]
    N = flat.shape[0]
    m = 0
    for e in range(N + 1):
        if e < N and flat[e] >= SKIP_BELOW:
            nb_, k = e // K, e % K
            for r in range(3):
                T[r, 3] = 0.0
                for c in range(3):
                    T[r, 3] += Tb[nb_, c, r] * (Tt[k, c, 3] - Tb[nb_, c, 3])
                    acc = 0.0
                    for j in range(3):
                        acc += Tb[nb_, j, r] * Tt[k, j, c]
                    T[r, c] = acc
            _features(T, flat[e], center, wrist, F[m])
            at[m] = e
            m += 1
        if m == BLOCK or (e == N and m > 0):
            _flush(F, m, at, flat, feature, threshold, leaf, baseline, map_x, map_y, idx, q)
            m = 0


@dataclass(frozen=True)
class PostModel:
    """A loaded post-model: the arrays and metadata of the module docstring, checked. The kernels read
    the trees laid out complete (``complete_trees``)."""

    center: FloatArray
    #: ``WRIST_FIELDS`` (``wrist_vector``)
    wrist: FloatArray
    nodes: FloatArray
    roots: IntArray
    baseline: float
    #: ``post_map`` ``(K, 2)``: the monotone map of the trees' probability to the served one (identity
    #: until ``with_map``).
    map: FloatArray = field(default_factory=lambda: np.array([[0.0, 0.0], [1.0, 1.0]]))

    def __post_init__(self) -> None:
        d = self.__dict__  # a frozen dataclass's derived arrays, set once here
        d["_feature"], d["_threshold"], d["_leaf"] = complete_trees(self.nodes, self.roots)
        d["_map_x"] = np.ascontiguousarray(self.map[:, 0])
        d["_map_y"] = np.ascontiguousarray(self.map[:, 1])

    def with_map(self, xs: FloatArray, ys: FloatArray) -> PostModel:
        """This model with the map ``xs -> ys`` after the trees (ascending ``xs`` over [0, 1])."""
        pmap = np.c_[xs, ys].astype(np.float64)
        return PostModel(self.center, self.wrist, self.nodes, self.roots, self.baseline, pmap)

    def tree_probability(self, T: FloatArray, p: FloatArray) -> FloatArray:
        """The trees' own probability (before the map, skip and floor) of poses ``T`` at table P ``p``."""
        q = np.asarray(p, dtype=np.float64).copy()
        PostModel(self.center, self.wrist, self.nodes, self.roots, self.baseline).apply_raw(T, q)
        return q

    def apply_raw(self, T: FloatArray, probability: FloatArray) -> None:
        """``apply`` without the skip and the floor: every entry becomes the (mapped) trees' output."""
        raw_kernel(T, probability, self.center, self.wrist, *self._trees())

    def _trees(self) -> tuple[IntArray, FloatArray, FloatArray, float, FloatArray, FloatArray]:
        d = self.__dict__
        return d["_feature"], d["_threshold"], d["_leaf"], self.baseline, d["_map_x"], d["_map_y"]

    def apply(self, T: FloatArray, probability: FloatArray) -> None:
        """Correct ``probability`` ``(N,)`` of poses ``T`` ``(N, 4, 4)`` in place."""
        correct_kernel(T, probability, self.center, self.wrist, *self._trees())

    def apply_frames(self, Tb: FloatArray, Tt: FloatArray, probability: FloatArray) -> None:
        """Correct ``probability`` ``(N, K)`` of ``Tb[n]^-1 @ Tt[k]`` in place."""
        correct_frames_kernel(Tb, Tt, probability, self.center, self.wrist, *self._trees())

    def arrays(self) -> dict[str, npt.NDArray[Any]]:
        return {"post_nodes": self.nodes, "post_roots": self.roots, "post_map": self.map}

    def describe(self) -> dict[str, Any]:
        """The metadata half (``metadata["post_model"]`` without the fit record)."""
        return {
            "center": [float(c) for c in self.center],
            "wrist": wrist_metadata(self.wrist),
            "baseline": self.baseline,
            "features": list(FEATURES),
            "low_keep": LOW_KEEP,
            "trees": int(self.roots.size),
            "nodes": int(self.nodes.shape[0]),
            "map_knots": int(self.map.shape[0]),
        }


def wrist_vector(reach: WristReach) -> FloatArray:
    """The ``WRIST_FIELDS`` vector of a chain's ``WristReach`` (no elbow: its fields 0)."""
    v = np.zeros(WRIST_FIELDS)
    v[0:3], v[3:6], v[6] = reach.w_tcp, reach.center, reach.radius
    e = reach.elbow
    if e is not None:
        v[7], v[8:11], v[11:14], v[14], v[15] = 1.0, e.o_tcp, e.a_tcp, e.rho, e.radius
    return v


def wrist_metadata(v: FloatArray) -> dict[str, Any]:
    """``metadata["post_model"]["wrist"]`` of a ``WRIST_FIELDS`` vector (``wrist_from_metadata`` reads it)."""
    out: dict[str, Any] = {"w_tcp": [float(x) for x in v[0:3]], "center": [float(x) for x in v[3:6]],
                           "radius": float(v[6]), "elbow": None}  # fmt: skip
    if v[7] > 0.0:
        out["elbow"] = {"o_tcp": [float(x) for x in v[8:11]], "a_tcp": [float(x) for x in v[11:14]],
                        "rho": float(v[14]), "radius": float(v[15])}  # fmt: skip
    return out


def _vec3(x: Any) -> bool:
    return isinstance(x, list) and len(x) == 3 and all(_finite(c) for c in x)


def _finite(x: Any) -> TypeGuard[int | float]:
    return isinstance(x, int | float) and math.isfinite(x)


def _length(x: Any) -> bool:
    return _finite(x) and 0.0 <= x < 1e3


def wrist_from_metadata(meta: Any) -> FloatArray | str:
    """The ``WRIST_FIELDS`` vector of ``metadata["post_model"]["wrist"]``, or what is wrong with it."""
    bad = "metadata post_model wrist needs finite w_tcp and center [x, y, z], a radius and an elbow or null"
    if not isinstance(meta, dict) or not _vec3(meta.get("w_tcp")) or not _vec3(meta.get("center")):
        return bad
    if not _length(meta.get("radius")):
        return bad
    v = np.zeros(WRIST_FIELDS)
    v[0:3], v[3:6], v[6] = meta["w_tcp"], meta["center"], meta["radius"]
    e = meta.get("elbow")
    if e is not None:
        if not isinstance(e, dict) or not _vec3(e.get("o_tcp")) or not _vec3(e.get("a_tcp")):
            return bad
        if not _length(e.get("rho")) or not _length(e.get("radius")):
            return bad
        a = np.asarray(e["a_tcp"], dtype=np.float64)
        if abs(float(np.linalg.norm(a)) - 1.0) > 1e-6:
            return "metadata post_model wrist elbow a_tcp must be a unit vector"
        v[7], v[8:11], v[11:14], v[14], v[15] = 1.0, e["o_tcp"], a, e["rho"], e["radius"]
    return v


def complete_trees(nodes: FloatArray, roots: IntArray) -> tuple[IntArray, FloatArray, FloatArray]:
    """The trees as complete binary trees of their largest depth ``D``, for ``_walk_block``: per tree
    ``feature`` and ``threshold`` of its ``2^D - 1`` inner positions (node ``i``'s children at
    ``2 i + 1``, ``2 i + 2``) and the ``2^D`` leaf values. A leaf at depth ``d < D`` fills its position
    with a node that always goes left (feature 0, threshold +inf; features are finite) down to depth
    ``D``, where its value is; the positions beside that path are never reached."""
    depth = int(tree_depths(nodes, roots).max())
    n_inner = (1 << depth) - 1
    feature = np.zeros((roots.size, n_inner), dtype=np.int32)
    threshold = np.full((roots.size, n_inner), np.inf)
    leaf = np.zeros((roots.size, n_inner + 1))
    for t, root in enumerate(roots):
        stack = [(int(root), 0, 0)]  # (node, position, level)
        while stack:
            i, pos, level = stack.pop()
            if level == depth:
                leaf[t, pos - n_inner] = nodes[i, 4]
            elif nodes[i, 0] < 0:
                stack.append((i, 2 * pos + 1, level + 1))  # a leaf above depth D: carried down the left
            else:
                feature[t, pos], threshold[t, pos] = int(nodes[i, 0]), nodes[i, 1]
                stack.append((int(nodes[i, 2]), 2 * pos + 1, level + 1))
                stack.append((int(nodes[i, 3]), 2 * pos + 2, level + 1))
    return feature, threshold, leaf


def tree_depths(nodes: FloatArray, roots: IntArray) -> IntArray:
    """Each tree's depth (edges from its root to its deepest leaf); children come after their parent."""
    m = nodes.shape[0]
    depth = np.zeros(m, dtype=np.int32)
    for i in range(m):  # parents before children: one pass carries every node's depth down
        if nodes[i, 0] >= 0:
            depth[int(nodes[i, 2])] = depth[int(nodes[i, 3])] = depth[i] + 1
    ends = np.r_[roots[1:], m]
    return np.array([depth[a:b].max() for a, b in zip(roots, ends, strict=True)], dtype=np.int32)


def check_post_arrays(nodes: npt.NDArray[Any], roots: npt.NDArray[Any]) -> str | None:
    """What is wrong with a post-model's arrays (None: nothing): shapes, finite values, feature indices,
    and children inside their tree and after their parent, so that every walk ends at a leaf."""
    if nodes.ndim != 2 or nodes.shape[1] != NODE_FIELDS or roots.ndim != 1:
        return f"post_nodes must be (M, {NODE_FIELDS}) and post_roots (n_trees,)"
    m = nodes.shape[0]
    if roots.size == 0 or m == 0 or roots[0] != 0 or np.any(np.diff(roots) <= 0) or roots[-1] >= m:
        return "post_roots must start at 0 and rise strictly inside post_nodes"
    if not np.isfinite(nodes).all():
        return "post_nodes must be finite"
    feature = nodes[:, 0]
    inner = feature >= 0
    if np.any(feature != np.round(feature)) or np.any(feature < -1) or np.any(feature >= N_FEATURES):
        return f"post_nodes features must be -1 (leaf) or 0..{N_FEATURES - 1}"
    end = np.r_[roots[1:], m][np.searchsorted(roots, np.arange(m), side="right") - 1]
    idx = np.arange(m)
    for col in (2, 3):
        child = nodes[:, col]
        bad = inner & ((child != np.round(child)) | (child <= idx) | (child >= end))
        if bad.any():
            return "post_nodes children must lie after their parent inside its tree"
    if tree_depths(nodes, roots).max() > MAX_SERVED_DEPTH:
        return f"post_nodes trees must be at most {MAX_SERVED_DEPTH} deep (complete_trees lays them out)"
    return None


def load_post_model(arrays: dict[str, npt.NDArray[Any]], metadata: dict[str, Any]) -> PostModel | str | None:
    """The table's post-model, None without one, or what is wrong with it (a message)."""
    meta = metadata.get("post_model")
    have = [name in arrays for name in POST_ARRAYS]
    if meta is None and not any(have):
        return None
    if not isinstance(meta, dict) or not all(have):
        return "a post-model needs post_nodes, post_roots, post_map and metadata post_model"
    nodes, roots, pmap = arrays["post_nodes"], arrays["post_roots"], arrays["post_map"]
    if nodes.dtype != np.float64 or roots.dtype != np.int32 or pmap.dtype != np.float64:
        return "post_nodes and post_map must be float64 and post_roots int32"
    problem = check_post_arrays(nodes, roots) or check_post_map(pmap)
    if problem:
        return problem
    center, baseline = meta.get("center"), meta.get("baseline")
    if not _vec3(center) or not _finite(baseline):
        return "metadata post_model needs a finite center [x, y, z] and baseline"
    if meta.get("features") != list(FEATURES):
        return (
            f"metadata post_model features {meta.get('features')} are not this reader's {list(FEATURES)}: "
            "refit the post-model (gmmgrasp recalibrate-table)"
        )
    wrist = wrist_from_metadata(meta.get("wrist"))
    if isinstance(wrist, str):
        return wrist
    return PostModel(
        np.asarray(center, dtype=np.float64),
        wrist,
        np.ascontiguousarray(nodes),
        np.ascontiguousarray(roots),
        float(baseline),
        np.ascontiguousarray(pmap),
    )


def check_post_map(pmap: npt.NDArray[Any]) -> str | None:
    """What is wrong with a post-model's map (None: nothing): ``(K >= 2, 2)``, finite, knots ascending
    from 0 to 1, values non-decreasing in [0, 1]."""
    if pmap.ndim != 2 or pmap.shape[1] != 2 or pmap.shape[0] < 2 or not np.isfinite(pmap).all():
        return "post_map must be (K >= 2, 2) finite knots"
    x, y = pmap[:, 0], pmap[:, 1]
    if x[0] != 0.0 or x[-1] != 1.0 or np.any(np.diff(x) <= 0):
        return "post_map knots must rise strictly from 0 to 1"
    if np.any(np.diff(y) < 0) or y.min() < 0.0 or y.max() > 1.0:
        return "post_map values must be non-decreasing in [0, 1]"
    return None


def fit_post_model(
    T: FloatArray, p: FloatArray, y: BoolArray, center: FloatArray, wrist: FloatArray, *, seed: int
) -> tuple[PostModel, Any, dict[str, Any]]:
    """Fit a post-model on poses ``T`` ``(N, 4, 4)`` with served probabilities ``p`` and oracle labels
    ``y`` (``wrist``: ``wrist_vector`` of the robot's chain); poses with P below ``SKIP_BELOW`` are left
    out (they are served as they are). Returns the model, the fitted scikit-learn estimator (the
    reference the tests hold the kernels to) and the fit's record."""
    from sklearn.ensemble import HistGradientBoostingClassifier

    center = np.asarray(center, dtype=np.float64)
    keep = p >= SKIP_BELOW
    wrist = np.asarray(wrist, dtype=np.float64)
    X = features_kernel(np.ascontiguousarray(T), np.ascontiguousarray(p, dtype=np.float64), center, wrist)
    X = X[keep]
    est = HistGradientBoostingClassifier(
        loss="log_loss",
        learning_rate=LEARNING_RATE,
        max_iter=MAX_TREES,
        max_leaf_nodes=MAX_LEAVES,
        max_depth=MAX_DEPTH,
        min_samples_leaf=MIN_LEAF_POSES,
        l2_regularization=L2,
        monotonic_cst=[1] + [0] * (N_FEATURES - 1),
        early_stopping=True,
        validation_fraction=0.1,
        n_iter_no_change=20,
        random_state=seed % 2**32,
    )
    est.fit(X, y[keep])
    model = export(est, center, wrist)
    info = {
        "estimator": "sklearn HistGradientBoostingClassifier, log loss",
        "fit_poses": int(keep.sum()),
        "fit_reachable": int(y[keep].sum()),
        "left_out_below_skip": int((~keep).sum()),
        "trees": int(model.roots.size),
        "max_leaves": MAX_LEAVES,
        "max_depth": MAX_DEPTH,
        "learning_rate": LEARNING_RATE,
        "validation_log_loss": float(-est.validation_score_[-1]) if est.validation_score_.size else None,
    }
    return model, est, info


def export(est: Any, center: FloatArray, wrist: FloatArray) -> PostModel:
    """A fitted binary ``HistGradientBoostingClassifier`` as a ``PostModel``. Reads the estimator's
    ``_predictors`` and ``_baseline_prediction`` (scikit-learn has no public export of its trees; the
    version is pinned in constraints.txt, and the kernels are tested against ``predict_proba``)."""
    blocks, roots, at = [], [], 0
    for (tree,) in est._predictors:  # private: see the docstring
        n = tree.nodes
        if np.any(n["is_categorical"][~n["is_leaf"].astype(bool)]):
            raise ValueError("categorical splits are not supported")
        leaf = n["is_leaf"].astype(bool)
        b = np.empty((n.size, NODE_FIELDS))
        b[:, 0] = np.where(leaf, -1.0, n["feature_idx"])
        b[:, 1] = np.where(leaf, 0.0, n["num_threshold"])
        b[:, 2] = np.where(leaf, 0.0, n["left"].astype(np.float64) + at)
        b[:, 3] = np.where(leaf, 0.0, n["right"].astype(np.float64) + at)
        b[:, 4] = np.where(leaf, n["value"], 0.0)
        blocks.append(b)
        roots.append(at)
        at += n.size
    baseline = float(np.asarray(est._baseline_prediction).ravel()[0])  # private, as above
    return PostModel(
        np.asarray(center, dtype=np.float64),
        np.asarray(wrist, dtype=np.float64),
        np.ascontiguousarray(np.concatenate(blocks)),
        np.asarray(roots, dtype=np.int32),
        baseline,
    )
