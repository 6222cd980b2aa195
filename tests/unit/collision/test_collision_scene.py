"""Scene obstacles validate their input: sizes, poses, meshes, and the scene limits."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import pytest

from gmmgrasp.collision import (
    Box,
    CollisionChecker,
    Cylinder,
    Mesh,
    Scene,
    SceneLimits,
    Sphere,
    validate_scene,
)
from gmmgrasp.collision.scene import pose_matrix
from gmmgrasp.errors import InvalidInputError, LimitExceededError
from gmmgrasp.robots import Robot

CUBE_V = np.array([[x, y, z] for x in (0.0, 1.0) for y in (0.0, 1.0) for z in (0.0, 1.0)]) * 0.1 - 0.05
CUBE_F = np.array(
    [[0, 1, 3], [0, 3, 2], [4, 6, 7], [4, 7, 5], [0, 4, 5], [0, 5, 1],
     [2, 3, 7], [2, 7, 6], [0, 2, 6], [0, 6, 4], [1, 5, 7], [1, 7, 3]]
)  # fmt: skip


def _with(i: int, j: int, value: float) -> np.ndarray:
    T = np.eye(4)
    T[i, j] = value
    return T


def _sheared() -> np.ndarray:
    T = np.eye(4)
    T[0, 1] = 1e-3  # columns no longer orthonormal, far beyond the tolerance
    return T


def test_the_fast_pose_check_accepts_what_the_full_one_does() -> None:
    from scipy.spatial.transform import Rotation

    rng = np.random.default_rng(3)
    for R in Rotation.random(50, random_state=rng).as_matrix():
        T = np.eye(4)
        T[:3, :3], T[:3, 3] = R, rng.uniform(-2, 2, 3)
        assert np.array_equal(Box(np.array([0.1, 0.1, 0.1]), T).T_base_obj, T)


def test_valid_obstacles_are_frozen_arrays() -> None:
    b = Box(np.array([0.1, 0.2, 0.3]), pose_matrix([1.0, 0.0, 0.0]))
    assert b.size.tolist() == [0.1, 0.2, 0.3]
    with pytest.raises(ValueError):
        b.size[0] = 5.0  # read-only
    m = Mesh(CUBE_V, CUBE_F)
    assert m.faces.dtype == np.int64 and m.vertices.shape == (8, 3)
    assert Mesh(CUBE_V, CUBE_F.astype(float)).faces.dtype == np.int64  # integral floats from JSON
    assert Cylinder(0.033, 0.115).bounding_radius == pytest.approx(np.hypot(0.033, 0.0575))


@pytest.mark.parametrize(
    ("make", "needle"),
    [
        (lambda: Box(np.array([0.1, -0.2, 0.3])), "box.size"),
        (lambda: Box(np.array([0.1, 0.0, 0.3])), "box.size"),
        (lambda: Box(np.array([0.1, float("nan"), 0.3])), "NaN"),
        (lambda: Box(np.array([0.1, 0.2])), "box.size"),
        (lambda: Sphere(-0.1), "sphere.radius"),
        (lambda: Sphere(float("inf")), "sphere.radius"),
        (lambda: Sphere("big"), "sphere.radius"),  # type: ignore[arg-type]  # a wrong value on purpose: the test checks it is refused
        (lambda: Cylinder(0.1, 0.0), "cylinder.length"),
        (lambda: Cylinder(float("nan"), 0.1), "cylinder.radius"),
        (lambda: Box(np.array([0.1, 0.1, 0.1]), np.diag([1.0, 1.0, 2.0, 1.0])), "not a rotation"),
        (lambda: Box(np.array([0.1, 0.1, 0.1]), np.full((4, 4), np.nan)), "NaN"),
        # (4, 4) arrays take the fast check first (scene._rigid); what it refuses, the full one explains
        # a reflection
        (lambda: Box(np.array([0.1, 0.1, 0.1]), np.diag([1.0, 1.0, -1.0, 1.0])), "not a rotation"),
        (lambda: Box(np.array([0.1, 0.1, 0.1]), _sheared()), "not a rotation"),
        (lambda: Sphere(0.1, _with(3, 0, 0.5)), "last row"),
        (lambda: Cylinder(0.1, 0.2, _with(0, 3, np.inf)), "NaN"),
        (lambda: Mesh(CUBE_V, CUBE_F + 1), "outside [0, 8)"),
        (lambda: Mesh(CUBE_V, -CUBE_F), "outside"),
        (lambda: Mesh(CUBE_V, np.array([[0, 0, 1]])), "degenerate"),
        (lambda: Mesh(np.array([[0, 0, 0], [1, 0, 0], [2, 0, 0.0]]), np.array([[0, 1, 2]])), "degenerate"),
        (lambda: Mesh(CUBE_V, CUBE_F + 0.5), "integers"),  # type: ignore[arg-type]  # a wrong value on purpose: the test checks it is refused
        (lambda: Mesh(CUBE_V[:2], np.array([[0, 1, 1]])), "at least 3"),
        (lambda: Mesh(CUBE_V, np.zeros((0, 3), dtype=int)), "F >= 1"),
        (lambda: Mesh(np.where(CUBE_V > 0, np.nan, CUBE_V), CUBE_F), "NaN"),
    ],
)
def test_bad_obstacles_raise_clear_errors(make: Callable[[], object], needle: str) -> None:
    with pytest.raises(InvalidInputError, match=needle.replace("[", r"\[").replace(")", r"\)")):
        make()


def test_scene_rejects_non_obstacles() -> None:
    with pytest.raises(InvalidInputError, match="obstacles\\[1\\]"):
        Scene((Sphere(0.1), "box"))  # type: ignore[arg-type]  # a wrong value on purpose: the test checks it is refused


def _grid_mesh(n: int) -> Mesh:
    """A flat n x n grid of 2 n^2 triangles, 1 m across."""
    xs = np.linspace(0.0, 1.0, n + 1)
    X, Y = np.meshgrid(xs, xs, indexing="ij")
    v = np.column_stack([X.ravel(), Y.ravel(), np.zeros(X.size)])
    idx = np.arange((n + 1) ** 2).reshape(n + 1, n + 1)
    a, b, c, d = idx[:-1, :-1].ravel(), idx[1:, :-1].ravel(), idx[:-1, 1:].ravel(), idx[1:, 1:].ravel()
    return Mesh(v, np.concatenate([np.column_stack([a, b, d]), np.column_stack([a, d, c])]))


def test_scene_limits() -> None:
    big = _grid_mesh(30)  # 1800 triangles
    validate_scene(Scene((big,)))
    with pytest.raises(LimitExceededError, match="max_mesh_triangles") as exc:
        validate_scene(Scene((big,)), SceneLimits(max_mesh_triangles=1000))
    assert exc.value.limit == 1000 and exc.value.got == 1800
    with pytest.raises(LimitExceededError, match="max_total_triangles"):
        validate_scene(Scene((big, big)), SceneLimits(max_total_triangles=3000))
    with pytest.raises(LimitExceededError, match="max_obstacles"):
        validate_scene(Scene(tuple(Sphere(0.01) for _ in range(5))), SceneLimits(max_obstacles=4))
    with pytest.raises(LimitExceededError, match="max_extent"):  # a mesh in millimetres, not metres
        validate_scene(Scene((Mesh(CUBE_V * 1000.0, CUBE_F),)))


def test_checker_enforces_limits(panda: Robot) -> None:
    from gmmgrasp.collision import CollisionOptions

    opts = CollisionOptions(limits=SceneLimits(max_mesh_triangles=100))
    with pytest.raises(LimitExceededError, match="max_mesh_triangles"):
        CollisionChecker(panda, Scene((_grid_mesh(10),)), options=opts)
    with pytest.raises(LimitExceededError, match="max_obstacles"):
        CollisionChecker(
            panda, Scene(), target=Sphere(0.1), options=CollisionOptions(limits=SceneLimits(max_obstacles=0))
        )
