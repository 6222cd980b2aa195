"""The HTTP app in-process: robots, IK (checked against pinocchio FK), problems, limits, health."""

from __future__ import annotations

import json
import time

import numpy as np
import pinocchio as pin
from fastapi.testclient import TestClient
from scipy.spatial.transform import Rotation

from gmmgrasp.robots import load_robot
from gmmgrasp.testing import metric_samples

PROBLEM = "application/problem+json"
IDENTITY = {"x": 0.0, "y": 0.0, "z": 0.0, "w": 1.0}


def _pinocchio_base_tcp(robot_name: str, q: list[float]) -> np.ndarray:
    """Independent oracle: pinocchio FK of the TCP frame, expressed in the base frame."""
    robot = load_robot(robot_name)
    data = robot.model.createData()
    pin.framesForwardKinematics(robot.model, data, np.asarray(q))
    T_world_tcp = np.array(data.oMf[robot.tcp_frame_id].homogeneous)
    return np.asarray(np.linalg.inv(robot.T_world_base) @ T_world_tcp, dtype=np.float64)


def _pose(T: np.ndarray) -> dict[str, dict[str, float]]:
    x, y, z, w = Rotation.from_matrix(T[:3, :3]).as_quat()
    p = T[:3, 3]
    return {
        "position": {"x": float(p[0]), "y": float(p[1]), "z": float(p[2])},
        "orientation": {"x": float(x), "y": float(y), "z": float(z), "w": float(w)},
    }


def test_list_and_get_robots(client: TestClient) -> None:
    body = client.get("/v1/robots").json()
    assert [r["name"] for r in body["robots"]] == ["panda", "ur5"]
    info = client.get("/v1/robots/panda").json()
    robot = load_robot("panda")
    assert info["joint_names"] == list(robot.joint_names)
    assert info["dof"] == 7 and len(info["joints"]) == 7
    assert info["joints"][0]["lower"] == float(robot.lower[0])
    assert info["base_frame"] == "panda_link0"
    assert info["tcp_in_tip"]["position"]["z"] == 0.1034
    assert info["model_hash"] == robot.model_hash
    assert info["table"] is None


def test_unknown_robot_is_404_problem_listing_valid_names(client: TestClient) -> None:
    for r in (client.get("/v1/robots/nope"), client.post("/v1/robots/nope/ik", json={})):
        assert r.status_code == 404, r.text
        assert r.headers["content-type"] == PROBLEM
        body = r.json()
        assert body["type"] == "urn:gmmgrasp:problem:unknown-robot"
        assert body["valid"] == ["panda", "ur5"]


def test_ik_solution_matches_pinocchio_fk(client: TestClient) -> None:
    robot = load_robot("panda")
    rng = np.random.default_rng(3)
    for _ in range(5):
        q_true = rng.uniform(robot.lower, robot.upper)
        T_target = _pinocchio_base_tcp("panda", q_true.tolist())
        r = client.post("/v1/robots/panda/ik", json={"pose": _pose(T_target), "random_seed": 1})
        assert r.status_code == 200, r.text
        body = r.json()
        assert body["success"] is True
        q = np.array(body["positions"])
        assert np.all(q >= robot.lower - 1e-9) and np.all(q <= robot.upper + 1e-9)
        T_got = _pinocchio_base_tcp("panda", body["positions"])
        assert np.linalg.norm(T_got[:3, 3] - T_target[:3, 3]) <= 1e-3
        angle = Rotation.from_matrix(T_got[:3, :3].T @ T_target[:3, :3]).magnitude()
        assert angle <= 1e-2
        assert body["position_error"] <= 1e-3


def test_ik_unreachable_pose_is_success_false_not_an_error(client: TestClient) -> None:
    far = {"position": {"x": 3.0, "y": 0.0, "z": 0.5}, "orientation": {"x": 0, "y": 0, "z": 0, "w": 1}}
    r = client.post("/v1/robots/ur5/ik", json={"pose": far, "options": {"max_restarts": 2}})
    assert r.status_code == 200, r.text
    body = r.json()
    assert body["success"] is False
    assert body["position_error"] > 1.0
    assert len(body["positions"]) == 6


def test_ik_quaternion_is_normalised_by_the_server(client: TestClient) -> None:
    T = _pinocchio_base_tcp("panda", load_robot("panda").home.tolist())
    pose = _pose(T)
    pose["orientation"] = {k: 5.0 * v for k, v in pose["orientation"].items()}
    r = client.post("/v1/robots/panda/ik", json={"pose": pose})
    assert r.status_code == 200 and r.json()["success"] is True


def test_bad_input_is_422_problem_with_a_pointer(client: TestClient) -> None:
    good = {"position": {"x": 0.4, "y": 0.0, "z": 0.4}, "orientation": IDENTITY}
    cases = [
        ({"pose": {**good, "orientation": {"x": 0, "y": 0, "z": 0, "w": 0}}}, "/pose/orientation"),
        ({"pose": good, "seed": [0.0, 1.0]}, "/seed"),
        ({"pose": good, "extra": 1}, "/extra"),
        ({"pose": {"position": {"x": 0.4, "y": 0.0}, "orientation": IDENTITY}}, "/pose/position/z"),
        ({"pose": {"position": {"x": 0.4, "y": 0.0, "z": 0.4}}}, "/pose/orientation"),
        ({"pose": good, "options": {"position_tolerance": -1}}, "/options/position_tolerance"),
    ]
    for body, pointer in cases:
        r = client.post("/v1/robots/panda/ik", json=body)
        assert r.status_code == 422, (body, r.text)
        assert r.headers["content-type"] == PROBLEM
        problem = r.json()
        assert problem["type"] == "urn:gmmgrasp:problem:invalid-input"
        assert problem["field"] == pointer, problem
    raw = b'{"pose": {"position": {"x": NaN, "y": 0, "z": Infinity}, "orientation": {"x": 0, "y": 0, "z": 0, '
    raw += b'"w": 1}}}'
    r = client.post("/v1/robots/panda/ik", content=raw, headers={"content-type": "application/json"})
    assert r.status_code == 422 and r.json()["errors"][0]["pointer"] == "/pose/position/x"
    r = client.post("/v1/robots/panda/ik", content=b"{not json", headers={"content-type": "application/json"})
    assert r.status_code == 422 and r.headers["content-type"] == PROBLEM


def test_body_over_the_bound_is_413_naming_it(small_limits_client: TestClient) -> None:
    big = json.dumps(
        {"pose": {"position": {"x": 0.4, "y": 0.0, "z": 0.4}, "orientation": IDENTITY}, "pad": "x" * 4096}
    )
    r = small_limits_client.post(
        "/v1/robots/panda/ik", content=big, headers={"content-type": "application/json"}
    )
    assert r.status_code == 413
    assert r.headers["content-type"] == PROBLEM
    body = r.json()
    assert body["bound"] == "max_body_bytes" and body["limit"] == 2048


def test_unknown_route_and_method_are_problems(client: TestClient) -> None:
    r = client.get("/v1/nothing")
    assert r.status_code == 404 and r.headers["content-type"] == PROBLEM
    r = client.delete("/v1/robots")
    assert r.status_code == 405 and r.headers["content-type"] == PROBLEM


def test_health_and_metrics(client: TestClient) -> None:
    assert client.get("/livez").json() == {"status": "ok", "checks": {}}
    ready = client.get("/readyz")
    assert ready.status_code == 200 and ready.json()["checks"]["robots_loaded"] is True
    client.post(
        "/v1/robots/panda/ik",
        json={"pose": {"position": {"x": 0.4, "y": 0.0, "z": 0.4}, "orientation": IDENTITY}},
    )
    text = client.get("/metrics").text
    assert 'gmmgrasp_http_requests_total{method="POST",route="solve_ik",status="200"}' in text
    assert 'gmmgrasp_ik_calls_total{outcome="success",robot="panda"}' in text
    assert 'gmmgrasp_tables_loaded{robot="panda"} 0.0' in text
    assert "gmmgrasp_http_request_duration_seconds_bucket" in text


def test_the_event_loop_lag_is_observed_while_the_app_runs(client: TestClient) -> None:
    """The lifespan's watcher times a 50 ms sleep again and again (``gmmgrasp_event_loop_lag_seconds``)."""

    def observed() -> float:
        samples = metric_samples(client.get("/metrics").text, "gmmgrasp_event_loop_lag_seconds_count")
        return sum(v for _labels, v in samples)

    first = observed()
    deadline = time.monotonic() + 10.0
    while observed() < first + 2 and time.monotonic() < deadline:
        time.sleep(0.05)
    assert observed() >= first + 2
