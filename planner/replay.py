"""Checking a plan by replaying it on a problem's facts, by names.

A plan found on a translated task (:mod:`planner.replan`) is checked
against the problem as written, not as Fast Downward translated it: from
the start's true facts, each step's action must be one of the domain's, its
preconditions (a conjunction of atoms over its parameters) must all hold,
and its effects are applied, deletes before adds, as in PDDL; the goal's
atoms must hold at the end. This is unified-planning's sequential plan
validator restricted to what the playpen's domains use (positive
conjunctive preconditions, unconditional Boolean effects), and it refuses
any action that uses more; on plain sets of names it takes microseconds
where the validator takes tens of milliseconds on the pose problem
(``tests/test_planner_replan.py`` checks that the two agree).

>>> from unified_planning.shortcuts import BoolType, Fluent, InstantaneousAction, UserType
>>> place = UserType("place")
>>> at = Fluent("at", BoolType(), p=place)
>>> link = Fluent("link", BoolType(), a=place, b=place)
>>> go = InstantaneousAction("go", a=place, b=place)
>>> a, b = go.parameters
>>> go.add_precondition(at(a))
>>> go.add_precondition(link(a, b))
>>> go.add_effect(at(a), False)
>>> go.add_effect(at(b), True)
>>> schemas = schemas_of([go])
>>> facts = {("at", "x"), ("link", "x", "y")}
>>> replay(schemas, facts, [("go", ("x", "y"))], [("at", "y")]) is None
True
>>> replay(schemas, facts, [("go", ("y", "x"))], [("at", "x")])
'step 1, go(y, x): at(y) does not hold'
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass

from unified_planning.model import InstantaneousAction

from planner.errors import PlannerError

__all__ = ["Schema", "replay", "schemas_of"]

_Term = tuple[bool, str]  # (is a parameter, its name or the object's)
_Pattern = tuple[str, tuple[_Term, ...]]


@dataclass(frozen=True)
class Schema:
    """One action by names: its parameters, precondition atoms, deletes and adds, each
    atom a fluent's name and its arguments (parameters or objects)."""

    name: str
    parameters: tuple[str, ...]
    preconditions: tuple[_Pattern, ...]
    deletes: tuple[_Pattern, ...]
    adds: tuple[_Pattern, ...]

    def ground(self, pattern: _Pattern, binding: dict[str, str]) -> tuple[str, ...]:
        """``pattern`` with the parameters replaced by their objects in ``binding``."""
        fluent, terms = pattern
        return (fluent, *(binding[n] if is_parameter else n for is_parameter, n in terms))


def _pattern(node, action: str) -> _Pattern:
    if not node.is_fluent_exp():
        raise PlannerError(f"action {action!r}: cannot replay the condition {node}")
    terms = []
    for arg in node.args:
        if arg.is_parameter_exp():
            terms.append((True, arg.parameter().name))
        elif arg.is_object_exp():
            terms.append((False, arg.object().name))
        else:
            raise PlannerError(f"action {action!r}: cannot replay the argument {arg}")
    return node.fluent().name, tuple(terms)


def schemas_of(actions: Iterable[InstantaneousAction]) -> dict[str, Schema]:
    """Each action's :class:`Schema`, by name; an action whose preconditions are not a
    conjunction of atoms, or whose effects are conditional or not Boolean constants, is
    refused (:class:`PlannerError`)."""
    found = {}
    for action in actions:
        preconditions = []
        for condition in action.preconditions:
            atoms = condition.args if condition.is_and() else (condition,)
            preconditions.extend(_pattern(atom, action.name) for atom in atoms)
        deletes, adds = [], []
        for effect in action.effects:
            if effect.is_conditional() or not effect.value.is_bool_constant():
                raise PlannerError(f"action {action.name!r}: cannot replay the effect {effect}")
            target = adds if effect.value.bool_constant_value() else deletes
            target.append(_pattern(effect.fluent, action.name))
        found[action.name] = Schema(
            action.name,
            tuple(p.name for p in action.parameters),
            tuple(preconditions),
            tuple(deletes),
            tuple(adds),
        )
    return found


def replay(
    schemas: dict[str, Schema],
    facts: Iterable[tuple[str, ...]],
    steps: Sequence[tuple[str, Sequence[str]]],
    goal: Iterable[tuple[str, ...]],
) -> str | None:
    """Replay ``steps`` (action name, argument names) from the true ``facts``: None when
    every step applies and the goal holds at the end, else what failed first."""
    state = set(facts)
    for number, (name, arguments) in enumerate(steps, start=1):
        text = f"step {number}, {name}({', '.join(arguments)})"
        schema = schemas.get(name)
        if schema is None:
            return f"{text}: no such action"
        if len(arguments) != len(schema.parameters):
            return f"{text}: expected {len(schema.parameters)} arguments"
        binding = dict(zip(schema.parameters, arguments, strict=True))
        for pattern in schema.preconditions:
            atom = schema.ground(pattern, binding)
            if atom not in state:
                return f"{text}: {_text(atom)} does not hold"
        state.difference_update(schema.ground(p, binding) for p in schema.deletes)
        state.update(schema.ground(p, binding) for p in schema.adds)
    for atom in goal:
        if atom not in state:
            return f"the goal {_text(atom)} does not hold at the end"
    return None


def _text(atom: tuple[str, ...]) -> str:
    return f"{atom[0]}({', '.join(atom[1:])})"
