"""Exploration: the episode loop that records the robot's motor babbling.

The robot's loop is :func:`agent.explore.explore_episode`; this stage runs
the config's episodes and keeps them. An episode is a pure function of
(config, episode index): its random streams come from the exploration stream
(:class:`agent.streams.ExploreStreams`: ``SeedSequence(config.seed,
spawn_key=(0, episode))`` split into the laser's noise, the experimenter's
hand, the policy's choices, the wheel encoders and the faults), so episodes
are independent and can run in any order or process. ``hand_moved[k]`` is
True when the experimenter moved the object between frames ``k - 1`` and
``k`` (and at every episode's first frame, when it put the object down).

With ``explore.policy = "curious"`` (:mod:`agent.curiosity`) the first
episode babbles at random; the robot learns its perception from it (the grid
and shape library, as grounding learns them from a whole trace) and reads
its curiosity's cells and thresholds from it grounded; then the other
episodes run one after another, perceiving online, each choosing from the
outcome counts of those before it. Each kept curious episode keeps the
counts as they stood at its end, so an interrupted exploration goes on from
there, the same as an uninterrupted one.
"""

from __future__ import annotations

from collections.abc import Callable
from concurrent.futures import Executor, as_completed
from pathlib import Path

import numpy as np

from agent.body import Perception
from agent.curiosity import Curiosity, OutcomeCounts
from agent.explore import explore_episode
from agent.streams import ExploreStreams
from playpen.config import Config
from playpen.pool import worker_pool
from playpen.rundir import TRACE_SCHEMA, RunDir
from playpen.stages.ground import ground_exploration

__all__ = ["explore_one", "run_exploration"]

Progress = Callable[[int], None]
"""Called with a number of frames just finished."""

Curious = tuple[Perception, Curiosity, OutcomeCounts]
"""What a curious episode babbles by: perception, curiosity, and the counts so far."""

_COUNTS = ("curiosity_counts", "curiosity_moves")
"""A kept curious episode's outcome counts and moves between cells at its end (not part
of the trace)."""


def explore_one(
    config: Config,
    episode: int,
    progress: Progress | None = None,
    curious: Curious | None = None,
) -> dict[str, np.ndarray]:
    """Run exploration episode ``episode`` and return its per-frame arrays (``curious``:
    babble curiously by it, adding to its counts)."""
    n = config.frames_per_episode
    names = config.experimenter.objects
    arrays = explore_episode(
        config.body,
        config.explore.motor_commands,
        config.hold_frames,
        n,
        names[episode % len(names)],
        ExploreStreams.of(config.seed, episode),
        progress,
        curious,
    )
    return {
        "t": np.arange(n) / config.rate_hz,
        "episode": np.full(n, episode, dtype=np.int32),
        **arrays,
    }


def first_look(config: Config, part: dict[str, np.ndarray]) -> tuple[Perception, Curiosity]:
    """What a curious babbler learns from its first episode, ``part``: the perception
    grounding learns from it, and the curiosity's cells and thresholds from it grounded."""
    grounded = ground_exploration(config, part)
    explore = config.explore
    curiosity = Curiosity.learn(
        grounded.features,
        grounded.object_track,
        max(1, round(config.learn.step_seconds * config.rate_hz)),
        explore.curiosity_bins,
        explore.curiosity_temperature,
        explore.curiosity_lookahead,
    )
    return Perception(grounded.grid, tuple(grounded.models), config.grounding), curiosity


def _episode_job(args: tuple[Config, int]) -> dict[str, np.ndarray]:
    config, episode = args
    return explore_one(config, episode)


def _kept(keep: Path, episode: int) -> Path:
    return keep / f"episode-{episode}.npz"


def _read_kept(config: Config, keep: Path, episode: int) -> dict[str, np.ndarray] | None:
    """A kept episode's arrays, or None when it is not there or not whole."""
    path = _kept(keep, episode)
    if not path.exists():
        return None
    try:
        with np.load(path) as data:
            part = {key: data[key] for key in data.files}
    except (OSError, ValueError, EOFError):
        return None  # a torn file: run the episode again
    if len(part.get("t", ())) != config.frames_per_episode or "fault_struck" not in part:
        return None  # cut short, or kept before faults were recorded: run it again
    return part


def run_exploration(
    config: Config,
    workers: int = 1,
    progress: Progress | None = None,
    keep: Path | None = None,
    pool: Executor | None = None,
) -> dict[str, np.ndarray]:
    """All exploration episodes, concatenated in episode order, as trace arrays.

    With ``workers > 1`` the episodes run in a process pool; the result is the
    same as with one worker, bit for bit. With ``keep`` (a folder), each
    finished episode is written there at once (``episode-<i>.npz``, atomically)
    and an episode already there is read back instead of run: an interrupted
    exploration loses only the episodes that were in progress, and the
    result is the same as an uninterrupted one's (episodes are pure functions
    of config and index). The caller clears ``keep`` when the config changes.
    ``pool``: a process pool to use instead of opening one.
    """
    episodes = range(config.explore.episodes)
    parts: dict[int, dict[str, np.ndarray]] = {}
    if keep is not None:
        keep.mkdir(parents=True, exist_ok=True)
        for e in episodes:
            part = _read_kept(config, keep, e)
            if part is not None:
                parts[e] = part
                if progress is not None:
                    progress(config.frames_per_episode)

    def finished(e: int, part: dict[str, np.ndarray]) -> None:
        parts[e] = part
        if keep is not None:
            RunDir(keep).write_arrays(_kept(keep, e).name, part)

    if config.explore.policy == "curious":
        _explore_curiously(config, parts, finished, progress)
    todo = [e for e in episodes if e not in parts]
    workers = max(1, min(workers, len(todo)))
    with worker_pool(workers, pool) as executor:
        if executor is None:
            for e in todo:
                finished(e, explore_one(config, e, progress))
        else:
            futures = {executor.submit(_episode_job, (config, e)): e for e in todo}
            for future in as_completed(futures):
                finished(futures[future], future.result())
                if progress is not None:
                    progress(config.frames_per_episode)
    ordered = [parts[e] for e in episodes]
    shared = ("angles", "object_names")
    trace = {
        key: np.concatenate([p[key] for p in ordered])
        for key in ordered[0]
        if key not in shared and key not in _COUNTS
    }
    trace.update({key: ordered[0][key] for key in shared})
    trace["schema"] = np.array(TRACE_SCHEMA)
    trace["rate_hz"] = np.array(config.rate_hz)
    return trace


def _explore_curiously(
    config: Config,
    parts: dict[int, dict[str, np.ndarray]],
    finished: Callable[[int, dict[str, np.ndarray]], None],
    progress: Progress | None,
) -> None:
    """Run the curious episodes not yet in ``parts``, in order (see the module docstring);
    ``finished`` keeps each."""
    if 0 not in parts:
        finished(0, explore_one(config, 0, progress))
    later = range(1, config.explore.episodes)
    if all(e in parts for e in later):
        return
    perception, curiosity = first_look(config, parts[0])
    commands = len(config.explore.motor_commands)
    counts = OutcomeCounts(curiosity.cells, commands)
    for e in later:
        if e in parts and all(key in parts[e] for key in _COUNTS):
            counts = OutcomeCounts(curiosity.cells, commands, *(parts[e][k] for k in _COUNTS))
            continue
        part = explore_one(config, e, progress, (perception, curiosity, counts))
        finished(e, {**part, _COUNTS[0]: counts.counts.copy(), _COUNTS[1]: counts.moves.copy()})
