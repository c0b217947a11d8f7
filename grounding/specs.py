"""Parameters of grounding, as one frozen spec (the config's ``grounding`` section).

Every length is in metres and every time in seconds; nothing here knows the
simulator's sizes. The defaults were chosen from measurements on exploration
traces (docs/architecture.md, "Grounding").
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from grounding.errors import BadParameter

__all__ = ["GroundingSpec"]


@dataclass(frozen=True)
class GroundingSpec:
    """How scans become objects and features.

    Background: ``cell`` sized occupancy grid, built from every ``map_stride``-th
    scan; free-space evidence stops ``free_margin`` short of each return; a cell
    is *seen vacant* when it gathered at least ``min_free`` free observations
    and at least ``vacancy_ratio`` times as many free as hit ones.
    Object image: non-static returns in runs of adjacent rays whose ranges
    differ by at most ``range_jump``, at least ``min_rays`` long; the largest
    run is the object of interest. An image the field of view cuts (it reaches
    the first or the last ray) gives the object's pose only when it has at
    least ``min_cut_rays`` rays: a smaller cut-off part does not pin the centre.
    Tracking: a new track starts after ``max_gap`` seconds unseen, or when the
    image's centroid moves more than ``max_speed * dt + jump_tolerance``.
    Shape models: points kept on a ``voxel`` grid, registered by ICP of at most
    ``icp_iterations`` iterations. A track's model joins a known object's model
    when their registration residual is below ``match_residual``.
    Robot pose features get Gaussian noise ``position_noise`` and
    ``heading_noise``.
    """

    cell: float = 0.05
    map_stride: int = 5
    free_margin: float = 0.05
    min_free: int = 2
    vacancy_ratio: float = 1.0
    range_jump: float = 0.08
    min_rays: int = 3
    min_cut_rays: int = 40
    max_gap: float = 0.5
    max_speed: float = 0.3
    jump_tolerance: float = 0.04
    min_distance_window: int = 3
    smooth_rays: int = 3
    voxel: float = 0.01
    icp_iterations: int = 15
    seed_iterations: int = 6
    track_iterations: int = 5
    max_pair: float = 0.02
    track_reach: float = 0.05
    seed_reach: float = 0.1
    match_residual: float = 0.01
    match_inliers: float = 0.7
    merge_inliers: float = 0.9
    reseed_frames: int = 10
    grow_residual: float = 0.008
    grow_inliers: float = 0.9
    min_constraint: float = 0.15
    circle_tolerance: float = 0.01
    new_model_rays: int = 15
    model_min_views: int = 20
    position_noise: float = 0.0
    heading_noise: float = 0.0

    def __post_init__(self) -> None:
        for name in (
            "cell",
            "range_jump",
            "max_gap",
            "max_speed",
            "voxel",
            "max_pair",
            "track_reach",
            "seed_reach",
            "match_residual",
            "grow_residual",
            "circle_tolerance",
            "match_inliers",
            "merge_inliers",
            "grow_inliers",
            "min_constraint",
        ):
            value = getattr(self, name)
            if not (math.isfinite(value) and value > 0):
                raise BadParameter(name, f"expected a positive number, got {value!r}")
        for name in (
            "free_margin",
            "vacancy_ratio",
            "jump_tolerance",
            "position_noise",
            "heading_noise",
        ):
            value = getattr(self, name)
            if not (math.isfinite(value) and value >= 0):
                raise BadParameter(name, f"expected a number >= 0, got {value!r}")
        for name in (
            "map_stride",
            "min_free",
            "min_rays",
            "min_cut_rays",
            "min_distance_window",
            "smooth_rays",
            "icp_iterations",
            "seed_iterations",
            "track_iterations",
            "new_model_rays",
            "reseed_frames",
            "model_min_views",
        ):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, int) or value < 1:
                raise BadParameter(name, f"expected a whole number >= 1, got {value!r}")
