"""Deprecated alias of ``gmmgrasp.se3`` (the SE(3) and quaternion conventions moved out of
``kinematics``, so ``robots`` no longer imports ``kinematics``). Import ``gmmgrasp.se3``; this alias
stays until ``planning/`` and ``collision/`` have switched."""

from gmmgrasp.se3 import (
    ORTHONORMAL_TOLERANCE,
    FloatArray,
    as_float_array,
    invert_transforms,
    make_transforms,
    matrices_to_poses,
    matrices_to_quaternions_xyzw,
    matrix_to_se3,
    normalize_quaternions_xyzw,
    poses_to_matrices,
    quaternions_xyzw_to_matrices,
    se3_to_matrix,
    validate_rotations,
    validate_transforms,
)

__all__ = [
    "ORTHONORMAL_TOLERANCE",
    "FloatArray",
    "as_float_array",
    "invert_transforms",
    "make_transforms",
    "matrices_to_poses",
    "matrices_to_quaternions_xyzw",
    "matrix_to_se3",
    "normalize_quaternions_xyzw",
    "poses_to_matrices",
    "quaternions_xyzw_to_matrices",
    "se3_to_matrix",
    "validate_rotations",
    "validate_transforms",
]
