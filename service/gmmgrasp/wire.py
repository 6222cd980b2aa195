"""Decoding request bodies, shared by the HTTP and Zenoh adapters: cost bounded by the bytes received.

pydantic spends microseconds on every issue it reports (1M invalid list elements in a 2 MB body
took 1.4 s to validate and 5 s more to list the errors), so a small body of many tiny invalid
elements would cost far more than its size. ``decode_request`` therefore

1. refuses a body over ``max_body_bytes`` (413), before parsing it;
2. refuses, before parsing, a body with more JSON values than twice the largest valid request
   within the limits could hold (413 ``max_json_values``; the values are counted as the body's
   ``,`` and ``:`` bytes, a C-speed scan), so floods never reach the parser;
2b. refuses, before parsing, a body with an array longer than the longest list a valid request may
   hold or an object wider than any model (``check_shape``: one compiled pass, no GIL held); a
   too-long list that step 4 bounds gets the error step 4 would give (413 naming the bound, 422 for
   a joint vector), any other the 413 ``max_json_array``;
3. parses it once (pydantic-core's JSON parser, linear in the bytes);
4. checks the lengths of the lists the limits bound (poses, TSRs, obstacles, mesh vertices and
   triangles, joint vectors, a motion goal's TSRs and joint values) on the parsed JSON, before any
   item is validated (413 naming the bound; joint vectors longer than the robot's DOF are a 422);
5. bounds the object members: a valid request with those list lengths has at most a known number
   of ``"key":`` members, so a flood of unknown keys (one issue each) is refused in one 422;
6. validates, and keeps only the first ``MAX_ISSUES`` issues (with the total count).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any, TypeVar

import pydantic_core
from pydantic import BaseModel, ValidationError

from gmmgrasp import mesh_wire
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
    value = obj.get(key) if isinstance(obj, dict) else None
    return len(value) if isinstance(value, list | mesh_wire.MeshDraft) else 0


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


def _check_scene(data: Any, n_tsrs: int, limits: Limits) -> int:
    """A plan's or a motion's goal TSRs, obstacles and meshes (the target's too) against the limits, in
    that order; the member budget of a request that holds them."""
    _check("max_tsrs", limits.max_tsrs, n_tsrs)
    obstacles = _list(data, "obstacles") or []
    _check("max_obstacles", limits.max_obstacles, len(obstacles))
    target = data.get("target") if isinstance(data, dict) else None
    mesh_members = _check_meshes([*obstacles, target], limits)
    return _SLACK + _TSR * n_tsrs + _OBSTACLE * (len(obstacles) + 1) + mesh_members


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
        return _check_scene(data, _count(data, "tsrs"), limits)
    if model is MotionRequest:
        _check_joints(data, "start", dof)
        goal = data.get("goal") if isinstance(data, dict) else None
        n = _count(goal, "positions")
        if dof is not None and n > dof:
            raise InvalidInputError(
                f"/goal/positions: expected {dof} joint values, got {n}", field="/goal/positions"
            )
        return _check_scene(data, _count(goal, "tsrs"), limits)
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


#: The lists ``precheck`` bounds, per model, by (nesting depth, member name) as ``jsonscan`` reports
#: them (a list of the root object: depth 2; of an object the root holds: 3; of an obstacle: 4): the
#: ``Limits`` field, or ``JOINTS``, and the list's JSON pointer. A region's vertices and a target's
#: share (3, "vertices") in a base placement: left out, such a list gets the generic bound.
JOINTS = "joints"
_MESH_LISTS = {
    (3, "vertices"): ("max_mesh_vertices", "/target/vertices"),
    (3, "triangles"): ("max_mesh_triangles", "/target/triangles"),
    (4, "vertices"): ("max_mesh_vertices", "/obstacles/vertices"),
    (4, "triangles"): ("max_mesh_triangles", "/obstacles/triangles"),
}
_NAMED_LISTS: dict[type[BaseModel], dict[tuple[int, str], tuple[str, str]]] = {
    ReachabilityRequest: {(2, "poses"): ("max_poses_per_request", "/poses")},
    GraspsRequest: {(2, "tsrs"): ("max_tsrs", "/tsrs")},
    IKRequest: {(2, "seed"): (JOINTS, "/seed")},
    PlanRequest: {
        (2, "start"): (JOINTS, "/start"),
        (2, "tsrs"): ("max_tsrs", "/tsrs"),
        (2, "obstacles"): ("max_obstacles", "/obstacles"),
        **_MESH_LISTS,
    },
    MotionRequest: {
        (2, "start"): (JOINTS, "/start"),
        (2, "obstacles"): ("max_obstacles", "/obstacles"),
        (3, "positions"): (JOINTS, "/goal/positions"),
        (3, "tsrs"): ("max_tsrs", "/goal/tsrs"),
        **_MESH_LISTS,
    },
    BasePlacementRequest: {
        (2, "tsrs"): ("max_tsrs", "/tsrs"),
        (2, "obstacles"): ("max_obstacles", "/obstacles"),
        (2, "floor_obstacles"): ("max_obstacles", "/floor_obstacles"),
        (3, "triangles"): ("max_mesh_triangles", "/target/triangles"),
        (4, "vertices"): ("max_mesh_vertices", "/obstacles/vertices"),
        (4, "triangles"): ("max_mesh_triangles", "/obstacles/triangles"),
    },
}
#: No array of a valid request is refused by the shape check below this length, whatever the limits:
#: the check is for floods, and a short array of the wrong kind is the validator's to explain (422).
ARRAY_FLOOR = 1024
#: No object of a valid request has more members (the widest model has about 20 fields).
MAX_OBJECT_MEMBERS = 256
#: The longest JSON joint vector a request may carry when the robot is not known (``schemas``' bound).
_MAX_JOINTS = 64
#: No string of a valid request is longer, in bytes between its quotes: every string field is a
#: ``Label`` (128 characters, at most 12 bytes each when written as escaped surrogate pairs) or a
#: literal (``tests/unit/test_wire_shape.py`` checks the request models have no other).
MAX_STRING_BYTES = 4096
#: No number of a valid request is written longer (a float64 needs at most 24 characters; a fixed-point
#: print of a coordinate within its 1e6 bound with 50 decimals, 60). 1,000 poses of 4,000-digit numbers
#: (4 MB) took 83-92 ms to refuse after a parse; refused here, after the scan.
MAX_SCALAR_BYTES = 512
#: Fixed-length lists of the wire models (a triangle's 3 indices, a template's 6 box faces).
_FIXED_LISTS = 6
#: ``jsonscan.MAX_DEPTH``, the nesting ``check_shape`` refuses beyond (not imported: ``jsonscan`` loads
#: numba, which the vetting processes never need; ``tests/unit/test_wire_shape.py`` checks they agree).
SCAN_MAX_DEPTH = 128


def array_bound(model: type[BaseModel], limits: Limits, dof: int | None = None) -> int:
    """The longest JSON array a valid ``model`` request within ``limits`` may hold (at least
    ``ARRAY_FLOOR``); ``-1``: no bound for ``model``. ``tests/unit/test_wire_shape.py`` checks it against
    every list of the models' JSON schemas."""
    joints = dof if dof is not None else _MAX_JOINTS
    if model is ReachabilityRequest:
        longest = limits.max_poses_per_request
    elif model is GraspsRequest:
        longest = max(limits.max_tsrs, _FIXED_LISTS)
    elif model is IKRequest:
        longest = joints
    elif model is PlanRequest or model is MotionRequest or model is BasePlacementRequest:
        longest = max(
            limits.max_obstacles, limits.max_mesh_vertices, limits.max_mesh_triangles, limits.max_tsrs,
            limits.max_region_vertices if model is BasePlacementRequest else 0, joints, _FIXED_LISTS,
        )  # fmt: skip
    else:
        return -1
    return max(longest, ARRAY_FLOOR)


def check_shape(model: type[BaseModel], raw: bytes, limits: Limits, *, dof: int | None = None) -> None:
    """Step 2b of ``decode_request``: ``raw``'s longest string and number, longest array and widest
    object against what a valid ``model`` request may hold (``jsonscan.scan``, compiled, the GIL
    released). Raises ``LimitExceededError`` (413), ``InvalidInputError`` (422: a string or number too
    long, a joint vector, an object too wide) or ``_RequestValidationFailedError`` (422: nested deeper
    than ``jsonscan.MAX_DEPTH``)."""
    bound = array_bound(model, limits, dof)
    if bound < 0:
        return
    from gmmgrasp import jsonscan  # numba: not imported by the vetting processes, which never scan

    shape = jsonscan.scan(raw)
    if shape.too_deep:
        issue = {
            "loc": (),
            "msg": f"the body nests deeper than {jsonscan.MAX_DEPTH} levels",
            "type": "json_invalid",
        }
        raise _RequestValidationFailedError([issue], 1)
    if shape.longest_string > MAX_STRING_BYTES:
        raise InvalidInputError(
            f"a string of the body is {shape.longest_string} bytes long; no string of a valid request is "
            f"longer than {MAX_STRING_BYTES}",
            field="",  # the whole body (RFC 6901)
        )
    if shape.longest_scalar > MAX_SCALAR_BYTES:
        raise InvalidInputError(
            f"a number of the body is written in {shape.longest_scalar} bytes; no number of a valid request "
            f"takes more than {MAX_SCALAR_BYTES}",
            field="",
        )
    if shape.longest_array > bound:
        n = shape.longest_array
        named, pointer = _NAMED_LISTS.get(model, {}).get((shape.depth, shape.key or ""), ("", ""))
        if named == JOINTS and dof is not None:
            raise InvalidInputError(f"{pointer}: expected {dof} joint values, got {n}", field=pointer)
        if named and named != JOINTS:
            raise LimitExceededError(named, getattr(limits, named), n)
        raise LimitExceededError("max_json_array", bound, n)
    if shape.widest_object > MAX_OBJECT_MEMBERS:
        raise InvalidInputError(
            f"an object of the body has {shape.widest_object} members; no object of a valid request has "
            f"more than {MAX_OBJECT_MEMBERS}",
            field="",  # the whole body (RFC 6901)
        )


#: ``check_values`` scans this many bytes per ``bytes.count`` call: each call holds the GIL, a loop of
#: them lets other threads in between (about 1 ms each).
SCAN_CHUNK = 1 << 20


def count_values(raw: bytes) -> int:
    """The ``,`` and ``:`` bytes of ``raw`` (an upper bound of its JSON values but one), counted in
    ``SCAN_CHUNK`` pieces so that no ``bytes.count`` call holds the GIL for more than ~1 ms."""
    if len(raw) <= SCAN_CHUNK:
        return raw.count(b",") + raw.count(b":")
    values = 0
    for start in range(0, len(raw), SCAN_CHUNK):
        end = start + SCAN_CHUNK
        values += raw.count(b",", start, end) + raw.count(b":", start, end)
    return values


def check_values(
    model: type[BaseModel], raw: bytes, limits: Limits, *, dof: int | None = None, values: int | None = None
) -> int:
    """Steps 1, 2 and 2b of ``decode_request`` alone (size, the value count, the shape): linear scans of
    ``raw`` that never hold the GIL for more than one ``SCAN_CHUNK``. Returns the value count (``,`` and
    ``:`` bytes; ``values``: already counted, as the HTTP adapter counts them while the body arrives).
    Raises ``LimitExceededError`` (413) or, for the shape, a 422 (``check_shape``)."""
    if len(raw) > limits.max_body_bytes:
        raise LimitExceededError("max_body_bytes", limits.max_body_bytes, len(raw))
    if values is None:
        values = count_values(raw)
    bound = value_bound(model, limits, dof)
    if bound < 0:
        return values
    if values > bound:
        raise LimitExceededError("max_json_values", bound, values)
    if not _shape_within(raw, values):
        check_shape(model, raw, limits, dof=dof)
    return values


def _shape_within(raw: bytes, values: int) -> bool:
    """Whether ``check_shape`` cannot refuse ``raw``, known from its bytes alone: no array longer than
    its commas + 1, no object wider than its colons (``values`` counts both: at most ``ARRAY_FLOOR``
    and ``MAX_OBJECT_MEMBERS``), no nesting deeper than its ``[`` and ``{`` bytes, and no string or
    number longer than the body (at most ``MAX_SCALAR_BYTES``). A small body (a pose or two) skips
    the compiled scan and its call (~5 us)."""
    if values >= min(ARRAY_FLOOR, MAX_OBJECT_MEMBERS) or len(raw) > MAX_SCALAR_BYTES:
        return False
    return raw.count(b"[") + raw.count(b"{") <= SCAN_MAX_DEPTH


def decode_request(
    model: type[M],
    raw: bytes,
    limits: Limits,
    *,
    dof: int | None = None,
    checked: bool = False,
    spare: Callable[[Any], object] | None = None,
) -> M:
    """``model`` from the JSON body ``raw``; see the module docstring for the order of the checks.

    ``checked``: steps 1-2b already passed (``check_values``, as ``vetting`` runs it before a worker).
    ``spare``: given the parsed JSON, to free it later (a vetting worker frees it after its answer is
    sent: the 80,000 dicts of the largest mesh take ~7 ms to free).
    Raises ``LimitExceededError`` (413), ``InvalidInputError`` or ``_RequestValidationFailedError``
    (422, the first ``MAX_ISSUES`` issues and their count).
    """
    if not checked:
        check_values(model, raw, limits, dof=dof)
    try:
        data = pydantic_core.from_json(raw)
    except ValueError as exc:
        issue = {"loc": (), "msg": f"Invalid JSON: {exc}", "type": "json_invalid"}
        raise _RequestValidationFailedError([issue], 1) from None
    if spare is not None:
        spare(data)
    return _validated(model, data, raw, limits, dof)


def _validated(
    model: type[M], data: Any, raw: bytes, limits: Limits, dof: int | None, members: int = -1
) -> M:
    """Steps 4-6 of ``decode_request`` on the parsed body ``data`` (of the bytes ``raw``, whose ``:``
    bytes are ``members`` when that is not -1)."""
    budget = precheck(model, data, limits, dof)
    if budget >= 0:
        members = raw.count(b":") if members < 0 else members
        if members > budget:
            raise InvalidInputError(
                f"the body has {members} object members (or colons in strings); a valid request with "
                f"these list lengths has at most {budget}",
                field="",  # the whole body (RFC 6901)
            )
    with mesh_wire.counting_floods() as flood:  # a mesh flood's issues past the first: counted
        try:
            return model.model_validate(data)
        except ValidationError as exc:
            raise _RequestValidationFailedError(issues_of(exc), exc.error_count() + flood.unlisted) from None


#: The request models that carry meshes (``obstacles`` and ``target``), read by ``decode_split``.
MESH_MODELS: tuple[type[BaseModel], ...] = (PlanRequest, MotionRequest, BasePlacementRequest)
_MESH_KINDS = {"vertices": mesh_wire.MeshVertices, "triangles": mesh_wire.MeshFaces}


def decode_split(
    model: type[M], raw: bytes, parts: Any, limits: Limits, *, dof: int | None = None
) -> M | None:
    """``decode_request(model, raw, ..., checked=True)`` from ``parts`` (``mesh_json.split(raw)``: the
    skeleton of ``raw`` and its large mesh lists read into arrays), with the same verdict, issues and
    count; ``raw`` may be ``parts``' lean bytes (``Split.lean``). ``None`` when the split cannot account
    for the body (decode the body as usual then): the
    skeleton or an unproven block does not parse, or a list's placeholder is not where a mesh's
    ``vertices`` / ``triangles`` are (under ``obstacles`` or ``target``, an object of type mesh)."""
    try:
        data = pydantic_core.from_json(parts.skeleton)
    except ValueError:
        return None
    drafts = []
    for draft in parts.drafts:
        unproven = {}
        for block, start, end in draft.unproven:
            try:
                items = pydantic_core.from_json(b"[" + raw[start:end] + b"]")
            except ValueError:
                return None
            if len(items) != min(mesh_wire.BLOCK, len(draft.rows) - block * mesh_wire.BLOCK):
                return None  # not the elements the fast pass counted
            unproven[block] = items
        drafts.append(mesh_wire.MeshDraft(_MESH_KINDS[draft.kind], draft.rows, unproven, draft.counted))
    if _place(data, parts.marker, drafts) != len(drafts):
        return None
    try:
        return _validated(model, data, raw, limits, dof, parts.members)
    except mesh_wire.NotParsed:  # a counted block's items were needed after all: decode as usual
        return None


def _place(data: Any, marker: str, drafts: list[mesh_wire.MeshDraft]) -> int:
    """Put each draft where its placeholder (``marker + k``) is, under a mesh of ``obstacles`` or the
    ``target``; how many were placed."""
    if not isinstance(data, dict):
        return 0
    holders = [*(_list(data, "obstacles") or []), data.get("target")]
    placed = 0
    for holder in holders:
        if not isinstance(holder, dict) or holder.get("type") != "mesh":
            continue
        for key, kind in _MESH_KINDS.items():
            value = holder.get(key)
            if type(value) is str and value.startswith(marker):
                k = int(value[len(marker) :])
                if drafts[k].kind is not kind:
                    return 0
                holder[key] = drafts[k]
                placed += 1
    return placed
