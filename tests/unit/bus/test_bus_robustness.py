"""Hostile Zenoh input (issue #13): floods and huge mesh indices."""

from __future__ import annotations

import json
import time

import zenoh

from gmmgrasp.bus import keys

POSE = {"position": {"x": 0.4, "y": 0.0, "z": 0.3}, "orientation": {"x": 0, "y": 0, "z": 0, "w": 1}}
TEMPLATE = {"object_pose": POSE, "object": {"type": "cylinder", "radius": 0.03, "height": 0.1}}
FAST = 2.0  # [s] generous for a loaded machine; before the fix a flood held the callback 25 s


def _problem(session: zenoh.Session, op: str, payload: bytes) -> tuple[float, dict[str, object]]:
    t0 = time.perf_counter()
    replies = list(session.get(keys.operation("panda", op), payload=payload, timeout=60.0))
    elapsed = time.perf_counter() - t0
    assert len(replies) == 1 and replies[0].err is not None
    return elapsed, json.loads(replies[0].err.payload.to_bytes())


def test_floods_are_refused_fast_with_a_capped_error_list(peer: zenoh.Session) -> None:
    elapsed, problem = _problem(peer, "reachability", json.dumps({"poses": [1] * 1_000_000}).encode())
    assert elapsed < FAST and problem["status"] == 413 and problem["bound"] == "max_poses_per_request"
    elapsed, problem = _problem(peer, "reachability", json.dumps({"poses": [1] * 10_000}).encode())
    assert elapsed < FAST and problem["status"] == 422
    assert len(problem["errors"]) == 20 and problem["errors_total"] == 10_000  # type: ignore[arg-type]
    elapsed, problem = _problem(peer, "plan", json.dumps({**TEMPLATE, "obstacles": [1] * 1_000_000}).encode())
    assert elapsed < FAST and problem["status"] == 413 and problem["bound"] == "max_obstacles"
    keys_flood = ",".join(f'"k{i}":1' for i in range(200_000))
    elapsed, problem = _problem(peer, "ik", ('{"pose": {' + keys_flood + "}}").encode())
    assert elapsed < FAST and problem["status"] == 422


def test_a_vertex_index_past_int64_is_422(peer: zenoh.Session) -> None:
    mesh = {
        "type": "mesh",
        "pose": POSE,
        "vertices": [{"x": 0.0, "y": 0.0, "z": 0.0}, {"x": 0.1, "y": 0.0, "z": 0.0}, {"x": 0.0, "y": 0.1, "z": 0.0}],  # noqa: E501
        "triangles": [{"vertex_indices": [0, 1, 2**63]}],
    }
    for body, pointer in [
        ({**TEMPLATE, "sampler": "uniform", "obstacles": [mesh]}, "/obstacles/0/triangles/0/vertex_indices"),
        ({**TEMPLATE, "sampler": "uniform", "target": mesh}, "/target/triangles/0/vertex_indices"),
    ]:
        _, problem = _problem(peer, "plan", json.dumps(body).encode())
        assert problem["status"] == 422 and problem["field"] == pointer, problem
