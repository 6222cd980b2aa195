"""Hostile or odd HTTP input (issue #13): floods of tiny invalid elements, huge indices, chunked
bodies over the bound, the target in the obstacle count, unknown paths and trailing slashes."""

from __future__ import annotations

import json
import time
from collections.abc import Iterator

import httpx
from fastapi.testclient import TestClient

from gmmgrasp.schemas import GraspsRequest, PlanRequest, ReachabilityRequest
from gmmgrasp.settings import Limits
from gmmgrasp.wire import decode_request

PROBLEM = "application/problem+json"
POSE = {"position": {"x": 0.4, "y": 0.0, "z": 0.3}, "orientation": {"x": 0, "y": 0, "z": 0, "w": 1}}
TEMPLATE = {"object_pose": POSE, "object": {"type": "cylinder", "radius": 0.03, "height": 0.1}}
#: Generous for a loaded CI machine; before the fix these took 20-50 s.
FAST = 2.0


def _post(client: TestClient, op: str, body: bytes) -> tuple[float, httpx.Response]:
    t0 = time.perf_counter()
    r = client.post(f"/v1/robots/panda/{op}", content=body, headers={"content-type": "application/json"})
    return time.perf_counter() - t0, r


def test_a_flood_of_tiny_invalid_elements_is_refused_fast(client: TestClient) -> None:
    floods = [
        # far beyond anything valid: refused before parsing
        ("reachability", {"poses": [1] * 1_000_000}, 413, "max_json_values"),
        ("grasps", {"object_pose": POSE, "tsrs": [1] * 1_000_000}, 413, "max_json_values"),
        ("plan", {**TEMPLATE, "obstacles": [1] * 3_000_000}, 413, "max_json_values"),  # 6 MB
        ("ik", {"pose": POSE, "seed": ["a"] * 500_000}, 413, "max_json_values"),
        # over a limit but within twice the largest valid body: the list check names the limit
        ("reachability", {"poses": [1] * 20_000}, 413, "max_poses_per_request"),
        ("grasps", {"object_pose": POSE, "tsrs": [1] * 1_000}, 413, "max_tsrs"),
        ("plan", {**TEMPLATE, "obstacles": [1] * 1_000_000}, 413, "max_obstacles"),
        ("plan", {**TEMPLATE, "start": ["a"] * 500_000}, 422, None),  # plans may hold big meshes
        ("ik", {"pose": POSE, "seed": ["a"] * 100}, 422, None),
    ]
    for op, body, status, bound in floods:
        elapsed, r = _post(client, op, json.dumps(body, separators=(",", ":")).encode())
        assert r.status_code == status, (op, r.text[:500])
        assert r.headers["content-type"] == PROBLEM
        assert elapsed < FAST, (op, elapsed)
        assert len(r.content) < 4096, (op, len(r.content))
        if bound is not None:
            assert r.json()["bound"] == bound


def test_the_error_list_is_capped_with_a_count_of_all(client: TestClient) -> None:
    # 10,000 values: decoded in the vetting process, whose start (seconds on a loaded machine) is not timed
    warming = client.app.state.service.pools.bodies.warm()  # type: ignore[attr-defined]  # TestClient.app is the ASGI app: ours is a FastAPI app
    warming.join(timeout=120.0)
    elapsed, r = _post(client, "reachability", json.dumps({"poses": [1] * 10_000}).encode())
    assert r.status_code == 422 and elapsed < FAST
    problem = r.json()
    assert len(problem["errors"]) == 20 and problem["errors_total"] == 10_000
    assert problem["errors"][0]["pointer"] == "/poses/0"
    assert "(and 9999 more)" in problem["detail"]
    assert len(r.content) < 8192


def test_a_flood_of_unknown_keys_is_one_issue(client: TestClient) -> None:
    keys = ",".join(f'"k{i}":1' for i in range(200_000))  # over max_json_values: 413
    few = ",".join(f'"k{i}":1' for i in range(20_000))  # within it, over the member check: 422
    poses = ",".join([json.dumps(POSE)] * 100)
    elapsed, r = _post(client, "reachability", ('{"poses": [' + poses + ", {" + few + "}]}").encode())
    assert r.status_code == 422 and elapsed < FAST and r.json()["field"] == "", r.text[:300]
    for op, body in [
        ("reachability", '{"poses": [{' + keys + "}]}"),
        ("ik", '{"pose": {"position": {' + keys + '}, "orientation": {"x": 0, "y": 0, "z": 0, "w": 1}}}'),
        ("plan", json.dumps(TEMPLATE)[:-1] + ', "options": {' + keys + "}}"),
    ]:
        elapsed, r = _post(client, op, body.encode())
        assert r.status_code in (413, 422), (op, r.text[:300])
        assert elapsed < FAST, (op, elapsed)
        assert len(r.content) < 4096


def test_a_valid_request_at_every_bound_passes_the_member_check() -> None:
    """The member bound must never refuse a valid body: all lists at their limits, names full of colons."""

    limits = Limits(max_obstacles=8, max_tsrs=4, max_mesh_vertices=30, max_mesh_triangles=10)
    name = ":" * 128
    interval = {"lower": 0.0, "upper": 0.0}
    bounds = {k: interval for k in ("x", "y", "z", "roll", "pitch", "yaw")}
    tsr = {"name": name, "T0_w": POSE, "Tw_e": POSE, "Bw": bounds}
    mesh = {
        "type": "mesh", "name": name, "pose": POSE,
        "vertices": [{"x": 0.0, "y": 0.0, "z": float(i)} for i in range(15)],
        "triangles": [{"vertex_indices": [0, 1, 2]}] * 5,
    }  # fmt: skip
    box = {"type": "box", "name": name, "pose": POSE, "size": {"x": 0.1, "y": 0.1, "z": 0.1}}
    body = {
        "start": [0.0] * 7, "object_pose": POSE, "tsrs": [tsr] * 4, "target": mesh,
        "obstacles": [mesh] + [box] * 7, "gripper": {"max_opening": 0.08, "finger_depth": 0.04},
        "template_options": {"clearance": 0.01, "side": True, "top": True, "bottom": False,
                             "include_flipped": True, "box_faces": ["+x"]},
        "sampler": "uniform", "seed": 1,
        "options": {"time_budget": 1.0, "n_grasps": 5, "pregrasp_offset": 0.1,
                    "planning_time_per_goal": 0.5, "goal_retries": 2},
    }  # fmt: skip
    decode_request(PlanRequest, json.dumps(body).encode(), limits, dof=7)
    grasps = {"object_pose": POSE, "tsrs": [tsr] * 4, "n": 3, "sampler": "uniform", "seed": 1}
    decode_request(GraspsRequest, json.dumps(grasps).encode(), limits)
    full = Limits()
    poses = {"poses": [POSE] * full.max_poses_per_request}
    assert len(decode_request(ReachabilityRequest, json.dumps(poses).encode(), full).poses) == 10_000


def _chunks(n: int) -> Iterator[bytes]:
    body = json.dumps({"pose": POSE, "pad": "x" * n}).encode()
    for i in range(0, len(body), 512):
        yield body[i : i + 512]


def test_an_oversized_chunked_body_is_413_on_every_route(small_limits_client: TestClient) -> None:
    for op in ("reachability", "grasps", "ik", "plan", "motion"):
        r = small_limits_client.post(
            f"/v1/robots/panda/{op}", content=_chunks(4096), headers={"content-type": "application/json"}
        )
        assert r.status_code == 413, (op, r.text)
        assert r.json()["bound"] == "max_body_bytes"


def _mesh(indices: list[int]) -> dict[str, object]:
    return {
        "type": "mesh",
        "pose": POSE,
        "vertices": [{"x": 0.0, "y": 0.0, "z": 0.0}, {"x": 0.1, "y": 0.0, "z": 0.0}, {"x": 0.0, "y": 0.1, "z": 0.0}],  # noqa: E501  # one mesh literal reads best on one line
        "triangles": [{"vertex_indices": [0, 1, 2]}, {"vertex_indices": indices}],
    }


def test_a_vertex_index_past_int64_is_422(client: TestClient) -> None:
    huge = [0, 1, 2**63]
    plan = {**TEMPLATE, "sampler": "uniform"}
    for body, pointer in [
        ({**plan, "obstacles": [_mesh(huge)]}, "/obstacles/0/triangles/1/vertex_indices"),
        ({**plan, "target": _mesh(huge)}, "/target/triangles/1/vertex_indices"),
        ({**plan, "target": _mesh([0, 1, 3])}, "/target/triangles/1/vertex_indices"),
    ]:
        r = client.post("/v1/robots/panda/plan", json=body)
        assert r.status_code == 422, r.text
        assert r.json()["field"] == pointer


def test_the_target_does_not_count_as_an_obstacle(client: TestClient) -> None:
    """256 obstacles (the default max_obstacles) plus an object template: the template is the target."""
    far = {"position": {"x": 3.0, "y": 3.0, "z": 0.0}, "orientation": {"x": 0, "y": 0, "z": 0, "w": 1}}
    sphere = {"type": "sphere", "pose": far, "radius": 0.01}
    body = {**TEMPLATE, "sampler": "uniform", "obstacles": [sphere] * 256, "options": {"time_budget": 0.3}}
    r = client.post("/v1/robots/panda/plan", json=body)
    assert r.status_code == 200, r.text
    r = client.post("/v1/robots/panda/plan", json={**body, "obstacles": [sphere] * 257})
    assert r.status_code == 413 and r.json()["got"] == 257, r.text


def test_unknown_paths_and_methods_are_useful_problems(client: TestClient) -> None:
    r = client.get("/v1/nothing")
    assert r.status_code == 404 and r.headers["content-type"] == PROBLEM
    assert r.json()["detail"] != r.json()["title"] and "/v1/robots" in r.json()["detail"]
    r = client.delete("/v1/robots")
    assert r.status_code == 405 and r.headers["content-type"] == PROBLEM
    assert "DELETE" in r.json()["detail"] and "GET" in r.json()["detail"]


def test_a_trailing_slash_is_a_404_naming_the_path_never_a_redirect(client: TestClient) -> None:
    r = client.get("/v1/robots/", headers={"host": "evil.example"}, follow_redirects=False)
    assert r.status_code == 404 and "location" not in r.headers
    assert r.headers["content-type"] == PROBLEM
    assert "did you mean /v1/robots " in r.json()["detail"]
    r = client.post("/v1/robots/panda/ik/", json={"pose": POSE}, follow_redirects=False)
    assert r.status_code == 404 and "/v1/robots/panda/ik" in r.json()["detail"]


def test_a_mesh_flood_lists_its_first_issues_and_counts_all(client: TestClient) -> None:
    """60,000 empty mesh vertices (within max_mesh_vertices): 180,000 issues, counted by the vetting
    process's mesh_wire without pydantic making each one; the problem lists the first 20."""
    mesh = {
        "type": "mesh",
        "pose": POSE,
        "vertices": [{}] * 60_000,
        "triangles": [{"vertex_indices": [0, 1, 2]}],
    }
    _, r = _post(client, "plan", json.dumps({**TEMPLATE, "obstacles": [mesh]}).encode())
    assert r.status_code == 422, r.text[:500]
    problem = r.json()
    assert problem["errors_total"] == 180_000 and len(problem["errors"]) == 20
    assert [e["pointer"] for e in problem["errors"][:4]] == [
        "/obstacles/0/mesh/vertices/0/x",
        "/obstacles/0/mesh/vertices/0/y",
        "/obstacles/0/mesh/vertices/0/z",
        "/obstacles/0/mesh/vertices/1/x",
    ]
