"""Grasps: TSRs and TSR sets, object templates (cylinder, box), grasp samplers and the domain calls."""

from gmmgrasp.grasps.queries import GraspLimits, reachability, resolve_tsr_set, sample_grasps
from gmmgrasp.grasps.samplers import (
    SAMPLERS,
    GraspSamples,
    SamplerName,
    SamplerOptions,
    sample_gmm,
    sample_paper,
    sample_uniform,
    weighted_sample_without_replacement,
)
from gmmgrasp.grasps.templates import (
    PAPER_CAN,
    Box,
    Cylinder,
    ObjectTemplate,
    TemplateOptions,
    box_tsrs,
    cylinder_tsrs,
    template_tsr_set,
)
from gmmgrasp.grasps.tsr import TSR, TSRSet, TSRVolumeOptions, matrices_to_rpy, rpy_to_matrices

__all__ = [
    "PAPER_CAN",
    "SAMPLERS",
    "TSR",
    "Box",
    "Cylinder",
    "GraspLimits",
    "GraspSamples",
    "ObjectTemplate",
    "SamplerName",
    "SamplerOptions",
    "TSRSet",
    "TSRVolumeOptions",
    "TemplateOptions",
    "box_tsrs",
    "cylinder_tsrs",
    "matrices_to_rpy",
    "reachability",
    "resolve_tsr_set",
    "rpy_to_matrices",
    "sample_gmm",
    "sample_grasps",
    "sample_paper",
    "sample_uniform",
    "template_tsr_set",
    "weighted_sample_without_replacement",
]
