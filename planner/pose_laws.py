"""The laws the pose domain is compiled from, found and checked.

The pose domain (:mod:`planner.pose`) needs the push law, the self-model's
drive law and at least one turning law (their ids: :mod:`planner.lattice`),
and it can translate only some contexts into cell relations: the push law's
must be a contact atom (``min-distance <= theta``) and ``mean-index`` bounds
that admit the object dead ahead; the drive and turning laws must hold
anywhere. :func:`needed_laws` finds and checks them, and
:func:`pose_domain_refusal` says in one line why a run's laws give no pose
domain. Nothing here needs a planner, so the application can say so
without loading one.
"""

from __future__ import annotations

from collections.abc import Sequence

from learner.laws import ControlLaw
from planner.dependency import atom_text
from planner.errors import PlannerError
from planner.lattice import MOVE_LAW, PUSH_LAW, TURN_LAWS

__all__ = ["needed_laws", "pose_domain_refusal"]


def _law(laws: Sequence[ControlLaw], law_id: str) -> ControlLaw | None:
    return next((law for law in laws if law.id == law_id), None)


def _check_push_context(law: ControlLaw) -> None:
    for atom in law.context:
        if atom.variable == "min-distance" and atom.op == "<=":
            continue
        dead_ahead = atom.threshold >= 0.0 if atom.op == "<=" else atom.threshold <= 0.0
        if atom.variable == "mean-index" and dead_ahead:
            continue
        raise PlannerError(
            f"law {law.id!r}: cannot translate the context atom "
            f"{atom_text(atom)} into cell relations"
        )
    if not any(a.variable == "min-distance" and a.op == "<=" for a in law.context):
        raise PlannerError(
            f"law {law.id!r}: expected a contact atom (min-distance <= theta) in its context"
        )


def _check_free_context(law: ControlLaw) -> None:
    if law.context:
        atom = law.context[0]
        raise PlannerError(
            f"law {law.id!r}: cannot translate the context atom "
            f"{atom_text(atom)} into cell relations"
        )


def needed_laws(
    laws: Sequence[ControlLaw],
) -> tuple[ControlLaw, ControlLaw, dict[str, ControlLaw | None]]:
    """The push law, the drive law and the turning laws (by action) among ``laws``, each
    checked; a PlannerError naming the law that is missing or cannot be translated."""
    push, move = _law(laws, PUSH_LAW), _law(laws, MOVE_LAW)
    turns = {name: _law(laws, law_id) for name, law_id in TURN_LAWS.items()}
    for law_id, law in ((PUSH_LAW, push), (MOVE_LAW, move)):
        if law is None:
            raise PlannerError(f"pose domain: no accepted law {law_id!r}")
    if not any(turns.values()):
        raise PlannerError(
            f"pose domain: no accepted turning law ({' or '.join(map(repr, TURN_LAWS.values()))})"
        )
    assert push is not None
    assert move is not None
    _check_push_context(push)
    _check_free_context(move)
    for law in turns.values():
        if law is not None:
            _check_free_context(law)
    return push, move, turns


def pose_domain_refusal(laws: Sequence[ControlLaw]) -> str | None:
    """Why no pose domain can be compiled from ``laws`` (a law it needs is missing, or
    reads what the domain cannot translate), or None when it can."""
    try:
        needed_laws(laws)
    except PlannerError as err:
        return str(err)
    return None
