"""A conservative sphere pre-filter for ``CollisionChecker``: "certainly free" in ~1 us, or ask coal.

Every robot collision geometry (coal BVH mesh, box, cylinder, capsule, sphere) is covered by a few
spheres fixed in its parent joint's frame, built so that the geometry lies inside their union:

* **meshes**: coal tests a BVH mesh by its triangles, so it is enough that every triangle lies inside
  one sphere. Triangles are clustered (k-means-like, along the principal axis first); each sphere is
  grown to the largest distance of its triangles' vertices, and a ball that holds a triangle's three
  vertices holds the whole triangle (a ball is convex).
* **primitives** are convex solids cut into slabs along their long axis, one ball around each slab
  (box: the slab's half diagonal; cylinder: ``sqrt(r^2 + e^2)`` for a slab of half-height ``e``;
  capsule: the cylinder's slabs plus a ball of radius ``r`` at each end of the segment).

If every sphere is farther than the pair's margin (``padding`` robot vs obstacle, ``self_padding``
robot vs robot, plus ``TOLERANCE``) from every obstacle and from every sphere of every allowed
self-collision partner, the geometry is too, and coal would answer "free". Otherwise the verdict is
"maybe": the checker asks coal, so verdicts are identical with and without the filter. Obstacles
are tested exactly (point to box, sphere and solid cylinder distance); a mesh obstacle is replaced by
the box around its vertices in its own frame (it contains the mesh). The target rule is the
checker's: with ``hand_target_contact`` on, the hand's spheres skip the target.

One numba kernel runs the chain's forward kinematics (``kinematics.chain`` arrays, the loop of
``kinematics._kernels._frames``), places the spheres and runs the tests, each geometry's bounding
ball first. Its inputs are records in one float64 and one int64 array (``PackedFilter``): numba
unboxes every array argument (~0.3 us each here) and builds every view or reshape (~50 ns each),
so a dozen arrays would cost more than the tests.
"""

from __future__ import annotations

import contextlib
import dataclasses
import functools
import hashlib
import math
import os
import zipfile
from dataclasses import dataclass, field
from typing import Any

import coal
import numpy as np
import numpy.typing as npt
import pinocchio as pin
from numba import njit
from scipy.spatial import ConvexHull, QhullError

from gmmgrasp import kernel_cache
from gmmgrasp.collision.robot_geometry import (
    GeometryRepresentation,
    RobotGeometry,
    mesh_arrays,
    robot_geometry,
)
from gmmgrasp.collision.scene import Box, Cylinder, Mesh, Obstacle, Sphere
from gmmgrasp.kinematics.chain import Chain, extract_chain, robot_chain
from gmmgrasp.robots.model import Robot

FloatArray = npt.NDArray[np.float64]
IntArray = npt.NDArray[np.int64]
BoolArray = npt.NDArray[np.bool_]

#: Extra clearance, in [m], the spheres must have beyond a pair's margin before the filter answers
#: "free": far above coal's GJK tolerance (~1e-6 m) and float rounding, far below any useful padding.
TOLERANCE = 1e-4

#: Largest number of spheres per geometry.
MAX_SPHERES = 8
#: What one more sphere on a mesh must save in mean radius, in [m] (fewer spheres: faster tests,
#: tighter spheres: fewer states passed on to coal).
SPHERE_COST = 0.004

# Obstacle kinds in the packed arrays.
_BOX = 0
_SPHERE = 1
_CYLINDER = 2

# Geometry flags.
_VS_OBSTACLES = 1  # tested against obstacles (moves with an arm joint)
_HAND = 2  # may touch the target while hand-target contact is allowed


class UnsupportedGeometryError(ValueError):
    """A robot geometry type the sphere fitter does not cover (the checker then runs without filter)."""


# ------------------------------------------------------------------------------------------------
# Fitting spheres to one geometry (in the geometry's own frame)


def _enclosing_centre(points: FloatArray, iterations: int = 40) -> FloatArray:
    """An approximate centre of the smallest ball around ``points`` (Badoiu-Clarkson steps).

    Only the centre is approximate: every caller measures the radius from it, exactly. The farthest
    point from any centre is a vertex of the convex hull, so the steps run on the hull's vertices.
    """
    if points.shape[0] > 16:
        with contextlib.suppress(QhullError):  # flat or degenerate: use every point
            points = points[ConvexHull(points).vertices]
    c = 0.5 * (points.min(axis=0) + points.max(axis=0))
    for k in range(iterations):
        d = points - c
        far = points[np.argmax(np.einsum("ij,ij->i", d, d))]
        c = c + (far - c) / (k + 2.0)
    return c


def split_triangles(corners: FloatArray, max_edge: float) -> FloatArray:
    """Triangles ``(F, 3, 3)`` bisected at their longest edge until no edge is longer than ``max_edge``.

    The pieces cover exactly the original triangles, so balls that hold every piece hold them too.
    """
    done = []
    todo = corners
    while todo.shape[0]:
        edge = np.stack(
            [
                np.linalg.norm(todo[:, 1] - todo[:, 0], axis=1),
                np.linalg.norm(todo[:, 2] - todo[:, 1], axis=1),
                np.linalg.norm(todo[:, 0] - todo[:, 2], axis=1),
            ],
            axis=1,
        )
        longest = np.argmax(edge, axis=1)
        small = edge[np.arange(todo.shape[0]), longest] <= max_edge
        done.append(todo[small])
        big = todo[~small]
        k = longest[~small]
        # rotate each triangle so that its longest edge is (a, b), then cut at the edge's middle
        idx = np.arange(big.shape[0])
        a, b, c = big[idx, k], big[idx, (k + 1) % 3], big[idx, (k + 2) % 3]
        m = 0.5 * (a + b)
        todo = np.concatenate([np.stack([a, m, c], axis=1), np.stack([m, b, c], axis=1)])
    return np.concatenate(done)


def _cover_triangles(corners: FloatArray, k: int, refine: bool = True) -> tuple[FloatArray, FloatArray]:
    """``k`` (or fewer) balls, each holding every corner of the triangles ``(F, 3, 3)`` assigned to it.

    k-means on the triangle centroids (started from ``k`` equal slices of the principal axis), then
    (``refine``) each cluster's ball is centred near its smallest enclosing ball and every triangle
    moves to the ball that must grow least for it (its farthest corner is nearest); radii are
    measured last, so the balls hold the triangles either way.
    """
    centroid = corners.mean(axis=1)
    mean = centroid.mean(axis=0)
    _, _, vt = np.linalg.svd(centroid - mean, full_matrices=False)
    s = (centroid - mean) @ vt[0]
    edges = np.linspace(s.min(), s.max(), k + 1)
    label = np.clip(np.searchsorted(edges, s, side="right") - 1, 0, k - 1)
    for _ in range(20):
        centres = _cluster_means(centroid, label, k)
        d2 = ((centroid[:, None, :] - centres[None, :, :]) ** 2).sum(axis=2)
        new = np.argmin(d2, axis=1)
        if np.array_equal(new, label):
            break
        label = new
    used = np.unique(label)
    if refine:
        centres = np.array([_enclosing_centre(corners[label == j].reshape(-1, 3)) for j in used])
    else:
        centres = _cluster_means(centroid, label, k)[used]
    d = _farthest_corner(corners, centres)
    label = np.argmin(d, axis=1)
    radii = np.full(centres.shape[0], -1.0)
    np.maximum.at(radii, label, d[np.arange(d.shape[0]), label])
    keep = radii >= 0.0  # balls no triangle went to
    return centres[keep], radii[keep]


def _cluster_means(points: FloatArray, label: IntArray, k: int) -> FloatArray:
    """``(k, 3)``: the mean of each cluster's points (``inf`` for an empty one: it attracts nothing)."""
    sums = np.zeros((k, 3))
    np.add.at(sums, label, points)
    counts = np.bincount(label, minlength=k)[:, None]
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(counts > 0, sums / np.maximum(counts, 1), np.inf)


def _farthest_corner(corners: FloatArray, centres: FloatArray) -> FloatArray:
    """``(F, K)``: distance from centre ``j`` to the farthest corner of triangle ``i``."""
    out = np.empty((corners.shape[0], centres.shape[0]))
    for j, c in enumerate(centres):
        out[:, j] = np.linalg.norm(corners - c, axis=2).max(axis=1)
    return out


def fit_mesh_spheres(
    vertices: FloatArray, tris: IntArray, max_spheres: int = MAX_SPHERES
) -> tuple[FloatArray, FloatArray]:
    """Centres ``(K, 3)`` and radii ``(K,)`` [m] such that every triangle lies in the union of the balls.

    Long triangles (coarse collision meshes run one along a whole link) are first bisected into
    pieces no longer than a tenth of the mesh's diagonal; every piece then lies inside one ball. The
    count ``k <= max_spheres`` minimises the mean radius plus ``SPHERE_COST`` per sphere: one more
    sphere must make the balls hug the mesh tighter by more than that.

    The cover is kept on disk where ``GMMGRASP_KERNEL_CACHE_DIR`` is set (``kernel_cache.cache_dir``: one
    folder per digest of this file, so an edit of the fitting code fits afresh), keyed by the mesh's
    bytes and ``max_spheres``: fitting the shipped robots' meshes costs about 2 s of CPU at every
    start, reading them back a few ms. Without the variable, or when the folder cannot be read or
    written, the cover is fitted as without a cache.
    """
    where = kernel_cache.cache_dir(__file__)
    if where is None:
        return _fit_mesh_spheres(vertices, tris, max_spheres)
    h = hashlib.sha256(f"{max_spheres} {SPHERE_COST!r}".encode())
    h.update(np.ascontiguousarray(vertices, dtype=np.float64).tobytes())
    h.update(np.ascontiguousarray(tris, dtype=np.int64).tobytes())
    path = where / f"mesh-cover-{h.hexdigest()[:32]}.npz"
    with contextlib.suppress(OSError, ValueError, KeyError, EOFError, zipfile.BadZipFile):
        with np.load(path, allow_pickle=False) as f:
            centres, radii = np.array(f["centres"], dtype=np.float64), np.array(f["radii"], dtype=np.float64)
        if centres.ndim == 2 and centres.shape[1] == 3 and radii.shape == (centres.shape[0],):
            return centres, radii
    centres, radii = _fit_mesh_spheres(vertices, tris, max_spheres)
    with contextlib.suppress(OSError):  # a read-only or full cache: the next start fits again
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_name(f"{path.stem}.{os.getpid()}.tmp.npz")
        np.savez(tmp, centres=centres, radii=radii)
        os.replace(tmp, path)  # whole or not at all, for processes starting together
    return centres, radii


def _fit_mesh_spheres(
    vertices: FloatArray, tris: IntArray, max_spheres: int = MAX_SPHERES
) -> tuple[FloatArray, FloatArray]:
    """``fit_mesh_spheres`` without the cache."""
    corners = vertices[tris]
    diagonal = float(np.linalg.norm(np.ptp(vertices, axis=0)))
    corners = split_triangles(corners, max(diagonal / 10.0, 1e-6))
    best_k, score, worse = 1, np.inf, 0
    for k in range(1, max_spheres + 1):  # scored on the quick (k-means centred) covers
        _, radii = _cover_triangles(corners, k, refine=False)
        s = float(np.mean(radii)) + SPHERE_COST * radii.shape[0]
        if s < score:
            best_k, score, worse = k, s, 0
        else:
            worse += 1
            if worse == 2:
                break
    return _cover_triangles(corners, best_k)


def _slabs(half_length: float, half_width: float, max_spheres: int) -> int:
    return int(np.clip(math.ceil(half_length / max(half_width, 1e-9) - 1e-9), 1, max_spheres))


def geometry_spheres(geometry: object, max_spheres: int = MAX_SPHERES) -> tuple[FloatArray, FloatArray]:
    """Balls (centres ``(K, 3)``, radii ``(K,)`` [m], geometry frame) whose union holds ``geometry``."""
    if isinstance(geometry, coal.BVHModelBase):
        centres, radii = fit_mesh_spheres(*mesh_arrays(geometry), max_spheres)
    elif isinstance(geometry, coal.Sphere):
        centres, radii = np.zeros((1, 3)), np.array([float(geometry.radius)])
    elif isinstance(geometry, coal.Box):
        h = np.array(geometry.halfSide, dtype=np.float64).reshape(3)
        axis = int(np.argmax(h))
        k = _slabs(float(h[axis]), float(np.sort(h)[1]), max_spheres)
        e = h.copy()
        e[axis] = h[axis] / k
        centres = np.zeros((k, 3))
        centres[:, axis] = -h[axis] + (2.0 * np.arange(k) + 1.0) * e[axis]
        radii = np.full(k, float(np.linalg.norm(e)))
    elif isinstance(geometry, coal.Cylinder | coal.Capsule):
        r, hl = float(geometry.radius), float(geometry.halfLength)
        k = _slabs(hl, r, max_spheres)
        half = hl / k
        z = -hl + (2.0 * np.arange(k) + 1.0) * half
        radii = np.full(k, math.hypot(r, half))
        if isinstance(geometry, coal.Capsule):  # the caps: a ball of radius r on each segment end
            z = np.concatenate([z, [-hl, hl]])
            radii = np.concatenate([radii, [r, r]])
        centres = np.zeros((z.shape[0], 3))
        centres[:, 2] = z
    elif isinstance(geometry, coal.ConvexBase):  # a solid: one ball around all of its points
        pts = np.array(geometry.points(), dtype=np.float64).reshape(-1, 3)
        c = _enclosing_centre(pts)
        centres, radii = c[None], np.array([float(np.linalg.norm(pts - c, axis=1).max())])
    else:
        raise UnsupportedGeometryError(f"no sphere cover for coal geometry {type(geometry).__name__}")
    # coal inflates a shape by its swept-sphere radius (0 unless set; BVH models have none)
    get_swept = getattr(geometry, "getSweptSphereRadius", None)
    swept = float(get_swept()) if get_swept is not None else 0.0
    # a hair more than exact, so rounding can never put a point of the geometry outside its ball
    return centres, radii * (1.0 + 1e-9) + 1e-9 + swept


# ------------------------------------------------------------------------------------------------
# A robot's spheres, once per model hash


@dataclass(frozen=True, eq=False)
class RobotSpheres:
    """Spheres of every collision geometry of one robot, in the geometry's parent joint frame.

    Geometry ``g`` owns spheres ``first[g]:first[g + 1]``; ``bound_*`` is one ball around all of them.
    Centres in [m]; a sphere's centre in the base frame is ``T_base_joint[parent_joints[g]] @ centre``.
    """

    robot_name: str
    model_hash: str
    representation: GeometryRepresentation
    centres: FloatArray = field(repr=False)  # (S, 3), parent joint frame
    radii: FloatArray = field(repr=False)  # (S,)
    first: IntArray = field(repr=False)  # (G + 1,)
    bound_centres: FloatArray = field(repr=False)  # (G, 3), parent joint frame
    bound_radii: FloatArray = field(repr=False)  # (G,)
    #: Per self-collision pair of ``RobotGeometry.self_pairs``: a distance, in [m], the pair keeps at
    #: every configuration (``-inf`` where none is known; see ``pair_clearances``).
    pair_clearance: FloatArray = field(repr=False)
    #: Witness points on each geometry's surface (parent joint frame): geometry ``g`` owns
    #: ``witness[witness_first[g]:witness_first[g + 1]]`` (see ``surface_witnesses``).
    witness: FloatArray = field(repr=False, default_factory=lambda: np.zeros((0, 3)))
    witness_first: IntArray = field(repr=False, default_factory=lambda: np.zeros(1, dtype=np.int64))

    @property
    def n(self) -> int:
        return int(self.radii.shape[0])

    def of_geometry(self, g: int) -> tuple[FloatArray, FloatArray]:
        """Centres and radii of geometry ``g``'s spheres."""
        sl = slice(int(self.first[g]), int(self.first[g + 1]))
        return self.centres[sl], self.radii[sl]


def robot_spheres(robot: Robot, representation: GeometryRepresentation = "mesh") -> RobotSpheres:
    """The sphere cover of ``robot``'s collision geometry (cached per model hash and representation).

    Raises ``UnsupportedGeometryError`` for a geometry type without a cover.
    """
    return _robot_spheres_cached(robot.model_hash, representation, robot)


@functools.lru_cache(maxsize=16)
def _robot_spheres_cached(
    model_hash: str, representation: GeometryRepresentation, robot: Robot
) -> RobotSpheres:
    return build_robot_spheres(robot, robot_geometry(robot, representation))


#: Largest number of witness points per geometry.
MAX_WITNESSES = 32


def surface_witnesses(geometry: object, n: int = MAX_WITNESSES) -> FloatArray:
    """Points ``(K, 3)`` on the surface of ``geometry`` (its frame), spread out: a witness strictly
    inside a solid obstacle (or within its margin) proves a collision without coal.

    Why that holds: coal tests a BVH mesh against a box, sphere or cylinder triangle by triangle, the
    primitive a solid; a triangle with a vertex inside the solid (or within the pair's security margin
    of it) intersects it. So the witnesses of a mesh are its vertices (farthest-point sampling, the
    first the one farthest from the mean); of a box its corners; of a cylinder or capsule points on
    its end rims; of a sphere none (it is its own filter). A geometry of another kind gets none.
    """
    if isinstance(geometry, coal.BVHModelBase):
        V = np.array(geometry.vertices(), dtype=np.float64).reshape(-1, 3)
        if V.shape[0] == 0:
            return np.zeros((0, 3))
        chosen = [int(np.argmax(np.linalg.norm(V - V.mean(axis=0), axis=1)))]
        d = np.linalg.norm(V - V[chosen[0]], axis=1)
        for _ in range(min(n, V.shape[0]) - 1):
            i = int(np.argmax(d))
            chosen.append(i)
            d = np.minimum(d, np.linalg.norm(V - V[i], axis=1))
        return V[chosen]
    if isinstance(geometry, coal.Box):
        h = np.array(geometry.halfSide, dtype=np.float64).reshape(3)
        signs = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)], dtype=np.float64)
        return signs * h
    if isinstance(geometry, coal.Cylinder):
        r, hl = float(geometry.radius), float(geometry.halfLength)
        a = np.linspace(0.0, 2.0 * np.pi, 8, endpoint=False)
        ring = np.column_stack([r * np.cos(a), r * np.sin(a), np.zeros(8)])
        up = np.array([0.0, 0.0, hl])
        return np.concatenate([ring + up, ring - up])
    return np.zeros((0, 3))


def build_robot_spheres(robot: Robot, geo: RobotGeometry, max_spheres: int = MAX_SPHERES) -> RobotSpheres:
    """Fit the spheres of every geometry of ``geo`` and move them into the parent joint frames."""
    centres, radii, first = [], [], [0]
    bound_c, bound_r = [], []
    witness, witness_first = [], [0]
    for g, obj in enumerate(geo.geometry_model.geometryObjects):
        c, r = geometry_spheres(obj.geometry, max_spheres)
        T = geo.joint_placements[g]
        w = surface_witnesses(obj.geometry)
        witness.append(w @ T[:3, :3].T + T[:3, 3])
        witness_first.append(witness_first[-1] + w.shape[0])
        c = c @ T[:3, :3].T + T[:3, 3]
        centres.append(c)
        radii.append(r)
        first.append(first[-1] + r.shape[0])
        bc = _enclosing_centre(c)
        bound_c.append(bc)
        bound_r.append(float(np.max(np.linalg.norm(c - bc, axis=1) + r)) * (1.0 + 1e-9) + 1e-9)
    return RobotSpheres(
        robot_name=geo.robot_name,
        model_hash=geo.model_hash,
        representation=geo.representation,
        centres=np.ascontiguousarray(np.concatenate(centres)),
        radii=np.ascontiguousarray(np.concatenate(radii)),
        first=np.array(first, dtype=np.int64),
        bound_centres=np.ascontiguousarray(np.array(bound_c)),
        bound_radii=np.array(bound_r),
        pair_clearance=pair_clearances(robot, geo, np.concatenate(centres), np.concatenate(radii), first),
        witness=np.ascontiguousarray(np.concatenate(witness)),
        witness_first=np.array(witness_first, dtype=np.int64),
    )


#: Samples of a full turn in ``pair_clearances``.
CLEARANCE_SAMPLES = 720


def pair_clearances(
    robot: Robot, geo: RobotGeometry, centres: FloatArray, radii: FloatArray, first: list[int]
) -> FloatArray:
    """A distance, in [m], that each self-collision pair keeps at every configuration, or ``-inf``.

    Known only for pairs whose relative pose is one revolute joint: geometry ``b`` on joint ``j``,
    ``a`` on ``j``'s parent joint (or the world). Their distance ``d(q_j)`` is ``2 pi`` periodic, so
    it is sampled over a full turn at step ``delta``; and ``b``'s points move at most ``rho * delta``
    between samples (``rho``: their largest distance from the axis, through ``b``'s spheres), so
    ``min d >= min sampled - rho * delta / 2``, for any ``q``, in the limits or not. Such pairs never
    change much (the UR5's wrist 2 and its 1 cm ``ee_link`` box stay 19.8 mm apart) and sit closer
    than the spheres can resolve; the filter skips those clear of ``self_padding``.
    """
    model = robot.model
    out = np.full(len(geo.self_pairs), -np.inf)
    chain = extract_chain(robot)
    delta = 2.0 * np.pi / CLEARANCE_SAMPLES
    data = model.createData()
    for m, (a, b) in enumerate(geo.self_pairs):
        ja, jb = int(geo.parent_joints[a]), int(geo.parent_joints[b])
        if int(model.parents[ja]) == jb and ja > 0:
            a, b, ja, jb = b, a, jb, ja
        if not (jb > 0 and int(model.parents[jb]) == ja and chain.joint_type[jb - 1] == 0):
            continue
        axis = chain.axis[jb - 1]
        c = centres[first[b] : first[b + 1]]  # in joint jb's frame, where the axis runs through 0
        rho = float(
            np.max(np.linalg.norm(c - np.outer(c @ axis, axis), axis=1) + radii[first[b] : first[b + 1]])
        )
        gm = geo.geometry_model.copy()
        gm.addCollisionPair(pin.CollisionPair(a, b))
        gd = pin.GeometryData(gm)
        q = np.zeros(model.nq)
        low = np.inf
        for theta in np.arange(CLEARANCE_SAMPLES) * delta:
            q[jb - 1] = theta
            pin.updateGeometryPlacements(model, data, gm, gd, q)
            low = min(low, float(pin.computeDistance(gm, gd, 0).min_distance))
        out[m] = low - rho * delta / 2.0
    out.setflags(write=False)
    return out


# ------------------------------------------------------------------------------------------------
# The per-checker filter: packed arrays and the kernel

# Packed layout. ``frec`` (float64, rows of 16) and ``irec`` (int64, rows of 4) hold records; the first
# five rows of ``irec`` are a header of counts and record offsets (row indices):
_HI_DOF, _HI_G, _HI_S, _HI_O, _HI_P = 0, 1, 2, 3, 4  # counts
_HF_JOINT, _HF_TBW, _HF_FRAME, _HF_SPH, _HF_GEO, _HF_OBS, _HF_PRM = 5, 6, 7, 8, 9, 10, 11  # rows of frec
_HI_JOINT, _HI_GEO, _HI_OBS, _HI_PAIR = 12, 13, 14, 15  # rows of irec
_HI_B, _HF_BODY, _HI_BODY, _HI_MEMBER = 16, 17, 18, 19  # bodies: count, rows of frec and irec
_HF_WIT, _HI_WIT = 20, 21  # witness points: rows of frec, per-geometry ranges in irec
_N_HEADER_ROWS = 6
_FW = 16
_IW = 4
# frec records: joint j: M_parent_joint[:3, :4] row-major (0:12), axis (12:15); T_base_world and
# frame slot i (scratch) as rotation row-major (0:9), translation (9:12); sphere s: local centre,
# radius (0:4), centre in the base frame (scratch, 4:7); geometry g: the same for its bounding
# ball; body b (the geometries tested against obstacles on one joint): the same for a ball around
# theirs; obstacle: see ``obstacle_record``; parameters: padding, self padding, tolerance.
# irec records: joint (type, parent); geometry (frame slot, first sphere, end sphere, flags); obstacle
# (kind, is target, solid: not a mesh's box); self pair (geometry a, geometry b); body (frame slot,
# first member, end member); member (geometry); witness range of geometry g (first, end); witness
# point: local point (0:3), placed point (scratch, 4:7).


def obstacle_record(ob: Obstacle) -> tuple[int, FloatArray]:
    """An obstacle as (kind, 16 floats: rotation row-major, centre, dims, bounding radius), base frame.

    Box dims are half extents; sphere ``(r, 0, 0)``; cylinder ``(r, half length, 0)``; a mesh becomes
    the box around its vertices in its own frame.
    """
    T = np.array(ob.T_base_obj, dtype=np.float64)
    rec = np.zeros(_FW)
    if isinstance(ob, Box):
        kind, dims = _BOX, np.asarray(ob.size, dtype=np.float64) / 2.0
    elif isinstance(ob, Sphere):
        kind, dims = _SPHERE, np.array([ob.radius, 0.0, 0.0])
    elif isinstance(ob, Cylinder):
        kind, dims = _CYLINDER, np.array([ob.radius, ob.length / 2.0, 0.0])
    elif isinstance(ob, Mesh):
        lo, hi = ob.vertices.min(axis=0), ob.vertices.max(axis=0)
        kind, dims = _BOX, (hi - lo) / 2.0
        T[:3, 3] = T[:3, :3] @ ((lo + hi) / 2.0) + T[:3, 3]
    else:  # pragma: no cover - the scene refuses other types
        raise TypeError(type(ob).__name__)
    bound = float(np.linalg.norm(dims[:2])) if kind == _CYLINDER else float(np.linalg.norm(dims))
    rec[0:9] = T[:3, :3].reshape(9)
    rec[9:12] = T[:3, 3]
    rec[12:15] = dims
    rec[15] = bound * (1.0 + 1e-9) + 1e-9
    return kind, rec


@dataclass(frozen=True, eq=False)
class PackedFilter:
    """The kernel's inputs: records ``frec`` ``(rows, 16)`` float64 and ``irec`` ``(rows, 4)`` int64.

    ``frec`` also holds the kernel's scratch space (frames, placed centres): one filter per checker.
    """

    frec: FloatArray
    irec: IntArray

    def sphere_records(self) -> FloatArray:
        """A view of the sphere records ``(S, 16)``: local centre, radius, placed centre (scratch)."""
        first = int(self.irec[_HF_SPH // _IW, _HF_SPH % _IW])
        n = int(self.irec[_HI_S // _IW, _HI_S % _IW])
        return self.frec[first : first + n]

    def witness_records(self) -> FloatArray:
        """A view of the witness point records ``(W, 16)``: local point, placed point (scratch, 4:7)."""
        first = int(self.irec[_HF_WIT // _IW, _HF_WIT % _IW])
        n_geo = int(self.irec[_HI_G // _IW, _HI_G % _IW])
        ranges = self.irec[int(self.irec[_HI_WIT // _IW, _HI_WIT % _IW]) :][:n_geo]
        return self.frec[first : first + int(ranges[:, 1].max(initial=0))]


@functools.lru_cache(maxsize=16)
def _bodies(spheres: RobotSpheres, geo: RobotGeometry) -> tuple[FloatArray, IntArray, IntArray]:
    """Per joint, a ball around the bounding balls of its geometries (tested first), with its members.

    Depends on the robot only, so it is computed once per robot rather than for every checker (the
    centre fit cost ~1 ms a joint, more than the rest of a scene's packing).
    """
    slots = geo.parent_joints
    body_rows: list[list[int]] = []
    body_balls: list[list[float]] = []
    members: list[int] = []
    for slot in np.unique(slots[geo.moving]):
        g = np.flatnonzero(geo.moving & (slots == slot))
        bc = spheres.bound_centres[g]
        c = _enclosing_centre(bc)
        r = float(np.max(np.linalg.norm(bc - c, axis=1) + spheres.bound_radii[g])) * (1.0 + 1e-9) + 1e-9
        body_rows.append([slot, len(members), len(members) + g.shape[0]])
        body_balls.append([*c, r])
        members.extend(g.tolist())
    return (
        np.asarray(body_balls, dtype=np.float64).reshape(-1, 4),
        np.asarray(body_rows, dtype=np.int64).reshape(-1, 3),
        np.asarray(members, dtype=np.int64).reshape(-1, 1),
    )


def _padded(block: npt.NDArray[Any], width: int) -> npt.NDArray[Any]:
    """``block`` ``(rows, <= width)`` in a zero-padded ``(rows, width)`` array of its dtype."""
    out = np.zeros((block.shape[0], width), dtype=block.dtype)
    out[:, : block.shape[1]] = block
    return out


@dataclass(frozen=True, eq=False)
class _RobotRecords:
    """The robot's records of a packed filter, padded to the record widths (scene-independent)."""

    joint: FloatArray
    t_base_world: FloatArray
    frames: FloatArray
    spheres: FloatArray
    geometries: FloatArray
    bodies: FloatArray
    witnesses: FloatArray
    i_joint: IntArray
    i_geometries: IntArray
    i_bodies: IntArray
    i_members: IntArray
    i_witnesses: IntArray


@functools.lru_cache(maxsize=16)
def _robot_records(chain: Chain, spheres: RobotSpheres, geo: RobotGeometry) -> _RobotRecords:
    """The records of ``pack_filter`` that depend on the robot only, computed once per robot: packing
    them cost ~0.3 ms of every checker (a tenth of a typical MotionBenchMaker motion's set-up)."""
    dof = chain.dof
    T_bw = chain.T_base_world
    flags = np.where(geo.moving, _VS_OBSTACLES, 0) | np.where(geo.hand, _HAND, 0)
    slots = geo.parent_joints  # pinocchio joint id j is the chain's frame slot j (0: the world)
    body_balls, body_rows, members = _bodies(spheres, geo)
    wf = spheres.witness_first
    records = _RobotRecords(
        joint=_padded(np.column_stack([chain.M_parent_joint[:, :3, :4].reshape(dof, 12), chain.axis]), _FW),
        t_base_world=_padded(np.concatenate([T_bw[:3, :3].reshape(9), T_bw[:3, 3]])[None], _FW),
        frames=np.zeros((dof + 1, _FW)),
        spheres=_padded(np.column_stack([spheres.centres, spheres.radii]), _FW),
        geometries=_padded(np.column_stack([spheres.bound_centres, spheres.bound_radii]), _FW),
        bodies=_padded(body_balls, _FW),
        witnesses=_padded(spheres.witness.reshape(-1, 3), _FW),
        i_joint=_padded(np.column_stack([chain.joint_type, chain.parent]).astype(np.int64), _IW),
        i_geometries=_padded(
            np.column_stack([slots, spheres.first[:-1], spheres.first[1:], flags]).astype(np.int64), _IW
        ),
        i_bodies=_padded(body_rows, _IW),
        i_members=_padded(members, _IW),
        i_witnesses=_padded(np.column_stack([wf[:-1], wf[1:]]).reshape(-1, 2).astype(np.int64), _IW),
    )
    for a in dataclasses.astuple(records):
        a.setflags(write=False)  # shared by every checker of the robot: copied into each pack
    return records


def pack_filter(
    chain: Chain,
    spheres: RobotSpheres,
    geo: RobotGeometry,
    obstacles: list[Obstacle],
    target_index: int,
    self_pairs: list[tuple[int, int]],
    padding: float,
    self_padding: float,
) -> PackedFilter:
    """Pack a robot's chain and spheres, a scene (``target_index`` its target or -1) and the margins."""
    dof, G, S, n_obs, P = chain.dof, geo.n, spheres.n, len(obstacles), len(self_pairs)
    robot = _robot_records(chain, spheres, geo)
    f_blocks: list[FloatArray] = []
    i_blocks: list[IntArray] = []
    header = np.zeros(_N_HEADER_ROWS * _IW, dtype=np.int64)
    header[[_HI_DOF, _HI_G, _HI_S, _HI_O, _HI_P]] = dof, G, S, n_obs, P
    rows = {"f": 0, "i": _N_HEADER_ROWS}

    def add_f(slot: int, block: FloatArray) -> None:  # block: (rows, _FW)
        header[slot] = rows["f"]
        rows["f"] += block.shape[0]
        f_blocks.append(block)

    def add_i(slot: int, block: IntArray) -> None:  # block: (rows, _IW)
        header[slot] = rows["i"]
        rows["i"] += block.shape[0]
        i_blocks.append(block)

    add_f(_HF_JOINT, robot.joint)
    add_f(_HF_TBW, robot.t_base_world)
    add_f(_HF_FRAME, robot.frames)
    add_f(_HF_SPH, robot.spheres)
    add_f(_HF_GEO, robot.geometries)
    kinds = np.zeros(n_obs, dtype=np.int64)
    recs = np.zeros((n_obs, _FW))
    for k, ob in enumerate(obstacles):
        kinds[k], recs[k] = obstacle_record(ob)
    add_f(_HF_OBS, recs)
    add_f(_HF_PRM, _padded(np.array([[padding, self_padding, TOLERANCE]]), _FW))
    add_i(_HI_JOINT, robot.i_joint)
    add_i(_HI_GEO, robot.i_geometries)
    target = np.zeros(n_obs, dtype=np.int64)
    if target_index >= 0:
        target[target_index] = 1
    solid = np.array([0 if isinstance(ob, Mesh) else 1 for ob in obstacles], dtype=np.int64)
    add_i(_HI_OBS, _padded(np.column_stack([kinds, target, solid]), _IW))
    add_i(_HI_PAIR, _padded(np.asarray(self_pairs, dtype=np.int64).reshape(P, 2), _IW))
    header[_HI_B] = robot.i_bodies.shape[0]
    add_f(_HF_BODY, robot.bodies)
    add_i(_HI_BODY, robot.i_bodies)
    add_i(_HI_MEMBER, robot.i_members)
    add_f(_HF_WIT, robot.witnesses)
    add_i(_HI_WIT, robot.i_witnesses)
    # np.concatenate copies: every pack owns its records (frec holds the kernels' scratch)
    frec = np.ascontiguousarray(np.concatenate(f_blocks))
    irec = np.ascontiguousarray(np.concatenate([header.reshape(_N_HEADER_ROWS, _IW), *i_blocks]))
    return PackedFilter(frec, irec)


_jit = njit(cache=True, nogil=True, error_model="numpy")
_jit_inline = njit(cache=True, nogil=True, error_model="numpy", inline="always")


@_jit_inline
def _h(irec, k):  # type: ignore[no-untyped-def]  # numba kernel: numba infers the types
    """Header entry ``k`` (row-major over the first rows of ``irec``)."""
    return irec[k // _IW, k % _IW]


@_jit_inline
def _frames_rec(q, frec, irec, oj, ot, ofr, oji):  # type: ignore[no-untyped-def]  # numba kernel: numba infers the types
    """Every joint frame in the base frame into the frame records (``kinematics._kernels._frames`` on
    records: views and reshapes cost ~50 ns each in numba, more than this whole loop)."""
    for c in range(12):
        frec[ofr, c] = frec[ot, c]  # slot 0: the world in the base frame
    dof = q.shape[0]
    for j in range(dof):
        i = ofr + j + 1
        pi = ofr + irec[oji + j, 1] + 1
        jr = oj + j
        x = frec[jr, 12]
        y = frec[jr, 13]
        z = frec[jr, 14]
        revolute = irec[oji + j, 0] == 0
        q00 = q01 = q02 = q10 = q11 = q12 = q20 = q21 = q22 = 0.0
        if revolute:
            co = math.cos(q[j])
            si = math.sin(q[j])
            v = 1.0 - co
            q00 = co + x * x * v
            q01 = x * y * v - z * si
            q02 = x * z * v + y * si
            q10 = y * x * v + z * si
            q11 = co + y * y * v
            q12 = y * z * v - x * si
            q20 = z * x * v - y * si
            q21 = z * y * v + x * si
            q22 = co + z * z * v
        for r in range(3):
            # row r of A = R_parent @ M_rot, and the joint origin
            b0 = frec[pi, 3 * r]
            b1 = frec[pi, 3 * r + 1]
            b2 = frec[pi, 3 * r + 2]
            a0 = b0 * frec[jr, 0] + b1 * frec[jr, 4] + b2 * frec[jr, 8]
            a1 = b0 * frec[jr, 1] + b1 * frec[jr, 5] + b2 * frec[jr, 9]
            a2 = b0 * frec[jr, 2] + b1 * frec[jr, 6] + b2 * frec[jr, 10]
            pr = b0 * frec[jr, 3] + b1 * frec[jr, 7] + b2 * frec[jr, 11] + frec[pi, 9 + r]
            if revolute:
                frec[i, 3 * r] = a0 * q00 + a1 * q10 + a2 * q20
                frec[i, 3 * r + 1] = a0 * q01 + a1 * q11 + a2 * q21
                frec[i, 3 * r + 2] = a0 * q02 + a1 * q12 + a2 * q22
                frec[i, 9 + r] = pr
            else:
                frec[i, 3 * r] = a0
                frec[i, 3 * r + 1] = a1
                frec[i, 3 * r + 2] = a2
                frec[i, 9 + r] = pr + (a0 * x + a1 * y + a2 * z) * q[j]


@_jit_inline
def _place(frec, fr, row):  # type: ignore[no-untyped-def]  # numba kernel: numba infers the types
    """``frec[row, 4:7] = R @ frec[row, 0:3] + p`` with the frame record ``fr``."""
    x = frec[row, 0]
    y = frec[row, 1]
    z = frec[row, 2]
    for r in range(3):
        frec[row, 4 + r] = (
            frec[fr, 3 * r] * x + frec[fr, 3 * r + 1] * y + frec[fr, 3 * r + 2] * z + frec[fr, 9 + r]
        )


@_jit_inline
def _obstacle_distance(x, y, z, frec, o, kind):  # type: ignore[no-untyped-def]  # numba kernel: numba infers the types
    """Distance [m] from point (x, y, z) (base frame) to the solid obstacle record ``o`` (0 inside)."""
    dx = x - frec[o, 9]
    dy = y - frec[o, 10]
    dz = z - frec[o, 11]
    if kind == _SPHERE:
        return math.sqrt(dx * dx + dy * dy + dz * dz) - frec[o, 12]
    # into the obstacle frame: R^T d
    lx = frec[o, 0] * dx + frec[o, 3] * dy + frec[o, 6] * dz
    ly = frec[o, 1] * dx + frec[o, 4] * dy + frec[o, 7] * dz
    lz = frec[o, 2] * dx + frec[o, 5] * dy + frec[o, 8] * dz
    if kind == _BOX:
        ex = max(abs(lx) - frec[o, 12], 0.0)
        ey = max(abs(ly) - frec[o, 13], 0.0)
        ez = max(abs(lz) - frec[o, 14], 0.0)
        return math.sqrt(ex * ex + ey * ey + ez * ez)
    er = max(math.sqrt(lx * lx + ly * ly) - frec[o, 12], 0.0)
    ez = max(abs(lz) - frec[o, 13], 0.0)
    return math.sqrt(er * er + ez * ez)


@_jit_inline
def _geometry_near(frec, irec, g, k, margin):  # type: ignore[no-untyped-def]  # numba kernel: numba infers the types
    """Whether a sphere of robot geometry ``g`` (placed) lies within ``margin`` of obstacle ``k``: the
    geometry's bounding ball against the obstacle's ball and the obstacle itself first."""
    gr = _h(irec, _HF_GEO) + g
    ob = _h(irec, _HF_OBS) + k
    gx = frec[gr, 4]
    gy = frec[gr, 5]
    gz = frec[gr, 6]
    grad = frec[gr, 3]
    dx = gx - frec[ob, 9]
    dy = gy - frec[ob, 10]
    dz = gz - frec[ob, 11]
    reach = grad + frec[ob, 15] + margin
    if dx * dx + dy * dy + dz * dz > reach * reach:
        return False
    kind = irec[_h(irec, _HI_OBS) + k, 0]
    if _obstacle_distance(gx, gy, gz, frec, ob, kind) > grad + margin:
        return False
    osp = _h(irec, _HF_SPH)
    gi = _h(irec, _HI_GEO) + g
    for sph in range(irec[gi, 1], irec[gi, 2]):
        sr = osp + sph
        if _obstacle_distance(frec[sr, 4], frec[sr, 5], frec[sr, 6], frec, ob, kind) <= frec[sr, 3] + margin:
            return True
    return False


@_jit_inline
def _self_pair_near(frec, irec, m, margin):  # type: ignore[no-untyped-def]  # numba kernel: numba infers the types
    """Whether the filter's self pair ``m`` (placed) has two spheres within ``margin``: the two
    geometries' bounding balls first, then every sphere pair."""
    ogf = _h(irec, _HF_GEO)
    osp = _h(irec, _HF_SPH)
    ogi = _h(irec, _HI_GEO)
    opi = _h(irec, _HI_PAIR)
    a = irec[opi + m, 0]
    b = irec[opi + m, 1]
    ra = ogf + a
    rb = ogf + b
    dx = frec[ra, 4] - frec[rb, 4]
    dy = frec[ra, 5] - frec[rb, 5]
    dz = frec[ra, 6] - frec[rb, 6]
    reach = frec[ra, 3] + frec[rb, 3] + margin
    if dx * dx + dy * dy + dz * dz > reach * reach:
        return False
    for sph in range(irec[ogi + a, 1], irec[ogi + a, 2]):
        sr = osp + sph
        for t in range(irec[ogi + b, 1], irec[ogi + b, 2]):
            tr = osp + t
            dx = frec[sr, 4] - frec[tr, 4]
            dy = frec[sr, 5] - frec[tr, 5]
            dz = frec[sr, 6] - frec[tr, 6]
            reach = frec[sr, 3] + frec[tr, 3] + margin
            if dx * dx + dy * dy + dz * dz <= reach * reach:
                return True
    return False


@_jit  # called, not inlined, by the kernels below: compiled once instead of once per kernel
def _certainly_free(q, frec, irec, hand_contact):  # type: ignore[no-untyped-def]  # numba kernel: numba infers the types
    G = _h(irec, _HI_G)
    n_obs = _h(irec, _HI_O)
    P = _h(irec, _HI_P)
    ofr = _h(irec, _HF_FRAME)
    osp = _h(irec, _HF_SPH)
    ogf = _h(irec, _HF_GEO)
    oob = _h(irec, _HF_OBS)
    oprm = _h(irec, _HF_PRM)
    ogi = _h(irec, _HI_GEO)
    ooi = _h(irec, _HI_OBS)
    n_bodies = _h(irec, _HI_B)
    obf = _h(irec, _HF_BODY)
    obi = _h(irec, _HI_BODY)
    omem = _h(irec, _HI_MEMBER)
    for j in range(q.shape[0]):
        if not math.isfinite(q[j]):  # NaN fails every comparison below: it would pass as "free"
            return False
    _frames_rec(q, frec, irec, _h(irec, _HF_JOINT), _h(irec, _HF_TBW), ofr, _h(irec, _HI_JOINT))
    for g in range(G):
        fr = ofr + irec[ogi + g, 0]
        _place(frec, fr, ogf + g)
        for s in range(irec[ogi + g, 1], irec[ogi + g, 2]):
            _place(frec, fr, osp + s)

    # robot vs obstacles: per body, then per geometry, then per sphere; at each level the ball vs the
    # obstacle's ball, then vs the obstacle itself
    margin = frec[oprm, 0] + frec[oprm, 2]
    for b in range(n_bodies):
        br = obf + b
        _place(frec, ofr + irec[obi + b, 0], br)
        bx = frec[br, 4]
        by = frec[br, 5]
        bz = frec[br, 6]
        brad = frec[br, 3]
        for k in range(n_obs):
            ob = oob + k
            dx = bx - frec[ob, 9]
            dy = by - frec[ob, 10]
            dz = bz - frec[ob, 11]
            reach = brad + frec[ob, 15] + margin
            if dx * dx + dy * dy + dz * dz > reach * reach:
                continue
            kind = irec[ooi + k, 0]
            if _obstacle_distance(bx, by, bz, frec, ob, kind) > brad + margin:
                continue
            target = irec[ooi + k, 1] != 0
            for m in range(irec[obi + b, 1], irec[obi + b, 2]):
                g = irec[omem + m, 0]
                if hand_contact and target and (irec[ogi + g, 3] & _HAND) != 0:
                    continue
                if _geometry_near(frec, irec, g, k, margin):
                    return False

    # self-collision pairs: bounding balls, then every sphere pair
    margin = frec[oprm, 1] + frec[oprm, 2]
    for m in range(P):  # noqa: SIM110  # a plain loop: numba compiles no generator into all()
        if _self_pair_near(frec, irec, m, margin):
            return False
    return True


@_jit_inline
def _inside_depth(x, y, z, frec, o, kind):  # type: ignore[no-untyped-def]  # numba kernel: numba infers the types
    """How deep point (x, y, z) (base frame) lies inside the solid obstacle record ``o`` [m] (<= 0: not)."""
    dx = x - frec[o, 9]
    dy = y - frec[o, 10]
    dz = z - frec[o, 11]
    if kind == _SPHERE:
        return frec[o, 12] - math.sqrt(dx * dx + dy * dy + dz * dz)
    lx = frec[o, 0] * dx + frec[o, 3] * dy + frec[o, 6] * dz
    ly = frec[o, 1] * dx + frec[o, 4] * dy + frec[o, 7] * dz
    lz = frec[o, 2] * dx + frec[o, 5] * dy + frec[o, 8] * dz
    if kind == _BOX:
        return min(frec[o, 12] - abs(lx), frec[o, 13] - abs(ly), frec[o, 14] - abs(lz))
    return min(frec[o, 12] - math.sqrt(lx * lx + ly * ly), frec[o, 13] - abs(lz))


@_jit  # called, not inlined (compiled once)
def _certainly_colliding(frec, irec, hand_contact):  # type: ignore[no-untyped-def]  # numba kernel: numba infers the types
    """Whether a witness point of a robot geometry lies inside a solid obstacle, or within the margin of
    one, at the configuration the last ``_certainly_free`` call placed (its frames and bounding balls):
    coal would then report a collision (``surface_witnesses``). False: not known."""
    G = _h(irec, _HI_G)
    n_obs = _h(irec, _HI_O)
    ofr = _h(irec, _HF_FRAME)
    ogf = _h(irec, _HF_GEO)
    oob = _h(irec, _HF_OBS)
    oprm = _h(irec, _HF_PRM)
    ogi = _h(irec, _HI_GEO)
    ooi = _h(irec, _HI_OBS)
    owf = _h(irec, _HF_WIT)
    owi = _h(irec, _HI_WIT)
    padding = frec[oprm, 0]
    tol = frec[oprm, 2]
    for g in range(G):
        gi = ogi + g
        if (irec[gi, 3] & _VS_OBSTACLES) == 0 or irec[owi + g, 1] == irec[owi + g, 0]:
            continue
        gr = ogf + g
        fr = ofr + irec[gi, 0]
        for k in range(n_obs):
            if irec[ooi + k, 2] == 0:  # a mesh obstacle's box is not solid
                continue
            if hand_contact and irec[ooi + k, 1] != 0 and (irec[gi, 3] & _HAND) != 0:
                continue
            ob = oob + k
            dx = frec[gr, 4] - frec[ob, 9]
            dy = frec[gr, 5] - frec[ob, 10]
            dz = frec[gr, 6] - frec[ob, 11]
            reach = frec[gr, 3] + frec[ob, 15] + padding
            if dx * dx + dy * dy + dz * dz > reach * reach:
                continue
            # a witness that counts lies within ``padding`` of the obstacle, and so does a sphere
            # around it (the spheres enclose the geometry): only a pair whose spheres come that near
            # can have one (a cage's bars are near most geometries' balls, rarely their spheres)
            if not _geometry_near(frec, irec, g, k, padding + tol):
                continue
            kind = irec[ooi + k, 0]
            for w in range(irec[owi + g, 0], irec[owi + g, 1]):
                wr = owf + w
                _place(frec, fr, wr)
                x = frec[wr, 4]
                y = frec[wr, 5]
                z = frec[wr, 6]
                if _inside_depth(x, y, z, frec, ob, kind) > tol:
                    return True
                if padding > tol and _obstacle_distance(x, y, z, frec, ob, kind) < padding - tol:
                    return True
    return False


@_jit  # called, not inlined (compiled once)
def _uncertain_pairs(frec, irec, hand_contact, out):  # type: ignore[no-untyped-def]  # numba kernel: numba infers the types
    """The pairs the spheres cannot clear at the configuration the last ``_certainly_free`` call placed
    (every geometry's frame, bounding ball and spheres); their number. Codes in ``out``: ``g * n_obs +
    k`` for robot geometry ``g`` vs obstacle ``k``, ``-(m + 1)`` for the filter's self pair ``m``. Every
    other pair is certainly free (the same tests as ``_certainly_free``, without its early exit), so
    coal need test only these (``CollisionChecker``'s narrow phase on a sphere broad phase)."""
    G = _h(irec, _HI_G)
    n_obs = _h(irec, _HI_O)
    P = _h(irec, _HI_P)
    oprm = _h(irec, _HF_PRM)
    ogi = _h(irec, _HI_GEO)
    ooi = _h(irec, _HI_OBS)
    n = 0
    margin = frec[oprm, 0] + frec[oprm, 2]
    for g in range(G):
        flags = irec[ogi + g, 3]
        if (flags & _VS_OBSTACLES) == 0:
            continue
        for k in range(n_obs):
            if hand_contact and irec[ooi + k, 1] != 0 and (flags & _HAND) != 0:
                continue
            if _geometry_near(frec, irec, g, k, margin):
                out[n] = g * n_obs + k
                n += 1
    margin = frec[oprm, 1] + frec[oprm, 2]
    for m in range(P):
        if _self_pair_near(frec, irec, m, margin):
            out[n] = -(m + 1)
            n += 1
    return n


@_jit
def uncertain_pairs_kernel(q, frec, irec, hand_contact, out):  # type: ignore[no-untyped-def]  # numba kernel: numba infers the types
    """``_uncertain_pairs`` at ``q`` (finite); 0 when the spheres clear every pair."""
    if _certainly_free(q, frec, irec, hand_contact):
        return 0
    return _uncertain_pairs(frec, irec, hand_contact, out)


@_jit
def classify_kernel(q, frec, irec, hand_contact):  # type: ignore[no-untyped-def]  # numba kernel: numba infers the types
    """0: certainly free, 1: certainly in collision (a witness inside an obstacle), 2: ask coal."""
    if _certainly_free(q, frec, irec, hand_contact):
        return 0
    for j in range(q.shape[0]):
        if not math.isfinite(q[j]):
            return 2
    return 1 if _certainly_colliding(frec, irec, hand_contact) else 2


@_jit
def classify_batch_kernel(Q, frec, irec, hand_contact, out):  # type: ignore[no-untyped-def]  # numba kernel: numba infers the types
    """``out[i] = classify(Q[i])`` for every row of ``Q`` ``(N, dof)``."""
    for i in range(Q.shape[0]):
        out[i] = classify_kernel(Q[i], frec, irec, hand_contact)


@_jit
def certainly_free_kernel(q, frec, irec, hand_contact):  # type: ignore[no-untyped-def]  # numba kernel: numba infers the types
    """Whether the spheres at ``q`` ``(dof,)`` clear every tested pair (True: free; False: maybe)."""
    return _certainly_free(q, frec, irec, hand_contact)


@_jit
def certainly_free_batch_kernel(Q, frec, irec, hand_contact, out):  # type: ignore[no-untyped-def]  # numba kernel: numba infers the types
    """``out[i] = certainly_free(Q[i])`` for every row of ``Q`` ``(N, dof)``."""
    for i in range(Q.shape[0]):
        out[i] = _certainly_free(Q[i], frec, irec, hand_contact)


@_jit
def sphere_centres_kernel(q, frec, irec, out):  # type: ignore[no-untyped-def]  # numba kernel: numba infers the types
    """Every sphere's centre at ``q`` in the base frame, ``out (S, 3)`` (for tests and diagnostics)."""
    _certainly_free(q, frec, irec, False)
    osp = _h(irec, _HF_SPH)
    for s in range(out.shape[0]):
        for c in range(3):
            out[s, c] = frec[osp + s, 4 + c]


_F64 = np.dtype(np.float64)


class SphereFilter:
    """The pre-filter of one checker: one robot, one scene (and target), one pair of margins."""

    def __init__(
        self,
        robot: Robot,
        geo: RobotGeometry,
        obstacles: list[Obstacle],
        target_index: int,
        self_pairs: list[tuple[int, int]],
        padding: float,
        self_padding: float,
    ) -> None:
        self.dof = robot.dof
        self.spheres = robot_spheres(robot, geo.representation)
        clearance = dict(zip(geo.self_pairs, self.spheres.pair_clearance.tolist(), strict=True))
        # pairs that can never come within the margin need no test (``pair_clearances``)
        pairs = [pq for pq in self_pairs if not clearance.get(pq, -np.inf) > self_padding + TOLERANCE]
        self.n_skipped_pairs = len(self_pairs) - len(pairs)
        #: The self pairs the filter tests (``-(m + 1)`` codes of ``uncertain_pairs`` index them).
        self.pairs: tuple[tuple[int, int], ...] = tuple(pairs)
        self.n_obstacles = len(obstacles)
        self._codes = np.empty(geo.n * len(obstacles) + len(pairs), dtype=np.int64)
        self.packed = pack_filter(
            robot_chain(robot), self.spheres, geo, obstacles, target_index, pairs, padding, self_padding
        )

    def certainly_free(self, q: FloatArray, hand_contact: bool) -> bool:
        """True when ``q`` ``(dof,)`` is certainly collision-free; False: maybe in collision."""
        if q.dtype != _F64 or not q.flags.c_contiguous or q.shape != (self.dof,):
            q = np.ascontiguousarray(q, dtype=np.float64).reshape(self.dof)
        return bool(certainly_free_kernel(q, self.packed.frec, self.packed.irec, hand_contact))

    def certainly_free_batch(self, Q: FloatArray, hand_contact: bool) -> BoolArray:
        """Per row of ``Q`` ``(N, dof)``: certainly free."""
        Q = np.ascontiguousarray(Q, dtype=np.float64)
        out = np.empty(Q.shape[0], dtype=np.bool_)
        certainly_free_batch_kernel(Q, self.packed.frec, self.packed.irec, hand_contact, out)
        return out

    def classify(self, q: FloatArray, hand_contact: bool) -> int:
        """0: ``q`` ``(dof,)`` certainly free; 1: certainly in collision; 2: ask coal."""
        if q.dtype != _F64 or not q.flags.c_contiguous or q.shape != (self.dof,):
            q = np.ascontiguousarray(q, dtype=np.float64).reshape(self.dof)
        return int(classify_kernel(q, self.packed.frec, self.packed.irec, hand_contact))

    def classify_batch(self, Q: FloatArray, hand_contact: bool) -> npt.NDArray[np.int8]:
        """Per row of ``Q`` ``(N, dof)``: ``classify``."""
        Q = np.ascontiguousarray(Q, dtype=np.float64)
        out = np.empty(Q.shape[0], dtype=np.int8)
        classify_batch_kernel(Q, self.packed.frec, self.packed.irec, hand_contact, out)
        return out

    def uncertain_pairs(self, q: FloatArray, hand_contact: bool) -> npt.NDArray[np.int64]:
        """The pair codes (``_uncertain_pairs``) the spheres cannot clear at ``q`` ``(dof,)``, finite;
        empty when ``q`` is certainly free. A view of a scratch buffer: one filter per thread."""
        if q.dtype != _F64 or not q.flags.c_contiguous or q.shape != (self.dof,):
            q = np.ascontiguousarray(q, dtype=np.float64).reshape(self.dof)
        n = uncertain_pairs_kernel(q, self.packed.frec, self.packed.irec, hand_contact, self._codes)
        return self._codes[:n]

    def sphere_centres(self, q: FloatArray) -> FloatArray:
        """Every sphere's centre ``(S, 3)`` at ``q`` in the base frame, [m]."""
        out = np.empty((self.spheres.n, 3))
        sphere_centres_kernel(
            np.ascontiguousarray(q, dtype=np.float64), self.packed.frec, self.packed.irec, out
        )
        return out
