"""The learner's step, chosen from the trace: the shortest step that fits the body.

Per-frame changes drown in sensor noise; a long step sees few commands whole
and leaves the robot deciding seldom. A step *fits the body* when, over it,
what the robot's own motors do to a feature stands clear of the feature's
noise: when the learner labels a change (|change| above the feature's
threshold of significant change, :func:`learner.thresholds.change_threshold`),
the label is the motors' doing, not the noise's. That is read as a continuous
figure per feature and step, not as a yes/no test of one histogram:

1. **Candidates**: every whole number of frames from one up to the length
   of the run of one motor command that the median frame lies in (an example
   needs one command throughout, so a longer step would fit inside the
   command of fewer than half the frames).
2. **Growth**: for each feature and command, the growth exponent is the
   least-squares slope of log median |change| against log step over the
   candidates up to the median run of one command (the steps that fit inside
   a typical command, where every kind of command run still offers
   examples). A held command that moves a feature at a steady rate gives
   exponent 1, a random walk 0.5, jitter about a fixed value 0. A command
   *drives* a feature when its exponent is nearer the steady motion's than
   the random walk's (above :data:`DRIVEN`, 0.75, half-way) and, at some of
   those steps, at least ``spec.min_mass`` of the feature's changes under it
   lie above the threshold (a change the learner can see; a slow drift, the
   heading's under a straight drive, is not). A feature is *driven* when its
   largest exponent exceeds :data:`DRIVEN`; the driven features with a
   driving command are the ones that *count*. No feature is named.
3. **Noise**: the changes a feature makes under the commands that do not
   drive it (the nearest point of the object under a turn), and its *jitter*:
   successive one-frame changes under one held command, differenced (a
   steady motion cancels) and divided by sqrt 3, which for white noise has
   the distribution of the noise in a change over any step.
4. **Clear of the noise**, per counted feature and candidate: the *share*
   of the feature's changes above its threshold that its driving commands
   make, less those its jitter alone would put there (the jitter's rate above
   the threshold times the driving commands' examples), is at least
   :data:`CLEAR` (0.8); and at least ``spec.min_mass`` of each driving
   command's changes lie above the threshold (*labelled*), so the commands'
   typical change is seen and not only a tail of it. Any law of the feature
   runs one command, so labels the driving commands do not make are changes
   no law can bring about: the share bounds what a law's recall can be, and
   0.8 is the bar a law is held to (evaluation's F-measure,
   ``learn.edge_precision``).
5. **The step** is the shortest candidate at which every counted feature
   stands clear. A feature that stands clear at no candidate (the object's
   bearing under 3 cm range noise) cannot be helped by any step; it is left
   out and the reason names it. When none stands clear anywhere, the learner
   keeps ``spec.step_seconds`` (the reason says so).

The share grows smoothly with the step, so nearby steps give nearby figures
and the chosen step moves little from run to run of one body; where the old
rule (the shortest step at which the most driven features have a natural
threshold) flickered with one histogram's valley, each reading still records
whether its threshold is natural, for reports.

With ``spec.step == "fixed"`` the step is ``spec.step_seconds`` as it stands;
the evidence is measured all the same (with the fixed step among the
candidates), so a report can show whether it fits. :func:`choose_step`
returns a :class:`StepChoice`: the step, a one-sentence reason, and the
evidence (per feature its growth, driving commands and jitter; per candidate
step and feature the threshold, whether it is natural, the share, the
labelled share and whether it stands clear), in a JSON form for the run's
record.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from learner.deltas import examples
from learner.errors import BadTrace
from learner.specs import LearnSpec
from learner.steprecord import CLEAR, DRIVEN, Candidate, Growth, Reading, StepChoice
from learner.thresholds import Threshold, change_threshold
from learner.trace import FeatureTrace

__all__ = [
    "CLEAR",
    "DRIVEN",
    "Candidate",
    "Growth",
    "Reading",
    "StepChoice",
    "choose_step",
    "fit_step",
]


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


def _jitter(trace: FeatureTrace) -> dict[str, np.ndarray]:
    """Per feature, a sample of the noise a change over any step carries: successive
    one-frame changes under one held command, differenced (a steady motion cancels)
    and divided by sqrt 3, so white jitter of variance s^2 gives the 2 s^2 of the
    difference of two frames. As magnitudes (norms for vectors)."""
    ex = examples(trace, 1, 1)
    command = np.column_stack([ex.motors[m] for m in sorted(ex.motors)])
    pairs = (np.diff(ex.start) == 1) & np.all(command[1:] == command[:-1], axis=1)
    found = {}
    for name, delta in ex.deltas.items():
        second = (delta[1:] - delta[:-1])[pairs] / math.sqrt(3.0)
        if name in trace.angular:
            second = (second + np.pi) % (2 * np.pi) - np.pi
        magnitude = np.linalg.norm(second, axis=1)
        found[name] = np.sort(magnitude[np.isfinite(magnitude)])
    return found


@dataclass(frozen=True, eq=False)
class _Changes:
    """One candidate step's changes of one feature: which are defined, which lie above
    its threshold, and each one's command (an index into ``rows``)."""

    defined: np.ndarray
    above: np.ndarray
    group: np.ndarray
    rows: tuple[tuple[float, ...], ...]


def _share(
    changes: _Changes, driving: set[tuple[float, ...]], jitter: np.ndarray, eps: float
) -> float:
    """The share of the changes above ``eps`` that the ``driving`` commands make beyond
    what jitter alone would put above it (NaN when none is above it or none drives)."""
    if not driving:
        return math.nan
    drives = np.isin(changes.group, [i for i, r in enumerate(changes.rows) if r in driving])
    above = changes.defined & changes.above
    total = int(above.sum())
    if total == 0:
        return math.nan
    hits = int((above & drives).sum())
    beyond = jitter.size - np.searchsorted(jitter, eps, side="right") if jitter.size else 0
    by_jitter = int((changes.defined & drives).sum()) * (beyond / jitter.size if jitter.size else 0)
    return float(max(0.0, hits - by_jitter) / total)


def _labelled(changes: _Changes, command: tuple[float, ...]) -> float:
    """The share of the changes under ``command`` that lie above the threshold."""
    if command not in changes.rows:
        return math.nan
    under = changes.defined & (changes.group == changes.rows.index(command))
    return float(changes.above[under].mean()) if under.any() else math.nan


def _measure(
    trace: FeatureTrace, spec: LearnSpec, frames: Sequence[int], typical: int
) -> tuple[tuple[Growth, ...], tuple[Candidate, ...]]:
    """Each feature's growth over the candidates up to ``typical`` frames, and each
    candidate's thresholds and shares (over ``frames``)."""
    stride_frames = max(1, round(spec.stride_seconds * trace.rate_hz))
    names = sorted(trace.dims)
    motor_names = sorted(trace.motors)
    medians: dict[tuple[str, tuple[float, ...]], list[float]] = {}
    measured: list[tuple[int, dict[str, tuple[_Changes, Threshold]]]] = []
    for k in frames:
        try:
            ex = examples(trace, k, min(k, stride_frames))
        except BadTrace:
            continue  # too few frames for this step
        command = np.column_stack([ex.motors[m] for m in motor_names])
        rows, group = np.unique(command, axis=0, return_inverse=True)
        group = np.asarray(group).reshape(-1)
        keys = tuple(tuple(map(float, row)) for row in rows)
        at: dict[str, tuple[_Changes, Threshold]] = {}
        for name in names:
            magnitude = np.linalg.norm(ex.deltas[name], axis=1)
            defined = np.isfinite(magnitude)
            for g, key in enumerate(keys):
                values = magnitude[defined & (group == g)]
                median = float(np.median(values)) if values.size >= 2 else math.nan
                medians.setdefault((name, key), [math.nan] * len(frames))
                medians[(name, key)][len(measured)] = median
            if defined.sum() < 2:
                continue
            found = change_threshold(
                magnitude[defined],
                bins=spec.bins,
                sigma=spec.sigma,
                depth=spec.depth,
                min_mass=spec.min_mass,
            )
            above = np.zeros_like(defined)
            above[defined] = magnitude[defined] > found.value
            at[name] = (_Changes(defined, above, group, keys), found)
        measured.append((k, at))
    if not measured:
        raise BadTrace(f"trace: {trace.frames} frames are too few for a step of one frame")
    usable = [k for k, _ in measured]
    within = [i for i, k in enumerate(usable) if k <= typical]
    steps = np.asarray([usable[i] for i in within], dtype=float)
    jitter = _jitter(trace)
    typical_runs = [measured[i][1] for i in within]
    growth = []
    for name in names:
        best = (math.nan, ())
        driving = []
        for (feature, row), values in sorted(medians.items()):
            if feature != name:
                continue
            exponent = _exponent(steps, np.asarray([values[i] for i in within]))
            if (
                math.isfinite(exponent)
                and exponent > DRIVEN
                and any(
                    name in run and _labelled(run[name][0], row) >= spec.min_mass
                    for run in typical_runs
                )
            ):
                driving.append(tuple(zip(motor_names, row, strict=True)))
            if math.isfinite(exponent) and not exponent <= best[0]:
                best = (exponent, tuple(zip(motor_names, row, strict=True)))
        noise = jitter.get(name, np.empty(0))
        median_jitter = float(np.median(noise)) if noise.size else math.nan
        growth.append(Growth(name, best[0], best[1], tuple(driving), median_jitter))
    candidates = []
    for k, at in measured:
        readings = []
        for g in growth:
            if g.feature not in at:
                continue
            changes, found = at[g.feature]
            rows = [tuple(v for _, v in c) for c in g.driving]
            share = _share(changes, set(rows), jitter.get(g.feature, np.empty(0)), found.value)
            labelled = min((_labelled(changes, row) for row in rows), default=math.nan)
            clear = bool(share >= CLEAR and labelled >= spec.min_mass)
            readings.append(Reading(g.feature, found.value, found.natural, share, labelled, clear))
        candidates.append(Candidate(k, k / trace.rate_hz, tuple(readings)))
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
    driven = choice.counted
    if spec.step == "fixed":
        return _with_reason(
            choice,
            f'learn.step = "fixed": the step is learn.step_seconds, {choice.seconds:g} s',
        )
    up_to = f"up to {longest / trace.rate_hz:g} s (the median frame's run of one command)"
    clearable = tuple(name for name in driven if choice.first_clear(name) is not None)
    if not clearable:
        return _with_reason(
            choice,
            f"no feature the motors drive ({', '.join(driven) or 'none'}) stands clear of its "
            f"noise at any step {up_to}, so the step is learn.step_seconds, "
            f"{choice.seconds:g} s",
            rule="data",
        )
    counts = [c.clear(clearable) for c in candidates]
    best = candidates[counts.index(max(counts))]
    missing = [name for name in driven if name not in best.clear_features()]
    which = f"all but {', '.join(missing)}" if missing else "all"
    reason = (
        f"{best.seconds:g} s is the shortest step {up_to} at which {which} of the "
        f"{len(driven)} features the motors drive ({', '.join(driven)}) stand clear of their "
        f"noise: at least {CLEAR:g} of the changes above the threshold are the driving "
        f"commands' doing beyond the jitter's, and at least {spec.min_mass:g} of each driving "
        f"command's changes are above it"
    )
    return StepChoice("data", best.seconds, best.frames, reason, growth, candidates)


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
