"""The law runner: a decision every learner step, its command held for the step.

The learner measured every change over one learner step (``learn.step_seconds``,
several frames), so a law is run the way it was learned: the back-chaining
:class:`~planner.executive.Executive` chooses a command from the frame's
features, the command is held for ``decide_every`` frames, then the next one
is chosen. Evaluation episodes and plan execution both run their laws through
this one loop; :meth:`LawRunner.steps` is the plan step's form of it (run one
law until a condition holds or its budget is spent), a generator of commands
that answers an environment's observations one frame at a time
(:class:`agent.pushagent.PushAgent`).

The motors are named ``drive`` and ``turn`` (:data:`agent.specs.MOTORS`): the
order of a command's values and of the learner's motor arrays.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Generator, Mapping, Sequence
from typing import Protocol

import numpy as np

from agent.body import Percept
from agent.specs import MOTORS
from learner.laws import ControlLaw
from planner.executive import PAPER, Chaining, Decision, Executive, feature_value
from sim.types import Command

__all__ = ["LawRunner", "Senses"]


class LawRunner:
    """Runs ``laws`` through the executive, choosing a command every ``decide_every`` frames
    from the motor set ``motors`` (the random command of an unmet chain) with ``rng``;
    ``chaining``: see :class:`planner.executive.Chaining`. The runner keeps what the
    executive's memory reads: each scalar feature's last seen value, until
    :meth:`forget`."""

    def __init__(
        self,
        laws: Sequence[ControlLaw],
        motors: Sequence[tuple[float, float]],
        decide_every: int,
        rng: np.random.Generator,
        chaining: Chaining = PAPER,
    ) -> None:
        self.executive = Executive(list(laws), motors, MOTORS, rng, chaining)
        self._remember = chaining.memory
        self._seen: dict[str, float] = {}
        self.decide_every = decide_every
        self._held = Command(0.0, 0.0)
        self._left = 0

    @property
    def idle(self) -> bool:
        """Whether the last decision's step is over (or none was made): the next
        :meth:`step` decides anew."""
        return self._left == 0

    def release(self) -> None:
        """Drop the held command: the next :meth:`step` decides anew (the robot was
        made to do something else, or the scene changed)."""
        self._left = 0

    def forget(self) -> None:
        """Forget what was last seen (another object is in play, or the scene was set anew)."""
        self._seen.clear()

    def step(
        self, law: str, features: Mapping[str, tuple[float, ...]]
    ) -> tuple[Command, Decision | None]:
        """The command for this frame while running ``law``, and the decision made at
        this frame (None while a command is held)."""
        decision = None
        if self._remember:  # the executive reads the memory only with chaining.memory
            for name in features:
                value = feature_value(features, name)
                if math.isfinite(value):
                    self._seen[name] = value
        if self._left == 0:
            decision = self.executive.decide(law, features, self._seen)
            self._held = Command(*decision.command)
            self._left = self.decide_every
        self._left -= 1
        return self._held, decision

    def steps(
        self, senses: Senses, law: str, done: Callable[[], bool], budget: int, limit: int
    ) -> Generator[Command, None, bool]:
        """Run ``law`` until ``done()`` (looked at every frame), for at most ``budget``
        frames and not beyond frame ``limit``: yields the command of each frame, and
        returns whether it got done. Between two yields the caller acts out the
        command and senses, so ``senses`` (a :class:`~agent.body.Body`, or an agent's
        view of an environment's frames) holds the frame the next command is for."""
        self.release()
        used = 0
        while used < budget and senses.frame < limit:
            if done():
                return True
            assert senses.percept is not None
            command, _ = self.step(law, senses.percept.features)
            yield command
            used += 1
        return done()


class Senses(Protocol):
    """What a law's run reads of the robot between commands: the frame's number, its
    percept and the simulated time (a :class:`~agent.body.Body` has them)."""

    @property
    def frame(self) -> int: ...

    @property
    def percept(self) -> Percept | None: ...

    @property
    def seconds(self) -> float: ...
