"""Compiling learned laws into the law domain: regions between thresholds, a law an action.

The law domain abstracts each scalar feature into regions. Its landmarks
are the thresholds of the laws' context atoms on it, sorted; region ``i``
of feature ``f`` (object ``f-r<i>``) holds the values from landmark ``i``
(inclusive) to landmark ``i + 1`` (exclusive), with an open region at either
end. An atom ``f <= theta`` (theta the landmark ``j``) holds in the regions
below ``j``; ``f >= theta`` in the regions from ``j`` on. Each ``up`` or
``down`` law becomes an action with its context atoms as preconditions;
every other law (a direction law, such as the push) becomes an action whose
only effect is that it has been run (``ran-<action>``), so a goal can ask
for it. Every action keeps a link back to its law (:attr:`LawDomain.law_of`).

What an up/down action does is what its law says: one step changes the
feature by more than the law's eps, in its direction, and nothing bounds the
change from above. From a region that is a set of outcomes (any region it
can land in with such a change: :meth:`LawDomain.outcomes`), and a
classical planner needs one; the domain offers each outcome as a choice
(the all-outcomes determinisation of FF-Replan), so a plan is optimistic and
the one who carries it out replans from what happens. Without it, an
approach law that holds only from ``min-distance >= 0.29`` (from nearer, one
step cannot close a whole eps before contact) would never reach a push
law's ``min-distance <= 0.20``, though one step from 0.30 ends in contact.

Static facts say which region a law's step can reach from which
(``<action>-to``) and, per landmark ``j``, which regions lie below it
(``<f>-below-<j>``) and which from it on (``<f>-from-<j>``), so actions
name no region (the domain has no constants) and need no negative
preconditions (pyperplan has none); the current region of each feature is
the fluent ``<f>-in``.

>>> from learner.conjunction import Atom, Figures
>>> from learner.laws import ControlLaw
>>> def law(prop, desc, *context):
...     return ControlLaw(f"{prop}:{desc}", prop, desc, 0.1, None, context, (),
...                       (("drive", 0.15),), Figures(1.0, 1.0, 1))
>>> domain = law_domain([law("d", "down"), law("o", "direction[h]", Atom("d", "<=", 0.2))])
>>> domain.landmarks
{'d': (0.2,)}
>>> sorted(domain.law_of.items())
[('d-down', 'd:down'), ('o-direction-h', 'o:direction[h]')]
"""

from __future__ import annotations

import math
import re
from bisect import bisect_right
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

from unified_planning.model import Fluent, InstantaneousAction, Object, Problem
from unified_planning.shortcuts import And, BoolType, Or, UserType

from learner.conjunction import Atom
from learner.laws import ControlLaw
from planner.errors import PlannerError

__all__ = ["LawDomain", "action_name", "law_domain"]


def action_name(law: ControlLaw) -> str:
    """A PDDL-safe action name for a law: ``mean-index-up``, ``o-direction-h``."""
    text = f"{law.property}-{law.description}".lower()
    return re.sub(r"[^a-z0-9]+", "-", text).strip("-")


@dataclass(frozen=True, eq=False)
class LawDomain:
    """The law domain: a unified-planning problem without initial state or goal, and its map.

    ``landmarks`` per feature; ``law_of`` from action name to law id;
    ``laws`` the laws compiled. :meth:`problem` adds a start and a goal.
    """

    base: Problem
    landmarks: dict[str, tuple[float, ...]]
    law_of: dict[str, str]
    laws: tuple[ControlLaw, ...]
    regions: dict[str, tuple[Object, ...]] = field(repr=False)
    fluents: dict[str, Fluent] = field(repr=False)
    ran: dict[str, Fluent] = field(repr=False)

    def region_of(self, feature: str, value: float) -> int:
        """The index of the region of ``feature`` that holds ``value``."""
        return bisect_right(self.landmarks[feature], value)

    def outcomes(self, law: ControlLaw, region: int) -> list[int]:
        """The regions one step of up/down ``law`` can end in from ``region``.

        Down: a region ``[c, d)`` below ``[a, b)`` is reached when some value
        of it lies more than eps below some value of ``region``, ``c < b - eps``;
        up, when ``d > a + eps``.
        """
        bounds = (-math.inf, *self.landmarks[law.property], math.inf)
        low, high = bounds[region], bounds[region + 1]
        if law.description == "down":
            return [i for i in range(region) if bounds[i] < high - law.epsilon]
        if law.description == "up":
            return [
                i for i in range(region + 1, len(bounds) - 1) if bounds[i + 1] > low + law.epsilon
            ]
        raise PlannerError(f"law {law.id!r}: only up and down laws move between regions")

    def holds_in(self, atom: Atom) -> list[int]:
        """The region indices of the atom's feature in which ``atom`` holds."""
        j = self.landmarks[atom.variable].index(atom.threshold)
        count = len(self.regions[atom.variable])
        return list(range(j + 1)) if atom.op == "<=" else list(range(j + 1, count))

    def problem(
        self,
        start: Mapping[str, float],
        goal_context: Sequence[Atom] = (),
        goal_ran: Sequence[str] = (),
        name: str = "laws-problem",
    ) -> Problem:
        """The domain with every feature at its ``start`` value and the goal: the atoms of
        ``goal_context`` hold and the laws ``goal_ran`` (ids) have been run."""
        problem = self.base.clone()
        problem.name = name
        for feature, value in start.items():
            if feature not in self.regions:
                raise PlannerError(f"start: {feature!r} is not a feature of the law domain")
            problem.set_initial_value(
                self.fluents[feature](self.regions[feature][self.region_of(feature, value)]), True
            )
        missing = sorted(set(self.regions) - set(start))
        if missing:
            raise PlannerError(f"start: expected a value for every feature, missing {missing}")
        for atom in goal_context:
            regions = self.regions[atom.variable]
            options = [self.fluents[atom.variable](regions[i]) for i in self.holds_in(atom)]
            problem.add_goal(Or(*options) if len(options) > 1 else options[0])
        ids = {law_id: name for name, law_id in self.law_of.items()}
        for law_id in goal_ran:
            if law_id not in ids:
                raise PlannerError(f"goal: law {law_id!r} is not in the law domain")
            problem.add_goal(self.ran[ids[law_id]]())
        return problem


def _landmarks(laws: Sequence[ControlLaw]) -> dict[str, tuple[float, ...]]:
    found: dict[str, set[float]] = {}
    for law in laws:
        if law.description in ("up", "down"):
            found.setdefault(law.property, set())
        for atom in law.context:
            found.setdefault(atom.variable, set()).add(atom.threshold)
    return {feature: tuple(sorted(values)) for feature, values in sorted(found.items())}


def law_domain(laws: Sequence[ControlLaw], name: str = "laws") -> LawDomain:
    """Compile ``laws`` (the accepted ones, typically) into the law domain."""
    landmarks = _landmarks(laws)
    problem = Problem(name)
    regions: dict[str, tuple[Object, ...]] = {}
    fluents: dict[str, Fluent] = {}
    statics: dict[str, tuple[list[Fluent], list[Fluent]]] = {}
    for feature, marks in landmarks.items():
        kind = UserType(f"{feature}-region")
        objects = tuple(Object(f"{feature}-r{i}", kind) for i in range(len(marks) + 1))
        regions[feature] = objects
        problem.add_objects(objects)
        fluents[feature] = Fluent(f"{feature}-in", BoolType(), r=kind)
        problem.add_fluent(fluents[feature], default_initial_value=False)
        # per landmark j: the regions below it (values <= landmark) and those from it on
        below = [Fluent(f"{feature}-below-{j}", BoolType(), r=kind) for j in range(len(marks))]
        atleast = [Fluent(f"{feature}-from-{j}", BoolType(), r=kind) for j in range(len(marks))]
        for j in range(len(marks)):
            problem.add_fluent(below[j], default_initial_value=False)
            problem.add_fluent(atleast[j], default_initial_value=False)
            for i, region in enumerate(objects):
                problem.set_initial_value((below[j] if i <= j else atleast[j])(region), True)
        statics[feature] = (below, atleast)
    law_of: dict[str, str] = {}
    ran: dict[str, Fluent] = {}
    steps: dict[str, Fluent] = {}
    domain = LawDomain(problem, landmarks, law_of, tuple(laws), regions, fluents, ran)
    for law in laws:
        if law.description not in ("up", "down"):
            continue
        objects = regions[law.property]
        step = Fluent(f"{action_name(law)}-to", BoolType(), a=objects[0].type, b=objects[0].type)
        problem.add_fluent(step, default_initial_value=False)
        for i, src in enumerate(objects):
            for j in domain.outcomes(law, i):
                problem.set_initial_value(step(src, objects[j]), True)
        steps[law.id] = step
    for law in laws:
        action_id = action_name(law)
        if action_id in law_of:
            raise PlannerError(f"law {law.id!r}: a second law with action name {action_id!r}")
        law_of[action_id] = law.id
        moves = law.description in ("up", "down")
        params = {}
        if moves:
            kind = regions[law.property][0].type
            params = {"src": kind, "dst": kind}
        others = sorted({a.variable for a in law.context} - ({law.property} if moves else set()))
        for feature in others:
            params[_param(feature)] = regions[feature][0].type
        action = InstantaneousAction(action_id, **params)
        conditions = []
        if moves:
            src, dst = action.parameter("src"), action.parameter("dst")
            conditions += [fluents[law.property](src), steps[law.id](src, dst)]
        for feature in others:
            conditions.append(fluents[feature](action.parameter(_param(feature))))
        for atom in law.context:
            here = (
                action.parameter("src")
                if moves and atom.variable == law.property
                else action.parameter(_param(atom.variable))
            )
            j = landmarks[atom.variable].index(atom.threshold)
            below, atleast = statics[atom.variable]
            conditions.append((below[j] if atom.op == "<=" else atleast[j])(here))
        if conditions:
            action.add_precondition(And(*conditions) if len(conditions) > 1 else conditions[0])
        if moves:
            action.add_effect(fluents[law.property](action.parameter("src")), False)
            action.add_effect(fluents[law.property](action.parameter("dst")), True)
        else:
            ran[action_id] = Fluent(f"ran-{action_id}", BoolType())
            problem.add_fluent(ran[action_id], default_initial_value=False)
            action.add_effect(ran[action_id](), True)
        problem.add_action(action)
    return domain


def _param(feature: str) -> str:
    return "in-" + re.sub(r"[^a-z0-9]+", "-", feature.lower())
