"""Decoding request bodies, shared by the HTTP and Zenoh adapters: cost bounded by the bytes received.

pydantic spends microseconds on every issue it reports (1M invalid list elements in a 2 MB body
took 1.4 s to validate and 5 s more to list the errors), so a small body of many tiny invalid
elements would cost far more than its size. ``decode_request`` therefore

1. refuses a body over ``max_body_bytes`` (413), before parsing it;
2. refuses, before parsing, a body with more JSON values than twice the largest valid request
   within the limits could hold (413 ``max_json_values``; the values are counted as the body's
   ``,`` and ``:`` bytes, a C-speed scan), so floods never reach the parser;
3. parses it once (pydantic-core's JSON parser, linear in the bytes);
4. checks the lengths of the lists the limits bound (poses, TSRs, obstacles, mesh vertices and
   triangles, joint vectors, a motion goal's TSRs and joint values) on the parsed JSON, before any
   item is validated (413 naming the bound; joint vectors longer than the robot's DOF are a 422);
5. bounds the object members: a valid request with those list lengths has at most a known number
   of ``"key":`` members, so a flood of unknown keys (one issue each) is refused in one 422;
6. validates, and keeps only the first ``MAX_ISSUES`` issues (with the total count).
"""

from __future__ import annotations

from typing import Any, TypeVar

import pydantic_core
from pydantic import BaseModel, ValidationError

from gmmgrasp.errors import InvalidInputError, LimitExceededError, _RequestValidationFailedError
from gmmgrasp.schemas import (
    BasePlacementRequest,
    GraspsRequest,
    IKRequest,
    MotionRequest,
    PlanRequest,
    ReachabilityRequest,
)
from gmmgrasp.settings import Limits

M = TypeVar("M", bound=BaseModel)

#: Validation issues listed in a problem body; the rest are counted (``errors_total``).
MAX_ISSUES = 20

# Object members ("key": value pairs) of the wire models, for the member bound of step 4. Every
# string a valid request may carry is at most 128 characters (names), and may itself hold colons.
_NAME = 128
_POSE = 9  # position, orientation, x, y, z, x, y, z, w
_TSR = 4 + 2 * (1 + _POSE) + 6 * 3 + _NAME  # name, T0_w, Tw_e, Bw + six intervals, the name's text
_OBSTACLE = 8 + _POSE + 3 + _NAME  # type, name, pose, size/radius/length, vertices, triangles, ...
_POINT2 = 2  # x, y of a region vertex
_SLACK = 512  # top-level fields, object, gripper, template and plan options (room for new fields)


def _list(obj: Any, key: str) -> list[Any] | None:
    value = obj.get(key) if isinstance(obj, dict) else None
    return value if isinstance(value, list) else None


def _count(obj: Any, key: str) -> int:
    value = _list(obj, key)
    return len(value) if value is not None else 0


def _check(bound: str, limit: int, got: int) -> None:
    if got > limit:
        raise LimitExceededError(bound, limit, got)


def _check_joints(data: Any, key: str, dof: int | None) -> None:
    n = _count(data, key)
    if dof is not None and n > dof:
        raise InvalidInputError(f"/{key}: expected {dof} joint values, got {n}", field=f"/{key}")


def _check_meshes(obstacles: list[Any], limits: Limits) -> int:
    """Mesh vertices and triangles summed over ``obstacles`` (what the caller sent) against the limits."""
    vertices = triangles = 0
    for ob in obstacles:
        if isinstance(ob, dict) and ob.get("type") == "mesh":
            vertices += _count(ob, "vertices")
            triangles += _count(ob, "triangles")
    _check("max_mesh_vertices", limits.max_mesh_vertices, vertices)
    _check("max_mesh_triangles", limits.max_mesh_triangles, triangles)
    return 3 * vertices + triangles


def precheck(model: type[BaseModel], data: Any, limits: Limits, dof: int | None = None) -> int:
    """Check the bounded lists of ``data`` (parsed JSON) for ``model``; return the member budget."""
    if model is ReachabilityRequest:
        n = _count(data, "poses")
        _check("max_poses_per_request", limits.max_poses_per_request, n)
        return _SLACK + _POSE * n
    if model is GraspsRequest:
        n = _count(data, "tsrs")
        _check("max_tsrs", limits.max_tsrs, n)
        return _SLACK + _TSR * n
    if model is IKRequest:
        _check_joints(data, "seed", dof)
        return _SLACK
    if model is PlanRequest:
        _check_joints(data, "start", dof)
        n_tsrs = _count(data, "tsrs")
        _check("max_tsrs", limits.max_tsrs, n_tsrs)
        obstacles = _list(data, "obstacles") or []
        _check("max_obstacles", limits.max_obstacles, len(obstacles))
        target = data.get("target") if isinstance(data, dict) else None
        mesh_members = _check_meshes([*obstacles, target], limits)
        return _SLACK + _TSR * n_tsrs + _OBSTACLE * (len(obstacles) + 1) + mesh_members
    if model is MotionRequest:
        _check_joints(data, "start", dof)
        goal = data.get("goal") if isinstance(data, dict) else None
        n = _count(goal, "positions")
        if dof is not None and n > dof:
            raise InvalidInputError(
                f"/goal/positions: expected {dof} joint values, got {n}", field="/goal/positions"
            )
        n_tsrs = _count(goal, "tsrs")
        _check("max_tsrs", limits.max_tsrs, n_tsrs)
        obstacles = _list(data, "obstacles") or []
        _check("max_obstacles", limits.max_obstacles, len(obstacles))
        target = data.get("target") if isinstance(data, dict) else None
        mesh_members = _check_meshes([*obstacles, target], limits)
        return _SLACK + _TSR * n_tsrs + _OBSTACLE * (len(obstacles) + 1) + mesh_members
    if model is BasePlacementRequest:
        n_tsrs = _count(data, "tsrs")
        _check("max_tsrs", limits.max_tsrs, n_tsrs)
        obstacles = _list(data, "obstacles") or []
        floor = _list(data, "floor_obstacles") or []
        _check("max_obstacles", limits.max_obstacles, len(obstacles) + len(floor))
        region = data.get("region") if isinstance(data, dict) else None
        n_vertices = _count(region, "vertices")
        _check("max_region_vertices", limits.max_region_vertices, n_vertices)
        target = data.get("target") if isinstance(data, dict) else None
        mesh_members = _check_meshes([*obstacles, target], limits)
        members = _OBSTACLE * (len(obstacles) + len(floor) + 1) + _POINT2 * n_vertices
        return _SLACK + _TSR * n_tsrs + members + mesh_members
    return -1  # a model without bounded lists: no member bound


def value_bound(model: type[BaseModel], limits: Limits, dof: int | None = None) -> int:
    """Twice the ``,`` and ``:`` bytes of the largest valid ``model`` request within ``limits``.

    A valid request holds at most ``2 * members + elements`` of them (a colon and a comma per object
    member, a comma per array element; the colons and commas names may hold are in ``_TSR`` and
    ``_OBSTACLE``). Twice that, so a request somewhat over a limit still gets the 413 naming it.
    ``-1``: no bound for ``model``.
    """
    joints = dof if dof is not None else 64
    if model is ReachabilityRequest:
        members, elements = _POSE * limits.max_poses_per_request, limits.max_poses_per_request
    elif model is GraspsRequest:
        members, elements = _TSR * limits.max_tsrs, limits.max_tsrs + 6
    elif model is IKRequest:
        members, elements = 0, joints
    elif model is PlanRequest or model is MotionRequest:
        # a motion's goal holds at most the TSRs or joint values a plan's request can
        obstacles, vertices = limits.max_obstacles, limits.max_mesh_vertices
        triangles = limits.max_mesh_triangles
        members = _TSR * limits.max_tsrs + _OBSTACLE * (obstacles + 1) + 3 * vertices + triangles
        vectors = 2 if model is MotionRequest else 1  # start, and a motion's joint goal
        elements = limits.max_tsrs + obstacles + vertices + 4 * triangles + vectors * joints + 6
    elif model is BasePlacementRequest:
        obstacles, vertices = limits.max_obstacles, limits.max_mesh_vertices
        triangles, corners = limits.max_mesh_triangles, limits.max_region_vertices
        members = _TSR * limits.max_tsrs + _OBSTACLE * (obstacles + 1) + 3 * vertices + triangles
        members += _POINT2 * corners
        elements = limits.max_tsrs + obstacles + vertices + 4 * triangles + corners + 6
    else:
        return -1
    return 2 * (2 * (_SLACK + members) + _SLACK + elements)


def issues_of(exc: ValidationError, limit: int = MAX_ISSUES) -> list[dict[str, Any]]:
    """The first ``limit`` issues of ``exc`` (``loc``, ``msg``, ``type``), at a cost independent of the rest.

    ``errors()`` builds a dict per issue (about 5 us each); for many issues the Rust-side JSON
    rendering (about 0.6 us each) is cut after the first ones and parsed partially instead.
    """
    if exc.error_count() <= 4 * limit:
        return [
            {"loc": tuple(e["loc"]), "msg": e["msg"], "type": e["type"]}
            for e in exc.errors(include_url=False, include_context=False, include_input=False)[:limit]
        ]
    text = exc.json(include_url=False, include_context=False, include_input=False)
    size = 16_384
    while True:
        items = pydantic_core.from_json(text[:size], allow_partial=True)
        complete = items if size >= len(text) else items[:-1]  # the last one may be cut short
        if len(complete) >= limit or size >= len(text):
            break
        size *= 4
    return [{"loc": tuple(e["loc"]), "msg": e["msg"], "type": e["type"]} for e in complete[:limit]]


#: ``check_values`` scans this many bytes per ``bytes.count`` call: each call holds the GIL, a loop of
#: them lets other threads in between (about 1 ms each).
SCAN_CHUNK = 1 << 20


def check_values(model: type[BaseModel], raw: bytes, limits: Limits, *, dof: int | None = None) -> None:
    """Steps 1 and 2 of ``decode_request`` alone (size, then the value count): a linear scan of ``raw``
    that never holds the GIL for more than one ``SCAN_CHUNK``. Raises ``LimitExceededError`` (413)."""
    if len(raw) > limits.max_body_bytes:
        raise LimitExceededError("max_body_bytes", limits.max_body_bytes, len(raw))
    bound = value_bound(model, limits, dof)
    if bound < 0:
        return
    values = 0
    for start in range(0, len(raw), SCAN_CHUNK):
        end = start + SCAN_CHUNK
        values += raw.count(b",", start, end) + raw.count(b":", start, end)
    if values > bound:
        raise LimitExceededError("max_json_values", bound, values)


def decode_request(model: type[M], raw: bytes, limits: Limits, *, dof: int | None = None) -> M:
    """``model`` from the JSON body ``raw``; see the module docstring for the order of the checks.

    Raises ``LimitExceededError`` (413), ``InvalidInputError`` or ``_RequestValidationFailedError``
    (422, the first ``MAX_ISSUES`` issues and their count).
    """
    check_values(model, raw, limits, dof=dof)
    try:
        data = pydantic_core.from_json(raw)
    except ValueError as exc:
        issue = {"loc": (), "msg": f"Invalid JSON: {exc}", "type": "json_invalid"}
        raise _RequestValidationFailedError([issue], 1) from None
    budget = precheck(model, data, limits, dof)
    if budget >= 0:
        members = raw.count(b":")
        if members > budget:
            raise InvalidInputError(
                f"the body has {members} object members (or colons in strings); a valid request with "
                f"these list lengths has at most {budget}",
                field="",  # the whole body (RFC 6901)
            )
    try:
        return model.model_validate(data)
    except ValidationError as exc:
        raise _RequestValidationFailedError(issues_of(exc), exc.error_count()) from None
