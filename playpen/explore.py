"""Exploration: the episode loop that records the robot's motor babbling.

An episode is a pure function of (config, episode index): its random streams
come from ``SeedSequence(config.seed, spawn_key=(0, episode))``, split into the
laser's noise, the experimenter's hand and the policy's choices, so episodes
are independent and can run in any order or process. Each frame records what
was sensed and the command then sent; the physics then advances one frame and
the experimenter looks at the playpen. ``hand_moved[k]`` is True when the
experimenter moved the object between frames ``k - 1`` and ``k`` (and at every
episode's first frame, when it put the object down).
"""

from __future__ import annotations

from collections.abc import Callable
from concurrent.futures import Executor, as_completed
from pathlib import Path

import numpy as np

from playpen.config import Config
from playpen.pool import worker_pool
from playpen.rundir import TRACE_SCHEMA, RunDir
from sim.experimenter import Experimenter
from sim.policies import ExplorationPolicy
from sim.world import World

__all__ = ["episode_rngs", "run_episode", "run_exploration"]

Progress = Callable[[int], None]
"""Called with a number of frames just finished."""

_REPORT_EVERY = 100  # frames between progress reports within an episode


EPISODE_STREAM = 0
GROUNDING_STREAM = 1


def episode_rngs(seed: int, episode: int) -> tuple[np.random.Generator, ...]:
    """The (laser noise, experimenter, policy) generators of one episode."""
    root = np.random.SeedSequence(seed, spawn_key=(EPISODE_STREAM, episode))
    return tuple(np.random.default_rng(s) for s in root.spawn(3))


def run_episode(
    config: Config, episode: int, progress: Progress | None = None
) -> dict[str, np.ndarray]:
    """Run exploration episode ``episode`` and return its per-frame arrays."""
    n = config.frames_per_episode
    rays = config.laser.rays
    noise_rng, hand_rng, policy_rng = episode_rngs(config.seed, episode)
    ranges = np.empty((n, rays), dtype=np.float32)
    robot_pose = np.empty((n, 3))
    motor = np.empty((n, 2))
    hand_moved = np.zeros(n, dtype=bool)
    object_id = np.empty(n, dtype=np.int8)
    truth = np.full((n, 3), np.nan)
    with World(config.world, config.robot, config.laser, config.objects, noise_rng) as world:
        steps = world.steps_per_frame(config.rate_hz)
        hand = Experimenter(world, config.experimenter, hand_rng)
        hand.set_robot_down()
        names = config.experimenter.objects
        hand.start(names[episode % len(names)])
        policy = ExplorationPolicy(
            config.explore.commands,
            config.hold_frames,
            config.world.playpen_radius,
            config.rate_hz,
            policy_rng,
        )
        moved = True
        last = None
        for k in range(n):
            pose = world.robot_pose()
            robot_pose[k] = pose
            ranges[k] = world.scan(pose)
            hand_moved[k] = moved
            oid = hand.object_id
            object_id[k] = oid
            if oid >= 0:
                truth[k] = world.object_pose(world.object_names[oid])
            command = policy.act(pose)
            motor[k] = command
            if command != last:
                world.command(command)
                last = command
            world.step(steps)
            moved = hand.tend()
            if progress is not None and (k + 1) % _REPORT_EVERY == 0:
                progress(_REPORT_EVERY)
        angles = world.angles.copy()
        object_names = np.array(world.object_names)
    if progress is not None:
        progress(n % _REPORT_EVERY)
    return {
        "t": np.arange(n) / config.rate_hz,
        "episode": np.full(n, episode, dtype=np.int32),
        "ranges": ranges,
        "angles": angles,
        "robot_pose": robot_pose,
        "motor": motor,
        "hand_moved": hand_moved,
        "object_id": object_id,
        "object_names": object_names,
        "truth_object_pose": truth,
    }


def _episode_job(args: tuple[Config, int]) -> dict[str, np.ndarray]:
    config, episode = args
    return run_episode(config, episode)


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
    if len(part.get("t", ())) != config.frames_per_episode:
        return None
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

    todo = [e for e in episodes if e not in parts]
    workers = max(1, min(workers, len(todo)))
    with worker_pool(workers, pool) as executor:
        if executor is None:
            for e in todo:
                finished(e, run_episode(config, e, progress))
        else:
            futures = {executor.submit(_episode_job, (config, e)): e for e in todo}
            for future in as_completed(futures):
                finished(futures[future], future.result())
                if progress is not None:
                    progress(config.frames_per_episode)
    ordered = [parts[e] for e in episodes]
    shared = ("angles", "object_names")
    trace = {
        key: np.concatenate([p[key] for p in ordered]) for key in ordered[0] if key not in shared
    }
    trace.update({key: ordered[0][key] for key in shared})
    trace["schema"] = np.array(TRACE_SCHEMA)
    trace["rate_hz"] = np.array(config.rate_hz)
    return trace
