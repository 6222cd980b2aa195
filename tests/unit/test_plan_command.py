"""``gmmgrasp motion`` and ``gmmgrasp plan`` on MoveIt YAML (a MotionBenchMaker problem, a scene with every
object type), through typer's CliRunner: trajectory files re-validated independently, exit codes."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import yaml  # type: ignore[import-untyped]  # PyYAML ships no type stubs
from typer.testing import CliRunner

from gmmgrasp.cli import app
from gmmgrasp.collision import Scene, read_planning_scene
from gmmgrasp.planning import JointGoal, PoseGoal, tcp_pose_pinocchio, validate_motion
from gmmgrasp.planning.trajectory import JointTrajectory
from gmmgrasp.robots import Robot
from gmmgrasp.schemas import MotionResponse

DATA = Path(__file__).resolve().parents[1] / "data" / "mbm"
SCENE = DATA / "bookshelf_small_scene0001.yaml"
REQUEST = DATA / "bookshelf_small_request0001.yaml"

#: A scene with one collision object of each kind MoveIt has a shape for, in the flow and map styles.
EVERY_KIND = """
world:
  collision_objects:
    - id: table
      header: {frame_id: panda_link0}
      primitives: [{type: box, dimensions: [0.6, 1.0, 0.05]}]
      primitive_poses: [{position: [0.5, 0.0, -0.026], orientation: [0, 0, 0, 1]}]
    - id: can
      primitives: [{type: cylinder, dimensions: [0.12, 0.03]}]
      primitive_poses: [{position: {x: 0.45, y: -0.3, z: 0.06}, orientation: {x: 0, y: 0, z: 0, w: 1}}]
    - id: ball
      primitives: [{type: sphere, dimensions: [0.05]}]
      primitive_poses: [{position: [0.3, 0.35, 0.3], orientation: [0, 0, 0, 1]}]
    - id: wedge
      pose: {position: [0.6, 0.3, 0.0], orientation: [0, 0, 0, 1]}
      meshes:
        - vertices: [[0, 0, 0], [0.1, 0, 0], [0, 0.1, 0], [0, 0, 0.1]]
          triangles: [{vertex_indices: [0, 1, 2]}, {vertex_indices: [0, 1, 3]},
                      {vertex_indices: [0, 2, 3]}, {vertex_indices: [1, 2, 3]}]
      mesh_poses: [{position: [0, 0, 0], orientation: [0, 0, 0, 1]}]
"""

runner = CliRunner()
#: A budget the first plan of a fresh clone fits in (it compiles the grasp kernels); a plan found
#: sooner returns sooner.
SLOW = ["--time-budget", "10"]


def _trajectory(path: Path) -> JointTrajectory:
    data = json.loads(path.read_text())
    points = data["points"]
    return JointTrajectory(
        joint_names=tuple(data["joint_names"]),
        positions=np.array([p["positions"] for p in points]),
        velocities=np.array([p["velocities"] for p in points]),
        time_from_start=np.array([p["time_from_start"] for p in points]),
        waypoint_indices=np.array([0, len(points) - 1], dtype=np.int64),
        accelerations=np.array([p["accelerations"] for p in points]),
    )


def _mbm(panda: Robot) -> tuple[np.ndarray, np.ndarray]:
    request = yaml.safe_load(REQUEST.read_text())
    start = np.array(request["start_state"]["joint_state"]["position"][:7])
    joints = {c["joint_name"]: c["position"] for c in request["goal_constraints"][0]["joint_constraints"]}
    return start, np.array([joints[j] for j in panda.joint_names])


def test_motion_from_a_moveit_request_with_the_held_can(panda: Robot, tmp_path: Path) -> None:
    out = tmp_path / "motion.json"
    args = ["motion", "--robot", "panda", "--scene", str(SCENE), "--request", str(REQUEST), *SLOW]
    r = runner.invoke(app, [*args, "--target", "Can3", "--out", str(out)])
    assert r.exit_code == 0, r.output
    assert r.output.startswith("planned:") and f"wrote {out}" in r.output
    start, goal = _mbm(panda)
    traj = _trajectory(out)
    np.testing.assert_allclose(traj.positions[0], start, atol=1e-12)  # the request's arm joints
    np.testing.assert_allclose(traj.positions[-1], goal, atol=1e-12)
    obstacles = read_planning_scene(SCENE)
    can = next(ob for ob in obstacles if ob.name == "Can3")
    scene = Scene(tuple(ob for ob in obstacles if ob.name != "Can3"))
    report = validate_motion(panda, scene, start, traj, JointGoal(goal), target=can)
    assert report.valid, report.problems
    # the whole response as JSON instead of the summary
    r = runner.invoke(app, [*args, "--target", "Can3", "--json"])
    response = MotionResponse.model_validate_json(r.output)
    assert r.exit_code == 0 and response.success and response.goal == pytest.approx(goal.tolist())


def test_motion_to_a_pose_in_a_scene_of_every_kind(panda: Robot, tmp_path: Path) -> None:
    scene_path = tmp_path / "scene.yaml"
    scene_path.write_text(EVERY_KIND)
    obstacles = read_planning_scene(scene_path, base_frames=(panda.spec.base_frame,))
    assert sorted(type(ob).__name__ for ob in obstacles) == ["Box", "Cylinder", "Mesh", "Sphere"]
    out = tmp_path / "pose.json"
    start = ",".join(str(v) for v in panda.home)
    r = runner.invoke(
        app,
        [
            "motion", "--robot", "panda", "--scene", str(scene_path), "--start", start,
            "--goal-pose", "0.45,0.2,0.3,1,0,0,0", "--position-tolerance", "0.002", "--out", str(out), *SLOW,
        ],
    )  # fmt: skip
    assert r.exit_code == 0, r.output
    traj = _trajectory(out)
    T_goal = np.eye(4)
    T_goal[:3, :3] = np.diag([1.0, -1.0, -1.0])
    T_goal[:3, 3] = [0.45, 0.2, 0.3]
    T = tcp_pose_pinocchio(panda, traj.positions[-1])
    assert np.linalg.norm(T[:3, 3] - T_goal[:3, 3]) <= 0.002
    goal = PoseGoal(T_goal, position_tolerance=0.002)
    report = validate_motion(panda, Scene(tuple(obstacles)), panda.home, traj, goal)
    assert report.valid, report.problems


def test_plan_a_grasp_of_a_scene_object(panda: Robot, tmp_path: Path) -> None:
    out = tmp_path / "plan.json"
    r = runner.invoke(
        app,
        ["plan", "--robot", "panda", "--scene", str(SCENE), "--request", str(REQUEST), "--target", "Can3",
         "--out", str(out), *SLOW],
    )  # fmt: skip
    assert r.exit_code == 0, r.output
    assert "planned to grasp" in r.output
    traj = _trajectory(out)
    start, _ = _mbm(panda)
    np.testing.assert_allclose(traj.positions[0], start, atol=1e-12)
    can = next(ob for ob in read_planning_scene(SCENE) if ob.name == "Can3")
    # the grasp ends with the TCP on the can's axis, within its height
    p = np.linalg.inv(can.T_base_obj) @ tcp_pose_pinocchio(panda, traj.positions[-1])[:, 3]
    assert np.hypot(p[0], p[1]) < 0.03 + 1e-3 and abs(p[2]) <= 0.06


def test_bad_input_is_exit_2_and_no_plan_exit_1(tmp_path: Path) -> None:
    base = ["--robot", "panda", "--scene", str(SCENE)]
    missing = ["--robot", "panda", "--scene", str(tmp_path / "missing.yaml")]
    cases = [
        (["motion", *base, "--request", str(REQUEST), "--target", "Nope"], "no collision object named"),
        (["motion", *base], "no goal"),
        (["motion", *base, "--goal-joints", "0,0,0", "--goal-pose", "0.5,0,0.3,1,0,0,0"], "give one goal"),
        (["motion", *base, "--goal-joints", "0,0,0"], "--goal-joints: expected 7"),
        (["motion", *base, "--goal-pose", "0.5,0,0.3,0,0,0,0"], "zero quaternion"),
        (["motion", *missing, "--goal-joints", "0,0,0,0,0,0,0"], "missing.yaml"),
        (["plan", *base, "--target", "Nope"], "no collision object named 'Nope'"),
    ]  # fmt: skip
    for args, message in cases:
        r = runner.invoke(app, args)
        assert r.exit_code == 2 and message in r.output, (args, r.output)
    # a goal outside the joint limits is a plan that fails: exit 1 with the reason
    r = runner.invoke(app, ["motion", *base, "--goal-joints", "0,0,0,0.5,0,0,0"])
    assert r.exit_code == 1 and "reason: goal_out_of_limits" in r.output, r.output


def test_a_request_goal_a_little_outside_the_limits_is_moved_onto_them(panda: Robot, tmp_path: Path) -> None:
    """MoveIt moves a joint constraint outside the bounds onto them; the reader does up to 0.1 rad."""
    request = yaml.safe_load(REQUEST.read_text())
    constraints = request["goal_constraints"][0]["joint_constraints"]
    j4 = next(c for c in constraints if c["joint_name"] == "panda_joint4")
    i4 = panda.joint_names.index("panda_joint4")
    upper = float(panda.upper[i4])
    for over, planned in ((0.03, True), (0.3, False)):
        j4["position"] = upper + over
        path = tmp_path / f"request_{over}.yaml"
        path.write_text(yaml.safe_dump(request))
        out = tmp_path / f"motion_{over}.json"
        args = ["motion", "--robot", "panda", "--scene", str(SCENE), "--request", str(path), *SLOW]
        r = runner.invoke(app, [*args, "--target", "Can3", "--out", str(out)])
        if not planned:
            assert r.exit_code == 1 and "reason: goal_out_of_limits" in r.output, r.output
            assert "panda_joint4" in r.output
            continue
        assert r.exit_code == 0, r.output
        traj = _trajectory(out)
        assert traj.positions[-1][i4] == pytest.approx(upper, abs=1e-12)  # on the limit, not past it
        assert np.all(panda.within_limits(traj.positions, tol=0.0))
        # the independent check: it ends exactly at the goal moved onto the limit, within the tolerance
        obstacles = read_planning_scene(SCENE)
        can = next(ob for ob in obstacles if ob.name == "Can3")
        scene = Scene(tuple(ob for ob in obstacles if ob.name != "Can3"))
        start, goal = _mbm(panda)
        goal[i4] = upper + over
        assert validate_motion(panda, scene, start, traj, JointGoal(goal, 0.1), target=can).valid
        strict = validate_motion(panda, scene, start, traj, JointGoal(goal, 0.0), target=can)
        assert not strict.valid and "outside the joint limits" in strict.problems[0]
