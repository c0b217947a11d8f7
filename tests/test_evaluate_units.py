"""Measuring a law from its evaluation episode, and the order laws are evaluated in."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from grounding.features import FEATURES
from learner.conjunction import Atom
from learner.deltas import Examples
from learner.laws import ControlLaw
from learner.specs import LearnSpec
from playpen.config import Config
from playpen.stages.episode import _reads_object_pose, is_new_law, left_out_share
from playpen.stages.evaluate import evaluation_order
from playpen.stages.judgement import explored_effect, measure
from tests.support import hand_law


def _law(prop, desc, context=(), epsilon=0.1, epsilon_prime=None) -> ControlLaw:
    return hand_law(prop, desc, context, turn=-0.3, epsilon=epsilon, epsilon_prime=epsilon_prime)


def _episode(n: int, step: int, ran_every: int, works: float, rng) -> dict[str, np.ndarray]:
    """mean-index rises by 0.2 over a step when the law ran and it worked, else stays."""
    decided = np.zeros(n, dtype=bool)
    decided[::step] = True
    ran = decided & (np.arange(n) // step % ran_every == 0)
    rise = np.zeros(n)
    for start in np.flatnonzero(ran):
        if rng.uniform() < works:
            rise[start + 1 : start + step + 1] = 0.2 / step
    episode = {name: np.zeros((n, dim)) for name, dim in FEATURES.items()}
    episode["mean-index"] = np.cumsum(rise)[:, None] + rng.normal(0, 0.001, (n, 1))
    motor = np.where(ran, 1.0, 0.0)
    for start in np.flatnonzero(decided):  # the command is held over the step
        motor[start : start + step] = motor[start]
    episode["motor"] = np.column_stack((np.zeros(n), -0.3 * motor))
    episode["hand_moved"] = np.zeros(n, dtype=bool)
    episode["perceived_move"] = np.zeros(n, dtype=bool)
    episode["object_track"] = np.zeros(n, dtype=np.int32)
    episode["episode"] = np.zeros(n, dtype=np.int32)
    episode["decided"] = decided
    episode["ran"] = ran
    return episode


@pytest.mark.parametrize("works", [1.0, 0.5])
def test_precision_is_the_share_of_runs_that_changed_the_feature(works):
    config = Config(learn=LearnSpec(step="fixed"))
    step = round(config.learn.step_seconds * config.rate_hz)
    episode = _episode(7000, step, 2, works, np.random.default_rng(1))
    counts, effect = measure(config, _law("mean-index", "up"), episode)
    assert counts.precision.estimate == pytest.approx(works, abs=0.06)
    # the effect: the rise of 0.2 a step, over the runs in which it happened
    assert effect.mean == pytest.approx(0.2, abs=0.005)
    assert effect.sd < 0.005
    assert effect.steps == counts.hits
    assert effect.source == "evaluation"
    assert counts.recall.estimate == pytest.approx(1.0)  # nothing else makes it rise
    assert counts.applicability.estimate == pytest.approx(0.5, abs=0.01)
    f = counts.f_measure.estimate
    assert f == pytest.approx(np.sqrt(counts.precision.estimate * counts.recall.estimate))
    assert counts.lost == 0


def test_a_run_whose_feature_is_lost_is_a_miss_not_a_blank():
    config = Config(learn=LearnSpec(step="fixed"))
    step = round(config.learn.step_seconds * config.rate_hz)
    episode = _episode(7000, step, 2, 1.0, np.random.default_rng(1))
    law = _law("mean-index", "up")
    before, _ = measure(config, law, episode)
    runs = np.flatnonzero(episode["ran"])
    for start in runs[::4]:  # the object slides out of view in every fourth run
        episode["mean-index"][start + 3] = np.nan
    after, _ = measure(config, law, episode)
    assert after.runs == before.runs  # still runs of the law
    assert after.lost == pytest.approx(before.runs / 4, abs=2)
    assert after.hits == before.hits - after.lost
    assert after.precision.estimate == pytest.approx(0.75, abs=0.02)
    # a run that starts without the feature tells nothing: it is no run
    for start in runs[1::4]:
        episode["mean-index"][start] = np.nan
    assert measure(config, law, episode)[0].runs < after.runs


def test_a_law_whose_feature_was_never_perceived_scores_nothing():
    config = Config(learn=LearnSpec(step="fixed"))
    step = round(config.learn.step_seconds * config.rate_hz)
    episode = _episode(700, step, 2, 1.0, np.random.default_rng(1))
    episode["min-distance"][:] = np.nan
    counts, effect = measure(config, _law("min-distance", "down"), episode)
    assert (counts.runs, counts.hits, counts.f_measure.estimate) == (0, 0, 0.0)
    assert effect.steps == 0
    assert counts.in_context > 0  # the law's context held: it was tried, but nothing was seen


def test_the_exploration_gives_the_effect_of_a_law_in_its_context_and_result():
    """The fallback: where the law's context held, its command lay in its result and its
    change happened, over steps starting at every frame."""
    config = Config(learn=LearnSpec(step="fixed"))
    step = round(config.learn.step_seconds * config.rate_hz)
    episode = _episode(7000, step, 2, 1.0, np.random.default_rng(1))
    law = dataclasses.replace(_law("mean-index", "up"), result=(Atom("turn", "<=", -0.15),))
    effect = explored_effect(config, law, episode)
    assert effect.source == "exploration"
    assert effect.mean == pytest.approx(0.2, abs=0.03)  # whole steps within a command
    assert effect.steps > 0
    never = dataclasses.replace(law, result=(Atom("turn", ">=", 0.15),))  # never sent
    assert explored_effect(config, never, episode).steps == 0


def test_a_refinement_is_a_new_law_only_when_it_changes_more_than_noise():
    eps = {"min-distance": 0.08, "mean-index": 0.175}
    old = _law("o", "direction[h]", [Atom("min-distance", "<=", 0.195)], epsilon_prime=0.3)
    nudged = _law("o", "direction[h]", [Atom("min-distance", "<=", 0.20)], epsilon_prime=0.3)
    moved = _law("o", "direction[h]", [Atom("min-distance", "<=", 0.30)], epsilon_prime=0.3)
    bound = _law(
        "o",
        "direction[h]",
        [Atom("min-distance", "<=", 0.20), Atom("mean-index", "<=", 0.8)],
        epsilon_prime=0.3,
    )
    assert not is_new_law(old, nudged, eps)
    assert is_new_law(old, moved, eps)
    assert is_new_law(old, bound, eps)


def _runs(mean_index: np.ndarray, min_distance: np.ndarray) -> Examples:
    n = len(mean_index)
    return Examples(
        start=np.arange(n),
        features={"mean-index": mean_index[:, None], "min-distance": min_distance[:, None]},
        motors={},
        deltas={},
        step_frames=7,
        lost={},
    )


def test_a_tighter_bound_where_the_runs_crowd_is_counted_by_the_runs_it_leaves_out():
    """A bound moved by less than eps is the same law by its thresholds, but not when
    a third of the law's runs lie between the old bound and the new (back-chaining
    stops the turning laws as soon as the context holds, so runs crowd at the bound)."""
    old = _law("o", "direction[h]", [Atom("mean-index", "<=", 0.96)], epsilon_prime=0.3)
    new = _law("o", "direction[h]", [Atom("mean-index", "<=", 0.88)], epsilon_prime=0.3)
    assert not is_new_law(old, new, {"mean-index": 0.175})
    crowded = _runs(np.r_[np.linspace(0.0, 0.8, 60), np.full(30, 0.93)], np.full(90, 0.1))
    spread = _runs(np.r_[np.linspace(0.0, 0.8, 87), np.full(3, 0.93)], np.full(90, 0.1))
    assert left_out_share(new, [crowded]) == pytest.approx(30 / 90)
    assert left_out_share(new, [spread]) == pytest.approx(3 / 90)
    assert left_out_share(new, [crowded, spread]) == pytest.approx(33 / 180)
    assert left_out_share(new, []) == 0.0
    # a context variable not perceived at a run keeps the law from running there
    unseen = _runs(np.full(10, np.nan), np.full(10, 0.1))
    assert left_out_share(new, [unseen]) == 1.0
    both = _law(
        "o",
        "direction[h]",
        [Atom("mean-index", "<=", 0.88), Atom("min-distance", "<=", 0.05)],
        epsilon_prime=0.3,
    )
    assert left_out_share(both, [spread]) == 1.0


def test_laws_that_call_none_are_evaluated_first_and_cycles_together():
    push = _law("o", "direction[h]", [Atom("d", "<=", 0.2)], epsilon_prime=0.2)
    approach = _law("d", "down", [Atom("m", "<=", 0.7), Atom("d", ">=", 0.3)])
    away = _law("d", "up", [Atom("m", ">=", 1.3)])
    left, right = _law("m", "up", [Atom("m", "<=", 1.1)]), _law("m", "down", [Atom("m", ">=", -1)])
    laws = [push, approach, away, left, right]
    rounds = evaluation_order(laws)
    ids = [[laws[i].id for i in r] for r in rounds]
    # the turning laws meet each other's bounds: they share a round (and call neither)
    assert ids == [["m:up", "m:down"], ["d:up"], ["d:down"], ["o:direction[h]"]]


def test_a_law_calls_only_laws_already_accepted():
    from playpen.stages.evaluate import _reach

    approach = _law("d", "down", [Atom("m", "<=", 0.7), Atom("d", ">=", 0.3)])
    away = _law("d", "up", [Atom("d", "<=", 0.35)])  # on a cycle with the approach
    left = _law("m", "down", [Atom("m", ">=", -1)])
    laws = [approach, away, left]
    rounds = evaluation_order(laws)
    round_of = {i: r for r, members in enumerate(rounds) for i in members}
    assert round_of[0] == round_of[1]  # the cycle shares a round ...
    assert _reach(laws, 0, round_of, {}) == {2}  # ... but neither calls the other


@pytest.mark.parametrize(
    ("laws", "reads"),
    [
        ([_law("mean-index", "up", (Atom("mean-index", "<=", 1.0),))], False),
        ([_law("min-distance", "down", (Atom("mean-index", ">=", -0.7),))], False),
        ([_law("robot-position", "direction[robot-heading]", epsilon_prime=0.1)], False),
        ([_law("object-position", "direction[robot-heading]", epsilon_prime=0.5)], True),
        ([_law("robot-position", "direction[object-position]", epsilon_prime=0.3)], True),
        ([_law("mean-index", "up"), _law("object-heading", "up")], True),
    ],
)
def test_an_episode_fits_shape_models_only_when_a_law_in_play_reads_the_pose(laws, reads):
    assert _reads_object_pose(laws) is reads


def test_a_refined_law_is_judged_at_the_cap_as_the_config_says(monkeypatch):
    # counts whose sequences straddle the bar at the cap, with the estimate above it:
    # a first look is judged by the estimate; a refined one too by default, and is
    # discarded when evaluate.refined_by_estimate is off
    from learner.evidence import Counts, Verdict
    from playpen.stages import episode as stage

    counts = Counts(decisions=800, in_context=120, runs=120, lost=0, hits=100, changes=104)
    monkeypatch.setattr(stage, "measure", lambda config, law, episode: (counts, None))
    config = Config()
    strict = dataclasses.replace(
        config, evaluate=dataclasses.replace(config.evaluate, refined_by_estimate=False)
    )
    law = hand_law("min-distance", "down", drive=0.15)
    verdicts = [
        stage._judge(c, law, {}, True, attempt)[2]
        for c, attempt in ((config, 0), (config, 1), (strict, 0), (strict, 1))
    ]
    assert all(v.marginal and not v.decided for v in verdicts)
    assert [v.verdict for v in verdicts] == [Verdict.ACCEPTED] * 3 + [Verdict.DISCARDED]
    # the counts' fixed-sample interval would have decided them: the sequences did not
    assert counts.f_measure.low >= config.evaluate.min_f_measure
