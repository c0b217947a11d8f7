"""Changes over the learner's own time step.

With a step of ``k`` frames, an example starts at frame ``t`` and pairs the
features and motor command at ``t`` with the change ``p(t + k) - p(t)``. An
example exists only where the step stays inside one session, crosses no
skipped frame (``skip`` at ``t + 1 .. t + k``) and keeps one motor command
throughout (``t .. t + k - 1``); a feature's change is NaN where the feature
failed at any frame of the step. Changes of angular features are wrapped to
[-pi, pi). Examples start every ``stride`` frames (default ``k``: the steps do
not overlap, so no change is counted twice). A feature perceived at a step's
start that fails later in the step is *lost* over it (``Examples.lost``):
its change is undefined, but something happened, and whatever the step was
for, it did not bring about a change that could be seen.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from learner.errors import BadTrace
from learner.trace import FeatureTrace

__all__ = ["Examples", "examples", "join_examples", "select"]


@dataclass(frozen=True, eq=False)
class Examples:
    """Training examples: ``start`` frames, values there, and the change over each step.

    ``lost[name]``: the feature had a value at the step's start and failed at
    a later frame of it (its change is NaN there).
    """

    start: np.ndarray
    features: dict[str, np.ndarray]
    motors: dict[str, np.ndarray]
    deltas: dict[str, np.ndarray]
    step_frames: int
    lost: dict[str, np.ndarray]

    @property
    def count(self) -> int:
        """Number of examples."""
        return len(self.start)


def _window_any(flags: np.ndarray, first: int, width: int, starts: np.ndarray) -> np.ndarray:
    """For each start t: whether any of flags[t + first .. t + first + width - 1] is set."""
    counts = np.concatenate(([0], np.cumsum(flags, dtype=np.int64)))
    lo = starts + first
    return (counts[lo + width] - counts[lo]) > 0


def examples(trace: FeatureTrace, step_frames: int, stride: int | None = None) -> Examples:
    """The examples of ``trace`` for a step of ``step_frames`` frames."""
    if step_frames < 1:
        raise BadTrace(f"step: expected at least one frame, got {step_frames}")
    stride = step_frames if stride is None else stride
    if stride < 1:
        raise BadTrace(f"stride: expected at least one frame, got {stride}")
    n = trace.frames
    k = step_frames
    starts = np.arange(0, max(n - k, 0), stride)
    if starts.size == 0:
        raise BadTrace(f"trace: {n} frames are too few for a step of {k} frames")
    session = trace.session
    ok = session[starts] == session[starts + k]
    ok &= ~_window_any(trace.skip, 1, k, starts)
    motors = np.column_stack([trace.motors[name] for name in trace.motors])
    changed = np.concatenate(([False], np.any(motors[1:] != motors[:-1], axis=1)))
    if k > 1:
        ok &= ~_window_any(changed, 1, k - 1, starts)
    starts = starts[ok]
    deltas = {}
    values = {}
    lost = {}
    for name, series in trace.features.items():
        failed = np.isnan(series).any(axis=1)
        change = series[starts + k] - series[starts]
        if name in trace.angular:
            change = (change + np.pi) % (2 * np.pi) - np.pi
        later = _window_any(failed, 1, k, starts)
        change[later | failed[starts]] = np.nan
        deltas[name] = change
        lost[name] = later & ~failed[starts]
        values[name] = series[starts]
    return Examples(
        start=starts,
        features=values,
        motors={name: m[starts] for name, m in trace.motors.items()},
        deltas=deltas,
        step_frames=k,
        lost=lost,
    )


def join_examples(parts: Sequence[tuple[Examples, int]]) -> Examples:
    """Examples of several traces as one set, each example of a part repeated ``k`` times.

    The weight says how many overlapping examples one of the part's stands
    for: steps that start every frame of an exploration come ``step /
    stride`` to a step, while an evaluation episode has one example per
    decision, a whole step, so it is repeated ``step / stride`` times to weigh
    the same. A feature a part lacks is NaN there (``start`` is kept per
    part, so it no longer indexes one trace).
    """
    if not parts:
        raise BadTrace("examples: expected at least one set to join, got none")
    steps = {ex.step_frames for ex, _ in parts}
    if len(steps) != 1:
        raise BadTrace(f"examples: expected one step length, got {sorted(steps)}")

    def column(get, name: str, ex: Examples, k: int, width: int) -> np.ndarray:
        table = get(ex)
        if name in table:
            return np.repeat(table[name], k, axis=0)
        fill = np.nan if width else False
        shape = (ex.count * k, width) if width else (ex.count * k,)
        return np.full(shape, fill)

    names = {name: ex.features[name].shape[1] for ex, _ in parts for name in ex.features}
    motors = {name for ex, _ in parts for name in ex.motors}
    return Examples(
        start=np.concatenate([np.repeat(ex.start, k) for ex, k in parts]),
        features={
            n: np.concatenate([column(lambda e: e.features, n, e, k, w) for e, k in parts])
            for n, w in names.items()
        },
        motors={
            n: np.concatenate([np.repeat(e.motors[n], k) for e, k in parts]) for n in sorted(motors)
        },
        deltas={
            n: np.concatenate([column(lambda e: e.deltas, n, e, k, w) for e, k in parts])
            for n, w in names.items()
        },
        step_frames=steps.pop(),
        lost={
            n: np.concatenate([column(lambda e: e.lost, n, e, k, 0) for e, k in parts])
            for n in names
        },
    )


def select(ex: Examples, keep: np.ndarray) -> Examples:
    """The examples where ``keep`` holds."""
    return Examples(
        start=ex.start[keep],
        features={n: v[keep] for n, v in ex.features.items()},
        motors={n: v[keep] for n, v in ex.motors.items()},
        deltas={n: v[keep] for n, v in ex.deltas.items()},
        step_frames=ex.step_frames,
        lost={n: v[keep] for n, v in ex.lost.items()},
    )
