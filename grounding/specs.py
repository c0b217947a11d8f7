"""Parameters of grounding, as one frozen spec (the config's ``grounding`` section).

Every length is in metres and every time in seconds; nothing here knows the
simulator's sizes. The defaults were chosen from measurements on exploration
traces (docs/decisions.md, "Grounding").
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Annotated

from spec.fields import NonNegativeFloat, OneOf, PositiveFloat, PositiveInt, check_fields

__all__ = ["DEFAULT_POSE_SOURCE", "POSE_SOURCES", "GroundingSpec", "LocaliseSpec"]

POSE_SOURCES = ("truth", "estimate")
"""Where the robot's pose comes from: the simulator's, or the robot's own estimate."""
DEFAULT_POSE_SOURCE = "estimate"
"""The robot's own pose, unless a config says otherwise (``"truth"``: the ablation)."""


@dataclass(frozen=True)
class LocaliseSpec:
    """How the robot's pose is localised against the background
    (:mod:`grounding.localise`, whose docstring says what each does).

    Map: the mean return of each ``cell`` hit at least ``min_hits`` times, a
    lookup of ``resolution`` reaching ``reach``; a map being built takes every
    ``add_every``-th registered scan. Registration: ``iterations`` of
    point-to-line ICP, pairs within ``max_pair``; it counts with at least
    ``min_inliers`` of the points paired and a constraint of at least
    ``min_constraint``. Returns nearer the laser than ``near`` are left out
    (twice the default robot's radius: an object it pushes). Set down where a
    map is known, the robot is told its pose with errors of sd
    ``start_error`` (m, each axis) and ``start_heading_error`` (rad), and
    searches around it (a hand's placing, "about here, facing so": 5 cm and
    5 degrees); where it builds its map, the told pose is its frame and exact.
    With ``smooth``, a recorded episode's poses are smoothed before it is
    grounded for learning (:mod:`grounding.smoothing`: each pose read from the
    registrations on both sides of it, joined by the odometry); acting, the
    robot has only the frames so far.
    With ``merge_radius`` > 0 each map point is the hit-weighted mean of the
    map points within that radius (0: not merged; a noisy laser sets it, with
    ``max_pair`` and ``reach``: :func:`grounding.noise.follow_localise_noise`).
    """

    cell: PositiveFloat = 0.05
    min_hits: PositiveInt = 3
    resolution: PositiveFloat = 0.01
    reach: PositiveFloat = 0.1
    add_every: PositiveInt = 5
    iterations: PositiveInt = 8
    max_pair: PositiveFloat = 0.05
    min_inliers: PositiveFloat = 0.5
    min_constraint: PositiveFloat = 0.05
    near: NonNegativeFloat = 0.4
    start_error: NonNegativeFloat = 0.05
    start_heading_error: NonNegativeFloat = 0.087
    smooth: bool = True
    merge_radius: NonNegativeFloat = 0.0

    def __post_init__(self) -> None:
        check_fields(self)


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
    image's centroid moves more than ``max_speed * dt + jump_tolerance``. Such
    a jump is taken for a hand's move (``perceived_move``) only in an image of
    at least ``move_min_rays`` rays (a few stray returns are no object moved)
    that the track's last model does not fit where it was. A track names its
    class (and gives the pose its model reads) only once it has shown an
    image of at least ``class_min_rays`` rays: a few points fit every model
    about as well, and the class named on them is a near tie's draw.
    A pose is reported once an image has pinned it down in the track: its
    fit's constraint (the smallest over the largest eigenvalue of the scatter
    of the normals it pairs with, :class:`grounding.icp.Fit`) is at least
    ``pin_constraint``; while a track is followed, an image that pins it
    less moves the pose only across the faces it shows
    (:func:`grounding.icp.register`'s ``hold``). A pose is not reported, and
    not taken when an image is recognised, where the laser saw through the
    model at it: on a stretch of ``see_through_rays`` rays or more, across at least
    ``see_through_width`` (m) of the model's surface, it measured farther
    than the model's surface by more than ``see_through``
    (:mod:`grounding.visibility`; a short face fitted along a long one). A
    fit so checked to an image that is the object's whole outline
    (:class:`grounding.segment.ObjectImage` ``whole``) pins the pose too,
    though it shows one face, where the model cannot slide along the face by
    more than ``whole_slack`` (m; 0: never) without overhanging it where the
    laser passed: the larger of the width and ``see_through_rays`` rays'
    span at the image's range (a bin pushed face-on shows one face for the
    whole push). The class models it is
    read against are thinned onto their surfaces
    (:func:`grounding.library.build_library`), so a flat face reads near 0
    and a corner the share of its points on the shorter face;
    ``min_constraint``, which images and track models are held to, reads
    noisy normals (a model's noise band, an image's own points), and held
    to it the thinned models pinned the box on a fifth to a third fewer
    frames.
    Shape models: points kept on a ``voxel`` grid, registered by ICP of at most
    ``icp_iterations`` iterations. A track's model joins a known object's model
    when their registration residual is below ``match_residual``. A track
    model is a stretch of ``model_min_views`` added images: a longer track
    gives one per stretch, and a shorter one (a stretch cut short) joins no
    class (:func:`grounding.library.track_models`). With
    ``thin_radius`` > 0 a model's points are drawn onto the surface they
    scatter about (a local parabola through the neighbours within that
    radius), so a noisy laser's models are as thin as the default's (0: not
    thinned; a noisy laser sets it, see below).
    Robot pose features get Gaussian noise ``position_noise`` and
    ``heading_noise``.
    The robot's pose: with ``pose_source = "estimate"`` the robot's own,
    dead-reckoned from its wheel encoders and localised against the background
    (``localise``, :class:`LocaliseSpec`); with ``"truth"`` the simulator's.
    Range noise: the thresholds that are distances against the laser's range
    noise are at least ``noise_z`` standard deviations of the noise measured
    from the scans (:func:`grounding.noise.follow_noise`); on the default
    laser every configured value is above its floor, and the models are not
    thinned.
    """

    cell: PositiveFloat = 0.05
    map_stride: PositiveInt = 5
    free_margin: NonNegativeFloat = 0.05
    min_free: PositiveInt = 2
    vacancy_ratio: NonNegativeFloat = 1.0
    range_jump: PositiveFloat = 0.08
    min_rays: PositiveInt = 3
    min_cut_rays: PositiveInt = 40
    max_gap: PositiveFloat = 0.5
    max_speed: PositiveFloat = 0.3
    jump_tolerance: NonNegativeFloat = 0.04
    move_min_rays: PositiveInt = 10
    class_min_rays: PositiveInt = 10
    min_distance_window: PositiveInt = 3
    smooth_rays: PositiveInt = 3
    voxel: PositiveFloat = 0.01
    icp_iterations: PositiveInt = 15
    seed_iterations: PositiveInt = 6
    track_iterations: PositiveInt = 5
    max_pair: PositiveFloat = 0.02
    track_reach: PositiveFloat = 0.05
    seed_reach: PositiveFloat = 0.1
    match_residual: PositiveFloat = 0.01
    match_inliers: PositiveFloat = 0.7
    merge_inliers: PositiveFloat = 0.9
    reseed_frames: PositiveInt = 10
    grow_residual: PositiveFloat = 0.008
    grow_inliers: PositiveFloat = 0.9
    min_constraint: PositiveFloat = 0.15
    pin_constraint: PositiveFloat = 0.05
    see_through: PositiveFloat = 0.08
    see_through_rays: PositiveInt = 4
    see_through_width: NonNegativeFloat = 0.02
    whole_slack: NonNegativeFloat = 0.03
    circle_tolerance: PositiveFloat = 0.01
    new_model_rays: PositiveInt = 15
    model_min_views: PositiveInt = 20
    position_noise: NonNegativeFloat = 0.0
    heading_noise: NonNegativeFloat = 0.0
    noise_z: PositiveFloat = 3.29
    thin_radius: NonNegativeFloat = 0.0
    localise: LocaliseSpec = field(default_factory=LocaliseSpec)
    pose_source: Annotated[str, OneOf(POSE_SOURCES)] = DEFAULT_POSE_SOURCE

    def __post_init__(self) -> None:
        check_fields(self)
