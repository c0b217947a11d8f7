"""A problem whose changing fluents are state variables, grounded straight into a SAS task.

Fast Downward's translator grounds a PDDL task by a Datalog model of what is
reachable, finds its invariants, and writes a finite-domain (SAS) task:
about 0.26 s on a default run's pose problem, more than half a second when
the machine is busy, where the search then takes 0.03 s. The problems the
playpen builds need none of that generality: each fluent an action changes
is a *state variable* (exactly one of its atoms true: the object's cell,
the robot's offset, its sector), and every parameter of every action is
bound by its static preconditions (``cell-next-sK``, ``offset-next-sK``,
``contact-sK``, ``sector-next``). :func:`sas_task` checks both and grounds the
task directly, by joining the static facts; a problem that fails a check is
refused (:class:`planner.errors.PlannerError`) and goes to the translator
(:mod:`planner.replan`).

The task is the translator's in meaning (one variable per changing fluent,
its atoms its values; one operator per ground action whose preconditions
hold among the static facts; unit costs), in SAS format version 3, and is
searched by the same binary. Its variables and operators come in another
order than the translator's, so where several plans are equally good the
search may pick another. ``tests/test_planner_replan.py`` checks that the
plans are valid and as long as the translator's.
"""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Mapping, Sequence

from planner.downward import Fact, SasTask
from planner.errors import PlannerError
from planner.replay import Schema

__all__ = ["sas_task"]


def _bindings(schema: Schema, static: Mapping[str, list[tuple[str, ...]]]) -> list[dict[str, str]]:
    """Every binding of the schema's parameters under which its static preconditions hold:
    a join, each precondition's facts indexed by the terms the bindings so far fix
    (``clear(o2)`` after ``offset-next-sK(o1, o2)``: one look-up a binding, not a
    scan of every clear offset)."""
    found: list[dict[str, str]] = [{}]
    for fluent, terms in schema.preconditions:
        if fluent not in static or not found:
            continue
        bound = found[0].keys()  # every binding so far fixes the same parameters
        fixed = [
            k for k, (is_parameter, name) in enumerate(terms) if not is_parameter or name in bound
        ]
        index: dict[tuple[str, ...], list[tuple[str, ...]]] = defaultdict(list)
        for args in static[fluent]:
            index[tuple(args[k] for k in fixed)].append(args)
        grown = []
        for binding in found:
            key = tuple(binding[terms[k][1]] if terms[k][0] else terms[k][1] for k in fixed)
            for args in index.get(key, ()):
                extended = dict(binding)
                for (is_parameter, name), value in zip(terms, args, strict=True):
                    want = extended.get(name) if is_parameter else name
                    if want is None:
                        extended[name] = value
                    elif want != value:
                        break  # a parameter named twice in the fact, bound two ways
                else:
                    grown.append(extended)
        found = grown
    unbound = [p for p in schema.parameters if found and p not in found[0]]
    if unbound:
        raise PlannerError(
            f"action {schema.name!r}: parameter {unbound[0]!r} is bound by no static fact"
        )
    return found


def _operator(
    schema: Schema, binding: dict[str, str], changing: set[str]
) -> tuple[dict[str, Fact], dict[str, Fact]] | None:
    """The action ground by ``binding``, by variable: the value each changing fluent must
    have before and the one it has after; None when it asks two values of one variable
    (never applicable)."""
    pre: dict[str, Fact] = {}
    for pattern in schema.preconditions:
        if pattern[0] in changing:
            fact = schema.ground(pattern, binding)
            if pre.setdefault(fact[0], fact) != fact:
                return None
    for pattern in schema.deletes:
        if schema.ground(pattern, binding) != pre.get(pattern[0]):
            raise PlannerError(f"action {schema.name!r}: it deletes an atom it does not require")
    post = {pattern[0]: schema.ground(pattern, binding) for pattern in schema.adds}
    return pre, post


def sas_task(
    schemas: Mapping[str, Schema],
    static: Sequence[Fact],
    state: Sequence[Fact],
    goal: Sequence[Fact],
) -> SasTask:
    """The SAS task of a problem by names (module docstring); PlannerError when a
    changing fluent is not a state variable or a parameter is not bound by static facts."""
    changing = {p[0] for s in schemas.values() for p in (*s.adds, *s.deletes)}
    by_fluent: dict[str, list[tuple[str, ...]]] = defaultdict(list)
    for fact in static:
        if fact[0] in changing:
            raise PlannerError(f"fact {fact}: a fluent actions change cannot be static here")
        by_fluent[fact[0]].append(tuple(fact[1:]))
    start = {fact[0]: fact for fact in state}
    for fluent in changing:
        count = sum(1 for fact in state if fact[0] == fluent)
        if count != 1:
            raise PlannerError(
                f"fluent {fluent!r}: expected one true atom at the start, got {count}"
            )
    # the operators, and every value each variable takes
    values: dict[str, dict[Fact, int]] = {f: {start[f]: 0} for f in sorted(changing)}
    operators = []
    for name in sorted(schemas):
        schema = schemas[name]
        deleted = {p[0] for p in schema.deletes}
        added = {p[0] for p in schema.adds}
        needed = {p[0] for p in schema.preconditions if p[0] in changing}
        if deleted != added or not added <= needed:
            raise PlannerError(
                f"action {name!r}: each fluent it changes must be required, deleted and added"
            )
        for binding in _bindings(schema, by_fluent):
            ground = _operator(schema, binding, changing)
            if ground is None:
                continue
            pre, post = ground
            for fact in (*pre.values(), *post.values()):
                values[fact[0]].setdefault(fact, len(values[fact[0]]))
            args = " ".join(binding[p] for p in schema.parameters)
            operators.append((f"{name} {args}".strip(), pre, post))
    for fact in goal:
        if fact[0] not in changing:
            raise PlannerError(f"goal {fact}: expected a fluent actions change")
        values[fact[0]].setdefault(fact, len(values[fact[0]]))
    index = {fluent: k for k, fluent in enumerate(values)}

    def value(fact: Fact) -> int:
        return values[fact[0]][fact]

    lines = ["begin_version", "3", "end_version", "begin_metric", "0", "end_metric"]
    lines.append(str(len(values)))
    named: list[tuple[str, ...]] = []
    for k, facts in enumerate(values.values()):
        texts = tuple(f"Atom {f[0]}({', '.join(f[1:])})" for f in facts)
        named.append(texts)
        lines += ["begin_variable", f"var{k}", "-1", str(len(texts)), *texts, "end_variable"]
    lines += ["0", "begin_state"]
    head = "\n".join(lines)
    body = ["end_state", "begin_goal", str(len(goal))]
    body += [f"{index[f[0]]} {value(f)}" for f in goal]
    body += ["end_goal", str(len(operators))]
    for label, pre, post in operators:
        prevail = [(f, fact) for f, fact in pre.items() if f not in post]
        body += ["begin_operator", label, str(len(prevail))]
        body += [
            f"{index[f]} {value(fact)}" for f, fact in sorted(prevail, key=lambda x: index[x[0]])
        ]
        body.append(str(len(post)))
        for fluent in sorted(post, key=index.__getitem__):
            body.append(f"0 {index[fluent]} {value(pre[fluent])} {value(post[fluent])}")
        body += ["1", "end_operator"]
    body.append("0")  # no axioms
    return SasTask(
        head=head, tail="\n".join(body) + "\n", values=tuple(named), start=frozenset(state)
    )
