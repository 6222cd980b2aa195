"""Reachability and grasps over HTTP on a real (small) table: answers equal the domain's, limits hold."""

from __future__ import annotations

import numpy as np
from fastapi.testclient import TestClient
from scipy.spatial.transform import Rotation

from gmmgrasp.grasps import PAPER_CAN, sample_grasps
from gmmgrasp.registry import Registry

PROBLEM = "application/problem+json"
IDENTITY = {"x": 0.0, "y": 0.0, "z": 0.0, "w": 1.0}
DOWN = {"x": 1.0, "y": 0.0, "z": 0.0, "w": 0.0}  # TCP z pointing down


def _wire(T: np.ndarray) -> dict[str, dict[str, float]]:
    x, y, z, w = Rotation.from_matrix(T[:3, :3]).as_quat()
    return {
        "position": dict(zip("xyz", map(float, T[:3, 3]), strict=True)),
        "orientation": {"x": float(x), "y": float(y), "z": float(z), "w": float(w)},
    }


def test_reachability_equals_the_table_query(table_client: TestClient, registry_with_table: Registry) -> None:
    rng = np.random.default_rng(0)
    n = 40
    T = np.tile(np.eye(4), (n, 1, 1))
    T[:, :3, :3] = Rotation.random(n, random_state=1).as_matrix()
    T[:, :3, 3] = rng.uniform([0.2, -0.3, 0.0], [0.7, 0.3, 0.6], size=(n, 3))  # some outside the grid
    r = table_client.post("/v1/robots/panda/reachability", json={"poses": [_wire(t) for t in T]})
    assert r.status_code == 200, r.text
    body = r.json()
    table = registry_with_table.get("panda").table
    assert table is not None
    expected = table.query(T)
    np.testing.assert_allclose(body["probability"], expected.probability, rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(body["density"], expected.density, rtol=1e-9, atol=1e-12)
    assert body["in_workspace"] == expected.in_workspace.tolist()
    assert body["voxel"] == expected.voxel.tolist()
    assert all(0.0 <= p <= 1.0 for p in body["probability"])
    assert any(body["in_workspace"]) and not all(body["in_workspace"])


def test_reachability_bounds_and_bad_poses(table_client: TestClient) -> None:
    pose = {"position": {"x": 0.4, "y": 0.0, "z": 0.3}, "orientation": DOWN}
    r = table_client.post("/v1/robots/panda/reachability", json={"poses": [pose] * 51})
    assert r.status_code == 413 and r.headers["content-type"] == PROBLEM
    assert r.json()["bound"] == "max_poses_per_request" and r.json()["limit"] == 50
    zero = {"position": {"x": 0.4, "y": 0.0, "z": 0.3}, "orientation": {"x": 0, "y": 0, "z": 0, "w": 0}}
    r = table_client.post("/v1/robots/panda/reachability", json={"poses": [pose, pose, zero]})
    assert r.status_code == 422 and r.json()["field"] == "/poses/2/orientation"
    r = table_client.post("/v1/robots/panda/reachability", json={"poses": []})
    assert r.status_code == 422 and r.json()["field"] == "/poses"


def test_robot_served_without_a_table_is_409(client: TestClient) -> None:
    pose = {"position": {"x": 0.4, "y": 0.0, "z": 0.3}, "orientation": DOWN}
    r = client.post("/v1/robots/panda/reachability", json={"poses": [pose]})
    assert r.status_code == 409 and r.json()["type"] == "urn:gmmgrasp:problem:no-table"


def test_grasps_from_the_can_template_equal_the_domain_call(
    table_client: TestClient, registry_with_table: Registry
) -> None:
    T_obj = np.eye(4)
    T_obj[:3, 3] = [0.45, 0.0, 0.3]
    req = {
        "object_pose": _wire(T_obj),
        "object": {"type": "cylinder", "radius": 0.033, "height": 0.115},
        "n": 20,
        "seed": 11,
    }
    r = table_client.post("/v1/robots/panda/grasps", json=req)
    assert r.status_code == 200, r.text
    body = r.json()
    assert body["sampler"] == "gmm" and len(body["grasps"]) == 20
    loaded = registry_with_table.get("panda")
    assert loaded.table is not None
    expected = sample_grasps(loaded.robot, loaded.table, T_obj, PAPER_CAN, 20, sampler="gmm", seed=11)
    got_p = np.array([[g["pose"]["position"][k] for k in "xyz"] for g in body["grasps"]])
    np.testing.assert_allclose(got_p, expected.T_base_tcp[:, :3, 3], atol=1e-12)
    np.testing.assert_allclose([g["probability"] for g in body["grasps"]], expected.probability, atol=1e-12)
    probs = [g["probability"] for g in body["grasps"]]
    assert probs == sorted(probs, reverse=True)  # gmm: most probable first
    # side grasps carry their radial level ("side@+5.3mm": TCP 5.3 mm short of the axis)
    families = {g["tsr_name"].split("@")[0] for g in body["grasps"]}
    assert families <= {"side", "side-flipped", "top"}


def test_grasps_from_explicit_tsrs_lie_in_the_tsr(table_client: TestClient) -> None:
    tsr = {
        "name": "down",
        "T0_w": {"position": {"x": 0.0, "y": 0.0, "z": 0.0}, "orientation": IDENTITY},
        "Tw_e": {"position": {"x": 0.0, "y": 0.0, "z": 0.05}, "orientation": DOWN},
        "Bw": {"z": {"lower": 0.0, "upper": 0.04}, "yaw": {"lower": -3.14159, "upper": 3.14159}},
    }
    obj = {"position": {"x": 0.45, "y": 0.05, "z": 0.2}, "orientation": IDENTITY}
    r = table_client.post(
        "/v1/robots/panda/grasps",
        json={"object_pose": obj, "tsrs": [tsr], "n": 30, "sampler": "uniform", "seed": 2},
    )
    assert r.status_code == 200, r.text
    for g in r.json()["grasps"]:
        p = g["pose"]["position"]
        assert abs(p["x"] - 0.45) < 1e-9 and abs(p["y"] - 0.05) < 1e-9
        assert 0.25 - 1e-9 <= p["z"] <= 0.29 + 1e-9
        q = g["pose"]["orientation"]
        z_axis = Rotation.from_quat([q["x"], q["y"], q["z"], q["w"]]).as_matrix()[:, 2]
        np.testing.assert_allclose(z_axis, [0.0, 0.0, -1.0], atol=1e-9)


def test_grasps_bad_input(table_client: TestClient) -> None:
    obj = {"position": {"x": 0.45, "y": 0.0, "z": 0.3}, "orientation": IDENTITY}
    can = {"type": "cylinder", "radius": 0.033, "height": 0.115}
    bad_tsr = {
        "T0_w": {"position": {"x": 0, "y": 0, "z": 0}, "orientation": IDENTITY},
        "Tw_e": {"position": {"x": 0, "y": 0, "z": 0}, "orientation": IDENTITY},
        "Bw": {"x": {"lower": 0.1, "upper": -0.1}},
    }
    cases = [
        ({"object_pose": obj, "object": can, "n": 41}, 413, "max_grasps"),
        ({"object_pose": obj, "n": 5}, 422, "/object"),
        ({"object_pose": obj, "object": can, "tsrs": [bad_tsr], "n": 5}, 422, "/object"),
        ({"object_pose": obj, "tsrs": [bad_tsr], "n": 5}, 422, "/tsrs/0/Bw/x"),
        (
            {"object_pose": obj, "object": {"type": "box", "size_x": 1, "size_y": 1, "size_z": 1}},
            422,
            "object",
        ),
        ({"object_pose": obj, "object": {"type": "cone", "radius": 1}}, 422, "/object"),
        ({"object_pose": obj, "object": {**can, "radius": -1.0}}, 422, "/object/cylinder/radius"),
        ({"object_pose": obj, "object": can, "sampler": "best"}, 422, "/sampler"),
    ]
    for body, status, field in cases:
        r = table_client.post("/v1/robots/panda/grasps", json=body)
        assert r.status_code == status, (body, r.text)
        assert r.headers["content-type"] == PROBLEM
        assert r.json()["field"] == field, (body, r.json())


def test_template_max_tilt_bounds_the_box_grasps_tilt(table_client: TestClient) -> None:
    """``template_options.max_tilt`` reaches the box template: 0 leaves face-normal grasps only, a small
    tilt bounds every grasp's angle to its face's normal; outside [0, pi/2] it is a 422."""
    obj = {"position": {"x": 0.5, "y": 0.0, "z": 0.2}, "orientation": IDENTITY}
    box = {"type": "box", "size_x": 0.05, "size_y": 0.05, "size_z": 0.1}
    normals = {
        f"{s}{a}": (1.0 if s == "+" else -1.0) * np.eye(3)["xyz".index(a)] for s in "+-" for a in "xyz"
    }

    def tilts(options: dict[str, float]) -> list[tuple[str, float]]:
        """(TSR name, angle between the approach axis and the face's inward normal) of each grasp."""
        body = {"object_pose": obj, "object": box, "n": 40, "sampler": "uniform", "seed": 4}
        r = table_client.post("/v1/robots/panda/grasps", json={**body, "template_options": options})
        assert r.status_code == 200, r.text
        out = []
        for g in r.json()["grasps"]:
            q = g["pose"]["orientation"]
            approach = Rotation.from_quat([q["x"], q["y"], q["z"], q["w"]]).as_matrix()[:, 2]
            inward = -normals[g["tsr_name"].split("/")[0]]
            out.append((g["tsr_name"], float(np.arccos(np.clip(approach @ inward, -1.0, 1.0)))))
        return out

    default = tilts({})
    assert any("/tilt" in name for name, _ in default) and max(a for _, a in default) > 0.3
    assert all("/tilt" not in name and a < 1e-6 for name, a in tilts({"max_tilt": 0.0}))
    small = tilts({"max_tilt": 0.2})
    assert any("/tilt" in name for name, _ in small) and max(a for _, a in small) <= 0.2 + 1e-9
    for bad in (-0.1, 1.6):
        r = table_client.post(
            "/v1/robots/panda/grasps",
            json={"object_pose": obj, "object": box, "n": 5, "template_options": {"max_tilt": bad}},
        )
        assert r.status_code == 422 and r.headers["content-type"] == PROBLEM, r.text
        assert r.json()["field"] == "/template_options/max_tilt"
