"""Collision checks against hand-computed geometry, self-collision rules, and coal vs fcl agreement."""

from __future__ import annotations

from collections.abc import Callable

import coal
import numpy as np
import pinocchio as pin
import pytest

from gmmgrasp.collision import (
    Box,
    CollisionChecker,
    CollisionOptions,
    Cylinder,
    Mesh,
    Obstacle,
    Scene,
    Sphere,
    bisection_order,
    interpolate,
    robot_geometry,
)
from gmmgrasp.collision.fcl_checker import FclCollisionChecker, biclique_cover
from gmmgrasp.collision.robot_geometry import (
    convex_hull_of_convex_mesh,
    fit_capsule,
    urdf_adjacent_link_pairs,
)
from gmmgrasp.collision.scene import pose_matrix
from gmmgrasp.errors import InvalidInputError
from gmmgrasp.robots import Robot

FOLDED = np.array([0.0, 0.0, 0.0, -3.0, 0.0, 0.5, 0.0])  # elbow folded: the hand hits links 1 and 2


def _tcp(robot: Robot, q: np.ndarray) -> np.ndarray:
    data = robot.model.createData()
    pin.framesForwardKinematics(robot.model, data, q)
    T_world_tcp = np.array(data.oMf[robot.tcp_frame_id].homogeneous)
    return np.asarray(np.linalg.inv(robot.T_world_base) @ T_world_tcp, dtype=np.float64)


def _link_origin(robot: Robot, q: np.ndarray, frame: str) -> np.ndarray:
    data = robot.model.createData()
    pin.framesForwardKinematics(robot.model, data, q)
    T_world_frame = np.array(data.oMf[robot.model.getFrameId(frame)].homogeneous)
    return np.asarray(np.linalg.inv(robot.T_world_base) @ T_world_frame, dtype=np.float64)[:3, 3]


def test_home_is_free_and_folded_self_collides(panda: Robot) -> None:
    c = CollisionChecker(panda)
    assert not c.in_collision(panda.home)
    assert c.in_collision(FOLDED)
    links = {name for p in c.contacts(FOLDED) for name in (p.first, p.second)}
    assert "panda_hand" in links and {"panda_link1", "panda_link2"} & links
    assert c.n_checks == 2


def test_self_collision_can_be_switched_off(panda: Robot) -> None:
    assert not CollisionChecker(panda, options=CollisionOptions(self_collision=False)).in_collision(FOLDED)


def test_srdf_and_adjacent_pairs_are_excluded(panda: Robot) -> None:
    geo = robot_geometry(panda)
    adjacent = urdf_adjacent_link_pairs(panda.urdf_path)
    pairs = {frozenset((geo.link_names[i], geo.link_names[j])) for i, j in geo.self_pairs}
    assert pairs, "some self-collision pairs must remain"
    assert not pairs & geo.disabled_link_pairs
    assert not pairs & adjacent
    assert frozenset(("panda_hand", "panda_link0")) in pairs  # the hand can hit the base
    assert frozenset(("panda_link5", "panda_link7")) in geo.disabled_link_pairs  # SRDF "Default"
    # At this wrist angle links 5 and 7 really touch (raw coal on that one pair) but the SRDF disables it.
    q = panda.home.copy()
    q[5] = 0.071
    gm = geo.geometry_model.copy()
    i, j = geo.link_names.index("panda_link5"), geo.link_names.index("panda_link7")
    gm.addCollisionPair(pin.CollisionPair(i, j))
    assert pin.computeCollisions(panda.model, panda.model.createData(), gm, pin.GeometryData(gm), q, True)
    assert not CollisionChecker(panda).in_collision(q)


def test_hand_links(panda: Robot) -> None:
    assert robot_geometry(panda).hand_links == ("panda_hand", "panda_leftfinger", "panda_rightfinger")


@pytest.mark.parametrize(
    "make",
    [
        lambda T: Box(np.array([0.1, 0.1, 0.1]), T),
        lambda T: Sphere(0.05, T),
        lambda T: Cylinder(0.05, 0.1, T),
        lambda T: Mesh(np.array([[0, 0, 0.0], [0.1, 0, 0], [0, 0.1, 0], [0, 0, 0.1]]) - 0.03,
                       np.array([[0, 1, 2], [0, 1, 3], [0, 2, 3], [1, 2, 3]]), T),
    ],
)  # fmt: skip
def test_obstacle_at_the_hand_collides_far_away_does_not(
    panda: Robot, make: Callable[[np.ndarray], Obstacle]
) -> None:
    T_hand = _tcp(panda, panda.home)
    T_hand[:3, 3] = _link_origin(panda, panda.home, "panda_hand")  # the palm, not the gap between fingers
    assert CollisionChecker(panda, Scene((make(T_hand),))).in_collision(panda.home)
    T_far = pose_matrix(T_hand[:3, 3] + [0.0, 0.0, 0.5])
    assert not CollisionChecker(panda, Scene((make(T_far),))).in_collision(panda.home)


def test_box_edge_distance_by_hand(panda: Robot) -> None:
    """A table-sized slab under the hand: touching when its top is 5 mm above the lowest hand point."""
    T = _tcp(panda, panda.home)
    # At home the TCP points straight down; the fingertips sit ~ at the TCP height (z of the TCP).
    tip_z = T[2, 3]

    def slab(top: float) -> Box:
        return Box(np.array([0.4, 0.4, 0.1]), pose_matrix([T[0, 3], T[1, 3], top - 0.05]))

    assert CollisionChecker(panda, Scene((slab(tip_z + 0.005),))).in_collision(panda.home)
    assert not CollisionChecker(panda, Scene((slab(tip_z - 0.03),))).in_collision(panda.home)


def test_target_rule_lets_only_the_hand_touch(panda: Robot) -> None:
    T = _tcp(panda, panda.home)
    # a can between the fingertips, wider than the open jaws: it touches both fingers, nothing else
    can_in_hand = Cylinder(0.045, 0.04, pose_matrix(T[:3, 3]))
    touching = {
        n
        for p in CollisionChecker(panda, target=can_in_hand).contacts(panda.home)
        for n in (p.first, p.second)
    }
    assert touching == {"panda_leftfinger", "panda_rightfinger", "gmmgrasp_target"}
    assert not CollisionChecker(panda, target=can_in_hand, allow_hand_target_contact=True).in_collision(
        panda.home
    )
    switching = CollisionChecker(panda, target=can_in_hand)  # one checker, the rule switched in place
    assert switching.in_collision(panda.home) and not switching.hand_target_contact
    switching.set_hand_target_contact(True)
    assert not switching.in_collision(panda.home) and switching.contacts(panda.home) == []
    switching.set_hand_target_contact(False)
    assert switching.in_collision(panda.home)
    # an arm link (link 5, not the hand) touching the target is a collision even with the rule
    T5 = pose_matrix(_link_origin(panda, panda.home, "panda_link5"))
    on_forearm = Sphere(0.08, T5)
    assert CollisionChecker(panda, target=on_forearm, allow_hand_target_contact=True).in_collision(panda.home)
    assert T[2, 2] < -0.99  # sanity: home points the gripper down


def test_coal_and_fcl_agree_on_random_states(panda: Robot) -> None:
    scene = Scene(
        (
            Box(np.array([1.2, 1.6, 0.05]), pose_matrix([0.3, 0.0, -0.035])),
            Box(np.array([0.06, 0.06, 0.3]), pose_matrix([0.45, 0.1, 0.15])),
            Sphere(0.08, pose_matrix([0.3, -0.3, 0.4])),
            Cylinder(0.033, 0.115, pose_matrix([0.5, -0.1, 0.06])),
        )
    )
    Q = panda.random_configurations(300, np.random.default_rng(7))
    a = CollisionChecker(panda, scene).in_collision_batch(Q)
    b = FclCollisionChecker(panda, scene).in_collision_batch(Q)
    assert 0.05 < a.mean() < 0.95  # both outcomes occur
    assert np.array_equal(a, b)


def _bvh(vertices: np.ndarray, faces: np.ndarray) -> coal.BVHModelOBBRSS:
    bvh = coal.BVHModelOBBRSS()
    bvh.beginModel(int(faces.shape[0]), int(vertices.shape[0]))
    bvh.addVertices(np.ascontiguousarray(vertices, dtype=np.float64))
    bvh.addTriangles(np.ascontiguousarray(faces, dtype=np.int64))
    bvh.endModel()
    return bvh


def test_convex_meshes_become_convex_shapes_and_others_stay_meshes(panda: Robot) -> None:
    geo = robot_geometry(panda)
    kinds = [type(o.geometry).__name__ for o in geo.coal_model.geometryObjects]
    meshes = [type(o.geometry).__name__ for o in geo.geometry_model.geometryObjects]
    assert [o.name for o in geo.coal_model.geometryObjects] == list(geo.names)
    # panda's collision meshes are convex (every vertex on the hull): all nine link meshes
    assert sum(k.startswith("BVH") for k in meshes) == 9 and not any(k.startswith("BVH") for k in kinds)
    # a tetrahedron is convex; the same with its apex pushed inside (a dent) is not
    V = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]])
    F = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    assert convex_hull_of_convex_mesh(_bvh(V, F)) is not None
    dented = np.vstack([V, [[0.2, 0.2, 0.2]]])  # a fifth vertex inside, faces through it
    F2 = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 4], [2, 3, 4], [3, 1, 4]])
    assert convex_hull_of_convex_mesh(_bvh(dented, F2)) is None


def test_capsules_are_conservative(panda: Robot) -> None:
    Q = panda.random_configurations(300, np.random.default_rng(3))
    scene = Scene((Box(np.array([1.2, 1.6, 0.05]), pose_matrix([0.3, 0.0, -0.035])),))
    mesh = CollisionChecker(panda, scene).in_collision_batch(Q)
    caps = CollisionChecker(
        panda, scene, options=CollisionOptions(robot_geometry="capsules")
    ).in_collision_batch(Q)
    assert np.all(caps[mesh])  # whatever hits with meshes also hits with capsules
    assert caps.sum() > mesh.sum()


def test_fit_capsule_contains_its_points() -> None:
    rng = np.random.default_rng(0)
    pts = rng.normal(size=(500, 3)) * [0.3, 0.05, 0.02] + [1.0, 2.0, 3.0]
    radius, length, T = fit_capsule(pts)
    local = (pts - T[:3, 3]) @ T[:3, :3]
    z = np.clip(local[:, 2], -length / 2, length / 2)
    dist = np.linalg.norm(local - np.column_stack([np.zeros_like(z), np.zeros_like(z), z]), axis=1)
    assert np.all(dist <= radius + 1e-12)
    assert length > 0.3  # elongated along its principal axis


def test_motion_through_a_box(panda: Robot) -> None:
    q0 = panda.home.copy()
    q1 = panda.home.copy()
    q0[0], q1[0] = -1.0, 1.0
    wall = Box(
        np.array([0.05, 0.05, 0.05]), pose_matrix(_tcp(panda, panda.home)[:3, 3])
    )  # where the TCP passes at q1 = 0
    c = CollisionChecker(panda, Scene((wall,)))
    assert not c.in_collision(q0) and not c.in_collision(q1)
    assert not c.motion_free(q0, q1, 0.02)
    assert CollisionChecker(panda).motion_free(q0, q1, 0.02)


def test_interpolation_and_bisection_order() -> None:
    Q = interpolate(np.zeros(2), np.array([0.1, -0.05]), 0.02)
    assert Q.shape == (6, 2)
    assert np.abs(np.diff(Q, axis=0)).max() <= 0.02 + 1e-12
    assert np.allclose(Q[0], 0.0) and np.allclose(Q[-1], [0.1, -0.05])
    for n in (1, 2, 3, 10, 33):
        order = bisection_order(n)
        assert sorted(order.tolist()) == list(range(n))
    assert bisection_order(9).tolist()[:3] == [0, 8, 4]
    with pytest.raises(InvalidInputError):
        interpolate(np.zeros(2), np.ones(2), 0.0)


def test_bad_configuration(panda: Robot) -> None:
    c = CollisionChecker(panda)
    with pytest.raises(InvalidInputError):
        c.is_free(np.zeros(3))
    with pytest.raises(InvalidInputError):
        c.is_free(np.full(7, np.nan))


def test_biclique_cover_is_exact() -> None:
    pairs = [(0, 3), (0, 4), (1, 3), (1, 4), (2, 5), (0, 5)]
    blocks = biclique_cover(pairs)
    covered = {frozenset((a, b)) for A, B in blocks for a in A for b in B}
    assert covered == {frozenset(p) for p in pairs}


def test_other_robots_home_free(any_robot: Robot) -> None:
    assert not CollisionChecker(any_robot).in_collision(any_robot.home)


def test_gripper_check_is_a_necessary_condition(panda: Robot) -> None:
    """Wherever the free-floating wrist body collides, the whole arm at any IK solution collides too."""
    from gmmgrasp.collision.gripper import GripperChecker
    from gmmgrasp.kinematics import kinematics_for

    scene = Scene(
        (
            Box(np.array([1.2, 1.6, 0.05]), pose_matrix([0.3, 0.0, -0.035])),
            Box(np.array([0.06, 0.06, 0.3]), pose_matrix([0.45, 0.1, 0.15])),
            Sphere(0.08, pose_matrix([0.3, -0.3, 0.4])),
        )
    )
    target = Cylinder(0.033, 0.115, pose_matrix([0.5, -0.1, 0.06]))
    full = CollisionChecker(panda, scene, target=target, options=CollisionOptions(padding=0.01))
    wrist = GripperChecker(panda, scene, target=target, options=CollisionOptions(padding=0.01))
    assert wrist.body_links == ("panda_hand", "panda_leftfinger", "panda_link7", "panda_rightfinger")
    Q = panda.random_configurations(400, np.random.default_rng(11))
    T = kinematics_for(panda).fk_batch(Q)
    for contact in (False, True):
        full.set_hand_target_contact(contact)
        arm_hits = full.in_collision_batch(Q)
        wrist_hits = wrist.in_collision_batch(T, hand_target_contact=contact)
        assert wrist_hits.sum() > 20  # the check does reject poses
        assert not np.any(wrist_hits & ~arm_hits)
    # the hand may touch the target with the rule on, link 7 may not
    grasp = pose_matrix(
        [0.5, -0.1, 0.06], np.diag([1.0, -1.0, -1.0])
    )  # TCP at the can's centre, pointing down
    assert wrist.in_collision_batch(grasp, hand_target_contact=False)[0]
    assert not wrist.in_collision_batch(grasp, hand_target_contact=True)[0]
