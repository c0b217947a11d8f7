"""Which intervals a law's figures get, and so which rule judges it.

A law's evaluation counts its runs (:class:`learner.evidence.Counts`); an
:class:`IntervalRule` says how sure those counts are:

- ``"anytime"``: confidence sequences (:mod:`learner.confseq`: the one-sided
  mixtures, ``sequence`` for precision, recall and applicability and
  ``f_sequence`` for F), which hold at every look at once. Evaluation looks at
  the evidence every few decisions and stops at the first look that decides,
  so this is the rule whose error is what it says, for runs independent
  given the past: F is outside its sequence at some look with chance at
  most ``alpha``, and a law whose true F is below the bar is accepted on its
  sequence with chance at most ``alpha / 2`` (the lower side's share),
  however often it is looked at. Evaluation's runs come in streaks;
  ``benchmarks/bench_verdicts.py`` measures the coverage under them.
- ``"fixed"``: Wilson's score interval and the delta method's for F
  (:class:`~learner.evidence.Counts`' own), each at 1 - ``alpha``; they hold
  at one sample size fixed in advance, and looking at them often accepts such
  a law more often than they say (``benchmarks/bench_verdicts.py``).

``alpha`` is one evaluation's. A law that is discarded and refined is judged
twice, and evaluation splits its budget of false acceptance between the two
looks (``agent.specs.EvaluateSpec.rule``).

>>> from learner.evidence import Counts
>>> counts = Counts(decisions=200, in_context=60, runs=60, lost=0, hits=60, changes=60)
>>> round(IntervalRule("fixed", 0.05).figures(counts)["f_measure"].low, 3)
0.976
>>> round(IntervalRule("anytime", 0.025).figures(counts)["f_measure"].low, 3)
0.89
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from statistics import NormalDist

from learner import confseq
from learner.evidence import Z95, Counts, Interval, Judgement, f_interval, judge, wilson

__all__ = ["FIXED_95", "INTERVALS", "IntervalRule"]

INTERVALS = ("anytime", "fixed")
"""The kinds of interval a law may be judged by (module docstring)."""


@dataclass(frozen=True)
class IntervalRule:
    """The kind of interval (``"anytime"`` or ``"fixed"``) and the error it allows."""

    kind: str = "anytime"
    alpha: float = 0.05

    def __post_init__(self) -> None:
        if self.kind not in INTERVALS:
            raise ValueError(f"interval rule: expected one of {INTERVALS}, got {self.kind!r}")
        if not 0 < self.alpha < 1:
            raise ValueError(f"interval rule: expected 0 < alpha < 1, got {self.alpha}")

    def figures(self, counts: Counts, judged_only: bool = False) -> dict[str, Interval]:
        """Precision, recall, F and applicability with this rule's intervals, by name
        (``judged_only``: F and applicability alone, the two a verdict reads)."""
        c = counts
        if self.kind == "fixed":
            # at 0.05 the counts' own z, to the last bit (inv_cdf differs in it)
            z = Z95 if math.isclose(self.alpha, 0.05) else NormalDist().inv_cdf(1 - self.alpha / 2)
            return {
                "precision": wilson(c.hits, c.runs, z),
                "recall": wilson(c.hits, c.changes, z),
                "f_measure": f_interval(c.hits, c.runs, c.changes, z),
                "applicability": wilson(c.in_context, c.decisions, z),
            }
        judged = {
            "f_measure": confseq.f_sequence(c.hits, c.runs, c.changes, self.alpha),
            "applicability": confseq.sequence(c.in_context, c.decisions, self.alpha),
        }
        if judged_only:
            return judged
        return {
            "precision": confseq.sequence(c.hits, c.runs, self.alpha),
            "recall": confseq.sequence(c.hits, c.changes, self.alpha),
            **judged,
        }

    def judge(
        self,
        counts: Counts,
        min_f_measure: float,
        min_applicability: float,
        min_runs: int,
        at_cap: bool,
        by_estimate: bool = True,
    ) -> Judgement | None:
        """:func:`learner.evidence.judge` on this rule's intervals of F and applicability
        (``by_estimate``: as there)."""
        found = self.figures(counts, judged_only=True)
        return judge(
            counts,
            min_f_measure,
            min_applicability,
            min_runs,
            at_cap,
            f=found["f_measure"],
            applicability=found["applicability"],
            by_estimate=by_estimate,
        )

    def as_json(self) -> dict[str, object]:
        """The rule as plain data."""
        return {"kind": self.kind, "alpha": self.alpha}


FIXED_95 = IntervalRule("fixed", 0.05)
"""The fixed-sample 95 % intervals: evaluation's rule before confidence sequences."""
