"""A unified-planning problem whose fluents all default to false, handed out as its true facts.

unified-planning works out a problem's kind afresh on every access (a dozen
per solve), and lists *every* grounding of every fluent when it writes or
checks a problem (``Problem.initial_values``): for an adjacency
``cell-next(cell, sector, cell)`` over a full playpen (the pose domain's
model before its actions were split by sector) that was 788 000 groundings
and 2.5 minutes a write. :class:`FactsProblem` works out its kind
once and gives only the facts set true, which is the whole initial state
when every fluent defaults to false (as in PDDL, and in the problems
:mod:`planner.pose` builds). :func:`facts_only` turns any such problem, one
read from PDDL say, into one. Neither may be changed afterwards.

>>> from unified_planning.shortcuts import BoolType, Fluent, Object, UserType
>>> cell = UserType("cell")
>>> at = Fluent("at", BoolType(), c=cell)
>>> problem = FactsProblem("tiny")
>>> _ = problem.add_fluent(at, default_initial_value=False)
>>> a, b = Object("a", cell), Object("b", cell)
>>> problem.add_objects([a, b])
>>> problem.set_initial_value(at(a), True)
>>> [str(f) for f in problem.initial_values]
['at(a)']
"""

from __future__ import annotations

from typing import Any

from unified_planning.model import Problem

from planner.errors import PlannerError

__all__ = ["FactsProblem", "facts_only"]


class FactsProblem(Problem):
    """A problem that works out its kind once and lists only the facts set true."""

    _kind_once: Any = None

    @property
    def kind(self):  # type: ignore[override]
        if self._kind_once is None:
            self._kind_once = super().kind
        return self._kind_once

    @property
    def initial_values(self):  # type: ignore[override]
        return self.explicit_initial_values


def facts_only(problem: Problem) -> FactsProblem:
    """A copy of ``problem`` as a :class:`FactsProblem`; a problem with a fluent that does
    not default to false is refused (its unset groundings would be lost)."""
    for fluent in problem.fluents:
        default = problem.fluents_defaults.get(fluent)
        if default is None or not default.is_false():
            raise PlannerError(
                f"problem {problem.name!r}: fluent {fluent.name!r} does not default to false"
            )
    copy = problem.clone()
    copy.__class__ = FactsProblem
    return copy
