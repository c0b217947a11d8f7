"""The pose domain's fluents and actions, built from the laws of each role.

:func:`planner.pose.pose_domain` compiles a domain from these: the fluents
and types (:func:`pose_fluents`), and the actions of each role's law, each
paired with the law it came from: a move (or a move back) per sector
(:func:`move_actions`), the turns (:func:`turn_actions`), a push per sector
the push law's context admits (:func:`push_actions`). What each action means
is in :mod:`planner.pose`'s docstring.
"""

from __future__ import annotations

from collections.abc import Collection, Mapping

from unified_planning.model import Fluent, InstantaneousAction, Object
from unified_planning.shortcuts import And, BoolType, UserType

from learner.laws import ControlLaw
from planner.lattice import SECTORS, TURNS, action_name, sector_name

__all__ = ["STORED", "move_actions", "pose_fluents", "push_actions", "turn_actions"]

STORED = SECTORS // 2
"""The sectors whose adjacency is stored as static facts (the first four); each of the
others reads its opposite's backwards: half the static facts, the same relation."""

Built = list[tuple[InstantaneousAction, ControlLaw]]
"""Actions, each with the law it came from."""


def pose_fluents() -> tuple[dict[str, object], tuple[Object, ...], dict[str, Fluent]]:
    """The domain's types (cell, offset, stance: the contact offsets, a kind of
    offset, sector), its sector constants and its fluents by name."""
    cell, offset, sector = UserType("cell"), UserType("offset"), UserType("sector")
    stance = UserType("stance", offset)  # the contact offsets: a push names no other
    sectors = tuple(Object(sector_name(s), sector) for s in range(SECTORS))
    f = {
        "object-at": Fluent("object-at", BoolType(), c=cell),
        "robot-at": Fluent("robot-at", BoolType(), o=offset),
        "facing": Fluent("facing", BoolType(), s=sector),
        "sector-next": Fluent("sector-next", BoolType(), s1=sector, s2=sector),
        "clear": Fluent("clear", BoolType(), o=offset),
    }
    for s in range(STORED):
        k = sector_name(s)
        f[f"cell-next-{k}"] = Fluent(f"cell-next-{k}", BoolType(), c1=cell, c2=cell)
        f[f"offset-next-{k}"] = Fluent(f"offset-next-{k}", BoolType(), o1=offset, o2=offset)
    for s in range(SECTORS):
        k = sector_name(s)
        f[f"contact-{k}"] = Fluent(f"contact-{k}", BoolType(), o=offset)
    types = {"cell": cell, "offset": offset, "stance": stance, "sector": sector}
    return types, sectors, f


def _adjacency(f: dict[str, Fluent], kind: str, sector: int, here, there):
    """``there`` is the next ``kind`` (cell or offset) from ``here`` along ``sector``: the
    sector's static fact for a :data:`STORED` sector, else the opposite sector's read
    backwards."""
    if sector < STORED:
        return f[f"{kind}-next-{sector_name(sector)}"](here, there)
    return f[f"{kind}-next-{sector_name(sector - STORED)}"](there, here)


def move_actions(
    by_kind: Mapping[str, ControlLaw],
    types: Mapping[str, object],
    sectors: tuple[Object, ...],
    f: Mapping[str, Fluent],
) -> Built:
    """``move-sK`` and ``back-sK`` for each sector, from the laws that move the robot
    along and against its heading (where there are such laws)."""
    offset = types["offset"]
    built: Built = []
    for kind, way in (("move", 0), ("back", STORED)):  # a move back steps the other way
        law = by_kind.get(kind)
        if law is None:
            continue
        for s in range(SECTORS):
            facing = f["facing"](sectors[s])
            step = InstantaneousAction(action_name(kind, s), o1=offset, o2=offset)
            o1, o2 = step.parameters
            along = _adjacency(f, "offset", (s + way) % SECTORS, o1, o2)
            step.add_precondition(And(f["robot-at"](o1), facing, along, f["clear"](o2)))
            step.add_effect(f["robot-at"](o1), False)
            step.add_effect(f["robot-at"](o2), True)
            built.append((step, law))
    return built


def turn_actions(
    by_kind: Mapping[str, ControlLaw], types: Mapping[str, object], f: Mapping[str, Fluent]
) -> Built:
    """``turn-up`` and ``turn-down``, from the laws that turn the robot's heading (where
    there are such laws): one sector counter-clockwise, or clockwise."""
    sector = types["sector"]
    built: Built = []
    for name in TURNS:
        law = by_kind.get(name)
        if law is None:
            continue
        turn = InstantaneousAction(name, s1=sector, s2=sector)
        s1, s2 = turn.parameters
        link = f["sector-next"](s1, s2) if name == "turn-up" else f["sector-next"](s2, s1)
        turn.add_precondition(And(f["facing"](s1), link))
        turn.add_effect(f["facing"](s1), False)
        turn.add_effect(f["facing"](s2), True)
        built.append((turn, law))
    return built


def push_actions(
    by_kind: Mapping[str, ControlLaw],
    pushing: Collection[int],
    types: Mapping[str, object],
    sectors: tuple[Object, ...],
    f: Mapping[str, Fluent],
) -> Built:
    """``push-sK`` for each sector in ``pushing``, from the push law: the robot at the
    sector's contact offset, facing it, the object one cell on along it."""
    push = by_kind["push"]  # pose_roles checked there is one
    built: Built = []
    for s in pushing:
        k, facing = sector_name(s), f["facing"](sectors[s])
        shove = InstantaneousAction(
            action_name("push", s), behind=types["stance"], c1=types["cell"], c2=types["cell"]
        )
        behind, c1, c2 = shove.parameters
        shove.add_precondition(
            And(
                f["robot-at"](behind),
                f[f"contact-{k}"](behind),
                facing,
                f["object-at"](c1),
                _adjacency(f, "cell", s, c1, c2),
            )
        )
        shove.add_effect(f["object-at"](c1), False)
        shove.add_effect(f["object-at"](c2), True)
        built.append((shove, push))
    return built
