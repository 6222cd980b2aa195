"""Zenoh against live services, through a router (client mode) and peer to peer: same JSON as HTTP."""

from __future__ import annotations

import json
import queue
import time
import uuid

import httpx
import numpy as np
import pytest
import zenoh
from service_harness import api_headers

from gmmgrasp.kinematics import kinematics_for
from gmmgrasp.robots import load_robot
from gmmgrasp.schemas import (
    GraspsResponse,
    IKResponse,
    MotionResponse,
    PlanResponse,
    ReachabilityResponse,
    RobotInfo,
    RobotList,
    TableStatus,
)

pytestmark = pytest.mark.integration

DOWN = {"x": 1.0, "y": 0.0, "z": 0.0, "w": 0.0}
TIMEOUT = 10.0  # [s] every get and every wait below is bounded


def _get(session: zenoh.Session, key: str, payload: object | None = None) -> zenoh.Reply:
    body = None if payload is None else json.dumps(payload)
    replies = list(session.get(key, payload=body, timeout=TIMEOUT))
    assert len(replies) == 1, f"{key}: {len(replies)} replies"
    return replies[0]


def _ok(reply: zenoh.Reply) -> bytes:
    assert reply.ok is not None, reply.err.payload.to_string() if reply.err else "no reply"
    return reply.ok.payload.to_bytes()


def test_robots_and_info(bus_session: zenoh.Session) -> None:
    robots = RobotList.model_validate_json(_ok(_get(bus_session, "gmmgrasp/v1/robots")))
    assert "panda" in [r.name for r in robots.robots]
    info = RobotInfo.model_validate_json(_ok(_get(bus_session, "gmmgrasp/v1/panda/info")))
    assert info.table is not None and info.dof == 7


def test_reachability_matches_http(bus_session: zenoh.Session, http_url: str) -> None:
    body = {"poses": [{"position": {"x": 0.45, "y": y, "z": 0.3}, "orientation": DOWN} for y in (-0.1, 0.1)]}
    over_zenoh = ReachabilityResponse.model_validate_json(
        _ok(_get(bus_session, "gmmgrasp/v1/panda/reachability", body))
    )
    url = f"{http_url}/v1/robots/panda/reachability"
    over_http = httpx.post(url, json=body, headers=api_headers(), timeout=TIMEOUT).json()
    assert over_zenoh.probability == over_http["probability"]
    assert over_zenoh.in_workspace == over_http["in_workspace"]


def test_ik_and_grasps(bus_session: zenoh.Session) -> None:
    robot = load_robot("panda")
    kin = kinematics_for(robot)
    q = np.random.default_rng(2).uniform(robot.lower, robot.upper)
    T = kin.fk(q)
    from scipy.spatial.transform import Rotation

    x, y, z, w = (float(v) for v in Rotation.from_matrix(T[:3, :3]).as_quat())
    pose = {
        "position": dict(zip("xyz", map(float, T[:3, 3]), strict=True)),
        "orientation": {"x": x, "y": y, "z": z, "w": w},
    }
    ik = IKResponse.model_validate_json(
        _ok(_get(bus_session, "gmmgrasp/v1/panda/ik", {"pose": pose, "random_seed": 1}))
    )
    assert ik.success
    assert np.linalg.norm(kin.fk(np.array(ik.positions))[:3, 3] - T[:3, 3]) <= 1e-3
    request = {
        "object_pose": {
            "position": {"x": 0.45, "y": 0.0, "z": 0.3},
            "orientation": {"x": 0, "y": 0, "z": 0, "w": 1},
        },
        "object": {"type": "cylinder", "radius": 0.033, "height": 0.115},
        "n": 10,
        "seed": 5,
    }
    grasps = GraspsResponse.model_validate_json(_ok(_get(bus_session, "gmmgrasp/v1/panda/grasps", request)))
    assert len(grasps.grasps) == 10


def test_errors_come_back_with_reply_err_and_the_problem_json(bus_session: zenoh.Session) -> None:
    reply = _get(bus_session, "gmmgrasp/v1/panda/reachability", {"poses": []})
    assert reply.err is not None and str(reply.err.encoding) == "application/problem+json"
    problem = json.loads(reply.err.payload.to_bytes())
    assert problem["status"] == 422 and problem["field"] == "/poses"
    too_many = {
        "object_pose": {"position": {"x": 0.4, "y": 0, "z": 0.3}, "orientation": DOWN},
        "object": {"type": "cylinder", "radius": 0.03, "height": 0.1},
        "n": 100000,
    }
    refused = _get(bus_session, "gmmgrasp/v1/panda/grasps", too_many).err
    assert refused is not None
    problem = json.loads(refused.payload.to_bytes())
    assert problem["status"] == 413 and problem["bound"] == "max_grasps"


def test_pubsub_request_and_result(bus_session: zenoh.Session) -> None:
    request_id = uuid.uuid4().hex
    results: queue.Queue[zenoh.Sample] = queue.Queue()
    body = {"poses": [{"position": {"x": 0.45, "y": 0.0, "z": 0.3}, "orientation": DOWN}]}
    with bus_session.declare_subscriber(f"gmmgrasp/v1/panda/results/{request_id}", results.put):
        # A subscription propagates asynchronously: republish until the result arrives (bounded).
        deadline = time.monotonic() + TIMEOUT
        sample = None
        while sample is None and time.monotonic() < deadline:
            bus_session.put(f"gmmgrasp/v1/panda/requests/reachability/{request_id}", json.dumps(body))
            try:
                sample = results.get(timeout=0.5)
            except queue.Empty:
                continue
    assert sample is not None, "no result published"
    assert str(sample.encoding) == "application/json"
    assert len(ReachabilityResponse.model_validate_json(sample.payload.to_bytes()).probability) == 1


def test_liveliness_and_table_status(bus_session: zenoh.Session) -> None:
    tokens = [
        str(r.ok.key_expr) for r in bus_session.liveliness().get("gmmgrasp/v1/**", timeout=TIMEOUT) if r.ok
    ]
    assert any(t.startswith("gmmgrasp/v1/services/") for t in tokens)
    assert any(t.startswith("gmmgrasp/v1/panda/alive/") for t in tokens)
    replies = [r.ok for r in bus_session.get("gmmgrasp/v1/panda/table", timeout=TIMEOUT) if r.ok]
    assert replies and replies[0] is not None
    status = TableStatus.model_validate_json(replies[0].payload.to_bytes())
    assert status.loaded and status.table is not None and status.table.file == "panda.npz"


def test_plan_over_zenoh(bus_session: zenoh.Session) -> None:
    request = {
        "object_pose": {
            "position": {"x": 0.45, "y": 0.0, "z": 0.25},
            "orientation": {"x": 0, "y": 0, "z": 0, "w": 1},
        },
        "object": {"type": "cylinder", "radius": 0.033, "height": 0.115},
        "seed": 0,
    }
    plan = PlanResponse.model_validate_json(_ok(_get(bus_session, "gmmgrasp/v1/panda/plan", request)))
    assert plan.success, plan.message
    assert plan.trajectory is not None and len(plan.trajectory.points) >= 2


def test_motion_over_zenoh(bus_session: zenoh.Session) -> None:
    q_goal = [0.3, 0.2, 0.0, -2.0, 0.0, 2.2, 1.1]
    request = {"goal": {"type": "joints", "positions": q_goal}, "seed": 0}
    motion = MotionResponse.model_validate_json(_ok(_get(bus_session, "gmmgrasp/v1/panda/motion", request)))
    assert motion.success, motion.message
    assert motion.trajectory is not None and motion.trajectory.points[-1].positions == q_goal
    pose = {"position": {"x": 0.5, "y": 0.1, "z": 0.3}, "orientation": DOWN}
    request = {"goal": {"type": "pose", "pose": pose}, "options": {"time_budget": 1.0}}
    motion = MotionResponse.model_validate_json(_ok(_get(bus_session, "gmmgrasp/v1/panda/motion", request)))
    assert motion.success and motion.goal is not None, motion.message
    T = kinematics_for(load_robot("panda")).fk(np.array(motion.goal))
    assert np.linalg.norm(T[:3, 3] - [0.5, 0.1, 0.3]) <= 1e-3
    reply = _get(bus_session, "gmmgrasp/v1/panda/motion", {"goal": {"type": "joints", "positions": [0.0]}})
    assert reply.err is not None and str(reply.err.encoding) == "application/problem+json"
    problem = json.loads(reply.err.payload.to_bytes())
    assert problem["status"] == 422 and problem["field"] == "/goal/positions"
