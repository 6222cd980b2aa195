"""Motion over HTTP in-process: goals of every type, reason codes as 200s, every bound a 413, malformed
bodies 422 naming the field (503 when the plan pool is full: ``test_pools.py``, for every plan-pool
operation)."""

from __future__ import annotations

import json
import time
from collections.abc import Callable, Iterator
from typing import Any

import numpy as np
import pytest
from fastapi.testclient import TestClient

from gmmgrasp.planning import tcp_pose_pinocchio
from gmmgrasp.registry import Registry
from gmmgrasp.robots import load_robot
from gmmgrasp.settings import Limits

URL = "/v1/robots/panda/motion"
IDENTITY = {"x": 0.0, "y": 0.0, "z": 0.0, "w": 1.0}
DOWN = {"x": 1.0, "y": 0.0, "z": 0.0, "w": 0.0}
GOAL_Q = [0.3, 0.2, 0.0, -2.0, 0.0, 2.2, 1.1]
JOINTS = {"type": "joints", "positions": GOAL_Q}
POSE = {"position": {"x": 0.5, "y": 0.1, "z": 0.3}, "orientation": DOWN}
TSR = {
    "T0_w": {"position": {"x": 0.0, "y": 0.0, "z": 0.0}, "orientation": IDENTITY},
    "Tw_e": {"position": {"x": 0.0, "y": 0.0, "z": 0.0}, "orientation": DOWN},
    "Bw": {"x": {"lower": -0.05, "upper": 0.05}, "yaw": {"lower": -3.14, "upper": 3.14}},
}
SPHERE = {"type": "sphere", "pose": {"position": {"x": 2.0, "y": 0.0, "z": 0.0}, "orientation": IDENTITY}}
LIMITS = Limits(
    max_obstacles=3,
    max_tsrs=2,
    max_mesh_triangles=4,
    max_mesh_vertices=6,
    max_plan_time=3.0,
    max_body_bytes=16_384,
)


def _mesh(n_vertices: int, n_triangles: int, index: int = 0) -> dict[str, Any]:
    return {
        "type": "mesh",
        "pose": {"position": {"x": 2.0, "y": 0.0, "z": 0.0}, "orientation": IDENTITY},
        "vertices": [{"x": 0.01 * i, "y": 0.02 * (i % 2), "z": 0.0} for i in range(n_vertices)],
        "triangles": [{"vertex_indices": [index, 1, 2]} for _ in range(n_triangles)],
    }


@pytest.fixture()
def motion_client(
    registry_without_tables: Registry, client_factory: Callable[..., TestClient]
) -> Iterator[TestClient]:
    """Motions need no table: panda served for IK and planning only, with small limits."""
    with client_factory(registry_without_tables, limits=LIMITS) as c:
        yield c


def _points(body: dict[str, Any]) -> tuple[np.ndarray, np.ndarray]:
    points = body["trajectory"]["points"]
    return np.array([p["positions"] for p in points]), np.array([p["time_from_start"] for p in points])


def test_each_goal_type_gives_a_trajectory(motion_client: TestClient) -> None:
    robot = load_robot("panda")
    slow = {"time_budget": 3.0}  # the first calls may load compiled kernels (a fresh clone compiles them)
    r = motion_client.post(URL, json={"goal": JOINTS, "options": slow})
    assert r.status_code == 200 and r.headers["content-type"] == "application/json", r.text
    body = r.json()
    assert body["success"] is True and body["reason"] is None, body["message"]
    assert body["trajectory"]["joint_names"] == list(robot.joint_names)
    q, t = _points(body)
    np.testing.assert_allclose(q[0], robot.home, atol=1e-12)  # default start: home
    np.testing.assert_allclose(q[-1], GOAL_Q, atol=1e-12)
    assert body["goal"] == pytest.approx(GOAL_Q) and np.all(np.diff(t) > 0.0)
    assert set(body["trajectory"]["points"][0]) == {
        "positions",
        "velocities",
        "accelerations",
        "time_from_start",
    }

    start = robot.home.tolist()
    start[0] = -0.5
    pose_goal = {"type": "pose", "pose": POSE, "position_tolerance": 0.002}
    ball = SPHERE | {"radius": 0.1}
    r = motion_client.post(
        URL, json={"start": start, "goal": pose_goal, "obstacles": [ball], "options": slow}
    )
    body = r.json()
    assert r.status_code == 200 and body["success"], r.text
    q, _ = _points(body)
    np.testing.assert_allclose(q[0], start, atol=1e-12)
    T = tcp_pose_pinocchio(robot, q[-1])
    assert np.linalg.norm(T[:3, 3] - [0.5, 0.1, 0.3]) <= 0.002
    assert abs(T[2, 2] + 1.0) < 1e-3  # TCP z points down
    st = body["statistics"]
    assert st["ik_calls"] >= 1 and st["goals"] >= 1 and st["padding"] == 0.01

    tsr_goal = {"type": "tsrs", "object_pose": POSE | {"orientation": IDENTITY}, "tsrs": [TSR]}
    r = motion_client.post(URL, json={"goal": tsr_goal, "seed": 4, "options": slow | {"max_goals": 2}})
    body = r.json()
    assert r.status_code == 200 and body["success"], r.text
    T = tcp_pose_pinocchio(robot, _points(body)[0][-1])
    assert abs(T[0, 3] - 0.5) <= 0.051 and abs(T[1, 3] - 0.1) < 2e-3 and abs(T[2, 3] - 0.3) < 2e-3
    assert body["statistics"]["goals"] <= 2


def test_bad_goals_are_reasons_not_errors(motion_client: TestClient) -> None:
    robot = load_robot("panda")
    T = tcp_pose_pinocchio(robot, np.array(GOAL_Q))
    at_goal = {"position": dict(zip("xyz", T[:3, 3].tolist(), strict=True)), "orientation": IDENTITY}
    block = {"type": "box", "name": "block", "pose": at_goal, "size": {"x": 0.15, "y": 0.15, "z": 0.15}}
    engulfing = {"type": "sphere", "name": "blob", "pose": at_goal | {"position": {"x": 0, "y": 0, "z": 0.5}}}
    out = list(GOAL_Q)
    out[3] = 0.5
    cases = [
        ({"goal": JOINTS, "obstacles": [block]}, "goal_in_collision"),
        ({"goal": JOINTS, "obstacles": [engulfing | {"radius": 2.0}]}, "start_in_collision"),
        ({"goal": JOINTS | {"positions": out}}, "goal_out_of_limits"),
        ({"goal": JOINTS, "start": out}, "invalid_start"),
        ({"goal": {"type": "pose", "pose": POSE | {"position": {"x": 1.5, "y": 0, "z": 0.3}}}}, "ik_failed"),
        ({"goal": {"type": "pose", "pose": at_goal}, "obstacles": [block]}, "goal_in_collision"),
    ]
    for body, reason in cases:
        r = motion_client.post(URL, json=body)
        assert r.status_code == 200, r.text
        got = r.json()
        assert got["success"] is False and got["reason"] == reason, (reason, got["message"])
        assert got["trajectory"] is None and got["goal"] is None
    # the held object may touch the hand: the block as the target is no longer in the way of the goal
    small = block | {"type": "sphere", "radius": 0.045}
    del small["size"]
    r = motion_client.post(URL, json={"goal": JOINTS, "target": small})
    assert r.json()["success"], r.text
    r = motion_client.post(URL, json={"goal": JOINTS, "obstacles": [small]})
    assert r.json()["reason"] == "goal_in_collision", r.text


def test_malformed_bodies_are_422_naming_the_field(motion_client: TestClient) -> None:
    bad_tsr = TSR | {"Bw": {"x": {"lower": 0.1, "upper": -0.1}}}
    cases: list[tuple[dict[str, Any], str]] = [
        ({}, "/goal"),
        ({"goal": {"positions": GOAL_Q}}, "/goal"),  # no type
        ({"goal": {"type": "configuration", "positions": GOAL_Q}}, "/goal"),
        ({"goal": JOINTS | {"pose": POSE}}, "/goal/joints/pose"),  # one goal, not two
        ({"goal": JOINTS, "goals": [JOINTS]}, "/goals"),
        ({"goal": JOINTS | {"positions": GOAL_Q[:6]}}, "/goal/positions"),
        ({"goal": JOINTS | {"positions": [*GOAL_Q, 0.0]}}, "/goal/positions"),
        ({"goal": JOINTS, "start": [0.0, 1.0]}, "/start"),
        ({"goal": JOINTS | {"tolerance": -0.1}}, "/goal/joints/tolerance"),
        (
            {"goal": {"type": "pose", "pose": POSE | {"orientation": {"x": 0, "y": 0, "z": 0, "w": 0}}}},
            "/goal/pose",
        ),
        (
            {"goal": {"type": "pose", "pose": POSE, "position_tolerance": 0.0}},
            "/goal/pose/position_tolerance",
        ),
        ({"goal": {"type": "tsrs", "tsrs": []}}, "/goal/tsrs/tsrs"),
        ({"goal": {"type": "tsrs", "tsrs": [bad_tsr]}}, "/goal/tsrs/0/Bw/x"),
        ({"goal": JOINTS, "options": {"resolution": 1e-4}}, "/options/resolution"),
        ({"goal": JOINTS, "options": {"time_budget": 0.0}}, "/options/time_budget"),
        ({"goal": JOINTS, "options": {"range": -1.0}}, "/options/range"),
        ({"goal": JOINTS, "target": _mesh(3, 1, index=7)}, "/target/triangles/0/vertex_indices"),
        ({"goal": JOINTS, "obstacles": [SPHERE | {"radius": -1.0}]}, "/obstacles/0"),
    ]
    for body, field in cases:
        r = motion_client.post(URL, json=body)
        assert r.status_code == 422 and r.headers["content-type"] == "application/problem+json", (
            body,
            r.text,
        )
        problem = r.json()
        where = problem.get("field") or problem["errors"][0]["pointer"].removeprefix("/body")
        assert where.startswith(field), (body, problem)
    r = motion_client.post(URL, content=b'{"goal": ', headers={"content-type": "application/json"})
    assert r.status_code == 422
    assert motion_client.post("/v1/robots/no_such_robot/motion", json={"goal": JOINTS}).status_code == 404


def test_every_bound_is_a_413_naming_it(motion_client: TestClient) -> None:
    tsr_goal = {"type": "tsrs", "tsrs": [TSR] * 3}
    cases: list[tuple[dict[str, Any] | bytes, str]] = [
        ({"goal": JOINTS, "options": {"time_budget": 3.5}}, "max_plan_time"),
        ({"goal": JOINTS, "obstacles": [SPHERE | {"radius": 0.1}] * 4}, "max_obstacles"),
        ({"goal": tsr_goal}, "max_tsrs"),
        ({"goal": JOINTS, "obstacles": [_mesh(3, 5)]}, "max_mesh_triangles"),
        ({"goal": JOINTS, "obstacles": [_mesh(4, 1)], "target": _mesh(4, 1)}, "max_mesh_vertices"),
        ({"goal": JOINTS, "target": _mesh(3, 5)}, "max_mesh_triangles"),
        (json.dumps({"goal": JOINTS, "obstacles": [1] * 20_000}).encode(), "max_body_bytes"),
        # more values than twice the largest valid body within these limits (about 7000): before parsing
        (
            json.dumps({"goal": JOINTS, "obstacles": [1] * 7_500}, separators=(",", ":")).encode(),
            "max_json_values",
        ),
        (
            json.dumps({"goal": JOINTS | {"positions": [1] * 7_500}}, separators=(",", ":")).encode(),
            "max_json_values",
        ),
    ]
    for body, bound in cases:
        raw = body if isinstance(body, bytes) else json.dumps(body).encode()
        r = motion_client.post(URL, content=raw, headers={"content-type": "application/json"})
        assert r.status_code == 413 and r.json()["bound"] == bound, (bound, r.text[:300])
    # at the bounds: fine
    at = {"goal": {"type": "tsrs", "tsrs": [TSR] * 2}, "obstacles": [SPHERE | {"radius": 0.1}] * 3}
    r = motion_client.post(URL, json=at | {"options": {"time_budget": 3.0}})
    assert r.status_code == 200, r.text


def test_a_goal_flood_is_refused_fast(client: TestClient) -> None:
    """Default limits: a joint goal or TSR list far over its bound never reaches the validator."""
    for goal, status in (
        ({"type": "joints", "positions": ["a"] * 200_000}, 422),
        ({"type": "tsrs", "tsrs": [1] * 100_000}, 413),
    ):
        # bounded by CPU, not wall time (a loaded CI machine stretches the wall clock): a validator
        # that expanded the flood element by element spent 10-40 s of CPU on bodies like these
        t0 = time.process_time()
        r = client.post(
            URL, content=json.dumps({"goal": goal}).encode(), headers={"content-type": "application/json"}
        )
        assert r.status_code == status and time.process_time() - t0 < 3.0, r.text[:300]
        assert len(r.content) < 4096
