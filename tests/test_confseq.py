"""Confidence sequences: the beta mixture's interval for a proportion, and F's."""

from __future__ import annotations

import math

import numpy as np
import pytest

from learner.confseq import (
    f_measure,
    f_sequence,
    log_mixture,
    log_one_sided,
    lower,
    proportion,
    sequence,
    upper,
)
from learner.evidence import wilson


@pytest.mark.parametrize("trials", [1, 5, 30, 200])
def test_all_successes_give_the_closed_form_end(trials):
    # uniform prior, s = t: M_t(p) = 1 / ((t + 1) p^t), so the end is (alpha / (t + 1))^(1/t)
    for alpha in (0.05, 0.01):
        low = proportion(trials, trials, alpha).low
        assert low == pytest.approx((alpha / (trials + 1)) ** (1 / trials), abs=1e-12)
        assert proportion(0, trials, alpha).high == pytest.approx(1 - low, abs=1e-12)


def test_the_ends_are_where_the_mixture_reaches_one_over_alpha():
    for successes, trials in ((7, 10), (64, 100), (251, 300)):
        interval = proportion(successes, trials, 0.05)
        for end in (interval.low, interval.high):
            assert log_mixture(end, successes, trials) == pytest.approx(math.log(20), abs=1e-6)


def test_the_sequence_is_wider_than_the_fixed_sample_interval_and_narrows_with_trials():
    for successes, trials in ((27, 30), (85, 100), (850, 1000)):
        sequence, fixed = proportion(successes, trials), wilson(successes, trials)
        assert sequence.low < fixed.low <= fixed.high < sequence.high
    widths = [proportion(8 * n // 10, n).high - proportion(8 * n // 10, n).low for n in (50, 500)]
    assert widths[1] < widths[0] / 2.5
    # fewer independent trials, a wider interval
    assert proportion(80, 100, inflation=3.0).low < proportion(80, 100).low


def test_a_true_proportion_stays_inside_at_every_look_in_all_but_alpha_of_sequences():
    # 400 sequences of 400 independent trials at p = 0.8, looked at every 10: the true p
    # leaves the sequence in at most alpha of them (Ville's inequality), where Wilson's
    # interval, looked at as often, loses it several times as often
    rng = np.random.default_rng(5)
    lost_sequence = lost_fixed = 0
    for _ in range(400):
        successes = np.cumsum(rng.random(400) < 0.8)
        looks = range(10, 401, 10)
        lost_sequence += any(
            not proportion(int(successes[n - 1]), n).low
            <= 0.8
            <= proportion(int(successes[n - 1]), n).high
            for n in looks
        )
        lost_fixed += any(
            not wilson(int(successes[n - 1]), n).low <= 0.8 <= wilson(int(successes[n - 1]), n).high
            for n in looks
        )
    assert lost_sequence / 400 <= 0.05
    assert lost_fixed / 400 > 3 * 0.05


def test_f_lies_between_the_products_of_its_ends():
    f = f_measure(hits=40, runs=50, changes=45)
    precision, recall = proportion(40, 50, 0.025), proportion(40, 45, 0.025)
    assert f.estimate == pytest.approx(math.sqrt(0.8 * 40 / 45))
    assert f.low == pytest.approx(math.sqrt(precision.low * recall.low))
    assert f.high == pytest.approx(math.sqrt(precision.high * recall.high))
    with pytest.raises(ValueError, match="hits <= runs"):
        f_measure(hits=5, runs=4, changes=9)


# the one-sided mixtures (learner.confseq.lower, upper, sequence, f_sequence)


@pytest.mark.parametrize("trials", [1, 5, 30, 200])
def test_the_one_sided_mixture_at_all_successes_gives_its_closed_form(trials):
    # K_t(p) = (1 - p^(t+1)) / ((1 - p)(t + 1) p^t) at s = t: it is 1/alpha at the end
    for alpha in (0.05, 0.0125):
        p = lower(trials, trials, alpha)
        closed = (1 - p ** (trials + 1)) / ((1 - p) * (trials + 1) * p**trials)
        assert closed == pytest.approx(1 / alpha, rel=1e-9)
        assert upper(0, trials, alpha) == pytest.approx(1 - p, abs=1e-12)


def test_the_one_sided_mixture_is_its_integral_and_falls_with_p():
    from scipy.integrate import quad

    for successes, trials in ((7, 10), (64, 100), (103, 127)):
        failures = trials - successes
        for p in (0.3, 0.6, 0.75):
            integral, _ = quad(lambda q, s=successes, f=failures: q**s * (1 - q) ** f, p, 1)
            direct = math.log(integral) - math.log1p(-p)
            direct -= successes * math.log(p) + failures * math.log1p(-p)
            assert log_one_sided(p, successes, trials) == pytest.approx(direct, abs=1e-6)
        values = [log_one_sided(p, successes, trials) for p in np.linspace(0.01, 0.99, 99)]
        assert all(np.diff(values) < 0)
        low = lower(successes, trials, 0.05)
        assert log_one_sided(low, successes, trials) == pytest.approx(math.log(20), abs=1e-6)


# confseq 0.0.11 (S. R. Howard's library for Howard et al. 2021), its beta-binomial
# mixture tuned to t_opt = 200, bernoulli_confidence_interval(s, t, 0.05, 200):
# computed once with that library (it needs Boost to build, so it is not a dependency)
HOWARD_200 = {
    (27, 30): (0.6047, 0.9954),
    (103, 127): (0.6924, 0.9023),
    (80, 91): (0.7498, 0.9599),
    (170, 200): (0.7643, 0.9169),
}


def test_the_sequence_is_as_tight_as_the_maintained_librarys_tuned_one():
    # no tuning here, yet within 0.06 of a mixture tuned to its sample size, and within
    # 0.015 at the sizes evaluation decides at (90 to 200 runs)
    for (successes, trials), (low, high) in HOWARD_200.items():
        ours = sequence(successes, trials, 0.05)
        near = 0.015 if trials >= 90 else 0.06
        assert abs(ours.low - low) <= near
        assert abs(ours.high - high) <= near


def test_one_sided_sequences_keep_the_truth_at_every_look_and_beat_the_beta_mixture():
    rng = np.random.default_rng(11)
    lost = 0
    for _ in range(400):
        successes = np.cumsum(rng.random(400) < 0.8)
        lost += any(
            not sequence(int(successes[n - 1]), n).low
            <= 0.8
            <= sequence(int(successes[n - 1]), n).high
            for n in range(10, 401, 10)
        )
    assert lost / 400 <= 0.05
    for successes, trials in ((30, 30), (60, 60), (80, 91)):
        assert sequence(successes, trials).low > proportion(successes, trials).low


def test_f_sequence_lies_between_its_proportions_ends():
    f = f_sequence(hits=103, runs=127, changes=106, alpha=0.05)
    precision, recall = sequence(103, 127, 0.025), sequence(103, 106, 0.025)
    assert f.low == pytest.approx(math.sqrt(precision.low * recall.low))
    assert f.high == pytest.approx(math.sqrt(precision.high * recall.high))
    assert f.low < f.estimate < f.high
    with pytest.raises(ValueError, match="hits <= runs"):
        f_sequence(hits=5, runs=4, changes=9)
    with pytest.raises(ValueError, match="0 < alpha < 1"):
        lower(3, 4, alpha=1.5)
