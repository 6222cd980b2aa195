"""Planning: OMPL RRT-Connect in joint space, smoothing and trajectories, the grasp-plan pipeline, motion to
joint, pose and TSR goals."""

from gmmgrasp.planning.motion import (
    JointGoal,
    MotionFailure,
    MotionGoal,
    MotionOptions,
    MotionResult,
    MotionStatistics,
    PoseGoal,
    TSRGoal,
    plan_motion,
)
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
from gmmgrasp.planning.validation import PlanValidation, tcp_pose_pinocchio, validate_motion, validate_plan

__all__ = [
    "ChosenGrasp",
    "JointGoal",
    "JointPath",
    "JointTrajectory",
    "MotionFailure",
    "MotionGoal",
    "MotionOptions",
    "MotionResult",
    "MotionStatistics",
    "PlanFailure",
    "PlanOptions",
    "PlanResult",
    "PlanStatistics",
    "PlanValidation",
    "PoseGoal",
    "RRTConnectOptions",
    "ShortcutOptions",
    "SmoothingReport",
    "SmoothingResult",
    "TSRGoal",
    "TimingOptions",
    "configure_ompl",
    "plan_grasp",
    "plan_motion",
    "plan_rrt_connect",
    "smooth_path",
    "smooth_trajectory",
    "target_from_template",
    "tcp_pose_pinocchio",
    "time_parameterize",
    "validate_motion",
    "validate_plan",
]
