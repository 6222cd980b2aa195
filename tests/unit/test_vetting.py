"""Large bodies vetted in a worker process (vetting.py): same answers as decoding here, and a refused
body is never parsed by this process."""

from __future__ import annotations

import asyncio
import json
import os
import signal
from collections.abc import Iterator
from typing import Any

import pytest
from pydantic import BaseModel

from gmmgrasp import vetting, wire
from gmmgrasp.errors import GmmGraspError, ServiceBusyError
from gmmgrasp.schemas import IKRequest, PlanRequest, ReachabilityRequest
from gmmgrasp.settings import Limits, Pools
from gmmgrasp.vetting import BodyVetter
from gmmgrasp.wire import decode_request

POSE = {"position": {"x": 0.4, "y": 0.0, "z": 0.3}, "orientation": {"x": 0, "y": 0, "z": 0, "w": 1}}
TEMPLATE = {"object_pose": POSE, "object": {"type": "cylinder", "radius": 0.03, "height": 0.1}}
LIMITS = Limits()


def _body(obj: Any) -> bytes:
    return json.dumps(obj, separators=(",", ":")).encode()


#: Bodies over the inline size or value count that ``decode_request`` refuses, one per kind of refusal.
#: The first two are refused in this process before any parse (``wire.check_values``), the rest by the
#: worker.
REFUSED: dict[str, tuple[type[BaseModel], bytes]] = {
    "max_json_values (413)": (ReachabilityRequest, _body({"poses": [1] * 1_000_000})),
    "an array too long (413)": (PlanRequest, _body({**TEMPLATE, "obstacles": [1] * 300_000})),
    "a list bound (413)": (PlanRequest, _body({**TEMPLATE, "obstacles": [1] * 1000, "pad": [0] * 1500})),
    "validation issues (422)": (ReachabilityRequest, _body({"poses": [1] * 10_000})),
    "a joint vector (422)": (IKRequest, _body({"pose": POSE, "seed": [0.0] * 50, "pad": "x" * 40_000})),
    "not JSON (422)": (ReachabilityRequest, b'{"poses": [' + b"1," * 5_000),
}


@pytest.fixture(scope="module")
def vetter() -> Iterator[BodyVetter]:
    v = BodyVetter(workers=1, queue=4, inline_bytes=16_384, retry_after=1.0)
    v.warm().join(timeout=60)  # type: ignore[union-attr]  # warm() returns None only without workers; these tests have workers
    yield v
    v.shutdown()


def _refusal(fn: Any) -> GmmGraspError:
    with pytest.raises(GmmGraspError) as info:
        fn()
    return info.value


@pytest.mark.parametrize("case", sorted(REFUSED))
def test_a_refused_body_gets_the_error_decoding_here_gives(vetter: BodyVetter, case: str) -> None:
    model, raw = REFUSED[case]
    assert vetter.needs_worker(raw)
    here = _refusal(lambda: decode_request(model, raw, LIMITS, dof=7))
    vetted = _refusal(lambda: vetter.decode(model, raw, LIMITS, dof=7))
    assert type(vetted) is type(here)
    assert str(vetted) == str(here)
    assert vars(vetted) == vars(here)  # bound, limit, got; field; the issues and their count


def test_a_refused_body_is_not_parsed_by_this_process(
    vetter: BodyVetter, monkeypatch: pytest.MonkeyPatch
) -> None:
    calls: list[int] = []

    def counting(*args: Any, **kwargs: Any) -> Any:
        calls.append(len(args[1]))
        return decode_request(*args, **kwargs)

    monkeypatch.setattr(vetting, "decode_request", counting)  # this process only: the worker is forked
    model, raw = REFUSED["a list bound (413)"]
    _refusal(lambda: vetter.decode(model, raw, LIMITS, dof=7))
    assert calls == []
    small = _body({"poses": [POSE]})
    assert len(vetter.decode(ReachabilityRequest, small, LIMITS).poses) == 1
    assert calls == [len(small)]  # a small body: decoded here, no worker


def test_a_body_the_scans_refuse_never_reaches_a_worker(
    vetter: BodyVetter, monkeypatch: pytest.MonkeyPatch
) -> None:
    def no_worker(*_args: Any) -> None:
        raise AssertionError("sent to a worker")

    monkeypatch.setattr(vetter, "submit", no_worker)
    for case, bound in (
        ("max_json_values (413)", "max_json_values"),
        ("an array too long (413)", "max_obstacles"),
    ):
        model, raw = REFUSED[case]
        with pytest.raises(GmmGraspError) as info:
            vetter.decode(model, raw, LIMITS, dof=7)
        assert getattr(info.value, "bound", None) == bound


def test_an_accepted_body_decodes_as_here(vetter: BodyVetter) -> None:
    raw = _body({"poses": [POSE] * 400})
    assert vetter.needs_worker(raw)
    assert vetter.decode(ReachabilityRequest, raw, LIMITS) == decode_request(ReachabilityRequest, raw, LIMITS)


def test_an_accepted_body_is_decoded_once_in_the_worker(
    vetter: BodyVetter, monkeypatch: pytest.MonkeyPatch
) -> None:
    """The worker hands the decoded model back: this process does not decode the body again."""

    def counting(*args: Any, **kwargs: Any) -> Any:
        raise AssertionError("decoded in the service process")

    raw = _body({"poses": [POSE] * 400})
    expected = decode_request(ReachabilityRequest, raw, LIMITS)
    monkeypatch.setattr(vetting, "decode_request", counting)  # this process only: the worker is forked
    assert vetter.decode(ReachabilityRequest, raw, LIMITS) == expected
    assert asyncio.run(vetter.decode_async(ReachabilityRequest, raw, LIMITS)) == expected


def test_the_default_settings_keep_small_requests_inline_and_floods_out() -> None:
    """100 poses (~1,600 values; 21 kB with indentation) never wait for a worker; 16 kB of empty mesh
    vertices (33,000 validation issues) always do."""
    defaults = Pools()
    v = BodyVetter(
        workers=1,
        queue=1,
        inline_bytes=defaults.decode_inline_bytes,
        retry_after=1.0,
        inline_values=defaults.decode_inline_values,
    )
    poses = json.dumps({"poses": [POSE] * 100}, indent=4).encode()
    assert len(poses) > 16_384 and not v.needs_worker(poses)
    vertices = _body({**TEMPLATE, "obstacles": [{"type": "mesh", "pose": POSE, "vertices": [{}] * 5000}]})
    assert len(vertices) < 16_384 and v.needs_worker(vertices)
    assert v._executor is None  # needs_worker starts nothing


def test_the_event_loop_path_gives_the_same_answers(vetter: BodyVetter) -> None:
    model, raw = REFUSED["validation issues (422)"]
    here = _refusal(lambda: decode_request(model, raw, LIMITS, dof=7))
    vetted = _refusal(lambda: asyncio.run(vetter.decode_async(model, raw, LIMITS, dof=7)))
    assert vars(vetted) == vars(here)
    ok = _body({"poses": [POSE] * 400})
    got = asyncio.run(vetter.decode_async(ReachabilityRequest, ok, LIMITS))
    assert got == decode_request(ReachabilityRequest, ok, LIMITS)


def test_a_full_vetter_is_busy() -> None:
    v = BodyVetter(workers=1, queue=0, inline_bytes=0, retry_after=2.0)
    try:
        model, raw = REFUSED["validation issues (422)"]  # 10-20 ms in the worker: still in flight below
        first = v.submit(model, raw, LIMITS, 7)
        with pytest.raises(ServiceBusyError) as info:
            v.submit(model, raw, LIMITS, 7)
        assert info.value.retry_after == 2.0 and info.value.pool == "bodies"
        assert first is not None
        assert isinstance(first.result(timeout=60), tuple)  # refused, and its slot is free again:
        second = v.submit(model, raw, LIMITS, 7)
        assert second is not None and isinstance(second.result(timeout=60), tuple)
    finally:
        v.shutdown()


def test_a_killed_worker_is_replaced_and_its_body_decoded_here() -> None:
    v = BodyVetter(workers=1, queue=2, inline_bytes=0, retry_after=1.0)
    try:
        v.warm().join(timeout=60)  # type: ignore[union-attr]  # warm() returns None only without workers; these tests have workers
        executor = v._executor
        assert executor is not None
        (pid,) = executor._processes  # the worker process of the pool
        assert pid != os.getpid()
        os.kill(pid, signal.SIGKILL)
        raw = _body({"poses": [POSE] * 3})
        assert len(v.decode(ReachabilityRequest, raw, LIMITS).poses) == 3
        _, refused = REFUSED["a list bound (413)"]
        error = _refusal(lambda: v.decode(PlanRequest, refused, LIMITS, dof=7))
        assert getattr(error, "bound", None) == "max_obstacles"
        assert v._executor is not None and v._executor is not executor  # a new pool served it
    finally:
        v.shutdown()


def test_no_workers_decodes_here() -> None:
    v = BodyVetter(workers=0, queue=0, inline_bytes=0, retry_after=1.0)
    model, raw = REFUSED["a list bound (413)"]
    assert not v.needs_worker(raw)
    assert v.warm() is None
    error = _refusal(lambda: v.decode(model, raw, LIMITS, dof=7))
    assert getattr(error, "bound", None) == "max_obstacles"
    assert v._executor is None


def test_the_value_scan_counts_across_its_chunks() -> None:
    raw = _body({"poses": [1] * (3 * wire.SCAN_CHUNK // 2 + 7)})  # 3 chunks, commas on the seams
    error = _refusal(lambda: wire.check_values(ReachabilityRequest, raw, LIMITS))
    assert getattr(error, "got", None) == raw.count(b",") + raw.count(b":")
    assert getattr(error, "bound", None) == "max_json_values"
    wire.check_values(ReachabilityRequest, _body({"poses": [POSE] * 100}), LIMITS)  # within: no error


def test_a_worker_frees_its_parse_in_its_sweeper_and_elsewhere_at_once(vetter: BodyVetter) -> None:
    """In a worker, the parsed JSON goes to the sweeper thread (freed after the answer); called in a
    process without a sweeper (here), nothing is queued and nothing is kept."""
    model, raw = PlanRequest, _body({**TEMPLATE, "obstacles": [{"type": "box"}] * 300})
    assert not vetting._sweeper.is_alive()
    assert isinstance(vetting._vet(model, raw, LIMITS, 7), tuple)  # a refusal (no box pose)
    assert vetting._litter.empty()
    future = vetter.submit(model, raw, LIMITS, 7)  # a worker, with its sweeper: the same refusal
    assert future is not None and isinstance(future.result(timeout=60), tuple)
    kept: list[Any] = []
    with pytest.raises(GmmGraspError):
        decode_request(model, raw, LIMITS, dof=7, spare=kept.append)
    assert kept and kept[0]["obstacles"][0] == {"type": "box"}
