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

**One side at a time** (:func:`sequence`, :func:`f_sequence`: what evaluation
judges by). The beta mixture spends its prior on alternatives on both sides
of ``p``; a bound below ``p`` needs only those above it. For the lower end,
the mixture of the likelihood ratios of the alternatives ``q`` in [p, 1],
uniformly (Robbins 1970's one-sided mixture; Howard et al. 2021, section
3.2),

    K_t(p) = integral over [p, 1] of q^s (1 - q)^(t - s) dq / ((1 - p) p^s (1 - p)^(t - s)),

is again a nonnegative martingale with K_0 = 1 for trials of chance ``p``, so
P(K_t(p) >= 1/alpha for some t) <= alpha. The lower end is the least ``p``
with K_t(p) < 1/alpha; the upper end is the lower end of the failures' share,
from one. :func:`sequence` puts ``alpha / 2`` on each side. At ``s = t`` the
integral has a closed form, K_t(p) = (1 - p^(t+1)) / ((1 - p)(t + 1) p^t):
after 30 successes in 30 trials the lower end at 0.0125 is 0.8152, where the
two-sided beta mixture's at 0.025 is 0.7887 (and Wilson's fixed-sample 95 %
interval's 0.8865, which holds at one look only).

>>> round(lower(30, 30, 0.0125), 4), round(proportion(30, 30, 0.025).low, 4)
(0.8152, 0.7887)
"""

from __future__ import annotations

import functools
import math

from learner.evidence import Interval

__all__ = [
    "f_between",
    "f_measure",
    "f_sequence",
    "log_mixture",
    "log_one_sided",
    "lower",
    "proportion",
    "sequence",
    "upper",
]

_STEPS = 60
"""Bisection steps: the ends to 2^-60 of the unit interval."""
_XTOL = 1e-12
"""The one-sided ends' tolerance (Brent's method)."""
_TINY = 1e-300
"""The least proportion tried for a lower end (below it, 0)."""
_EPS = 2.220446049250313e-16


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


def log_one_sided(p: float, successes: float, trials: float) -> float:
    """log K_t(p), the one-sided mixture's likelihood ratio against ``p`` over the
    alternatives in [p, 1] (module docstring): +inf at p = 0 with a success, -inf
    at p = 1 (no alternative lies above it)."""
    from scipy.special import betainc, betaln  # here: the config imports this module

    failures = trials - successes
    if p <= 0.0:
        return math.inf if successes > 0 else -math.log1p(failures)
    if p >= 1.0:
        return -math.inf
    # integral over [p, 1] of q^s (1 - q)^f dq = B(s + 1, f + 1) I_(1-p)(f + 1, s + 1)
    tail = float(betainc(failures + 1.0, successes + 1.0, 1.0 - p))
    if tail <= 0.0:
        return -math.inf
    own = (successes * math.log(p) if successes else 0.0) + (failures + 1.0) * math.log1p(-p)
    return float(betaln(successes + 1.0, failures + 1.0)) + math.log(tail) - own


def lower(successes: int, trials: int, alpha: float, inflation: float = 1.0) -> float:
    """The one-sided confidence sequence's lower end for a proportion after
    ``successes`` of ``trials``: the least p with K_t(p) < 1/alpha (0 trials: 0).
    ``inflation`` as for :func:`proportion`."""
    _check(successes, trials, alpha, inflation)
    return _lower(successes, trials, alpha, inflation)


@functools.lru_cache(maxsize=1 << 16)
def _lower(successes: int, trials: int, alpha: float, inflation: float) -> float:
    """:func:`lower`, remembered: evaluation asks for the same counts look after look."""
    from scipy.optimize import brentq

    if trials == 0 or successes == 0:
        return 0.0
    s, t = successes / inflation, trials / inflation
    bar = math.log(1.0 / alpha)

    def excess(p: float) -> float:
        return log_one_sided(p, s, t) - bar

    # log K falls with p (its alternatives lie above p), and at the estimate it is at
    # most 0 (no alternative fits better than the estimate itself): one root between
    if excess(_TINY) < 0.0:
        return 0.0
    estimate = successes / trials
    root = brentq(excess, _TINY, estimate, xtol=_XTOL, rtol=4 * _EPS)
    return min(root + 2 * _XTOL, estimate)  # the end inside the set


def upper(successes: int, trials: int, alpha: float, inflation: float = 1.0) -> float:
    """The one-sided confidence sequence's upper end: one less the failures' lower end."""
    return 1.0 - lower(trials - successes, trials, alpha, inflation)


def sequence(successes: int, trials: int, alpha: float = 0.05, inflation: float = 1.0) -> Interval:
    """A proportion's point estimate between the one-sided sequences' ends, each at
    ``alpha / 2``: the true proportion is outside at some look with chance at most
    ``alpha`` (0 trials: [0, 1])."""
    _check(successes, trials, alpha, inflation)
    if trials == 0:
        return Interval(0.0, 0.0, 1.0)
    estimate = successes / trials
    low = lower(successes, trials, alpha / 2, inflation)
    high = upper(successes, trials, alpha / 2, inflation)
    return Interval(estimate, min(low, estimate), max(high, estimate))


def f_sequence(
    hits: int, runs: int, changes: int, alpha: float = 0.05, inflation: float = 1.0
) -> Interval:
    """F = sqrt(precision * recall) between the ends of precision's and recall's
    :func:`sequence`, each at ``alpha / 2``: F is outside at some look with chance at
    most ``alpha``."""
    if not (0 <= hits <= runs and hits <= changes):
        raise ValueError(
            f"f_sequence: expected hits <= runs and hits <= changes, got {hits}, {runs}, {changes}"
        )
    precision = sequence(hits, runs, alpha / 2, inflation)
    return f_between(precision, sequence(hits, changes, alpha / 2, inflation))


def _check(successes: int, trials: int, alpha: float, inflation: float) -> None:
    if not 0 <= successes <= trials:
        raise ValueError(f"confseq: expected 0 <= successes <= trials, got {successes}/{trials}")
    if not 0 < alpha < 1 or inflation < 1:
        raise ValueError(
            f"confseq: expected 0 < alpha < 1, inflation >= 1, got {alpha}, {inflation}"
        )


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
