"""Reachability modelling: orientation sampling, rotation representations, per-voxel GMM fits."""

from gmmgrasp.reachability.gmm import FitResult, GMMOptions, MixtureParams, fit_voxel, select_and_fit
from gmmgrasp.reachability.representations import (
    REPRESENTATIONS,
    Representation,
    get_representation,
    mean_rotation_quat,
)
from gmmgrasp.reachability.sampling import haar_quaternions, haar_rotations, random_poses_in_boxes

__all__ = [
    "REPRESENTATIONS",
    "FitResult",
    "GMMOptions",
    "MixtureParams",
    "Representation",
    "fit_voxel",
    "get_representation",
    "haar_quaternions",
    "haar_rotations",
    "mean_rotation_quat",
    "random_poses_in_boxes",
    "select_and_fit",
]
