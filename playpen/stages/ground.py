"""Grounding a recorded exploration: the trace's scans and poses become features.

The application's wiring of ``grounding``: it hands the trace's plain arrays
to :mod:`grounding.batch` (which knows nothing of the
simulator) and returns the arrays the trace gains, each feature under its own
name (frames x dim), plus ``object_track``, ``object_class`` and ``perceived_move``
(the object seen moved: :class:`grounding.grounder.FrameGrounding`). The robot-pose
noise of episode ``e`` draws from the run's grounding stream,
``SeedSequence(seed, spawn_key=(1, e))``, so episodes can be grounded in
parallel once the grid and library are learned.

The poses grounding reads are :func:`exploration_poses`: with the robot's own
estimate (``grounding.pose_source = "estimate"``) and
``grounding.localise.smooth``, the trace's poses as the robot localised them
frame by frame, smoothed over each episode with its odometry
(:mod:`grounding.smoothing`); otherwise the trace's ``robot_pose`` as it is.
"""

from __future__ import annotations

from concurrent.futures import Executor

import numpy as np

from agent.streams import Stream, generator
from grounding.batch import TraceGrounding, ground_frames, learn_perception
from grounding.features import FEATURES
from grounding.smoothing import smooth_poses
from playpen.config import Config
from playpen.pool import worker_pool

__all__ = ["exploration_poses", "ground_exploration", "grounding_arrays"]


def exploration_poses(config: Config, trace: dict[str, np.ndarray]) -> np.ndarray:
    """The robot's pose per frame as grounding reads it (see the module docstring)."""
    spec = config.grounding
    if spec.pose_source == "estimate" and spec.localise.smooth and "odometry_pose" in trace:
        return smooth_poses(trace["robot_pose"], trace["odometry_pose"], trace["episode"])
    return np.asarray(trace["robot_pose"], dtype=float)


def _ground_episode(args) -> TraceGrounding:
    config, grid, models, part, images, episode = args
    rng = generator(config.seed, Stream.GROUND, episode)
    return ground_frames(
        grid,
        models,
        part["ranges"],
        part["angles"],
        part["robot_pose"],
        part["t"],
        config.laser.max_range,
        config.grounding,
        rng,
        session=part["episode"],
        images=images,
    )


def ground_exploration(
    config: Config,
    trace: dict[str, np.ndarray],
    workers: int = 1,
    pool: Executor | None = None,
) -> TraceGrounding:
    """Ground every frame of an exploration trace; episodes in a pool of ``workers``.

    The grid and library are learned from the whole trace (each episode's
    images found, and each track's model built, in the pool), then each
    episode is grounded on its own against them, from the images found
    while learning: the same with any number of workers, bit for bit; track
    ids are numbered on across episodes.
    ``pool``: a process pool to use instead of opening one.
    """
    episodes = list(dict.fromkeys(int(e) for e in trace["episode"]))
    workers = max(1, min(workers, len(episodes)))
    trace = {**trace, "robot_pose": exploration_poses(config, trace)}
    with worker_pool(workers, pool) as executor:
        mapper = map if executor is None else executor.map
        learned = learn_perception(
            trace["ranges"],
            trace["angles"],
            trace["robot_pose"],
            trace["t"],
            config.laser.max_range,
            config.grounding,
            session=trace["episode"],
            mapper=mapper,
        )
        rows = [trace["episode"] == episode for episode in episodes]
        jobs = []
        for episode, mask in zip(episodes, rows, strict=True):
            part = {key: trace[key][mask] for key in ("ranges", "robot_pose", "t", "episode")}
            part["angles"] = trace["angles"]
            images = [learned.images[k] for k in np.flatnonzero(mask)]
            jobs.append((config, learned.grid, learned.models, part, images, episode))
        parts = list(mapper(_ground_episode, jobs))
    n = len(trace["t"])
    features = {name: np.empty((n, dim)) for name, dim in FEATURES.items()}
    track = np.empty(n, dtype=np.int32)
    cls = np.empty(n, dtype=np.int32)
    moved = np.zeros(n, dtype=bool)
    offset = 0  # track ids number on across episodes
    for mask, part in zip(rows, parts, strict=True):
        for name in FEATURES:
            features[name][mask] = part.features[name]
        seen = part.object_track >= 0
        track[mask] = np.where(seen, part.object_track + offset, -1)
        offset += int(part.object_track.max()) + 1 if seen.any() else 0
        cls[mask] = part.object_class
        moved[mask] = part.object_moved
    return TraceGrounding(
        features=features,
        object_track=track,
        object_class=cls,
        grid=learned.grid,
        models=learned.models,
        object_moved=moved,
    )


def grounding_arrays(grounded: TraceGrounding) -> dict[str, np.ndarray]:
    """The arrays a grounded trace adds to ``trace.npz``."""
    arrays = {name: grounded.features[name] for name in FEATURES}
    arrays["object_track"] = grounded.object_track
    arrays["object_class"] = grounded.object_class
    arrays["perceived_move"] = grounded.object_moved
    return arrays
