"""The pose domain: the floor in cells, the heading in sectors, actions from the laws.

State. The object stands in a cell of a square lattice of side ``cell``
anchored at the goal (cell ``(0, 0)`` is centred on the goal point, so
reaching the goal cell is reaching the goal to within half a cell); the
robot's position is kept *relative to the object*, as an offset in cells
(the robot's own percepts of the object, ``min-distance`` and
``mean-index``, are egocentric too); its heading is one of eight sectors of
45 degrees, sector ``s`` centred on ``s * 45`` degrees, so that a sector's
direction is a step to one of the eight neighbouring cells. Offsets nearer
the object than the contact distance are not states: the robot would be
inside the object. Keeping the robot relative to the object keeps the
ground problem small (a move names two offsets, not the object's cell as
well) and makes "the robot is in contact behind the
object" one static fact per sector.

Actions, each from one accepted law (:attr:`PoseDomain.law_of`) by the role
that law's features give it (:mod:`planner.roles`: what the changed feature
is of and what kind it is, the kind of change, the reference, the context;
never the law's id), each with at most three parameters. The sectors are the
domain's constants (``s0`` ... ``s7``), and a move or a push is one action
per sector, so that each reads its own sector's static facts:

- ``move-sK(o1, o2)`` from the law that moves the robot's position along
  its heading (the self-model's drive law): facing sector ``K``, the
  robot's offset moves from ``o1`` to ``o2``, the next offset along ``K``
  (static ``offset-next-sK``), and ``o2`` is ``clear`` (static): clear of
  the object by the geometry's margin beyond the contact distance, or on a
  line of approach straight behind a contact offset
  (:meth:`PoseGeometry.clear`: a robot passing a box nearer than its corners
  drags it along).
- ``back-sK(o1, o2)`` from a law that moves the robot's position against its
  heading (a robot that can reverse): as ``move-sK``, to the next offset
  along the opposite sector.
- ``turn-up(s1, s2)`` / ``turn-down(s1, s2)`` from the laws that move the
  robot's heading angle ``up`` / ``down``: the heading moves one sector
  counter-clockwise / clockwise (static ``sector-next``). A robot that
  learned one of them has that one alone, and turns the long way round.
- ``push-sK(behind, c1, c2)`` from the law that moves the object's position
  along the robot's heading: the object moves from cell ``c1`` to the next
  cell along sector ``K`` (static ``cell-next-sK(c1, c2)``), the robot with
  it (its offset does not change). Its preconditions are the law's context
  translated into cell relations: an upper bound on the object's distance
  becomes "the robot stands at ``behind``, the contact offset of its sector"
  (static ``contact-sK``; contact offsets are of type ``stance``), the
  offset of length ``contact`` straight behind the object, the
  robot-to-object centre distance at which the law's context holds, measured
  from the run; bounds on the object's bearing must admit it dead ahead;
  bounds on the robot's heading angle keep the push to the sectors they
  admit (:func:`planner.lattice.pushing_sectors`).
  An atom the domain cannot translate is refused with its name.

Every other law is listed in :attr:`PoseDomain.untranslated` with why (the
exporter writes them into the domain's header): a law that turns the
object (the domain does not yet carry its heading), the approach law (the
robot runs it to near an object it cannot yet place), the laws on the
object's bearing and distance (percepts the domain reads from positions).

Only the first four sectors have adjacency facts (sector ``K + 4`` reads
sector ``K``'s backwards), and cells and offsets are the problem's objects,
so the ground actions grow linearly with the cells and no action has more
than three parameters: the shape is for planners that ground naively, as
pyperplan does (why, with the measurements: docs/decisions.md, "The planning
bridge"). Neither domain uses negative preconditions, and
:mod:`planner.writing` writes the constants in order, so that the exported
domain is the same file from every process.

The lattice itself (sectors, offsets, the abstract state and its nominal
successors) is in :mod:`planner.lattice`, which needs no planner.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field, replace

from unified_planning.model import Fluent, InstantaneousAction, Object, Problem

from learner.features import Feature
from learner.laws import ControlLaw
from planner.errors import PlannerError
from planner.facts import FactsProblem
from planner.lattice import (
    DIRECTIONS,
    SECTORS,
    Cell,
    PoseGeometry,
    PoseState,
    action_kind,
    pushing_sectors,
    sector_name,
    sector_of,
)
from planner.pose_actions import STORED, move_actions, pose_fluents, push_actions, turn_actions
from planner.pose_laws import action_laws, pose_roles, untranslated
from planner.roles import Roles, Untranslated
from planner.sizing import Sizing

__all__ = ["UNSIZED_SECONDS", "Atom", "PoseDomain", "PoseFacts", "pose_domain"]

UNSIZED_SECONDS = 240.0
"""How long a push in a domain not sized from measured rates (one built by hand) may last,
unless the user fixes it: about what the default robot's measured rates give."""


Atom = tuple[str, ...]
"""A ground atom by names: the fluent's, then its arguments'."""


@dataclass(frozen=True)
class PoseFacts:
    """One pose problem by names: its objects (name, type), its static facts, the
    facts of its start state (the object's cell, the robot's offset, its sector) and
    its goal. Two problems with the same objects and static facts differ only in
    where they start, which is what lets a planner reuse one's translation for the
    other (:mod:`planner.replan`)."""

    objects: tuple[tuple[str, str], ...]
    static: tuple[Atom, ...]
    state: tuple[Atom, ...]
    goal: tuple[Atom, ...]


@dataclass(frozen=True, eq=False)
class PoseDomain:
    """The pose domain's fluents and actions; :meth:`problem` adds a floor, a start and a goal.

    ``law_of`` maps each action name to the id of the law it came from;
    ``roles`` holds what each law does (:mod:`planner.roles`), ``untranslated``
    the laws the domain has no action for, each with why; ``sizing`` the figures
    its cell and step budgets were chosen from (:mod:`planner.sizing`; None: the
    geometry as given, every step the caller's budget).
    """

    geometry: PoseGeometry
    law_of: dict[str, str]
    roles: Roles = field(repr=False)
    untranslated: tuple[Untranslated, ...]
    sizing: Sizing | None = field(repr=False)
    actions: tuple[InstantaneousAction, ...] = field(repr=False)
    fluents: dict[str, Fluent] = field(repr=False)
    types: dict[str, object] = field(repr=False)
    constants: tuple[Object, ...] = field(repr=False, default=())

    def budget(self, action: str, floor: int) -> int:
        """The learner steps a step of ``action`` may run for: its kind's measured budget
        (:class:`planner.sizing.Sizing`), or ``floor``."""
        kind, _ = action_kind(action)
        return floor if self.sizing is None else self.sizing.budget(kind, floor)

    def seconds(self, fixed: float) -> float:
        """How long a push may last (s of simulated time): ``fixed`` when positive (the
        user's), else as sized from the laws' measured rates
        (:attr:`planner.sizing.Sizing.seconds`), else :data:`UNSIZED_SECONDS`."""
        if fixed > 0:
            return fixed
        if self.sizing is not None and self.sizing.seconds is not None:
            return self.sizing.seconds
        return UNSIZED_SECONDS

    def kept_clear(self, spread: float) -> PoseDomain:
        """This domain with the robot's moves ending ``spread`` (m) farther clear of the
        object, but on the lines of approach (:meth:`PoseGeometry.clear`), its offsets
        reaching as much farther; itself when ``spread`` is not positive. The contact
        distance is a median over the push law's contacts, most of them at a face; a
        box's corners stand out beyond it by its shape model's spread (9-10 cm for the
        default bin), and a robot passing the box nearer than that drags it along: on
        fresh seed 103, the bin moved 1.4 and 1.7 m in all while the robot drove past
        it in the two pushes that failed, more than its pushes moved it."""
        if spread <= 0:
            return self
        geometry = self.geometry
        wider = replace(geometry, clearance=geometry.margin + spread, reach=geometry.reach + spread)
        return replace(self, geometry=wider)

    def finishing(self, cell: float, around: int) -> PoseDomain | None:
        """This domain on a finer lattice of side ``cell`` (a push's finish): the robot
        stands as far clear of the object as here (in metres), its offsets reach as many
        of its cells beyond that as this lattice's do, and the object's cells cover
        ``around`` of this lattice's cells around the goal, so that its task is no
        larger than this one's; None when ``cell`` is 0 or no finer."""
        coarse = self.geometry
        if not 0 < cell < coarse.cell:
            return None
        clear = coarse.contact + coarse.margin
        reach = clear + (coarse.reach - clear) * cell / coarse.cell
        geometry = replace(
            coarse, cell=cell, reach=reach, around=around * coarse.cell, clearance=coarse.margin
        )
        return replace(self, geometry=geometry)

    def cells(self, goal: tuple[float, float], margin: float = 0.0) -> list[Cell]:
        """The lattice cells (anchored at ``goal``) whose centres lie on the floor, or
        within ``margin`` beyond its edge, and within ``geometry.around`` of the goal."""
        c, floor, around = self.geometry.cell, self.geometry.floor, self.geometry.around
        if not math.isfinite(floor):
            raise PlannerError("pose geometry: the floor must be finite to list its cells")
        span = math.ceil(min(floor + margin + math.hypot(*goal), around) / c)
        return [
            (i, j)
            for i in range(-span, span + 1)
            for j in range(-span, span + 1)
            if math.hypot(goal[0] + i * c, goal[1] + j * c) <= floor + margin
            and math.hypot(i, j) * c <= around
        ]

    def cell_of(self, point: tuple[float, float], goal: tuple[float, float]) -> Cell:
        """The lattice cell (anchored at ``goal``) nearest to ``point``."""
        c = self.geometry.cell
        return (round((point[0] - goal[0]) / c), round((point[1] - goal[1]) / c))

    def centre(self, cell: Cell, goal: tuple[float, float]) -> tuple[float, float]:
        """The centre of ``cell`` in metres."""
        c = self.geometry.cell
        return (goal[0] + cell[0] * c, goal[1] + cell[1] * c)

    def state_of(
        self,
        robot: tuple[float, float],
        heading: float,
        obj: tuple[float, float],
        goal: tuple[float, float],
    ) -> PoseState:
        """The abstract state of a robot at ``robot`` heading ``heading`` and the object at ``obj``.

        The offset is the robot's displacement from the object in cells, snapped
        to the lattice (:meth:`PoseGeometry.snap`).
        """
        c = self.geometry.cell
        offset = self.geometry.snap((robot[0] - obj[0]) / c, (robot[1] - obj[1]) / c)
        return PoseState(self.cell_of(obj, goal), offset, sector_of(heading))

    def offsets(self, reach: float) -> list[Cell]:
        """The robot's offsets within ``reach`` (m) of the object, not inside it."""
        c = self.geometry.cell
        span = math.ceil(reach / c)
        return [
            (i, j)
            for i in range(-span, span + 1)
            for j in range(-span, span + 1)
            if math.hypot(i, j) * c <= reach and self.geometry.allowed((i, j))
        ]

    def facts(self, start: PoseState, goal: tuple[float, float], reach: float = 0.0) -> PoseFacts:
        """The problem of pushing the object from ``start`` into the goal cell, as names.

        The goal cell must be on the floor (:class:`PlannerError` otherwise).
        The object's cells reach a contact distance beyond the floor's edge,
        so that an object bumped just off it can be pushed back; from farther
        off it the problem is unsolvable. The robot's offsets reach
        ``geometry.reach``, or one cell beyond the start, or ``reach`` (m),
        whichever is farthest.
        """
        cells = self.cells(goal, margin=self.geometry.contact)
        if (0, 0) not in self.cells(goal):
            raise PlannerError(
                f"goal: ({goal[0]:g}, {goal[1]:g}) is off the floor "
                f"(radius {self.geometry.floor} m)"
            )
        offsets = self.offsets(self.reach_of(start, reach))
        contacts = self.geometry.contacts
        place = {cell: _cell_name("c", cell) for cell in cells}
        floor = dict(place)
        if start.cell not in place:  # off the floor: it may be pushed back on
            place[start.cell] = _cell_name("c", start.cell)
        stand = {o: _cell_name("o", o) for o in sorted({*offsets, start.offset, *contacts})}
        sector = [sector_name(s) for s in range(SECTORS)]
        static: list[tuple[str, ...]] = []
        for s, (dx, dy) in enumerate(DIRECTIONS):
            k = sector[s]
            static.append(("sector-next", k, sector[(s + 1) % SECTORS]))
            static.append((f"contact-{k}", stand[contacts[s]]))
            if s >= STORED:
                continue  # the opposite sector's facts, read backwards (_adjacency)
            for (i, j), here in place.items():
                there = place.get((i + dx, j + dy))
                if there is not None:
                    static.append((f"cell-next-{k}", here, there))
            for (i, j), here in stand.items():
                there = stand.get((i + dx, j + dy))
                if there is not None:
                    static.append((f"offset-next-{k}", here, there))
        # a move ends clear of the object, or on the way out from where the robot is
        out = set(self.geometry.way_out(start.offset))
        static.extend(
            ("clear", name) for o, name in stand.items() if o in out or self.geometry.clear(o)
        )
        stances = set(contacts)
        objects = (
            *((name, "cell") for name in place.values()),
            *((name, "stance" if o in stances else "offset") for o, name in stand.items()),
            *((name, "sector") for name in sector),
        )
        return PoseFacts(
            objects=objects,
            static=tuple(static),
            state=(
                ("object-at", place[start.cell]),
                ("robot-at", stand[start.offset]),
                ("facing", sector[start.sector]),
            ),
            goal=(("object-at", floor[(0, 0)]),),
        )

    def reach_of(self, start: PoseState, reach: float = 0.0) -> float:
        """How far the offsets of a problem from ``start`` reach (m): ``geometry.reach``,
        one cell beyond the start's offset, or ``reach``, whichever is farthest."""
        c = self.geometry.cell
        return max(self.geometry.reach, math.hypot(*start.offset) * c + c, reach)

    def problem(
        self, start: PoseState, goal: tuple[float, float], name: str = "pose-problem"
    ) -> Problem:
        """The problem of pushing the object from ``start`` into the goal cell
        (:meth:`facts`, as a unified-planning problem)."""
        return self.problem_of(self.facts(start, goal), name)

    def problem_of(self, facts: PoseFacts, name: str = "pose-problem") -> Problem:
        """The unified-planning problem of ``facts``."""
        problem = FactsProblem(name)
        for fluent in self.fluents.values():
            problem.add_fluent(fluent, default_initial_value=False)
        for action in self.actions:
            problem.add_action(action)
        objects = {o.name: o for o in self.constants}
        for name, kind in facts.objects:
            if name not in objects:
                objects[name] = Object(name, self.types[kind])
        problem.add_objects(list(objects.values()))
        f = self.fluents
        for fluent, *args in (*facts.static, *facts.state):
            problem.set_initial_value(f[fluent](*(objects[a] for a in args)), True)
        for fluent, *args in facts.goal:
            problem.add_goal(f[fluent](*(objects[a] for a in args)))
        return problem


def _cell_name(prefix: str, cell: Cell) -> str:
    return prefix + "".join(f"-m{-v}" if v < 0 else f"-p{v}" for v in cell)


def pose_domain(
    laws: Sequence[ControlLaw],
    geometry: PoseGeometry,
    features: Mapping[str, Feature],
    sizing: Sizing | None = None,
) -> PoseDomain:
    """Compile the accepted ``laws`` into the pose domain (see the module docstring),
    each law's role read from ``features`` (:mod:`planner.roles`), its sizes chosen as
    ``sizing`` says (None: ``geometry`` as it is, every step the caller's budget).

    Needs a law that pushes, one that moves the robot and at least one that
    turns it; a missing one is a :class:`PlannerError` that says which
    (:func:`planner.pose_laws.pose_roles`).
    """
    roles = pose_roles(laws, features)
    by_kind = action_laws(roles)
    types, sectors, f = pose_fluents()
    actions, law_of = [], {}
    for built in (
        move_actions(by_kind, types, sectors, f),
        turn_actions(by_kind, types, f),
        push_actions(
            by_kind, pushing_sectors(roles.heading_atoms(by_kind["push"])), types, sectors, f
        ),
    ):
        for action, law in built:
            actions.append(action)
            law_of[action.name] = law.id
    return PoseDomain(
        geometry=geometry,
        law_of=law_of,
        roles=roles,
        untranslated=untranslated(roles),
        sizing=sizing,
        actions=tuple(actions),
        fluents=f,
        types=types,
        constants=sectors,
    )
