"""The learner's step, chosen from the trace: the shortest step that fits the body.

Per-frame changes drown in sensor noise; a long step sees few commands whole
and leaves the robot deciding seldom. A step *fits the body* when, over it,
what the robot's own motors do to its features stands clear of the noise:
the histogram of a feature's |change| then has a significant valley between
"not changing" and "changing", and the threshold of significant change is
*natural* (:func:`learner.thresholds.change_threshold`). So:

1. **Candidates**: every whole number of frames from one up to the length
   of the run of one motor command that the median frame lies in (an example
   needs one command throughout, so a longer step would fit inside the
   command of fewer than half the frames).
2. **The features that count** are those the motors *drive*: under some
   command, the median |change| over a step grows with the step as a steady
   motion's does. For each feature and command, the growth exponent is the
   least-squares slope of log median |change| against log step over the
   candidates. Three laws of growth are the references: a feature a held
   command moves at a steady rate grows as the step (exponent 1), a random
   walk as its square root (0.5), jitter about a fixed value not at all (0).
   The fit runs over the candidates up to the median run of one command: the
   steps that fit inside a typical command, where every kind of command run
   (a babbled hold, a turn of homing) still offers examples; longer steps
   see only the long runs, whose changes are not typical.
   A feature is driven when its largest exponent lies nearer the steady
   motion's than the random walk's (above :data:`DRIVEN`, 0.75, half-way).
   The object's pose, which changes only when the robot happens to push it
   (or its view of it shifts), grows more slowly; the robot's pose and the
   object's image, which the commands move in every step, grow as the step.
   No feature is named.
3. **The step** is the shortest candidate at which the most of the driven
   features have a natural threshold. When none has one at any candidate, the
   learner has nothing to read a step from and keeps ``spec.step_seconds``
   (the reason says so).

With ``spec.step == "fixed"`` the step is ``spec.step_seconds`` as it stands;
the evidence is measured all the same (with the fixed step among the
candidates), so a report can show whether it fits. :func:`choose_step`
returns a :class:`StepChoice`: the step, a one-sentence reason, and the
evidence (per feature its growth, per candidate step and feature the threshold
and whether it is natural), in a JSON form for the run's record.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from learner.deltas import examples
from learner.errors import BadTrace
from learner.specs import LearnSpec
from learner.thresholds import change_threshold
from learner.trace import FeatureTrace

__all__ = ["DRIVEN", "Candidate", "Growth", "Reading", "StepChoice", "choose_step", "fit_step"]

DRIVEN = 0.75
"""A feature is driven when its median |change| grows faster than this power of the
step under some command: nearer a steady motion's 1 than a random walk's 0.5."""


@dataclass(frozen=True)
class Reading:
    """One feature's threshold of significant change at one candidate step."""

    feature: str
    threshold: float
    natural: bool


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


@dataclass(frozen=True)
class Growth:
    """How a feature's median |change| grows with the step: ``exponent`` (NaN when it
    could not be measured) under ``command``, the motor command it grows fastest under."""

    feature: str
    exponent: float
    command: tuple[tuple[str, float], ...]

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
                {"feature": g.feature, "exponent": _number(g.exponent), "command": dict(g.command)}
                for g in self.growth
            ],
            "candidates": [
                {
                    "frames": c.frames,
                    "seconds": c.seconds,
                    "readings": [
                        {"feature": r.feature, "threshold": r.threshold, "natural": r.natural}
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
            )
            for g in data["growth"]
        )
        candidates = tuple(
            Candidate(
                int(c["frames"]),
                float(c["seconds"]),
                tuple(
                    Reading(str(r["feature"]), float(r["threshold"]), bool(r["natural"]))
                    for r in c["readings"]
                ),
            )
            for c in data["candidates"]
        )
        return cls(rule, seconds, frames, str(data["reason"]), growth, candidates)


def _number(value: float) -> float | None:
    return value if math.isfinite(value) else None


def _command_runs(trace: FeatureTrace) -> tuple[int, int]:
    """The median length in frames of a run of one motor command (within a session),
    and the length of the run the median frame lies in."""
    motors = np.column_stack([trace.motors[name] for name in trace.motors])
    session = np.asarray(trace.session)
    starts = np.concatenate(
        ([True], np.any(motors[1:] != motors[:-1], axis=1) | (session[1:] != session[:-1]))
    )
    lengths = np.diff(np.append(np.flatnonzero(starts), len(motors)))
    return max(1, int(np.median(lengths))), max(1, int(np.median(np.repeat(lengths, lengths))))


def _exponent(steps: np.ndarray, medians: np.ndarray) -> float:
    """The least-squares slope of log median against log step (NaN with under two points)."""
    ok = np.isfinite(medians) & (medians > 0)
    if ok.sum() < 2:
        return math.nan
    return float(np.polyfit(np.log(steps[ok]), np.log(medians[ok]), 1)[0])


def _measure(
    trace: FeatureTrace, spec: LearnSpec, frames: Sequence[int], typical: int
) -> tuple[tuple[Growth, ...], tuple[Candidate, ...]]:
    """Each candidate's thresholds (over ``frames``), and each feature's growth over
    the candidates up to ``typical`` frames."""
    stride_frames = max(1, round(spec.stride_seconds * trace.rate_hz))
    names = sorted(trace.dims)
    motor_names = sorted(trace.motors)
    medians: dict[tuple[str, tuple[float, ...]], list[float]] = {}
    candidates = []
    usable = []
    for k in frames:
        try:
            ex = examples(trace, k, min(k, stride_frames))
        except BadTrace:
            continue  # too few frames for this step
        usable.append(k)
        command = np.column_stack([ex.motors[m] for m in motor_names])
        rows, group = np.unique(command, axis=0, return_inverse=True)
        group = np.asarray(group).reshape(-1)
        readings = []
        for name in names:
            magnitude = np.linalg.norm(ex.deltas[name], axis=1)
            defined = np.isfinite(magnitude)
            for g, row in enumerate(rows):
                values = magnitude[defined & (group == g)]
                median = float(np.median(values)) if values.size >= 2 else math.nan
                medians.setdefault((name, tuple(map(float, row))), [math.nan] * len(frames))
                medians[(name, tuple(map(float, row)))][len(usable) - 1] = median
            if defined.sum() < 2:
                continue
            found = change_threshold(
                magnitude[defined],
                bins=spec.bins,
                sigma=spec.sigma,
                depth=spec.depth,
                min_mass=spec.min_mass,
            )
            readings.append(Reading(name, found.value, found.natural))
        candidates.append(Candidate(k, k / trace.rate_hz, tuple(readings)))
    if not usable:
        raise BadTrace(f"trace: {trace.frames} frames are too few for a step of one frame")
    within = [i for i, k in enumerate(usable) if k <= typical]
    steps = np.asarray([usable[i] for i in within], dtype=float)
    growth = []
    for name in names:
        best = (math.nan, ())
        for (feature, row), values in medians.items():
            if feature != name:
                continue
            exponent = _exponent(steps, np.asarray([values[i] for i in within]))
            if math.isfinite(exponent) and not exponent <= best[0]:
                best = (exponent, tuple(zip(motor_names, row, strict=True)))
        growth.append(Growth(name, best[0], best[1]))
    return tuple(growth), tuple(candidates)


def choose_step(trace: FeatureTrace, spec: LearnSpec | None = None) -> StepChoice:
    """The learner's step for ``trace`` as ``spec.step`` says, with its evidence (see
    the module docstring)."""
    spec = spec or LearnSpec()
    typical, longest = _command_runs(trace)
    fixed = max(1, round(spec.step_seconds * trace.rate_hz))
    frames = sorted(set(range(1, longest + 1)) | ({fixed} if spec.step == "fixed" else set()))
    growth, candidates = _measure(trace, spec, frames, typical)
    choice = StepChoice("fixed", fixed / trace.rate_hz, fixed, "", growth, candidates)
    driven = choice.driven
    if spec.step == "fixed":
        return _with_reason(
            choice,
            f'learn.step = "fixed": the step is learn.step_seconds, {choice.seconds:g} s',
        )
    counts = [c.natural(driven) for c in candidates]
    most = max(counts, default=0)
    if most == 0:
        return _with_reason(
            choice,
            f"no feature the motors drive ({', '.join(driven) or 'none'}) has a natural "
            f"threshold at any step up to {longest / trace.rate_hz:g} s, so the step is "
            f"learn.step_seconds, {choice.seconds:g} s",
            rule="data",
        )
    best = candidates[counts.index(most)]
    missing = [name for name in driven if name not in _natural_at(best)]
    which = f"all but {', '.join(missing)}" if missing else "all"
    reason = (
        f"{best.seconds:g} s is the shortest step up to {longest / trace.rate_hz:g} s (the "
        f"median frame's run of one command) at which the most of the {len(driven)} features the "
        f"motors drive ({which}) have a natural threshold"
    )
    return StepChoice("data", best.seconds, best.frames, reason, growth, candidates)


def _natural_at(candidate: Candidate) -> set[str]:
    return {r.feature for r in candidate.readings if r.natural}


def _with_reason(choice: StepChoice, reason: str, rule: str | None = None) -> StepChoice:
    return StepChoice(
        rule or choice.rule,
        choice.seconds,
        choice.frames,
        reason,
        choice.growth,
        choice.candidates,
    )


def fit_step(trace: FeatureTrace, spec: LearnSpec) -> LearnSpec:
    """``spec`` with its step fixed: as it is when fixed, else chosen from ``trace``."""
    if spec.step == "fixed":
        return spec
    return spec.at(choose_step(trace, spec).seconds)
