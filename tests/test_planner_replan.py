"""Replanning on a kept translation: the same plans as a fresh solve, checked by a replay
that agrees with unified-planning's validator."""

from __future__ import annotations

import numpy as np
import pytest
from unified_planning.engines import ValidationResultStatus
from unified_planning.io import PDDLWriter
from unified_planning.plans import ActionInstance, SequentialPlan
from unified_planning.shortcuts import (
    BoolType,
    Fluent,
    InstantaneousAction,
    PlanValidator,
    UserType,
)

from planner.downward import search, translate
from planner.errors import PlannerError
from planner.lattice import PoseState
from planner.pose import pose_domain
from planner.replan import Replanner
from planner.replay import replay, schemas_of
from planner.sas import sas_task
from planner.solve import Status, solve
from tests.support import FEATURES, GEOMETRY, corridor
from tests.support import POSE_LAWS as LAWS

GOAL = (0.1, -0.1)


def _starts(domain, count: int, seed: int) -> list[PoseState]:
    """Seeded starts with the robot within the domain's reach (one set of objects)."""
    rng = np.random.default_rng(seed)
    cells = domain.cells(GOAL)
    offsets = domain.offsets(domain.geometry.reach - domain.geometry.cell)
    return [
        PoseState(
            cells[int(rng.integers(len(cells)))],
            offsets[int(rng.integers(len(offsets)))],
            int(rng.integers(8)),
        )
        for _ in range(count)
    ]


def _validate(problem, steps) -> ValidationResultStatus:
    actions = {a.name: a for a in problem.actions}
    plan = SequentialPlan(
        [ActionInstance(actions[s.action], [problem.object(a) for a in s.arguments]) for s in steps]
    )
    with PlanValidator(problem_kind=problem.kind) as validator:
        return validator.validate(problem, plan).status


def test_replans_reuse_one_translation_and_find_the_plans_a_fresh_solve_finds():
    domain = pose_domain(LAWS, GEOMETRY, FEATURES)
    planner = Replanner(domain)
    starts = _starts(domain, 4, seed=3)
    for start in starts:
        kept = planner.plan(start, GOAL)
        fresh = solve(domain.problem(start, GOAL))
        assert kept.status is Status.SOLVED
        assert fresh.status is Status.SOLVED
        assert len(kept.steps) == len(fresh.steps)
        assert _validate(domain.problem(start, GOAL), kept.steps) is ValidationResultStatus.VALID
    assert planner.translations == 1
    assert planner.reused == len(starts) - 1


def test_a_start_the_kept_task_dropped_is_translated_afresh():
    # a one-way corridor c0 -> c1 -> c2, started from c1: c0 is unreachable
    problem = corridor(3, 2)
    at = problem.fluent("at")
    problem.set_initial_value(at(problem.object("c0")), False)
    problem.set_initial_value(at(problem.object("c1")), True)
    writer = PDDLWriter(problem)
    start = frozenset({("at", "c1")})
    task = translate(writer.get_domain(), writer.get_problem(), start, 10.0)
    assert not isinstance(task, str)
    assert task.starting_at(start) is not None
    assert task.starting_at(frozenset({("at", "c0")})) is None  # dropped as unreachable
    outcome = search(task.starting_at(start), 10.0)
    assert outcome.status == "solved"
    assert outcome.steps == (("move", ("c1", "c2")),)


def test_the_replay_agrees_with_unified_plannings_validator():
    domain = pose_domain(LAWS, GEOMETRY, FEATURES)
    start = _starts(domain, 1, seed=5)[0]
    problem = domain.problem(start, GOAL)
    facts = domain.facts(start, GOAL)
    steps = Replanner(domain).plan(start, GOAL).steps
    assert len(steps) >= 3
    schemas = schemas_of(domain.actions)

    def replayed(plan) -> str | None:
        return replay(
            schemas,
            (*facts.static, *facts.state),
            [(s.action, s.arguments) for s in plan],
            facts.goal,
        )

    assert replayed(steps) is None
    assert _validate(problem, steps) is ValidationResultStatus.VALID
    broken = [steps[1:], steps[:-1], (steps[1], steps[0], *steps[2:])]
    for plan in broken:
        if list(plan) == list(steps):
            continue
        assert replayed(plan) is not None
        assert _validate(problem, plan) is ValidationResultStatus.INVALID


def test_a_goal_off_the_floor_is_unsolvable_with_the_reason():
    domain = pose_domain(LAWS, GEOMETRY, FEATURES)
    result = Replanner(domain).plan(PoseState((0, 0), (-4, 0), 0), (5.0, 0.0))
    assert result.status is Status.UNSOLVABLE
    assert "off the floor" in result.message


@pytest.mark.parametrize("planner", ["fast-downward", "pyperplan"])
def test_both_planners_plan_through_the_replanner(planner):
    small = pose_domain(
        LAWS, GEOMETRY.__class__(cell=0.1, contact=0.1, reach=0.2, floor=0.1), FEATURES
    )
    result = Replanner(small, planner).plan(PoseState((-1, 0), (-2, 0), 0), (0.0, 0.0))
    assert result.status is Status.SOLVED
    assert [s.action for s in result.steps][-1] == "push-s0"


def test_the_task_grounded_here_plans_as_long_as_fast_downwards_translation():
    domain = pose_domain(LAWS, GEOMETRY, FEATURES)
    for start in _starts(domain, 4, seed=11):
        here = Replanner(domain).plan(start, GOAL)
        translated = Replanner(domain, translator=True).plan(start, GOAL)
        assert here.status is Status.SOLVED
        assert translated.status is Status.SOLVED
        assert len(here.steps) == len(translated.steps)
        assert _validate(domain.problem(start, GOAL), here.steps) is ValidationResultStatus.VALID


def test_a_fluent_that_is_not_a_state_variable_is_refused_by_the_grounding():
    place = UserType("place")
    seen = Fluent("seen", BoolType(), p=place)
    look = InstantaneousAction("look", p=place)
    (p,) = look.parameters
    look.add_effect(seen(p), True)  # added, never deleted: not one value of a variable
    with pytest.raises(PlannerError, match="required, deleted and added"):
        sas_task(schemas_of([look]), [], [("seen", "x")], [("seen", "y")])


def _turn_runs(steps) -> list[int]:
    runs, count = [], 0
    for step in steps:
        if step.action.startswith("turn-"):
            count += 1
        elif count:
            runs.append(count)
            count = 0
    return [*runs, count] if count else runs


def test_the_replanners_plans_turn_the_short_way_and_replay():
    domain = pose_domain(LAWS, GEOMETRY, FEATURES)
    planner = Replanner(domain)
    goal = (0.1, 0.05)
    longest = []
    for k in range(8):
        rng = np.random.default_rng(k)
        obj = (rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3))
        angle = rng.uniform(0, 2 * np.pi)
        robot = (obj[0] + 0.5 * np.cos(angle), obj[1] + 0.5 * np.sin(angle))
        start = domain.state_of(robot, rng.uniform(-3, 3), obj, goal)
        result = planner.plan(start, goal)
        assert result.status is Status.SOLVED
        state = start
        for step in result.steps:
            state = state.after(step.action)
        assert state.cell == (0, 0)
        longest.append(max(_turn_runs(result.steps), default=0))
    # with both turning laws no heading is more than four sectors away
    assert max(longest) <= 4
