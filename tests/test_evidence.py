"""Intervals against known values, and the sequential stopping rule on synthetic runs."""

from __future__ import annotations

import math

import numpy as np
import pytest

from learner.evidence import Counts, Verdict, f_interval, judge, wilson
from learner.intervals import IntervalRule


@pytest.mark.parametrize(
    ("k", "n", "low", "high"),
    [
        # Wilson's score interval, 95 %, as tabulated (Newcombe 1998, Table I)
        (81, 263, 0.2553, 0.3662),
        (15, 148, 0.0624, 0.1605),
        (0, 20, 0.0, 0.1611),
        (1, 29, 0.0061, 0.1718),
    ],
)
def test_wilson_matches_published_values(k, n, low, high):
    interval = wilson(k, n)
    assert interval.low == pytest.approx(low, abs=1e-4)
    assert interval.high == pytest.approx(high, abs=1e-4)
    assert interval.estimate == pytest.approx(k / n)


def test_wilson_of_nothing_is_everything():
    assert wilson(0, 0).as_list() == [0.0, 1.0]
    with pytest.raises(ValueError, match="successes <= trials"):
        wilson(3, 2)


def _draw(rng, p_hit, p_run_miss, p_change_only, n):
    """Multinomial decisions: ran and changed, ran and not, changed without the law, neither."""
    a, b, c, _ = rng.multinomial(
        n, [p_hit, p_run_miss, p_change_only, 1 - p_hit - p_run_miss - p_change_only]
    )
    return int(a), int(a + b), int(a + c)


@pytest.mark.parametrize(
    ("cells", "n"),
    [((0.2, 0.05, 0.01, 0.74), 400), ((0.1, 0.04, 0.02, 0.84), 800), ((0.45, 0.1, 0.0, 0.45), 120)],
)
def test_f_interval_covers_the_true_f_about_95_percent_of_the_time(cells, n):
    p_hit, p_miss, p_only, _ = cells
    truth = p_hit / math.sqrt((p_hit + p_miss) * (p_hit + p_only))
    rng = np.random.default_rng(7)
    trials = 2000
    covered = 0
    for _ in range(trials):
        hits, runs, changes = _draw(rng, p_hit, p_miss, p_only, n)
        f = f_interval(hits, runs, changes)
        covered += f.low <= truth <= f.high
    assert 0.92 <= covered / trials <= 0.985


def test_f_interval_point_and_edges():
    f = f_interval(hits=40, runs=50, changes=45)
    assert f.estimate == pytest.approx(40 / math.sqrt(50 * 45))
    assert 0.0 <= f.low < f.estimate < f.high <= 1.0
    none = f_interval(0, 30, 0)
    assert none.estimate == 0.0
    assert none.high < 0.8
    assert f_interval(0, 0, 0).as_list()[0] == 0.0


def _sequence(rng, p_works, decisions, p_context=0.5):
    """Counts after each decision of a law run whenever its context holds."""
    hits = runs = in_context = 0
    for d in range(1, decisions + 1):
        if rng.uniform() < p_context:
            in_context += 1
            runs += 1
            hits += rng.uniform() < p_works
        yield Counts(d, in_context, runs, 0, hits, hits)


def _stop(p_works, rng, cap=2000, min_runs=30):
    for counts in _sequence(rng, p_works, cap):
        judgement = judge(counts, 0.8, 0.05, min_runs, at_cap=counts.decisions == cap)
        if judgement is not None:
            return counts, judgement
    raise AssertionError("the cap must give a judgement")


def test_a_clearly_good_law_stops_early_accepted():
    counts, judgement = _stop(1.0, np.random.default_rng(0))
    assert judgement.verdict is Verdict.ACCEPTED
    assert judgement.decided
    assert counts.runs == 30  # as soon as it may: the interval is clear of 0.8 at once


def test_a_clearly_bad_law_stops_early_discarded():
    counts, judgement = _stop(0.3, np.random.default_rng(1))
    assert judgement.verdict is Verdict.DISCARDED
    assert judgement.decided
    assert 30 <= counts.runs <= 40


def test_a_coin_flip_law_at_the_bar_reaches_the_cap():
    # precision 0.64 and recall 1: F = 0.8, right at the bar
    for seed in range(3):
        counts, judgement = _stop(0.64, np.random.default_rng(seed), cap=300)
        assert counts.decisions == 300 or judgement.verdict is Verdict.DISCARDED
        if counts.decisions == 300:
            assert judgement.marginal
            assert not judgement.decided


def test_a_law_run_too_few_times_is_undecided_at_the_cap():
    rng = np.random.default_rng(2)
    last = None
    for counts in _sequence(rng, 0.5, 400, p_context=0.06):
        last = judge(counts, 0.8, 0.05, 30, at_cap=counts.decisions == 400)
        if last is not None:
            break
    assert last is not None
    assert counts.runs < 30
    assert last.verdict is Verdict.UNDECIDED
    assert not last.marginal


def test_a_law_whose_context_never_holds_is_discarded_on_applicability():
    judgement = judge(Counts(100, 0, 0, 0, 0, 0), 0.8, 0.05, 30, at_cap=False)
    assert judgement is not None
    assert judgement.verdict is Verdict.DISCARDED
    assert judge(Counts(20, 0, 0, 0, 0, 0), 0.8, 0.05, 30, at_cap=False) is None


def test_counts_must_hold_together():
    with pytest.raises(ValueError, match="inconsistent"):
        Counts(decisions=5, in_context=6, runs=1, lost=0, hits=0, changes=0)


def test_a_refined_law_the_intervals_did_not_decide_is_discarded_at_the_cap():
    # F 0.82, its interval straddling 0.8: judged by its point estimate at a first look, discarded
    # (and marked marginal) where the cap may not judge by point estimates
    counts = Counts(300, 100, 100, 0, 70, 72)
    first = judge(counts, 0.8, 0.05, 30, at_cap=True)
    second = judge(counts, 0.8, 0.05, 30, at_cap=True, by_estimate=False)
    assert first.verdict is Verdict.ACCEPTED
    assert first.marginal
    assert second.verdict is Verdict.DISCARDED
    assert second.marginal
    assert not second.decided


def test_the_fixed_rule_is_the_counts_own_and_the_anytime_rule_is_wider():
    counts = Counts(300, 120, 120, 0, 110, 115)
    fixed = IntervalRule("fixed", 0.05).figures(counts)
    anytime = IntervalRule("anytime", 0.05).figures(counts)
    assert fixed["f_measure"] == counts.f_measure
    assert fixed["applicability"] == counts.applicability
    for name in ("precision", "recall", "f_measure", "applicability"):
        assert anytime[name].low < fixed[name].low
        assert anytime[name].estimate == fixed[name].estimate
    # a perfect law: accepted by the anytime rule at 28 runs, not before
    for runs, accepted in ((27, False), (28, True)):
        perfect = Counts(runs, runs, runs, 0, runs, runs)
        judgement = IntervalRule("anytime", 0.05).judge(perfect, 0.8, 0.05, 0, at_cap=False)
        assert (judgement is not None and judgement.verdict is Verdict.ACCEPTED) is accepted
    with pytest.raises(ValueError, match="one of"):
        IntervalRule("peeking", 0.05)


def test_evaluation_splits_its_false_acceptance_between_the_looks():
    from agent.specs import EvaluateSpec

    # one round of refinement: two looks at 0.025 of false acceptance each, so the
    # sequences hold at 0.05; none: 0.05 two-sided, its lower side 0.025; two rounds
    # three looks at 1/60 each
    assert EvaluateSpec().rule == IntervalRule("anytime", 0.05)
    assert EvaluateSpec(refine_rounds=0).rule == IntervalRule("anytime", 0.05)
    assert EvaluateSpec(refine_rounds=2).rule.alpha == pytest.approx(2 * 0.05 / 3)
    assert EvaluateSpec(intervals="fixed", refine_rounds=2).rule == IntervalRule("fixed", 0.05)
