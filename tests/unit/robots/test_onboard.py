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
