"""The config sections the application owns: exploring and evaluating.

The other sections belong to their layers (``sim.specs``, ``grounding.specs``,
``learner.specs``); :class:`playpen.config.Config` gathers them all.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from sim.errors import BadSpec
from sim.types import Command

__all__ = ["EvaluateConfig", "ExploreConfig"]


@dataclass(frozen=True)
class ExploreConfig:
    """Motor babbling: ``episodes`` of ``minutes`` each, a new command every ``hold_seconds``.

    ``motor_commands`` is the motor set M as (drive m/s, turn rad/s) pairs; the
    default is the paper's {(0.15, 0), (0, 0.3), (0, -0.3)}. The paper babbled
    for 4 episodes; here 8 are the default, because the simulated robot pushes
    its object in ~2 % of frames, and 4 x 5 minutes hold too few pushes for the
    push law to pass the learner's tests (docs/architecture.md, "Exploration
    length").
    """

    episodes: int = 8
    minutes: float = 5.0
    hold_seconds: float = 2.0
    motor_commands: tuple[tuple[float, float], ...] = ((0.15, 0.0), (0.0, 0.3), (0.0, -0.3))

    def __post_init__(self) -> None:
        if self.episodes < 1:
            raise BadSpec("episodes", f"expected at least 1, got {self.episodes}")
        for name in ("minutes", "hold_seconds"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value > 0):
                raise BadSpec(name, f"expected a positive number, got {value}")
        if not self.motor_commands:
            raise BadSpec("motor_commands", "expected at least one [drive, turn] pair, got none")
        for pair in self.motor_commands:
            if not all(math.isfinite(v) for v in pair):
                raise BadSpec("motor_commands", f"expected finite numbers, got {list(pair)}")

    @property
    def commands(self) -> tuple[Command, ...]:
        """The motor set as :class:`Command` values."""
        return tuple(Command(*pair) for pair in self.motor_commands)


@dataclass(frozen=True)
class EvaluateConfig:
    """Evaluating a candidate law by running it (paper, "Evaluation").

    Each law gets one episode of ``minutes`` in which the robot, wherever it
    would babble, runs the law through the back-chaining executive, choosing
    a command every learner step. A law is accepted when the F-measure of
    its runs is at least ``min_f_measure`` (the paper's 0.8) and its context
    held in at least ``min_applicability`` of the decisions. The paper's
    figure for the latter is lost from its text; 0.05 (one decision in 20)
    keeps a law whose context back-chaining can bring about now and then and
    drops one whose context the robot can hardly ever meet, which would be
    of no use to a plan.
    """

    minutes: float = 5.0
    min_f_measure: float = 0.8
    min_applicability: float = 0.05

    def __post_init__(self) -> None:
        if not (math.isfinite(self.minutes) and self.minutes > 0):
            raise BadSpec("minutes", f"expected a positive number, got {self.minutes}")
        for name in ("min_f_measure", "min_applicability"):
            value = getattr(self, name)
            if not (math.isfinite(value) and 0 <= value <= 1):
                raise BadSpec(name, f"expected a number in [0, 1], got {value}")
