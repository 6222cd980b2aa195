"""The Zenoh adapter on loopback: queryables, reply_err problems, pub/sub results, liveliness, status."""

from __future__ import annotations

import json
import queue
import time
from collections.abc import Callable

import numpy as np
import zenoh

from gmmgrasp.bus import keys
from gmmgrasp.bus.config import zenoh_config
from gmmgrasp.bus.service import ZenohBus
from gmmgrasp.pools import WorkPools
from gmmgrasp.registry import Registry
from gmmgrasp.robots import load_robot
from gmmgrasp.schemas import IKResponse, RobotInfo, RobotList, TableStatus
from gmmgrasp.settings import Settings

ORIGIN = {"x": 0.0, "y": 0.0, "z": 0.0}


def _one(session: zenoh.Session, key: str, payload: bytes | str | None = None) -> zenoh.Reply:
    replies = list(session.get(key, payload=payload, timeout=5.0))
    assert len(replies) == 1, f"{key}: expected one reply, got {len(replies)}"
    return replies[0]


def _ok(session: zenoh.Session, key: str) -> zenoh.Sample:
    """The one reply to ``key``, which must be a success."""
    reply = _one(session, key)
    assert reply.ok is not None, reply.err and reply.err.payload.to_string()
    return reply.ok


def test_robots_and_info(peer: zenoh.Session) -> None:
    reply = _one(peer, keys.ROBOTS)
    assert reply.ok is not None
    assert [r.name for r in RobotList.model_validate_json(reply.ok.payload.to_bytes()).robots] == ["panda"]
    info = RobotInfo.model_validate_json(_ok(peer, keys.operation("panda", "info")).payload.to_bytes())
    assert info.joint_names == list(load_robot("panda").joint_names)


def test_ik_query_matches_fk(peer: zenoh.Session, bus: ZenohBus) -> None:
    kin = bus.registry.get("panda").kinematics
    robot = load_robot("panda")
    q_true = np.random.default_rng(5).uniform(robot.lower, robot.upper)
    T = kin.fk(q_true)
    from scipy.spatial.transform import Rotation

    x, y, z, w = Rotation.from_matrix(T[:3, :3]).as_quat()
    request = {
        "pose": {
            "position": dict(zip("xyz", map(float, T[:3, 3]), strict=True)),
            "orientation": {"x": x, "y": y, "z": z, "w": w},
        },
        "random_seed": 3,
    }
    reply = _one(peer, keys.operation("panda", "ik"), json.dumps(request))
    assert reply.ok is not None, reply.err and reply.err.payload.to_string()
    assert reply.ok.encoding == zenoh.Encoding.APPLICATION_JSON
    body = IKResponse.model_validate_json(reply.ok.payload.to_bytes())
    assert body.success
    T_got = kin.fk(np.array(body.positions))
    assert np.linalg.norm(T_got[:3, 3] - T[:3, 3]) <= 1e-3


def test_bad_payloads_reply_err_with_the_problem_json(peer: zenoh.Session) -> None:
    cases: list[tuple[bytes | str | None, str]] = [
        (b"{not json", ""),  # RFC 6901: the whole payload
        (
            json.dumps(
                {
                    "pose": {
                        "position": {"x": 0, "y": 0, "z": 0},
                        "orientation": {"x": 0, "y": 0, "z": 0, "w": 0},
                    }
                }
            ),
            "/pose/orientation",
        ),
        (None, ""),
    ]
    for payload, pointer in cases:
        reply = _one(peer, keys.operation("panda", "ik"), payload)
        assert reply.err is not None
        assert str(reply.err.encoding) == keys.PROBLEM_ENCODING
        problem = json.loads(reply.err.payload.to_bytes())
        assert problem["status"] == 422 and problem["type"] == "urn:gmmgrasp:problem:invalid-input"
        assert problem["field"] == pointer, problem


def test_pubsub_request_gets_its_result(peer: zenoh.Session) -> None:
    results: queue.Queue[zenoh.Sample] = queue.Queue()
    with peer.declare_subscriber(keys.result("panda", "*"), results.put):
        time.sleep(0.3)  # let the subscription propagate to the service
        peer.put(keys.request("panda", "info", "req-1"), b"")
        peer.put(keys.request("panda", "nope", "req-2"), b"{}")
        got: dict[str, zenoh.Sample] = {}
        deadline = time.monotonic() + 5.0
        while len(got) < 2 and time.monotonic() < deadline:
            try:
                s = results.get(timeout=0.5)
            except queue.Empty:
                continue
            got[str(s.key_expr).rsplit("/", 1)[-1]] = s
    assert str(got["req-1"].encoding) == keys.JSON_ENCODING
    assert RobotInfo.model_validate_json(got["req-1"].payload.to_bytes()).name == "panda"
    assert str(got["req-2"].encoding) == keys.PROBLEM_ENCODING
    assert json.loads(got["req-2"].payload.to_bytes())["status"] == 422


def test_liveliness_and_table_status(peer: zenoh.Session, bus: ZenohBus) -> None:
    tokens = [str(r.ok.key_expr) for r in peer.liveliness().get("gmmgrasp/v1/**", timeout=2.0) if r.ok]
    assert keys.liveliness(bus.zid) in tokens
    assert keys.robot_liveliness("panda", bus.zid) in tokens
    status = TableStatus.model_validate_json(_ok(peer, keys.table("panda")).payload.to_bytes())
    assert status.robot == "panda" and status.loaded is False and status.service_id == bus.zid
    published: queue.Queue[zenoh.Sample] = queue.Queue()
    with peer.declare_subscriber(keys.table("panda"), published.put):
        sample = published.get(timeout=3.0)  # the bus republishes every 0.2 s in this fixture
    assert TableStatus.model_validate_json(sample.payload.to_bytes()).robot == "panda"


def test_close_undeclares_everything(bus_registry: Registry, free_port: Callable[[], int]) -> None:
    port, watcher_port = free_port(), free_port()
    settings = Settings(
        robots=["panda"],
        require_tables=False,
        zenoh_listen=[f"tcp/127.0.0.1:{port}"],
        zenoh_connect=[f"tcp/127.0.0.1:{watcher_port}"],
    )
    pools = WorkPools(settings.pools)
    with zenoh.open(zenoh_config("peer", listen=[f"tcp/127.0.0.1:{watcher_port}"])) as watcher:
        bus = ZenohBus(settings, bus_registry, pools).start()
        token = keys.liveliness(bus.zid)

        def alive() -> bool:
            return token in [str(r.ok.key_expr) for r in watcher.liveliness().get(token, timeout=1.0) if r.ok]

        deadline = time.monotonic() + 5.0
        while not alive() and time.monotonic() < deadline:
            time.sleep(0.05)
        assert alive()
        bus.close()
        assert not bus.is_up
        deadline = time.monotonic() + 5.0
        while alive() and time.monotonic() < deadline:
            time.sleep(0.05)
        assert not alive()
        bus.close()  # idempotent
    pools.shutdown()
