"""The shape check of request bodies (``jsonscan.scan``, ``wire.check_shape``): measured as a JSON parse
would, bounds no valid request exceeds, and floods refused before any parse with the errors the
parsed checks give."""

from __future__ import annotations

import json
import random
from typing import Any

import pydantic_core
import pytest
from pydantic import BaseModel

from gmmgrasp import wire
from gmmgrasp.errors import GmmGraspError, InvalidInputError, LimitExceededError
from gmmgrasp.jsonscan import MAX_DEPTH, scan
from gmmgrasp.schemas import (
    BasePlacementRequest,
    GraspsRequest,
    IKRequest,
    MotionRequest,
    PlanRequest,
    ReachabilityRequest,
)
from gmmgrasp.settings import Limits

LIMITS = Limits()
MODELS: list[type[BaseModel]] = [
    ReachabilityRequest,
    GraspsRequest,
    IKRequest,
    PlanRequest,
    MotionRequest,
    BasePlacementRequest,
]
POSE = {"position": {"x": 0.4, "y": 0.0, "z": 0.3}, "orientation": {"x": 1, "y": 0, "z": 0, "w": 0}}
TEMPLATE = {"object_pose": POSE, "object": {"type": "cylinder", "radius": 0.03, "height": 0.1}}


def _compact(obj: Any) -> bytes:
    return json.dumps(obj, separators=(",", ":")).encode()


def _reference(doc: Any) -> tuple[int, int, int, int]:
    """(longest array, widest object, longest string, longest number or literal) of a parsed document,
    strings and scalars as ``json.dumps`` writes them."""
    longest = widest = strings = scalars = 0
    todo = [doc]
    while todo:
        node = todo.pop()
        if isinstance(node, list):
            longest = max(longest, len(node))
            todo.extend(node)
        elif isinstance(node, dict):
            widest = max(widest, len(node))
            strings = max([strings, *(len(json.dumps(k)) - 2 for k in node)])
            todo.extend(node.values())
        elif isinstance(node, str):
            strings = max(strings, len(json.dumps(node)) - 2)
        else:
            scalars = max(scalars, len(json.dumps(node)))
    return longest, widest, strings, scalars


def _random_doc(rng: random.Random, depth: int = 0) -> Any:
    kind = rng.random()
    if depth > 5 or kind < 0.3:
        # strings that hold the structural bytes, escaped quotes and backslashes
        return rng.choice([1, -2.5e3, True, None, "a,b", 'q"[{', "back\\", "]}:,", "\u00e9\n"])
    if kind < 0.65:
        return [_random_doc(rng, depth + 1) for _ in range(rng.randrange(0, 12))]
    return {
        rng.choice(["k", "x:y", "[", 'q"']) + str(i): _random_doc(rng, depth + 1)
        for i in range(rng.randrange(0, 9))
    }


def test_the_scan_measures_what_a_parse_finds() -> None:
    rng = random.Random(13)
    for _ in range(400):
        doc = _random_doc(rng)
        for text in (json.dumps(doc), json.dumps(doc, indent=2), json.dumps(doc, separators=(",", ":"))):
            shape = scan(text.encode())
            measured = (shape.longest_array, shape.widest_object, shape.longest_string, shape.longest_scalar)
            assert measured == _reference(doc), text
            assert not shape.too_deep


def test_the_scan_names_the_longest_array_and_its_depth() -> None:
    shape = scan(b'{"a": [1, 2], "b\\"": {"c": [1, 2, 3, "],"]}, "d": [[1, 2, 3, 4, 5]]}')
    assert (shape.longest_array, shape.key, shape.depth) == (5, None, 3)  # d's inner array: no key
    shape = scan(b'{"a": [1, 2], "b\\"": {"c": [1, 2, 3, "],"]}}')
    assert (shape.longest_array, shape.key, shape.depth) == (4, "c", 3)
    assert scan(b'{"poses": [' + b"1," * 999 + b"1").longest_array == 1000  # unclosed: as far as it went
    assert scan(b"]]}" + b"[1,2]").longest_array == 2  # stray closers are the parser's to refuse
    assert scan(b"[" * (MAX_DEPTH + 1)).too_deep and not scan(b"[" * MAX_DEPTH).too_deep


def _list_bounds(schema: dict[str, Any], limits: Limits) -> tuple[list[tuple[str, int]], int]:
    """Every array of ``schema`` with the length bound the service enforces, and the widest object."""
    defs = schema.get("$defs", {})
    arrays: list[tuple[str, int]] = []
    widest = 0
    seen: set[tuple[str, str]] = set()

    def walk(node: dict[str, Any], path: str) -> None:
        nonlocal widest
        if "$ref" in node:
            name = node["$ref"].rsplit("/", 1)[-1]
            if (name, path) not in seen and path.count("/") < 10:
                seen.add((name, path))
                walk(defs[name], path)
            return
        if node.get("type") == "array" or "items" in node:
            if "maxItems" in node:
                bound = int(node["maxItems"])
            elif "x-gmmgrasp-limit" in node:
                bound = int(getattr(limits, node["x-gmmgrasp-limit"]))
            elif path.endswith("/tsrs"):  # bounded by wire.precheck, not in the schema
                bound = limits.max_tsrs
            else:
                raise AssertionError(f"{path}: a list without a bound; give it one (and in wire.array_bound)")
            arrays.append((path, bound))
            if isinstance(node.get("items"), dict):
                walk(node["items"], path + "/*")
        props = node.get("properties", {})
        widest = max(widest, len(props))
        for key, sub in props.items():
            walk(sub, f"{path}/{key}")
        for key in ("anyOf", "oneOf", "allOf"):
            for sub in node.get(key, []):
                walk(sub, path)

    walk(schema, "")
    return arrays, widest


@pytest.mark.parametrize("model", MODELS, ids=lambda m: m.__name__)
def test_no_list_or_object_of_a_valid_request_is_over_the_shape_bounds(model: type[BaseModel]) -> None:
    small = Limits(max_mesh_vertices=100, max_mesh_triangles=100, max_poses_per_request=10)
    for limits in (LIMITS, small):
        arrays, widest = _list_bounds(model.model_json_schema(), limits)
        assert arrays, model
        for path, bound in arrays:
            assert bound <= wire.array_bound(model, limits, dof=None), (path, bound)
        assert widest <= wire.MAX_OBJECT_MEMBERS
    assert wire.array_bound(ReachabilityRequest, Limits(max_poses_per_request=50_000)) == 50_000


def test_the_largest_mesh_passes_the_shape_check() -> None:
    rng = random.Random(1)
    n = LIMITS.max_mesh_vertices
    mesh: dict[str, Any] = {
        "type": "mesh",
        "pose": POSE,
        "vertices": [{"x": rng.random(), "y": 0.0, "z": 0.0} for _ in range(n)],
        "triangles": [{"vertex_indices": [0, 1, 2]}] * LIMITS.max_mesh_triangles,
    }
    wire.check_shape(PlanRequest, _compact({**TEMPLATE, "obstacles": [mesh]}), LIMITS, dof=7)
    over = {**mesh, "vertices": mesh["vertices"] + [{"x": 0.0, "y": 0.0, "z": 0.0}]}
    with pytest.raises(LimitExceededError) as info:
        wire.check_shape(PlanRequest, _compact({**TEMPLATE, "obstacles": [over]}), LIMITS, dof=7)
    assert (info.value.bound, info.value.got) == ("max_mesh_vertices", n + 1)


def _parsed_error(model: type[BaseModel], raw: bytes) -> GmmGraspError:
    """The error ``precheck`` gives on the parsed body (what decoding gave before the shape check)."""
    with pytest.raises(GmmGraspError) as info:
        wire.precheck(model, json.loads(raw), LIMITS, dof=7)
    return info.value


@pytest.mark.parametrize(
    ("model", "body"),
    [
        (PlanRequest, {**TEMPLATE, "obstacles": [1] * 1_000_000}),
        (PlanRequest, {**TEMPLATE, "start": ["a"] * 500_000}),
        (PlanRequest, {**TEMPLATE, "tsrs": [1] * 100_000}),
        (MotionRequest, {"goal": {"type": "joints", "positions": [0.0] * 7}, "start": [0] * 70_000}),
        (ReachabilityRequest, {"poses": [1] * 20_000}),
        (IKRequest, {"pose": POSE, "seed": [0] * 1500}),
        (MotionRequest, {"goal": {"type": "joints", "positions": ["a"] * 200_000}}),
        (MotionRequest, {"goal": {"type": "tsrs", "tsrs": [1] * 100_000}}),
        (PlanRequest, {**TEMPLATE, "target": {"type": "mesh", "triangles": [1] * 100_000}}),
        (BasePlacementRequest, {**TEMPLATE, "floor_obstacles": [1] * 100_000}),
    ],
    ids=lambda v: v.__name__ if isinstance(v, type) else "",
)
def test_a_named_list_too_long_gets_the_error_the_parsed_check_gives(
    model: type[BaseModel], body: dict[str, Any]
) -> None:
    raw = _compact(body)
    with pytest.raises(GmmGraspError) as info:
        wire.check_shape(model, raw, LIMITS, dof=7)
    parsed = _parsed_error(model, raw)
    assert type(info.value) is type(parsed)
    assert str(info.value) == str(parsed) or getattr(info.value, "bound", None) == getattr(parsed, "bound", 0)


def test_other_floods_are_refused_before_any_parse(monkeypatch: pytest.MonkeyPatch) -> None:
    def no_parse(*_args: Any, **_kwargs: Any) -> Any:
        raise AssertionError("parsed")

    monkeypatch.setattr(pydantic_core, "from_json", no_parse)  # wire calls pydantic_core.from_json
    nested = _compact({**TEMPLATE, "obstacles": [{"type": "mesh", "pose": {"x": [1] * 100_000}}]})
    with pytest.raises(LimitExceededError) as info:
        wire.decode_request(PlanRequest, nested, LIMITS, dof=7)
    assert (info.value.bound, info.value.got) == ("max_json_array", 100_000)
    keys = "{" + ",".join(f'"k{i}":1' for i in range(20_000)) + "}"
    wide = ('{"poses": [' + ",".join([json.dumps(POSE)] * 10) + "," + keys + "]}").encode()
    with pytest.raises(InvalidInputError) as wide_info:
        wire.decode_request(ReachabilityRequest, wide, LIMITS)
    assert wide_info.value.field == "" and "20000 members" in str(wide_info.value)
    with pytest.raises(GmmGraspError) as deep_info:
        wire.decode_request(ReachabilityRequest, b'{"poses": ' + b"[" * 200 + b"]" * 200 + b"}", LIMITS)
    assert "nests deeper" in str(deep_info.value)


def test_the_scan_is_skipped_only_for_bodies_it_cannot_refuse() -> None:
    """``check_values`` skips the compiled scan of a body with fewer values than any shape bound and no
    deeper nesting than the scan measures; one value or one ``[`` more and it scans (and refuses)."""
    assert wire.SCAN_MAX_DEPTH == MAX_DEPTH
    one_pose = _compact({"poses": [POSE]})
    assert wire._shape_within(one_pose, wire.count_values(one_pose))  # the fast path is taken

    def deep(levels: int) -> bytes:
        return b'{"poses": ' + b"[" * (levels - 1) + b"]" * (levels - 1) + b"}"

    assert wire._shape_within(deep(MAX_DEPTH), 1)
    wire.check_shape(ReachabilityRequest, deep(MAX_DEPTH), LIMITS)  # what the skip assumed
    assert not wire._shape_within(deep(MAX_DEPTH + 1), 1)
    with pytest.raises(GmmGraspError, match="nests deeper"):
        wire.check_values(ReachabilityRequest, deep(MAX_DEPTH + 1), LIMITS)
    rng = random.Random(13)
    skipped = 0
    for _ in range(3000):  # random small bodies: wherever the scan is skipped, it would have passed
        raw = _compact(_random_doc(rng))
        if wire._shape_within(raw, wire.count_values(raw)):
            skipped += 1
            shape = scan(raw)
            assert not shape.too_deep and shape.longest_array < wire.ARRAY_FLOOR
            assert shape.widest_object < wire.MAX_OBJECT_MEMBERS
            assert shape.longest_string <= wire.MAX_STRING_BYTES
            assert shape.longest_scalar <= wire.MAX_SCALAR_BYTES
    assert skipped > 1000


@pytest.mark.parametrize("model", MODELS)
def test_no_string_field_of_a_request_is_unbounded(model: type[BaseModel]) -> None:
    """What ``MAX_STRING_BYTES`` rests on: every string of a request model is bounded (a ``Label``, 128
    characters) or a literal."""
    schema = model.model_json_schema()
    todo: list[Any] = [schema]
    lengths = []
    while todo:
        node = todo.pop()
        if isinstance(node, dict):
            if node.get("type") == "string" and "enum" not in node and "const" not in node:
                assert "maxLength" in node, node
                lengths.append(node["maxLength"])
            todo.extend(node.values())
        elif isinstance(node, list):
            todo.extend(node)
    assert all(12 * n <= wire.MAX_STRING_BYTES for n in lengths)  # escaped surrogate pairs: 12 bytes


def test_a_long_string_or_number_is_refused_before_any_parse(monkeypatch: pytest.MonkeyPatch) -> None:
    def no_parse(*_args: Any, **_kwargs: Any) -> Any:
        raise AssertionError("parsed")

    monkeypatch.setattr(pydantic_core, "from_json", no_parse)
    box = {"type": "box", "pose": POSE, "size": {"x": 0.1, "y": 0.1, "z": 0.1}}
    named = _compact({**TEMPLATE, "obstacles": [{**box, "name": "a" * 30_000}] * 8})
    with pytest.raises(InvalidInputError, match="a string of the body is 30000 bytes"):
        wire.decode_request(PlanRequest, named, LIMITS, dof=7)
    long_number = _compact({"poses": [POSE] * 30}).replace(b'"x":0.4', b'"x":0.' + b"4" * 600, 1)
    with pytest.raises(InvalidInputError, match="a number of the body is written in 602 bytes"):
        wire.decode_request(ReachabilityRequest, long_number, LIMITS)
