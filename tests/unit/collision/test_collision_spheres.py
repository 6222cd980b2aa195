"""The sphere pre-filter: its spheres hold the robot's geometry, and it never changes a verdict."""

from __future__ import annotations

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
    robot_geometry,
)
from gmmgrasp.collision.robot_geometry import GeometryRepresentation, mesh_arrays
from gmmgrasp.collision.scene import pose_matrix
from gmmgrasp.collision.spheres import (
    RobotSpheres,
    SphereFilter,
    geometry_spheres,
    robot_spheres,
    split_triangles,
)
from gmmgrasp.kinematics.arm import kinematics_for
from gmmgrasp.robots import Robot


def _filter(checker: CollisionChecker) -> SphereFilter:
    """The checker's sphere pre-filter, which these tests need (on by default)."""
    assert checker.sphere_filter is not None
    return checker.sphere_filter


def _points_on_triangles(corners: np.ndarray, per_triangle: int, rng: np.random.Generator) -> np.ndarray:
    """Corners, edge midpoints and uniform samples of every triangle ``(F, 3, 3)``."""
    u = rng.random((corners.shape[0], per_triangle, 2))
    flip = u.sum(axis=2) > 1.0
    u[flip] = 1.0 - u[flip]
    a, b, c = corners[:, None, 0], corners[:, None, 1], corners[:, None, 2]
    inside = a + u[..., :1] * (b - a) + u[..., 1:] * (c - a)
    mids = 0.5 * (corners + np.roll(corners, 1, axis=1))
    return np.concatenate([corners, mids, inside], axis=1).reshape(-1, 3)


def _points_in_shape(geometry: object, n: int, rng: np.random.Generator) -> np.ndarray:
    """Points of a convex coal primitive: its extreme points and uniform samples of the solid."""
    if isinstance(geometry, coal.Box):
        h = np.asarray(geometry.halfSide, dtype=np.float64)
        corners = np.array(np.meshgrid([-1, 1], [-1, 1], [-1, 1])).reshape(3, -1).T * h
        return np.concatenate([corners, (rng.random((n, 3)) * 2.0 - 1.0) * h])
    if isinstance(geometry, coal.Sphere):
        d = rng.normal(size=(n, 3))
        unit = np.asarray(d / np.linalg.norm(d, axis=1, keepdims=True), dtype=np.float64)
        return unit * float(geometry.radius)
    if isinstance(geometry, coal.Cylinder | coal.Capsule):
        r, hl = float(geometry.radius), float(geometry.halfLength)
        phi = rng.random(n) * 2.0 * np.pi
        rho = r * np.sqrt(rng.random(n))
        rho[: n // 2] = r  # half of them on the mantle
        z = (rng.random(n) * 2.0 - 1.0) * hl
        z[: n // 4] = np.sign(z[: n // 4]) * hl  # and on the rims
        pts = np.column_stack([rho * np.cos(phi), rho * np.sin(phi), z])
        if isinstance(geometry, coal.Capsule):  # the caps: points at distance r from the segment ends
            d = rng.normal(size=(n, 3))
            d = d / np.linalg.norm(d, axis=1, keepdims=True) * r
            d[:, 2] = np.abs(d[:, 2])
            end = np.array([0.0, 0.0, hl])
            pts = np.concatenate([pts, d + end, -d - end])
        return pts
    raise AssertionError(f"no sampler for {type(geometry).__name__}")


def _geometry_points(geometry: object, rng: np.random.Generator) -> np.ndarray:
    if isinstance(geometry, coal.BVHModelBase):
        v, tris = mesh_arrays(geometry)
        return _points_on_triangles(v[tris], 8, rng)
    return _points_in_shape(geometry, 4000, rng)


def _uncovered(points: np.ndarray, centres: np.ndarray, radii: np.ndarray) -> int:
    """How many ``points`` lie in none of the balls."""
    out = 0
    for chunk in np.array_split(points, max(1, points.shape[0] // 20000)):
        d = np.linalg.norm(chunk[:, None, :] - centres[None], axis=2)
        out += int(np.count_nonzero(~np.any(d <= radii[None], axis=1)))
    return out


@pytest.mark.parametrize("representation", ["mesh", "capsules"])
def test_spheres_hold_every_geometry(any_robot: Robot, representation: GeometryRepresentation) -> None:
    geo = robot_geometry(any_robot, representation)
    spheres = robot_spheres(any_robot, representation)
    rng = np.random.default_rng(0)
    assert spheres.first.shape == (geo.n + 1,) and spheres.first[-1] == spheres.n
    for g, obj in enumerate(geo.geometry_model.geometryObjects):
        T = geo.joint_placements[g]
        pts = _geometry_points(obj.geometry, rng) @ T[:3, :3].T + T[:3, 3]  # parent joint frame
        centres, radii = spheres.of_geometry(g)
        assert radii.shape[0] >= 1, geo.names[g]
        assert _uncovered(pts, centres, radii) == 0, geo.names[g]
        # the geometry's bounding ball holds its spheres
        d = np.linalg.norm(centres - spheres.bound_centres[g], axis=1) + radii
        assert np.all(d <= spheres.bound_radii[g]), geo.names[g]


def test_the_cover_check_has_teeth(panda: Robot) -> None:
    """3 mm less radius and points fall out: the covers are tight and the check above can fail."""
    geo = robot_geometry(panda)
    rng = np.random.default_rng(1)
    for g in (1, 5, 9):  # link1 and link5 (meshes), a finger box
        obj = geo.geometry_model.geometryObjects[g]
        centres, radii = geometry_spheres(obj.geometry)
        pts = _geometry_points(obj.geometry, rng)
        assert _uncovered(pts, centres, radii) == 0
        assert _uncovered(pts, centres, radii - 3e-3) > 0


def test_split_triangles_keeps_the_area_and_bounds_the_edges() -> None:
    tri = np.array([[[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.3, 0.0]]])
    pieces = split_triangles(tri, 0.1)

    def area(t: np.ndarray) -> np.ndarray:
        return 0.5 * np.asarray(np.linalg.norm(np.cross(t[:, 1] - t[:, 0], t[:, 2] - t[:, 0]), axis=1))

    assert np.isclose(area(pieces).sum(), area(tri).sum())
    edges = np.linalg.norm(pieces - np.roll(pieces, 1, axis=1), axis=2)
    assert edges.max() <= 0.1


def test_spheres_are_cached_per_model(panda: Robot) -> None:
    a = robot_spheres(panda)
    assert a is robot_spheres(panda)
    assert isinstance(a, RobotSpheres) and a.model_hash == panda.model_hash


def test_kernel_places_spheres_like_pinocchio(any_robot: Robot) -> None:
    checker = CollisionChecker(any_robot)
    assert checker.sphere_prefilter
    spheres = robot_spheres(any_robot)
    geo = robot_geometry(any_robot)
    model = any_robot.model
    data = model.createData()
    T_base_world = np.linalg.inv(any_robot.T_world_base)
    for q in any_robot.random_configurations(5, np.random.default_rng(2)):
        got = _filter(checker).sphere_centres(q)
        pin.forwardKinematics(model, data, q)
        for g in range(geo.n):
            T = T_base_world @ data.oMi[int(geo.parent_joints[g])].homogeneous
            c, _ = spheres.of_geometry(g)
            sl = slice(int(spheres.first[g]), int(spheres.first[g + 1]))
            np.testing.assert_allclose(got[sl], c @ T[:3, :3].T + T[:3, 3], atol=1e-9)


# -- verdicts ---------------------------------------------------------------------------------------


def _shelf_scene() -> tuple[Scene, Obstacle]:
    """A shelf in front of the Panda, clutter on and around it, a can as the target."""
    tet = np.array([[0, 0, 0.0], [0.12, 0, 0], [0, 0.12, 0], [0, 0, 0.12]]) - 0.03
    faces = np.array([[0, 1, 2], [0, 1, 3], [0, 2, 3], [1, 2, 3]])
    R = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]) @ np.array(
        [[1.0, 0.0, 0.0], [0.0, 0.8, -0.6], [0.0, 0.6, 0.8]]
    )
    obstacles: tuple[Obstacle, ...] = (
        Box(np.array([1.2, 1.6, 0.05]), pose_matrix([0.3, 0.0, -0.035])),  # floor / table
        Box(np.array([0.4, 0.9, 0.02]), pose_matrix([0.65, 0.0, 0.3])),  # shelf boards
        Box(np.array([0.4, 0.9, 0.02]), pose_matrix([0.65, 0.0, 0.65])),
        Box(np.array([0.4, 0.02, 0.8]), pose_matrix([0.65, 0.45, 0.4])),  # sides
        Box(np.array([0.4, 0.02, 0.8]), pose_matrix([0.65, -0.45, 0.4])),
        Box(np.array([0.1, 0.3, 0.2]), pose_matrix([-0.35, 0.3, 0.3], R)),  # a tilted box behind
        Sphere(0.08, pose_matrix([0.3, -0.35, 0.45])),
        Sphere(0.05, pose_matrix([-0.2, -0.4, 0.7])),
        Cylinder(0.033, 0.115, pose_matrix([0.6, -0.2, 0.37])),
        Cylinder(0.05, 0.3, pose_matrix([0.0, 0.5, 0.4], R)),  # a tilted cylinder
        Mesh(tet, faces, pose_matrix([0.6, 0.25, 0.72], R)),
    )
    target = Cylinder(0.033, 0.115, pose_matrix([0.6, 0.1, 0.37]))
    return Scene(obstacles), target


def _checkers(robot: Robot, scene: Scene, target: Obstacle | None, hand: bool, padding: float) -> tuple[
    CollisionChecker, CollisionChecker
]:  # fmt: skip
    opts = CollisionOptions(padding=padding, self_padding=padding)
    exact = CollisionChecker(
        robot, scene, target=target, allow_hand_target_contact=hand,
        options=opts.model_copy(update={"sphere_prefilter": False}),
    )  # fmt: skip
    fast = CollisionChecker(robot, scene, target=target, allow_hand_target_contact=hand, options=opts)
    assert fast.sphere_prefilter and not exact.sphere_prefilter
    return exact, fast


def _near_target(robot: Robot, target: Obstacle, n: int, rng: np.random.Generator) -> np.ndarray:
    """Configurations whose hand is near the target (from IK around it), where the rule matters."""
    kin = kinematics_for(robot)
    Q = robot.random_configurations(n, rng)
    T = kin.fk_batch(Q)
    T[:, :3, 3] = target.T_base_obj[:3, 3] + rng.normal(scale=0.03, size=(n, 3))
    res = kin.ik_batch(T, seeds=Q, rng=1)
    return res.q[res.success]


@pytest.mark.parametrize("padding", [0.0, 0.01])
@pytest.mark.parametrize("hand", [False, True])
def test_prefilter_never_changes_a_verdict(panda: Robot, padding: float, hand: bool) -> None:
    scene, target = _shelf_scene()
    rng = np.random.default_rng(int(padding * 1000) + hand)
    Q = np.concatenate([panda.random_configurations(3000, rng), _near_target(panda, target, 400, rng)])
    exact, fast = _checkers(panda, scene, target, hand, padding)
    want = exact.in_collision_batch(Q)
    one_by_one = np.array([fast.in_collision(q) for q in Q])
    assert 0.1 < want.mean() < 0.9  # both outcomes occur
    assert np.array_equal(one_by_one, want)
    assert fast.n_checks == exact.n_checks == Q.shape[0]
    answered = 1.0 - fast.n_coal_checks / fast.n_checks
    assert answered > 0.3, answered  # the filter really answers (and so really could be wrong)
    assert exact.n_coal_checks == exact.n_checks
    assert np.array_equal(fast.in_collision_batch(Q), want)
    # and both of its answers occur: "free" by the spheres, "in collision" by a surface witness
    verdicts = _filter(fast).classify_batch(Q, hand)
    assert (verdicts == 0).mean() > 0.1 and (verdicts == 1).mean() > 0.1, np.bincount(verdicts)


def test_prefilter_honours_the_target_rule_switched_in_place(panda: Robot) -> None:
    scene, target = _shelf_scene()
    rng = np.random.default_rng(5)
    Q = _near_target(panda, target, 600, rng)
    exact, fast = _checkers(panda, scene, target, False, 0.0)
    for allowed in (False, True, False):
        exact.set_hand_target_contact(allowed)
        fast.set_hand_target_contact(allowed)
        assert np.array_equal(fast.in_collision_batch(Q), exact.in_collision_batch(Q))
    with_rule, without_rule = _checkers(panda, scene, target, True, 0.0)[0], exact
    assert np.any(with_rule.in_collision_batch(Q) != without_rule.in_collision_batch(Q))  # it matters here


def test_prefilter_never_changes_a_verdict_on_every_robot(any_robot: Robot) -> None:
    rng = np.random.default_rng(11)
    # obstacles around wherever this robot's hand goes
    tcp = kinematics_for(any_robot).fk_batch(any_robot.random_configurations(40, rng))[:, :3, 3]
    obstacles: list[Obstacle] = []
    tcp = tcp[np.linalg.norm(tcp, axis=1) > 0.35]  # not in the robot's base (never free to spheres)
    for k, p in enumerate(tcp[:12]):
        shapes: list[Obstacle] = [
            Box(np.array([0.1, 0.2, 0.05]), pose_matrix(p)),
            Sphere(0.06, pose_matrix(p)),
            Cylinder(0.04, 0.2, pose_matrix(p)),
        ]
        obstacles.append(shapes[k % 3])
    scene = Scene(tuple(obstacles))
    Q = any_robot.random_configurations(1500, rng)
    for padding in (0.0, 0.01):
        exact, fast = _checkers(any_robot, scene, None, False, padding)
        want = exact.in_collision_batch(Q)
        assert 0.05 < want.mean() < 0.95
        assert np.array_equal(fast.in_collision_batch(Q), want)
        assert fast.n_coal_checks < fast.n_checks


def test_motion_checks_agree(panda: Robot) -> None:
    scene, target = _shelf_scene()
    exact, fast = _checkers(panda, scene, target, False, 0.01)
    rng = np.random.default_rng(3)
    A, B = panda.random_configurations(60, rng), panda.random_configurations(60, rng)
    for a, b in zip(A, B, strict=True):
        assert fast.motion_free(a, b, 0.05) == exact.motion_free(a, b, 0.05)
    assert fast.n_checks == exact.n_checks  # the same states counted, whoever answered them
    assert fast.n_coal_checks < exact.n_coal_checks


def test_path_rechecks_agree(panda: Robot) -> None:
    """The planner's re-check of a returned path (spheres first) finds the segment coal alone finds."""
    scene, target = _shelf_scene()
    _, fast = _checkers(panda, scene, target, False, 0.01)
    rng = np.random.default_rng(5)
    hits = 0
    for _ in range(40):
        steps = rng.uniform(-0.4, 0.4, (3, panda.dof))
        W = np.clip(panda.home + np.cumsum(steps, axis=0), panda.lower, panda.upper)
        expected = fast.coal_first_collision_on_path(W, 0.05)
        hits += expected >= 0
        assert fast.first_collision_on_path(W, 0.05) == expected
    assert 0 < hits < 40  # free and blocked paths both occur


def test_a_wrong_filter_would_be_caught(panda: Robot) -> None:
    """Spheres shrunk by 2 cm answer "free" where coal finds contact: the equality tests would fail."""
    scene, target = _shelf_scene()
    exact, fast = _checkers(panda, scene, target, False, 0.0)
    rec = _filter(fast).packed.sphere_records()
    rec[:, 3] = np.maximum(rec[:, 3] - 0.02, 0.0)
    Q = panda.random_configurations(2000, np.random.default_rng(9))
    assert np.any(fast.in_collision_batch(Q) != exact.in_collision_batch(Q))


def test_a_wrong_witness_would_be_caught(panda: Robot) -> None:
    """Witnesses pushed 3 cm off the surface answer "in collision" where coal finds none."""
    scene, target = _shelf_scene()
    exact, fast = _checkers(panda, scene, target, False, 0.0)
    rec = _filter(fast).packed.witness_records()
    assert rec.shape[0] > 100
    norm = np.linalg.norm(rec[:, :3], axis=1, keepdims=True)
    rec[:, :3] *= (norm + 0.03) / np.maximum(norm, 1e-9)
    Q = panda.random_configurations(2000, np.random.default_rng(9))
    assert np.any(fast.in_collision_batch(Q) != exact.in_collision_batch(Q))


def test_capsule_robots_and_odd_inputs(panda: Robot) -> None:
    scene, target = _shelf_scene()
    opts = CollisionOptions(robot_geometry="capsules", padding=0.01)
    exact = CollisionChecker(
        panda, scene, target=target, options=opts.model_copy(update={"sphere_prefilter": False})
    )
    fast = CollisionChecker(panda, scene, target=target, options=opts)
    Q = panda.random_configurations(1500, np.random.default_rng(4))
    assert np.array_equal(fast.in_collision_batch(Q), exact.in_collision_batch(Q))
    assert fast.n_coal_checks < fast.n_checks
    # a non-finite joint is never "certainly free"; a strided or integer q is checked like any other
    bad = panda.home.copy()
    bad[3] = np.nan
    assert not _filter(fast).certainly_free(bad, False)
    strided = np.repeat(panda.home, 2)[::2]
    assert fast.in_collision(strided) == exact.in_collision(strided)
    assert fast.in_collision(np.zeros(7, dtype=np.int64)) == exact.in_collision(np.zeros(7))


def test_pair_ids_match_pinocchio(panda: Robot) -> None:
    """The checker's pair ids (by geometry indices) are pinocchio's, so coal tests the pair the spheres
    named; and every code ``uncertain_pairs`` can give maps to a real pair."""
    scene, target = _shelf_scene()
    _, fast = _checkers(panda, scene, target, False, 0.01)
    for k, cp in enumerate(fast._gm.collisionPairs):
        assert fast._pair_id[cp.first, cp.second] == k
    n_obs = _filter(fast).n_obstacles
    moving = np.repeat(fast.geometry.moving, n_obs)  # only moving geometries are tested vs obstacles
    assert np.all(fast._code_pair[: moving.shape[0]][moving] >= 0)
    assert np.all(fast._code_pair[moving.shape[0] :] >= 0)
    rng = np.random.default_rng(11)
    named = 0
    for q in panda.random_configurations(200, rng):
        codes = _filter(fast).uncertain_pairs(q, False)
        named += codes.shape[0]
        for c in codes.tolist():
            cp = fast._gm.collisionPairs[int(fast._code_pair[c])]
            if c >= 0:  # robot geometry g vs obstacle k
                assert (cp.first, cp.second) == (c // n_obs, fast.geometry.n + c % n_obs)
            else:
                assert (cp.first, cp.second) == _filter(fast).pairs[-c - 1]
    assert named > 0
