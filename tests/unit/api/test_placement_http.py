"""Base placement over HTTP in-process on the shipped tables: ranked and verified answers, reasons as 200s,
every bound a 413, malformed bodies a 422 naming the field."""

from __future__ import annotations

import copy
from collections.abc import Callable, Iterator
from typing import Any

import pytest
from fastapi.testclient import TestClient

from gmmgrasp import placement
from gmmgrasp.registry import Registry, load_registry
from gmmgrasp.settings import DEFAULT_TABLES_DIR, Limits

URL = "/v1/robots/panda/base-placement"
IDENTITY = {"x": 0.0, "y": 0.0, "z": 0.0, "w": 1.0}
TABLE = {
    "type": "box",
    "name": "table",
    "pose": {"position": {"x": 0.2, "y": 0.0, "z": 0.375}, "orientation": IDENTITY},
    "size": {"x": 0.6, "y": 1.0, "z": 0.75},
}
REQUEST: dict[str, Any] = {
    "object_pose": {"position": {"x": 0.0, "y": 0.0, "z": 0.8085}, "orientation": IDENTITY},
    "object": {"type": "cylinder", "radius": 0.033, "height": 0.115},
    "region": {"type": "box", "x": {"lower": -1.5, "upper": 1.5}, "y": {"lower": -1.5, "upper": 1.5}},
    "floor_obstacles": [TABLE],
}
LIMITS = Limits(
    max_obstacles=3,
    max_tsrs=2,
    max_region_vertices=5,
    max_placement_grasps=100,
    max_placement_bases=10_000,
    max_plan_time=5.0,
)


@pytest.fixture(scope="module")
def shipped_registry() -> Registry:
    """panda and ur5 on their shipped tables, the scoring kernel loaded as at the service's start-up (a
    cold compile would eat the first request's time budget)."""
    registry = load_registry(DEFAULT_TABLES_DIR, ["panda", "ur5"])
    for loaded in registry:
        assert loaded.table is not None
        placement.warm_up(loaded.table, build_lookup=False)  # voxels without lookup rows score exactly
    return registry


@pytest.fixture()
def placement_client(
    shipped_registry: Registry, client_factory: Callable[..., TestClient]
) -> Iterator[TestClient]:
    with client_factory(shipped_registry, limits=LIMITS) as c:
        yield c


def _with(**changes: Any) -> dict[str, Any]:
    body = copy.deepcopy(REQUEST)
    body.update(changes)
    return body


def test_ranked_verified_placements_and_the_score_grid(placement_client: TestClient) -> None:
    r = placement_client.post(URL, json=_with(options={"grid": True}, n=3))
    assert r.status_code == 200, r.text
    out = r.json()
    assert out["success"] is True and out["reason"] is None
    assert out["mobile_base_frame"] == "mobile_base" and out["mount_height"] == pytest.approx(0.45)
    assert len(out["placements"]) == 3
    best = out["placements"][0]
    assert best["verified"] is True
    v = best["verification"]
    assert len(v["goal"]) == 7 and v["candidate_index"] in [g["candidate_index"] for g in best["grasps"]]
    assert best["arm_base_pose"]["position"]["z"] == pytest.approx(0.45)
    assert 0.0 < best["score"] <= 1.0
    grid = out["grid"]
    n = grid["nx"] * grid["ny"]
    assert len(grid["score"]) == len(grid["yaw"]) == len(grid["free"]) == n
    assert False in grid["free"] and True in grid["free"]  # the table blocks some cells
    st = out["statistics"]
    rescored = min(st["free_bases"], placement.RESCORE_BASES)  # the lookup's best coarse bases again, exactly
    assert st["grasps"] == 64 and st["pairs_scored"] == 64 * (st["free_bases"] + rescored + st["fine_bases"])


def test_reasons_are_200s(placement_client: TestClient) -> None:
    empty = {"type": "box", "x": {"lower": 1.0, "upper": 1.0}, "y": {"lower": -1.0, "upper": 1.0}}
    under = {"type": "box", "x": {"lower": 0.0, "upper": 0.4}, "y": {"lower": -0.3, "upper": 0.3}}
    far = {
        "type": "polygon",
        "vertices": [{"x": 5.0, "y": 5.0}, {"x": 6.0, "y": 5.0}, {"x": 5.5, "y": 6.0}],
    }
    for region, reason in ((empty, "empty_region"), (under, "region_blocked"), (far, "out_of_reach")):
        r = placement_client.post(URL, json=_with(region=region))
        assert r.status_code == 200, r.text
        out = r.json()
        assert (out["success"], out["reason"], out["placements"]) == (False, reason, [])
        assert out["message"]


def test_a_tiny_budget_is_a_reason_too(placement_client: TestClient) -> None:
    r = placement_client.post(URL, json=_with(options={"time_budget": 1e-6}))
    assert r.status_code == 200, r.text
    assert (r.json()["success"], r.json()["reason"]) == (False, "time_budget_exceeded")


def test_a_robot_without_a_mobile_base_needs_footprint_and_mount_height(placement_client: TestClient) -> None:
    url = "/v1/robots/ur5/base-placement"
    r = placement_client.post(url, json=_with(options={"verify": False}))
    assert r.status_code == 422, r.text
    assert "footprint" in r.json()["detail"]
    body = _with(footprint={"type": "circle", "radius": 0.3}, mount_height=0.5, options={"verify": False})
    r = placement_client.post(url, json=body)
    assert r.status_code == 200, r.text
    assert r.json()["success"] is True and r.json()["mount_height"] == pytest.approx(0.5)


@pytest.mark.parametrize(
    ("changes", "bound"),
    [
        ({"region": {"type": "polygon", "vertices": [{"x": float(i), "y": float(i % 2)} for i in range(6)]}},
         "max_region_vertices"),
        ({"floor_obstacles": [TABLE, TABLE], "obstacles": [TABLE | {"type": "box"}] * 2}, "max_obstacles"),
        ({"options": {"n_grasps": 101}}, "max_placement_grasps"),
        ({"options": {"coarse_resolution": 5.0, "fine_resolution": 0.005, "refine": 100}},
         "max_placement_bases"),
        ({"options": {"time_budget": 6.0}}, "max_plan_time"),
        ({"region": {"type": "box", "x": {"lower": -20.0, "upper": 20.0}, "y": {"lower": -9, "upper": 9}}},
         "max_placement_bases"),
        ({"object": None, "tsrs": [{"T0_w": {"position": {"x": 0, "y": 0, "z": 0}, "orientation": IDENTITY},
                                    "Tw_e": {"position": {"x": 0, "y": 0, "z": 0}, "orientation": IDENTITY},
                                    "Bw": {}}] * 3}, "max_tsrs"),
    ],
)  # fmt: skip
def test_every_bound_is_a_413(placement_client: TestClient, changes: dict[str, Any], bound: str) -> None:
    r = placement_client.post(URL, json=_with(**changes))
    assert r.status_code == 413, r.text
    problem = r.json()
    assert problem["code"] == "limit-exceeded" and problem["bound"] == bound


@pytest.mark.parametrize("max_obstacles", [256, 300])
def test_the_obstacle_bound_counts_the_callers_obstacles_only(
    shipped_registry: Registry, client_factory: Callable[..., TestClient], max_obstacles: int
) -> None:
    """floor_obstacles and obstacles together up to the served max_obstacles reach the verification:
    the verification's own floor slab, base body and target are not the caller's (a fuzzed 1 + 255
    was a 413 with got 258), and a bound served above the collision layer's default of 256 holds in
    the verification too. One more is the 413 naming the caller's count."""
    # a long budget: on a loaded machine the verification of 256 obstacles took over 5 s to get there
    limits = LIMITS.model_copy(update={"max_obstacles": max_obstacles, "max_plan_time": 60.0})
    # tiny spheres inside the object: within the arm's reach at every verified base, touched by nothing
    inside = {"type": "sphere", "radius": 0.001, "pose": REQUEST["object_pose"]}
    n = max_obstacles - len(REQUEST["floor_obstacles"])
    with client_factory(shipped_registry, limits=limits) as client:
        # the whole budget: the refusal came from the verification's checker, so it must get that far
        r = client.post(URL, json=_with(obstacles=[inside] * n, n=1, options={"time_budget": 60.0}))
        assert r.status_code == 200, r.text
        assert r.json()["statistics"]["verified_bases"] >= 1, r.text[-600:]
        r = client.post(URL, json=_with(obstacles=[inside] * (n + 1), n=1))
        assert r.status_code == 413, r.text
        assert (r.json()["bound"], r.json()["got"]) == ("max_obstacles", max_obstacles + 1)


@pytest.mark.parametrize(
    ("changes", "field"),
    [
        ({"region": {"type": "box", "x": {"lower": 1.0, "upper": -1.0}, "y": {"lower": 0, "upper": 1}}},
         "/region/x"),
        ({"yaw": {"lower": 1.0, "upper": 0.0}}, "/yaw"),
        ({"region": {"type": "polygon", "vertices": [{"x": 0.0, "y": 0.0}, {"x": 1.0, "y": 0.0}]}}, "region"),
        ({"region": {"type": "circle"}}, "region"),
        ({"n": 0}, "n"),
        ({"options": {"combine": "sum"}}, "combine"),
        ({"mount_height": -0.1}, "mount_height"),
        ({"footprint": {"type": "circle", "radius": 0.0}}, "footprint"),
        ({"object_pose": {"position": {"x": 0, "y": 0, "z": 0}, "orientation": dict.fromkeys("xyzw", 0)}},
         "object_pose"),
        ({"tsrs": []}, "tsrs"),
        ({"colour": "red"}, "colour"),
    ],
)  # fmt: skip
def test_malformed_bodies_are_422s_naming_the_field(
    placement_client: TestClient, changes: dict[str, Any], field: str
) -> None:
    r = placement_client.post(URL, json=_with(**changes))
    assert r.status_code == 422, r.text
    assert field in r.text


def test_unknown_robot_is_a_404(placement_client: TestClient) -> None:
    r = placement_client.post("/v1/robots/nope/base-placement", json=REQUEST)
    assert r.status_code == 404
