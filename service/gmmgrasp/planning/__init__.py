"""Planning: OMPL RRT-Connect in joint space, smoothing and trajectories, the grasp-plan pipeline."""

from gmmgrasp.planning.pipeline import (
    ChosenGrasp,
    PlanFailure,
    PlanOptions,
    PlanResult,
    PlanStatistics,
    plan_grasp,
    target_from_template,
)
from gmmgrasp.planning.rrt import JointPath, RRTConnectOptions, configure_ompl, plan_rrt_connect
from gmmgrasp.planning.smoothing import SmoothingReport, SmoothingResult, smooth_path, smooth_trajectory
from gmmgrasp.planning.trajectory import JointTrajectory, ShortcutOptions, TimingOptions, time_parameterize
from gmmgrasp.planning.validation import PlanValidation, tcp_pose_pinocchio, validate_plan

__all__ = [
    "ChosenGrasp",
    "JointPath",
    "JointTrajectory",
    "PlanFailure",
    "PlanOptions",
    "PlanResult",
    "PlanStatistics",
    "PlanValidation",
    "RRTConnectOptions",
    "ShortcutOptions",
    "SmoothingReport",
    "SmoothingResult",
    "TimingOptions",
    "configure_ompl",
    "plan_grasp",
    "plan_rrt_connect",
    "smooth_path",
    "smooth_trajectory",
    "target_from_template",
    "tcp_pose_pinocchio",
    "time_parameterize",
    "validate_plan",
]
