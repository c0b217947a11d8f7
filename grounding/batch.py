"""Grounding a whole recorded trace.

:func:`learn_perception` learns what grounding needs from the trace itself:
the background grid from its scans, and the shape library from the tracks of
its object images. :func:`ground_frames` then grounds frames one by one
against them with a :class:`~grounding.grounder.Grounder`; a caller may
ground a trace's sessions (episodes) separately and in parallel, since no
track spans two. :func:`ground_trace` does both over the whole trace.

The work of :func:`learn_perception` that does not depend on the rest
(finding the images of each session, building each track's model) goes
through a ``mapper`` (``map``'s signature) the caller may give, a process
pool's, say; the result is the same with any, bit for bit. This package
starts no processes. The object image of every frame, found once while
learning, is handed on (:attr:`LearnedPerception.images`) so that
:func:`ground_frames` does not look for it again: finding an image reads
only the scan, the pose, the grid and the range jump, none of which the
library changes.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from grounding.features import FEATURES
from grounding.grounder import Grounder
from grounding.library import build_library, track_models
from grounding.noise import follow_noise, surface_radius
from grounding.occupancy import OccupancyGrid
from grounding.scans import check_scans
from grounding.segment import ObjectImage
from grounding.shapes import ShapeModel
from grounding.specs import GroundingSpec
from grounding.tracking import Tracker

__all__ = [
    "LearnedPerception",
    "TraceGrounding",
    "ground_frames",
    "ground_trace",
    "learn_perception",
]


@dataclass(frozen=True, eq=False)
class LearnedPerception:
    """What grounding learns from a trace: the background grid, the shape library, and
    the object image (or None) it found in each frame, in the trace's order."""

    grid: OccupancyGrid
    models: list[ShapeModel]
    images: tuple[ObjectImage | None, ...]


@dataclass(frozen=True, eq=False)
class TraceGrounding:
    """A whole trace grounded: each feature as frames x dim, tracks, classes, the library,
    and per frame whether the object was seen moved (:class:`FrameGrounding`)."""

    features: dict[str, np.ndarray]
    object_track: np.ndarray
    object_class: np.ndarray
    grid: OccupancyGrid
    models: list[ShapeModel]
    object_moved: np.ndarray


def _check_frames(ranges, angles, poses, t, session):
    ranges = np.asarray(ranges, dtype=float)
    angles = np.asarray(angles, dtype=float)
    poses = np.asarray(poses, dtype=float)
    check_scans(ranges, angles, poses)
    n = len(ranges)
    t = np.asarray(t, dtype=float)
    sessions = np.zeros(n, dtype=np.int64) if session is None else np.asarray(session)
    if t.shape != (n,) or sessions.shape != (n,):
        raise ValueError(f"t and session: expected {n} values each")
    return ranges, angles, poses, t, sessions


Mapper = Callable[[Callable[[Any], Any], Iterable[Any]], Iterable[Any]]
"""``map``'s signature: a function and its arguments, to results in their order."""


def _session_images(args) -> tuple[int, list[ObjectImage | None], list[int]]:
    """One session's track count, and the object image (or None) of each of its frames
    with the frame's own track id."""
    grid, ranges, angles, poses, t, session, max_range, spec = args
    finder = Grounder(grid, angles, max_range, spec, [], np.random.default_rng(0))
    tracker = Tracker(spec.max_speed, spec.jump_tolerance, spec.max_gap)
    images: list[ObjectImage | None] = []
    tracks: list[int] = []
    for k in range(len(ranges)):
        image = finder.perceive(ranges[k], poses[k])
        centroid = None if image is None else image.points.mean(axis=0)
        images.append(image)
        tracks.append(tracker.update(float(t[k]), session, centroid))
    return tracker.tracks, images, tracks


def _track_models(args) -> list[ShapeModel]:
    frames, spec = args
    return track_models(frames, spec)


def learn_perception(
    ranges: np.ndarray,
    angles: np.ndarray,
    poses: np.ndarray,
    t: np.ndarray,
    max_range: float,
    spec: GroundingSpec,
    session: np.ndarray | None = None,
    mapper: Mapper = map,
) -> LearnedPerception:
    """What grounding learns from a recorded trace: the background grid and shape library
    (and each frame's object image, :class:`LearnedPerception`).

    Builds the grid from the trace's scans, finds and tracks the object
    images (no track spans two sessions; tracks are numbered on across
    sessions in the order they begin), and learns the library from the
    tracks. Draws no random numbers. The thresholds that follow the range
    noise do so from the noise the grid measured (:mod:`grounding.noise`).
    """
    ranges, angles, poses, t, sessions = _check_frames(ranges, angles, poses, t, session)
    grid = OccupancyGrid.build(ranges, angles, poses, max_range, spec)
    configured, spec = spec, follow_noise(spec, grid.range_noise)
    order = list(dict.fromkeys(int(s) for s in sessions))
    masks = [sessions == s for s in order]
    jobs = [
        (grid, ranges[m], angles, poses[m], t[m], s, max_range, spec)
        for s, m in zip(order, masks, strict=True)
    ]
    by_track: dict[int, list[tuple[np.ndarray, int]]] = {}
    images: list[ObjectImage | None] = [None] * len(ranges)
    offset = 0
    for mask, (count, found, tracks) in zip(masks, mapper(_session_images, jobs), strict=True):
        for k, image, track in zip(np.flatnonzero(mask), found, tracks, strict=True):
            images[k] = image
            if image is not None:
                by_track.setdefault(offset + track, []).append((image.points, image.rays))
        offset += count
    tracks = [by_track[key] for key in sorted(by_track)]
    built = [
        model
        for models in mapper(_track_models, [(frames, spec) for frames in tracks])
        for model in models
    ]
    compare = replace(configured, thin_radius=spec.thin_radius) if spec.thin_radius > 0 else spec
    models = build_library(built, spec, compare, surface_radius(spec, grid.range_noise))
    return LearnedPerception(grid, models, tuple(images))


def ground_frames(
    grid: OccupancyGrid,
    models: list[ShapeModel],
    ranges: np.ndarray,
    angles: np.ndarray,
    poses: np.ndarray,
    t: np.ndarray,
    max_range: float,
    spec: GroundingSpec,
    rng: np.random.Generator,
    session: np.ndarray | None = None,
    images: Sequence[ObjectImage | None] | None = None,
) -> TraceGrounding:
    """Ground recorded frames one by one against a known grid and library.

    Track ids start at 0; a caller grounding a trace in parts offsets them.
    ``images``: each frame's object image as :func:`learn_perception` found
    it (:attr:`LearnedPerception.images`), not looked for again.
    """
    ranges, angles, poses, t, sessions = _check_frames(ranges, angles, poses, t, session)
    n = len(ranges)
    if images is not None and len(images) != n:
        raise ValueError(f"images: expected one per frame ({n}), got {len(images)}")
    grounder = Grounder(grid, angles, max_range, spec, models, rng)
    features = {name: np.full((n, dim), np.nan) for name, dim in FEATURES.items()}
    track = np.full(n, -1, dtype=np.int32)
    cls = np.full(n, -1, dtype=np.int32)
    moved = np.zeros(n, dtype=bool)
    for k in range(n):
        image = grounder.perceive(ranges[k], poses[k]) if images is None else images[k]
        frame = grounder.interpret(image, poses[k], float(t[k]), int(sessions[k]))
        for name, value in frame.features.items():
            features[name][k] = value
        track[k], cls[k] = frame.track, frame.object_class
        if frame.moved:
            moved[k - frame.moved_ago] = True  # seen now, dated back to the jump
    return TraceGrounding(
        features=features,
        object_track=track,
        object_class=cls,
        grid=grid,
        models=models,
        object_moved=moved,
    )


def ground_trace(
    ranges: np.ndarray,
    angles: np.ndarray,
    poses: np.ndarray,
    t: np.ndarray,
    max_range: float,
    spec: GroundingSpec,
    rng: np.random.Generator,
    session: np.ndarray | None = None,
) -> TraceGrounding:
    """Ground every frame of a recorded trace: :func:`learn_perception`, then
    :func:`ground_frames` over the whole trace. ``session`` (e.g. the episode)
    separates recordings: no track spans two.
    """
    learned = learn_perception(ranges, angles, poses, t, max_range, spec, session)
    return ground_frames(
        learned.grid,
        learned.models,
        ranges,
        angles,
        poses,
        t,
        max_range,
        spec,
        rng,
        session,
        learned.images,
    )
