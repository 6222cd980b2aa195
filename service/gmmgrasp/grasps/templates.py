"""Object templates: TSR sets of parallel-jaw grasps for primitive shapes (cylinder, box).

**Gripper convention** (TCP frame, checked against the Panda hand and Baxter's electric gripper, whose
``panda_hand`` / ``left_gripper_base_link`` z axis points out of the flange and whose fingers slide along
the frame's y axis):

* TCP z axis = approach direction, pointing from the palm into the object;
* TCP y axis = closing direction of the fingers (either sign: the jaws are symmetric);
* TCP x axis = y x z, completing a right-handed frame;
* TCP origin = the midpoint between the fingertips (Panda spec: 0.1034 m along ``panda_hand`` z).

``finger_depth`` is how far an object may enter between the fingers, measured from the fingertips back
towards the palm; ``max_opening`` is the widest jaw opening. A face or section wider than
``max_opening - 2 * clearance`` yields no TSR.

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
from gmmgrasp.kinematics.se3 import FloatArray
from gmmgrasp.robots.spec import GripperSpec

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
    """Tunables of the grasp templates (defaults suit a parallel-jaw gripper and the paper's can)."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    clearance: float = Field(
        default=0.005, ge=0.0, description="free space kept between the object and jaws or palm, [m]"
    )
    edge_margin: float = Field(
        default=0.01, ge=0.0, description="fingers stay this far from an object's edges when sliding, [m]"
    )
    min_tip_past_axis: float = Field(
        default=-0.5,
        ge=-1.0,
        le=1.0,
        description="cylinder side grasps: least fingertip travel past the axis, as a fraction of the "
        "radius (negative: the tips may stop short of the axis, gripping a chord)",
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


def cylinder_tsrs(
    cylinder: Cylinder, gripper: GripperSpec | None = None, options: TemplateOptions | None = None
) -> list[TSR]:
    """Parallel-jaw grasp TSRs of a cylinder; empty when nothing fits the gripper.

    * side (and flipped): approach radially, full turn of yaw about the axis, TCP height along the axis
      within ``+-(height/2 - edge_margin)``; the fingertips go as deep as the palm allows
      (``finger_depth - radius - clearance`` past the axis), which must be at least ``min_tip_past_axis``
      times the radius; needs ``2 radius <= max_opening - 2 clearance``.
    * top (bottom): approach along -z (+z) onto the cap, full turn about the axis (which covers the
      flipped grasp), fingertips ``min(finger_depth, height) - clearance`` below the cap; same width rule.
    """
    g = gripper or GripperSpec()
    o = options or TemplateOptions()
    r, h = cylinder.radius, cylinder.height
    fits = 2.0 * r <= g.max_opening - 2.0 * o.clearance
    out: list[TSR] = []
    if not fits:
        return out
    full_turn = [-math.pi, math.pi]
    if o.side:
        tip_past_axis = g.finger_depth - r - o.clearance
        if tip_past_axis >= o.min_tip_past_axis * r:
            half_z = max(h / 2.0 - o.edge_margin, 0.0)
            Bw = np.array([[0.0, 0.0], [0.0, 0.0], [-half_z, half_z], [0.0, 0.0], [0.0, 0.0], full_turn])
            # TSR frame = object frame; yaw turns it about the axis, so +x_w is the radial direction the
            # gripper comes from and the TCP sits tip_past_axis beyond the axis along -x_w.
            p_w_tcp = [-tip_past_axis, 0.0, 0.0]
            out.append(TSR.from_arrays(np.eye(4), _transform(_R_W_TCP_SIDE, p_w_tcp), Bw, name="side"))
            if o.include_flipped:
                out.append(
                    TSR.from_arrays(
                        np.eye(4), _transform(_R_W_TCP_SIDE_FLIPPED, p_w_tcp), Bw, name="side-flipped"
                    )
                )
    depth = min(g.finger_depth, h) - o.clearance
    Bw_cap = np.array([[0.0, 0.0]] * 5 + [full_turn])
    if o.top and depth > 0.0:
        out.append(
            TSR.from_arrays(
                np.eye(4), _transform(_R_W_TCP_DOWN, [0.0, 0.0, h / 2.0 - depth]), Bw_cap, name="top"
            )
        )
    if o.bottom and depth > 0.0:
        # TSR frame turned half a turn about x so that its +z is the outward normal of the bottom cap.
        T0_w = _transform(np.diag([1.0, -1.0, -1.0]), [0.0, 0.0, 0.0])
        out.append(
            TSR.from_arrays(
                T0_w, _transform(_R_W_TCP_DOWN, [0.0, 0.0, h / 2.0 - depth]), Bw_cap, name="bottom"
            )
        )
    return out


def box_tsrs(
    box: Box, gripper: GripperSpec | None = None, options: TemplateOptions | None = None
) -> list[TSR]:
    """Parallel-jaw grasp TSRs of a box: per face in ``options.box_faces``, per closing axis that fits.

    For a face with outward normal ``n`` and tangent axes ``a``, ``b``: closing along ``a`` needs
    ``size_a <= max_opening - 2 clearance``; the TCP then slides along ``b`` within
    ``+-(size_b/2 - edge_margin)`` (0 if the face is narrower), approach ``-n``, fingertips
    ``min(finger_depth, size_n) - clearance`` inside the face. Each fitting (face, closing axis) gives one
    TSR, and a second one turned half a turn about the approach when ``include_flipped``. A face wider
    than the gripper in both tangent directions gives none.
    """
    g = gripper or GripperSpec()
    o = options or TemplateOptions()
    size = box.size
    width_limit = g.max_opening - 2.0 * o.clearance
    out: list[TSR] = []
    for face in o.box_faces:
        sign = 1.0 if face[0] == "+" else -1.0
        n_axis = "xyz".index(face[1])
        depth = min(g.finger_depth, size[n_axis]) - o.clearance
        if depth <= 0.0:
            continue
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
            R0_w = np.column_stack([x_w, y_w, z_w])
            half_slide = max(size[slide_axis] / 2.0 - o.edge_margin, 0.0)
            Bw = np.zeros((6, 2))
            Bw[0] = [-half_slide, half_slide]
            p_w_tcp = [0.0, 0.0, size[n_axis] / 2.0 - depth]
            label = f"{face}/close-{'xyz'[close_axis]}"
            T0_w = _transform(R0_w, [0.0, 0.0, 0.0])
            out.append(TSR.from_arrays(T0_w, _transform(_R_W_TCP_DOWN, p_w_tcp), Bw, name=label))
            if o.include_flipped:
                out.append(
                    TSR.from_arrays(
                        T0_w, _transform(_R_W_TCP_DOWN_FLIPPED, p_w_tcp), Bw, name=label + "-flipped"
                    )
                )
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
    tsrs = (
        cylinder_tsrs(template, gripper, options)
        if isinstance(template, Cylinder)
        else box_tsrs(template, gripper, options)
    )
    if not tsrs:
        raise InvalidInputError(
            f"{template} has no grasp for this gripper (max opening {gripper.max_opening:g} m, "
            f"finger depth {gripper.finger_depth:g} m)",
            field="object",
        )
    return TSRSet.from_tsrs(tsrs, volume_options=options.volume)
