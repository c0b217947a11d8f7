"""The random streams of an experiment: one per kind of episode, keyed by its index.

Every random draw of a run comes from ``numpy.random.SeedSequence(seed,
spawn_key=(stream, *key))``: the stream says what kind of work draws (an
exploration episode, its grounding, an evaluation episode, a push, a demo's
task) and the key which one. So each piece of work is a pure function of the
config's seed and its own index, and can run in any order or process.

Each kind of episode takes its generators as a named record
(:class:`ExploreStreams`, :class:`EvaluateStreams`, :class:`PushStreams`),
spawned in the order its fields are declared: a spawned child does not depend
on how many are spawned, so a field added at the end leaves the others, and
every run file, as they were.

>>> first = generators(7, Stream.EXPLORE, 0, count=3)
>>> again = generators(7, Stream.EXPLORE, 0, count=3)
>>> [g.random() for g in first] == [g.random() for g in again]
True
"""

from __future__ import annotations

from dataclasses import dataclass, fields
from enum import IntEnum
from typing import TypeVar

import numpy as np

_Record = TypeVar("_Record")

__all__ = [
    "EvaluateStreams",
    "ExploreStreams",
    "PushStreams",
    "Stream",
    "generator",
    "generators",
]


class Stream(IntEnum):
    """The first element of every spawn key: what kind of work draws."""

    EXPLORE = 0
    """Exploration episode ``e``: laser noise, the experimenter's hand, the babbling, the
    wheel encoders, the faults, online grounding."""
    GROUND = 1
    """Grounding of exploration episode ``e``: the robot-pose feature noise."""
    EVALUATE = 2
    """Evaluation of law ``i`` (its ``r``-th refinement: key ``(i, r)``)."""
    PUSH = 3
    """Push ``n`` of a run: placements, laser noise, the executive, grounding, the wheel
    encoders, the faults."""
    DEMO = 5
    """The start and goal of ``playpen run``'s push demo of object ``i``."""


def generators(seed: int, stream: Stream, *key: int, count: int) -> tuple[np.random.Generator, ...]:
    """``count`` independent generators spawned from the stream's ``key``."""
    root = np.random.SeedSequence(seed, spawn_key=(int(stream), *key))
    return tuple(np.random.default_rng(child) for child in root.spawn(count))


def generator(seed: int, stream: Stream, *key: int) -> np.random.Generator:
    """The one generator of the stream's ``key`` (the sequence itself, nothing spawned)."""
    return np.random.default_rng(np.random.SeedSequence(seed, spawn_key=(int(stream), *key)))


@dataclass(frozen=True)
class ExploreStreams:
    """Exploration episode ``e``'s generators: the laser's noise, the experimenter's
    hand, the babbling policy's choices, the wheel encoders' errors, the faults, and
    the noise of grounding's pose features (a curious babbler perceives online)."""

    noise: np.random.Generator
    hand: np.random.Generator
    policy: np.random.Generator
    odometry: np.random.Generator
    faults: np.random.Generator
    grounding: np.random.Generator

    @classmethod
    def of(cls, seed: int, episode: int) -> ExploreStreams:
        """Episode ``episode``'s, for an experiment of ``seed``."""
        return _spawned(cls, seed, Stream.EXPLORE, episode)


@dataclass(frozen=True)
class EvaluateStreams:
    """A law's evaluation episode's generators: the laser's noise, the experimenter's
    hand, the executive's random commands, grounding, the wheel encoders, the faults."""

    noise: np.random.Generator
    hand: np.random.Generator
    choice: np.random.Generator
    grounding: np.random.Generator
    odometry: np.random.Generator
    faults: np.random.Generator

    @classmethod
    def of(cls, seed: int, index: int, attempt: int = 0) -> EvaluateStreams:
        """Law ``index``'s (``attempt`` > 0: the episode of its ``attempt``-th
        refinement), for an experiment of ``seed``."""
        key = (index,) if attempt == 0 else (index, attempt)
        return _spawned(cls, seed, Stream.EVALUATE, *key)


@dataclass(frozen=True)
class PushStreams:
    """Push ``n``'s generators: placements, the laser's noise, the executive's random
    commands, grounding, the wheel encoders, the faults, and the goal (drawn when the
    caller gives none)."""

    place: np.random.Generator
    noise: np.random.Generator
    choice: np.random.Generator
    grounding: np.random.Generator
    odometry: np.random.Generator
    faults: np.random.Generator
    goal: np.random.Generator

    @classmethod
    def of(cls, seed: int, episode: int) -> PushStreams:
        """Push ``episode``'s, for an experiment of ``seed``."""
        return _spawned(cls, seed, Stream.PUSH, episode)


def _spawned(cls: type[_Record], seed: int, stream: Stream, *key: int) -> _Record:
    """A record of ``cls``'s generators, spawned from the stream's ``key`` in the order its
    fields are declared."""
    return cls(*generators(seed, stream, *key, count=len(fields(cls))))
