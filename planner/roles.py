"""What each law does to the pose domain's abstract state, read from its features.

A law's role follows from its property's owner and kind
(:class:`learner.features.Feature`), its description (``up``, ``down``,
``direction[p]``, ``against[p]``), its reference's owner and kind, and its
context, never from its name or id:

| property | change | role |
| --- | --- | --- |
| the robot's position | along the robot's heading | :attr:`Role.MOVE`, forward (+1) |
| the robot's position | against the robot's heading | :attr:`Role.MOVE`, backward (-1) |
| the robot's heading angle | up / down | :attr:`Role.TURN`, anticlockwise +1 / clockwise -1 |
| the object's position | along the robot's heading, in contact | :attr:`Role.PUSH` |
| the object's heading angle | up / down | :attr:`Role.ROTATE` (+1 / -1) |
| the object's distance | down | :attr:`Role.APPROACH` (the robot nears an object it sees) |

A move or a turn must hold anywhere (no context). A push's context must
translate into cell relations: at least one contact atom (the object's
distance ``<= theta``), bounds on the object's bearing that admit it dead
ahead, and bounds on the robot's heading angle, which keep the push to the
sectors whose heading they admit (at least one). Every other law is
:class:`Untranslated`, with why: a change of an egocentric percept (the pose
domain reads bearings and distances from the robot's and the object's
positions), a change with no role, a context that does not translate, or a
role another law already fills. Nothing is dropped in silence:
:attr:`Roles.untranslated` lists them, :func:`planner.pose_laws.untranslated`
adds the laws whose role is no action of the pose domain (a rotation, the
approach), and the exporter writes the whole list into the domain's header.

>>> from learner.conjunction import Atom, Figures
>>> from learner.features import Feature
>>> from learner.laws import ControlLaw
>>> table = {f.name: f for f in (Feature("p", 2, "robot", "position"),
...                             Feature("h", 2, "robot", "heading"))}
>>> back = ControlLaw("p:against[h]", "p", "against[h]", 0.01, 0.1, (), (),
...                   (("drive", -0.15),), Figures(1.0, 1.0, 1))
>>> [(r.role.value, r.sign) for r in read_roles([back], table).roles]
[('move', -1)]
"""

from __future__ import annotations

import enum
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

from learner.conjunction import Atom
from learner.features import Feature
from learner.laws import ControlLaw
from planner.lattice import pushing_sectors
from spec.kinds import BEARING, DISTANCE, HEADING, HEADING_ANGLE, OBJECT, POSITION, ROBOT

__all__ = ["ACTIONS", "LawRole", "Role", "Roles", "Untranslated", "read_roles"]


class Role(enum.Enum):
    """What a law does in the pose domain (module docstring)."""

    MOVE = "move"
    TURN = "turn"
    PUSH = "push"
    ROTATE = "rotate"
    APPROACH = "approach"


ACTIONS = (Role.MOVE, Role.TURN, Role.PUSH)
"""The roles the pose domain has actions for."""


@dataclass(frozen=True)
class LawRole:
    """A law and its role; ``sign`` +1 for forward (a move) or counter-clockwise (a
    turn, a rotation), -1 for backward or clockwise."""

    law: ControlLaw
    role: Role
    sign: int = 1


@dataclass(frozen=True)
class Untranslated:
    """A law the pose domain has no action for, and why; ``role`` the role it would
    have had, when only its context (or another law with the role) kept it out."""

    law: str
    reason: str
    role: Role | None = None


@dataclass(frozen=True)
class Roles:
    """The roles of a set of laws, the laws left untranslated, and the feature table."""

    roles: tuple[LawRole, ...]
    untranslated: tuple[Untranslated, ...]
    features: Mapping[str, Feature]

    def find(self, role: Role, sign: int | None = None) -> LawRole | None:
        """The law with ``role`` (and ``sign``, when given), or None."""
        return next(
            (r for r in self.roles if r.role is role and (sign is None or r.sign == sign)),
            None,
        )

    def law(self, role: Role, sign: int | None = None) -> ControlLaw | None:
        """The law of :meth:`find`, or None."""
        found = self.find(role, sign)
        return None if found is None else found.law

    def of(self, role: Role) -> tuple[LawRole, ...]:
        """Every law with ``role``."""
        return tuple(r for r in self.roles if r.role is role)

    def is_kind(self, name: str, of: str, kind: str) -> bool:
        """Whether feature ``name`` is the ``kind`` of ``of`` (robot or object)."""
        feature = self.features.get(name)
        return feature is not None and (feature.of, feature.kind) == (of, kind)

    def contact_atoms(self, law: ControlLaw) -> tuple[Atom, ...]:
        """``law``'s contact atoms: upper bounds on the object's distance."""
        return tuple(
            a for a in law.context if a.op == "<=" and self.is_kind(a.variable, OBJECT, DISTANCE)
        )

    def heading_atoms(self, law: ControlLaw) -> tuple[Atom, ...]:
        """``law``'s context atoms on the robot's heading angle: where it faces."""
        return tuple(a for a in law.context if self.is_kind(a.variable, ROBOT, HEADING_ANGLE))

    def distance_atoms(self, law: ControlLaw) -> tuple[Atom, ...]:
        """``law``'s context atoms on the object's distance."""
        return tuple(a for a in law.context if self.is_kind(a.variable, OBJECT, DISTANCE))


def _atom_text(atom: Atom) -> str:
    return f"{atom.variable} {atom.op} {atom.threshold:.4g}"


def _owner_kind(features: Mapping[str, Feature], name: str | None) -> tuple[str, str] | None:
    feature = None if name is None else features.get(name)
    return None if feature is None else (feature.of, feature.kind)


def _role(law: ControlLaw, features: Mapping[str, Feature]) -> LawRole | str:
    """``law``'s role, or why it has none in the pose domain."""
    what = _owner_kind(features, law.property)
    if what is None:
        return f"the feature table does not say what {law.property!r} is"
    of, kind = what
    mode = law.mode
    if law.reference is not None and _owner_kind(features, law.reference) is None:
        return f"the feature table does not say what {law.reference!r} is"
    along_heading = _owner_kind(features, law.reference) == (ROBOT, HEADING)
    if kind in (BEARING, DISTANCE):
        if (kind, mode) == (DISTANCE, "down"):
            return LawRole(law, Role.APPROACH)
        return (
            f"it changes the {of}'s {kind}, a percept the pose domain reads from the "
            "robot's and the object's positions"
        )
    if (of, kind) == (ROBOT, POSITION) and along_heading and mode in ("direction", "against"):
        return LawRole(law, Role.MOVE, 1 if mode == "direction" else -1)
    if (of, kind) == (ROBOT, HEADING_ANGLE) and mode in ("up", "down"):
        return LawRole(law, Role.TURN, 1 if mode == "up" else -1)
    if (of, kind) == (OBJECT, POSITION) and along_heading and mode == "direction":
        return LawRole(law, Role.PUSH)
    if (of, kind) == (OBJECT, HEADING_ANGLE) and mode in ("up", "down"):
        return LawRole(law, Role.ROTATE, 1 if mode == "up" else -1)
    way = {"direction": "along", "against": "against"}.get(mode, mode)
    change = mode if law.reference is None else f"{way} the {_kind_text(features, law)}"
    return f"no action moves the {of}'s {kind} {change}"


def _kind_text(features: Mapping[str, Feature], law: ControlLaw) -> str:
    of, kind = _owner_kind(features, law.reference) or ("?", "?")
    return f"{of}'s {kind}"


def _context_refusal(law_role: LawRole, roles: Roles) -> str | None:
    """Why ``law_role``'s context does not translate into cell relations, or None."""
    law = law_role.law
    if law_role.role in (Role.MOVE, Role.TURN):
        if law.context:
            return (
                f"its context atom {_atom_text(law.context[0])} cannot be translated into "
                "cell relations (a move or a turn must hold anywhere)"
            )
        return None
    if law_role.role is Role.PUSH:
        for atom in law.context:
            if atom in roles.contact_atoms(law):
                continue
            dead_ahead = atom.threshold >= 0.0 if atom.op == "<=" else atom.threshold <= 0.0
            if roles.is_kind(atom.variable, OBJECT, BEARING) and dead_ahead:
                continue
            if roles.is_kind(atom.variable, ROBOT, HEADING_ANGLE):
                continue  # the sectors it holds in (planner.pose: heading_atoms)
            return f"its context atom {_atom_text(atom)} cannot be translated into cell relations"
        if not roles.contact_atoms(law):
            return "expected a contact atom (the object's distance <= theta) in its context"
        if not pushing_sectors(roles.heading_atoms(law)):
            atoms = " and ".join(_atom_text(a) for a in roles.heading_atoms(law))
            return f"its context ({atoms}) holds facing no sector"
    return None


def read_roles(laws: Sequence[ControlLaw], features: Mapping[str, Feature]) -> Roles:
    """The role of each of ``laws`` (module docstring), in their order; a law with no
    role, a context that does not translate, or a role and sign another law earlier in
    ``laws`` already has, is :class:`Untranslated` with why."""
    found: list[LawRole] = []
    untranslated: list[Untranslated] = []
    table = Roles((), (), features)
    for law in laws:
        role = _role(law, features)
        if isinstance(role, str):
            untranslated.append(Untranslated(law.id, role))
            continue
        refusal = _context_refusal(role, table)
        if refusal is not None:
            untranslated.append(Untranslated(law.id, refusal, role.role))
            continue
        taken = next((r for r in found if (r.role, r.sign) == (role.role, role.sign)), None)
        if taken is not None:
            reason = f"law {taken.law.id!r} already gives this {role.role.value}"
            untranslated.append(Untranslated(law.id, reason, role.role))
            continue
        found.append(role)
    return Roles(tuple(found), tuple(untranslated), features)
