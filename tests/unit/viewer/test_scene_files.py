"""The viewer's scene-file reader (viewer/src/scene.js, moveit.js, run by node) against the Python one.

A MoveIt PlanningScene YAML dropped on the page must become the obstacles ``gmmgrasp motion --scene``
reads from the same file (``collision.read_planning_scene`` then ``obstacle_to_wire``): same names,
types, sizes and poses; the files the Python reader refuses, the page refuses too, with a message.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import yaml  # type: ignore[import-untyped]  # PyYAML ships no type stubs

from gmmgrasp import collision
from gmmgrasp.errors import InvalidInputError
from gmmgrasp.operations import obstacle_to_wire

VIEWER = Path(__file__).resolve().parents[3] / "viewer"
BASE = "panda_link0"

#: Every shape and both spellings of positions and quaternions; object poses composed with shape poses.
SCENE = """\
world:
  collision_objects:
    - id: table
      header: {frame_id: panda_link0}
      pose: {position: {x: 0.5, y: 0.0, z: 0.1}, orientation: {x: 0, y: 0, z: 0.3826834, w: 0.9238795}}
      primitives: [{type: 1, dimensions: [0.4, 0.6, 0.05]}]
      primitive_poses: [{position: [0.0, 0.1, 0.0], orientation: [0, 0, 0, 1]}]
    - id: bin
      header: {frame_id: world}
      pose:
        position: [0.4, -0.3, 0.2]
        orientation: [0.1, 0.2, 0.3, 0.9]
      primitives:
        - {type: cylinder, dimensions: [0.2, 0.05]}
        - {type: 2, dimensions: [0.03]}
      primitive_poses:
        - {position: {x: 0.0, y: 0.0, z: 0.1}}
        - {position: [0.1, 0.0, 0.0], orientation: {x: 0.0, y: 0.7071068, z: 0.0, w: 0.7071068}}
      meshes:
        - vertices: [[0, 0, 0], {x: 0.1, y: 0, z: 0}, [0, 0.1, 0], [0, 0, 0.1]]
          triangles: [{vertex_indices: [0, 1, 2]}, [0, 1, 3], {vertex_indices: [0, 2, 3]}, [1, 2, 3]]
      mesh_poses: [{position: [0, 0, 0.3], orientation: [0, 0, 0, 2]}]
    - id: shelf
      primitives: [{type: box, dimensions: [0.3, 0.3, 0.02]}]
      primitive_poses: [{position: [0.6, 0.2, 0.5]}]
"""

#: Files both readers refuse, and what the page's message must say.
REFUSED = {
    "malformed.yaml": ("world: {collision_objects: [\n", "is not YAML"),
    "frame.yaml": (
        "world: {collision_objects: [{id: cup, header: {frame_id: tool0}, primitives: [{type: 2, "
        "dimensions: [0.1]}], primitive_poses: [{}]}]}\n",
        "(cup): frame 'tool0' is not the base frame",
    ),
    "cone.yaml": (
        "world: {collision_objects: [{id: c, primitives: [{type: 4, dimensions: [0.1, 0.1]}], "
        "primitive_poses: [{}]}]}\n",
        'primitive type "cone" is not supported',
    ),
    "unpaired.yaml": (
        "world: {collision_objects: [{id: u, primitives: [{type: 2, dimensions: [0.1]}]}]}\n",
        "1 primitives but 0 primitive_poses",
    ),
    "remove.yaml": ("world: {collision_objects: [{id: r, operation: 1}]}\n", "(r): operation 1 is not ADD"),
}


def _page_reads(files: dict[str, str]) -> dict[str, dict[str, Any]]:
    if shutil.which("node") is None or not (VIEWER / "node_modules" / "js-yaml").is_dir():
        message = "node and viewer/node_modules are needed (bash scripts/setup_viewer.sh)"
        if os.environ.get("CI"):
            pytest.fail(message)
        pytest.skip(message)
    payload = {"baseFrames": [BASE], "files": [{"name": k, "text": v} for k, v in files.items()]}
    res = subprocess.run(
        ["node", "test/scene_files.mjs"],
        cwd=VIEWER,
        input=json.dumps(payload),
        capture_output=True,
        text=True,
        timeout=60,
        check=True,
    )
    return dict(zip(files, json.loads(res.stdout), strict=True))


def _python_reads(text: str) -> list[dict[str, Any]]:
    scene = collision.obstacles_from_planning_scene(yaml.safe_load(text), base_frames=(BASE,))
    return [obstacle_to_wire(ob).model_dump(mode="json") for ob in scene]


def _numbers(wire: dict[str, Any]) -> tuple[str, str, list[float]]:
    """Name, type and every number of one wire obstacle, in a fixed order."""
    pose = wire["pose"]
    values = [*pose["position"].values(), *(pose["orientation"][k] for k in "xyzw")]
    for key in ("size", "radius", "length"):
        if key in wire:
            values += list(wire[key].values()) if isinstance(wire[key], dict) else [wire[key]]
    for v in wire.get("vertices", []):
        values += [v["x"], v["y"], v["z"]]
    for t in wire.get("triangles", []):
        values += t["vertex_indices"]
    return wire["name"], wire["type"], values


def test_a_moveit_scene_reads_as_the_python_reader_reads_it() -> None:
    page = _page_reads({"scene.yaml": SCENE})["scene.yaml"]
    assert "error" not in page, page
    python = _python_reads(SCENE)
    assert [o["name"] for o in page["obstacles"]] == ["table", "bin/0", "bin/1", "bin/2", "shelf"]
    assert len(page["obstacles"]) == len(python)
    for js, py in zip(page["obstacles"], python, strict=True):
        (js_name, js_type, js_values), (py_name, py_type, py_values) = _numbers(js), _numbers(py)
        assert (js_name, js_type) == (py_name, py_type)
        np.testing.assert_allclose(js_values, py_values, atol=1e-9, err_msg=js_name)


def test_the_scene_as_json_reads_the_same() -> None:
    as_json = json.dumps(yaml.safe_load(SCENE))
    read = _page_reads({"scene.yaml": SCENE, "scene.json": as_json})
    assert read["scene.json"] == read["scene.yaml"]


def test_files_the_python_reader_refuses_the_page_refuses_with_a_message() -> None:
    read = _page_reads({name: text for name, (text, _) in REFUSED.items()})
    for name, (text, message) in REFUSED.items():
        assert message in read[name].get("error", ""), (name, read[name])
        assert read[name]["error"].startswith(name)
        with pytest.raises((InvalidInputError, yaml.YAMLError)):
            _python_reads(text)
