"""HTTP against live ``gmmgrasp serve`` processes, through the generated client (client/).

Every answer the client gets is checked against openapi.yaml (``openapi_check.AnswerCheck``, an httpx
response hook), and the last test requires that every operation of the document answered 2xx here.
"""

from __future__ import annotations

import re

import httpx
import numpy as np
import pytest
from gmmgrasp_client import AuthenticatedClient, Client
from gmmgrasp_client.api.grasps import sample_grasps
from gmmgrasp_client.api.health import livez, metrics, readyz
from gmmgrasp_client.api.kinematics import solve_ik
from gmmgrasp_client.api.planning import place_base, plan_grasp, plan_motion
from gmmgrasp_client.api.reachability import query_reachability
from gmmgrasp_client.api.robots import (
    get_robot,
    get_robot_model_file,
    get_robot_urdf,
    get_table_voxels,
    list_robots,
)
from gmmgrasp_client.models import (
    BasePlacementRequest,
    BasePlacementResponse,
    BoxObstacle,
    BoxRegion,
    BoxSize,
    CylinderObject,
    GraspsRequest,
    GraspsResponse,
    IKRequest,
    IKResponse,
    Interval,
    JointGoal,
    MotionOptionsWire,
    MotionRequest,
    MotionResponse,
    PlanRequest,
    PlanResponse,
    Pose,
    PoseGoal,
    Problem,
    Quaternion,
    ReachabilityRequest,
    ReachabilityResponse,
    RobotInfo,
    RobotList,
    SphereObstacle,
    Vector3,
    VoxelTable,
)
from openapi_check import AnswerCheck
from scipy.spatial.transform import Rotation
from service_harness import Deployment, api_headers

from gmmgrasp.kinematics import kinematics_for
from gmmgrasp.planning import tcp_pose_pinocchio
from gmmgrasp.robots import load_robot

pytestmark = pytest.mark.integration

DOWN = Quaternion(x=1.0, y=0.0, z=0.0, w=0.0)
IDENTITY = Quaternion(x=0.0, y=0.0, z=0.0, w=1.0)
CHECK = AnswerCheck()


@pytest.fixture(scope="module")
def api(http_url: str) -> Client | AuthenticatedClient:
    key = api_headers().get("Authorization", "").removeprefix("Bearer ")
    hooks = {"event_hooks": {"response": [CHECK]}}
    if key:  # an external deployment that requires API keys
        return AuthenticatedClient(
            base_url=http_url,
            token=key,
            timeout=httpx.Timeout(30.0),
            raise_on_unexpected_status=True,
            httpx_args=hooks,
        )
    return Client(
        base_url=http_url, timeout=httpx.Timeout(30.0), raise_on_unexpected_status=True, httpx_args=hooks
    )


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


def test_robot_model_and_voxels(api: Client) -> None:
    urdf = get_robot_urdf.sync_detailed(robot="panda", client=api)
    assert urdf.status_code == 200 and b"<robot" in urdf.content
    mesh = re.search(rb'filename="package://([^"]+)"', urdf.content)
    assert mesh, "the panda URDF references meshes"
    path = mesh.group(1).decode()
    file = get_robot_model_file.sync_detailed(robot="panda", path=path, client=api)
    assert file.status_code == 200 and len(file.content) > 100, path
    voxels = get_table_voxels.sync(robot="panda", client=api)
    assert isinstance(voxels, VoxelTable) and len(voxels.voxels) == len(voxels.r_v) > 0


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
        object_=CylinderObject(type_="cylinder", radius=0.033, height=0.115),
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
        r = httpx.get(f"{url}/v1/robots/panda", headers=api_headers(), timeout=10.0)
        assert r.status_code == 200 and r.json()["name"] == "panda"


def test_metrics_count_requests(api: Client) -> None:
    # Behind a round-robin proxy /metrics may come from another replica than one /livez call reached:
    # a few calls reach every replica of a small deployment.
    for _ in range(8):
        livez.sync(client=api)
    r = metrics.sync_detailed(client=api)
    text = r.content.decode()
    assert 'route="livez"' in text and "gmmgrasp_tables_loaded" in text


def test_motion_to_joint_and_pose_goals(api: Client) -> None:
    robot = load_robot("panda")
    q_goal = [0.3, 0.2, 0.0, -2.0, 0.0, 2.2, 1.1]
    T_far = np.eye(4)
    T_far[0, 3] = 1.5
    far = SphereObstacle(type_="sphere", pose=_pose(T_far), radius=0.05, name="far")
    body = MotionRequest(goal=JointGoal(type_="joints", positions=q_goal), obstacles=[far])
    result = plan_motion.sync(robot="panda", client=api, body=body)
    assert isinstance(result, MotionResponse) and result.success, result
    assert result.trajectory is not None
    points = result.trajectory.points
    np.testing.assert_allclose(points[0].positions, robot.home, atol=1e-12)
    np.testing.assert_allclose(points[-1].positions, q_goal, atol=1e-12)
    assert np.all(np.diff([p.time_from_start for p in points]) > 0.0)
    T_goal = tcp_pose_pinocchio(robot, np.array(q_goal))
    body = MotionRequest(
        goal=PoseGoal(type_="pose", pose=_pose(T_goal), position_tolerance=0.002),
        options=MotionOptionsWire(time_budget=1.0),
    )
    result = plan_motion.sync(robot="panda", client=api, body=body)
    assert isinstance(result, MotionResponse) and result.success, result
    assert result.trajectory is not None
    T = tcp_pose_pinocchio(robot, np.array(result.trajectory.points[-1].positions))
    assert np.linalg.norm(T[:3, 3] - T_goal[:3, 3]) <= 0.002
    T_far[0, 3] = 2.0  # out of reach: a reason, not an error
    body = MotionRequest(goal=PoseGoal(type_="pose", pose=_pose(T_far)))
    result = plan_motion.sync(robot="panda", client=api, body=body)
    assert isinstance(result, MotionResponse) and not result.success and result.reason == "ik_failed"


def test_motion_bad_bodies_are_problems(http_url: str) -> None:
    url = f"{http_url}/v1/robots/panda/motion"
    joints = {"type": "joints", "positions": [0.0] * 7}
    cases = [
        ({"goal": {"positions": [0.0] * 7}}, 422, "/goal"),  # no goal type
        ({"goal": joints | {"positions": [0.0] * 6}}, 422, "/goal/positions"),
        ({"goal": {"type": "tsrs", "tsrs": []}}, 422, "/goal/tsrs/tsrs"),
        ({"goal": joints, "options": {"time_budget": 1000.0}}, 413, "max_plan_time"),
        (
            {"goal": joints, "obstacles": [{"type": "sphere", "pose": {}, "radius": 1}] * 300},
            413,
            "max_obstacles",
        ),
    ]
    for body, status, field in cases:
        r = httpx.post(url, json=body, headers=api_headers(), timeout=30.0)
        assert r.status_code == status and r.headers["content-type"] == "application/problem+json", r.text
        problem = r.json()
        where = problem.get("field") or problem["errors"][0]["pointer"].removeprefix("/body")
        assert where.startswith(field), problem


def test_plan_the_readme_grasp(api: Client) -> None:
    table = BoxObstacle(
        type_="box",
        name="table",
        pose=Pose(position=Vector3(x=0.5, y=0.0, z=0.1), orientation=IDENTITY),
        size=BoxSize(x=0.6, y=1.0, z=0.085),
    )
    body = PlanRequest(
        object_pose=Pose(position=Vector3(x=0.5, y=0.0, z=0.2), orientation=IDENTITY),
        object_=CylinderObject(type_="cylinder", radius=0.033, height=0.115),
        obstacles=[table],
    )
    result = plan_grasp.sync(robot="panda", client=api, body=body)
    assert isinstance(result, PlanResponse) and result.success, result
    assert result.trajectory is not None and len(result.trajectory.points) >= 2


def test_base_placement(api: Client) -> None:
    table = BoxObstacle(
        type_="box",
        name="table",
        pose=Pose(position=Vector3(x=0.2, y=0.0, z=0.375), orientation=IDENTITY),
        size=BoxSize(x=0.6, y=1.0, z=0.75),
    )
    body = BasePlacementRequest(
        object_pose=Pose(position=Vector3(x=0.0, y=0.0, z=0.8085), orientation=IDENTITY),
        object_=CylinderObject(type_="cylinder", radius=0.033, height=0.115),
        region=BoxRegion(type_="box", x=Interval(lower=-1.5, upper=1.5), y=Interval(lower=-1.5, upper=1.5)),
        floor_obstacles=[table],
    )
    result = place_base.sync(robot="panda", client=api, body=body)
    assert isinstance(result, BasePlacementResponse) and result.success, result
    assert result.placements


def test_every_operation_answered_as_documented(request: pytest.FixtureRequest) -> None:
    """Last in the module: every answer above was checked by CHECK; every operation must have been one."""
    here = [item for item in request.session.items if getattr(item, "module", None) is request.module]
    if len(here) < len([n for n in dir(request.module) if n.startswith("test_")]):
        pytest.skip("needs the whole module (the other tests make the calls)")
    missing = sorted(set(CHECK.operations()) - CHECK.answered())
    assert not missing, f"operations never answered 2xx through the Python client: {missing}"
    assert len(CHECK.seen) >= len(CHECK.operations())
