"""The object's position as the learner reads it: one frame's, or a few frames' mean.

An object's position is its shape model's, registered to the image of one
scan, and it carries that scan's noise: about 1.7 mm (sd, each axis) on the
default laser, three times that with 3 cm range noise, independently from
frame to frame. A standing box then changes over a learner step by as much as
a slow push, and the threshold of significant change (ε) that divides the two
rises with the noise. The learner's view can read each frame's position as
the mean of the few readings centred on it, within one track
(:func:`grounding.smoothing.stretch_means`): a centred mean leaves a steady
push as it was and divides white noise's variance by the frames averaged. At
a command's start and end the window reaches into the neighbouring
command's frames, so a push that starts and stops with the learner's step
reads short (about 17 % for 7 frames with 5 averaged), in exploration and
evaluation alike.

**How many frames, from the data.** With ``learn.average = "data"`` (the
default) the exploration's own readings say: the white noise ``s`` of
``object-position`` is fitted to its changes over a few lags within each
track (:func:`grounding.smoothing.reading_noise`, the fit that sets the
robot's pose smoother), and the frames averaged are the fewest, odd, that
bring ``s / sqrt(frames)`` to ``learn.reading_noise`` (3 mm) or below, and at
most the frames of the learner's step (chosen first, on the readings as
grounded), so that a step's two ends never share a reading. A fixed
``learn.average_frames`` must be odd and no more than the step's frames.
The default laser's noise is below 3 mm, so its position is read frame by
frame, as the paper's robot read it; a noisier laser's is averaged over as
many frames as its noise needs. ``learn.average =
"fixed"`` averages ``learn.average_frames`` (1: none, the paper's protocol).

The choice is recorded in ``step.json`` (``"average"``) and every later
stage reads the run's positions the same way (:func:`playpen.records.learned_config`
fixes it): the evaluation's counting of a law's runs, the refinement, the
report's thresholds. Only the learner's view is averaged; the robot decides
from each frame's percepts, and the trace on disk is as grounded.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Annotated, Any

import numpy as np

from grounding.smoothing import reading_noise, stretch_means
from learner.errors import BadTrace
from learner.specs import STEP_RULES
from playpen.config import Config
from playpen.errors import ConfigError
from spec.fields import NonNegativeFloat, OneOf, PositiveInt, build, check_fields

__all__ = ["AVERAGED", "Averaging", "averaged", "choose_averaging", "stretches"]

AVERAGED = ("object-position",)
"""The features whose readings may be averaged over frames: the object's position,
registered afresh each frame. The robot's own pose is smoothed in grounding already
(:mod:`grounding.smoothing`); ``min-distance`` and ``mean-index`` are read over a
window of rays that widens with the laser's noise."""


@dataclass(frozen=True)
class Averaging:
    """How many ``frames`` each reading of :data:`AVERAGED` is averaged over, by ``rule``
    (``"data"`` or ``"fixed"``), with the reading noise measured (m, sd; None when not
    measured) and the reason in one sentence."""

    rule: Annotated[str, OneOf(STEP_RULES)]
    frames: PositiveInt
    noise: NonNegativeFloat | None
    reason: str

    def __post_init__(self) -> None:
        check_fields(self)

    def as_json(self) -> dict[str, Any]:
        """Plain data for ``step.json`` (:meth:`from_json` reads it back)."""
        return {
            "rule": self.rule,
            "frames": self.frames,
            "noise": self.noise,
            "reason": self.reason,
        }

    @classmethod
    def from_json(cls, data: dict[str, Any]) -> Averaging:
        """What :meth:`as_json` wrote; :class:`spec.fields.BadField`, naming the field, when
        it is malformed (:func:`spec.fields.build`)."""
        return build(cls, data)


NOT_AVERAGED = Averaging(
    "fixed", 1, None, "the laws were learned before readings could be averaged"
)
"""What a ``step.json`` written before averaging stands for: every reading its own."""


def stretches(trace: dict[str, np.ndarray], skip: np.ndarray) -> np.ndarray:
    """A label per frame, one for each stretch of one object track within one episode
    between frames in ``skip`` (the experimenter's moves): a mean is taken within one
    stretch only. Frames of no track, or skipped, are -1."""
    track = np.asarray(trace["object_track"])
    episode = np.asarray(trace["episode"])
    skip = np.asarray(skip, dtype=bool)
    cut = np.ones(len(track), dtype=bool)
    cut[1:] = (track[1:] != track[:-1]) | (episode[1:] != episode[:-1]) | skip[1:] | skip[:-1]
    return np.where((track >= 0) & ~skip, np.cumsum(cut) - 1, -1)


def _odd_at_most(frames: int) -> int:
    return max(1, frames if frames % 2 else frames - 1)


def _readings(trace: dict[str, np.ndarray], skip: np.ndarray) -> np.ndarray | None:
    """The stretch labels of ``trace``'s frames (:func:`stretches`), or None when it has
    no object readings to average; BadTrace when its arrays do not hold together."""
    if not all(name in trace for name in AVERAGED) or "object_track" not in trace:
        return None
    frames = len(trace["object_track"])
    for name in (*AVERAGED, "episode"):
        if len(trace[name]) != frames:
            raise BadTrace(
                f"{name}: expected one row per frame of object_track ({frames}), "
                f"got {len(trace[name])}"
            )
    if len(skip) != frames:
        raise BadTrace(f"skipped frames: expected {frames} flags, got {len(skip)}")
    return stretches(trace, skip)


def choose_averaging(
    config: Config,
    trace: dict[str, np.ndarray],
    skip: np.ndarray,
    step_frames: int | None = None,
) -> Averaging:
    """How the readings of ``trace`` (an exploration's) are to be averaged, by
    ``config.learn``: see the module docstring. ``step_frames``: the learner's step
    (default: ``learn.step_seconds``'s frames), which a window may not exceed, so that
    a step's two ends never share a reading. ConfigError when a fixed number of frames
    exceeds it; BadTrace when the trace's arrays do not hold together."""
    spec = config.learn
    step = max(1, round(spec.step_seconds * config.rate_hz)) if step_frames is None else step_frames
    if spec.average == "fixed":
        if spec.average_frames > step:
            raise ConfigError(
                f"config key 'learn.average_frames': expected at most the learner's step, "
                f"{step} frames, so that a step's two ends share no reading; "
                f"got {spec.average_frames}"
            )
        return Averaging(
            "fixed", spec.average_frames, None, f"learn.average_frames = {spec.average_frames}"
        )
    widest = _odd_at_most(step)
    labels = _readings(trace, skip)
    noise = None
    if labels is not None:
        noise = reading_noise(np.asarray(trace[AVERAGED[0]], dtype=float), labels)
    target = spec.reading_noise
    if noise is None:
        return Averaging("data", 1, None, "too few readings of the object to measure their noise")
    if noise <= target:
        return Averaging(
            "data",
            1,
            noise,
            f"the object's position reads with {100 * noise:.2g} cm of noise, within "
            f"learn.reading_noise ({100 * target:.2g} cm), frame by frame",
        )
    need = math.ceil((noise / target) ** 2)
    frames = min(need if need % 2 else need + 1, widest)
    capped = " (at most a step's frames)" if frames < need else ""
    return Averaging(
        "data",
        frames,
        noise,
        f"the object's position reads with {100 * noise:.2g} cm of noise, more than "
        f"learn.reading_noise ({100 * target:.2g} cm): averaged over {frames} frames{capped}, "
        f"{100 * noise / math.sqrt(frames):.2g} cm",
    )


def averaged(trace: dict[str, np.ndarray], skip: np.ndarray, frames: int) -> dict[str, np.ndarray]:
    """``trace`` with each feature of :data:`AVERAGED` it holds read as the mean of
    ``frames`` centred readings of one stretch (:func:`stretches`); ``trace`` itself
    when ``frames`` is 1. Averaging needs ``object_track``: a KeyError naming it."""
    if frames <= 1:
        return trace
    labels = _readings(trace, skip)
    if labels is None:
        if any(name in trace for name in AVERAGED):
            raise KeyError(
                "object_track (learn.average_frames > 1 averages the object's readings "
                'within one track; ground the run again, or set learn.average = "fixed" '
                "with learn.average_frames = 1)"
            )
        return trace
    return {**trace, **{name: stretch_means(trace[name], labels, frames) for name in AVERAGED}}
