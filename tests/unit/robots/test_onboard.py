"""``gmmgrasp new-robot`` drafts from the hand geometry; ``gmmgrasp check`` finds a misplaced TCP."""

from __future__ import annotations

from pathlib import Path

import pytest

from gmmgrasp.robots import example_robot_data_dir, load_robot
from gmmgrasp.robots.onboard import check_spec, draft_spec, write_draft

ERD = example_robot_data_dir()


def test_panda_draft_matches_the_shipped_spec(tmp_path: Path) -> None:
    draft = draft_spec(ERD / "panda_description" / "urdf" / "panda.urdf")
    shipped = load_robot("panda").spec
    spec = draft.spec
    assert spec.base_frame == shipped.base_frame and spec.tip_frame == shipped.tip_frame
    assert spec.joints == shipped.joints and spec.locked_joints == shipped.locked_joints
    assert spec.tcp.position == pytest.approx(shipped.tcp.position, abs=2e-3)  # 0.1029 vs 0.1034 m
    assert spec.tcp.orientation == pytest.approx([0.0, 0.0, 0.0, 1.0], abs=1e-6)
    assert spec.gripper.max_opening == pytest.approx(0.08, abs=2e-3)
    assert any(line.startswith("tcp: approach z = tip +z") for line in draft.reasons)
    write_draft(draft, tmp_path / "panda_drafted.toml")
    _, problems = check_spec(tmp_path / "panda_drafted.toml")
    assert [p for p in problems if p.level == "error"] == []


def test_flange_without_gripper() -> None:
    draft = draft_spec(ERD / "ur_description" / "urdf" / "ur5_robot.urdf")
    assert draft.spec.tip_frame == "tool0" and len(draft.spec.joints) == 6
    assert any("no gripper found" in line for line in draft.reasons)


def _panda_with(tmp_path: Path, tcp: str) -> Path:
    text = (Path(load_robot("panda").spec_path or "").read_text()).split("[tcp]")[0]
    path = tmp_path / "panda_moved.toml"
    path.write_text(text.replace('name = "panda"', 'name = "panda_moved"') + tcp)
    return path


@pytest.mark.parametrize(
    ("tcp", "expected"),
    [
        ("[tcp]\nposition = [0.0, 0.0, 0.0]\n", "the hand lies in front of the TCP"),
        # turned 90 degrees about z: y now runs along the fingers' width, not between them
        ("[tcp]\nposition = [0, 0, 0.1034]\norientation = [0, 0, 0.7071068, 0.7071068]\n", "no jaw beside"),
        ("[tcp]\nposition = [0, 0, 0.1034]\n[gripper]\nmax_opening = 0.12\n", "max_opening 0.12 m is wider"),
    ],
)
def test_check_explains_a_misplaced_tcp_in_one_line(tmp_path: Path, tcp: str, expected: str) -> None:
    _, problems = check_spec(_panda_with(tmp_path, tcp))
    errors = [str(p) for p in problems if p.level == "error"]
    assert any(expected in e for e in errors), errors
    assert all("\n" not in e for e in errors)


@pytest.mark.slow
def test_one_jaw_beside_a_fixed_one_on_the_wrist_link(tmp_path: Path) -> None:
    """SO-101: the fixed jaw is part of the wrist link and the moving jaw's centre lies off to its side;
    the approach is still the way both jaws point (tip -z) and they close along tip x."""
    draft = draft_spec(ERD / "so_arm_description" / "urdf" / "so101.urdf")
    assert any(line.startswith("tcp: approach z = tip -z") for line in draft.reasons), draft.reasons
    assert any("closing y = tip +x" in line for line in draft.reasons), draft.reasons
    write_draft(draft, tmp_path / "so101.toml")
    _, problems = check_spec(tmp_path / "so101.toml")
    assert [p for p in problems if p.level == "error"] == []
    assert any("5 arm joints" in str(p) for p in problems if p.level == "warning")  # 5 DOF: said so


@pytest.mark.slow
def test_an_arm_cut_from_a_whole_robot_takes_the_robots_srdf(tmp_path: Path) -> None:
    """talos_left_arm.urdf: talos.srdf (a free-flyer state with seven values, disabled pairs without
    which the wrist links always touch); V-shaped jaws: finger_depth as check measures the palm."""
    draft = draft_spec(ERD / "talos_data" / "robots" / "talos_left_arm.urdf")
    assert draft.spec.srdf is not None and draft.spec.srdf.endswith("srdf/talos.srdf")
    assert "home: SRDF state 'half_sitting', free of self-collision" in draft.reasons
    assert sum("not a random configuration" in line for line in draft.reasons) <= 1
    write_draft(draft, tmp_path / "talos_left_arm.toml")
    _, problems = check_spec(tmp_path / "talos_left_arm.toml")
    assert [str(p) for p in problems] == []
