"""Robot specs load into reduced models with the right joints, frames, limits and hashes."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

from gmmgrasp.errors import RobotSpecError, UnknownFrameError, UnknownJointError, UnknownRobotError
from gmmgrasp.robots import Robot, available_robots, load_robot


def test_shipped_robots_listed() -> None:
    assert {"panda", "baxter_left", "ur5"} <= set(available_robots())


def test_dof_and_joint_order(any_robot: Robot) -> None:
    assert any_robot.model.nq == any_robot.dof == len(any_robot.spec.joints)
    assert list(any_robot.joint_names) == any_robot.spec.joints
    assert any_robot.lower.shape == any_robot.upper.shape == (any_robot.dof,)
    assert np.all(any_robot.lower < any_robot.upper)
    assert any_robot.within_limits(any_robot.home[None])[0]
    assert len(any_robot.model_hash) == 64


def test_panda_tcp_offset(panda: Robot) -> None:
    data = panda.model.createData()
    pin.framesForwardKinematics(panda.model, data, panda.home)
    hand = data.oMf[panda.frame_id("panda_hand")]
    tcp = data.oMf[panda.tcp_frame_id]
    # The TCP sits 0.1034 m along the hand's z axis, same orientation.
    np.testing.assert_allclose(tcp.translation, hand.translation + 0.1034 * hand.rotation[:, 2], atol=1e-12)
    np.testing.assert_allclose(tcp.rotation, hand.rotation, atol=1e-12)


def test_unknown_robot_lists_valid_names() -> None:
    with pytest.raises(UnknownRobotError) as info:
        load_robot("pandaa")
    assert "panda" in info.value.valid
    assert "valid robots: " in str(info.value)


def test_unknown_frame_lists_valid_names(panda: Robot) -> None:
    with pytest.raises(UnknownFrameError) as info:
        panda.frame_id("no_such_frame")
    assert "panda_hand" in info.value.valid


def test_unknown_joint(panda: Robot) -> None:
    with pytest.raises(UnknownJointError):
        panda.joint_index("elbow")


def _write_spec(tmp_path: Path, **overrides: str) -> Path:
    fields = {
        "name": '"mini_panda"',
        "urdf": '"example-robot-data:panda_description/urdf/panda.urdf"',
        "base_frame": '"panda_link0"',
        "tip_frame": '"panda_hand"',
        "joints": '["panda_joint1", "panda_joint2", "panda_joint3", "panda_joint4", "panda_joint5", '
        '"panda_joint6", "panda_joint7"]',
    }
    fields.update(overrides)
    path = tmp_path / "mini_panda.toml"
    path.write_text("\n".join(f"{k} = {v}" for k, v in fields.items()) + "\n")
    return path


def test_user_spec_file_loads(tmp_path: Path) -> None:
    robot = load_robot(_write_spec(tmp_path))
    assert robot.name == "mini_panda" and robot.dof == 7
    # Same URDF and joints, different spec (no TCP offset): a different model hash.
    assert robot.model_hash != load_robot("panda").model_hash


def test_user_spec_dir_is_searched(tmp_path: Path) -> None:
    _write_spec(tmp_path)
    assert load_robot("mini_panda", specs_dir=tmp_path).name == "mini_panda"


@pytest.mark.parametrize(
    ("override", "error"),
    [
        ({"tip_frame": '"nope"'}, UnknownFrameError),
        ({"joints": '["panda_joint1", "bogus"]'}, UnknownJointError),
        ({"urdf": '"missing.urdf"'}, RobotSpecError),
        ({"name": '"Bad Name"'}, RobotSpecError),
        ({"joints": '["panda_joint2", "panda_joint1"]'}, RobotSpecError),
    ],
)
def test_bad_specs_raise_clear_errors(tmp_path: Path, override: dict[str, str], error: type) -> None:
    with pytest.raises(error):
        load_robot(_write_spec(tmp_path, **override))


def test_invalid_toml(tmp_path: Path) -> None:
    path = tmp_path / "broken.toml"
    path.write_text("name = \n")
    with pytest.raises(RobotSpecError, match=r"broken\.toml"):
        load_robot(path)


def test_model_hash_leaves_out_what_tables_do_not_depend_on(tmp_path: Path) -> None:
    base = load_robot(_write_spec(tmp_path))
    query_time = load_robot(
        _write_spec(
            tmp_path,
            gripper="{ max_opening = 0.05, finger_depth = 0.02 }",
            home="[0.0, -0.5, 0.0, -2.0, 0.0, 1.5, 0.7]",
            description='"another text"',
            srdf='"example-robot-data:panda_description/srdf/panda.srdf"',
        )
    )
    assert query_time.model_hash == base.model_hash
    moved_tcp = load_robot(_write_spec(tmp_path, tcp="{ position = [0.0, 0.0, 0.1] }"))
    assert moved_tcp.model_hash != base.model_hash


def test_duplicate_frame_name_is_a_one_line_error(tmp_path: Path) -> None:
    # z1's fixed joint and its child link are both called gripperStator
    path = tmp_path / "z1.toml"
    path.write_text(
        'name = "z1"\nurdf = "example-robot-data:z1_description/urdf/z1.urdf"\nbase_frame = "link00"\n'
        'tip_frame = "gripperStator"\njoints = ["joint1", "joint2", "joint3", "joint4", "joint5", "joint6"]\n'
    )
    with pytest.raises(RobotSpecError) as err:
        load_robot(path)
    message = str(err.value)
    assert "\n" not in message
    assert "tip_frame 'gripperStator' names 2 frames" in message and "'link06'" in message


def test_specs_dir_from_the_environment(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    _write_spec(tmp_path)
    monkeypatch.setenv("GMMGRASP_ROBOT_SPECS_DIR", str(tmp_path))
    assert "mini_panda" in available_robots() and "panda" in available_robots()
    assert load_robot("mini_panda").name == "mini_panda"
