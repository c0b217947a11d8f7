"""What a run's laws are, read from its files: as evaluated, accepted, kept, and why the
run cannot push.

:func:`final_laws` puts each refinement in place of the law it refined;
:func:`accepted_laws` and :func:`kept_laws` keep those evaluation accepted;
:func:`no_pose_reason` and :func:`yaw_refusal` say, in one sentence for the
user, why a run has no pose domain or cannot push to a yaw. The files
themselves are read by :mod:`playpen.records`.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

from learner.laws import ControlLaw
from planner.pose_laws import pose_domain_refusal
from planner.roles import Role, read_roles
from playpen.errors import DamagedRunFile
from playpen.records import read_evaluation, read_features, read_laws
from playpen.rundir import RunDir
from playpen.verdicts import LawEvaluation

__all__ = ["accepted_laws", "final_laws", "kept_laws", "no_pose_reason", "yaw_refusal"]


def final_laws(
    laws: Sequence[ControlLaw], evaluation: Mapping[str, LawEvaluation]
) -> list[ControlLaw]:
    """The candidates as evaluated: a law refined in its evaluation replaced by the refinement."""
    return [
        evaluation[law.id].refined
        if law.id in evaluation and evaluation[law.id].refined is not None
        else law
        for law in laws
    ]


def accepted_laws(run: RunDir) -> list[ControlLaw]:
    """The run's accepted laws, as evaluated (refinements applied); an evaluation that
    lacks a law of ``laws.json`` is a damaged run file."""
    evaluation = read_evaluation(run)
    laws = read_laws(run)
    missing = [law.id for law in laws if law.id not in evaluation]
    if missing:
        raise DamagedRunFile(
            f"{run.file(RunDir.EVALUATION)}: has no figures for {', '.join(missing)} of "
            f"{RunDir.LAWS}; run `playpen evaluate {run.path}` again"
        )
    return kept_laws(final_laws(laws, evaluation), evaluation)


def kept_laws(
    laws: Sequence[ControlLaw], evaluation: Mapping[str, LawEvaluation]
) -> list[ControlLaw]:
    """Those of ``laws`` whose evaluation accepted them (a law not evaluated is not kept)."""
    return [law for law in laws if law.id in evaluation and evaluation[law.id].accepted]


def no_pose_reason(run: RunDir) -> str | None:
    """Why the run has no pose domain and no push demo, or None when it can have them:
    no law that pushes the object was learned or accepted (its role read from the
    features table, :mod:`planner.roles`), or another law the pose domain needs is
    missing or reads what it cannot translate
    (:func:`planner.pose_laws.pose_domain_refusal`)."""
    if not run.has(RunDir.EVALUATION):
        return None
    evaluation = read_evaluation(run)
    features = read_features(run)
    roles = read_roles(final_laws(read_laws(run), evaluation), features)
    pushes = [r.law.id for r in roles.of(Role.PUSH)]
    pushes += [u.law for u in roles.untranslated if u.role is Role.PUSH]
    if not pushes:
        return (
            "the learner found no law that moves the object along the robot's heading in "
            "the exploration, so no action of a pose domain could move the object"
        )
    judged = [evaluation[law] for law in pushes if law in evaluation]
    if judged and not any(figures.accepted for figures in judged):
        figures = judged[0]
        f = figures.f_interval
        return (
            f"the push law {figures.law!r} was {figures.verdict.value} by its evaluation (F "
            f"{f.estimate:.2f} [{f.low:.2f}, {f.high:.2f}] over {figures.counts.runs} runs), "
            "so no action of a pose domain could move the object"
        )
    return pose_domain_refusal(accepted_laws(run), features)


def yaw_refusal(run: RunDir) -> str:
    """Why a goal with a yaw cannot be pushed to in ``run``: no law that turns the object
    (its heading angle up or down, :attr:`planner.roles.Role.ROTATE`) was found, each
    found was not accepted (its verdict and F named), or one was but the pose domain
    does not model the object's heading."""
    found = {}
    if run.has(RunDir.EVALUATION):
        evaluation = read_evaluation(run)
        turns = read_roles(read_laws(run), read_features(run)).of(Role.ROTATE)
        found = {r.law.id: evaluation[r.law.id] for r in turns if r.law.id in evaluation}
    if not found:
        return (
            "the learner found no law that turns the object "
            "(benchmarks/bench_rotation.py shows what its turns looked like)"
        )
    accepted = [law for law, figures in found.items() if figures.accepted]
    if accepted:
        return (
            f"{accepted[0]!r} was accepted, but the pose domain does not yet model the "
            "object's heading"
        )
    judged = []
    for law, figures in found.items():
        f = figures.f_interval
        judged.append(
            f"{law!r} was {figures.verdict.value} (F {f.estimate:.2f} [{f.low:.2f}, "
            f"{f.high:.2f}] over {figures.counts.runs} runs)"
        )
    return "no accepted law turns the object: " + "; ".join(judged)
