"""The pose domain compiled from hand-made laws: its actions, states, problems and plans."""

from __future__ import annotations

import itertools
import math

import pytest
from pddl.parser.domain import DomainParser
from pddl.parser.problem import ProblemParser
from unified_planning.io import PDDLReader

from learner.conjunction import Atom
from planner.errors import PlannerError
from planner.lattice import DIRECTIONS, PoseGeometry, PoseState, sector_of
from planner.pose import pose_domain
from planner.replay import schemas_of
from planner.sas import _bindings
from planner.solve import Status, solve
from planner.writing import pddl_texts
from tests.support import FEATURES, GEOMETRY, LEFT, MOVE, RIGHT, SMALL
from tests.support import POSE_LAWS as LAWS
from tests.support import POSE_PUSH as PUSH
from tests.support import hand_law as law


def _action(text: str, name: str) -> str:
    return text[text.index(f"(:action {name}") :].split("(:action")[1]


def test_each_action_comes_from_its_law_and_the_push_keeps_its_context():
    domain = pose_domain(LAWS, GEOMETRY, FEATURES)
    assert domain.law_of == {
        **{f"move-s{s}": MOVE.id for s in range(8)},
        "turn-up": LEFT.id,
        "turn-down": RIGHT.id,
        **{f"push-s{s}": PUSH.id for s in range(8)},
    }
    problem = domain.problem(PoseState((-3, 0), (-6, 0), 0), (0.0, 0.0))
    text, _ = pddl_texts(problem)
    # the sectors are the domain's constants, in order (unified-planning's writer
    # alone lists them in a set's order, another in every process)
    assert "(:constants\n   s0 s1 s2 s3 s4 s5 s6 s7 - sector\n )" in text
    push = _action(text, "push-s3")
    # min-distance <= theta became: the robot stands at its sector's contact offset
    assert "?behind - stance" in push
    assert "(robot-at ?behind)" in push
    assert "(contact-s3 ?behind)" in push
    assert "(facing s3)" in push
    assert "(cell-next-s3 ?c1 ?c2)" in push
    # the four sectors opposite read the first four's facts backwards
    assert "(cell-next-s1 ?c2 ?c1)" in _action(text, "push-s5")
    assert "(not (object-at ?c1))" in push
    assert "(object-at ?c2)" in push
    assert "(not (robot-at" not in push  # the robot goes along
    move = _action(text, "move-s5")
    assert "(offset-next-s1 ?o2 ?o1)" in move
    assert "(clear ?o2)" in move  # a move ends clear of the object
    assert "(facing s5)" in move
    assert "(not (robot-at ?o1))" in move
    assert "(sector-next ?s1 ?s2)" in _action(text, "turn-up")
    assert "(sector-next ?s2 ?s1)" in _action(text, "turn-down")


def test_every_action_has_at_most_four_parameters_and_ground_actions_grow_with_the_cells():
    domain = pose_domain(LAWS, GEOMETRY, FEATURES)
    assert max(len(a.parameters) for a in domain.actions) <= 4
    # pyperplan grounds every combination of the objects each parameter's static facts
    # name there: a push of one sector pairs cells, never cells with offsets and sectors
    assert max(len(a.parameters) for a in domain.actions if a.name.startswith("push")) == 3
    start = PoseState((-3, 0), (-6, 0), 0)
    counts = []
    for floor in (0.4, 0.8):
        wide = pose_domain(
            LAWS, PoseGeometry(cell=0.1, contact=0.34, reach=0.6, floor=floor), FEATURES
        )
        problem = wide.problem(start, (0.0, 0.0))
        cells = len(wide.cells((0.0, 0.0), margin=0.34))
        facts = problem.explicit_initial_values
        steps = sum(1 for f in facts if f.fluent().name.startswith("cell-next-"))
        counts.append((cells, steps))
        assert steps <= 4 * cells  # one per cell and sector pair at most
    (few, few_steps), (many, many_steps) = counts
    assert many > 2 * few
    assert many_steps / many == pytest.approx(few_steps / few, rel=0.25)


def _cell(name: str) -> tuple[int, int]:
    _, i, j = name.split("-")
    return tuple(-int(v[1:]) if v[0] == "m" else int(v[1:]) for v in (i, j))  # type: ignore[return-value]


def test_every_sector_steps_one_cell_along_it_in_its_own_facts_or_the_opposite_ones():
    domain = pose_domain(LAWS, GEOMETRY, FEATURES)
    facts = domain.facts(PoseState((-3, 0), (-6, 0), 0), (0.0, 0.0))
    static: dict[str, list] = {}
    for fact in facts.static:
        static.setdefault(fact[0], []).append(fact[1:])
    schemas = schemas_of(domain.actions)
    cells = {_cell(n) for n, kind in facts.objects if kind == "cell"}
    offsets = {_cell(n) for n, kind in facts.objects if kind in ("offset", "stance")}
    for s, (dx, dy) in enumerate(DIRECTIONS):
        for kind, (first, second), places in (
            ("push", ("c1", "c2"), cells),
            ("move", ("o1", "o2"), offsets),
        ):
            bindings = _bindings(schemas[f"{kind}-s{s}"], static)
            found = {(_cell(b[first]), _cell(b[second])) for b in bindings}
            steps = {(a, (a[0] + dx, a[1] + dy)) for a in places}
            assert found == {(a, b) for a, b in steps if b in places}, (kind, s)
            assert len(found) == len(bindings)  # a push has one stance per sector


def test_the_contact_offset_is_derived_from_the_contact_distance():
    assert GEOMETRY.contact_offset(0) == (-3, 0)  # 0.34 m behind, along +x
    assert GEOMETRY.contact_offset(2) == (0, -3)
    assert GEOMETRY.contact_offset(1) == (-2, -2)  # 0.34 / (0.1 * sqrt 2) = 2.4
    farther = PoseGeometry(cell=0.1, contact=0.46, reach=0.6)
    assert farther.contact_offset(0) == (-5, 0)
    assert not GEOMETRY.allowed((-1, 0))
    assert not GEOMETRY.allowed((-3, 1))  # grazing: nearer than contact + half a cell
    assert not GEOMETRY.allowed((0, 2))  # inside the object
    assert GEOMETRY.allowed((-3, 0))
    assert GEOMETRY.allowed((-2, -2))
    assert GEOMETRY.allowed((4, 1))


def test_a_robot_kept_clear_of_a_box_goes_around_it_wide_and_into_contact_head_on():
    from agent.pushagent import FINISH_AROUND

    domain = pose_domain(LAWS, GEOMETRY, FEATURES).kept_clear(0.1)  # a box's corners, 10 cm out
    wide = domain.geometry
    assert wide.margin == pytest.approx(0.15)
    assert wide.reach == pytest.approx(GEOMETRY.reach + 0.1)
    assert domain.kept_clear(0.0) is domain
    # 0.41 m: a state (the robot may find itself there), but no move ends there
    assert wide.allowed((-4, 1))
    assert not wide.clear((-4, 1))
    assert GEOMETRY.clear((-4, 1))  # without the corners, it was clear
    assert wide.clear((-5, 1))  # 0.51 m
    # the lines of approach: a contact offset and straight behind it, along its sector
    assert wide.clear((-3, 0))
    assert wide.clear((-4, 0))
    assert wide.clear((-2, -2))
    assert wide.clear((-3, -3))
    assert not wide.clear((-3, -2))  # 0.36 m, on no line of approach
    lines = {
        (cx - k * dx, cy - k * dy)
        for s, (dx, dy) in enumerate(DIRECTIONS)
        for cx, cy in [wide.contact_offset(s)]
        for k in range(3)
    }
    goal = (-0.3, 0.0)
    for robot in [(-0.6, 0.0), (0.7, 0.1)]:  # on the wrong side; beyond the object
        start = domain.state_of(robot, 0.0, (0.2, 0.0), goal)
        result = solve(domain.problem(start, goal))
        assert result.status is Status.SOLVED
        state, near = start, set()
        for step in result.steps:
            state = state.after(step.action)
            if math.hypot(*state.offset) * wide.cell < wide.contact + wide.margin:
                near.add(state.offset)
        assert state.cell == (0, 0)
        assert near
        assert near <= lines
    # found in the band between the contact and the clearance, off the lines (a push
    # slid the object), the robot moves out of it
    start = PoseState(cell=(4, 0), offset=(-4, 1), sector=2)
    assert not wide.clear(start.offset)
    result = solve(domain.problem(start, goal))
    assert result.status is Status.SOLVED
    state = start
    for step in result.steps:
        state = state.after(step.action)
        if state.offset != start.offset:
            break
    assert wide.clear(state.offset)
    # the finish keeps the coarse lattice's clearance, in metres
    fine = domain.finishing(0.05, FINISH_AROUND)
    assert fine is not None
    assert fine.geometry.margin == pytest.approx(0.15)
    # there the band is two cells deep: the robot moves out straight, along the
    # sector nearest its bearing from the object, to the first clear offset
    deep = PoseState(cell=(2, 0), offset=(-8, 1), sector=4)  # 0.40 m off the object
    assert fine.geometry.allowed(deep.offset)
    assert fine.geometry.way_out(deep.offset) == [(-9, 1), (-10, 1)]
    assert not fine.geometry.clear((-9, 1))
    assert fine.geometry.way_out((-10, 1)) == []
    result = solve(fine.problem(deep, (0.0, 0.0)))
    assert result.status is Status.SOLVED
    assert result.steps[0].action == "move-s4"
    state, path = deep, [deep.offset]
    for step in result.steps:
        state = state.after(step.action)
        if state.offset != path[-1]:
            path.append(state.offset)
    out = next(k for k, o in enumerate(path) if fine.geometry.clear(o))
    assert path[1] == (-9, 1)
    assert all(math.hypot(*a) < math.hypot(*b) for a, b in itertools.pairwise(path[: out + 1]))


def test_states_are_read_off_positions_relative_to_the_goal_and_the_object():
    domain = pose_domain(LAWS, GEOMETRY, FEATURES)
    goal = (0.3, -0.1)
    state = domain.state_of((-0.62, 0.02), math.radians(50), (-0.2, 0.1), goal)
    assert state == PoseState(cell=(-5, 2), offset=(-4, -1), sector=1)
    assert domain.centre((0, 0), goal) == goal
    assert sector_of(math.radians(-100)) == 6
    # a robot reported inside the object is snapped to the nearest offset outside it
    inside = domain.state_of((-0.15, 0.1), 0.0, (-0.2, 0.1), goal)
    assert GEOMETRY.allowed(inside.offset)
    assert inside.after("push").cell == (inside.cell[0] + 1, inside.cell[1])
    assert inside.after("push-s0") == inside.after("push")
    assert inside.after("turn-down").sector == 7
    with pytest.raises(PlannerError, match="facing sector 0, not its own"):
        inside.after("move-s2")


@pytest.mark.parametrize("planner", ["fast-downward", "pyperplan"])
def test_a_short_push_is_a_move_into_contact_then_pushes(planner):
    domain = pose_domain(LAWS, SMALL, FEATURES)
    start = domain.state_of((-0.3, 0.0), 0.0, (-0.1, 0.0), (0.0, 0.0))
    result = solve(domain.problem(start, (0.0, 0.0)), planner=planner, timeout=60)
    assert result.status is Status.SOLVED
    assert [s.action for s in result.steps] == ["move-s0", "push-s0"]


def test_a_push_in_the_full_playpen_plans_around_the_object_within_a_second():
    domain = pose_domain(LAWS, GEOMETRY, FEATURES)
    goal = (-0.3, 0.0)
    # the robot starts on the wrong side: it must go around the object
    start = domain.state_of((-0.6, 0.0), 0.0, (0.2, 0.0), goal)
    result = solve(domain.problem(start, goal))
    assert result.status is Status.SOLVED
    assert result.seconds < 5.0  # generous for CI; the benchmark measures it
    state = start
    for step in result.steps:
        state = state.after(step.action)
        assert GEOMETRY.allowed(state.offset)  # never through the object
    assert state.cell == (0, 0)
    assert any(s.action.startswith("push-") for s in result.steps)


def test_the_pose_pddl_reads_back_and_parses_independently():
    domain = pose_domain(LAWS, SMALL, FEATURES)
    start = domain.state_of((-0.3, 0.0), 0.0, (-0.1, 0.0), (0.0, 0.0))
    domain_text, problem_text = pddl_texts(domain.problem(start, (0.0, 0.0), name="small"))
    assert (domain_text, problem_text) == pddl_texts(
        domain.problem(start, (0.0, 0.0), name="small")
    )
    again = PDDLReader().parse_problem_string(domain_text, problem_text)
    names = {a.name for a in domain.actions}
    assert names == {*(f"{k}-s{s}" for k in ("move", "push") for s in range(8))} | {
        "turn-down",
        "turn-up",
    }
    assert {a.name for a in again.actions} == names
    assert solve(again).status is Status.SOLVED
    parsed = DomainParser()(domain_text)
    assert {a.name for a in parsed.actions} == names
    assert ProblemParser()(problem_text).name == "small-problem"


def test_missing_and_untranslatable_laws_are_named():
    with pytest.raises(PlannerError, match=r"no accepted law pushes the object"):
        pose_domain([MOVE, LEFT], GEOMETRY, FEATURES)
    with pytest.raises(PlannerError, match="no accepted law turns the robot"):
        pose_domain([PUSH, MOVE], GEOMETRY, FEATURES)
    odd = law(
        "object-position",
        "direction[robot-heading]",
        [Atom("min-distance", "<=", 0.2), Atom("object-heading", ">=", 0.1)],
    )
    with pytest.raises(PlannerError, match=r"context atom object-heading >= 0\.1 cannot be"):
        pose_domain([odd, MOVE, LEFT], GEOMETRY, FEATURES)
    aside = law(
        "object-position",
        "direction[robot-heading]",
        [Atom("min-distance", "<=", 0.2), Atom("mean-index", ">=", 0.3)],
    )
    with pytest.raises(PlannerError, match=r"mean-index >= 0\.3"):
        pose_domain([aside, MOVE, LEFT], GEOMETRY, FEATURES)
    with pytest.raises(PlannerError, match=r"contact .* shorter than a cell"):
        PoseGeometry(cell=0.2, contact=0.1, reach=1.0)
    domain = pose_domain(LAWS, GEOMETRY, FEATURES)
    with pytest.raises(PlannerError, match="off the floor"):
        domain.problem(PoseState((0, 0), (-3, 0), 0), (0.9, 0.0))


def test_the_finishing_lattice_is_the_same_domain_on_finer_cells():
    from agent.pushagent import FINISH_AROUND

    domain = pose_domain(LAWS, GEOMETRY, FEATURES)
    fine = domain.finishing(0.05, FINISH_AROUND)
    assert fine is not None
    assert fine.geometry.cell == 0.05
    assert fine.geometry.contact == GEOMETRY.contact
    assert fine.geometry.floor == GEOMETRY.floor
    # the robot stands as far clear of the object, in metres, and its offsets reach
    # as many of its cells beyond that as the coarse ones do
    assert fine.geometry.margin == GEOMETRY.margin == 0.05
    clear = GEOMETRY.contact + GEOMETRY.margin
    beyond = (GEOMETRY.reach - clear) / GEOMETRY.cell
    assert (fine.geometry.reach - clear) / 0.05 == pytest.approx(beyond)
    assert fine.actions == domain.actions
    assert fine.geometry.contact_offset(0) == (-7, 0)  # 0.34 m in 5 cm cells
    # the same object point is in a goal cell four times smaller
    assert fine.cell_of((0.52, 0.0), (0.5, 0.0)) == (0, 0)
    assert fine.cell_of((0.53, 0.0), (0.5, 0.0)) == (1, 0)
    assert domain.cell_of((0.53, 0.0), (0.5, 0.0)) == (0, 0)
    assert domain.finishing(0.0, FINISH_AROUND) is None
    assert domain.finishing(0.1, FINISH_AROUND) is None


def test_the_finishing_lattice_plans_on_a_patch_around_the_goal():
    from agent.pushagent import FINISH_AROUND

    domain = pose_domain(LAWS, GEOMETRY, FEATURES)
    fine = domain.finishing(0.05, FINISH_AROUND)
    goal = (0.1, 0.0)
    cells = fine.cells(goal, margin=GEOMETRY.contact)
    assert max(math.hypot(i, j) * 0.05 for i, j in cells) <= FINISH_AROUND * 0.1 + 1e-9
    assert len(cells) < len(domain.cells(goal, margin=GEOMETRY.contact))
    start = fine.state_of((-0.3, 0.0), 0.0, (0.04, 0.03), goal)
    result = solve(fine.problem(start, goal), "fast-downward", 20.0)
    assert result.status is Status.SOLVED
    assert sum(s.action.startswith("push-") for s in result.steps) >= 1


def test_the_pose_pddl_is_the_same_text_in_every_process():
    import os
    import subprocess
    import sys

    script = (
        "from planner.lattice import PoseState\nfrom planner.pose import pose_domain\n"
        "from planner.writing import pddl_texts\n"
        "from tests.support import FEATURES, POSE_LAWS, SMALL\n"
        "d = pose_domain(POSE_LAWS, SMALL, FEATURES)\n"
        "print(pddl_texts(d.problem(PoseState((-1, 0), (-2, 0), 0), (0.0, 0.0)))[0])\n"
    )
    texts = set()
    for seed in ("1", "2"):
        env = {**os.environ, "PYTHONHASHSEED": seed}
        done = subprocess.run(
            [sys.executable, "-c", script], env=env, capture_output=True, text=True, check=True
        )
        texts.add(done.stdout)
    assert len(texts) == 1


def test_a_naive_grounder_tries_few_combinations_of_a_push():
    # pyperplan grounds an action by trying every combination of the objects each of
    # its parameters takes at its place in some static fact; a push that named its
    # sector and offset as parameters gave it 64 times the cells squared
    domain = pose_domain(LAWS, GEOMETRY, FEATURES)
    facts = domain.facts(PoseState((-3, 0), (-6, 0), 0), (0.0, 0.0))
    cells = sum(1 for _, kind in facts.objects if kind == "cell")
    schemas = schemas_of(domain.actions)
    static = {fact[0] for fact in facts.static}
    for s in range(8):
        push = schemas[f"push-s{s}"]
        tried = 1
        for parameter in push.parameters:
            names = {
                fact[1 + place]
                for fluent, terms in push.preconditions
                if fluent in static
                for place, (is_parameter, name) in enumerate(terms)
                if is_parameter and name == parameter
                for fact in facts.static
                if fact[0] == fluent
            }
            tried *= len(names)
        assert tried <= cells * cells
