"""Base placement against live services: the generated client over HTTP, and Zenoh through the router and
peer to peer, on the deployment's small real table (voxels 0.3-0.6 m ahead of panda_link0)."""

from __future__ import annotations

import json
from typing import Any

import httpx
import numpy as np
import pytest
import zenoh
from gmmgrasp_client import AuthenticatedClient, Client
from gmmgrasp_client.api.planning import place_base
from gmmgrasp_client.models import BasePlacementRequest, BasePlacementResponse
from service_harness import api_headers

from gmmgrasp.kinematics import kinematics_for
from gmmgrasp.robots import load_robot
from gmmgrasp.schemas import BasePlacementResponse as WireResponse

pytestmark = pytest.mark.integration

TIMEOUT = 30.0  # [s] every call below is bounded
#: The can in the map: with the panda's base at the origin facing +x (arm base 0.15 m ahead, 0.45 m up)
#: it sits 0.45 m ahead of and 0.25 m above panda_link0, inside the small table's voxels.
REQUEST: dict[str, Any] = {
    "object_pose": {
        "position": {"x": 0.6, "y": 0.0, "z": 0.7},
        "orientation": {"x": 0, "y": 0, "z": 0, "w": 1},
    },
    "object": {"type": "cylinder", "radius": 0.033, "height": 0.115},
    "region": {"type": "box", "x": {"lower": -0.1, "upper": 0.1}, "y": {"lower": -0.1, "upper": 0.1}},
    "yaw": {"lower": -0.2, "upper": 0.2},
    "n": 3,
    "options": {"time_budget": 5.0, "coarse_resolution": 0.05},
}


def _check_verified(out: WireResponse) -> None:
    assert out.success, out.message
    best = out.placements[0]
    assert best.verified is True and best.verification is not None
    grasp = next(g for g in best.grasps if g.candidate_index == best.verification.candidate_index)
    # FK of the verified goal, moved into the map by the arm base pose, reaches the grasp
    T_base_tcp = kinematics_for(load_robot("panda")).fk(np.array(best.verification.goal))
    p, q = best.arm_base_pose["position"], best.arm_base_pose["orientation"]
    from scipy.spatial.transform import Rotation

    R = Rotation.from_quat([q["x"], q["y"], q["z"], q["w"]]).as_matrix()
    reached = R @ T_base_tcp[:3, 3] + [p["x"], p["y"], p["z"]]
    target = grasp.pose["position"]
    assert np.linalg.norm(reached - [target["x"], target["y"], target["z"]]) < 2e-3


def test_generated_client_places_the_base(http_url: str) -> None:
    key = api_headers().get("Authorization", "").removeprefix("Bearer ")
    client: Client | AuthenticatedClient = (
        AuthenticatedClient(base_url=http_url, token=key, timeout=httpx.Timeout(TIMEOUT))
        if key
        else Client(base_url=http_url, timeout=httpx.Timeout(TIMEOUT))
    )
    result = place_base.sync(robot="panda", client=client, body=BasePlacementRequest.from_dict(REQUEST))
    assert isinstance(result, BasePlacementResponse), result
    _check_verified(WireResponse.model_validate(result.to_dict()))
    far = REQUEST | {
        "region": {"type": "box", "x": {"lower": 5.0, "upper": 6.0}, "y": {"lower": 5.0, "upper": 6.0}}
    }
    result = place_base.sync(robot="panda", client=client, body=BasePlacementRequest.from_dict(far))
    assert isinstance(result, BasePlacementResponse)
    assert (result.success, result.reason) == (False, "out_of_reach")


def test_base_placement_over_zenoh(bus_session: zenoh.Session) -> None:
    key = "gmmgrasp/v1/panda/base-placement"
    replies = list(bus_session.get(key, payload=json.dumps(REQUEST), timeout=TIMEOUT))
    assert len(replies) == 1 and replies[0].ok is not None, replies and replies[0].err
    _check_verified(WireResponse.model_validate_json(replies[0].ok.payload.to_bytes()))
    many = REQUEST | {
        "region": {"type": "polygon", "vertices": [{"x": 0.01 * i, "y": 0.0} for i in range(65)]}
    }
    replies = list(bus_session.get(key, payload=json.dumps(many), timeout=TIMEOUT))
    assert len(replies) == 1 and replies[0].err is not None
    assert str(replies[0].err.encoding) == "application/problem+json"
    problem = json.loads(replies[0].err.payload.to_bytes())
    assert (problem["status"], problem["bound"]) == (413, "max_region_vertices")
