"""Contains all the data models used in inputs/outputs"""

from .gripper_info import GripperInfo
from .health import Health
from .health_checks import HealthChecks
from .health_status import HealthStatus
from .ik_options_wire import IKOptionsWire
from .ik_request import IKRequest
from .ik_response import IKResponse
from .joint_info import JointInfo
from .pose import Pose
from .problem import Problem
from .quaternion import Quaternion
from .robot_info import RobotInfo
from .robot_list import RobotList
from .robot_summary import RobotSummary
from .table_info import TableInfo
from .table_info_metadata import TableInfoMetadata
from .validation_issue import ValidationIssue
from .vector_3 import Vector3

__all__ = (
    "GripperInfo",
    "Health",
    "HealthChecks",
    "HealthStatus",
    "IKOptionsWire",
    "IKRequest",
    "IKResponse",
    "JointInfo",
    "Pose",
    "Problem",
    "Quaternion",
    "RobotInfo",
    "RobotList",
    "RobotSummary",
    "TableInfo",
    "TableInfoMetadata",
    "ValidationIssue",
    "Vector3",
)
