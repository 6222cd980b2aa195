"""Large mesh lists read from the body's bytes (``mesh_json.split``, ``wire.decode_split``) decide exactly as
the exact path does.

The reference is ``wire.decode_request`` on the same bytes (itself tested against the item-by-item
models in ``test_mesh_wire.py``): every body here gets the same verdict from both, the same decoded
model or the same error (class, issues in order, count), or the fast path declines (``None``) and the
exact path decides. Numbers are checked against Python's ``float`` (correctly rounded, as the JSON
parser is) bit for bit.
"""

from __future__ import annotations

import copy
import json
import random
import struct
from typing import Any

import mesh_cases as tmw
import numpy as np
import pytest

from gmmgrasp import mesh_json, mesh_wire, wire
from gmmgrasp.errors import GmmGraspError
from gmmgrasp.schemas import BasePlacementRequest, MotionRequest, PlanRequest
from gmmgrasp.settings import Limits
from gmmgrasp.vetting import BodyVetter

LIMITS = Limits()
POSE = tmw.POSE
OBJECT = {"type": "cylinder", "radius": 0.03, "height": 0.1}


def plan(*obstacles: Any, **extra: Any) -> dict[str, Any]:
    return {"object_pose": POSE, "object": OBJECT, "obstacles": list(obstacles), **extra}


def _outcome(fn: Any) -> Any:
    try:
        return fn()
    except GmmGraspError as exc:
        return type(exc), exc.args, getattr(exc, "issues", None), getattr(exc, "total", None)


def check(raw: bytes, model: Any = PlanRequest, max_unproven: int = 1000) -> str:
    """The fast path's verdict on ``raw`` is the exact path's; which one decided ("fast", "declined",
    "not split")."""
    reference = _outcome(lambda: wire.decode_request(model, raw, LIMITS, dof=7))
    parts = mesh_json.split(raw, LIMITS.max_mesh_vertices, LIMITS.max_mesh_triangles, max_unproven)
    if parts is None:
        return "not split"
    fast = _outcome(lambda: wire.decode_split(model, raw, parts, LIMITS, dof=7))
    if fast is None:
        return "declined"
    assert fast == reference
    return "fast"


# ------------------------------------------------------------------------------------------- numbers


def _parse(text: str) -> float | None:
    """The kernel's number: the float, or ``None`` when it does not prove one."""
    buf = np.frombuffer(text.encode() + b",", dtype=np.uint8)
    end, value, _ = mesh_json._number(buf, 0, mesh_json.POWERS)
    if end != len(text):  # not proven, or a number followed by more (the element is then not proven)
        return None
    return float(value)


def _same_float(a: float, b: float) -> bool:
    return struct.pack("<d", a) == struct.pack("<d", b)


HARD = [
    "0", "-0", "0.0", "-0.0", "1", "-1", "0.1", "0.2", "0.3", "1e23", "1e22", "9007199254740993",
    "9007199254740992.5", "2.2250738585072014e-308", "2.2250738585072011e-308", "4.9e-324", "1e-400",
    "8.98846567431158e307", "1.7976931348623157e308", "1.7976931348623159e308", "1e309",
    "0.30000000000000004", "123456789012345678", "1234567890123456789", "12345678901234567890",
    "0.1234567890123456789", "0.12345678901234567891",
    "1.00000000000000011102230246251565404236316680908203125",
    "0.000001", "1e-7", "5e-324", "7.2057594037927933e16", "1E2", "1e+2", "1E-2", "-1.5e-5",
    "999999.9999999999", "1000000", "1000000.0000000001", "1e6", "-1e6", "0.5e1",
    "2.0000000000000004", "4.35679273982407e-5",
    "0.32871246337890625", "0.125", "0.0000152587890625", "1.00000011920928955078125", "-0.7071067690849304",
]  # fmt: skip
NOT_NUMBERS = ["01", "-", "1.", ".5", "1e", "1e+", "+1", "0x1", "--1", "1.e5", "-01.0", "NaN", "Infinity"]


@pytest.mark.parametrize("text", HARD)
def test_a_number_is_the_correctly_rounded_float_or_not_proven(text: str) -> None:
    got = _parse(text)
    expected = float(json.loads(text))
    if got is not None:
        assert _same_float(got, expected)


@pytest.mark.parametrize("text", NOT_NUMBERS)
def test_what_json_does_not_allow_is_not_a_number(text: str) -> None:
    assert _parse(text) is None


def test_random_numbers_are_parsed_bit_for_bit() -> None:
    rng = random.Random(13)
    proven = total = 0
    for _ in range(60_000):
        k = rng.random()
        if k < 0.3:
            x = rng.uniform(-1e6, 1e6) * 10.0 ** -rng.randint(0, 12)
            text = repr(x)
        elif k < 0.5:
            text = repr(struct.unpack("<d", rng.getrandbits(64).to_bytes(8, "little"))[0])
        elif k < 0.7:
            text = f"{rng.uniform(-1e6, 1e6):.{rng.randint(0, 20)}e}"
        elif k < 0.85:
            text = repr(float(np.float32(rng.uniform(-2, 2))))  # float32 meshes, widened
        else:
            digits = "".join(rng.choice("0123456789") for _ in range(rng.randint(1, 22)))
            text = f"{rng.choice('123456789')}{digits[: rng.randint(0, 6)]}.{digits}"
        if "n" in text:  # nan, inf
            continue
        total += 1
        got = _parse(text)
        expected = float(text)
        if got is not None:
            proven += 1
            assert _same_float(got, expected), text
        elif abs(expected) <= mesh_wire.COORDINATE_BOUND and len(text.replace("-", "")) <= 20:
            assert "e" in text.lower() or "." in text  # in bounds, short, and not proven: rare
    assert proven > 0.6 * total


def test_client_floats_are_proven() -> None:
    """What clients send (``repr`` of float64, float32 widened, short decimals) is proven, all of it."""
    rng = random.Random(5)
    texts = [repr(rng.uniform(-2, 2)) for _ in range(20_000)]
    texts += [repr(float(np.float32(rng.uniform(-2, 2)))) for _ in range(20_000)]
    texts += [f"{rng.uniform(-2, 2):.4f}" for _ in range(20_000)]
    texts += [repr(rng.uniform(-1, 1) * 10.0 ** -rng.randint(0, 12)) for _ in range(20_000)]
    assert [t for t in texts if _parse(t) is None] == []


# ------------------------------------------------------------------------------------------- bodies


@pytest.mark.parametrize("case", tmw.CASES)
def test_every_damaged_mesh_gets_the_exact_verdict(case: str) -> None:
    raw = tmw.wire_bytes(plan(tmw.CASES[case]))
    check(raw)
    check(raw, max_unproven=2)


@pytest.mark.parametrize("case", tmw.FLOODS)
def test_every_flood_gets_the_exact_verdict(case: str) -> None:
    check(tmw.wire_bytes(plan(tmw.FLOODS[case])))


def test_a_valid_mesh_is_read_fast_and_equal() -> None:
    raw = tmw.wire_bytes(plan(tmw.MESH, copy.deepcopy(tmw.MESH)))
    assert check(raw, max_unproven=0) == "fast"
    for model in (MotionRequest, BasePlacementRequest):
        body = {"start": [0.0] * 7, "goal": {"positions": [0.1] * 7}} if model is MotionRequest else {}
        if model is BasePlacementRequest:
            body = {"object_pose": POSE, "tsrs": [], "region": {"vertices": [{"x": 0, "y": 0}] * 3}}
        check(tmw.wire_bytes({**body, "obstacles": [tmw.MESH], "target": tmw.MESH}), model)


def test_random_damage_gets_the_exact_verdict() -> None:
    rng = random.Random(31)
    bad_values: list[Any] = ["1", True, None, 1e7, -2e6, float("nan"), [], {}, 2**64, 1.5, -1, 2.0, 10**30]
    seen = set()
    for _ in range(40):
        mesh = copy.deepcopy(tmw.MESH)
        for _ in range(rng.randint(1, 4)):
            if rng.random() < 0.5:
                v = mesh["vertices"][rng.randrange(tmw.N_VERTICES)]
                v[rng.choice("xyzw")] = rng.choice(bad_values)
            else:
                t = mesh["triangles"][rng.randrange(tmw.N_TRIANGLES)]
                t["vertex_indices"][rng.randrange(3)] = rng.choice(bad_values)
        seen.add(check(tmw.wire_bytes(plan(mesh)), max_unproven=rng.choice([1, 2, 8])))
    assert "fast" in seen


def _spaced(body: Any, rng: random.Random) -> bytes:
    """``body`` as JSON with random whitespace between tokens and random key orders."""
    if isinstance(body, dict):
        items = list(body.items())
        rng.shuffle(items)

        def ws() -> str:
            return rng.choice(["", " ", "\n", "\t ", "\r\n  "])

        inner = ",".join(
            f"{ws()}{json.dumps(k)}{ws()}:{ws()}{_spaced(v, rng).decode()}{ws()}" for k, v in items
        )
        return f"{{{inner}}}".encode()
    if isinstance(body, list):
        return (
            "[" + ",".join(" " * rng.randint(0, 2) + _spaced(v, rng).decode() for v in body) + " ]"
        ).encode()
    return json.dumps(body).encode()


def test_whitespace_key_order_and_number_forms_are_read_as_the_parser_reads_them() -> None:
    rng = random.Random(3)
    mesh = copy.deepcopy(tmw.MESH)
    forms = [0, -0, 1, -1, 0.0, -0.0, 1e-5, 2.5e2, 123456.789, -999999.5, 1e6, -1e6]
    for i, v in enumerate(mesh["vertices"]):
        v["x"] = forms[i % len(forms)]
        v["y"] = rng.uniform(-1, 1)
        v["z"] = float(np.float32(rng.uniform(-1, 1)))
    raw = _spaced(plan(mesh), rng)
    assert check(raw, max_unproven=0) == "fast"
    text = raw.decode().replace("1e-05", "1E-5", 5).replace("250.0", "2.5e+2", 5)
    assert check(text.encode(), max_unproven=0) == "fast"


def _edge_cases() -> dict[str, bytes]:
    raw = tmw.wire_bytes(plan(tmw.MESH))
    box = {**tmw.MESH, "type": "box", "size": {"x": 1, "y": 1, "z": 1}}
    nested = [{"x": 0, "y": 0, "z": 0, "vertices": tmw.VERTICES}, *tmw.VERTICES]
    return {
        "an escaped key": raw.replace(b'"x":', b'"\\u0078":', 3),
        "the key in a name": tmw.wire_bytes(plan(tmw.MESH, {**tmw.MESH, "name": '"vertices": ['})),
        "a duplicate key": raw[:-3] + b',"vertices":[{"x":1,"y":2,"z":3}]}]}',
        "a duplicate list": raw[:-3] + b',"triangles":' + json.dumps(tmw.TRIANGLES).encode() + b"}]}",
        "lists under a box": tmw.wire_bytes(plan(box)),
        "lists under an unknown key": tmw.wire_bytes(plan(tmw.MESH, extra={"vertices": tmw.VERTICES})),
        "a mesh in floor_obstacles": tmw.wire_bytes(
            {"object_pose": POSE, "tsrs": [], "floor_obstacles": [tmw.MESH]}
        ),
        "truncated": raw[:-40],
        "a trailing comma": raw.replace(b"]}],", b",]}],", 1),
        "a stray bracket": raw.replace(b'{"x"', b'[{"x"', 1),
        "nested meshes": tmw.wire_bytes(plan({**tmw.MESH, "vertices": nested})),
        "garbage after": raw + b" x",
        "strings with brackets": tmw.wire_bytes(plan({**tmw.MESH, "vertices": ["]", "[{", *tmw.VERTICES]})),
        "strings with quotes": tmw.wire_bytes(plan({**tmw.MESH, "vertices": ['\\"]', *tmw.VERTICES]})),
    }


EDGES = _edge_cases()


@pytest.mark.parametrize("name", EDGES)
def test_what_the_fast_pass_cannot_account_for_gets_the_exact_verdict(name: str) -> None:
    raw = EDGES[name]
    model = BasePlacementRequest if "floor" in name else PlanRequest
    check(raw, model)
    check(raw, model, max_unproven=2)


def test_the_largest_mesh_is_read_with_one_block_left_to_pydantic() -> None:
    n, m = LIMITS.max_mesh_vertices, LIMITS.max_mesh_triangles
    rng = random.Random(2)
    vertices = [{"x": rng.random(), "y": rng.random(), "z": rng.random()} for _ in range(n)]
    triangles = [{"vertex_indices": [i % n, (i + 1) % n, (i + 2) % n]} for i in range(m)]
    body = plan({"type": "mesh", "pose": POSE, "vertices": vertices, "triangles": triangles})
    assert check(tmw.wire_bytes(body), max_unproven=0) == "fast"
    triangles[-1] = {"vertex_indices": [0, 1, -1]}
    raw = tmw.wire_bytes(body)
    parts = mesh_json.split(raw, n, m, 2)
    assert parts is not None and len(parts.skeleton) < 1000
    assert [len(d.unproven) for d in parts.drafts] == [0, 1]
    assert check(raw, max_unproven=2) == "fast"


def test_the_vetter_decodes_a_large_mesh_without_a_worker() -> None:
    """``BodyVetter.decode`` reads the largest mesh in the service process: no worker starts."""
    n, m = LIMITS.max_mesh_vertices, LIMITS.max_mesh_triangles
    vertices = [{"x": i * 1e-5, "y": 0.5, "z": -0.25} for i in range(n)]
    triangles = [{"vertex_indices": [i % n, (i + 1) % n, (i + 2) % n]} for i in range(m)]
    raw = tmw.wire_bytes(plan({"type": "mesh", "pose": POSE, "vertices": vertices, "triangles": triangles}))
    vetter = BodyVetter(workers=1, queue=1, inline_bytes=262_144, retry_after=1.0)
    try:
        decoded = vetter.decode(PlanRequest, raw, LIMITS, dof=7)
        assert decoded == wire.decode_request(PlanRequest, raw, LIMITS, dof=7)
        assert vetter._executor is None  # no vetting process was needed
        flood = tmw.wire_bytes(plan({**tmw.MESH, "vertices": [{}] * n}))
        with pytest.raises(GmmGraspError) as info:
            vetter.decode(PlanRequest, flood, LIMITS, dof=7)
        assert getattr(info.value, "total", None) == 3 * n
        assert vetter._executor is not None  # the flood went to a worker
    finally:
        vetter.shutdown()
