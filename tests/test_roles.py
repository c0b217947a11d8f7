"""Each kind of law compiles to its action, read from its features' owners and kinds.

Hand-made laws of every role (the robot's drive, reverse and turns, a push,
an object turn) go through :func:`planner.roles.read_roles` and
:func:`planner.pose.pose_domain`; a law of a kind the pose domain has no
action for is listed with why, never dropped. The features are renamed in
one test, to show that roles come from the table and not from names.
"""

from __future__ import annotations

import dataclasses

import pytest

from learner.conjunction import Atom
from learner.features import Feature
from learner.laws import ControlLaw
from planner.errors import PlannerError
from planner.lattice import PoseGeometry, PoseState
from planner.pose import pose_domain
from planner.roles import Role, read_roles
from planner.solve import Status, solve
from tests.support import FEATURES
from tests.support import hand_law as law

GEOMETRY = PoseGeometry(cell=0.1, contact=0.34, reach=0.6, floor=0.6)
PUSH = law(
    "object-position",
    "direction[robot-heading]",
    [Atom("min-distance", "<=", 0.5), Atom("mean-index", "<=", 0.4)],
    drive=0.15,
)
DRIVE = law("robot-position", "direction[robot-heading]", drive=0.15)
REVERSE = law("robot-position", "against[robot-heading]", drive=-0.15)
LEFT = law("robot-heading-angle", "up", turn=0.3)
RIGHT = law("robot-heading-angle", "down", turn=-0.3)
SPIN = law("object-heading-angle", "up", [Atom("min-distance", "<=", 0.5)], drive=0.15)
APPROACH = law("min-distance", "down", [Atom("mean-index", "<=", 0.5)], drive=0.15)
BEARING = law("mean-index", "up", turn=-0.3)


def _roles(laws):
    return [(r.law.id, r.role, r.sign) for r in read_roles(laws, FEATURES).roles]


def test_each_kind_of_law_has_its_role():
    laws = [PUSH, DRIVE, REVERSE, LEFT, RIGHT, SPIN, APPROACH]
    assert _roles(laws) == [
        (PUSH.id, Role.PUSH, 1),
        (DRIVE.id, Role.MOVE, 1),
        (REVERSE.id, Role.MOVE, -1),
        (LEFT.id, Role.TURN, 1),
        (RIGHT.id, Role.TURN, -1),
        (SPIN.id, Role.ROTATE, 1),
        (APPROACH.id, Role.APPROACH, 1),
    ]


def test_the_actions_follow_the_roles():
    domain = pose_domain([PUSH, DRIVE, REVERSE, LEFT, RIGHT, SPIN, APPROACH], GEOMETRY, FEATURES)
    kinds = {}
    for action, law_id in domain.law_of.items():
        kinds.setdefault(law_id, set()).add(action.split("-s")[0])
    assert kinds == {
        DRIVE.id: {"move"},
        REVERSE.id: {"back"},
        LEFT.id: {"turn-up"},
        RIGHT.id: {"turn-down"},
        PUSH.id: {"push"},
    }
    left_out = {item.law: item.reason for item in domain.untranslated}
    assert set(left_out) == {SPIN.id, APPROACH.id}
    assert "object's heading" in left_out[SPIN.id]


def test_a_robot_that_only_reverses_and_turns_right_still_plans_the_long_way():
    domain = pose_domain([PUSH, REVERSE, RIGHT], GEOMETRY, FEATURES)
    assert not any(a.startswith("move-") or a == "turn-up" for a in domain.law_of)
    start = PoseState((-2, 0), (-8, 0), 4)  # the robot faces away from the object
    result = solve(domain.problem(start, (0.0, 0.0)), "fast-downward", 30.0)
    assert result.status is Status.SOLVED
    actions = [step.action.split("-s")[0] for step in result.steps]
    assert "back" in actions
    assert "push" in actions
    assert set(actions) <= {"back", "turn-down", "push"}
    state = start
    for step in result.steps:
        state = state.after(step.action)
    assert state.cell == (0, 0)


def test_a_domain_with_moves_back_and_one_turn_is_portable_pddl():
    from pddl.parser.domain import DomainParser
    from pddl.parser.problem import ProblemParser

    from planner.writing import pddl_texts

    domain = pose_domain([PUSH, DRIVE, REVERSE, RIGHT], GEOMETRY, FEATURES)
    problem = domain.problem(PoseState((-2, 0), (-6, 0), 0), (0.0, 0.0))
    domain_text, problem_text = pddl_texts(problem)
    parsed = DomainParser()(domain_text)
    names = {a.name for a in parsed.actions}
    assert {f"back-s{s}" for s in range(8)} <= names
    assert "turn-down" in names
    assert "turn-up" not in names
    assert ProblemParser()(problem_text).name.startswith("pose-problem")


def test_a_push_bound_on_the_robots_heading_keeps_it_to_the_sectors_it_admits():
    facing = law(
        "object-position",
        "direction[robot-heading]",
        [Atom("min-distance", "<=", 0.5), Atom("robot-heading-angle", ">=", 0.5)],
        drive=0.15,
    )
    domain = pose_domain([facing, DRIVE, LEFT], GEOMETRY, FEATURES)
    pushes = sorted(a for a in domain.law_of if a.startswith("push-"))
    # the sectors centred at 45, 90 and 135 degrees; 180 degrees reads as -pi
    assert pushes == ["push-s1", "push-s2", "push-s3"]
    never = law(
        "object-position",
        "direction[robot-heading]",
        [
            Atom("min-distance", "<=", 0.5),
            Atom("robot-heading-angle", ">=", 0.1),
            Atom("robot-heading-angle", "<=", 0.2),
        ],
    )
    with pytest.raises(PlannerError, match="holds facing no sector"):
        pose_domain([never, DRIVE, LEFT], GEOMETRY, FEATURES)


def test_a_move_back_steps_against_the_heading():
    state = PoseState((0, 0), (-5, 0), 0)
    assert state.after("back-s0").offset == (-6, 0)
    assert state.after("move-s0").offset == (-4, 0)


def test_a_law_of_an_unknown_kind_is_listed_not_dropped():
    odd = law("robot-heading", "direction[object-heading]", turn=0.3, epsilon_prime=0.2)
    unknown = law("wheel-slip", "up", drive=0.15)
    roles = read_roles([PUSH, DRIVE, LEFT, odd, unknown, BEARING], FEATURES)
    reasons = {item.law: item.reason for item in roles.untranslated}
    assert set(reasons) == {odd.id, unknown.id, BEARING.id}
    assert "does not say what 'wheel-slip' is" in reasons[unknown.id]
    assert "no action moves the robot's heading" in reasons[odd.id]
    assert "bearing" in reasons[BEARING.id]
    domain = pose_domain([PUSH, DRIVE, LEFT, odd, unknown, BEARING], GEOMETRY, FEATURES)
    assert {item.law for item in domain.untranslated} == {odd.id, unknown.id, BEARING.id}


def test_a_second_law_for_a_taken_role_is_listed():
    other = dataclasses.replace(DRIVE, id="robot-position:direction[robot-heading]#2")
    roles = read_roles([DRIVE, other], FEATURES)
    assert [r.law.id for r in roles.roles] == [DRIVE.id]
    assert "already gives this move" in roles.untranslated[0].reason


def test_roles_come_from_the_table_not_from_the_names():
    """The same laws on features with other names compile to the same actions."""
    rename = {name: f"f{i}" for i, name in enumerate(FEATURES)}
    table = {rename[n]: Feature(rename[n], f.dim, f.of, f.kind) for n, f in FEATURES.items()}

    def renamed(item: ControlLaw) -> ControlLaw:
        description = item.description
        for old, new in rename.items():
            description = description.replace(f"[{old}]", f"[{new}]")
        context = tuple(Atom(rename[a.variable], a.op, a.threshold) for a in item.context)
        prop = rename[item.property]
        return dataclasses.replace(
            item,
            id=f"{prop}:{description}",
            property=prop,
            description=description,
            context=context,
        )

    laws = [PUSH, DRIVE, REVERSE, LEFT, RIGHT]
    plain = pose_domain(laws, GEOMETRY, FEATURES)
    other = pose_domain([renamed(x) for x in laws], GEOMETRY, table)
    assert sorted(plain.law_of) == sorted(other.law_of)
    # and the names alone give nothing: the same laws with an empty table
    with pytest.raises(PlannerError, match="no accepted law pushes the object"):
        pose_domain(laws, GEOMETRY, {})
