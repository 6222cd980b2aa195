"""The Zenoh queryable's fast way through small reachability requests (``bus.fastpath``) against the
general decoding: the same numbers where it takes a body, ``None`` where the general way must answer,
and through the bus (no session) the same reply bytes, problem bodies and metric counts either way."""

from __future__ import annotations

import dataclasses
import json
import math
import time
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from gmmgrasp import operations
from gmmgrasp.boundary import metrics
from gmmgrasp.boundary.catalog import INLINE_POSES
from gmmgrasp.bus.fastpath import MAX_BYTES, MAX_POSES, small_reachability_rows
from gmmgrasp.bus.service import BusOperation, FastWay, ZenohBus, _Reply, default_operations
from gmmgrasp.conversions import SCALAR_POSES
from gmmgrasp.errors import GmmGraspError
from gmmgrasp.pools import WorkPools
from gmmgrasp.registry import LoadedRobot, Registry, load_registry
from gmmgrasp.schemas import Problem, ReachabilityRequest, ReachabilityResponse
from gmmgrasp.settings import Limits, Settings
from gmmgrasp.tables import ReachabilityQuery
from gmmgrasp.wire import decode_request

SHIPPED = Path(__file__).resolve().parents[3] / "tables"
LIMITS = Limits()
KEY = "gmmgrasp/v1/panda/reachability"


def _general(raw: bytes, limits: Limits = LIMITS) -> ReachabilityRequest | Exception:
    try:
        return decode_request(ReachabilityRequest, raw, limits, dof=7)
    except Exception as exc:  # the general way's refusal, to compare with the fast way's None
        return exc


def _pose(rng: np.random.Generator) -> dict[str, Any]:
    """A random pose whose numbers are of every kind the wire takes: floats of any magnitude within
    the bounds, the bounds themselves, integers, signed zeros, subnormals."""

    def number() -> float | int:
        kind = rng.integers(8)
        if kind == 0:
            return int(rng.integers(-1000, 1000))
        if kind == 1:
            return float(rng.choice([0.0, -0.0, 1e6, -1e6, 5e-324, -5e-324, 1e-300]))
        if kind == 2:
            return int(rng.choice([0, 1, -1, 1_000_000, -1_000_000]))
        return float(rng.uniform(-1.0, 1.0) * 10.0 ** rng.integers(-8, 7))  # within +-1e6

    return {
        "position": {k: number() for k in "xyz"},
        "orientation": {k: number() for k in "xyzw"},
    }


def _bodies(seed: int, count: int) -> list[bytes]:
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(count):
        n = int(rng.integers(1, MAX_POSES + 1))
        out.append(json.dumps({"poses": [_pose(rng) for _ in range(n)]}).encode())
    return out


def _same_request(fast: list[list[float]], general: ReachabilityRequest) -> None:
    """The fast way's rows are the numbers ``wire_poses_to_matrices`` reads from the general request."""
    rows = [
        [*(p["position"][k] for k in "xyz"), *(p["orientation"][k] for k in "xyzw")]  # type: ignore[literal-required]  # k is one of the TypedDict's keys
        for p in general.poses
    ]
    assert len(fast) == len(rows)
    for a, b in zip(fast, rows, strict=True):
        for v, w in zip(a, b, strict=True):  # same type and bits (-0.0 is not 0.0 here)
            assert type(v) is type(w) is float and math.copysign(1.0, v) == math.copysign(1.0, w)
            assert v == w


def test_the_fast_way_stays_under_the_inline_and_scalar_bounds() -> None:
    assert MAX_POSES <= INLINE_POSES and MAX_POSES <= SCALAR_POSES


def test_random_bodies_decode_as_the_general_way() -> None:
    for raw in _bodies(16, 400):
        fast = small_reachability_rows(raw, LIMITS)
        general = _general(raw)
        assert fast is not None, raw
        assert isinstance(general, ReachabilityRequest), (raw, general)
        _same_request(fast, general)


VALID = {"position": {"x": 0.4, "y": 0.0, "z": 0.3}, "orientation": {"x": 1.0, "y": 0.0, "z": 0.0, "w": 0.0}}
GO_GENERAL: dict[str, bytes] = {
    "invalid JSON": b'{"poses": [',
    "not an object": b"[]",
    "another key": json.dumps({"poses": [VALID], "extra": 1}).encode(),
    "no poses": b"{}",
    "empty poses": b'{"poses": []}',
    "poses not a list": b'{"poses": {}}',
    "a pose not an object": b'{"poses": [1]}',
    "a pose with a third key": json.dumps({"poses": [{**VALID, "frame": "base"}]}).encode(),
    "a missing coordinate": json.dumps({"poses": [{**VALID, "position": {"x": 0.4, "y": 0.0}}]}).encode(),
    "an extra coordinate": json.dumps(
        {"poses": [{**VALID, "orientation": {"x": 1.0, "y": 0.0, "z": 0.0, "w": 0.0, "v": 0.0}}]}
    ).encode(),
    "a string": json.dumps({"poses": [{**VALID, "position": {"x": "0.4", "y": 0.0, "z": 0.3}}]}).encode(),
    "a boolean": json.dumps({"poses": [{**VALID, "position": {"x": True, "y": 0.0, "z": 0.3}}]}).encode(),
    "a null": json.dumps({"poses": [{**VALID, "position": {"x": None, "y": 0.0, "z": 0.3}}]}).encode(),
    "NaN": b'{"poses": [{"position": {"x": NaN, "y": 0.0, "z": 0.3}, '
    b'"orientation": {"x": 1.0, "y": 0.0, "z": 0.0, "w": 0.0}}]}',
    "Infinity": b'{"poses": [{"position": {"x": Infinity, "y": 0.0, "z": 0.3}, '
    b'"orientation": {"x": 1.0, "y": 0.0, "z": 0.0, "w": 0.0}}]}',
    "over the bound": json.dumps({"poses": [{**VALID, "position": {"x": 1e6 + 1, "y": 0, "z": 0}}]}).encode(),
    "a large integer": json.dumps(
        {"poses": [{**VALID, "position": {"x": 10**400, "y": 0, "z": 0}}]}
    ).encode(),
    "more poses than the fast way takes": json.dumps({"poses": [VALID] * (MAX_POSES + 1)}).encode(),
    "a long body": json.dumps({"poses": [VALID]}).encode() + b" " * MAX_BYTES,
}


@pytest.mark.parametrize("case", list(GO_GENERAL))
def test_anything_else_goes_the_general_way(case: str) -> None:
    raw = GO_GENERAL[case]
    assert small_reachability_rows(raw, LIMITS) is None


def test_limits_below_the_fast_ways_own_bounds_go_the_general_way() -> None:
    raw = json.dumps({"poses": [VALID] * 3}).encode()
    assert small_reachability_rows(raw, LIMITS) is not None
    few = Limits(max_poses_per_request=2)
    assert small_reachability_rows(raw, few) is None
    assert isinstance(_general(raw, few), GmmGraspError)  # the 413 comes from the general way
    padded = raw + b" " * (1024 - len(raw) + 1)  # the smallest body bound is 1024 bytes
    small = Limits(max_body_bytes=1024)
    assert small_reachability_rows(padded, LIMITS) is not None
    assert small_reachability_rows(padded, small) is None
    assert isinstance(_general(padded, small), GmmGraspError)


def test_mutated_bodies_never_take_what_the_general_way_refuses() -> None:
    """Random byte edits of valid bodies: where the fast way takes one, the general way decodes it
    to the same request."""
    rng = np.random.default_rng(1616)
    alphabet = b'{}[]:,"-.0123456789eE xyzw'
    taken = 0
    for raw in _bodies(17, 300):
        for _ in range(6):
            edit = bytearray(raw)
            for _ in range(int(rng.integers(1, 4))):
                edit[int(rng.integers(len(edit)))] = alphabet[int(rng.integers(len(alphabet)))]
            fast = small_reachability_rows(bytes(edit), LIMITS)
            if fast is not None:
                taken += 1
                general = _general(bytes(edit))
                assert isinstance(general, ReachabilityRequest), (bytes(edit), general)
                _same_request(fast, general)
    assert taken > 100  # some edits keep a valid body (a digit for a digit)


# ----------------------------------------------------------------------------------- through the bus


@pytest.fixture(scope="module")
def panda() -> LoadedRobot:
    return load_registry(SHIPPED, ["panda"]).get("panda")


class _Kept(_Reply):
    """The answer or problem a query would get, kept instead of sent."""

    def __init__(self, bus: ZenohBus) -> None:
        super().__init__(bus, None, None, KEY)
        self.answers: list[tuple[str, bytes]] = []

    def ok(self, body: bytes) -> None:
        self.answers.append(("ok", body))

    def err(self, problem: Problem) -> None:
        self.answers.append(("err", problem.model_dump_json(exclude_none=True).encode()))


def _counts() -> dict[tuple[str, ...], float]:
    out: dict[tuple[str, ...], float] = {}
    for family in (metrics.ZENOH_REQUESTS, metrics.POSES_QUERIED, metrics.ZENOH_LATENCY):
        for metric in family.collect():
            for s in metric.samples:
                if s.name.endswith(("_total", "_count")):
                    out[(s.name, *sorted(s.labels.values()))] = s.value
    return out


def _served(bus: ZenohBus, loaded: LoadedRobot, bodies: list[bytes]) -> tuple[list[Any], dict[Any, float]]:
    """Each body through ``bus``'s query dispatch: the answers, and the metric counts it added."""
    before = _counts()
    reply = _Kept(bus)
    for raw in bodies:
        bus._dispatch(loaded, "reachability", raw, reply, "query")
    deadline = time.monotonic() + 60.0  # a body sent to a worker is answered from the compute pool
    while len(reply.answers) < len(bodies) and time.monotonic() < deadline:
        time.sleep(0.01)
    after = _counts()
    return reply.answers, {k: v - before.get(k, 0.0) for k, v in after.items() if v != before.get(k, 0.0)}


def test_the_bus_answers_the_same_bytes_either_way(panda: LoadedRobot) -> None:
    settings = Settings(robots=["panda"], zenoh_enabled=False)
    pools = WorkPools(settings.pools)
    registry = Registry({"panda": panda})
    ops = default_operations()
    fast_way = ops["reachability"].fast
    assert fast_way is not None and fast_way.decode is small_reachability_rows
    general_ops: dict[str, BusOperation] = {k: dataclasses.replace(v, fast=None) for k, v in ops.items()}
    zero = {**VALID, "orientation": {"x": 0.0, "y": 0.0, "z": 0.0, "w": 0}}
    rng = np.random.default_rng(7)
    reachable = [
        json.dumps(
            {
                "poses": [
                    {
                        "position": dict(
                            zip("xyz", rng.uniform([0.2, -0.4, 0.0], [0.7, 0.4, 0.8]).tolist(), strict=True)
                        ),
                        "orientation": dict(zip("xyzw", rng.normal(size=4).tolist(), strict=True)),
                    }
                    for _ in range(int(rng.integers(1, MAX_POSES + 1)))
                ]
            }
        ).encode()
        for _ in range(60)
    ]
    bodies = [
        *reachable,
        *_bodies(18, 40),  # far out of the grid as well
        json.dumps({"poses": [VALID, zero]}).encode(),  # taken by the fast way, refused by the operation
        *GO_GENERAL.values(),
    ]
    try:
        fast_bus, general_bus = (
            ZenohBus(settings, registry, pools),
            ZenohBus(settings, registry, pools, general_ops),
        )
        fast_answers, fast_counts = _served(fast_bus, panda, bodies)
        general_answers, general_counts = _served(general_bus, panda, bodies)
    finally:
        pools.shutdown()
    assert fast_answers == general_answers
    assert fast_counts == general_counts
    assert sum(kind == "ok" for kind, _ in fast_answers) >= 100
    assert b"zero quaternion" in fast_answers[100][1]


@pytest.mark.parametrize(
    "pools",
    [{"decode_inline_bytes": 0}, {"decode_inline_values": 15}],  # one pose: 16 "," and ":" bytes
    ids=["bytes", "values"],
)
def test_a_body_the_settings_send_to_a_vetting_process_is_not_decoded_fast(
    panda: LoadedRobot, pools: dict[str, int]
) -> None:
    """A body the settings send to a vetting process goes there, small ones too."""
    settings = Settings(robots=["panda"], zenoh_enabled=False, pools=pools)
    work_pools = WorkPools(settings.pools)
    calls: list[bytes] = []

    def counted(raw: bytes, limits: Limits) -> list[list[float]] | None:
        calls.append(raw)
        return small_reachability_rows(raw, limits)

    ops = default_operations()
    fast_way = ops["reachability"].fast
    assert fast_way is not None
    ops["reachability"] = dataclasses.replace(ops["reachability"], fast=FastWay(counted, fast_way.run))
    raw = json.dumps({"poses": [VALID]}).encode()
    try:
        answers, _ = _served(ZenohBus(settings, Registry({"panda": panda}), work_pools, ops), panda, [raw])
        assert calls == [] and answers[0][0] == "ok"
        inline = Settings(robots=["panda"], zenoh_enabled=False)
        inline_pools = WorkPools(inline.pools)
        try:
            again, _ = _served(ZenohBus(inline, Registry({"panda": panda}), inline_pools, ops), panda, [raw])
        finally:
            inline_pools.shutdown()
        assert calls == [raw] and again == answers
    finally:
        work_pools.shutdown()


def test_the_answers_json_is_the_models() -> None:
    """``operations.reachability_json`` against ``model_dump_json`` of the answer model, on numbers
    of every size a float takes (the serializer's formatting of each), in batches of 1 to 16."""
    # a field added to the answer model must be added to reachability_json too
    assert list(ReachabilityResponse.model_fields) == [
        "robot",
        "probability",
        "density",
        "in_workspace",
        "voxel",
    ]
    rng = np.random.default_rng(2026)
    values = np.concatenate(
        [
            rng.uniform(0.0, 1.0, 2000),
            10.0 ** rng.uniform(-320.0, 308.0, 2000),
            [0.0, -0.0, 1.0, 5e-324, 1e-7, 1e-5, 0.1, 1e15, 1e16, 1.7976931348623157e308],
        ]
    )
    start = 0
    while start < values.size:
        n = int(rng.integers(1, MAX_POSES + 1))
        p, d = values[start : start + n], rng.permutation(values)[:n]
        result = ReachabilityQuery(p, d, rng.random(p.size) < 0.5, rng.integers(-1, 10**6, p.size))
        model = ReachabilityResponse.model_construct(
            robot="panda",
            probability=result.probability.tolist(),
            density=result.density.tolist(),
            in_workspace=result.in_workspace.tolist(),
            voxel=result.voxel.tolist(),
        )
        assert operations.reachability_json("panda", result) == model.model_dump_json().encode()
        start += n
