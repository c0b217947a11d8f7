"""The pose domain's lattice: cells, offsets and sectors, the abstract state and its
successor under each kind of action.

The object stands in a cell of a square lattice of side ``cell`` anchored at
the goal; the robot's position is an offset in cells from the object, its
heading one of :data:`SECTORS` sectors of 45 degrees (sector ``s`` centred
on ``s * 45`` degrees, a step to one of the eight neighbouring cells:
:data:`DIRECTIONS`). :class:`PoseGeometry` holds the sizes,
:class:`PoseState` a state and its successor under each action: a ``move``
one cell along the heading, a ``back`` one cell against it, a ``push`` the
object one cell along it, ``turn-up`` / ``turn-down`` one sector
counter-clockwise / clockwise. Which law each action runs is the compiled
domain's (:mod:`planner.roles`, :attr:`planner.pose.PoseDomain.law_of`).
Nothing here needs a planner (:mod:`planner.pose` builds the PDDL).

>>> geometry = PoseGeometry(cell=0.1, contact=0.34, reach=1.0)
>>> geometry.contact_offset(0), geometry.contact_offset(1)
((-3, 0), (-2, -2))
"""

from __future__ import annotations

import math
from collections.abc import Collection, Sequence
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from learner.conjunction import Atom
from planner.errors import PlannerError

__all__ = [
    "DIRECTIONS",
    "SECTORS",
    "STEPS",
    "TURNS",
    "Cell",
    "PoseGeometry",
    "PoseState",
    "action_kind",
    "action_name",
    "pushing_sectors",
    "sector_name",
    "sector_number",
    "sector_of",
    "shortest_turns",
]

SECTORS = 8
"""Heading sectors: eight, one per neighbouring cell."""
DIRECTIONS: tuple[tuple[int, int], ...] = (
    (1, 0),
    (1, 1),
    (0, 1),
    (-1, 1),
    (-1, 0),
    (-1, -1),
    (0, -1),
    (1, -1),
)
"""The cell step of each sector (sector s points at s * 45 degrees)."""

STEPS = ("move", "back", "push")
"""The actions the domain has one of per sector (``move-s0`` ... ``push-s7``): each
names its sector, so that the static facts it reads are its sector's alone."""
TURNS = ("turn-up", "turn-down")
"""The turning actions: one sector counter-clockwise, one clockwise."""

Cell = tuple[int, int]


def sector_name(sector: int) -> str:
    """The PDDL name of ``sector``: ``s0`` ... ``s7``."""
    return f"s{sector}"


def sector_number(name: str) -> int:
    """The sector a PDDL sector name names: ``s3`` -> 3 (:func:`sector_name`'s inverse)."""
    return int(name.removeprefix("s"))


def action_name(kind: str, sector: int) -> str:
    """The name of the ``kind`` action (``move``, ``back`` or ``push``) of ``sector``:
    ``push-s3``."""
    return f"{kind}-{sector_name(sector)}"


def action_kind(action: str) -> tuple[str, int | None]:
    """What an action name is: its kind (move, back, push, turn-up, turn-down) and, for
    a per-sector action, its sector.

    >>> action_kind("push-s3"), action_kind("turn-up"), action_kind("move")
    (('push', 3), ('turn-up', None), ('move', None))
    """
    kind, _, tail = action.rpartition("-s")
    if kind in STEPS and tail.isdigit() and int(tail) < SECTORS:
        return kind, int(tail)
    return action, None


def shortest_turns(
    steps: Sequence[tuple[str, tuple[str, ...]]], turns: Collection[str]
) -> list[tuple[str, tuple[str, ...]]]:
    """``steps`` (action name, argument names) with each run of consecutive turns made as
    short as the turning actions in ``turns`` allow.

    A turn changes only the heading, so a run of turns from sector ``a``
    to sector ``b`` can be any run that ends at ``b``: six turns up from
    ``s3`` to ``s1`` become two turns down, a turn up and a turn down
    nothing. A satisficing search (``lama-first`` counts steps greedily)
    leaves such runs now and then, and each turn is 2.6 s of the default
    robot's time. A run is replaced only by a strictly shorter one, so a
    plan with nothing to gain is returned as it came.

    >>> plan = [("turn-up", ("s3", "s4")), ("turn-up", ("s4", "s5")),
    ...         ("turn-up", ("s5", "s6")), ("turn-up", ("s6", "s7")),
    ...         ("turn-up", ("s7", "s0")), ("turn-up", ("s0", "s1")), ("move-s1", ("a", "b"))]
    >>> shortest_turns(plan, {"turn-up", "turn-down"})
    [('turn-down', ('s3', 's2')), ('turn-down', ('s2', 's1')), ('move-s1', ('a', 'b'))]
    """
    out: list[tuple[str, tuple[str, ...]]] = []
    i = 0
    while i < len(steps):
        if steps[i][0] not in TURNS:
            out.append(steps[i])
            i += 1
            continue
        j = i
        while j < len(steps) and steps[j][0] in TURNS:
            j += 1
        run = list(steps[i:j])
        first, last = sector_number(run[0][1][0]), sector_number(run[-1][1][1])
        options = []
        if "turn-up" in turns:
            options.append(("turn-up", (last - first) % SECTORS, 1))
        if "turn-down" in turns:
            options.append(("turn-down", (first - last) % SECTORS, -1))
        name, count, way = min(options, key=lambda option: option[1])
        if count < len(run):
            run = []
            for k in range(count):
                here = (first + way * k) % SECTORS
                run.append((name, (sector_name(here), sector_name((here + way) % SECTORS))))
        out.extend(run)
        i = j
    return out


def pushing_sectors(atoms: Sequence[Atom]) -> list[int]:
    """The sectors whose heading ``atoms`` (bounds on the robot's heading angle, in
    [-pi, pi]) admit at the sector's centre: all of them when there are none. The
    sector facing back reads at both pi and -pi (a robot facing it reads either),
    and is admitted only where both hold.

    >>> from learner.conjunction import Atom
    >>> pushing_sectors([Atom("h", ">=", 0.5)]), pushing_sectors([Atom("h", "<=", 2.58)])
    ([1, 2, 3], [0, 1, 2, 3, 5, 6, 7])
    """
    width = 2 * math.pi / SECTORS
    found = []
    for s in range(SECTORS):
        centre = math.remainder(s * width, 2 * math.pi)
        readings = (math.pi, -math.pi) if abs(abs(centre) - math.pi) < 1e-9 else (centre,)
        if all(bool(a.holds(np.asarray(r))) for a in atoms for r in readings):
            found.append(s)
    return found


def sector_of(heading: float) -> int:
    """The sector whose 45-degree band holds ``heading`` (rad)."""
    return round(heading / (2 * math.pi / SECTORS)) % SECTORS


@dataclass(frozen=True)
class PoseGeometry:
    """The sizes the pose domain needs, in metres.

    ``cell`` is the lattice's side; ``contact`` the robot-to-object centre
    distance at which the push law's contact atom holds; ``reach`` how far
    from the object the robot's offsets go (the problem widens it to take in
    the robot's start); ``floor`` the radius, around the origin, of the floor
    the object may be pushed on; ``around`` how far from the goal the object's
    cells go (a finishing lattice's small patch around the goal; by default
    the whole floor); ``clearance`` how far beyond the contact distance a move
    may end off the lines of approach (:meth:`clear`; by default half a
    cell), so that moving around the object does not graze it.
    """

    cell: float
    contact: float
    reach: float
    floor: float = math.inf
    around: float = math.inf
    clearance: float | None = None

    def __post_init__(self) -> None:
        for name in ("cell", "contact", "reach", "floor", "around"):
            value = getattr(self, name)
            if not value > 0:
                raise PlannerError(f"pose geometry: {name} must be positive, got {value}")
        if self.contact < self.cell:
            raise PlannerError(
                f"pose geometry: contact ({self.contact} m) is shorter than a cell "
                f"({self.cell} m); expected a smaller cell"
            )
        if self.clearance is not None and not self.clearance >= 0:
            raise PlannerError(
                f"pose geometry: clearance must be zero or more, got {self.clearance}"
            )

    @property
    def margin(self) -> float:
        """How far beyond the contact distance a move may end off the lines of
        approach (m): ``clearance``, or half a cell."""
        return self.cell / 2 if self.clearance is None else self.clearance

    def contact_offset(self, sector: int) -> Cell:
        """The robot's offset straight behind the object, ``contact`` away, along ``sector``."""
        dx, dy = DIRECTIONS[sector]
        steps = self._contact_steps(sector)
        return (-steps * dx, -steps * dy)

    def _contact_steps(self, sector: int) -> int:
        dx, dy = DIRECTIONS[sector]
        return max(1, round(self.contact / (self.cell * math.hypot(dx, dy))))

    def contact_point(self, sector: int) -> tuple[float, float]:
        """Where the robot stands in contact straight behind the object along ``sector``,
        in cells (unrounded): :meth:`contact_offset` is the lattice offset nearest it,
        which on a diagonal sector lies up to half a cell's diagonal farther out."""
        dx, dy = DIRECTIONS[sector]
        steps = self.contact / (self.cell * math.hypot(dx, dy))
        return (-steps * dx, -steps * dy)

    def allowed(self, offset: Cell) -> bool:
        """Whether the robot may stand at ``offset``: a contact offset, or clear of the
        object by half a cell more than the contact distance (nearer, it would be
        inside the object, or touching it off contact)."""
        length = math.hypot(*offset) * self.cell
        return length >= self.contact + self.cell / 2 or offset in self.contacts

    def clear(self, offset: Cell) -> bool:
        """Whether a move may take the robot to ``offset``: an allowed offset clear of
        the object by :attr:`margin` more than the contact distance (a box's corners
        stand out of its median contact), or on a line of approach, a contact
        offset or straight behind one along its sector, where the robot comes into
        contact and backs out of it head on. The robot may find itself nearer
        (a push that slid the object, say) and move away from there."""
        length = math.hypot(*offset) * self.cell
        near = length < self.contact + self.margin
        return self.allowed(offset) and (not near or self._approach(offset))

    def way_out(self, offset: Cell) -> list[Cell]:
        """The offsets a robot found at ``offset`` (allowed, but not :meth:`clear`) moves
        out by: straight along the sector nearest the bearing from the object to the
        robot, one cell at a time, to the first clear offset (none when ``offset`` is
        clear). Each step takes it farther from the object; one sector, so one turn."""
        if self.clear(offset) or offset == (0, 0):
            return []
        dx, dy = DIRECTIONS[sector_of(math.atan2(offset[1], offset[0]))]
        path = [(offset[0] + dx, offset[1] + dy)]
        while not self.clear(path[-1]):
            path.append((path[-1][0] + dx, path[-1][1] + dy))
        return path

    @cached_property
    def contacts(self) -> tuple[Cell, ...]:
        """The contact offset of each sector (:meth:`contact_offset`), by sector."""
        return tuple(self.contact_offset(s) for s in range(SECTORS))

    def snap(self, dx: float, dy: float) -> Cell:
        """The offset a robot displaced ``(dx, dy)`` cells from the object stands at: the
        nearest, rounded, or when that is not :meth:`allowed`, the nearest allowed offset
        that is not a contact offset. A robot in contact rounds to its contact offset,
        and one that rounds into the object is beside it, not behind it (snapped to
        either, a robot turning beside the can read as at a contact offset facing one
        sector and two cells out facing the next: 61 replans in a row on fresh seed
        107)."""
        offset = (round(dx), round(dy))
        if self.allowed(offset):
            return offset
        near = math.ceil(self.contact / self.cell)
        ring = range(-near - 1, near + 2)
        options = [
            (i, j)
            for i in ring
            for j in ring
            if self.allowed((i, j)) and (i, j) not in self.contacts
        ]
        return min(options, key=lambda o: (math.hypot(o[0] - dx, o[1] - dy), o))

    def _approach(self, offset: Cell) -> bool:
        """Whether ``offset`` is a contact offset or straight behind one along its sector."""
        i, j = offset
        for sector, (dx, dy) in enumerate(DIRECTIONS):
            k = -i * dx if dx else -j * dy
            if k >= self._contact_steps(sector) and (i, j) == (-k * dx, -k * dy):
                return True
        return False


@dataclass(frozen=True)
class PoseState:
    """An abstract state: the object's cell, the robot's offset from it, the robot's sector."""

    cell: Cell
    offset: Cell
    sector: int

    def after(self, action: str) -> PoseState:
        """The state one action later (its nominal effect). A per-sector action
        (``push-s3``) is taken in its own sector; a bare ``move``, ``back`` or ``push``
        in this state's."""
        kind, sector = action_kind(action)
        if sector is not None and sector != self.sector:
            raise PlannerError(f"action {action!r}: taken facing sector {self.sector}, not its own")
        dx, dy = DIRECTIONS[self.sector]
        action = kind
        if action == "move":
            return PoseState(self.cell, (self.offset[0] + dx, self.offset[1] + dy), self.sector)
        if action == "back":
            return PoseState(self.cell, (self.offset[0] - dx, self.offset[1] - dy), self.sector)
        if action == "push":
            return PoseState((self.cell[0] + dx, self.cell[1] + dy), self.offset, self.sector)
        if action == "turn-up":
            return PoseState(self.cell, self.offset, (self.sector + 1) % SECTORS)
        if action == "turn-down":
            return PoseState(self.cell, self.offset, (self.sector - 1) % SECTORS)
        raise PlannerError(
            f"action: expected move, back, push, turn-up or turn-down, got {action!r}"
        )
