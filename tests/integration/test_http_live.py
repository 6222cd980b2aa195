"""HTTP against live ``gmmgrasp serve`` processes, through the generated client (client/)."""

from __future__ import annotations

import httpx
import numpy as np
import pytest
from gmmgrasp_client import Client
from gmmgrasp_client.api.grasps import sample_grasps
from gmmgrasp_client.api.health import livez, metrics, readyz
from gmmgrasp_client.api.kinematics import solve_ik
from gmmgrasp_client.api.reachability import query_reachability
from gmmgrasp_client.api.robots import get_robot, list_robots
from gmmgrasp_client.models import (
    CylinderObject,
    GraspsRequest,
    GraspsResponse,
    IKRequest,
    IKResponse,
    Pose,
    Problem,
    Quaternion,
    ReachabilityRequest,
    ReachabilityResponse,
    RobotInfo,
    RobotList,
    Vector3,
)
from scipy.spatial.transform import Rotation
from service_harness import Deployment

from gmmgrasp.kinematics import kinematics_for
from gmmgrasp.robots import load_robot

pytestmark = pytest.mark.integration

DOWN = Quaternion(x=1.0, y=0.0, z=0.0, w=0.0)


@pytest.fixture(scope="module")
def api(http_url: str) -> Client:
    return Client(base_url=http_url, timeout=httpx.Timeout(30.0), raise_on_unexpected_status=True)


def _pose(T: np.ndarray) -> Pose:
    x, y, z, w = (float(v) for v in Rotation.from_matrix(T[:3, :3]).as_quat())
    p = T[:3, 3]
    return Pose(
        position=Vector3(x=float(p[0]), y=float(p[1]), z=float(p[2])), orientation=Quaternion(x, y, z, w)
    )


def test_health(api: Client) -> None:
    live = livez.sync(client=api)
    assert live is not None and live.status == "ok"
    ready = readyz.sync_detailed(client=api)
    assert ready.status_code == 200


def test_robots(api: Client) -> None:
    robots = list_robots.sync(client=api)
    assert isinstance(robots, RobotList)
    names = [r.name for r in robots.robots]
    assert "panda" in names
    info = get_robot.sync(robot="panda", client=api)
    assert isinstance(info, RobotInfo)
    assert info.joint_names == list(load_robot("panda").joint_names)
    assert info.table is not None and info.table.file == "panda.npz"
    missing = get_robot.sync(robot="no_such_robot", client=api)
    assert isinstance(missing, Problem)
    assert missing.status == 404 and missing.type_ == "urn:gmmgrasp:problem:unknown-robot"


def test_ik_against_fk(api: Client) -> None:
    robot = load_robot("panda")
    kin = kinematics_for(robot)
    rng = np.random.default_rng(9)
    for _ in range(3):
        T = kin.fk(rng.uniform(robot.lower, robot.upper))
        result = solve_ik.sync(robot="panda", client=api, body=IKRequest(pose=_pose(T), random_seed=4))
        assert isinstance(result, IKResponse) and result.success
        T_got = kin.fk(np.array(result.positions))
        assert np.linalg.norm(T_got[:3, 3] - T[:3, 3]) <= 1e-3


def test_reachability(api: Client) -> None:
    poses = [Pose(position=Vector3(x=0.45, y=y, z=0.3), orientation=DOWN) for y in (-0.1, 0.0, 0.1)]
    poses.append(Pose(position=Vector3(x=3.0, y=0.0, z=0.3), orientation=DOWN))  # out of reach
    result = query_reachability.sync(robot="panda", client=api, body=ReachabilityRequest(poses=poses))
    assert isinstance(result, ReachabilityResponse)
    assert len(result.probability) == 4
    assert result.in_workspace[-1] is False and result.probability[-1] == 0.0
    assert all(0.0 <= p <= 1.0 for p in result.probability)
    bad = query_reachability.sync(
        robot="panda",
        client=api,
        body=ReachabilityRequest(
            poses=[Pose(position=Vector3(x=0.4, y=0.0, z=0.3), orientation=Quaternion(0.0, 0.0, 0.0, 0.0))]
        ),
    )
    assert isinstance(bad, Problem) and bad.status == 422


def test_grasps(api: Client) -> None:
    body = GraspsRequest(
        object_pose=Pose(position=Vector3(x=0.45, y=0.0, z=0.3), orientation=Quaternion(0.0, 0.0, 0.0, 1.0)),
        object_=CylinderObject(radius=0.033, height=0.115),
        n=25,
        seed=1,
    )
    result = sample_grasps.sync(robot="panda", client=api, body=body)
    assert isinstance(result, GraspsResponse), result
    assert len(result.grasps) == 25
    probs = [g.probability for g in result.grasps]
    assert probs == sorted(probs, reverse=True)


def test_every_replica_answers(deployment: Deployment) -> None:
    for url in deployment.http_urls:
        r = httpx.get(f"{url}/v1/robots/panda", timeout=10.0)
        assert r.status_code == 200 and r.json()["name"] == "panda"


def test_metrics_count_requests(api: Client) -> None:
    # Behind a round-robin proxy /metrics may come from another replica than one /livez call reached:
    # a few calls reach every replica of a small deployment.
    for _ in range(8):
        livez.sync(client=api)
    r = metrics.sync_detailed(client=api)
    text = r.content.decode()
    assert 'route="livez"' in text and "gmmgrasp_tables_loaded" in text
