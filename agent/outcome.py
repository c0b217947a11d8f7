"""How a push's agent ended its episode: the ending, and what it did on the way.

:class:`agent.pushagent.PushAgent` ends each episode with an
:class:`AgentOutcome`; its :class:`Ending` is the push record's ``ending``.
"""

from __future__ import annotations

import enum
from dataclasses import dataclass

from agent.monitor import StepOutcome

__all__ = ["AgentOutcome", "Ending"]


class Ending(enum.Enum):
    """How a push ended (its record's ``ending``)."""

    REACHED = "reached"
    """The robot saw the object within its aim of the goal."""
    IN_CELL = "in cell"
    """The object is in the goal cell, so no plan has a step, but not within the aim."""
    NO_PLAN = "no plan"
    """The planner found no plan from the state the robot observed (``status`` says why)."""
    REPLANS = "gave up"
    """More than ``plan.max_replans`` replans."""
    LOST = "lost"
    """For ``plan.lost_seconds`` the robot neither recognised the object nor saw it
    where it believed it was."""
    UNSEEN = "unseen"
    """The robot looked around and never saw the object."""
    OUT_OF_TIME = "out of time"
    """The time the push may last passed (:meth:`planner.pose.PoseDomain.seconds`)."""


@dataclass(frozen=True)
class AgentOutcome:
    """What :class:`PushAgent` did in an episode: its first plan, every step's outcome,
    its replans, the planner's seconds per plan, how its last planning ended
    (``status``, ``message``) and how the push ended (:class:`Ending`)."""

    plan: tuple[str, ...]
    steps: tuple[StepOutcome, ...]
    replans: int
    planner_seconds: tuple[float, ...]
    status: str
    message: str
    ending: Ending
