"""Object templates: TSR counts, gripper-width rule, and the geometry of the generated grasps."""

from __future__ import annotations

import math

import numpy as np
import pytest

from gmmgrasp.errors import InvalidInputError
from gmmgrasp.grasps import PAPER_CAN, Box, Cylinder, TemplateOptions, box_tsrs, cylinder_tsrs
from gmmgrasp.grasps.templates import SIDE_LEVEL_STEP
from gmmgrasp.robots import Robot
from gmmgrasp.robots.spec import GripperSpec

PANDA_HAND = GripperSpec(max_opening=0.08, finger_depth=0.04)
FACE_ONLY = TemplateOptions(max_tilt=0.0)


def test_paper_can_gives_side_levels_flipped_and_top() -> None:
    tsrs = cylinder_tsrs(PAPER_CAN, PANDA_HAND)
    names = [t.name for t in tsrs]
    # side grasps from 2 mm past the axis (finger depth 0.04 - radius 0.033 - clearance 0.005) to 0.6 r
    # short of it, in levels at most 4 mm apart, each also flipped; one top TSR spanning its depth
    assert names[0] == "side@-2.0mm" and names[1] == "side-flipped@-2.0mm" and names[-1] == "top"
    levels = [t.Tw_e[0, 3] for t in tsrs if t.name.startswith("side@")]
    np.testing.assert_allclose(levels[0], -0.002, atol=1e-12)
    np.testing.assert_allclose(levels[-1], 0.6 * 0.033, atol=1e-12)
    assert np.all(np.diff(levels) <= SIDE_LEVEL_STEP + 1e-12) and len(levels) == 7
    # the cap also off the axis
    assert tsrs[0].free_dims == ("z", "yaw") and tsrs[-1].free_dims == ("x", "y", "z", "yaw")
    s = PAPER_CAN.tsr_set(PANDA_HAND)
    # the levels share the volume of the continuous radial range they stand for: side (0.105 m height x
    # 0.0218 m radial x 2 pi, twice with the flip) against the top (0.035 m depth x 2 pi), at 0.01 m and
    # 0.1 rad resolution
    side = s.weights[[i for i, n in enumerate(names) if n.startswith("side")]].sum()
    top = s.weights[-1]
    np.testing.assert_allclose(side / top, 2 * 0.105 * 0.0218 / (0.01 * 0.035), rtol=1e-9)


def test_can_grasp_geometry_follows_the_gripper_convention() -> None:
    s = PAPER_CAN.tsr_set(PANDA_HAND)
    T, idx = s.sample(4000, np.random.default_rng(0))
    approach, closing, x_axis, p = T[:, :3, 2], T[:, :3, 1], T[:, :3, 0], T[:, :3, 3]
    names = np.array([t.name for t in s.tsrs])[idx]
    side = np.char.startswith(names, "side")
    # side grasps: horizontal approach pointing at the axis, fingers closing horizontally, the TCP on the
    # approach line through the axis, from 2 mm past the axis to 0.6 r short of it, height within the can
    np.testing.assert_allclose(approach[side, 2], 0.0, atol=1e-12)
    np.testing.assert_allclose(closing[side, 2], 0.0, atol=1e-12)
    np.testing.assert_allclose(np.abs(x_axis[side, 2]), 1.0, atol=1e-12)
    radial = p[side, :2]
    along = np.einsum("ni,ni->n", radial, approach[side, :2])  # > 0: past the axis
    np.testing.assert_allclose(np.linalg.norm(radial, axis=1), np.abs(along), atol=1e-12)
    assert along.max() <= 0.002 + 1e-12 and along.min() >= -0.6 * 0.033 - 1e-12
    assert along.max() > 0.0 > along.min()  # both ends of the range are drawn
    assert np.all(np.abs(p[side, 2]) <= 0.115 / 2 - 0.005 + 1e-12)
    # the flipped TSR is the same grasp turned half a turn about the approach axis
    flipped = np.char.startswith(names, "side-flipped")
    assert np.all(x_axis[side & ~flipped, 2] > 0) and np.all(x_axis[flipped, 2] < 0)
    # top grasps: approach straight down, the TCP within 0.2 r of the axis in x and y (both ends of the
    # range drawn), fingertips from the rim to 35 mm below the cap
    top = names == "top"
    np.testing.assert_allclose(approach[top], np.tile([0, 0, -1.0], (top.sum(), 1)), atol=1e-12)
    assert np.abs(p[top, :2]).max() <= 0.2 * 0.033 + 1e-12
    assert np.abs(p[top, :2]).max() > 0.9 * 0.2 * 0.033 and np.abs(p[top, :2]).min() < 0.1 * 0.2 * 0.033
    centred = cylinder_tsrs(PAPER_CAN, PANDA_HAND, TemplateOptions(cap_off_axis=0.0))[-1]
    assert centred.free_dims == ("z", "yaw")
    depth = 0.0575 - p[top, 2]
    assert depth.min() >= -1e-12 and depth.max() <= 0.035 + 1e-12 and np.ptp(depth) > 0.03


def test_min_grasp_depth_and_max_short_of_axis_bound_the_ranges() -> None:
    opts = TemplateOptions(min_grasp_depth=0.01, max_short_of_axis=0.3)
    tsrs = cylinder_tsrs(PAPER_CAN, PANDA_HAND, opts)
    levels = [t.Tw_e[0, 3] for t in tsrs if t.name.startswith("side@")]
    np.testing.assert_allclose([levels[0], levels[-1]], [-0.002, 0.3 * 0.033], atol=1e-12)
    top = tsrs[-1]
    np.testing.assert_allclose(top.upper[2] - top.lower[2], 0.035 - 0.01, atol=1e-12)


def test_too_wide_cylinder_has_no_tsr_and_the_set_raises() -> None:
    wide = Cylinder(radius=0.05, height=0.1)
    assert cylinder_tsrs(wide, PANDA_HAND) == []
    # up to the hand's opening less 1 mm a side: 78 mm fits the 80 mm Panda hand, 79 mm does not
    assert cylinder_tsrs(Cylinder(radius=0.039, height=0.1), PANDA_HAND)
    assert cylinder_tsrs(Cylinder(radius=0.0395, height=0.1), PANDA_HAND) == []
    with pytest.raises(InvalidInputError, match="no grasp for this gripper"):
        wide.tsr_set(PANDA_HAND)


def test_short_fingers_still_grip_the_can_short_of_the_axis() -> None:
    # Baxter's fingers (0.03 m) reach at most 8 mm short of the can's axis: allowed (up to 0.6 r)
    side = cylinder_tsrs(PAPER_CAN, GripperSpec(max_opening=0.08, finger_depth=0.03))[0]
    np.testing.assert_allclose(side.Tw_e[0, 3], 0.008, atol=1e-12)
    strict = cylinder_tsrs(
        PAPER_CAN, GripperSpec(max_opening=0.08, finger_depth=0.03), TemplateOptions(max_short_of_axis=0.0)
    )
    assert [t.name for t in strict] == ["top"]


def test_template_options_select_grasp_families() -> None:
    only_side = cylinder_tsrs(PAPER_CAN, PANDA_HAND, TemplateOptions(top=False, include_flipped=False))
    assert {t.name.split("@")[0] for t in only_side} == {"side"}
    with_bottom = cylinder_tsrs(PAPER_CAN, PANDA_HAND, TemplateOptions(bottom=True))
    bottom = with_bottom[-1]
    T = bottom.sample(50, np.random.default_rng(1))
    np.testing.assert_allclose(T[:, :3, 2], np.tile([0, 0, 1.0], (50, 1)), atol=1e-12)  # approach up
    depth = 0.0575 + T[:, 2, 3]  # fingertips above the bottom cap, from the rim to 35 mm
    assert depth.min() >= -1e-12 and depth.max() <= 0.035 + 1e-12


def test_box_faces_too_wide_for_the_gripper_give_no_tsr() -> None:
    box = Box(0.05, 0.2, 0.1)  # only x (0.05 m) fits between the jaws
    names = [t.name for t in box_tsrs(box, PANDA_HAND, FACE_ONLY)]
    # +-x faces are 0.2 x 0.1 (both wider than the 0.078 m usable opening): none; bottom -z is off by default
    assert names == [
        "+y/close-x",
        "+y/close-x-flipped",
        "-y/close-x",
        "-y/close-x-flipped",
        "+z/close-x",
        "+z/close-x-flipped",
    ]
    cube = Box(0.06, 0.06, 0.06)  # both tangents fit on every face: 2 closing axes x 2 flips x 5 faces
    assert len(box_tsrs(cube, PANDA_HAND, FACE_ONLY)) == 20
    only_top = TemplateOptions(box_faces=("+z",), include_flipped=False)
    assert len(box_tsrs(cube, PANDA_HAND, only_top)) == 2  # no neighbouring face to tilt towards
    # tilts towards a neighbouring face, never the bottom (-z is off), and none from the top towards the
    # long +-y faces: tilted there, the palm would meet the box's 0.2 m edge
    tilts = {t.name.removesuffix("-flipped") for t in box_tsrs(box, PANDA_HAND) if "tilt" in t.name}
    assert tilts == {"+y/close-x/tilt+z", "-y/close-x/tilt+z"}
    with pytest.raises(InvalidInputError, match="no grasp"):
        Box(0.2, 0.2, 0.2).tsr_set(PANDA_HAND)


def test_box_face_grasp_geometry() -> None:
    box = Box(0.05, 0.2, 0.1)
    s = box.tsr_set(PANDA_HAND, FACE_ONLY)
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
        # fingertips from the face's edge to 35 mm inside it, sliding along the free edge within the margins
        depth = box.size[axis] / 2 - np.einsum("ni,i->n", p[sel], normal)
        assert depth.min() >= -1e-12 and depth.max() <= 0.035 + 1e-12
        assert np.all(np.abs(p[sel, 0]) < 1e-12)


def test_tilted_box_grasps_turn_about_the_closing_axis_within_max_tilt() -> None:
    cube = Box(0.07, 0.07, 0.07)
    s = cube.tsr_set(PANDA_HAND)
    tilted = [k for k, t in enumerate(s.tsrs) if "tilt" in t.name]
    assert tilted and len(s) > len(box_tsrs(cube, PANDA_HAND, FACE_ONLY))
    T, idx = s.sample(4000, np.random.default_rng(3))
    for k in tilted:
        sel = idx == k
        face_grasp = s.tsrs[k].T0_w[:3, :3]  # z: the face's outward normal, y: the closing axis
        closing = T[sel, :3, 1]
        # the jaws stay square to the faces they close on
        np.testing.assert_allclose(np.abs(closing @ face_grasp[:, 1]), 1.0, atol=1e-12)
        # the approach leaves the face normal by at most max_tilt, never from below the horizontal, and
        # passes the centroid by at most the depth offset times sin(tilt)
        cos = -T[sel, :3, 2] @ face_grasp[:, 2]
        assert np.all(cos >= math.cos(math.pi / 4) - 1e-12)
        assert np.all(-T[sel, 2, 2] >= -1e-12)
        miss = np.linalg.norm(np.cross(T[sel, :3, 3], T[sel, :3, 2]), axis=1)
        assert np.all(miss <= s.tsrs[k].Bw[2, 1] * math.sin(math.pi / 4) + 1e-12)
    # a cube's TSRs, tilted ones included, stay within the served max_tsrs (a template counts against it)
    from gmmgrasp.settings import Limits

    assert len(s) <= Limits().max_tsrs
    # no tilt with max_tilt = 0, and a cube too large to grip has none either
    assert not any("tilt" in t.name for t in box_tsrs(cube, PANDA_HAND, FACE_ONLY))
    assert box_tsrs(Box(0.1, 0.1, 0.1), PANDA_HAND) == []


def test_every_box_grasp_keeps_the_hand_off_the_box(panda: Robot) -> None:
    """The oracle of the template geometry: the Panda's own hand meshes (coal, no margin), placed at
    grasps drawn from every TSR of a box (face and tilted), never touch the box; a hand whose fingers
    were shorter than its spec says would (the palm meets the box's edge)."""
    from gmmgrasp.collision import Box as BoxObstacle
    from gmmgrasp.collision import CollisionOptions, Scene
    from gmmgrasp.collision.gripper import GripperChecker

    bare = CollisionOptions(padding=0.0, self_padding=0.0)
    T_obj = np.eye(4)
    T_obj[:3, 3] = [0.5, 0.0, 0.3]
    for size in ((0.07, 0.07, 0.07), (0.05, 0.2, 0.1), (0.04, 0.06, 0.15)):
        box = BoxObstacle(np.array(size), T_obj)
        hand = GripperChecker(panda, Scene(), target=box, options=bare)
        T, _ = Box(*size).tsr_set(panda.spec.gripper).sample(3000, np.random.default_rng(4), T_obj)
        assert not hand.in_collision_batch(T, hand_target_contact=False).any(), size
    # the same test fails for a spec that claims fingers longer than the hand's (a defect it must catch)
    longer = panda.spec.gripper.model_copy(update={"finger_depth": 0.05})
    T, _ = Box(0.07, 0.07, 0.07).tsr_set(longer).sample(3000, np.random.default_rng(4), T_obj)
    box = BoxObstacle(np.array([0.07, 0.07, 0.07]), T_obj)
    hand = GripperChecker(panda, Scene(), target=box, options=bare)
    assert hand.in_collision_batch(T, hand_target_contact=False).mean() > 0.05


def test_templates_reject_bad_dimensions() -> None:
    with pytest.raises(InvalidInputError, match="radius"):
        Cylinder(radius=-0.01, height=0.1)
    with pytest.raises(InvalidInputError, match="size_y"):
        Box(0.1, math.nan, 0.1)


def test_robot_gripper_defaults(panda: Robot) -> None:
    assert panda.spec.gripper.max_opening == 0.08 and panda.spec.gripper.finger_depth == 0.04
    assert len(PAPER_CAN.tsr_set(panda.spec.gripper)) == 15  # 7 side levels x 2 flips + top


def test_panda_max_opening_is_the_gap_between_its_finger_collision_geometries(panda: Robot) -> None:
    """The width rule trusts ``max_opening``: it must not exceed what the hand's geometry leaves free."""
    import coal
    import pinocchio as pin

    from gmmgrasp.collision import robot_geometry

    geo = robot_geometry(panda)
    gm = geo.geometry_model
    data = panda.model.createData()
    gd = pin.GeometryData(gm)
    pin.updateGeometryPlacements(panda.model, data, gm, gd, panda.home)
    left = [i for i, n in enumerate(geo.names) if "leftfinger" in n]
    right = [i for i, n in enumerate(geo.names) if "rightfinger" in n]
    gap = min(
        coal.distance(
            gm.geometryObjects[a].geometry,
            gd.oMg[a],
            gm.geometryObjects[b].geometry,
            gd.oMg[b],
            coal.DistanceRequest(),
            coal.DistanceResult(),
        )
        for a in left
        for b in right
    )
    # the widest object a template accepts fits between the finger geometries with room to spare
    widest = panda.spec.gripper.max_opening - 2 * TemplateOptions().jaw_clearance
    assert widest < gap and abs(panda.spec.gripper.max_opening - gap) < 0.5e-3
