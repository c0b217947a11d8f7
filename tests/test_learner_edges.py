"""Context bounds that hold at their edge, and a feature lost over a step as a failure."""

from __future__ import annotations

import dataclasses

import numpy as np

from learner.deltas import examples, join_examples
from learner.mine import mine_laws, relearn_law
from learner.specs import LearnSpec
from learner.trace import FeatureTrace


def _fringe_trace(seed: int = 0, holds: int = 1500, hold: int = 10) -> FeatureTrace:
    """x rises while turn > 0: always where c <= 0.4, half the time for 0.4 < c <= 0.7.

    A bound at 0.7 has the better F over all examples; one run from just inside
    it works half the time.
    """
    rng = np.random.default_rng(seed)
    turn = np.repeat(rng.choice([-0.3, 0.0, 0.3], holds), hold)
    c = np.repeat(rng.uniform(0, 1, holds), hold)
    works = np.repeat(rng.uniform(size=holds), hold) < np.where(c <= 0.4, 1.0, 0.5)
    works &= c <= 0.7
    n = len(turn)
    step = np.where((turn > 0) & works, 0.02, 0.0) + rng.normal(0, 0.002, n)
    # c changes by about 0.1 per step where it varies, so its eps is of that order
    return FeatureTrace(
        features={"x": np.cumsum(step), "c": c},
        motors={"drive": np.zeros(n), "turn": turn},
        rate_hz=10.0,
        session=np.repeat(np.arange(holds // 100), 100 * hold),
    )


def _bound(law, variable="c", op="<="):
    return next(a.threshold for a in law.context if (a.variable, a.op) == (variable, op))


def test_a_bound_moves_inward_until_its_edge_works():
    spec = LearnSpec(step="fixed", step_seconds=0.5)
    loose = {
        law.id: law
        for law in mine_laws(_fringe_trace(), dataclasses.replace(spec, edge_precision=0.0))
    }
    tight = {law.id: law for law in mine_laws(_fringe_trace(), spec)}
    assert _bound(loose["x:up"]) > 0.6  # F puts the bound at the fringe's far side
    assert _bound(tight["x:up"]) < _bound(loose["x:up"]) - 0.1
    assert tight["x:up"].train.precision > loose["x:up"].train.precision


def _vanishing_trace(seed: int = 0, holds: int = 1500, hold: int = 10) -> FeatureTrace:
    """m rises by 0.03 a frame while turning right and falls turning left; it is seen
    only within [-1.1, 1.1] (it wraps around at 1.5, out of view, as a bearing would)."""
    rng = np.random.default_rng(seed)
    turn = np.repeat(rng.choice([-0.3, 0.3], holds), hold)
    m = np.cumsum(0.03 * np.sign(turn) + rng.normal(0, 0.002, len(turn)))
    m = (m + 1.5) % 3.0 - 1.5
    return FeatureTrace(
        features={"m": np.where(np.abs(m) > 1.1, np.nan, m)},
        motors={"drive": np.zeros(len(turn)), "turn": turn},
        rate_hz=10.0,
        session=np.repeat(np.arange(holds // 100), 100 * hold),
    )


def test_a_step_that_loses_the_feature_counts_against_the_law():
    spec = dataclasses.replace(LearnSpec(step="fixed", step_seconds=0.5), edge_precision=0.0)
    trace = _vanishing_trace()
    ex = examples(trace, 5, 1)
    assert ex.lost["m"].any()
    assert not np.isfinite(ex.deltas["m"][ex.lost["m"]]).any()
    blind = mine_laws(trace, dataclasses.replace(spec, lost_is_failure=False))
    seen = mine_laws(trace, spec)
    up_blind = next(law for law in blind if law.id == "m:up")
    up_seen = next(law for law in seen if law.id == "m:up")
    # a turn from m > 0.95 carries m out of view within a step: left out, nothing bounds
    # the law; counted as failures, they put its bound where the view ends
    assert not any(a.variable == "m" and a.op == "<=" for a in up_blind.context)
    assert 0.85 < _bound(up_seen, "m", "<=") < 1.0


def test_relearning_keeps_the_law_s_label_and_weighs_whole_steps():
    spec = LearnSpec(step="fixed", step_seconds=0.5)
    trace = _fringe_trace()
    law = {law.id: law for law in mine_laws(trace, spec)}["x:up"]
    ex = examples(trace, 5, 1)
    again = relearn_law(join_examples([(ex, 1)]), law, 5.0, spec)
    assert again is not None
    assert (again.epsilon, again.epsilon_prime) == (law.epsilon, law.epsilon_prime)
    assert again.context == law.context  # the same data: the same law
    doubled = join_examples([(ex, 2)])
    assert doubled.count == 2 * ex.count
    assert np.array_equal(doubled.deltas["x"][::2], ex.deltas["x"], equal_nan=True)


def test_a_context_whose_edge_never_works_keeps_its_bound_rather_than_shrinking_to_the_rim():
    from learner.conjunction import Atom
    from learner.edges import tighten_edges

    rng = np.random.default_rng(3)
    x = rng.uniform(0.0, 2.0, 3000)
    works = rng.uniform(size=x.size) < 0.5  # half the time, wherever it is run from
    atom = Atom("x", "<=", 1.5)
    (kept,) = tighten_edges((atom,), {"x": x}, works, np.ones(x.size, bool), {"x": 0.2}, 0.8, 70)
    assert kept.threshold == atom.threshold  # no band passes: there is nowhere better
    few = x <= 1.5
    few[np.flatnonzero(few)[50:]] = False  # a context of 50 examples: too few to judge
    (alone,) = tighten_edges((atom,), {"x": x}, works, few, {"x": 0.2}, 0.8, 70)
    assert alone.threshold == atom.threshold
