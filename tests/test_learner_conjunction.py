"""The greedy conjunction and the labels, on synthetic examples with planted laws."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from learner.conjunction import Atom, grow_conjunction
from learner.labels import direction, down, up

TOLERANCE = 0.03  # planted thresholds come back within this (variables span ~1-2 units)


def _planted(seed: int = 0, n: int = 6000, flip: float = 0.03):
    rng = np.random.default_rng(seed)
    variables = {
        "a": rng.uniform(-1, 1, n),
        "b": rng.uniform(0, 2, n),
        "noise": rng.normal(size=n),
        "turn": rng.choice([-0.3, 0.0, 0.3], n),
    }
    law = (variables["a"] <= 0.4) & (variables["b"] >= 0.5) & (variables["turn"] > 0.1)
    positive = law ^ (rng.random(n) < flip)
    return variables, positive


def test_planted_atoms_are_recovered():
    variables, positive = _planted()
    found = grow_conjunction(variables, positive)
    atoms = {a.variable: a for a in found.atoms}
    assert set(atoms) == {"a", "b", "turn"}
    assert atoms["a"].op == "<="
    assert atoms["a"].threshold == pytest.approx(0.4, abs=TOLERANCE)
    assert atoms["b"].op == ">="
    assert atoms["b"].threshold == pytest.approx(0.5, abs=TOLERANCE)
    assert atoms["turn"].op == ">="
    assert 0.0 < atoms["turn"].threshold < 0.3
    assert found.precision > 0.9
    assert found.recall > 0.8


def test_pure_noise_yields_no_atom():
    rng = np.random.default_rng(1)
    variables = {"a": rng.uniform(size=5000), "b": rng.normal(size=5000)}
    found = grow_conjunction(variables, rng.random(5000) < 0.2)
    assert found.atoms == ()


def test_a_failed_feature_never_satisfies_its_atom():
    atom = Atom("a", "<=", 1.0)
    assert atom.holds(np.array([0.5, np.nan, 2.0])).tolist() == [True, False, False]


@settings(max_examples=10, deadline=None)
@given(st.integers(min_value=0, max_value=2**32 - 1))
def test_the_result_does_not_depend_on_the_order_of_examples(seed):
    variables, positive = _planted()
    order = np.random.default_rng(seed).permutation(len(positive))
    shuffled = grow_conjunction({k: v[order] for k, v in variables.items()}, positive[order])
    assert shuffled == grow_conjunction(variables, positive)


@settings(max_examples=10, deadline=None)
@given(st.floats(min_value=1e-3, max_value=1e3))
def test_scaling_a_variable_scales_its_thresholds_and_nothing_else(scale):
    variables, positive = _planted()
    base = grow_conjunction(variables, positive)
    scaled = grow_conjunction({**variables, "a": variables["a"] * scale}, positive)
    assert [a.variable for a in scaled.atoms] == [a.variable for a in base.atoms]
    for mine, theirs in zip(scaled.atoms, base.atoms, strict=True):
        factor = scale if mine.variable == "a" else 1.0
        assert mine.op == theirs.op
        assert mine.threshold == pytest.approx(theirs.threshold * factor, rel=1e-9)
    assert (scaled.precision, scaled.recall) == (base.precision, base.recall)


def test_labels_up_down_and_direction():
    delta = np.array([0.2, -0.2, 0.05, np.nan])
    assert up(delta, 0.1).tolist() == [True, False, False, False]
    assert down(delta, 0.1).tolist() == [False, True, False, False]
    moves = np.array([[0.1, 0.0], [0.0, 0.1], [0.01, 0.0], [np.nan, np.nan]])
    heading = np.array([[1.0, 0.0]] * 4)
    assert direction(moves, heading, 0.05, 0.1).tolist() == [True, False, False, False]


def test_a_split_that_cuts_off_a_small_failing_corner_is_significant():
    # 10 % of the branch never succeeds, the rest half the time: the atom that
    # cuts the corner off must be tested against the examples it leaves out
    # (a subset tested against its own superset as a fixed rate looks 3x weaker)
    rng = np.random.default_rng(3)
    n = 400
    v = rng.permutation(np.linspace(0.0, 1.0, n))
    positive = (v >= 0.1) & (rng.random(n) < 0.5)
    found = grow_conjunction({"v": v}, positive)
    assert len(found.atoms) == 1
    atom = found.atoms[0]
    assert atom.op == ">="
    assert atom.threshold == pytest.approx(0.1, abs=0.03)


def test_a_split_of_pure_noise_is_not_significant():
    rng = np.random.default_rng(4)
    n = 400
    found = grow_conjunction({"v": rng.random(n)}, rng.random(n) < 0.5)
    assert found.atoms == ()


def _ahead():
    """Examples whose change happens where ``x`` lies between -1 and 1 (ahead), with a
    few misses inside and a few strays outside, and a variable ``y`` of noise."""
    x = np.linspace(-3, 3, 60)
    ahead = np.abs(x) < 1
    positive = ahead.copy()
    positive[np.flatnonzero(ahead)[::10]] = False
    positive[np.flatnonzero(~ahead)[::20]] = True
    return {"x": x, "y": np.random.default_rng(0).normal(size=60)}, positive


def test_a_bound_on_both_sides_is_found_where_each_side_alone_fails_the_test():
    # with the examples overlapping threefold, either one-sided bound of x alone fails
    # the z-test (its evidence is half the band's), and the paper's greedy stops empty;
    # the band, judged as one atom by the same test, passes
    variables, positive = _ahead()
    assert grow_conjunction(variables, positive, overlap=3).atoms == ()
    found = grow_conjunction(variables, positive, overlap=3, bands={"x": 0.2, "y": 0.2})
    assert [(a.variable, a.op) for a in found.atoms] == [("x", "<="), ("x", ">=")]
    low, high = sorted(a.threshold for a in found.atoms)
    assert -1.2 < low < -0.8
    assert 0.8 < high < 1.2
    assert found.precision == pytest.approx(0.95)
    # narrower than the variable's width, a band is no band; with five-fold overlap the
    # band's evidence is too thin too
    assert grow_conjunction(variables, positive, overlap=3, bands={"x": 2.5}).atoms == ()
    assert grow_conjunction(variables, positive, overlap=5, bands={"x": 0.2}).atoms == ()


def test_bands_leave_a_conjunction_the_greedy_finds_alone_as_it_was():
    variables, positive = _ahead()
    alone = grow_conjunction(variables, positive)
    assert len(alone.atoms) == 2
    assert grow_conjunction(variables, positive, bands={"x": 0.2, "y": 0.2}) == alone
