"""The laws the pose domain is compiled from, found by their roles and checked.

The pose domain (:mod:`planner.pose`) needs a law that pushes the object, one
that moves the robot and at least one that turns it (their roles:
:mod:`planner.roles`, read from what each law's features are, never from its
id). :func:`pose_roles` finds and checks them, :func:`pose_domain_refusal`
says in one line why a run's laws give no pose domain, and
:func:`untranslated` lists the laws it has no action for, with why. Nothing here needs a
planner, so the application can say so without loading one.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

from learner.features import Feature
from learner.laws import ControlLaw
from planner.errors import PlannerError
from planner.roles import ACTIONS, Role, Roles, Untranslated, read_roles

__all__ = [
    "ACTION_ROLES",
    "KEPT_OUT",
    "NEEDED",
    "action_laws",
    "pose_domain_refusal",
    "pose_roles",
    "untranslated",
]

NEEDED: dict[Role, str] = {
    Role.PUSH: "pushes the object (its position along the robot's heading, in contact)",
    Role.MOVE: "moves the robot (its position along or against its heading)",
    Role.TURN: "turns the robot (its heading angle up or down)",
}
"""The roles the pose domain needs a law for, and what such a law does."""
KEPT_OUT: dict[Role, str] = {
    Role.ROTATE: "it turns the object, and the pose domain does not yet carry the object's heading",
    Role.APPROACH: "it nears an object the robot sees (the robot runs it while it cannot "
    "yet tell where the object stands); the pose domain reads distances from positions",
}
"""The roles the pose domain has no action for, and why."""


ACTION_ROLES: dict[str, tuple[Role, int]] = {
    "move": (Role.MOVE, 1),
    "back": (Role.MOVE, -1),
    "turn-up": (Role.TURN, 1),
    "turn-down": (Role.TURN, -1),
    "push": (Role.PUSH, 1),
}
"""The pose domain's kinds of action, each with the role and sign of the law it runs."""


def action_laws(roles: Roles) -> dict[str, ControlLaw]:
    """The law each kind of action runs (:data:`ACTION_ROLES`), for the kinds some law fills."""
    found = {kind: roles.law(role, sign) for kind, (role, sign) in ACTION_ROLES.items()}
    return {kind: law for kind, law in found.items() if law is not None}


def untranslated(roles: Roles) -> tuple[Untranslated, ...]:
    """The laws the pose domain has no action for, each with why: those
    :func:`planner.roles.read_roles` left untranslated, and those whose role is not an
    action of the domain (:data:`KEPT_OUT`)."""
    kept_out = (
        Untranslated(r.law.id, KEPT_OUT[r.role], r.role)
        for r in roles.roles
        if r.role not in ACTIONS
    )
    return (*roles.untranslated, *kept_out)


def pose_roles(laws: Sequence[ControlLaw], features: Mapping[str, Feature]) -> Roles:
    """The roles of ``laws`` (:func:`planner.roles.read_roles`), checked to hold a law
    of each role in :data:`NEEDED`; a PlannerError names the role that is missing, and
    the law that would have filled it but could not be translated, with why."""
    roles = read_roles(laws, features)
    for role, does in NEEDED.items():
        if roles.find(role) is not None:
            continue
        refused = next((u for u in roles.untranslated if u.role is role), None)
        if refused is not None:
            raise PlannerError(f"pose domain: law {refused.law!r} {does}, but {refused.reason}")
        raise PlannerError(f"pose domain: no accepted law {does}")
    return roles


def pose_domain_refusal(laws: Sequence[ControlLaw], features: Mapping[str, Feature]) -> str | None:
    """Why no pose domain can be compiled from ``laws`` (a role it needs has no law, or
    its law reads what the domain cannot translate), or None when it can."""
    try:
        pose_roles(laws, features)
    except PlannerError as err:
        return str(err)
    return None
