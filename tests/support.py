"""What the tests share: running the command line, hand-made laws and the feature table.

Tests import this module, never each other.
"""

from __future__ import annotations

from collections.abc import Sequence

from learner.conjunction import Atom, Figures
from learner.laws import ControlLaw
from playpen.cli import main
from playpen.records import grounded_features

__all__ = [
    "APPROACH",
    "CHAIN",
    "DOWN",
    "FEATURES",
    "PUSH",
    "UP",
    "chain_pddl",
    "exit_code",
    "hand_law",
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
