"""Base placement: where a mobile base should stand to grasp an object, from the reachability tables."""

from gmmgrasp.placement.search import (
    RESCORE_BASES,
    Placement,
    PlacementOptions,
    PlacementResult,
    PlacementStatistics,
    ScoreGrid,
    Verification,
    combine_scores,
    mobile_poses,
    mount_transform,
    place_base,
    verification_scene,
    warm_up,
)

__all__ = [
    "RESCORE_BASES",
    "Placement",
    "PlacementOptions",
    "PlacementResult",
    "PlacementStatistics",
    "ScoreGrid",
    "Verification",
    "combine_scores",
    "mobile_poses",
    "mount_transform",
    "place_base",
    "verification_scene",
    "warm_up",
]
