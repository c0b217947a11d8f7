"""A law's verdict from its evaluation, the counts behind it, and their JSON form.

:class:`LawEvaluation` is one law's line of ``evaluation.json`` (schema 3):
the verdict (``accepted``, ``discarded`` or ``undecided``), the counts, the
point estimates with the intervals that judged them (``intervals``: their
kind and the error they allow, :class:`learner.intervals.IntervalRule`; files
written before 2026-12-24 have none and were judged by the fixed-sample
95 % intervals), the episode's length, the protocol that judged it, the
law's measured effect (the size of its change per step
where it happened, :class:`learner.effects.Effect`; ``null`` in files written
before effects were measured), and for a refined law the refined law and its
first evaluation beside it.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Annotated, Any

from agent.specs import PROTOCOLS
from learner.effects import Effect
from learner.evidence import Counts, Interval, Judgement, Verdict
from learner.intervals import FIXED_95, INTERVALS, IntervalRule
from learner.laws import ControlLaw
from planner.dependency import atom_text
from spec.fields import (
    BadField,
    ErrorRate,
    NonNegativeInt,
    OneOf,
    build,
    build_known,
    check_fields,
)

__all__ = ["EVALUATION_SCHEMA", "LawEvaluation", "evaluation_line", "from_json"]

EVALUATION_SCHEMA = 3


@dataclass(frozen=True)
class LawEvaluation:
    """How one law did when run: its verdict, the counts behind it, and intervals.

    ``decided``: the evidence settled the verdict before the episode's cap;
    ``marginal``: judged at the cap by the point estimates, an interval
    straddling its bar. ``frames``: the episode's length. ``first``: for a
    refined law, the evaluation of the law as first learned. ``rule``: the
    intervals that judged it.
    """

    law: str
    verdict: Verdict
    counts: Counts
    decided: bool
    marginal: bool
    frames: int
    protocol: str
    refined: ControlLaw | None = None
    first: LawEvaluation | None = None
    effect: Effect | None = None
    rule: IntervalRule = FIXED_95

    @classmethod
    def of(
        cls,
        law: str,
        counts: Counts,
        judgement: Judgement,
        frames: int,
        protocol: str,
        effect: Effect | None,
        rule: IntervalRule,
    ) -> LawEvaluation:
        """The evaluation of ``law`` from its counts and their judgement by ``rule``."""
        return cls(
            law,
            judgement.verdict,
            counts,
            judgement.decided,
            judgement.marginal,
            frames,
            protocol,
            effect=effect,
            rule=rule,
        )

    @property
    def accepted(self) -> bool:
        """Whether the law is kept."""
        return self.verdict is Verdict.ACCEPTED

    @property
    def precision(self) -> float:
        """P(change | ran)."""
        return self.counts.precision.estimate

    @property
    def recall(self) -> float:
        """P(ran | change)."""
        return self.counts.recall.estimate

    @property
    def f_measure(self) -> float:
        """sqrt(precision * recall)."""
        return self.counts.f_measure.estimate

    @property
    def applicability(self) -> float:
        """P(context held)."""
        return self.counts.applicability.estimate

    def intervals(self) -> dict[str, Interval]:
        """The four figures with the intervals of the rule that judged them, by name."""
        return self.rule.figures(self.counts)

    @property
    def f_interval(self) -> Interval:
        """F with the interval that judged it."""
        return self.intervals()["f_measure"]

    def as_json(self) -> dict[str, Any]:
        """The figures as plain data (without the law's id, which keys them)."""
        data: dict[str, Any] = {
            "verdict": self.verdict.value,
            "accepted": self.accepted,
            "decided": self.decided,
            "marginal": self.marginal,
            "protocol": self.protocol,
            "frames": self.frames,
            "intervals": self.rule.as_json(),
        }
        for name, interval in self.intervals().items():
            data[name] = interval.estimate
            data[f"{name}_interval"] = interval.as_list()
        data["counts"] = {
            "decisions": self.counts.decisions,
            "in_context": self.counts.in_context,
            "runs": self.counts.runs,
            "lost": self.counts.lost,
            "hits": self.counts.hits,
            "changes": self.counts.changes,
        }
        data["refined"] = None if self.refined is None else self.refined.as_json()
        data["first"] = None if self.first is None else self.first.as_json()
        data["effect"] = None if self.effect is None else self.effect.as_json()
        return data


def from_json(law: str, data: Mapping[str, Any]) -> LawEvaluation:
    """A law's figures as :meth:`LawEvaluation.as_json` wrote them (KeyError, TypeError or
    ValueError when malformed; :class:`spec.fields.BadField`, naming the field, for its
    counts, built with the config's vocabulary: :func:`spec.fields.build`)."""
    refined = data["refined"]
    first = data["first"]
    effect = data.get("effect")
    counts = build(Counts, data["counts"], "counts.")
    head = build_known(VerdictHead, data)
    written = data.get("intervals")
    rule = FIXED_95 if written is None else _rule(build(RuleHead, written, "intervals."))
    result = LawEvaluation(
        law=law,
        verdict=Verdict(head.verdict),
        counts=counts,
        decided=head.decided,
        marginal=head.marginal,
        frames=head.frames,
        protocol=head.protocol,
        refined=None if refined is None else ControlLaw.from_json(refined),
        first=None if first is None else from_json(law, first),
        effect=None if effect is None else Effect.from_json(effect),
        rule=rule,
    )
    if result.accepted != head.accepted:
        raise BadField("accepted", f"{head.accepted} disagrees with {result.verdict.value}")
    return result


@dataclass(frozen=True)
class VerdictHead:
    """The plain fields of a law's figures in ``evaluation.json``, in the config's
    vocabulary (:mod:`spec.fields`): the verdict, whether it was decided, marginal and
    accepted, the frames it took and the protocol that judged it."""

    verdict: Annotated[str, OneOf(tuple(v.value for v in Verdict))]
    decided: bool
    marginal: bool
    accepted: bool
    frames: NonNegativeInt
    protocol: Annotated[str, OneOf(PROTOCOLS)]

    def __post_init__(self) -> None:
        check_fields(self)


@dataclass(frozen=True)
class RuleHead:
    """The ``intervals`` of a law's figures in ``evaluation.json``: their kind and the
    error they allow (:class:`learner.intervals.IntervalRule`)."""

    kind: Annotated[str, OneOf(INTERVALS)]
    alpha: ErrorRate

    def __post_init__(self) -> None:
        check_fields(self)


def _rule(head: RuleHead) -> IntervalRule:
    return IntervalRule(head.kind, head.alpha)


def _atoms(law: ControlLaw) -> str:
    return " and ".join(atom_text(a) for a in law.context) or "anywhere"


def evaluation_line(result: LawEvaluation) -> str:
    """One line for a terminal: the verdict, its figures with intervals, and the counts."""
    c = result.counts
    f = result.f_interval
    verdict = result.verdict.value
    if result.marginal:
        verdict += " (marginal: judged at the cap by the point estimate)"
    if result.refined is not None:
        verdict += f" (as refined by its run: when {_atoms(result.refined)})"
    return (
        f"{result.law}: {verdict}; F {f.estimate:.2f} [{f.low:.2f}, {f.high:.2f}] "
        f"(precision {result.precision:.2f}, recall {result.recall:.2f}), applicability "
        f"{result.applicability:.2f}; {c.runs} runs ({c.hits} changed, {c.lost} lost) "
        f"in {c.decisions} decisions, {result.frames} frames"
    )
