"""MoveIt PlanningScene YAML -> obstacles: MoveIt's conventions, both YAML spellings, clear errors."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import yaml  # type: ignore[import-untyped]  # PyYAML ships no type stubs
from scipy.spatial.transform import Rotation

from gmmgrasp.collision import Box, Cylinder, Mesh, Sphere, obstacles_from_planning_scene, read_planning_scene
from gmmgrasp.errors import InvalidInputError

# As MotionBenchMaker writes it (lists) and as `rostopic echo` does (maps), in one scene.
SCENE = """
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - position: [0.5, 0.1, 0.2]
          orientation: [0, 0, 0.3826834, 0.9238795]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: shelf
      header: {frame_id: world}
      primitives:
        - {type: 1, dimensions: [0.4, 0.8, 0.02]}
        - {type: box, dimensions: [0.4, 0.02, 0.5]}
      primitive_poses:
        - {position: {x: 0.7, y: 0.0, z: 0.3}, orientation: {x: 0, y: 0, z: 0, w: 1}}
        - {position: {x: 0.7, y: 0.4, z: 0.5}, orientation: {x: 0, y: 0, z: 0, w: 1}}
    - id: ball
      pose: {position: {x: 0.0, y: 0.5, z: 0.0}, orientation: {x: 0, y: 0, z: 0, w: 1}}
      primitives: [{type: sphere, dimensions: [0.05]}]
      primitive_poses: [{position: [0.0, 0.0, 1.0], orientation: [0, 0, 0, 1]}]
    - id: wedge
      meshes:
        - vertices: [{x: 0, y: 0, z: 0}, {x: 0.1, y: 0, z: 0}, {x: 0, y: 0.1, z: 0}, {x: 0, y: 0, z: 0.1}]
          triangles: [{vertex_indices: [0, 1, 2]}, {vertex_indices: [0, 1, 3]}, {vertex_indices: [0, 2, 3]},
                      {vertex_indices: [1, 2, 3]}]
      mesh_poses: [{position: [1, 1, 1], orientation: [0, 0, 0, 1]}]
"""


def test_every_shape_with_moveit_conventions(tmp_path: Path) -> None:
    path = tmp_path / "scene.yaml"
    path.write_text(SCENE)
    obs = read_planning_scene(path)
    assert [o.name for o in obs] == ["Can1", "shelf/0", "shelf/1", "ball", "wedge"]
    can, board, side, ball, wedge = obs
    # cylinder dimensions are [height, radius]; the quaternion is (x, y, z, w): 45 deg about z
    assert (
        isinstance(can, Cylinder) and can.length == pytest.approx(0.14) and can.radius == pytest.approx(0.03)
    )
    np.testing.assert_allclose(can.T_base_obj[:3, 3], [0.5, 0.1, 0.2])
    np.testing.assert_allclose(
        can.T_base_obj[:3, :3], Rotation.from_euler("z", 45, degrees=True).as_matrix(), atol=1e-6
    )
    # box dimensions are full edge lengths; the numeric type 1 is a box
    assert isinstance(board, Box) and isinstance(side, Box)
    np.testing.assert_allclose(board.size, [0.4, 0.8, 0.02])
    np.testing.assert_allclose(side.T_base_obj[:3, 3], [0.7, 0.4, 0.5])
    # a primitive pose is relative to the object's pose (MoveIt >= 1.1)
    assert isinstance(ball, Sphere) and ball.radius == pytest.approx(0.05)
    np.testing.assert_allclose(ball.T_base_obj[:3, 3], [0.0, 0.5, 1.0])
    assert isinstance(wedge, Mesh) and wedge.faces.shape == (4, 3)
    np.testing.assert_allclose(wedge.T_base_obj[:3, 3], [1.0, 1.0, 1.0])


def test_other_frames_need_their_transform() -> None:
    scene = yaml.safe_load(SCENE)
    scene["world"]["collision_objects"][0]["header"] = {"frame_id": "table"}
    with pytest.raises(InvalidInputError, match="frame 'table' is not the base frame"):
        obstacles_from_planning_scene(scene)
    T_base_table = np.eye(4)
    T_base_table[:3, 3] = [0.0, 0.0, 1.0]
    obs = obstacles_from_planning_scene(scene, frame_transforms={"table": T_base_table})
    np.testing.assert_allclose(obs[0].T_base_obj[:3, 3], [0.5, 0.1, 1.2])
    assert obstacles_from_planning_scene(scene, base_frames=["table"])[0].T_base_obj[2, 3] == pytest.approx(
        0.2
    )


@pytest.mark.parametrize(
    ("edit", "match"),
    [
        (lambda o: o[0]["primitives"][0].update(type="cone"), "'cone' is not supported"),
        (lambda o: o[0]["primitives"][0].update(dimensions=[0.1]), "needs 2 dimensions"),
        (lambda o: o[0].update(primitive_poses=[]), "1 primitives but 0 primitive_poses"),
        (lambda o: o[0]["primitive_poses"][0].update(orientation=[0, 0, 0, 0]), "zero quaternion"),
        (lambda o: o[0]["primitive_poses"][0].update(position=[0, "x", 0]), "3 numbers"),
        (lambda o: o[3]["meshes"][0]["triangles"].append({"vertex_indices": [0, 1, 2**70]}), r"\[0, 4\)"),
        (lambda o: o[0].update(operation=1), "is not ADD"),
    ],
)
def test_bad_scenes_are_clear_errors(edit: Callable[[list[Any]], None], match: str) -> None:
    scene = yaml.safe_load(SCENE)
    edit(scene["world"]["collision_objects"])
    with pytest.raises(InvalidInputError, match=match):
        obstacles_from_planning_scene(scene)


def test_an_empty_world_is_an_empty_scene() -> None:
    assert obstacles_from_planning_scene({"world": {}}) == []
    with pytest.raises(InvalidInputError, match="must be a list"):
        obstacles_from_planning_scene({"world": {"collision_objects": {"a": 1}}})
