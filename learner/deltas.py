"""Changes over the learner's own time step.

With a step of ``k`` frames, an example starts at frame ``t`` and pairs the
features and motor command at ``t`` with the change ``p(t + k) - p(t)``. An
example exists only where the step stays inside one session, crosses no
skipped frame (``skip`` at ``t + 1 .. t + k``) and keeps one motor command
throughout (``t .. t + k - 1``); a feature's change is NaN where the feature
failed at any frame of the step. Changes of angular features are wrapped to
[-pi, pi). Examples start every ``stride`` frames (default ``k``: the steps do
not overlap, so no change is counted twice).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from learner.errors import BadTrace
from learner.trace import FeatureTrace

__all__ = ["Examples", "examples"]


@dataclass(frozen=True, eq=False)
class Examples:
    """Training examples: ``start`` frames, values there, and the change over each step."""

    start: np.ndarray
    features: dict[str, np.ndarray]
    motors: dict[str, np.ndarray]
    deltas: dict[str, np.ndarray]
    step_frames: int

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
    for name, series in trace.features.items():
        failed = np.isnan(series).any(axis=1)
        change = series[starts + k] - series[starts]
        if name in trace.angular:
            change = (change + np.pi) % (2 * np.pi) - np.pi
        change[_window_any(failed, 0, k + 1, starts)] = np.nan
        deltas[name] = change
        values[name] = series[starts]
    return Examples(
        start=starts,
        features=values,
        motors={name: m[starts] for name, m in trace.motors.items()},
        deltas=deltas,
        step_frames=k,
    )
