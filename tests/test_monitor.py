"""The plan monitor on a hand-made world: when a step of a plan is over."""

from __future__ import annotations

from types import SimpleNamespace

import pytest

from agent.monitor import View, execute
from planner.lattice import PoseGeometry
from planner.pose import pose_domain
from planner.solve import PlanStep
from sim.types import Command
from tests.support import FEATURES
from tests.support import POSE_LAWS as LAWS
from tests.support import POSE_PUSH as PUSH

CELL = 0.1
CONTACT = 0.34


class _World:
    """A robot pushing the object along +x at 1 cm a frame, the object sliding
    ``aside`` (m) a frame across (off the row of cells the plan pushes it along)."""

    def __init__(self, aside: float, seen: bool) -> None:
        self.aside = aside
        self.seen = seen
        self.object = (-0.3, 0.02)  # the target is (0, 0): the object is 3 cells short
        self.belief = SimpleNamespace(object=self.object)  # where the robot believes it is
        self.frame = 0
        self.seconds = 0.0
        self.percept = None
        self._sense()

    def _sense(self) -> None:
        features = {
            "robot-position": (self.object[0] - CONTACT, 0.02),
            "robot-heading": (1.0, 0.0),
            "min-distance": (0.15,),
            "mean-index": (0.0,),
        }
        self.percept = SimpleNamespace(features=features)

    def run_law(self, law: str, done, action: str, budget: int = 200):
        for _ in range(budget):
            if done():
                return True
            yield Command(0.15, 0.0)
            self.object = (self.object[0] + 0.01, self.object[1] + self.aside)
            self.frame += 1
            self.seconds += 0.1
            if self.seen:
                self.belief.object = self.object
            self._sense()
        return done()


@pytest.mark.parametrize(
    ("aside", "seen", "frames", "outcome"),
    [
        (0.0, True, range(4, 7), "done"),  # into the next cell: half a cell on, at its edge
        (0.01, True, range(7, 10), "deviated"),  # slid beside it: a cell on, less a quarter
        # not recognised while pushed: the robot went a cell on, less a quarter, and
        # believes the object is where it was, so the robot is in it
        (0.0, False, range(7, 10), "deviated"),
    ],
)
def test_a_push_step_ends_once_the_object_has_gone_a_cell(aside, seen, frames, outcome):
    domain = pose_domain(
        LAWS, PoseGeometry(cell=CELL, contact=CONTACT, reach=0.6, floor=0.6), FEATURES
    )
    world = _World(aside, seen)
    view = View(domain, world, world.belief, (0.0, 0.0), PUSH)
    state = view.state()
    assert state.offset == domain.geometry.contact_offset(0)
    step = PlanStep("push-s0", ("o", "c-from", "c-to"))
    steps: list = []
    commands = execute(view, [step], state, world.run_law, steps, lambda: False)
    sent = 0
    try:
        while True:
            next(commands)
            sent += 1
    except StopIteration as stop:
        deviated = stop.value
    # not the law's whole budget (200 frames, 2 m), which carried the object past
    assert sent in frames
    assert steps[0].outcome == outcome
    assert deviated == (outcome == "deviated")


@pytest.mark.parametrize(
    ("offset", "at_contact"),
    [
        ((-3.05, 1.93), True),  # touching 11 degrees off the diagonal: 1.07 cells from (-3, 3)
        ((-2.52, 2.52), True),  # straight behind the object, in contact
        ((-3.6, 1.4), False),  # more than a cell from where contact is: another offset
    ],
)
def test_in_contact_on_a_diagonal_the_robot_is_at_the_contact_offset(offset, at_contact):
    contact = 0.356  # a default run's (2026-12-17): the diagonal offset (-3, 3) lies 0.42 m out
    domain = pose_domain(
        LAWS, PoseGeometry(cell=CELL, contact=contact, reach=0.6, floor=0.6), FEATURES
    )
    features = {
        "robot-position": (offset[0] * CELL, offset[1] * CELL),
        "robot-heading": (1.0, -1.0),  # sector 7, pushing down and to the right
        "min-distance": (0.15,),  # in the push law's context
        "mean-index": (0.0,),
    }
    body = SimpleNamespace(percept=SimpleNamespace(features=features))
    view = View(domain, body, SimpleNamespace(object=(0.0, 0.0)), (0.0, 0.0), PUSH)
    state = view.state()
    assert state.sector == 7
    assert (state.offset == domain.geometry.contact_offset(7)) == at_contact
    assert domain.geometry.contact_offset(7) == (-3, 3)
