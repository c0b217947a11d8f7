"""Confidence sequences: intervals that hold at every look, however often one looks.

:func:`learner.evidence.judge`'s intervals (Wilson's score interval, the delta
method's for F) hold at one sample size fixed in advance. Evaluation looks at
them every few decisions and stops the first time one clears its bar, so the
chance that some look errs is larger than 5 % (how much larger, with runs as
correlated as evaluation's: ``benchmarks/bench_verdicts.py``). A confidence
sequence holds at all sample sizes at once: the chance that the true value
is outside it at any look is at most ``alpha``.

For a proportion, the beta mixture of likelihood ratios (H. Robbins,
"Statistical methods related to the law of the iterated logarithm", Ann.
Math. Statist. 41, 1970; S. R. Howard et al., "Time-uniform, nonparametric,
nonasymptotic confidence sequences", Ann. Statist. 49, 2021, section 3): after
``s`` successes in ``t`` trials,

    M_t(p) = B(a + s, b + t - s) / (B(a, b) p^s (1 - p)^(t - s))

is, for trials whose success chance is ``p`` given the past, a nonnegative
martingale with M_0 = 1; by Ville's inequality P(M_t(p) >= 1/alpha for some
t) <= alpha. The sequence is {p : M_t(p) < 1/alpha}. log M_t is convex in p
with its least value at s / t, so the set is an interval, and its ends are
found by bisection on either side. With the uniform prior (a = b = 1) and
``s = t`` it has a closed form, p > (alpha / (t + 1))^(1/t):

>>> round(proportion(30, 30, 0.05).low, 4), round((0.05 / 31) ** (1 / 30), 4)
(0.8071, 0.8071)

``inflation`` counts the trials as fewer independent ones (``s / inflation``
of ``t / inflation``), as the learner's ``overlap`` does for overlapping
steps: runs that come in streaks carry less information each.

F = sqrt(precision * recall): with precision's sequence and recall's each at
``alpha / 2``, both hold at every look with chance at least 1 - alpha (a
union bound), and F, which grows with each, lies between the products of
their ends (:func:`f_measure`).
"""

from __future__ import annotations

import math

from learner.evidence import Interval

__all__ = ["f_between", "f_measure", "log_mixture", "proportion"]

_STEPS = 60
"""Bisection steps: the ends to 2^-60 of the unit interval."""


def log_mixture(p: float, successes: float, trials: float, a: float = 1.0, b: float = 1.0) -> float:
    """log M_t(p), the beta(a, b) mixture's likelihood ratio against ``p`` (module
    docstring); +inf where ``p`` is impossible (0 with a success, 1 with a failure)."""
    failures = trials - successes
    if (p <= 0.0 and successes > 0) or (p >= 1.0 and failures > 0):
        return math.inf
    mixed = _log_beta(a + successes, b + failures) - _log_beta(a, b)
    own = (successes * math.log(p) if successes else 0.0) + (
        failures * math.log1p(-p) if failures else 0.0
    )
    return mixed - own


def proportion(
    successes: int,
    trials: int,
    alpha: float = 0.05,
    inflation: float = 1.0,
    a: float = 1.0,
    b: float = 1.0,
) -> Interval:
    """The confidence sequence for a proportion after ``successes`` of ``trials``: the
    point estimate and the interval {p : M_t(p) < 1/alpha} (0 trials: [0, 1])."""
    if not 0 <= successes <= trials:
        raise ValueError(f"proportion: expected 0 <= successes <= trials, got {successes}/{trials}")
    if not 0 < alpha < 1 or inflation < 1:
        raise ValueError(
            f"proportion: expected 0 < alpha < 1, inflation >= 1, got {alpha}, {inflation}"
        )
    if trials == 0:
        return Interval(0.0, 0.0, 1.0)
    estimate = successes / trials
    s, t = successes / inflation, trials / inflation
    bar = math.log(1.0 / alpha)

    def outside(p: float) -> bool:
        return log_mixture(p, s, t, a, b) >= bar

    low = 0.0 if not outside(0.0) else _edge(outside, inside=estimate, out=0.0)
    high = 1.0 if not outside(1.0) else _edge(outside, inside=estimate, out=1.0)
    return Interval(estimate, min(low, estimate), max(high, estimate))


def f_measure(
    hits: int, runs: int, changes: int, alpha: float = 0.05, inflation: float = 1.0
) -> Interval:
    """F = sqrt(precision * recall) with the sequence that holds whenever precision's
    (hits of runs) and recall's (hits of changes), each at ``alpha / 2``, both do."""
    if not (0 <= hits <= runs and hits <= changes):
        raise ValueError(
            f"f_measure: expected hits <= runs and hits <= changes, got {hits}, {runs}, {changes}"
        )
    precision = proportion(hits, runs, alpha / 2, inflation)
    recall = proportion(hits, changes, alpha / 2, inflation)
    return f_between(precision, recall)


def f_between(precision: Interval, recall: Interval) -> Interval:
    """F = sqrt(precision * recall) between the products of the two intervals' ends."""
    estimate = math.sqrt(precision.estimate * recall.estimate)
    low = math.sqrt(precision.low * recall.low)
    high = math.sqrt(precision.high * recall.high)
    return Interval(estimate, min(low, estimate), max(high, estimate))


def _edge(outside, inside: float, out: float) -> float:
    """The point between ``inside`` (in the set) and ``out`` (not) where the set ends,
    by bisection; the end returned is in the set, or ``inside`` itself."""
    for _ in range(_STEPS):
        middle = (inside + out) / 2
        if outside(middle):
            out = middle
        else:
            inside = middle
    return inside


def _log_beta(x: float, y: float) -> float:
    return math.lgamma(x) + math.lgamma(y) - math.lgamma(x + y)
