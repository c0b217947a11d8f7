"""The plan monitor: the abstract state read off the robot's percepts, and a plan run
step by step against it.

:class:`View` turns what the robot perceives (its pose features, and where it
believes the object is) into a :class:`~planner.pose.PoseState`. :func:`execute`
runs a plan's steps, each with the law its action came from, watching every
frame for the step's effect (the robot in the next offset, ahead or behind,
the heading in the next sector, the object in the next cell), and says whether the plan deviated:
the state after a step was not the one it expected, within slack.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Generator, Mapping, Sequence
from dataclasses import dataclass
from typing import Protocol

import numpy as np

from agent.runner import Senses
from grounding.features import named
from learner.laws import ControlLaw
from planner.lattice import DIRECTIONS, SECTORS, PoseState, action_kind
from planner.pose import PoseDomain
from planner.solve import PlanStep
from sim.types import Command, wrap_angle
from spec.kinds import HEADING, POSITION, ROBOT

__all__ = ["StepOutcome", "View", "execute"]

_POSITION, _HEADING = named(ROBOT, POSITION), named(ROBOT, HEADING)
_SLACK = 0.75  # cells (or sectors) off the plan's state before a step counts as deviated
_CENTRED = 0.3  # a turn ends this near (in sectors) its sector's centre
_ARRIVED = 0.3  # a move ends this near (in cells) its offset's centre, or as far as a step goes


class ObjectBelief(Protocol):
    """Where the robot believes the object is (None: not seen yet)."""

    object: tuple[float, float] | None


@dataclass(frozen=True)
class StepOutcome:
    """One plan step as it went: ``outcome`` is ``done`` (its effect was observed),
    ``deviated`` (it ended in a state the plan did not expect) or ``budget``.

    The model's fidelity: ``predicted`` is the abstract state the domain said
    the step leads to, ``perceived`` the one the robot read off its percepts
    when it ended (each as object cell x, y; robot offset x, y; sector);
    ``came_true`` whether the predicted effect came true (the step is ``done``:
    its effect observed, the percepts within the monitor's slack of
    ``predicted``), ``replanned`` whether the step led to a new plan (one whose
    effect did not come true, unless the push reached its goal on it).
    """

    action: str
    arguments: tuple[str, ...]
    law: str
    outcome: str
    sim_seconds: float
    predicted: tuple[int, ...] = ()
    perceived: tuple[int, ...] = ()
    came_true: bool = False
    replanned: bool = False


def _cells(state: PoseState) -> tuple[int, ...]:
    return (*state.cell, *state.offset, state.sector)


@dataclass(frozen=True, eq=False)
class View:
    """The abstract state as the robot reads it off its percepts."""

    domain: PoseDomain
    body: Senses
    belief: ObjectBelief
    target: tuple[float, float]
    push: ControlLaw

    def robot(self) -> tuple[tuple[float, float], float]:
        """The robot's position and heading, as it perceives them."""
        features = self._features()
        x, y = features[_POSITION]
        hx, hy = features[_HEADING]
        return (float(x), float(y)), math.atan2(hy, hx)

    def _features(self) -> Mapping[str, tuple[float, ...]]:
        assert self.body.percept is not None
        return self.body.percept.features

    def _object(self) -> tuple[float, float]:
        assert self.belief.object is not None
        return self.belief.object

    def _continuous(self) -> tuple[tuple[float, float], tuple[float, float], float]:
        robot, heading = self.robot()
        obj, c = self._object(), self.domain.geometry.cell
        offset = ((robot[0] - obj[0]) / c, (robot[1] - obj[1]) / c)
        cell = ((obj[0] - self.target[0]) / c, (obj[1] - self.target[1]) / c)
        return offset, cell, heading

    def in_contact(self) -> bool:
        """Whether the push law's context holds now."""
        features = self._features()
        return all(
            bool(atom.holds(np.asarray(features[atom.variable][0], dtype=float)))
            for atom in self.push.context
        )

    def state(self) -> PoseState:
        """The observed state; in contact (the push law's context holds) within a cell of
        the contact point of the robot's sector, the robot *is* at its contact offset.
        Measured from the point, not the offset: on a diagonal sector the offset lies
        up to half a cell farther out on each axis, and a robot touching the can 11 degrees off the
        sector's line, 1.07 cells from the offset, read as out of contact at every
        turn, so that 61 replans turned it back and forth (fresh seed 103)."""
        robot, heading = self.robot()
        state = self.domain.state_of(robot, heading, self._object(), self.target)
        offset, _, _ = self._continuous()
        geometry = self.domain.geometry
        if self.in_contact() and _gap(offset, geometry.contact_point(state.sector)) <= 1.0:
            state = PoseState(state.cell, geometry.contact_offset(state.sector), state.sector)
        return state

    def at_offset(self, now: PoseState, expected: PoseState) -> bool:
        """Whether a move has brought the robot to ``expected``'s offset: ``now`` reads it,
        and the robot stands within :data:`_ARRIVED` of its centre (or at the contact
        offset, which :meth:`state` reads from the contact itself). Read off the rounded
        state alone, a move that began on the edge of its cell was done at once: the
        robot stayed on the edge, a turn in place moved it back across, and on seed 463's
        right turn only a push went round so, 149 turns in all, until its time ran out."""
        if now.offset != expected.offset:
            return False
        if expected.offset == self.domain.geometry.contact_offset(expected.sector):
            return True
        offset, _, _ = self._continuous()
        return _gap(offset, expected.offset) <= _ARRIVED

    def centred(self, sector: int) -> bool:
        """Whether the heading is within :data:`_CENTRED` of ``sector``'s centre."""
        _, heading = self.robot()
        width = 2 * math.pi / SECTORS
        turn = wrap_angle(heading - sector * width)
        return abs(turn) <= _CENTRED * width

    def near(self, expected: PoseState) -> bool:
        """Whether the percepts are within slack of ``expected`` (no deviation): the
        observed state is ``expected``, or each of its parts is near it."""
        if self.state() == expected:
            return True
        offset, cell, heading = self._continuous()
        sector = 2 * math.pi / SECTORS
        turn = wrap_angle(heading - expected.sector * sector)
        if abs(turn) > _SLACK * sector or _gap(cell, expected.cell) > _SLACK:
            return False
        geometry = self.domain.geometry
        if (
            expected.offset == geometry.contact_offset(expected.sector)
            and self.in_contact()
            and _gap(offset, geometry.contact_point(expected.sector)) <= 1.0
        ):
            return True
        rounded = (round(offset[0]), round(offset[1]))
        if not geometry.allowed(rounded):
            # too near the object to be a state of its own: it is the expected
            # offset when that is a neighbour (else every turn in place, shifting
            # the robot's centre a little, would flip it between two offsets)
            return _gap(offset, expected.offset) <= 1.0
        return _gap(offset, expected.offset) <= _SLACK


def _gap(a: Sequence[float], b: Sequence[float]) -> float:
    return max(abs(a[0] - b[0]), abs(a[1] - b[1]))


def _went(
    view: View,
    expected: PoseState,
    start: tuple[float, float],
    now: tuple[float, float] | None,
    sign: int = 1,
) -> bool:
    """Whether a point has gone from ``start`` to ``now`` (default: the robot's position)
    as far along ``expected``'s sector (against it, with ``sign`` -1) as one lattice
    step goes, less a quarter cell."""
    if now is None:
        now, _ = view.robot()
    dx, dy = DIRECTIONS[expected.sector]
    dx, dy = sign * dx, sign * dy
    length = math.hypot(dx, dy)
    along = ((now[0] - start[0]) * dx + (now[1] - start[1]) * dy) / length
    return along >= (length - 0.25) * view.domain.geometry.cell


def execute(
    view: View,
    plan: Sequence[PlanStep],
    state: PoseState,
    run_law: Callable[[str, Callable[[], bool], str], Generator[Command, None, bool]],
    steps: list[StepOutcome],
    reached: Callable[[], bool],
) -> Generator[Command, None, bool]:
    """Run ``plan`` from ``state``, each step's outcome appended to ``steps``: yields the
    commands of its frames (``run_law``'s, :meth:`agent.runner.LawRunner.steps`, given
    the law's id, when the step is done, and the action, whose budget it runs for) and
    returns whether it deviated (and needs a new plan)."""
    body = view.body
    for step in plan:
        expected = state.after(step.action)
        law_id = view.domain.law_of[step.action]
        began = body.seconds
        robot_from, _ = view.robot()
        object_from = view.belief.object

        def arrived(
            expected: PoseState = expected,
            action: str = action_kind(step.action)[0],
            robot_from: tuple[float, float] = robot_from,
            object_from: tuple[float, float] | None = object_from,
        ) -> bool:
            # a move or a push is there, or has gone as far along the sector as the
            # step goes: a heading a little off the sector's centre passes beside the
            # cell, and a push that ran on for its whole budget carried the object
            # half a metre past it. The robot's own travel counts for a push too: in
            # contact the object goes where the robot goes, and an object pushed
            # face-on may not be recognised (one flat face does not pin its pose),
            # so that the robot's belief stays where it last saw it
            now = view.state()
            if action == "push":
                moved = view.belief.object
                return (
                    now.cell == expected.cell
                    or reached()
                    or (object_from is not None and _went(view, expected, object_from, moved))
                    or _went(view, expected, robot_from, None)
                )
            if action in ("move", "back"):
                sign = 1 if action == "move" else -1
                return view.at_offset(now, expected) or _went(
                    view, expected, robot_from, None, sign
                )
            return view.centred(expected.sector)

        done = yield from run_law(law_id, arrived, step.action)
        fine = view.near(expected)
        outcome = "done" if done and fine else ("deviated" if done else "budget")
        ended = reached()
        steps.append(
            StepOutcome(
                step.action,
                step.arguments,
                law_id,
                outcome,
                round(body.seconds - began, 3),
                predicted=_cells(expected),
                perceived=_cells(view.state()),
                came_true=outcome == "done",
                replanned=not ended and outcome != "done",
            )
        )
        if ended:
            return False
        if not (done and fine):
            return True
        state = expected
    return False
