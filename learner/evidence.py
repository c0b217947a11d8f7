"""How sure a law's figures are: intervals, and when running it has said enough.

A law is judged by running it (paper, "Evaluation"). Each decision of its
evaluation episode whose change could be measured falls in one of four
cells: the law ran and its change happened (``hits``), it ran and the change
did not happen or its feature was lost (``runs - hits``), the change
happened without the law (``changes - hits``), or neither. From these:
precision = hits / runs, recall = hits / changes, F = sqrt(precision *
recall), and applicability = in-context decisions / decisions.

Intervals are 95 % (``z`` = 1.96). Proportions get Wilson's score interval,
which keeps inside [0, 1] and means something at 0 of n and n of n. F gets
the delta method on log F over the multinomial of the cells:
Var(log F) = a (1/a - 1/(2R) - 1/(2C))^2 + b / (4 R^2) + c / (4 C^2) with
a hits, b = runs - hits, c = changes - hits, R = a + b, C = a + c (the
decisions in which neither happened drop out). When a cell is empty the
variance would be zero or infinite, so half a count is added to each of
a, b, c (Haldane and Anscombe's correction) for the interval only.

:func:`judge` is the sequential stopping rule: a law is decided once it has
been run ``min_runs`` times and the interval of its F lies wholly above or
below the bar (with applicability's interval likewise clear of its own bar),
or once applicability's interval lies wholly below its bar (the robot can
hardly ever bring the law's context about, whatever the law's F). At the
cap a law run ``min_runs`` times is judged by its point estimates and marked
*marginal* (or, where the caller allows no judging by point estimates,
``by_estimate=False``, discarded and marked marginal); one run fewer times is
*undecided*.

>>> wilson(0, 10).high < 0.31 and wilson(10, 10).low > 0.69
True
>>> f = f_interval(hits=30, runs=30, changes=30)
>>> round(f.estimate, 3), f.low > 0.9
(1.0, True)
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass

from spec.fields import NonNegativeInt, check_fields

__all__ = [
    "Counts",
    "Interval",
    "Judgement",
    "Verdict",
    "f_interval",
    "judge",
    "wilson",
]

Z95 = 1.959963984540054
"""The two-sided 95 % point of the standard normal."""


class Verdict(enum.Enum):
    """What running a law decided."""

    ACCEPTED = "accepted"
    DISCARDED = "discarded"
    UNDECIDED = "undecided"


@dataclass(frozen=True)
class Interval:
    """A point estimate and its interval, ``low <= estimate <= high``."""

    estimate: float
    low: float
    high: float

    def __post_init__(self) -> None:
        if not (self.low <= self.estimate <= self.high):
            raise ValueError(
                f"interval: expected low <= estimate <= high, got "
                f"{self.low}, {self.estimate}, {self.high}"
            )

    def above(self, bar: float) -> bool:
        """Whether the whole interval lies at or above ``bar``."""
        return self.low >= bar

    def below(self, bar: float) -> bool:
        """Whether the whole interval lies below ``bar``."""
        return self.high < bar

    def as_list(self) -> list[float]:
        """``[low, high]``, as written to JSON."""
        return [self.low, self.high]


def wilson(successes: int, trials: int, z: float = Z95) -> Interval:
    """Wilson's score interval for ``successes`` of ``trials`` (0 trials: [0, 1])."""
    if not 0 <= successes <= trials:
        raise ValueError(f"wilson: expected 0 <= successes <= trials, got {successes}/{trials}")
    if trials == 0:
        return Interval(0.0, 0.0, 1.0)
    p = successes / trials
    z2 = z * z
    centre = (p + z2 / (2 * trials)) / (1 + z2 / trials)
    half = z / (1 + z2 / trials) * math.sqrt(p * (1 - p) / trials + z2 / (4 * trials * trials))
    return Interval(p, max(0.0, min(p, centre - half)), min(1.0, max(p, centre + half)))


def f_interval(hits: int, runs: int, changes: int, z: float = Z95) -> Interval:
    """F = sqrt(precision * recall) with its delta-method interval (module docstring)."""
    if not (0 <= hits <= runs and hits <= changes):
        raise ValueError(
            f"f_interval: expected hits <= runs and hits <= changes, got {hits}, {runs}, {changes}"
        )
    estimate = hits / math.sqrt(runs * changes) if hits else 0.0
    a, b, c = float(hits), float(runs - hits), float(changes - hits)
    if min(a, b, c) == 0:
        a, b, c = a + 0.5, b + 0.5, c + 0.5
    r, s = a + b, a + c
    variance = a * (1 / a - 1 / (2 * r) - 1 / (2 * s)) ** 2 + b / (4 * r * r) + c / (4 * s * s)
    centre = math.log(a / math.sqrt(r * s))
    spread = z * math.sqrt(variance)
    low = min(estimate, math.exp(centre - spread))
    high = max(estimate, min(1.0, math.exp(centre + spread)))
    return Interval(estimate, max(0.0, low), high)


@dataclass(frozen=True)
class Counts:
    """The decisions of a law's evaluation, counted.

    ``decisions``: decisions whose step gives an example; ``in_context``: of
    those, the ones where the law's context held and its command was sent;
    ``runs``: of those, the ones whose property was perceived at the step's
    start (its change could be measured, or was lost); ``lost``: runs whose
    property stopped being perceived during the step (a miss); ``hits``:
    runs whose change happened; ``changes``: decisions whose change happened,
    run or not.
    """

    decisions: NonNegativeInt
    in_context: NonNegativeInt
    runs: NonNegativeInt
    lost: NonNegativeInt
    hits: NonNegativeInt
    changes: NonNegativeInt

    def __post_init__(self) -> None:
        check_fields(self)
        if not (
            0 <= self.hits <= self.runs <= self.in_context <= self.decisions
            and self.lost <= self.runs - self.hits
            and self.hits <= self.changes
        ):
            raise ValueError(f"counts: inconsistent {self}")

    @property
    def precision(self) -> Interval:
        """P(change | ran)."""
        return wilson(self.hits, self.runs)

    @property
    def recall(self) -> Interval:
        """P(ran | change)."""
        return wilson(self.hits, self.changes)

    @property
    def f_measure(self) -> Interval:
        """sqrt(precision * recall)."""
        return f_interval(self.hits, self.runs, self.changes)

    @property
    def applicability(self) -> Interval:
        """P(context held) over the decisions."""
        return wilson(self.in_context, self.decisions)


@dataclass(frozen=True)
class Judgement:
    """A verdict, whether it was reached before the cap (``decided``), and whether its
    intervals straddle a bar (``marginal``: judged by the point estimates at the cap)."""

    verdict: Verdict
    decided: bool
    marginal: bool


def judge(
    counts: Counts,
    min_f_measure: float,
    min_applicability: float,
    min_runs: int,
    at_cap: bool,
    f: Interval | None = None,
    applicability: Interval | None = None,
    by_estimate: bool = True,
) -> Judgement | None:
    """The sequential stopping rule (module docstring): a judgement, or None to go on.

    ``f``, ``applicability``: the intervals to judge by, where not the counts' own
    (Wilson's and the delta method's): confidence sequences, say
    (:mod:`learner.confseq`). ``by_estimate``: whether the cap judges by the point
    estimates (else a law the intervals did not decide is discarded there)."""
    f = counts.f_measure if f is None else f
    applicability = counts.applicability if applicability is None else applicability
    if counts.decisions >= min_runs and applicability.below(min_applicability):
        return Judgement(Verdict.DISCARDED, decided=True, marginal=False)
    if counts.runs >= min_runs:
        if f.below(min_f_measure):
            return Judgement(Verdict.DISCARDED, decided=True, marginal=False)
        if f.above(min_f_measure) and applicability.above(min_applicability):
            return Judgement(Verdict.ACCEPTED, decided=True, marginal=False)
    if not at_cap:
        return None
    if counts.runs < min_runs:
        return Judgement(Verdict.UNDECIDED, decided=False, marginal=False)
    passed = f.estimate >= min_f_measure and applicability.estimate >= min_applicability
    passed = passed and by_estimate
    verdict = Verdict.ACCEPTED if passed else Verdict.DISCARDED
    return Judgement(verdict, decided=False, marginal=True)
