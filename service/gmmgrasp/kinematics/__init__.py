"""Kinematics: FK, Jacobians and IK (single and batched); SE(3) conventions live in ``se3``."""
