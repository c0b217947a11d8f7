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
from typing import Any

__all__ = ["CLEAR", "DRIVEN", "Candidate", "Growth", "Reading", "StepChoice"]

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
        """The choice :meth:`as_json` wrote; KeyError, TypeError or ValueError when malformed."""
        rule = data["rule"]
        if rule not in ("data", "fixed"):
            raise ValueError(f"rule: expected data or fixed, got {rule!r}")
        frames = data["frames"]
        if not isinstance(frames, int) or isinstance(frames, bool) or frames < 1:
            raise ValueError(f"frames: expected a whole number >= 1, got {frames!r}")
        seconds = float(data["seconds"])
        if not (math.isfinite(seconds) and seconds > 0):
            raise ValueError(f"seconds: expected a positive number, got {seconds!r}")
        growth = tuple(
            Growth(
                str(g["feature"]),
                math.nan if g["exponent"] is None else float(g["exponent"]),
                tuple((str(k), float(v)) for k, v in g["command"].items()),
                tuple(
                    tuple((str(k), float(v)) for k, v in c.items()) for c in g.get("driving", ())
                ),
                _float(g.get("jitter")),
            )
            for g in data["growth"]
        )
        candidates = tuple(
            Candidate(
                int(c["frames"]),
                float(c["seconds"]),
                tuple(
                    Reading(
                        str(r["feature"]),
                        float(r["threshold"]),
                        bool(r["natural"]),
                        _float(r.get("share")),
                        _float(r.get("labelled")),
                        bool(r.get("clear", False)),
                    )
                    for r in c["readings"]
                ),
            )
            for c in data["candidates"]
        )
        return cls(rule, seconds, frames, str(data["reason"]), growth, candidates)


def _number(value: float) -> float | None:
    return value if math.isfinite(value) else None


def _float(value: Any) -> float:
    """A recorded number, NaN where it was written as null or not at all (older records)."""
    return math.nan if value is None else float(value)
