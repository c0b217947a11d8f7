"""The record of the learner's step: the choice, its reason and the evidence.

:func:`learner.step.choose_step` measures and chooses (its docstring gives the
rule); this module holds what it returns, as frozen data with a JSON form for
the run's ``step.json``: per feature its :class:`Growth` (how its change grows
with the step, the commands that drive it, its jitter), per candidate step a
:class:`Candidate` of one :class:`Reading` per feature (the threshold, whether
it is natural, the share of labelled changes the driving commands make, the
share of each driving command's changes labelled, whether the feature stands
clear of its noise), and the :class:`StepChoice` over them. Records written
before the shares were measured load with NaN shares and no driving commands.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Annotated, Any

from spec.fields import (
    BadField,
    OneOf,
    PositiveFloat,
    PositiveInt,
    build,
    build_known,
    check_fields,
)

__all__ = [
    "CLEAR",
    "DRIVEN",
    "Candidate",
    "CandidateHead",
    "Growth",
    "GrowthHead",
    "Reading",
    "ReadingHead",
    "StepChoice",
    "StepHead",
]

DRIVEN = 0.75
"""A feature is driven when its median |change| grows faster than this power of the
step under some command: nearer a steady motion's 1 than a random walk's 0.5."""

CLEAR = 0.8
"""A driven feature stands clear of its noise over a step when at least this share of
its changes above the threshold are its driving commands' doing (beyond its jitter's):
the bar a law is held to (evaluation's F-measure, ``learn.edge_precision``)."""


@dataclass(frozen=True)
class Reading:
    """One feature's threshold of significant change at one candidate step; for a
    feature the motors drive, also the ``share`` of its changes above the threshold
    that its driving commands make beyond what its jitter alone would, the share of
    each driving command's changes that lie above the threshold (``labelled``: the
    least over its driving commands), and whether the driven change stands ``clear``
    of the noise by both (NaN, NaN, False for a feature no command drives)."""

    feature: str
    threshold: float
    natural: bool
    share: float = math.nan
    labelled: float = math.nan
    clear: bool = False


@dataclass(frozen=True)
class Candidate:
    """A candidate step (``frames`` at the trace's rate, ``seconds``) and each feature's
    threshold over it."""

    frames: int
    seconds: float
    readings: tuple[Reading, ...]

    def natural(self, features: Sequence[str]) -> int:
        """How many of ``features`` have a natural threshold at this step."""
        return sum(r.natural for r in self.readings if r.feature in features)

    def clear(self, features: Sequence[str]) -> int:
        """How many of ``features`` stand clear of their noise at this step (:class:`Reading`)."""
        return sum(r.clear for r in self.readings if r.feature in features)

    def clear_features(self) -> set[str]:
        """The features that stand clear of their noise at this step."""
        return {r.feature for r in self.readings if r.clear}


@dataclass(frozen=True)
class Growth:
    """How a feature's median |change| grows with the step: its largest growth
    ``exponent`` (NaN when it could not be measured), under ``command``; the
    ``driving`` commands, under which its exponent exceeds :data:`DRIVEN` and, at
    some step within a typical run of one command, at least ``min_mass`` of its
    changes lie above its threshold (a change the learner can see them make; a
    slow drift, like the heading's under a straight drive, is never seen); and
    its ``jitter``, the median
    |noise| a change of it carries over any step (see :func:`_jitter`)."""

    feature: str
    exponent: float
    command: tuple[tuple[str, float], ...]
    driving: tuple[tuple[tuple[str, float], ...], ...] = ()
    jitter: float = math.nan

    @property
    def driven(self) -> bool:
        """Whether the motors drive the feature (its exponent exceeds :data:`DRIVEN`)."""
        return bool(self.exponent > DRIVEN)


@dataclass(frozen=True)
class StepChoice:
    """The learner's step (``seconds``, ``frames``), by ``rule`` (``"data"`` or
    ``"fixed"``), with the reason in one sentence and the evidence it was read from."""

    rule: str
    seconds: float
    frames: int
    reason: str
    growth: tuple[Growth, ...]
    candidates: tuple[Candidate, ...]

    @property
    def driven(self) -> tuple[str, ...]:
        """The features the motors drive: those that count."""
        return tuple(g.feature for g in self.growth if g.driven)

    @property
    def counted(self) -> tuple[str, ...]:
        """The features that set the step: driven, with some command whose changes of
        it the learner labels (:attr:`Growth.driving`)."""
        return tuple(g.feature for g in self.growth if g.driven and g.driving)

    def first_clear(self, feature: str) -> float | None:
        """The shortest candidate step (s) at which ``feature`` stands clear of its noise."""
        for candidate in self.candidates:
            if any(r.clear for r in candidate.readings if r.feature == feature):
                return candidate.seconds
        return None

    def first_natural(self, feature: str) -> float | None:
        """The shortest candidate step (s) at which ``feature`` has a natural threshold."""
        for candidate in self.candidates:
            if any(r.natural for r in candidate.readings if r.feature == feature):
                return candidate.seconds
        return None

    def as_json(self) -> dict[str, Any]:
        """Plain data for ``step.json`` (:meth:`from_json` reads it back)."""
        return {
            "rule": self.rule,
            "seconds": self.seconds,
            "frames": self.frames,
            "reason": self.reason,
            "growth": [
                {
                    "feature": g.feature,
                    "exponent": _number(g.exponent),
                    "command": dict(g.command),
                    "driving": [dict(c) for c in g.driving],
                    "jitter": _number(g.jitter),
                }
                for g in self.growth
            ],
            "candidates": [
                {
                    "frames": c.frames,
                    "seconds": c.seconds,
                    "readings": [
                        {
                            "feature": r.feature,
                            "threshold": r.threshold,
                            "natural": r.natural,
                            "share": _number(r.share),
                            "labelled": _number(r.labelled),
                            "clear": r.clear,
                        }
                        for r in c.readings
                    ],
                }
                for c in self.candidates
            ],
        }

    @classmethod
    def from_json(cls, data: Mapping[str, Any]) -> StepChoice:
        """The choice :meth:`as_json` wrote. Each level's fields are declared in the
        config's vocabulary (:class:`StepHead`, :class:`GrowthHead`,
        :class:`CandidateHead`, :class:`ReadingHead`); a malformed one raises
        :class:`spec.fields.BadField` named by its dotted place
        (``candidates[2].readings[0].threshold``)."""
        head = build_known(StepHead, data)
        growth = tuple(
            _growth(g, f"growth[{n}].") for n, g in enumerate(_items(data, "growth", ""))
        )
        candidates = []
        for n, c in enumerate(_items(data, "candidates", "")):
            place = f"candidates[{n}]."
            top = build_known(CandidateHead, c, place)
            readings = tuple(
                build(ReadingHead, r, f"{place}readings[{m}].").reading()
                for m, r in enumerate(_items(c, "readings", place))
            )
            candidates.append(Candidate(top.frames, top.seconds, readings))
        return cls(head.rule, head.seconds, head.frames, head.reason, growth, tuple(candidates))


@dataclass(frozen=True)
class StepHead:
    """``step.json``'s own fields, as its reader checks them."""

    rule: Annotated[str, OneOf(("data", "fixed"))]
    seconds: PositiveFloat
    frames: PositiveInt
    reason: str

    def __post_init__(self) -> None:
        check_fields(self)


@dataclass(frozen=True)
class GrowthHead:
    """A :class:`Growth` entry's numbers as written: null for a figure not measured
    (and, in older records, no ``jitter``)."""

    feature: str
    exponent: float | None
    jitter: float | None = None

    def __post_init__(self) -> None:
        check_fields(self)


@dataclass(frozen=True)
class CandidateHead:
    """A :class:`Candidate` entry's step, as written."""

    frames: PositiveInt
    seconds: PositiveFloat

    def __post_init__(self) -> None:
        check_fields(self)


@dataclass(frozen=True)
class ReadingHead:
    """A :class:`Reading` as written: null for a share not measured (older records
    have none, nor ``clear``)."""

    feature: str
    threshold: float
    natural: bool
    share: float | None = None
    labelled: float | None = None
    clear: bool = False

    def __post_init__(self) -> None:
        check_fields(self)

    def reading(self) -> Reading:
        return Reading(
            self.feature,
            self.threshold,
            self.natural,
            _nan(self.share),
            _nan(self.labelled),
            self.clear,
        )


def _items(data: Any, key: str, place: str) -> list[Any]:
    """The list ``data[key]`` holds; BadField when it is missing or not a list."""
    items = data.get(key) if isinstance(data, Mapping) else None
    if not isinstance(items, list):
        raise BadField(f"{place}{key}", f"expected a list, got {items!r}")
    return items


def _command(data: Any, place: str) -> tuple[tuple[str, float], ...]:
    """A motor command as written (``{"drive": 0.15, "turn": 0.0}``)."""
    if not isinstance(data, Mapping) or not all(
        isinstance(v, int | float) and not isinstance(v, bool) and math.isfinite(v)
        for v in data.values()
    ):
        raise BadField(place.rstrip("."), f"expected a command (motor: number), got {data!r}")
    return tuple((str(k), float(v)) for k, v in data.items())


def _growth(data: Any, place: str) -> Growth:
    head = build_known(GrowthHead, data, place)
    if "command" not in data:
        raise BadField(f"{place}command", "missing")
    driving = data.get("driving", [])
    if not isinstance(driving, list):
        raise BadField(f"{place}driving", f"expected a list, got {driving!r}")
    return Growth(
        head.feature,
        _nan(head.exponent),
        _command(data["command"], f"{place}command."),
        tuple(_command(c, f"{place}driving[{n}].") for n, c in enumerate(driving)),
        _nan(head.jitter),
    )


def _number(value: float) -> float | None:
    return value if math.isfinite(value) else None


def _nan(value: float | None) -> float:
    """A recorded number, NaN where it was written as null or not at all (older records)."""
    return math.nan if value is None else value
