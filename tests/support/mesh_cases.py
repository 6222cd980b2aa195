"""Mesh obstacles for the mesh decoding tests (``test_mesh_wire.py``, ``test_mesh_json.py``): a valid mesh of
several blocks, damaged ones (``CASES``) and floods (``FLOODS``), each a ``MeshObstacle`` JSON value."""

from __future__ import annotations

import copy
import json
from typing import Any

from gmmgrasp import mesh_wire

POSE = {"position": {"x": 0.4, "y": 0.0, "z": 0.3}, "orientation": {"x": 0, "y": 0, "z": 0, "w": 1}}
N_VERTICES, N_TRIANGLES = 3000, 2100  # several blocks each, the last one short
VERTICES = [{"x": i * 1e-3, "y": -0.5, "z": (i % 7) * 0.25} for i in range(N_VERTICES)]
TRIANGLES = [{"vertex_indices": [i, i + 1, i + 2]} for i in range(N_TRIANGLES)]
MESH: dict[str, Any] = {"type": "mesh", "pose": POSE, "vertices": VERTICES, "triangles": TRIANGLES}
BIG = 10**400


def damaged(path: tuple[Any, ...], value: Any) -> dict[str, Any]:
    """``MESH`` with the value at ``path`` replaced (``...``: deleted)."""
    mesh = copy.deepcopy(MESH)
    node: Any = mesh
    for key in path[:-1]:
        node = node[key]
    if value is ...:
        del node[path[-1]]
    else:
        node[path[-1]] = value
    return mesh


CASES: dict[str, dict[str, Any]] = {
    "valid": MESH,
    "a string coordinate, last vertex": damaged(("vertices", N_VERTICES - 1, "x"), "0.1"),
    "a boolean coordinate": damaged(("vertices", 1500, "y"), True),
    "a coordinate past 1e6": damaged(("vertices", 5, "y"), 2e6),
    "a coordinate at -1e6": damaged(("vertices", 5, "y"), -1e6),
    "NaN": damaged(("vertices", 7, "z"), float("nan")),
    "infinity": damaged(("vertices", 7, "z"), float("inf")),
    "an int past float64": damaged(("vertices", 8, "z"), BIG),
    "an int coordinate": damaged(("vertices", 8, "z"), 3),
    "an extra key": damaged(("vertices", 5, "w"), 1.0),
    "a missing key": damaged(("vertices", 1023, "z"), ...),
    "other keys": damaged(("vertices", 1024), {"a": 1, "b": 2, "c": 3}),
    "a list for a vertex": damaged(("vertices", 0), [1.0, 2.0, 3.0]),
    "null for a vertex": damaged(("vertices", 2048), None),
    "a negative index, last triangle": damaged(("triangles", N_TRIANGLES - 1, "vertex_indices"), [0, 1, -1]),
    "an index >= 2^63": damaged(("triangles", 3, "vertex_indices"), [0, 1, 2**63]),
    "an index past any int": damaged(("triangles", 3, "vertex_indices"), [0, 1, BIG]),
    "an index 1.0": damaged(("triangles", 3, "vertex_indices"), [0, 1.0, 2]),
    "an index 1.5": damaged(("triangles", 3, "vertex_indices"), [0, 1.5, 2]),
    "an index -1.0": damaged(("triangles", 3, "vertex_indices"), [0, -1.0, 2]),
    "an index True": damaged(("triangles", 3, "vertex_indices"), [0, True, 2]),
    "an index '2'": damaged(("triangles", 3, "vertex_indices"), [0, 1, "2"]),
    "two indices": damaged(("triangles", 3, "vertex_indices"), [0, 1]),
    "four indices": damaged(("triangles", 3, "vertex_indices"), [0, 1, 2, 3]),
    "an empty triangle": damaged(("triangles", 3), {}),
    "an extra triangle key": damaged(("triangles", 3, "x"), 1),
    "a tuple of indices": damaged(("triangles", 3, "vertex_indices"), "012"),
    "two vertices": {**MESH, "vertices": VERTICES[:2]},
    "no triangles": {**MESH, "triangles": []},
    "vertices not a list": {**MESH, "vertices": {"x": 0}},
    "triangles not a list": {**MESH, "triangles": 5},
    "every vertex empty (a flood)": {**MESH, "vertices": [{}] * N_VERTICES},
    "every index a string (a flood)": {**MESH, "triangles": [{"vertex_indices": ["a", "b", "c"]}] * 500},
    "bad items in many blocks, few issues": {
        **MESH,
        "vertices": [v if i % 1024 else {**v, "x": "a"} for i, v in enumerate(VERTICES)],
    },
    "just over the relocation cap": {
        **MESH,
        "vertices": [v if i % 37 else {**v, "x": "a"} for i, v in enumerate(VERTICES)],
    },
    "a bad vertex alone in the last block": {
        **MESH,
        "vertices": [*VERTICES[: mesh_wire.BLOCK], {"x": "a", "y": 0.0, "z": 0.0}],
    },
    "a bad triangle alone in the last block": {
        **MESH,
        "triangles": [*TRIANGLES[: mesh_wire.BLOCK], {"vertex_indices": [0, 1]}],
    },
    "two vertices, one bad": {**MESH, "vertices": [VERTICES[0], {"x": None}]},
    "both lists bad": damaged(("triangles", 0, "vertex_indices"), [-1, 0, 0]) | {"vertices": [{}] * 3},
}


FLOODS: dict[str, dict[str, Any]] = {
    **{case: CASES[case] for case in CASES if "flood" in case or "cap" in case or "many blocks" in case},
    "every vertex three strings": {**MESH, "vertices": [{"x": "a", "y": "b", "z": "c"}] * N_VERTICES},
    "every vertex a list": {**MESH, "vertices": [[0.0, 0.0, 0.0]] * N_VERTICES},
    "every vertex past its bounds, and a key more": {
        **MESH,
        "vertices": [{"x": 2e6, "y": float("nan"), "z": -(10**400), "w": 0}] * N_VERTICES,
    },
    "every index negative": {**MESH, "triangles": [{"vertex_indices": [-1, 0, -2.0]}] * N_TRIANGLES},
    "triangles of every wrong shape": {
        **MESH,
        "triangles": [
            {"vertex_indices": [0, 1]},
            {"vertex_indices": [0, 1, 2, 3]},
            {"vertex_indices": "012"},
            {},
            {"vertex_indices": [0, 1, 2], "x": 1},
            [0, 1, 2],
            {"x": 1, "y": 2},
            {"vertex_indices": [True, None, 1.5]},
        ]
        * 300,
    },
}


def wire_bytes(body: Any) -> bytes:
    return json.dumps(body, separators=(",", ":")).encode()
