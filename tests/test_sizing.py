"""The pose domain's sizes from the laws' measured effects, and the model's fidelity.

:mod:`planner.sizing` takes the cell from the drive law's per-step displacement
and each action's step budget from its law's rate; :func:`agent.push.fidelity`
sums a push's steps per action kind. On a real run, the evaluation records the
effects the sizes come from.
"""

from __future__ import annotations

import math

import pytest

from agent.monitor import StepOutcome
from agent.push import fidelity
from learner.effects import Effect
from planner.errors import PlannerError
from planner.sizing import size_lattice

DRIVE = Effect(0.105, 0.002, 66, "evaluation")
TURN = Effect(0.21, 0.0015, 171, "evaluation")
PUSH = Effect(0.059, 0.02, 39, "evaluation")
IDS = {"move": "drive-law", "turn-up": "left-law", "turn-down": "right-law", "push": "push-law"}


def test_the_cell_is_the_drive_laws_step_and_every_figure_is_named():
    sizing = size_lattice({"move": DRIVE, "turn-up": TURN, "push": PUSH}, IDS, None, 8)
    assert sizing.cell == 0.1
    assert "drive-law moved the robot 0.105 m a step" in sizing.notes[0]
    assert "left-law turned the robot 12 deg a step" in sizing.notes[1]
    # a turn needs 3.7 steps a sector: twice that is under the floor of 8
    assert sizing.budgets == {"move": 8, "push": 8, "turn-up": 8}


def test_a_faster_drive_widens_the_cell_and_a_fixed_cell_wins():
    fast = Effect(0.21, 0.004, 60, "evaluation")
    assert size_lattice({"move": fast}, IDS, None, 8).cell == 0.21
    fixed = size_lattice({"move": fast}, IDS, 0.1, 8)
    assert fixed.cell == 0.1
    assert "fixed by the config (plan.cell)" in fixed.notes[0]


def test_a_step_whose_cell_would_outgrow_the_tolerance_is_split():
    # half a 0.21 m cell's diagonal is 0.148 m: the goal cell would reach beyond a
    # 0.10 m tolerance, so the step gives two cells; 0.105 m cells fit as they are
    fast = Effect(0.21, 0.004, 60, "evaluation")
    split = size_lattice({"move": fast}, IDS, None, 8, tolerance=0.1)
    assert split.cell == 0.1
    assert "in 2 so that the goal cell lies within the tolerance" in split.notes[0]
    assert size_lattice({"move": fast}, IDS, None, 8, tolerance=0.2).cell == 0.21
    three = size_lattice({"move": Effect(0.45, 0.004, 60, "evaluation")}, IDS, None, 8, 0.1)
    assert three.cell == 0.11  # in 4: 0.15 m cells would reach 0.106 m from their centre
    assert size_lattice({"move": DRIVE}, IDS, None, 8, tolerance=0.1).cell == 0.1


def test_a_push_lasts_as_many_manoeuvres_as_the_measured_rates_allow():
    both = {"move": DRIVE, "turn-up": TURN, "turn-down": TURN}
    default = size_lattice(both, IDS, None, 8, step_seconds=0.7)
    # a turn to a random heading: (0+1+2+3+4+3+2+1)/8 = 2 sectors of 3.74 steps; a cell
    # at 0.105 m a step: 0.95 steps; 40 manoeuvres of 0.7 s steps
    per_sector = (math.pi / 4) / TURN.mean
    expected = 40 * (2 * per_sector + 0.1 / DRIVE.mean) * 0.7
    assert default.seconds == pytest.approx(expected, abs=0.05)
    assert "40 manoeuvres" in default.notes[-1]
    half = Effect(TURN.mean / 2, 0.001, 100, "evaluation")
    halves = {"move": DRIVE, "turn-up": half, "turn-down": half}
    slow = size_lattice(halves, IDS, None, 8, None, 0.7)
    one_way = size_lattice({"move": DRIVE, "turn-down": TURN}, IDS, None, 8, None, 0.7)
    # turning at half the speed nearly doubles it; turning one way only, the long way
    # round to face left, takes 3.5 sectors on average instead of 2
    assert slow.seconds == pytest.approx(40 * (4 * per_sector + 0.1 / DRIVE.mean) * 0.7, abs=0.05)
    assert one_way.seconds == pytest.approx(
        40 * (3.5 * per_sector + 0.1 / DRIVE.mean) * 0.7, abs=0.05
    )
    assert default.seconds < one_way.seconds < slow.seconds
    fixed = size_lattice(both, IDS, None, 8, step_seconds=0.7, seconds=100.0)
    assert fixed.seconds == 100.0
    assert "fixed by the config (plan.max_seconds)" in fixed.notes[-1]
    assert size_lattice(both, IDS, None, 8).seconds is None  # not timed here


def test_a_slower_turn_gets_more_steps_for_a_sector():
    slow = Effect(0.105, 0.001, 170, "exploration")
    sizing = size_lattice({"move": DRIVE, "turn-down": slow}, IDS, None, 8)
    assert sizing.budgets["turn-down"] == math.ceil(2 * (math.pi / 4) / 0.105)  # 15
    assert sizing.budget("turn-up", 8) == 8  # unmeasured: the floor
    assert "of its exploration" in sizing.notes[1]


def test_a_robot_that_only_reverses_takes_its_cell_from_the_reverse():
    ids = {**IDS, "back": "reverse-law"}
    sizing = size_lattice({"back": Effect(0.104, 0.002, 50, "evaluation")}, ids, None, 8)
    assert sizing.cell == 0.1
    assert "reverse-law moved the robot" in sizing.notes[0]


def test_an_unmeasured_drive_is_refused_unless_the_cell_is_fixed():
    never = Effect(math.nan, math.nan, 0, "exploration")
    with pytest.raises(PlannerError, match="never measured; fix the cell"):
        size_lattice({"move": never}, IDS, None, 8)
    assert size_lattice({"move": never}, IDS, 0.1, 8).cell == 0.1


def test_fidelity_counts_each_kind_and_the_replans_it_caused():
    def step(action, came_true, replanned, same=True):
        predicted = (0, 0, -3, 0, 0)
        perceived = predicted if same else (0, 0, -4, 0, 0)
        return StepOutcome(
            action,
            (),
            "law",
            "done" if came_true else "deviated",
            1.0,
            predicted,
            perceived,
            came_true,
            replanned,
        )

    steps = [
        step("move-s0", True, False),
        step("move-s0", True, False, same=False),
        step("move-s1", False, True, same=False),
        step("turn-up", True, False),
        step("push-s0", False, False, same=False),  # reached the goal on it: no replan
    ]
    table = fidelity(steps)
    assert table["move"] == {"steps": 3, "came_true": 2, "exact": 1, "replans": 1, "share": 2 / 3}
    assert table["turn-up"]["share"] == 1.0
    assert table["push"] == {"steps": 1, "came_true": 0, "exact": 0, "replans": 0, "share": 0.0}


def test_the_evaluation_records_the_effects_the_lattice_is_sized_from(default_evaluated):
    from playpen.records import read_evaluation

    run = default_evaluated[0]
    config = run.read_config()
    evaluation = read_evaluation(run)
    drive = evaluation["robot-position:direction[robot-heading]"].effect
    step = config.learn.step_seconds
    # the drive's measured step is its speed times the learner's step, give or take
    assert drive is not None
    assert drive.mean == pytest.approx(0.15 * step, rel=0.2)
    assert drive.steps >= 10
    assert drive.source == "evaluation"
    turn = evaluation["robot-heading-angle:up"].effect
    assert turn.mean == pytest.approx(0.3 * step, rel=0.2)
