"""The contract and the server agree: strict types, required tags, bounds from the settings, one error
shape for bodies that are not JSON, and the rules JSON Schema states (non-zero quaternion, object xor
tsrs) judged alike by a JSON Schema validator and by the service."""

from __future__ import annotations

import math
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest
import yaml  # type: ignore[import-untyped]  # PyYAML ships no type stubs
from fastapi.testclient import TestClient
from jsonschema import Draft202012Validator

from gmmgrasp.registry import Registry
from gmmgrasp.settings import Limits

ROOT = Path(__file__).resolve().parents[3]
PROBLEM = "application/problem+json"
POSE = {"position": {"x": 0.5, "y": 0.0, "z": 0.3}, "orientation": {"x": 1.0, "y": 0.0, "z": 0.0, "w": 0.0}}
CAN = {"type": "cylinder", "radius": 0.033, "height": 0.115}
TSR = {
    "T0_w": {"position": {"x": 0.0, "y": 0.0, "z": 0.0}, "orientation": {"x": 0, "y": 0, "z": 0, "w": 1}},
    "Tw_e": {"position": {"x": 0.0, "y": 0.0, "z": 0.1}, "orientation": {"x": 1, "y": 0, "z": 0, "w": 0}},
    "Bw": {"yaw": {"lower": -3.14, "upper": 3.14}},
}
#: A one-triangle mesh 0.6 m off the arm.
MESH = {
    "type": "mesh",
    "pose": {"position": {"x": 0.0, "y": 0.6, "z": 0.6}, "orientation": {"x": 0, "y": 0, "z": 0, "w": 1}},
    "vertices": [
        {"x": 0.0, "y": 0.0, "z": 0.0},
        {"x": 0.1, "y": 0.0, "z": 0.0},
        {"x": 0.0, "y": 0.1, "z": 0.0},
    ],
    "triangles": [{"vertex_indices": [0, 1, 2]}],
}
ROUTES = ["reachability", "grasps", "ik", "plan", "motion"]


def _validator(doc: dict[str, Any], name: str) -> Draft202012Validator:
    return Draft202012Validator({"$ref": f"#/components/schemas/{name}", "components": doc["components"]})


@pytest.mark.parametrize(
    ("route", "body", "pointer"),
    [
        (
            "reachability",
            {"poses": [{**POSE, "position": {"x": 0.5, "y": 0.0, "z": True}}]},
            "/poses/0/position/z",
        ),
        (
            "reachability",
            {"poses": [{**POSE, "position": {"x": "0.5", "y": 0.0, "z": 0.3}}]},
            "/poses/0/position/x",
        ),
        ("grasps", {"object_pose": POSE, "object": CAN, "n": "3"}, "/n"),
        ("grasps", {"object_pose": POSE, "object": CAN, "n": 3.5}, "/n"),
        ("grasps", {"object_pose": POSE, "object": CAN, "n": True}, "/n"),
        (
            "plan",
            {
                "object_pose": POSE,
                "object": CAN,
                "obstacles": [{**MESH, "triangles": [{"vertex_indices": [0, 1, "2"]}]}],
            },
            "/obstacles/0/mesh/triangles/0/vertex_indices/2",
        ),
        (
            "grasps",
            {"object_pose": POSE, "object": CAN, "template_options": {"side": "yes"}},
            "/template_options/side",
        ),
        ("ik", {"pose": POSE, "seed": [0, 0, 0, "1", 0, 0, 0]}, "/seed/3"),
        (
            "plan",
            {"object_pose": POSE, "object": CAN, "options": {"time_budget": "1"}},
            "/options/time_budget",
        ),
    ],
)
def test_no_coercion(table_client: TestClient, route: str, body: dict[str, Any], pointer: str) -> None:
    r = table_client.post(f"/v1/robots/panda/{route}", json=body)
    assert r.status_code == 422 and r.headers["content-type"] == PROBLEM, r.text
    assert [e["pointer"] for e in r.json()["errors"]] == [pointer]


def test_integers_are_accepted_for_floats(table_client: TestClient) -> None:
    pose = {"position": {"x": 0, "y": 0, "z": 1}, "orientation": {"x": 0, "y": 0, "z": 0, "w": 1}}
    assert table_client.post("/v1/robots/panda/reachability", json={"poses": [pose]}).status_code == 200


def test_numbers_without_a_fraction_are_integers_as_the_schema_reads_them(table_client: TestClient) -> None:
    """JSON Schema's ``integer`` takes ``3.0`` (and ``json.dumps(3.0)`` writes it): so does the service,
    as the same value as ``3``; ``3.5`` stays a 422 on both sides."""
    doc = table_client.get("/openapi.json").json()
    grasps = _validator(doc, "GraspsRequest")
    answers = {}
    for n, valid in [(3, True), (3.0, True), (3.5, False)]:
        body = {"object_pose": POSE, "object": CAN, "n": n, "seed": 7.0}
        assert grasps.is_valid(body) == valid, n
        r = table_client.post("/v1/robots/panda/grasps", json=body)
        assert r.status_code == (200 if valid else 422), (n, r.text)
        if valid:
            answers[n] = r.json()
    assert len(answers[3]["grasps"]) == 3 and answers[3.0] == answers[3]
    plan = _validator(doc, "PlanRequest")
    for indices, valid in [
        ([0, 1, 2], True),
        ([0.0, 1.0, 2.0], True),
        ([0, 1, 2.5], False),
        ([0, -1.0, 2], False),
    ]:
        obstacle = {**MESH, "triangles": [{"vertex_indices": indices}]}
        body = {"object_pose": POSE, "object": CAN, "obstacles": [obstacle], "options": {"time_budget": 0.3}}
        assert plan.is_valid(body) == valid, indices
        r = table_client.post("/v1/robots/panda/plan", json=body)
        assert r.status_code == (200 if valid else 422), (indices, r.text[:300])
        if not valid:
            assert r.json()["errors"][0]["message"] == "Input should be an integer >= 0", r.text


def test_a_box_has_positive_edges_and_the_schema_says_so(table_client: TestClient) -> None:
    doc = table_client.get("/openapi.json").json()
    motion = _validator(doc, "MotionRequest")
    goal = {"type": "joints", "positions": [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785]}
    for size, valid in [({"x": 0.1, "y": 0.1, "z": 0.1}, True), ({"x": 0.0, "y": 0.1, "z": 0.1}, False)]:
        box = {"type": "box", "pose": {**POSE, "position": {"x": 0.0, "y": 0.6, "z": 0.6}}, "size": size}
        body = {"goal": goal, "obstacles": [box], "options": {"time_budget": 0.3}}
        assert motion.is_valid(body) == valid, size
        r = table_client.post("/v1/robots/panda/motion", json=body)
        assert r.status_code == (200 if valid else 422), (size, r.text[:300])
        if not valid:
            assert r.json()["errors"][0]["pointer"] == "/obstacles/0/box/size/x", r.text


@pytest.mark.parametrize(
    ("route", "body", "pointer"),
    [
        ("grasps", {"object_pose": POSE, "object": {"radius": 0.03, "height": 0.1}}, "/object"),
        (
            "plan",
            {"object_pose": POSE, "object": CAN, "obstacles": [{"pose": POSE, "radius": 0.1}]},
            "/obstacles/0",
        ),
        ("motion", {"goal": {"positions": [0.0] * 7}}, "/goal"),
    ],
)
def test_the_tag_is_required_and_the_schema_says_so(
    table_client: TestClient, route: str, body: dict[str, Any], pointer: str
) -> None:
    r = table_client.post(f"/v1/robots/panda/{route}", json=body)
    assert r.status_code == 422, r.text
    assert r.json()["errors"][0]["pointer"] == pointer
    schemas = table_client.get("/openapi.json").json()["components"]["schemas"]
    for name in ("CylinderObject", "BoxObject", "BoxObstacle", "SphereObstacle", "CylinderObstacle",
                 "MeshObstacle", "JointGoal", "PoseGoal", "TSRGoal"):  # fmt: skip
        assert "type" in schemas[name]["required"], name
        assert "default" not in schemas[name]["properties"]["type"], name


@pytest.mark.parametrize("route", ROUTES)
def test_bodies_not_sent_as_json_are_415_everywhere(table_client: TestClient, route: str) -> None:
    url = f"/v1/robots/panda/{route}"
    for headers in (
        {"content-type": "text/plain"},
        {"content-type": "application/x-www-form-urlencoded"},
        {},
    ):
        r = table_client.post(url, content=b'{"poses": []}', headers=headers)
        assert r.status_code == 415 and r.headers["content-type"] == PROBLEM, (headers, r.text)
        assert r.json()["code"] == "unsupported-media-type"
    op = table_client.get("/openapi.json").json()["paths"][f"/v1/robots/{{robot}}/{route}"]["post"]
    assert PROBLEM in op["responses"]["415"]["content"]


@pytest.mark.parametrize("route", ROUTES)
@pytest.mark.parametrize("raw", [b"{not json", b"\xff\xfe\x00", b"[1, 2]", b"3", b""])
def test_undecodable_or_wrongly_typed_bodies_have_one_shape(
    table_client: TestClient, route: str, raw: bytes
) -> None:
    headers = {"content-type": "application/json; charset=utf-8"}
    r = table_client.post(f"/v1/robots/panda/{route}", content=raw, headers=headers)
    assert r.status_code == 422 and r.headers["content-type"] == PROBLEM, r.text
    problem = r.json()
    assert problem["code"] == "invalid-input" and problem["errors_total"] == 1
    assert [e["pointer"] for e in problem["errors"]] == [""]  # RFC 6901: the whole body
    assert problem["detail"].startswith("the body: ")


def test_any_non_zero_quaternion_is_a_rotation(table_client: TestClient) -> None:
    doc = table_client.get("/openapi.json").json()
    quaternion = _validator(doc, "Quaternion")
    for q, valid in [
        ({"x": 1e-300, "y": 0.0, "z": 0.0, "w": 0.0}, True),
        ({"x": 0.0, "y": 0.0, "z": 0.0, "w": 5e-324}, True),
        ({"x": 0, "y": 0.0, "z": -0.0, "w": 0}, False),
    ]:
        assert quaternion.is_valid(q) == valid, q
        body = {"poses": [{"position": {"x": 0.5, "y": 0.0, "z": 0.3}, "orientation": q}]}
        r = table_client.post("/v1/robots/panda/reachability", json=body)
        assert r.status_code == (200 if valid else 422), (q, r.text)


def test_object_xor_tsrs_as_the_schema_states_it(table_client: TestClient) -> None:
    doc = table_client.get("/openapi.json").json()
    for name, route in (("GraspsRequest", "grasps"), ("PlanRequest", "plan")):
        schema = _validator(doc, name)
        extra = {"options": {"time_budget": 0.3}} if route == "plan" else {"n": 2}
        cases: list[tuple[dict[str, object], bool]] = [
            ({"object": CAN}, True),
            ({"tsrs": [TSR]}, True),
            ({"object": CAN, "tsrs": None}, True),
            ({"object": CAN, "tsrs": [TSR]}, False),
            ({}, False),
            ({"object": None, "tsrs": None}, False),
        ]
        for members, valid in cases:
            body = {"object_pose": POSE, **members, **extra}
            assert schema.is_valid(body) == valid, (name, members)
            r = table_client.post(f"/v1/robots/panda/{route}", json=body)
            assert (r.status_code == 200) == valid, (route, members, r.status_code, r.text[:300])


BOUNDS = {  # (schema, property) -> (Limits setting, JSON Schema keyword)
    ("ReachabilityRequest", "poses"): ("max_poses_per_request", "maxItems"),
    ("GraspsRequest", "n"): ("max_grasps", "maximum"),
    ("GraspsRequest", "tsrs"): ("max_tsrs", "maxItems"),
    ("PlanRequest", "tsrs"): ("max_tsrs", "maxItems"),
    ("PlanRequest", "obstacles"): ("max_obstacles", "maxItems"),
    ("MotionRequest", "obstacles"): ("max_obstacles", "maxItems"),
    ("TSRGoal", "tsrs"): ("max_tsrs", "maxItems"),
    ("MeshObstacle", "vertices"): ("max_mesh_vertices", "maxItems"),
    ("MeshObstacle", "triangles"): ("max_mesh_triangles", "maxItems"),
    ("PlanOptionsWire", "time_budget"): ("max_plan_time", "maximum"),
    ("MotionOptionsWire", "time_budget"): ("max_plan_time", "maximum"),
}


def test_bounds_in_the_schema_are_the_served_settings(
    client_factory: Callable[..., TestClient], registry_with_table: Registry
) -> None:
    limits = Limits(max_poses_per_request=7, max_grasps=9, max_tsrs=3, max_obstacles=5,
                    max_mesh_vertices=11, max_mesh_triangles=13, max_plan_time=1.5)  # fmt: skip
    for served in (Limits(), limits):
        with client_factory(registry_with_table, limits=served) as c:
            schemas = c.get("/openapi.json").json()["components"]["schemas"]
        for (name, prop), (setting, keyword) in BOUNDS.items():
            assert schemas[name]["properties"][prop][keyword] == getattr(served, setting), (name, prop)
    with client_factory(registry_with_table, limits=limits) as c:
        r = c.post("/v1/robots/panda/grasps", json={"object_pose": POSE, "object": CAN, "n": 10})
        assert r.status_code == 413 and r.json()["bound"] == "max_grasps" and r.json()["limit"] == 9


def test_integer_bounds_are_exact(client: TestClient) -> None:
    seed = client.get("/openapi.json").json()["components"]["schemas"]["GraspsRequest"]["properties"]["seed"]
    assert seed["anyOf"][0]["maximum"] == 2**63 - 1
    assert (
        client.post("/v1/robots/panda/ik", json={"pose": POSE, "random_seed": 2**63 - 1}).status_code == 200
    )
    r = client.post("/v1/robots/panda/ik", json={"pose": POSE, "random_seed": 2**63})
    assert r.status_code == 422 and r.json()["errors"][0]["pointer"] == "/random_seed"


def test_document_declares_servers_license_and_tags(client: TestClient) -> None:
    doc = client.get("/openapi.json").json()
    assert doc["servers"] and doc["servers"][0]["url"].startswith("http://127.0.0.1:")
    assert doc["info"]["license"]["identifier"] == "BSD-3-Clause"
    declared = {t["name"] for t in doc["tags"]}
    used = {tag for item in doc["paths"].values() for op in item.values() for tag in op.get("tags", [])}
    assert used <= declared


def test_a_served_document_names_its_robots_and_bounds_joint_vectors_by_their_dofs(
    client: TestClient,
) -> None:
    """Served: panda (7 joints) and ur5 (6). The exported openapi.yaml (no robots) states neither."""
    doc = client.get("/openapi.json").json()
    for path, item in doc["paths"].items():
        for op in item.values():
            robot = [p for p in op.get("parameters", []) if p["in"] == "path" and p["name"] == "robot"]
            assert [p["schema"].get("enum") for p in robot] == (
                [["panda", "ur5"]] if "{robot}" in path else []
            )
    ik = _validator(doc, "IKRequest")
    for n, valid in [(5, False), (6, True), (7, True), (8, False)]:
        assert ik.is_valid({"pose": POSE, "seed": [0.0] * n}) == valid, n
        r = client.post(
            "/v1/robots/ur5/ik", json={"pose": POSE, "seed": [0.0] * n, "options": {"max_restarts": 0}}
        )
        assert (r.status_code == 422) == (n != 6), (n, r.text[:300])  # ur5: exactly 6 (the rest: described)
    exported = yaml.safe_load((ROOT / "openapi.yaml").read_text())
    seed = exported["components"]["schemas"]["IKRequest"]["properties"]["seed"]["anyOf"][0]
    assert "minItems" not in seed and seed["maxItems"] == 64


def test_tsr_angles_within_a_full_turn_as_the_schema_states_it(table_client: TestClient) -> None:
    doc = table_client.get("/openapi.json").json()
    grasps = _validator(doc, "GraspsRequest")
    turn = 2 * math.pi
    for yaw, valid in [
        ({"lower": -turn - 1e-9, "upper": -turn + 1.0}, True),  # the service's own tolerance
        ({"lower": turn - 1.0, "upper": turn + 1e-9}, True),
        ({"lower": -turn - 2e-9, "upper": 0.0}, False),
        ({"lower": 0.0, "upper": 360.0}, False),  # degrees
    ]:
        body = {"object_pose": POSE, "tsrs": [{**TSR, "Bw": {"yaw": yaw}}], "n": 2, "sampler": "uniform"}
        assert grasps.is_valid(body) == valid, yaw
        r = table_client.post("/v1/robots/panda/grasps", json=body)
        assert r.status_code == (200 if valid else 422), (yaw, r.text[:300])


def test_a_gripper_override_is_at_most_half_a_metre_as_the_schema_states_it(table_client: TestClient) -> None:
    """Side grasps come in 4 mm levels over the finger depth: a 955 m finger made 417,801 TSRs (295 s,
    found by schemathesis as a read timeout); the bound keeps a template's TSRs to a few hundred."""
    doc = table_client.get("/openapi.json").json()
    grasps = _validator(doc, "GraspsRequest")
    for size, status in [(0.1, 200), (0.5, 413), (0.5000001, 422), (955.4, 422)]:
        gripper = {"max_opening": size, "finger_depth": size}
        body = {"object_pose": POSE, "object": CAN, "gripper": gripper, "n": 2}
        assert grasps.is_valid(body) == (status != 422), size
        r = table_client.post("/v1/robots/panda/grasps", json=body)
        assert r.status_code == status, (size, r.text[:300])
        if status == 413:  # documented (info.description): a template's TSRs count against max_tsrs
            assert r.json()["bound"] == "max_tsrs", r.text
        if status == 422:
            pointers = {e["pointer"] for e in r.json()["errors"]}
            assert pointers == {"/gripper/max_opening", "/gripper/finger_depth"}, r.text
