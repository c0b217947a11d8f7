"""The pose domain's sizes, chosen from what its laws were measured to do.

A law's :class:`~learner.effects.Effect` is the size of its property's change
per learner step where the change happened, measured when it ran. From
them:

- the cell side is the forward drive law's per-step displacement (a robot
  that only reverses: its reverse's), rounded to a centimetre: one move is
  about one learner step of the drive (0.10 m on the default robot, whose
  drive law moves it 0.1049 m a step on seed 0: near the rounding's edge, so
  another seed's 0.1051 m gives 0.11 m cells). Where half that cell's
  diagonal would exceed the push's tolerance, the step is split in as few
  equal parts as bring it within: an object anywhere in the goal cell must be
  within the tolerance of the goal, its centre (a 0.3 m/s drive's 0.21 m step
  gives 0.10 m cells, two a step; in 0.21 m cells 57 % of fresh seed 430's
  pushes ended within 5 cm, in 0.10 m cells 100 %). A cell fixed by the user
  wins, and is said to;
- the heading keeps eight sectors of 45 degrees, the lattice's eight
  neighbouring cells; the turning laws' per-step turn says how many steps a
  sector takes;
- each action may run for twice the learner steps its nominal effect needs at
  the measured rate (a move or a push: a cell's diagonal; a turn: a sector),
  and never fewer than the user's floor (``plan.step_budget``): a robot that
  turns at half the speed gets twice the steps to turn a sector;
- a push may last ``manoeuvres`` of the robot's own manoeuvres, each a turn
  to a heading drawn at random (the fewest sectors its turning laws turn to
  get there, on average, at their measured rates) and a cell's move: 40 of
  5.9 s, 236 s, on the default robot; 40 of 11 s on one that turns at half
  the speed, and of 9.8 s on one that only turns right, since it turns the
  long way round to face left. A time fixed by the user wins.

:attr:`Sizing.notes` says which figure gave each number; the exporter writes
them into the domain's header.

>>> from learner.effects import Effect
>>> sizing = size_lattice({"move": Effect(0.105, 0.002, 66, "evaluation")},
...                       {"move": "drive"}, cell=None, floor=8)
>>> sizing.cell
0.1
>>> size_lattice({"move": Effect(0.21, 0.004, 60, "evaluation")},
...              {"move": "drive"}, cell=None, floor=8, tolerance=0.1).cell
0.1
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field

from learner.effects import Effect
from planner.errors import PlannerError
from planner.lattice import SECTORS

__all__ = ["MANOEUVRES", "NOMINAL", "Sizing", "size_lattice"]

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
MANOEUVRES = 40
"""The manoeuvres a push may last, unless the user fixes its time (``plan.max_seconds``)."""


@dataclass(frozen=True)
class Sizing:
    """The lattice's cell side (m), each action kind's step budget (learner steps), how
    long a push may last, and the notes that say which figure gave each number."""

    cell: float
    budgets: Mapping[str, int] = field(default_factory=dict)
    notes: tuple[str, ...] = ()
    seconds: float | None = None
    """How long a push may last (s of simulated time; None: not sized)."""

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
    tolerance: float | None = None,
    step_seconds: float | None = None,
    seconds: float | None = None,
    manoeuvres: int = MANOEUVRES,
) -> Sizing:
    """The sizes of the pose domain from ``effects`` (by action kind: ``move``, ``back``,
    ``turn-up``, ``turn-down``, ``push``; None or absent where unmeasured) of the laws
    ``laws`` (their ids, by action kind, for the notes); ``cell`` fixed by the user, or
    None to take the drive's; ``floor`` the least step budget; ``tolerance`` (m) the
    push's, which half the goal cell's diagonal must not exceed (None: no bound);
    ``step_seconds`` the learner's step, which times the push (None: the push is not
    timed here), or ``seconds``, fixed by the user; ``manoeuvres`` the ones a push may
    last."""
    notes = []
    kind = "move" if _measured(effects.get("move")) else "back"
    drive = effects.get(kind)
    if cell is not None:
        side = cell
        notes.append(f"cells of {side:g} m: fixed by the config (plan.cell)")
    elif _measured(drive):
        assert drive is not None
        parts = 1
        if tolerance is not None:
            parts = max(1, math.ceil(drive.mean * math.sqrt(0.5) / tolerance - 1e-9))
        side = max(0.01, round(drive.mean / parts, 2))
        split = (
            ""
            if parts == 1
            else f", in {parts} so that the goal cell lies within the tolerance "
            f"(half its diagonal within {tolerance:g} m)"
        )
        notes.append(
            f"cells of {side:g} m: the drive law {laws[kind]} moved the robot "
            f"{_figure(drive, 'm')}{split}, rounded to a centimetre"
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
    timed = None
    if seconds is not None:
        timed = seconds
        notes.append(f"a push lasts at most {seconds:g} s: fixed by the config (plan.max_seconds)")
    elif step_seconds is not None:
        steps = _manoeuvre(effects, side, floor)
        timed = round(manoeuvres * steps * step_seconds, 1)
        notes.append(
            f"a push lasts at most {timed:g} s: {manoeuvres} manoeuvres of "
            f"{steps * step_seconds:.2g} s (a turn to a heading drawn at random and a "
            f"cell's move, {steps:.3g} learner steps of {step_seconds:g} s at the "
            "measured rates)"
        )
    return Sizing(side, budgets, tuple(notes), timed)


def _manoeuvre(effects: Mapping[str, Effect | None], side: float, floor: int) -> float:
    """The learner steps of a manoeuvre: the fewest sectors the turning laws turn to face
    a sector drawn at random, on average, at their measured rates (an unmeasured law:
    half the step ``floor`` a sector, its budget's nominal need), and a cell's move at
    the drive's (or the reverse's)."""
    width = 2 * math.pi / SECTORS

    def per_unit(kind: str, unit: float) -> float | None:
        if kind not in effects:
            return None
        effect = effects[kind]
        if effect is None or not _measured(effect):
            return floor / _MARGIN
        return unit / effect.mean

    up, down = per_unit("turn-up", width), per_unit("turn-down", width)
    turns = []
    for sectors in range(SECTORS):
        ways = []
        if up is not None:
            ways.append(sectors * up)
        if down is not None:
            ways.append((SECTORS - sectors) % SECTORS * down)
        turns.append(min(ways) if ways else 0.0)
    move = per_unit("move", side)
    move = per_unit("back", side) if move is None else move
    return sum(turns) / SECTORS + (floor / _MARGIN if move is None else move)
