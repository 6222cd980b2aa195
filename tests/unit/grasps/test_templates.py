"""Object templates: TSR counts, gripper-width rule, and the geometry of the generated grasps."""

from __future__ import annotations

import math

import numpy as np
import pytest

from gmmgrasp.errors import InvalidInputError
from gmmgrasp.grasps import PAPER_CAN, Box, Cylinder, TemplateOptions, box_tsrs, cylinder_tsrs
from gmmgrasp.robots import Robot
from gmmgrasp.robots.spec import GripperSpec

PANDA_HAND = GripperSpec(max_opening=0.08, finger_depth=0.04)


def test_paper_can_gives_side_flipped_side_and_top() -> None:
    tsrs = cylinder_tsrs(PAPER_CAN, PANDA_HAND)
    assert [t.name for t in tsrs] == ["side", "side-flipped", "top"]
    assert tsrs[0].free_dims == ("z", "yaw") and tsrs[2].free_dims == ("yaw",)
    s = PAPER_CAN.tsr_set(PANDA_HAND)
    # volume rule: side (0.095 m x 2pi) weighs 9.5 times the top (2pi only) at 0.01 m resolution
    np.testing.assert_allclose(s.weights[0] / s.weights[2], 9.5, rtol=1e-9)


def test_can_grasp_geometry_follows_the_gripper_convention() -> None:
    s = PAPER_CAN.tsr_set(PANDA_HAND)
    T, idx = s.sample(3000, np.random.default_rng(0))
    approach, closing, x_axis, p = T[:, :3, 2], T[:, :3, 1], T[:, :3, 0], T[:, :3, 3]
    side = idx < 2
    # side grasps: horizontal approach pointing at the axis, fingers closing horizontally,
    # TCP 2 mm past the axis (finger depth 0.04 - radius 0.033 - clearance 0.005), height within the can
    np.testing.assert_allclose(approach[side, 2], 0.0, atol=1e-12)
    np.testing.assert_allclose(closing[side, 2], 0.0, atol=1e-12)
    np.testing.assert_allclose(np.abs(x_axis[side, 2]), 1.0, atol=1e-12)
    radial = p[side, :2]
    np.testing.assert_allclose(np.linalg.norm(radial, axis=1), 0.002, atol=1e-12)
    np.testing.assert_allclose(np.einsum("ni,ni->n", radial, approach[side, :2]), 0.002, atol=1e-12)
    assert np.all(np.abs(p[side, 2]) <= 0.115 / 2 - 0.01 + 1e-12)
    # the flipped TSR is the same grasp turned half a turn about the approach axis
    assert np.all(x_axis[idx == 0, 2] > 0) and np.all(x_axis[idx == 1, 2] < 0)
    # top grasps: approach straight down, fingertips 35 mm below the cap on the axis
    top = idx == 2
    np.testing.assert_allclose(approach[top], np.tile([0, 0, -1.0], (top.sum(), 1)), atol=1e-12)
    np.testing.assert_allclose(p[top], np.tile([0, 0, 0.0575 - 0.035], (top.sum(), 1)), atol=1e-12)


def test_too_wide_cylinder_has_no_tsr_and_the_set_raises() -> None:
    wide = Cylinder(radius=0.05, height=0.1)
    assert cylinder_tsrs(wide, PANDA_HAND) == []
    with pytest.raises(InvalidInputError, match="no grasp for this gripper"):
        wide.tsr_set(PANDA_HAND)


def test_short_fingers_still_grip_the_can_short_of_the_axis() -> None:
    # Baxter's fingers (0.03 m) stop 8 mm short of the can's axis: allowed (min_tip_past_axis = -0.5 r)
    side = cylinder_tsrs(PAPER_CAN, GripperSpec(max_opening=0.08, finger_depth=0.03))[0]
    np.testing.assert_allclose(side.Tw_e[0, 3], 0.008, atol=1e-12)
    strict = cylinder_tsrs(
        PAPER_CAN, GripperSpec(max_opening=0.08, finger_depth=0.03), TemplateOptions(min_tip_past_axis=0.0)
    )
    assert [t.name for t in strict] == ["top"]


def test_template_options_select_grasp_families() -> None:
    only_side = cylinder_tsrs(PAPER_CAN, PANDA_HAND, TemplateOptions(top=False, include_flipped=False))
    assert [t.name for t in only_side] == ["side"]
    with_bottom = cylinder_tsrs(PAPER_CAN, PANDA_HAND, TemplateOptions(bottom=True))
    bottom = with_bottom[-1]
    T = bottom.sample(50, np.random.default_rng(1))
    np.testing.assert_allclose(T[:, :3, 2], np.tile([0, 0, 1.0], (50, 1)), atol=1e-12)  # approach up
    np.testing.assert_allclose(T[:, 2, 3], -(0.0575 - 0.035), atol=1e-12)


def test_box_faces_too_wide_for_the_gripper_give_no_tsr() -> None:
    box = Box(0.05, 0.2, 0.1)  # only x (0.05 m) fits between the jaws
    names = [t.name for t in box_tsrs(box, PANDA_HAND)]
    # +-x faces are 0.2 x 0.1 (both wider than 0.07 m usable opening): none; bottom -z is off by default
    assert names == [
        "+y/close-x",
        "+y/close-x-flipped",
        "-y/close-x",
        "-y/close-x-flipped",
        "+z/close-x",
        "+z/close-x-flipped",
    ]
    cube = Box(0.06, 0.06, 0.06)  # both tangents fit on every face: 2 closing axes x 2 flips x 5 faces
    assert len(box_tsrs(cube, PANDA_HAND)) == 20
    assert len(box_tsrs(cube, PANDA_HAND, TemplateOptions(box_faces=("+z",), include_flipped=False))) == 2
    with pytest.raises(InvalidInputError, match="no grasp"):
        Box(0.2, 0.2, 0.2).tsr_set(PANDA_HAND)


def test_box_face_grasp_geometry() -> None:
    box = Box(0.05, 0.2, 0.1)
    s = box.tsr_set(PANDA_HAND)
    T, idx = s.sample(2000, np.random.default_rng(2))
    approach, closing, p = T[:, :3, 2], T[:, :3, 1], T[:, :3, 3]
    # every grasp closes along the box's x edge (the only one that fits)
    np.testing.assert_allclose(np.abs(closing[:, 0]), 1.0, atol=1e-12)
    for k, tsr in enumerate(s.tsrs):
        sel = idx == k
        face, axis = tsr.name[0], "xyz".index(tsr.name[1])
        normal = np.zeros(3)
        normal[axis] = 1.0 if face == "+" else -1.0
        np.testing.assert_allclose(approach[sel], np.tile(-normal, (sel.sum(), 1)), atol=1e-12)
        # fingertips 35 mm inside the face, sliding along the free edge within the margins
        depth = np.einsum("ni,i->n", p[sel], normal)
        np.testing.assert_allclose(depth, box.size[axis] / 2 - 0.035, atol=1e-12)
        assert np.all(np.abs(p[sel, 0]) < 1e-12)


def test_templates_reject_bad_dimensions() -> None:
    with pytest.raises(InvalidInputError, match="radius"):
        Cylinder(radius=-0.01, height=0.1)
    with pytest.raises(InvalidInputError, match="size_y"):
        Box(0.1, math.nan, 0.1)


def test_robot_gripper_defaults(panda: Robot) -> None:
    assert panda.spec.gripper.max_opening == 0.08 and panda.spec.gripper.finger_depth == 0.04
    assert len(PAPER_CAN.tsr_set(panda.spec.gripper)) == 3
