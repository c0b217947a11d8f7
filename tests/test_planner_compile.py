"""The law domain compiled from hand-made laws, solved by both planners."""

from __future__ import annotations

import pytest
from unified_planning.io import PDDLWriter

from learner.conjunction import Atom
from planner.compile import law_domain
from planner.errors import PlannerError
from planner.solve import Status, solve
from tests.support import APPROACH, CHAIN, DOWN, PUSH, UP, hand_law

law = hand_law

LAWS = CHAIN


def test_landmarks_and_regions_come_from_the_context_thresholds():
    domain = law_domain(LAWS)
    assert domain.landmarks == {"mean-index": (-1.1, -0.7, 0.7, 1.1), "min-distance": (0.2,)}
    assert domain.region_of("mean-index", 0.0) == 2
    assert domain.region_of("mean-index", 1.3) == 4
    assert domain.holds_in(Atom("mean-index", "<=", 0.7)) == [0, 1, 2]
    assert domain.holds_in(Atom("mean-index", ">=", -0.7)) == [2, 3, 4]
    assert domain.law_of["min-distance-down"] == APPROACH.id


def test_each_up_down_law_moves_its_feature_one_region_under_its_context():
    text = PDDLWriter(law_domain(LAWS).base).get_domain()
    approach = text[text.index("(:action min-distance-down") :].split("(:action")[1]
    assert "(min-distance-down-to ?src ?dst)" in approach  # down: to a region it can reach
    assert "(mean-index-below-2 ?in-mean-index)" in approach  # mean-index <= 0.7, landmark 2
    assert "(mean-index-from-1 ?in-mean-index)" in approach  # mean-index >= -0.7, landmark 1
    assert "(not (min-distance-in ?src))" in approach


@pytest.mark.parametrize("planner", ["fast-downward", "pyperplan"])
def test_reaching_the_push_context_from_far_and_to_the_side_is_turn_then_approach(planner):
    domain = law_domain(LAWS)
    problem = domain.problem(
        {"mean-index": 1.0, "min-distance": 0.8}, goal_context=PUSH.context, goal_ran=[PUSH.id]
    )
    result = solve(problem, planner=planner)
    assert result.status is Status.SOLVED
    assert [domain.law_of[step.action] for step in result.steps] == [
        DOWN.id,
        APPROACH.id,
        PUSH.id,
    ]


def test_one_step_of_a_law_reaches_the_regions_a_change_beyond_eps_can_land_in():
    # landmarks 0.0, 0.05, 0.08 on x; a change of more than 0.1 per step
    laws = [
        law("x", "up", [Atom("x", ">=", 0.0)]),
        law("x", "down", [Atom("x", "<=", 0.08)]),
        law("y", "up", [Atom("x", ">=", 0.05)]),
    ]
    domain = law_domain(laws)
    assert domain.landmarks["x"] == (0.0, 0.05, 0.08)
    up, down = laws[0], laws[1]
    # from [0, 0.05) up: [0.05, 0.08) tops out 0.08 - 0 < 0.1 away; [0.08, inf) is open
    assert domain.outcomes(up, 1) == [3]
    assert domain.outcomes(up, 0) == [1, 2, 3]  # from below 0, anything above
    # from [0.08, inf) down: every region below; from [0.05, 0.08): below 0.08 - 0.1
    assert domain.outcomes(down, 3) == [0, 1, 2]
    assert domain.outcomes(down, 2) == [0]
    assert domain.outcomes(down, 0) == []


def test_an_approach_that_holds_only_from_afar_still_reaches_contact_in_one_step():
    # the learned approach law holds only from 0.29 on; contact is below 0.2:
    # one step of more than eps from [0.29, inf) may end anywhere below
    floored = law(
        "min-distance",
        "down",
        [Atom("min-distance", ">=", 0.29), *APPROACH.context],
        drive=0.15,
    )
    domain = law_domain([PUSH, floored, UP, DOWN])
    problem = domain.problem({"mean-index": 0.0, "min-distance": 0.8}, goal_ran=[PUSH.id])
    result = solve(problem)
    assert result.status is Status.SOLVED
    assert [domain.law_of[s.action] for s in result.steps] == [floored.id, PUSH.id]
    # but from within the band no law applies
    problem = domain.problem({"mean-index": 0.0, "min-distance": 0.25}, goal_ran=[PUSH.id])
    assert solve(problem).status is Status.UNSOLVABLE


def test_without_an_approach_law_the_push_is_unreachable_from_afar():
    domain = law_domain([PUSH, UP, DOWN])
    problem = domain.problem({"mean-index": 0.0, "min-distance": 0.8}, goal_ran=[PUSH.id])
    assert solve(problem).status is Status.UNSOLVABLE


def test_bad_starts_and_goals_are_named():
    domain = law_domain(LAWS)
    with pytest.raises(PlannerError, match="missing \\['min-distance'\\]"):
        domain.problem({"mean-index": 0.0})
    with pytest.raises(PlannerError, match="'x:up' is not in the law domain"):
        domain.problem({"mean-index": 0.0, "min-distance": 1.0}, goal_ran=["x:up"])
