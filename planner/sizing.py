"""The pose domain's sizes, chosen from what its laws were measured to do.

A law's :class:`~learner.effects.Effect` is the size of its property's change
per learner step where the change happened, measured when it ran. From
them:

- the cell side is the forward drive law's per-step displacement (a robot
  that only reverses: its reverse's), rounded to a centimetre: one move is
  about one learner step of the drive (0.10 m on the default robot, whose
  drive law moves it 0.1049 m a step on seed 0: near the rounding's edge, so
  another seed's 0.1051 m gives 0.11 m cells); a cell fixed by the user wins,
  and is said to;
- the heading keeps eight sectors of 45 degrees, the lattice's eight
  neighbouring cells; the turning laws' per-step turn says how many steps a
  sector takes;
- each action may run for twice the learner steps its nominal effect needs at
  the measured rate (a move or a push: a cell's diagonal; a turn: a sector),
  and never fewer than the user's floor (``plan.step_budget``): a robot that
  turns at half the speed gets twice the steps to turn a sector.

:attr:`Sizing.notes` says which figure gave each number; the exporter writes
them into the domain's header.

>>> from learner.effects import Effect
>>> sizing = size_lattice({"move": Effect(0.105, 0.002, 66, "evaluation")},
...                       {"move": "drive"}, cell=None, floor=8)
>>> sizing.cell
0.1
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field

from learner.effects import Effect
from planner.errors import PlannerError
from planner.lattice import SECTORS

__all__ = ["NOMINAL", "Sizing", "size_lattice"]

NOMINAL = {
    "move": "cell",
    "back": "cell",
    "push": "cell",
    "turn-up": "sector",
    "turn-down": "sector",
}
"""What one action of each kind must achieve: a cell's diagonal (a move, a move back, a
push) or a sector (a turn)."""
_MARGIN = 2.0  # an action may take this many times the steps its nominal effect needs


@dataclass(frozen=True)
class Sizing:
    """The lattice's cell side (m), each action kind's step budget (learner steps), and
    the notes that say which figure gave each number."""

    cell: float
    budgets: Mapping[str, int] = field(default_factory=dict)
    notes: tuple[str, ...] = ()

    def budget(self, kind: str, floor: int) -> int:
        """The learner steps an action of ``kind`` may take (``floor`` when unmeasured)."""
        return self.budgets.get(kind, floor)


def _figure(effect: Effect, unit: str) -> str:
    scale, text = (math.degrees(1.0), "deg") if unit == "rad" else (1.0, "m")
    return (
        f"{effect.mean * scale:.3g} {text} a step (sd {effect.sd * scale:.2g}, over "
        f"{effect.steps} steps of its {effect.source})"
    )


def _measured(effect: Effect | None) -> bool:
    return (
        effect is not None and effect.steps > 0 and math.isfinite(effect.mean) and effect.mean > 0
    )


def size_lattice(
    effects: Mapping[str, Effect | None],
    laws: Mapping[str, str],
    cell: float | None,
    floor: int,
) -> Sizing:
    """The sizes of the pose domain from ``effects`` (by action kind: ``move``, ``back``,
    ``turn-up``, ``turn-down``, ``push``; None or absent where unmeasured) of the laws
    ``laws`` (their ids, by action kind, for the notes); ``cell`` fixed by the user, or
    None to take the drive's; ``floor`` the least step budget."""
    notes = []
    kind = "move" if _measured(effects.get("move")) else "back"
    drive = effects.get(kind)
    if cell is not None:
        side = cell
        notes.append(f"cells of {side:g} m: fixed by the config (plan.cell)")
    elif _measured(drive):
        assert drive is not None
        side = max(0.01, round(drive.mean, 2))
        notes.append(
            f"cells of {side:g} m: the drive law {laws[kind]} moved the robot "
            f"{_figure(drive, 'm')}, rounded to a centimetre"
        )
    else:
        raise PlannerError(
            "pose domain: the drive law's per-step displacement was never measured; "
            "fix the cell (plan.cell)"
        )
    width = 2 * math.pi / SECTORS
    turns = [(k, effects.get(k)) for k in ("turn-up", "turn-down")]
    measured_turns = [(k, e) for k, e in turns if e is not None and _measured(e)]
    if measured_turns:
        kind, first = measured_turns[0]
        notes.append(
            f"{SECTORS} sectors of {math.degrees(width):g} deg, one per neighbouring cell: "
            f"the turning law {laws[kind]} turned the robot {_figure(first, 'rad')}, "
            f"{width / first.mean:.2g} steps a sector"
        )
    budgets = {}
    for kind, nominal in NOMINAL.items():
        effect = effects.get(kind)
        if not _measured(effect):
            continue
        assert effect is not None
        need = side * math.sqrt(2) if nominal == "cell" else width
        budgets[kind] = max(floor, math.ceil(_MARGIN * need / effect.mean))
    if budgets:
        listed = ", ".join(f"{kind} {steps}" for kind, steps in budgets.items())
        notes.append(
            f"step budgets (learner steps): {listed}: twice the steps a cell's diagonal or a "
            f"sector needs at the measured rate, at least plan.step_budget ({floor})"
        )
    return Sizing(side, budgets, tuple(notes))
