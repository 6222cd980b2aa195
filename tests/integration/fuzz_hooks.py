"""schemathesis hooks (``SCHEMATHESIS_HOOKS=fuzz_hooks``): the contract's rules JSON Schema cannot state.

openapi.yaml says them in descriptions, and the service answers 422 when they are broken; a generated
request is made to keep them, so that "valid per the schema" means valid per the contract and the
positive-data check can hold the service to a 2xx. Only positive cases are changed (a negative one
already breaks the schema and must be refused whatever else it holds):

- a joint vector (``start``, an IK ``seed``, a joint goal's ``positions``) has exactly the robot's DOF
  values (cut or padded with zeros);
- an interval (``lower``/``upper``) has ``lower <= upper`` (swapped);
- a mesh's triangles have a positive area with indices below its vertex count (a degenerate mesh is
  replaced by a tetrahedron at its first vertex);
- an object template with ``template_options`` or a ``gripper`` override that leave it no grasp is a
  422 whose cause depends on the geometry: positive cases keep the robot's gripper and the template
  defaults;
- a base placement's search grid (region area over the position step, times the yaw steps) stays
  within ``max_placement_bases``: positive cases keep the default steps and a box region at most
  3 m wide.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import schemathesis

#: DOF of the shipped robots (``GET /v1/robots/{robot}``); other names are a 404 anyway.
DOF = {"panda": 7, "baxter_left": 7, "ur5": 6}


def _number(v: Any) -> bool:
    return isinstance(v, int | float) and not isinstance(v, bool)


def _joints(values: Any, dof: int) -> Any:
    if not isinstance(values, list) or not all(_number(v) for v in values):
        return values
    return (values + [0.0] * dof)[:dof]


_TETRAHEDRON = [(0.0, 0.0, 0.0), (0.1, 0.0, 0.0), (0.0, 0.1, 0.0), (0.0, 0.0, 0.1)]
_TETRA_FACES = [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]]


def _mesh(mesh: dict[str, Any]) -> dict[str, Any]:
    """A degenerate mesh made a tetrahedron (cycled over its vertices and triangles: the list lengths,
    which the schema bounds, stay as generated)."""
    vertices, triangles = mesh.get("vertices"), mesh.get("triangles")
    try:
        V = np.array([[v["x"], v["y"], v["z"]] for v in vertices], dtype=np.float64)  # type: ignore[union-attr]
        F = np.array([t["vertex_indices"] for t in triangles], dtype=np.int64) % len(V)  # type: ignore[union-attr]
        area = np.linalg.norm(np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]]), axis=1)
        if np.all(np.isfinite(area)) and np.all(area > 1e-9):
            return {**mesh, "triangles": [{"vertex_indices": f} for f in F.tolist()]}
        x0 = V[0]
    except (KeyError, TypeError, ValueError, IndexError, OverflowError):
        return mesh
    n_corners = min(len(V), 4)
    corners = [(x0 + np.array(_TETRAHEDRON[i % n_corners])).tolist() for i in range(len(V))]
    faces = _TETRA_FACES if n_corners == 4 else [[0, 1, 2]]
    return {
        **mesh,
        "vertices": [{"x": x, "y": y, "z": z} for x, y, z in corners],
        "triangles": [{"vertex_indices": faces[i % len(faces)]} for i in range(len(F))],
    }


def _fix(node: Any) -> Any:
    if isinstance(node, dict):
        out = {k: _fix(v) for k, v in node.items()}
        lower, upper = out.get("lower"), out.get("upper")
        if set(out) == {"lower", "upper"} and _number(lower) and _number(upper) and lower > upper:
            out["lower"], out["upper"] = upper, lower
        if out.get("type") == "mesh":
            out = _mesh(out)
        return out
    if isinstance(node, list):
        return [_fix(v) for v in node]
    return node


@schemathesis.hook
def map_case(context: schemathesis.HookContext, case: schemathesis.Case) -> schemathesis.Case:
    body = case.body
    meta = case.meta
    if not isinstance(body, dict) or meta is None or not meta.generation.mode.is_positive:
        return case
    dof = DOF.get(str((case.path_parameters or {}).get("robot")), 7)
    body = _fix(body)
    for key in ("start", "seed"):
        if key in body and not (key == "seed" and not isinstance(body[key], list)):
            body[key] = _joints(body[key], dof)
    goal = body.get("goal")
    if isinstance(goal, dict) and goal.get("type") == "joints" and "positions" in goal:
        goal["positions"] = _joints(goal["positions"], dof)
    if isinstance(body.get("object"), dict):
        body.pop("template_options", None)
        body.pop("gripper", None)
    region = body.get("region")
    if "region" in body:  # a base placement
        body.pop("options", None)
        if isinstance(region, dict) and region.get("type") == "box":
            for axis in ("x", "y"):
                iv = region.get(axis)
                if isinstance(iv, dict) and _number(iv.get("lower")) and _number(iv.get("upper")):
                    iv["upper"] = min(iv["upper"], iv["lower"] + 3.0)
    case.body = body
    return case
