"""Plan over HTTP on a real table: trajectories re-checked independently, reason codes (503 when the
plan pool is full: ``test_pools.py``)."""

from __future__ import annotations

from typing import Any

import numpy as np
from fastapi.testclient import TestClient

from gmmgrasp.grasps import PAPER_CAN, template_tsr_set
from gmmgrasp.planning import tcp_pose_pinocchio
from gmmgrasp.robots import load_robot

IDENTITY = {"x": 0.0, "y": 0.0, "z": 0.0, "w": 1.0}
CAN = {"type": "cylinder", "radius": 0.033, "height": 0.115}
OBJECT_POSE = {"position": {"x": 0.45, "y": 0.0, "z": 0.25}, "orientation": IDENTITY}
TABLE_TOP = {
    "type": "box",
    "name": "table",
    "pose": {"position": {"x": 0.45, "y": 0.0, "z": 0.15}, "orientation": IDENTITY},
    "size": {"x": 0.4, "y": 0.8, "z": 0.085},
}


def test_plan_trajectory_is_valid(table_client: TestClient) -> None:
    robot = load_robot("panda")
    r = table_client.post(
        "/v1/robots/panda/plan",
        # a generous budget: this checks the trajectory, not the speed (a first call on a loaded
        # machine may spend the default 2 s loading compiled kernels before its first grasp)
        json={
            "object_pose": OBJECT_POSE,
            "object": CAN,
            "obstacles": [TABLE_TOP],
            "seed": 0,
            "options": {"time_budget": 10.0},
        },
    )
    assert r.status_code == 200, r.text
    body = r.json()
    assert body["success"] is True, body["message"]
    assert body["reason"] is None
    traj = body["trajectory"]
    assert traj["joint_names"] == list(robot.joint_names)
    q = np.array([p["positions"] for p in traj["points"]])
    t = np.array([p["time_from_start"] for p in traj["points"]])
    np.testing.assert_allclose(q[0], robot.home, atol=1e-12)  # default start: home
    assert np.all(np.diff(t) > 0.0)
    assert np.all(q >= robot.lower - 1e-9) and np.all(q <= robot.upper + 1e-9)
    np.testing.assert_allclose(q[-1], body["goal"], atol=1e-9)
    # The final TCP pose (pinocchio FK, not the planner's kinematics) lies in the can's TSR set.
    T_obj = np.eye(4)
    T_obj[:3, 3] = [0.45, 0.0, 0.25]
    T_final = tcp_pose_pinocchio(robot, q[-1])
    tsrs = template_tsr_set(PAPER_CAN, robot.spec.gripper)
    T_obj_tcp = np.linalg.inv(T_obj) @ T_final
    assert tsrs.distance(T_obj_tcp[None]).min() < 5e-3
    assert 0 < body["approach_start"] < len(traj["points"])
    stats = body["statistics"]
    assert stats["ik_calls"] >= 1 and stats["time_to_first_ik"] is not None


def test_plan_reason_codes_are_results(table_client: TestClient) -> None:
    robot = load_robot("panda")
    inside = {**TABLE_TOP, "size": {"x": 2.0, "y": 2.0, "z": 2.0}, "name": "engulfing"}
    r = table_client.post(
        "/v1/robots/panda/plan", json={"object_pose": OBJECT_POSE, "object": CAN, "obstacles": [inside]}
    )
    assert r.status_code == 200 and r.json()["reason"] == "start_in_collision", r.text
    far = {"position": {"x": 3.0, "y": 0.0, "z": 0.25}, "orientation": IDENTITY}
    r = table_client.post("/v1/robots/panda/plan", json={"object_pose": far, "object": CAN})
    assert r.status_code == 200 and r.json()["reason"] == "no_reachable_grasp", r.text
    start = (robot.upper + 1.0).tolist()
    r = table_client.post(
        "/v1/robots/panda/plan", json={"object_pose": OBJECT_POSE, "object": CAN, "start": start}
    )
    assert r.status_code == 200 and r.json()["reason"] == "invalid_start", r.text


def test_plan_bad_input_and_bounds(table_client: TestClient) -> None:
    cases = [
        ({"object_pose": OBJECT_POSE, "object": CAN, "options": {"time_budget": 60.0}}, 413, "max_plan_time"),
        ({"object_pose": OBJECT_POSE, "object": CAN, "start": [0.0, 1.0]}, 422, "/start"),
        (
            {
                "object_pose": OBJECT_POSE,
                "object": CAN,
                "obstacles": [{**TABLE_TOP, "size": {"x": -1, "y": 1, "z": 1}}],
            },
            422,
            "/obstacles/0/box/size/x",  # the schema's bound (BoxSize), the union member named
        ),
        (
            {
                "object_pose": OBJECT_POSE,
                "object": CAN,
                "obstacles": [
                    {
                        "type": "mesh",
                        "pose": OBJECT_POSE,
                        "vertices": [
                            {"x": 0, "y": 0, "z": 0},
                            {"x": 1, "y": 0, "z": 0},
                            {"x": 2, "y": 0, "z": 0},
                        ],
                        "triangles": [{"vertex_indices": [0, 1, 2]}],
                    }
                ],
            },
            422,
            "/obstacles/0",
        ),
    ]
    for body, status, field in cases:
        r = table_client.post("/v1/robots/panda/plan", json=body)
        assert r.status_code == status, (body, r.text)
        assert r.json()["field"] == field, r.json()


def _box_mesh(box: dict[str, Any], n_vertices: int, per_edge: int) -> dict[str, Any]:
    """``box`` as a wire mesh: each face split into ``per_edge`` x ``per_edge`` squares of two triangles;
    vertices past the faces' (``n_vertices`` in all) lie inside the box, used by no triangle."""
    half = np.array([box["size"][k] for k in "xyz"]) / 2.0
    vertices: list[list[float]] = []
    triangles: list[list[int]] = []
    grid = np.linspace(-1.0, 1.0, per_edge + 1)
    for axis in range(3):
        for sign in (-1.0, 1.0):
            u, v = [a for a in range(3) if a != axis]
            base = len(vertices)
            for a in grid:
                for b in grid:
                    p = np.zeros(3)
                    p[axis], p[u], p[v] = sign, a, b
                    vertices.append((p * half).tolist())
            row = per_edge + 1
            for i in range(per_edge):
                for j in range(per_edge):
                    k = base + i * row + j
                    triangles += [[k, k + 1, k + row], [k + 1, k + row + 1, k + row]]
    rng = np.random.default_rng(0)
    inside = rng.uniform(-0.9, 0.9, (n_vertices - len(vertices), 3)) * half
    vertices += inside.tolist()
    return {
        "type": "mesh",
        "name": box["name"],
        "pose": box["pose"],
        "vertices": [{"x": x, "y": y, "z": z} for x, y, z in vertices],
        "triangles": [{"vertex_indices": t} for t in triangles],
    }


def test_the_largest_mesh_plans_as_its_box_does(table_client: TestClient) -> None:
    """The table top sent as a mesh of 60,000 vertices and 19,200 triangles (within the default bounds;
    decoded through ``mesh_wire``'s arrays) plans, and a plate through the arm at its start is refused as
    the box is (a mesh is its surface: the plate's faces cut the arm's links)."""
    mesh = _box_mesh(TABLE_TOP, 60_000, 40)
    assert len(mesh["triangles"]) == 19_200
    body = {"object_pose": OBJECT_POSE, "object": CAN, "seed": 0, "options": {"time_budget": 10.0}}
    r = table_client.post("/v1/robots/panda/plan", json={**body, "obstacles": [mesh]})
    assert r.status_code == 200, r.text[:500]
    assert r.json()["success"] is True, r.json()["message"]
    plate = {
        "type": "box",
        "name": "plate",
        "pose": {"position": {"x": 0.0, "y": 0.0, "z": 0.5}, "orientation": IDENTITY},
        "size": {"x": 1.0, "y": 1.0, "z": 0.02},
    }
    answers = [
        table_client.post("/v1/robots/panda/plan", json={**body, "obstacles": [ob]}).json()
        for ob in (plate, _box_mesh(plate, 10_000, 20))
    ]
    assert [a["reason"] for a in answers] == ["start_in_collision"] * 2, answers
