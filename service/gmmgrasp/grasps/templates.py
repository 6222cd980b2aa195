"""Object templates: TSR sets of parallel-jaw grasps for primitive shapes (cylinder, box).

**Gripper convention** (TCP frame, checked against the Panda hand and Baxter's electric gripper, whose
``panda_hand`` / ``left_gripper_base_link`` z axis points out of the flange and whose fingers slide along
the frame's y axis):

* TCP z axis = approach direction, pointing from the palm into the object;
* TCP y axis = closing direction of the fingers (either sign: the jaws are symmetric);
* TCP x axis = y x z, completing a right-handed frame;
* TCP origin = the midpoint between the fingertips (Panda spec: 0.1034 m along ``panda_hand`` z).

``finger_depth`` is how far an object may enter between the fingers, measured from the fingertips back
towards the palm; ``max_opening`` is the widest jaw opening (the gap between the finger collision
geometries at the spec's finger positions). A face or section wider than
``max_opening - 2 * jaw_clearance`` yields no TSR.

**Why ranges.** The grasps real scenes need are rarely the deepest one: a can deep in a bin is held by
its rim (the arm cannot reach further down), a can in a shelf by a chord short of its axis (the hand
cannot pass the shelf's back), a cube in a cage near its top edge. So every template grasp spans its
depth (``min_grasp_depth`` to the palm) and side grasps span how far short of the axis they stop; the
reachability table and the collision checks then choose within the range.

Object frames: a cylinder's origin is its centroid with z along the axis; a box's origin is its centroid
with axes along its edges (``size = (x, y, z)`` full edge lengths).
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass
from typing import Literal

import numpy as np
from pydantic import BaseModel, ConfigDict, Field

from gmmgrasp.errors import InvalidInputError
from gmmgrasp.grasps.tsr import TSR, TSRSet, TSRVolumeOptions
from gmmgrasp.robots.spec import GripperSpec
from gmmgrasp.se3 import FloatArray

BoxFace = Literal["+x", "-x", "+y", "-y", "+z", "-z"]
ALL_BOX_FACES: tuple[BoxFace, ...] = ("+x", "-x", "+y", "-y", "+z", "-z")

# TCP orientation in a TSR frame whose +x axis points radially out of a cylinder and whose z is the
# cylinder axis: approach -x_w, closing +y_w, so x_tcp = y x z = +z_w. This is Ry(-pi/2).
_R_W_TCP_SIDE = np.array([[0.0, 0.0, -1.0], [0.0, 1.0, 0.0], [1.0, 0.0, 0.0]])
# Same approach, gripper turned half a turn about it (closing -y_w, x_tcp = -z_w).
_R_W_TCP_SIDE_FLIPPED = np.array([[0.0, 0.0, -1.0], [0.0, -1.0, 0.0], [-1.0, 0.0, 0.0]])
# Approach -z_w (down onto a face whose outward normal is +z_w), closing +y_w: x_tcp = -x_w.
_R_W_TCP_DOWN = np.diag([-1.0, 1.0, -1.0])
_R_W_TCP_DOWN_FLIPPED = np.diag([1.0, -1.0, -1.0])


class TemplateOptions(BaseModel):
    """Tunables of the grasp templates (defaults suit a parallel-jaw gripper and the MotionBenchMaker cans).

    Grasp depth is a range, not one value: from ``min_grasp_depth`` (fingertips just past the rim or the
    face's edge) to as deep as the palm allows (``finger_depth - clearance``). Cylinder side grasps may
    stop short of the axis, gripping a chord, by up to ``max_short_of_axis`` of the radius.
    """

    model_config = ConfigDict(extra="forbid", frozen=True)

    clearance: float = Field(
        default=0.005, ge=0.0, description="free space kept between the object and the palm, [m]"
    )
    jaw_clearance: float = Field(
        default=0.001,
        ge=0.0,
        description="free space between the object and each open jaw, [m]: an object fits when its width "
        "is at most max_opening - 2 jaw_clearance (max_opening is the gap between the finger collision "
        "geometries, which a test checks for the shipped robots)",
    )
    min_grasp_depth: float = Field(
        default=0.0,
        ge=0.0,
        description="shallowest grasp: how far the fingertips reach past a cap's rim or a face's edge, [m] "
        "(0: from the rim, a fingertip pinch; raise it to demand more of the fingers on the object)",
    )
    edge_margin: float = Field(
        default=0.005, ge=0.0, description="fingers stay this far from an object's edges when sliding, [m]"
    )
    max_short_of_axis: float = Field(
        default=0.6,
        ge=-1.0,
        le=1.0,
        description="cylinder side grasps: farthest the fingertips may stop short of the axis, as a "
        "fraction of the radius (0.6: the jaws touch the can 37 deg off their closing line; 0: the tips "
        "must reach the axis; negative: they must pass it)",
    )
    cap_off_axis: float = Field(
        default=0.2,
        ge=0.0,
        le=0.9,
        description="cylinder cap grasps: farthest the TCP may sit off the axis (in the cap plane), as a "
        "fraction of the radius (0.2: the jaws close on a chord 98 % of the diameter; an arm at the edge "
        "of its reach often gets to the rim only a few mm off the axis)",
    )
    side: bool = Field(default=True, description="cylinder: grasps from the side (radial approach)")
    top: bool = Field(default=True, description="cylinder: grasps from the top cap (approach -z)")
    bottom: bool = Field(default=False, description="cylinder: grasps from the bottom cap (approach +z)")
    include_flipped: bool = Field(
        default=True,
        description="also the grasp turned half a turn about the approach axis (a different wrist pose)",
    )
    box_faces: tuple[BoxFace, ...] = Field(
        default=("+x", "-x", "+y", "-y", "+z"),
        description="box faces to approach (outward normal); the bottom -z is off by default",
    )
    max_tilt: float = Field(
        default=math.pi / 4,
        ge=0.0,
        le=math.pi / 2,
        description="box grasps: farthest the hand may turn about its closing axis from a face's normal, "
        "towards a neighbouring face in box_faces, [rad] (pi/4: the tilted grasps of two neighbouring "
        "faces meet half way; 0: face-normal grasps only)",
    )
    volume: TSRVolumeOptions = TSRVolumeOptions()


def _transform(R: FloatArray, p: FloatArray | list[float]) -> FloatArray:
    T = np.eye(4)
    T[:3, :3] = R
    T[:3, 3] = p
    return T


def _positive(value: float, name: str) -> float:
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise InvalidInputError(f"{name} must be a number in [m], got {value!r}", field=name) from None
    if not (math.isfinite(v) and v > 0.0):
        raise InvalidInputError(f"{name} must be a finite number > 0 [m], got {value!r}", field=name)
    return v


@dataclass(frozen=True)
class Cylinder:
    """A cylinder: ``radius`` and ``height`` in [m]; frame at the centroid, z along the axis."""

    radius: float
    height: float

    def __post_init__(self) -> None:
        # plain floats: the value is hashed (template TSR sets are cached) and printed in messages
        object.__setattr__(self, "radius", _positive(self.radius, "radius"))
        object.__setattr__(self, "height", _positive(self.height, "height"))

    def tsr_set(self, gripper: GripperSpec | None = None, options: TemplateOptions | None = None) -> TSRSet:
        """The grasp TSRs (``cylinder_tsrs``); raises when none fits the gripper."""
        return template_tsr_set(self, gripper, options)


@dataclass(frozen=True)
class Box:
    """A box with full edge lengths ``size_x, size_y, size_z`` in [m]; frame at the centroid."""

    size_x: float
    size_y: float
    size_z: float

    def __post_init__(self) -> None:
        for name in ("size_x", "size_y", "size_z"):
            object.__setattr__(self, name, _positive(getattr(self, name), name))

    @property
    def size(self) -> FloatArray:
        return np.array([self.size_x, self.size_y, self.size_z])

    def tsr_set(self, gripper: GripperSpec | None = None, options: TemplateOptions | None = None) -> TSRSet:
        """The grasp TSRs (``box_tsrs``); raises when none fits the gripper."""
        return template_tsr_set(self, gripper, options)


ObjectTemplate = Cylinder | Box

#: The paper's test object, a soda can (radius 33 mm, height 115 mm).
PAPER_CAN = Cylinder(radius=0.033, height=0.115)


#: Largest spacing of the radial levels of cylinder side grasps, [m].
SIDE_LEVEL_STEP = 0.004


def _levels(lo: float, hi: float) -> list[float]:
    """Evenly spaced values from ``lo`` to ``hi`` (both included) at most ``SIDE_LEVEL_STEP`` apart."""
    if hi < lo:
        return []
    n = max(math.ceil((hi - lo) / SIDE_LEVEL_STEP - 1e-9), 0) + 1
    return [float(v) for v in np.linspace(lo, hi, n)] if n > 1 else [lo]


def _depth_range(gripper: GripperSpec, options: TemplateOptions, extent: float) -> tuple[float, float] | None:
    """``(shallowest, deepest)`` fingertip depth [m] into an object ``extent`` [m] deep; None: no grasp."""
    deepest = min(gripper.finger_depth, extent) - options.clearance
    if deepest <= 0.0:
        return None
    return min(options.min_grasp_depth, deepest), deepest


def cylinder_tsrs(
    cylinder: Cylinder, gripper: GripperSpec | None = None, options: TemplateOptions | None = None
) -> list[TSR]:
    """Parallel-jaw grasp TSRs of a cylinder; empty when nothing fits the gripper.

    * side (and flipped): approach radially, full turn of yaw about the axis, TCP height along the axis
      within ``+-(height/2 - edge_margin)``; the fingertips stop anywhere from as deep as the palm allows
      (``finger_depth - radius - clearance`` past the axis) to ``max_short_of_axis`` radii short of it
      (and at least ``min_grasp_depth`` past the near surface). Needs
      ``2 radius <= max_opening - 2 jaw_clearance``.
    * top (bottom): approach along -z (+z) onto the cap, full turn about the axis (which covers the
      flipped grasp), fingertips from ``min_grasp_depth`` to ``min(finger_depth, height) - clearance``
      below the cap, the TCP up to ``cap_off_axis`` radii off the axis in x and y (the jaws then close
      on a chord; MotionBenchMaker's bin goals hold the rim 2-5 mm off the axis, where an arm at the
      edge of its reach gets to and the centred pose is out of reach); same width rule.
    """
    return _cylinder_tsrs_weighted(cylinder, gripper or GripperSpec(), options or TemplateOptions())[0]


def _cylinder_tsrs_weighted(
    cylinder: Cylinder, g: GripperSpec, o: TemplateOptions
) -> tuple[list[TSR], list[float]]:
    """``cylinder_tsrs`` and each TSR's sampling weight: its volume, the side levels sharing theirs.

    The levels of a side grasp share the volume of the continuous radial range they stand for, so
    splitting the range into levels does not change how often side grasps are drawn against top ones.
    """
    r, h = cylinder.radius, cylinder.height
    out: list[TSR] = []
    weights: list[float] = []
    if 2.0 * r > g.max_opening - 2.0 * o.jaw_clearance:
        return out, weights
    full_turn = [-math.pi, math.pi]
    if o.side:
        # s: how far the fingertips (the TCP) stop short of the axis, along the radial direction the
        # gripper comes from; negative: past the axis.
        s_deep = -(g.finger_depth - r - o.clearance)
        s_shallow = min(o.max_short_of_axis * r, r - o.min_grasp_depth)
        half_z = max(h / 2.0 - o.edge_margin, 0.0)
        Bw = np.array([[0.0, 0.0], [0.0, 0.0], [-half_z, half_z], [0.0, 0.0], [0.0, 0.0], full_turn])
        # A TSR's translation bounds live in its unrotated frame, so a radial range under a free yaw is
        # not one TSR: the range becomes levels at most SIDE_LEVEL_STEP apart, one TSR each (TSR frame =
        # object frame; yaw turns the TCP offset, so +x_w is the radial direction the gripper comes from
        # and the TCP sits at x_w = s, beyond the axis when negative).
        levels = _levels(s_deep, s_shallow)
        res = o.volume.translation_resolution
        share = max(s_shallow - s_deep, res) / res / max(len(levels), 1)
        rotations = [("side", _R_W_TCP_SIDE)] + (
            [("side-flipped", _R_W_TCP_SIDE_FLIPPED)] if o.include_flipped else []
        )
        for s_k in levels:
            tag = f"@{1e3 * s_k:+.1f}mm" if len(levels) > 1 else ""
            for name, R in rotations:
                tsr = TSR.from_arrays(np.eye(4), _transform(R, [s_k, 0.0, 0.0]), Bw, name=name + tag)
                out.append(tsr)
                weights.append(tsr.volume(o.volume) * share)
    depths = _depth_range(g, o, h)
    if depths is not None:
        shallow, deep = depths
        # TSR frame z is the cap's outward normal: +Bw z moves the TCP out, from the deepest grasp up.
        off = o.cap_off_axis * r
        Bw_cap = np.array(
            [[-off, off], [-off, off], [0.0, deep - shallow], [0.0, 0.0], [0.0, 0.0], full_turn]
        )
        T_w_tcp = _transform(_R_W_TCP_DOWN, [0.0, 0.0, h / 2.0 - deep])
        caps = [("top", np.eye(4))] if o.top else []
        if o.bottom:
            # TSR frame turned half a turn about x so that its +z is the outward normal of the bottom cap.
            caps.append(("bottom", _transform(np.diag([1.0, -1.0, -1.0]), [0.0, 0.0, 0.0])))
        centred = Bw_cap.copy()
        centred[:2] = 0.0
        for name, T0_w in caps:
            tsr = TSR.from_arrays(T0_w, T_w_tcp, Bw_cap, name=name)
            out.append(tsr)
            # weighted as the centred cap: the off-axis margin widens what is accepted, not how often
            # cap grasps are drawn against side grasps
            weights.append(TSR.from_arrays(T0_w, T_w_tcp, centred, name=name).volume(o.volume))
    return out, weights


def box_tsrs(
    box: Box, gripper: GripperSpec | None = None, options: TemplateOptions | None = None
) -> list[TSR]:
    """Parallel-jaw grasp TSRs of a box: per face in ``options.box_faces``, per closing axis that fits.

    For a face with outward normal ``n`` and tangent axes ``a``, ``b``: closing along ``a`` needs
    ``size_a <= max_opening - 2 jaw_clearance``; the TCP then slides along ``b`` within
    ``+-(size_b/2 - edge_margin)`` (0 if the face is narrower), approach ``-n``, fingertips from
    ``min_grasp_depth`` to ``min(finger_depth, size_n) - clearance`` inside the face. Each fitting (face,
    closing axis) gives one TSR, and a second one turned half a turn about the approach when
    ``include_flipped``. A face wider than the gripper in both tangent directions gives none.

    **Tilted grasps.** Turning the hand about its closing axis keeps the jaws square to the two faces
    they close on, so it is still a parallel-jaw grasp of the same faces; only the palm comes nearer
    the box's edge. For every (face, closing axis) and each direction towards a neighbouring face along
    ``b`` that is in ``box_faces``, one TSR (and its flipped twin): the hand turned by ``t`` in
    ``[0, max_tilt]`` about the closing axis, the fingertips at distance ``s`` from the centroid along
    the turned normal. The box reaches ``r(t) = size_n/2 cos t + size_b/2 sin t`` along that normal, so
    the palm stays clear (``r(t) <= s + finger_depth - clearance``) and the fingertips stay on the box
    (``s <= r(t) - min_grasp_depth``) for every ``t`` when ``s`` lies in ``[max r - finger_depth +
    clearance, min r - min_grasp_depth]``. In the TSR the depth is a translation along the face normal
    before the turn, so at a turn ``t`` the approach passes ``z sin t`` from the centroid and the tips
    lie ``z cos t`` farther out (``z`` the depth offset): both within the bounds above (``cos t <= 1``;
    the palm's plane does not depend on the offset). Two neighbouring faces' tilts meet at ``pi/4``:
    the whole quarter turn between a side and the top is covered (a cube behind a cage's front bar,
    reached from above it).
    """
    return _box_tsrs_weighted(box, gripper or GripperSpec(), options or TemplateOptions())[0]


def _box_tsrs_weighted(box: Box, g: GripperSpec, o: TemplateOptions) -> tuple[list[TSR], list[float]]:
    """``box_tsrs`` and each TSR's sampling weight: the face grasp's volume, each tilted TSR too (so
    every tilt direction is drawn as often as its face grasp)."""
    size = box.size
    width_limit = g.max_opening - 2.0 * o.jaw_clearance
    out: list[TSR] = []
    weights: list[float] = []
    rotations = [("", _R_W_TCP_DOWN)] + ([("-flipped", _R_W_TCP_DOWN_FLIPPED)] if o.include_flipped else [])
    for face in o.box_faces:
        sign = 1.0 if face[0] == "+" else -1.0
        n_axis = "xyz".index(face[1])
        depths = _depth_range(g, o, float(size[n_axis]))
        if depths is None:
            continue
        shallow, deep = depths
        tangents = [a for a in range(3) if a != n_axis]
        for close_axis in tangents:
            if size[close_axis] > width_limit:
                continue
            slide_axis = next(a for a in tangents if a != close_axis)
            # TSR frame: z_w = outward normal, y_w = closing axis, x_w = slide axis (sign chosen so the
            # frame is right-handed), origin at the box centroid.
            z_w = np.zeros(3)
            z_w[n_axis] = sign
            y_w = np.zeros(3)
            y_w[close_axis] = 1.0
            x_w = np.cross(y_w, z_w)
            T0_w = _transform(np.column_stack([x_w, y_w, z_w]), [0.0, 0.0, 0.0])
            half_slide = max(size[slide_axis] / 2.0 - o.edge_margin, 0.0)
            Bw = np.zeros((6, 2))
            Bw[0] = [-half_slide, half_slide]
            Bw[2] = [0.0, deep - shallow]  # from the deepest grasp out towards the face
            p_w_tcp = [0.0, 0.0, size[n_axis] / 2.0 - deep]
            label = f"{face}/close-{'xyz'[close_axis]}"
            face_weight = 0.0
            for suffix, R in rotations:
                tsr = TSR.from_arrays(T0_w, _transform(R, p_w_tcp), Bw, name=label + suffix)
                face_weight = tsr.volume(o.volume)
                out.append(tsr)
                weights.append(face_weight)
            for towards, Bw_tilt, d_min in _tilts(size, n_axis, slide_axis, x_w, g, o):
                for suffix, R in rotations:
                    name = f"{label}/tilt{towards}{suffix}"
                    out.append(TSR.from_arrays(T0_w, _transform(R, [0.0, 0.0, d_min]), Bw_tilt, name=name))
                    weights.append(face_weight)
    return out, weights


def _tilts(
    size: FloatArray, n_axis: int, slide_axis: int, x_w: FloatArray, g: GripperSpec, o: TemplateOptions
) -> list[tuple[str, FloatArray, float]]:
    """The tilted grasps of one (face, closing axis) (``box_tsrs``): per direction towards a neighbouring
    face in ``box_faces``, its name, its ``Bw`` (pitch about the closing axis y_w; z: how much farther
    than ``d_min`` from the centroid the fingertips are) and ``d_min`` [m]."""
    if o.max_tilt <= 0.0:
        return []
    a, b, t = float(size[n_axis]) / 2.0, float(size[slide_axis]) / 2.0, o.max_tilt
    # s(t) = a cos t + b sin t is concave on [0, pi/2]: its least value is at an end, its largest at
    # atan2(b, a) (where s = hypot(a, b)) when that lies within the tilt
    s_end = a * math.cos(t) + b * math.sin(t)
    s_max = math.hypot(a, b) if math.atan2(b, a) <= t else max(a, s_end)
    d_min = s_max - g.finger_depth + o.clearance
    d_max = min(a, s_end) - o.min_grasp_depth
    out: list[tuple[str, FloatArray, float]] = []
    if d_max < d_min:
        return out
    for direction in (1.0, -1.0):
        # a positive pitch about y_w turns the approach normal z_w towards +x_w
        towards = ("+" if direction * x_w[slide_axis] > 0.0 else "-") + "xyz"[slide_axis]
        if towards not in o.box_faces:
            continue
        Bw = np.zeros((6, 2))
        Bw[2] = [0.0, d_max - d_min]
        Bw[4] = [0.0, t] if direction > 0.0 else [-t, 0.0]
        out.append((towards, Bw, d_min))
    return out


def template_tsr_set(
    template: ObjectTemplate, gripper: GripperSpec | None = None, options: TemplateOptions | None = None
) -> TSRSet:
    """The TSR set of a template; raises ``InvalidInputError`` when no grasp fits the gripper.

    Cached: templates, gripper specs and options are immutable values, and a service asked for grasps
    of the same object over and over should not rebuild (and revalidate) its TSRs each time.
    """
    return _cached_tsr_set(template, gripper or GripperSpec(), options or TemplateOptions())


@functools.lru_cache(maxsize=256)
def _cached_tsr_set(template: ObjectTemplate, gripper: GripperSpec, options: TemplateOptions) -> TSRSet:
    if isinstance(template, Cylinder):
        tsrs, weights = _cylinder_tsrs_weighted(template, gripper, options)
    else:
        tsrs, weights = _box_tsrs_weighted(template, gripper, options)
    if not tsrs:
        raise InvalidInputError(
            f"{template} has no grasp for this gripper (max opening {gripper.max_opening:g} m, "
            f"finger depth {gripper.finger_depth:g} m)",
            field="object",
        )
    return TSRSet.from_tsrs(tsrs, weights=weights)
