"""Floor geometry of base placement: the region a mobile base may stand in, its footprint, floor obstacles.

Everything is 2D in the map's floor plane (x, y in [m], yaw in [rad] about the map's z) and vectorised
over candidate bases. Hand-written with numpy rather than shapely: the tests are one convex polygon
against thousands of circles or rotated rectangles at once, a few array operations, where shapely would
build a geometry object per candidate base.
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt
from scipy.spatial import ConvexHull, QhullError

from gmmgrasp.collision.scene import Box
from gmmgrasp.robots.spec import FootprintSpec

FloatArray = npt.NDArray[np.float64]
BoolArray = npt.NDArray[np.bool_]


def polygon_area(vertices: FloatArray) -> float:
    """Area of a simple polygon ``(V, 2)`` [m^2] (shoelace; either winding)."""
    x, y = vertices[:, 0], vertices[:, 1]
    return float(abs(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1))) / 2.0)


def points_in_polygon(points: FloatArray, vertices: FloatArray) -> BoolArray:
    """Per point ``(N, 2)``: inside the simple polygon ``(V, 2)`` (even-odd rule; edges count as inside)."""
    a = vertices
    b = np.roll(vertices, -1, axis=0)
    px, py = points[:, 0:1], points[:, 1:2]
    ax, ay, bx, by = a[:, 0], a[:, 1], b[:, 0], b[:, 1]
    crosses = (ay > py) != (by > py)
    with np.errstate(divide="ignore", invalid="ignore"):
        x_at = ax + (py - ay) * (bx - ax) / (by - ay)
    inside = (np.count_nonzero(crosses & (px < x_at), axis=1) % 2) == 1
    on_edge = _segment_distance(points, a, b).min(axis=1) <= 1e-9
    result: npt.NDArray[np.bool_] = inside | on_edge
    return result


def _segment_distance(points: FloatArray, a: FloatArray, b: FloatArray) -> FloatArray:
    """Distances ``(N, E)`` of points ``(N, 2)`` to the segments ``a[e] -> b[e]`` ``(E, 2)``."""
    ab = b - a
    ab2 = np.maximum((ab * ab).sum(axis=1), 1e-300)
    rel = points[:, None, :] - a[None]
    t = np.clip((rel * ab[None]).sum(axis=2) / ab2, 0.0, 1.0)
    closest = a[None] + t[..., None] * ab[None]
    d: FloatArray = np.linalg.norm(points[:, None, :] - closest, axis=2)
    return d


def box_outline(box: Box) -> FloatArray:
    """Counter-clockwise convex outline ``(V, 2)`` of a box's shadow on the floor (its corners projected)."""
    signs = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)], dtype=np.float64)
    corners = (signs * (box.size / 2.0)) @ box.T_base_obj[:3, :3].T + box.T_base_obj[:3, 3]
    xy = corners[:, :2]
    try:
        hull = ConvexHull(xy)  # vertices come counter-clockwise for 2D hulls
    except QhullError:  # a shadow too thin for qhull (sub-micrometre edges): its bounding rectangle
        (x0, y0), (x1, y1) = xy.min(axis=0), xy.max(axis=0)
        return np.array([[x0, y0], [x1, y0], [x1, y1], [x0, y1]], dtype=np.float64)
    out: FloatArray = xy[hull.vertices]
    return out


def box_bottom(box: Box) -> float:
    """Lowest z of a box's corners, [m]."""
    half = np.abs(box.T_base_obj[:3, :3]) @ (box.size / 2.0)
    return float(box.T_base_obj[2, 3] - half[2])


def footprint_collides(
    footprint: FootprintSpec, xy: FloatArray, yaw: FloatArray, outline: FloatArray, padding: float
) -> BoolArray:
    """Per base ``(N,)`` at ``xy`` ``(N, 2)``, ``yaw`` ``(N,)``: its footprint, grown by ``padding`` [m],
    overlaps the convex counter-clockwise ``outline`` ``(V, 2)``."""
    a = outline
    b = np.roll(outline, -1, axis=0)
    edge = b - a
    normal = np.stack([edge[:, 1], -edge[:, 0]], axis=1)  # outward for a counter-clockwise outline
    normal /= np.maximum(np.linalg.norm(normal, axis=1, keepdims=True), 1e-300)
    if footprint.type == "circle":
        assert footprint.radius is not None
        r = footprint.radius + padding
        # the centre is inside, or within r of an edge
        inside = (((xy[:, None, :] - a[None]) * normal[None]).sum(axis=2) <= 0.0).all(axis=1)
        touches: npt.NDArray[np.bool_] = inside | (_segment_distance(xy, a, b).min(axis=1) < r)
        return touches
    assert footprint.size_x is not None and footprint.size_y is not None
    hx, hy = footprint.size_x / 2.0 + padding, footprint.size_y / 2.0 + padding
    c, s = np.cos(yaw), np.sin(yaw)
    ux = np.stack([c, s], axis=1)  # the footprint's own x and y axes in the map, (N, 2)
    uy = np.stack([-s, c], axis=1)
    # separating axes: the outline's edge normals and the rectangle's two axes
    centre = xy @ normal.T  # (N, E)
    extent = hx * np.abs(ux @ normal.T) + hy * np.abs(uy @ normal.T)
    proj = a @ normal.T  # (V, E)
    gap = (centre - extent > proj.max(axis=0)) | (centre + extent < proj.min(axis=0))
    separated: npt.NDArray[np.bool_] = gap.any(axis=1)
    for axis, half in ((ux, hx), (uy, hy)):
        p = np.einsum("vd,nd->nv", a, axis)  # outline vertices on the axis, (N, V)
        mid = (xy * axis).sum(axis=1)
        separated |= (p.max(axis=1) < mid - half) | (p.min(axis=1) > mid + half)
    return ~separated
