"""Robot specs and loading: URDF -> reduced pinocchio model, base/TCP frames, limits, model hash."""

from gmmgrasp.robots.model import TCP_FRAME, Robot, build_robot, example_robot_data_dir, load_robot
from gmmgrasp.robots.spec import RobotSpec, available_robots, load_spec_file

__all__ = [
    "TCP_FRAME",
    "Robot",
    "RobotSpec",
    "available_robots",
    "build_robot",
    "example_robot_data_dir",
    "load_robot",
    "load_spec_file",
]
