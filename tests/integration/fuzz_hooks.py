"""schemathesis hooks (``SCHEMATHESIS_HOOKS=fuzz_hooks``): the contract's rules JSON Schema cannot state.

openapi.yaml says them in descriptions, and the service answers 422 when they are broken; a generated
request is made to keep them, so that "valid per the schema" means valid per the contract and the
positive-data check can hold the service to a 2xx. Only positive cases are changed (a negative one
already breaks the schema and must be refused whatever else it holds):

- a joint vector (``start``, an IK ``seed``, a joint goal's ``positions``) has exactly the robot's DOF
  values (cut or padded with zeros);
- an interval (``lower``/``upper``) has ``lower <= upper`` (swapped), and a TSR's angle interval spans
  at most a full turn (its upper bound cut);
- a mesh's triangles have a positive area with indices below its vertex count (a degenerate mesh is
  replaced by a tetrahedron at its first vertex);
- a base placement's search grid (region area over the position step, times the yaw steps) stays
  within ``max_placement_bases``: positive cases keep the default steps and a box region at most
  3 m wide, a polygon region within 2 m of its first vertex (scaled);
- a base placement for a robot without a mobile base in its spec (ur5) gives ``footprint`` and
  ``mount_height`` (a missing one is added: a 0.3 m circle, 0.45 m).

The robots' DOF and mobile bases are read from the shipped specs (``gmmgrasp/robots/specs``), the
files the service loads them from.

Five rules are left to the check instead (``positive_data_acceptance_but_geometry``, run in place of
schemathesis' ``positive_data_acceptance``, which it calls): a positive case may be refused only with
exactly one of the problems in ``GEOMETRIC_REFUSALS``, each a rule of the request's geometry that
openapi.yaml states in words (``info.description``) and JSON Schema cannot.
"""

from __future__ import annotations

import json
import re
import tomllib
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any, TypeGuard

import numpy as np
import schemathesis
from schemathesis.openapi.checks import RejectedPositiveData
from schemathesis.specs.openapi.checks import positive_data_acceptance

import gmmgrasp

#: ``gmmgrasp.robots.spec.BUILTIN_SPECS_DIR``, without importing the robots package (pinocchio, numba)
SPECS_DIR = Path(gmmgrasp.__file__).resolve().parent / "robots" / "specs"
_SPECS = {p.stem: tomllib.loads(p.read_text()) for p in sorted(SPECS_DIR.glob("*.toml"))}
#: DOF of the shipped robots (``GET /v1/robots/{robot}``); other names are a 404 anyway.
DOF = {name: len(spec["joints"]) for name, spec in _SPECS.items()}
#: The shipped robots whose spec has no ``[mobile_base]``: their base placements need the request's.
NO_MOBILE_BASE = frozenset(name for name, spec in _SPECS.items() if "mobile_base" not in spec)
#: What a positive base placement for such a robot is given when it lacks them.
FOOTPRINT = {"type": "circle", "radius": 0.3}
MOUNT_HEIGHT = 0.45


def _number(v: Any) -> TypeGuard[float]:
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
        V = np.array([[v["x"], v["y"], v["z"]] for v in vertices], dtype=np.float64)  # type: ignore[union-attr]  # None raises TypeError, caught below
        # Python ints first: an index may be any JSON integer (1e22, 756.0), beyond int64
        rows = [[int(i) % len(V) for i in t["vertex_indices"]] for t in triangles]  # type: ignore[union-attr]  # None raises TypeError, caught below
        F = np.array(rows, dtype=np.int64).reshape(-1, 3)
        area = np.linalg.norm(np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]]), axis=1)
        if np.all(np.isfinite(area)) and np.all(area > 1e-9):
            return {**mesh, "triangles": [{"vertex_indices": f} for f in F.tolist()]}
        x0 = V[0]
    except (KeyError, TypeError, ValueError, IndexError, OverflowError, ZeroDivisionError):
        return mesh
    n_corners = min(len(V), 4)
    corners = [(x0 + np.array(_TETRAHEDRON[i % n_corners])).tolist() for i in range(len(V))]
    faces = _TETRA_FACES if n_corners == 4 else [[0, 1, 2]]
    return {
        **mesh,
        "vertices": [{"x": x, "y": y, "z": z} for x, y, z in corners],
        "triangles": [{"vertex_indices": faces[i % len(faces)]} for i in range(len(F))],
    }


def _within_2m(vertices: Any) -> Any:
    """A polygon scaled about its first vertex to lie within 2 m of it (the shape kept)."""
    if not isinstance(vertices, list) or not vertices:
        return vertices
    if not all(isinstance(v, dict) and _number(v.get("x")) and _number(v.get("y")) for v in vertices):
        return vertices
    x0, y0 = vertices[0]["x"], vertices[0]["y"]
    span = max(max(abs(v["x"] - x0), abs(v["y"] - y0)) for v in vertices)
    if span <= 2.0:
        return vertices
    k = 2.0 / span
    return [{"x": x0 + (v["x"] - x0) * k, "y": y0 + (v["y"] - y0) * k} for v in vertices]


def _fix(node: Any) -> Any:
    if isinstance(node, dict):
        out = {k: _fix(v) for k, v in node.items()}
        lower, upper = out.get("lower"), out.get("upper")
        if set(out) == {"lower", "upper"} and _number(lower) and _number(upper) and lower > upper:
            out["lower"], out["upper"] = upper, lower
        if out.get("type") == "mesh":
            out = _mesh(out)
        if isinstance(out.get("Bw"), dict):  # a TSR: an angle interval spans at most a full turn
            for name in ("roll", "pitch", "yaw"):
                iv = out["Bw"].get(name)
                if isinstance(iv, dict) and _number(iv.get("lower")) and _number(iv.get("upper")):
                    iv["upper"] = min(iv["upper"], iv["lower"] + 2 * np.pi)
        return out
    if isinstance(node, list):
        return [_fix(v) for v in node]
    return node


@schemathesis.hook
def map_case(context: schemathesis.HookContext, case: schemathesis.Case[Any]) -> schemathesis.Case[Any]:
    body = case.body
    meta = case.meta
    if not isinstance(body, dict) or meta is None or not meta.generation.mode.is_positive:
        return case
    robot = str((case.path_parameters or {}).get("robot"))
    dof = DOF.get(robot, 7)
    body = _fix(body)
    for key in ("start", "seed"):
        if key in body and not (key == "seed" and not isinstance(body[key], list)):
            body[key] = _joints(body[key], dof)
    goal = body.get("goal")
    if isinstance(goal, dict) and goal.get("type") == "joints" and "positions" in goal:
        goal["positions"] = _joints(goal["positions"], dof)
    region = body.get("region")
    if "region" in body:  # a base placement
        body.pop("options", None)
        if robot in NO_MOBILE_BASE:
            if body.get("footprint") is None:
                body["footprint"] = FOOTPRINT
            if body.get("mount_height") is None:
                body["mount_height"] = MOUNT_HEIGHT
        if isinstance(region, dict) and region.get("type") == "box":
            for axis in ("x", "y"):
                iv = region.get(axis)
                if isinstance(iv, dict) and _number(iv.get("lower")) and _number(iv.get("upper")):
                    iv["upper"] = min(iv["upper"], iv["lower"] + 3.0)
        if isinstance(region, dict) and region.get("type") == "polygon":
            region["vertices"] = _within_2m(region.get("vertices"))
    case.body = body
    return case


@dataclass(frozen=True)
class Refusal:
    """A problem a schema-valid request may get: its status and members (``detail`` a regex)."""

    status: int
    reason: str
    bound: str | None = None
    field: str | None = None
    detail: str | None = None
    #: when given, the request must break the rule as the problem says (``holds(body, problem)``)
    holds: Callable[[Any, dict[str, Any]], bool] | None = None

    def matches(self, status: int, problem: dict[str, Any], body: Any) -> bool:
        return (
            status == self.status
            and (self.bound is None or problem.get("bound") == self.bound)
            and (self.field is None or problem.get("field") == self.field)
            and (self.detail is None or re.search(self.detail, str(problem.get("detail", ""))) is not None)
            and (self.holds is None or self.holds(body, problem))
        )


def _template_tsrs(body: Any, problem: dict[str, Any]) -> bool:
    """The TSRs refused are a template's (the request gave ``object``, not a list of TSRs)."""
    return isinstance(body, dict) and isinstance(body.get("object"), dict) and not body.get("tsrs")


def _obstacles_together(body: Any, problem: dict[str, Any]) -> bool:
    """A base placement's ``floor_obstacles`` and ``obstacles`` together are the count refused."""
    if not isinstance(body, dict) or "region" not in body:
        return False
    floor, arm = body.get("floor_obstacles") or [], body.get("obstacles") or []
    together = len(floor) + len(arm)
    return bool(problem.get("got") == together and together > problem.get("limit", 0))


#: The refusals of schema-valid requests the contract documents (openapi.yaml, ``info.description``)
#: and JSON Schema cannot state.
GEOMETRIC_REFUSALS = (
    Refusal(
        413,
        "an obstacle reaches farther than max_extent (50 m) from the base: the distance of its frame "
        "plus its bounding radius, a norm over a pose and a shape",
        bound="max_extent",
    ),
    Refusal(
        422,
        "an object template the gripper cannot grasp: which sizes fit depends on the robot's gripper "
        "(or the request's) and the template options together",
        field="object",
        detail=r" has no grasp for this gripper ",
    ),
    Refusal(
        413,
        "a base placement's floor_obstacles and obstacles together over max_obstacles: a sum of two "
        "lists' lengths (each list alone has the maxItems)",
        bound="max_obstacles",
        holds=_obstacles_together,
    ),
    Refusal(
        413,
        "an object template whose TSRs (side grasps in 4 mm levels over the finger depth) number more "
        "than max_tsrs: a count of the gripper and the template together",
        bound="max_tsrs",
        holds=_template_tsrs,
    ),
    Refusal(
        422,
        "grasp poses composed from the object pose and the TSRs lie beyond the wire's 1e6 m: a product "
        "of poses",
        detail=r"the resulting grasp poses lie beyond 1e\+06 m of the base$",
    ),
)


def geometric_refusal(status: int, answer: bytes | str | None, request: Any) -> Refusal | None:
    """The documented refusal an answer to the request body ``request`` is, if any."""
    try:
        problem = json.loads(answer or b"")
    except ValueError:
        return None
    if not isinstance(problem, dict):
        return None
    return next((r for r in GEOMETRIC_REFUSALS if r.matches(status, problem, request)), None)


@schemathesis.check
def positive_data_acceptance_but_geometry(
    ctx: schemathesis.CheckContext, response: schemathesis.Response, case: schemathesis.Case[Any]
) -> bool | None:
    """schemathesis' ``positive_data_acceptance``, except for exactly the ``GEOMETRIC_REFUSALS``."""
    try:
        return positive_data_acceptance(ctx, response, case)
    except RejectedPositiveData:
        if geometric_refusal(response.status_code, response.content, case.body) is not None:
            return None
        raise
