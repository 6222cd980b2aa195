"""Large mesh lists read from the body's bytes (``mesh_json.split``, ``wire.decode_split``) decide exactly as
the exact path does.

The reference is ``wire.decode_request`` on the same bytes (itself tested against the item-by-item
models in ``test_mesh_wire.py``): every body here gets the same verdict from both, the same decoded
model or the same error (class, issues in order, count), or the fast path declines (``None``) and the
exact path decides. Numbers are checked against Python's ``float`` (correctly rounded, as the JSON
parser is) bit for bit.
"""

from __future__ import annotations

import asyncio
import copy
import json
import random
import struct
from typing import Any

import mesh_cases as tmw
import numpy as np
import pydantic_core
import pytest

from gmmgrasp import mesh_json, mesh_wire, vetting, wire
from gmmgrasp.errors import GmmGraspError, _RequestValidationFailedError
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


def test_long_numbers_are_the_correctly_rounded_float_or_not_proven() -> None:
    """Past 19 significant digits (``%.40f``, decimal expansions of binary floats, halfway cases): the
    float64 Python gives, bit for bit, or not proven; most are proven."""
    rng = random.Random(29)
    texts = ["0." + "1" * 200, "1" * 25, "-" + "9" * 30 + ".5", "9007199254740993" + "0" * 10]
    texts += ["0.1000000000000000055511151231257827021181583404541015625", "1" * 19 + "5" + "0" * 40]
    texts += ["9007199254740992.5000000000000000001"]
    for _ in range(20_000):
        x = rng.uniform(-1e6, 1e6) * 10.0 ** -rng.randint(0, 8)
        k = rng.random()
        if k < 0.4:
            text = f"{x:.{rng.randint(20, 60)}f}"
        elif k < 0.7:
            text = f"{x:.{rng.randint(20, 40)}e}"
        else:  # a halfway value between two float64s, written out in full, and a digit past it
            a = np.float64(x)
            mid = (float(a) + float(np.nextafter(a, np.inf))) / 2 if rng.random() < 0.5 else float(a)
            text = f"{mid:.{rng.randint(17, 30)}e}" + rng.choice(["", "1", "0" * 10 + "1"])
            text = text if "e" not in text[:-1] else f"{mid:.{rng.randint(20, 30)}f}"
        texts.append(text)
    proven = 0
    for text in texts:
        got = _parse(text)
        if got is not None:
            proven += 1
            assert _same_float(got, float(text)), text
    assert proven > 0.9 * len(texts)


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
        flood = tmw.wire_bytes(plan({**tmw.MESH, "vertices": [{"x": "a", "y": "b", "z": "c"}] * n}))
        with pytest.raises(GmmGraspError) as info:
            vetter.decode(PlanRequest, flood, LIMITS, dof=7)
        assert getattr(info.value, "total", None) == 3 * n
        assert vetter._executor is None  # its issues were counted from the bytes: still no process
        long_key = tmw.wire_bytes(plan({**tmw.MESH, "vertices": [{"k" * 70: 1}] * n}))  # not counted there
        with pytest.raises(GmmGraspError) as info:
            vetter.decode(PlanRequest, long_key, LIMITS, dof=7)
        assert getattr(info.value, "total", None) == 4 * n
        assert vetter._executor is not None  # that flood went to a worker
    finally:
        vetter.shutdown()


# ------------------------------------------------------------------------------------- counted floods


def _counted(parts: mesh_wire.Split | None) -> int:
    return 0 if parts is None else sum(len(d.counted) for d in parts.drafts)


@pytest.mark.parametrize(
    ("vertices", "counted"),
    [
        ([{"x": "a", "y": "b", "z": "c"}], True),
        ([{}], True),
        ([1, "a", True, None], True),
        ([{"x": 1, "w": 4, "v": None}], True),  # (as many members as a vertex: the budget holds)
        ([{"x": 2e6, "y": -1e6, "q": "a b"}], True),
        ([{"x": 2e6, "y": -1e6, "q": "\\"}], True),  # an escape
        ([{"x": 2e6, "y": -1e6, "q": "\u00e9", "\u00e9": 1}], True),  # not ASCII
        ([{"x": 2e6, "y": -1e6, "q": "\ud800"}], False),  # a lone surrogate: not counted
        ([{"x": [0.0, {"a": None}]}, [1, []]], True),  # nested values: one issue each
        ([{"x": [0.5], "k" * 70: 1}], False),  # a key past 64 bytes: not counted
    ],
    ids=["strings", "empty", "scalars", "extras", "bounds", "escape", "UTF-8", "surrogate", "nested", "long"],
)
def test_a_flood_counted_from_the_bytes_is_decided_in_the_pass(vertices: list[Any], counted: bool) -> None:
    """A flood in the forms the pass counts (``_count_vertex``) leaves one block to pydantic (its first
    issues are listed) and counts the rest: the exact verdict, one block parsed. Other floods are left
    to the exact path whole."""
    flood = (vertices * (LIMITS.max_mesh_vertices // len(vertices) + 1))[: LIMITS.max_mesh_vertices]
    raw = tmw.wire_bytes(plan({**tmw.MESH, "vertices": flood}))
    assert check(raw, max_unproven=1) == ("fast" if counted else "not split")
    parts = mesh_json.split(raw, LIMITS.max_mesh_vertices, LIMITS.max_mesh_triangles, 1)
    assert _counted(parts) == (len(flood) // mesh_wire.BLOCK if counted else 0)


@pytest.mark.parametrize(
    ("triangles", "counted"),
    [
        ([{}], True),
        ([{"vertex_indices": ["a", -1, 2.5], "x": 0}], True),
        ([{"x": 1}], True),
        ([{"vertex_indices": [0, 1]}, {"vertex_indices": ["a"]}, {"vertex_indices": []}], True),
        ([{"vertex_indices": [0, 1, 2, 3]}, {"vertex_indices": "012"}, {"vertex_indices": None}], True),
        ([[0, 1, 2], "a", None, 1], True),
        ([{"vertex_indices": [0, 1, 2.0**60]}], False),  # a whole float past 2^53: pydantic's
    ],
    ids=["empty", "bad indices and a key", "another key", "fewer", "more, not a list", "not objects", "big"],
)
def test_a_triangle_flood_counted_from_the_bytes_is_decided_in_the_pass(
    triangles: list[Any], counted: bool
) -> None:
    flood = (triangles * LIMITS.max_mesh_triangles)[: LIMITS.max_mesh_triangles]
    raw = tmw.wire_bytes(plan({**tmw.MESH, "triangles": flood}))
    assert check(raw, max_unproven=1) == ("fast" if counted else "not split")
    parts = mesh_json.split(raw, LIMITS.max_mesh_vertices, LIMITS.max_mesh_triangles, 1)
    assert _counted(parts) == (len(flood) // mesh_wire.BLOCK if counted else 0)


#: Values and keys of the forms ``_count_vertex`` / ``_count_triangle`` count, then others
_NON_FINITE = [float("nan"), float("inf"), -float("inf")]
_NESTED: list[Any] = [[], {}, [1.0], {"a": [None, "b", {}]}]
_VERTEX_VALUES: list[Any] = [0.5, -3, 2e6, -1e6, 1e6, 1e300, "0.1", True, False, None, *_NON_FINITE, *_NESTED]
_VERTEX_VALUES += [10**30, "\\", "\u00e9t\u00e9", "\U0001f600"]
_VERTEX_VALUES_NOT_COUNTED: list[Any] = ["\ud800", ["\udc00"], {"k" * 70: 1}]
_VERTEX_KEYS = ["x", "y", "z", "x", "y", "z", "w", "xx", "", "vertex_indices", "\u00e9", "\U0001f600"]
_INDEX_VALUES: list[Any] = [0, 7, -1, 1.0, 1.5, -0.0, -3.0, 1e3, "2", True, None, 2**63]
_INDEX_VALUES += [*_NON_FINITE, *_NESTED, 10**30, ["\\"]]
_INDEX_VALUES_NOT_COUNTED: list[Any] = [2.0**60, ["\ud800"]]


def _random_item(rng: random.Random, faces: bool, plain: bool) -> Any:
    """An item from a grammar of the forms the pass counts (``plain``) or of those and the ones it does
    not (nested values, escaped keys, NaN, indices of other shapes), mostly objects."""
    roll = rng.random()
    if roll < 0.1:
        return rng.choice([1, "a", None, True, [0, 1, 2]] if plain else [[10**30], 1e400])
    if faces:
        values = _INDEX_VALUES if plain else _INDEX_VALUES + _INDEX_VALUES_NOT_COUNTED
        item: dict[str, Any] = {}
        if roll < 0.85:
            length = rng.choice([3, 3, 3, 0, 1, 2, 4, 7])
            item["vertex_indices"] = [rng.choice(values) for _ in range(length)]
            if rng.random() < 0.05:
                item["vertex_indices"] = rng.choice(values)
        for _ in range(rng.choice([0, 0, 1, 2])):
            item[rng.choice(["x", "w", "vertex_index"] if plain else ["x", "\\u0076"])] = rng.choice(values)
        return item
    values = _VERTEX_VALUES if plain else _VERTEX_VALUES + _VERTEX_VALUES_NOT_COUNTED
    return {rng.choice(_VERTEX_KEYS): rng.choice(values) for _ in range(rng.randint(0, 5))}


def _with_repeats(raw: bytes, rng: random.Random) -> bytes:
    r"""``raw`` with a few members written twice (the parser keeps the last: a form never counted) and
    some keys and strings written with escapes (``\u0078`` is ``x``; ``\u00e9`` is not ASCII: not
    counted)."""
    for _ in range(rng.randint(0, 2)):
        raw = raw.replace(b'{"x":0.5', b'{"x":"a","x":0.5', 1)
    for old, new in [
        (b'"x":', b'"\\u0078":'),
        (b'"y":', b'"\\u0079":'),
        (b'"w":', b'"\\u0077":'),
        (b'"vertex_indices":', b'"vertex_\\u0069ndices":'),
        (b'"0.1"', b'"0\\"1"'),
        (b'"xx":', b'"\\u00e9":'),
    ]:
        if rng.random() < 0.3:
            raw = raw.replace(old, new, rng.choice([1, 50, -1]))
    return raw


def test_random_floods_get_the_exact_verdict_counted_or_not() -> None:
    """Floods of random items, mixed with valid ones in random proportions and places, over both lists:
    the same verdict, issues and count as the exact path, whether the pass counted them or not."""
    rng = random.Random(20261218)
    outcomes = set()
    counted = 0
    for trial in range(60):
        faces = trial % 2 == 1
        n = tmw.N_TRIANGLES if faces else tmw.N_VERTICES
        valid = tmw.TRIANGLES if faces else tmw.VERTICES
        bad_share = rng.choice([0.002, 0.05, 0.5, 1.0])
        plain = rng.random() < 0.6
        items = [_random_item(rng, faces, plain) if rng.random() < bad_share else valid[i] for i in range(n)]
        mesh = {**tmw.MESH, ("triangles" if faces else "vertices"): items}
        raw = _with_repeats(tmw.wire_bytes(plan(mesh)), rng)
        max_unproven = rng.choice([1, 2, 8])
        outcomes.add(check(raw, max_unproven=max_unproven))
        parts = mesh_json.split(raw, LIMITS.max_mesh_vertices, LIMITS.max_mesh_triangles, max_unproven)
        counted += _counted(parts)
    assert "fast" in outcomes and counted > 0


_TOKENS = [b"[", b"]", b"{", b"}", b",", b":", b'"a"', b'"x"', b'"\\n"', b"1", b"-0.5e3", b"01", b"1.", b"-"]
_TOKENS += [b"true", b"nul", b"NaN", b"-Infinity", b"Inf", b" ", b"\n", b'"', b"\xff", b"00", b"1e"]
_TOKENS += [b'"\\u0078"', b'"\\u00e9"', b'"\\ud800"', b'"\\u12"', b'"a\\"b"', b'"\\q"', b'"\x01"']
_TOKENS += [b'"\xc3\xa9"', b'"\xc3"', b'"\xed\xa0\x80"', b'"\xf0\x9f\x98\x80"', b'"\\ud83d\\ude00"']
_TOKENS += [b'"\\ude00"', b'"\xe0\x80\x80"']


def test_what_the_pass_counts_is_valid_json_where_it_says() -> None:
    """Counted blocks are never parsed, so ``_scalar`` (a value never valid where it stands, nested or
    not) must accept only JSON the parser takes, ending where it ends: random token strings, kept
    where it accepts them, are JSON up to the end it gives (the caller checks what follows)."""
    rng = random.Random(7)
    accepted = 0
    keys = np.zeros((mesh_json._MAX_EXTRA_KEYS + 1, mesh_json._KEY_BYTES + 1), dtype=np.int64)
    for _ in range(20_000):
        text = b"".join(rng.choice(_TOKENS) for _ in range(rng.randint(1, 12)))
        text = rng.choice([b"[", b"{", b""]) + text
        buf = np.frombuffer(text + b",", dtype=np.uint8).copy()
        end, kind, _, _ = mesh_json._scalar(buf, 0, mesh_json.POWERS, keys)
        if kind == mesh_json._NOT_PLAIN:
            assert end < 0
            continue
        accepted += 1
        # raises if it is not JSON; a value that opens a container and is valid JSON ends where it closes
        pydantic_core.from_json(text[:end])
    assert accepted > 1000


def _many_small_meshes(last_bad: bool) -> bytes:
    """256 meshes of 234 vertices and 78 triangles: the bounds of all meshes together, in short lists."""
    rng = random.Random(4)
    vertices = [{"x": rng.random(), "y": rng.random(), "z": rng.random()} for _ in range(234)]
    triangles = [{"vertex_indices": [i, i + 1, i + 2]} for i in range(78)]
    mesh = {"type": "mesh", "pose": POSE, "vertices": vertices, "triangles": triangles}
    meshes = [mesh] * 256
    if last_bad:
        meshes[-1] = {**meshes[-1], "triangles": [*triangles[:-1], {"vertex_indices": [0, 1, -1]}]}
    return tmw.wire_bytes(plan(*meshes))


@pytest.mark.parametrize("last_bad", [False, True], ids=["valid", "last index bad"])
def test_many_short_mesh_lists_are_read_in_the_pass(last_bad: bool) -> None:
    raw = _many_small_meshes(last_bad)
    assert check(raw, max_unproven=1) == "fast"
    parts = mesh_json.split(raw, LIMITS.max_mesh_vertices, LIMITS.max_mesh_triangles, 1)
    assert parts is not None and len(parts.drafts) == 512 and len(parts.skeleton) < 100_000
    extra = LIMITS.max_mesh_vertices - 256 * 234 + 1  # one vertex past the bound of all meshes
    over = raw.replace(b'"vertices":[', b'"vertices":[' + b'{"x":0,"y":0,"z":0},' * extra, 1)
    assert check(over, max_unproven=1) == "not split"  # the exact path gives the 413


def test_a_vetting_process_decodes_from_the_split() -> None:
    """A body whose skeleton is too large to decode in the service (256 meshes: ~5,000 values) goes to
    a vetting process with its split, which decodes it as the exact path does."""
    vetter = BodyVetter(workers=1, queue=1, inline_bytes=262_144, retry_after=1.0)
    try:
        for last_bad in (False, True):
            raw = _many_small_meshes(last_bad)
            fast, parts = vetter.decode_meshes(PlanRequest, raw, LIMITS, dof=7)
            assert fast is None and parts is not None  # for a process
            reference = _outcome(lambda raw=raw: wire.decode_request(PlanRequest, raw, LIMITS, dof=7))
            assert _outcome(lambda raw=raw: vetter.decode(PlanRequest, raw, LIMITS, dof=7)) == reference
            lean_raw, lean = parts.lean(raw)  # what the process gets
            assert len(lean_raw) < 10_000 and lean.members == raw.count(b":")  # (4.9 MB sent before)
            verdict = vetting._vet(PlanRequest, lean_raw, LIMITS, 7, lean)  # what the process runs
            assert verdict is not None
            if not isinstance(verdict, PlanRequest):
                verdict = _outcome(lambda v=verdict: _raise(v))
            assert verdict == reference
        # a split the process declines (a list not under a mesh): the service sends the whole body
        raw = _many_small_meshes(False)[:-1] + b',"vertices":' + json.dumps(tmw.VERTICES[:20]).encode() + b"}"
        fast, parts = vetter.decode_meshes(PlanRequest, raw, LIMITS, dof=7)
        assert fast is None and parts is not None
        lean_raw, lean = parts.lean(raw)
        assert vetting._vet(PlanRequest, lean_raw, LIMITS, 7, lean) is None  # declined
        reference = _outcome(lambda: wire.decode_request(PlanRequest, raw, LIMITS, dof=7))
        assert reference[0] is _RequestValidationFailedError  # (the unknown key)
        assert _outcome(lambda: vetter.decode(PlanRequest, raw, LIMITS, dof=7)) == reference
        in_loop = _outcome(lambda: asyncio.run(vetter.decode_async(PlanRequest, raw, LIMITS, dof=7)))
        assert in_loop == reference
    finally:
        vetter.shutdown()


def _raise(refusal: Any) -> Any:
    raise vetting._rebuild(refusal)


def test_the_event_loop_way_reads_a_small_body_of_many_mesh_values_in_the_pass() -> None:
    """``decode_async`` of a body within ``inline_bytes`` but of many values (60,000 empty vertices:
    252 kB, 180,000 issues) reads its mesh lists in the pass too, as ``decode`` does: no worker."""
    raw = tmw.wire_bytes(plan({**tmw.MESH, "vertices": [{}] * LIMITS.max_mesh_vertices}))
    assert len(raw) <= 262_144
    vetter = BodyVetter(workers=1, queue=1, inline_bytes=262_144, retry_after=1.0)
    try:
        with pytest.raises(GmmGraspError) as info:
            asyncio.run(vetter.decode_async(PlanRequest, raw, LIMITS, dof=7))
        assert getattr(info.value, "total", None) == 3 * LIMITS.max_mesh_vertices
        assert vetter._executor is None
    finally:
        vetter.shutdown()
