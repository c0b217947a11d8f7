"""Confidence sequences: the beta mixture's interval for a proportion, and F's."""

from __future__ import annotations

import math

import numpy as np
import pytest

from learner.confseq import f_measure, log_mixture, proportion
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
