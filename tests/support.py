"""What the tests share: running the command line, hand-made laws and the feature table.

Tests import this module, never each other.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from unified_planning.shortcuts import (
    BoolType,
    Fluent,
    InstantaneousAction,
    Object,
    Problem,
    UserType,
)

from learner.conjunction import Atom, Figures
from learner.laws import ControlLaw
from planner.lattice import PoseGeometry
from playpen.cli import main
from playpen.records import grounded_features

__all__ = [
    "ANGLES",
    "APPROACH",
    "CHAIN",
    "DOWN",
    "FEATURES",
    "GEOMETRY",
    "LEFT",
    "MOVE",
    "POSE_LAWS",
    "POSE_PUSH",
    "PUSH",
    "RIGHT",
    "SMALL",
    "UP",
    "chain_pddl",
    "corridor",
    "exit_code",
    "hand_law",
    "room_scan",
    "run_cli",
]


def exit_code(argv: Sequence[str]) -> int:
    """The exit code of ``playpen ARGV`` run in this process (0 when it returns)."""
    try:
        main(list(argv))
    except SystemExit as stop:
        return stop.code if isinstance(stop.code, int) else (0 if stop.code is None else 1)
    return 0


def run_cli(capsys, *args: str) -> tuple[int, str, str]:
    """``playpen ARGS`` in this process: its exit code, stdout and stderr."""
    code = exit_code(args)
    out, err = capsys.readouterr()
    return code, out, err


def hand_law(
    prop: str,
    desc: str,
    context: Sequence[Atom] = (),
    drive: float = 0.0,
    turn: float = 0.0,
    epsilon: float = 0.1,
    epsilon_prime: float | None = None,
) -> ControlLaw:
    """A law written by hand: ``prop`` changes as ``desc`` says in ``context`` when the
    robot sends (``drive``, ``turn``); a direction law gets eps' 0.3 unless given."""
    if epsilon_prime is None and desc.startswith(("direction[", "against[")):
        epsilon_prime = 0.3
    return ControlLaw(
        id=f"{prop}:{desc}",
        property=prop,
        description=desc,
        epsilon=epsilon,
        epsilon_prime=epsilon_prime,
        context=tuple(context),
        result=(),
        command=(("drive", drive), ("turn", turn)),
        train=Figures(precision=1.0, recall=1.0, support=10),
    )


PUSH = hand_law(
    "object-position", "direction[robot-heading]", [Atom("min-distance", "<=", 0.2)], 0.15
)
APPROACH = hand_law(
    "min-distance", "down", [Atom("mean-index", "<=", 0.7), Atom("mean-index", ">=", -0.7)], 0.15
)
UP = hand_law("mean-index", "up", [Atom("mean-index", "<=", 1.1)], turn=-0.3)
DOWN = hand_law("mean-index", "down", [Atom("mean-index", ">=", -1.1)], turn=0.3)
CHAIN = [PUSH, APPROACH, UP, DOWN]
"""The paper's chain, by hand: push in contact, approach when the object is ahead, turns."""


def chain_pddl() -> tuple[str, str]:
    """The law domain of :data:`CHAIN` and the problem of running the push from far and
    to the side, as PDDL text (domain, problem)."""
    from unified_planning.io import PDDLWriter

    from planner.compile import law_domain

    domain = law_domain(CHAIN)
    problem = domain.problem(
        {"mean-index": 1.0, "min-distance": 0.8}, goal_context=PUSH.context, goal_ran=[PUSH.id]
    )
    writer = PDDLWriter(problem)
    return writer.get_domain(), writer.get_problem()


FEATURES = grounded_features()
"""What each grounded feature is (its owner and kind), as a run's laws.json carries it."""


POSE_PUSH = hand_law(
    "object-position",
    "direction[robot-heading]",
    [
        Atom("min-distance", "<=", 0.2),
        Atom("mean-index", ">=", -0.9),
        Atom("mean-index", "<=", 0.8),
    ],
    drive=0.15,
)
MOVE = hand_law("robot-position", "direction[robot-heading]", drive=0.15)
LEFT = hand_law("robot-heading-angle", "up", turn=0.3)
RIGHT = hand_law("robot-heading-angle", "down", turn=-0.3)
POSE_LAWS = [POSE_PUSH, MOVE, LEFT, RIGHT]
"""The pose domain's laws, by hand: a push in contact within bearings, a drive, both turns."""
GEOMETRY = PoseGeometry(cell=0.1, contact=0.34, reach=0.6, floor=0.6)
SMALL = PoseGeometry(cell=0.1, contact=0.1, reach=0.2, floor=0.1)


def corridor(cells: int, goal_cell: int, linked: bool = True) -> Problem:
    """A robot at cell 0 of a corridor of ``cells``; the goal: stand in ``goal_cell``."""
    cell = UserType("cell")
    at = Fluent("at", BoolType(), c=cell)
    link = Fluent("link", BoolType(), a=cell, b=cell)
    move = InstantaneousAction("move", a=cell, b=cell)
    a, b = move.parameters
    move.add_precondition(at(a))
    move.add_precondition(link(a, b))
    move.add_effect(at(a), False)
    move.add_effect(at(b), True)
    problem = Problem("corridor")
    problem.add_fluent(at, default_initial_value=False)
    problem.add_fluent(link, default_initial_value=False)
    problem.add_action(move)
    objects = [Object(f"c{i}", cell) for i in range(cells)]
    problem.add_objects(objects)
    problem.set_initial_value(at(objects[0]), True)
    for i in range(cells - 1):
        if linked or i != cells // 2:
            problem.set_initial_value(link(objects[i], objects[i + 1]), True)
    problem.add_goal(at(objects[goal_cell]))
    return problem


ANGLES = np.radians(np.arange(180) - 89.5)


def room_scan(pose: np.ndarray, half: float = 2.0, disc: tuple | None = None) -> np.ndarray:
    """Ranges from ``pose`` to the walls of a square room, and to a disc (x, y, r) if given."""
    heading = ANGLES + pose[2]
    dx, dy = np.cos(heading), np.sin(heading)
    with np.errstate(divide="ignore"):
        tx = np.where(dx > 0, (half - pose[0]) / dx, (-half - pose[0]) / dx)
        ty = np.where(dy > 0, (half - pose[1]) / dy, (-half - pose[1]) / dy)
    ranges = np.minimum(np.abs(tx), np.abs(ty))
    if disc is not None:
        ox, oy = pose[0] - disc[0], pose[1] - disc[1]
        b = ox * dx + oy * dy
        c = ox * ox + oy * oy - disc[2] ** 2
        root = b * b - c
        with np.errstate(invalid="ignore"):
            t = -b - np.sqrt(root)
        ranges = np.where((root > 0) & (t > 0), np.minimum(ranges, t), ranges)
    return ranges
