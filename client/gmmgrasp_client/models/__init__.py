"""Contains all the data models used in inputs/outputs"""

from .angle_interval import AngleInterval
from .base_placement import BasePlacement
from .base_placement_options_wire import BasePlacementOptionsWire
from .base_placement_options_wire_combine_type_0 import BasePlacementOptionsWireCombineType0
from .base_placement_request import BasePlacementRequest
from .base_placement_response import BasePlacementResponse
from .base_placement_response_reason_type_0 import BasePlacementResponseReasonType0
from .base_placement_statistics import BasePlacementStatistics
from .box_footprint import BoxFootprint
from .box_object import BoxObject
from .box_obstacle import BoxObstacle
from .box_region import BoxRegion
from .box_size import BoxSize
from .circle_footprint import CircleFootprint
from .cylinder_object import CylinderObject
from .cylinder_obstacle import CylinderObstacle
from .grasp import Grasp
from .grasps_request import GraspsRequest
from .grasps_request_sampler import GraspsRequestSampler
from .grasps_response import GraspsResponse
from .grasps_response_sampler import GraspsResponseSampler
from .gripper_info import GripperInfo
from .gripper_params import GripperParams
from .health import Health
from .health_checks import HealthChecks
from .health_status import HealthStatus
from .ik_options_wire import IKOptionsWire
from .ik_request import IKRequest
from .ik_response import IKResponse
from .interval import Interval
from .joint_goal import JointGoal
from .joint_info import JointInfo
from .joint_trajectory import JointTrajectory
from .joint_trajectory_point import JointTrajectoryPoint
from .mesh_obstacle import MeshObstacle
from .mesh_triangle import MeshTriangle
from .motion_options_wire import MotionOptionsWire
from .motion_request import MotionRequest
from .motion_response import MotionResponse
from .motion_response_reason_type_0 import MotionResponseReasonType0
from .motion_statistics import MotionStatistics
from .placement_grasp import PlacementGrasp
from .placement_verification import PlacementVerification
from .placement_verification_approach import PlacementVerificationApproach
from .plan_options_wire import PlanOptionsWire
from .plan_request import PlanRequest
from .plan_request_sampler import PlanRequestSampler
from .plan_response import PlanResponse
from .plan_response_reason_type_0 import PlanResponseReasonType0
from .plan_statistics import PlanStatistics
from .planned_grasp import PlannedGrasp
from .planned_grasp_approach import PlannedGraspApproach
from .point_2 import Point2
from .polygon_region import PolygonRegion
from .pose import Pose
from .pose_goal import PoseGoal
from .problem import Problem
from .quaternion import Quaternion
from .reachability_request import ReachabilityRequest
from .reachability_response import ReachabilityResponse
from .robot_info import RobotInfo
from .robot_list import RobotList
from .robot_summary import RobotSummary
from .score_grid_wire import ScoreGridWire
from .sphere_obstacle import SphereObstacle
from .table_info import TableInfo
from .table_info_metadata import TableInfoMetadata
from .template_options_wire import TemplateOptionsWire
from .template_options_wire_box_faces_type_0_item import TemplateOptionsWireBoxFacesType0Item
from .tsr import TSR
from .tsr_bounds import TSRBounds
from .tsr_goal import TSRGoal
from .validation_issue import ValidationIssue
from .vector_3 import Vector3
from .voxel_table import VoxelTable

__all__ = (
    "TSR",
    "AngleInterval",
    "BasePlacement",
    "BasePlacementOptionsWire",
    "BasePlacementOptionsWireCombineType0",
    "BasePlacementRequest",
    "BasePlacementResponse",
    "BasePlacementResponseReasonType0",
    "BasePlacementStatistics",
    "BoxFootprint",
    "BoxObject",
    "BoxObstacle",
    "BoxRegion",
    "BoxSize",
    "CircleFootprint",
    "CylinderObject",
    "CylinderObstacle",
    "Grasp",
    "GraspsRequest",
    "GraspsRequestSampler",
    "GraspsResponse",
    "GraspsResponseSampler",
    "GripperInfo",
    "GripperParams",
    "Health",
    "HealthChecks",
    "HealthStatus",
    "IKOptionsWire",
    "IKRequest",
    "IKResponse",
    "Interval",
    "JointGoal",
    "JointInfo",
    "JointTrajectory",
    "JointTrajectoryPoint",
    "MeshObstacle",
    "MeshTriangle",
    "MotionOptionsWire",
    "MotionRequest",
    "MotionResponse",
    "MotionResponseReasonType0",
    "MotionStatistics",
    "PlacementGrasp",
    "PlacementVerification",
    "PlacementVerificationApproach",
    "PlanOptionsWire",
    "PlanRequest",
    "PlanRequestSampler",
    "PlanResponse",
    "PlanResponseReasonType0",
    "PlanStatistics",
    "PlannedGrasp",
    "PlannedGraspApproach",
    "Point2",
    "PolygonRegion",
    "Pose",
    "PoseGoal",
    "Problem",
    "Quaternion",
    "ReachabilityRequest",
    "ReachabilityResponse",
    "RobotInfo",
    "RobotList",
    "RobotSummary",
    "ScoreGridWire",
    "SphereObstacle",
    "TSRBounds",
    "TSRGoal",
    "TableInfo",
    "TableInfoMetadata",
    "TemplateOptionsWire",
    "TemplateOptionsWireBoxFacesType0Item",
    "ValidationIssue",
    "Vector3",
    "VoxelTable",
)
