"""Kinematics: FK, Jacobians and IK (single and batched); SE(3) conventions live in ``se3``."""

from gmmgrasp.kinematics.arm import ArmKinematics, IKBatchResult, IKOptions, IKResult, kinematics_for

__all__ = ["ArmKinematics", "IKBatchResult", "IKOptions", "IKResult", "kinematics_for"]
