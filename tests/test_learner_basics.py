"""The learner's first steps: the trace type, changes over a step, thresholds."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from grounding.features import FEATURES
from learner.deltas import examples
from learner.errors import BadTrace
from learner.labels import direction_misalignment
from learner.thresholds import alignment_threshold, change_threshold, null_misalignment
from learner.trace import FeatureTrace


def _trace(n=40, **kwargs) -> FeatureTrace:
    x = np.arange(n, dtype=float)
    defaults = {
        "features": {"x": x, "v": np.column_stack((x, -x))},
        "motors": {"drive": np.ones(n), "turn": np.zeros(n)},
        "rate_hz": 10.0,
    }
    defaults.update(kwargs)
    return FeatureTrace(**defaults)


@pytest.mark.parametrize(
    ("kwargs", "fragment"),
    [
        ({"features": {}}, "at least one feature"),
        ({"motors": {}}, "at least one motor"),
        ({"features": {"x": np.zeros(0)}, "motors": {"drive": np.zeros(0)}}, "at least one frame"),
        ({"motors": {"drive": np.ones(39), "turn": np.zeros(40)}}, "motor 'drive': expected 40"),
        ({"features": {"x": np.full(40, np.nan)}}, "NaN in every frame"),
        ({"skip": np.zeros(3, dtype=bool)}, "skip: expected 40"),
        ({"angular": frozenset({"v"})}, "not a scalar feature"),
        ({"rate_hz": 0.0}, "rate_hz"),
    ],
)
def test_a_trace_that_does_not_hold_together_is_named(kwargs, fragment):
    with pytest.raises(BadTrace, match=fragment):
        _trace(**kwargs)


def test_an_example_pairs_the_start_with_the_change_over_the_step():
    ex = examples(_trace(), step_frames=5)
    assert ex.start.tolist() == [0, 5, 10, 15, 20, 25, 30]
    assert np.all(ex.deltas["x"] == 5.0)
    assert np.all(ex.deltas["v"] == [5.0, -5.0])
    assert np.array_equal(ex.features["x"][:, 0], ex.start.astype(float))


def test_no_example_spans_a_session_a_skipped_frame_or_a_command_change():
    n = 40
    session = np.repeat([0, 1], 20)
    skip = np.zeros(n, dtype=bool)
    skip[7] = True  # a hand move into frame 7
    turn = np.zeros(n)
    turn[27:] = 0.3  # a new command from frame 27
    ex = examples(_trace(session=session, skip=skip, motors={"turn": turn}), step_frames=5)
    # 0-5 ok; 5-10 crosses the skip; 15-20 crosses sessions; 25-30 crosses the change
    assert ex.start.tolist() == [0, 10, 20, 30]


def test_a_failure_inside_the_step_leaves_that_change_undefined():
    x = np.arange(40, dtype=float)
    x[12] = np.nan
    ex = examples(_trace(features={"x": x, "y": np.arange(40.0)}), step_frames=5)
    undefined = ex.start[np.isnan(ex.deltas["x"][:, 0])]
    assert undefined.tolist() == [10]
    assert np.isfinite(ex.deltas["y"]).all()


def test_angular_changes_are_wrapped():
    angle = np.where(np.arange(20) < 10, 3.1, -3.1)
    ex = examples(
        _trace(n=20, features={"a": angle}, angular=frozenset({"a"})), step_frames=10, stride=1
    )
    assert np.max(np.abs(ex.deltas["a"])) == pytest.approx(2 * math.pi - 6.2)


def test_a_bimodal_histogram_puts_the_threshold_in_its_valley():
    rng = np.random.default_rng(0)
    still = np.abs(rng.normal(0.0, 0.005, 3000))
    moving = np.abs(rng.normal(0.075, 0.008, 1500))
    threshold = change_threshold(np.concatenate((still, moving)))
    assert threshold.natural
    assert 0.02 < threshold.value < 0.055  # between the modes: 3 sigma above 0 and below 0.075


def test_a_unimodal_histogram_falls_back_to_two_sigma():
    rng = np.random.default_rng(0)
    values = np.abs(rng.normal(0.0, 0.01, 4000))
    threshold = change_threshold(values)
    assert not threshold.natural
    assert threshold.value == pytest.approx(values.mean() + 2 * values.std())


@settings(max_examples=25, deadline=None)
@given(st.floats(min_value=1e-3, max_value=1e3))
def test_scaling_the_changes_scales_the_threshold(scale):
    rng = np.random.default_rng(1)
    values = np.concatenate(
        (np.abs(rng.normal(0, 0.005, 2000)), np.abs(rng.normal(0.07, 0.01, 800)))
    )
    base = change_threshold(values)
    scaled = change_threshold(values * scale)
    assert scaled.natural == base.natural
    assert scaled.value == pytest.approx(base.value * scale, rel=1e-9)


def test_too_few_changes_is_an_error():
    with pytest.raises(BadTrace, match="at least 2"):
        change_threshold(np.array([np.nan, 0.1]))


def test_changes_in_whole_steps_get_one_bin_per_step():
    rng = np.random.default_rng(2)
    quantum = math.radians(0.5)
    still = rng.integers(0, 2, 3000)  # 0 or 1 step of jitter
    moving = rng.integers(15, 19, 1500)  # turning: about 17 steps
    threshold = change_threshold(np.concatenate((still, moving)) * quantum)
    assert threshold.natural
    assert 2 * quantum < threshold.value < 15 * quantum
    widths = np.diff(threshold.histogram.edges)
    assert np.allclose(widths, quantum)


def test_a_dip_in_a_sparse_tail_is_not_a_natural_threshold():
    rng = np.random.default_rng(3)
    values = np.abs(rng.normal(0.0, 0.01, 5000))
    values = np.concatenate((values, np.full(20, 0.08)))  # a few outliers far out
    assert not change_threshold(values).natural


def test_an_empty_valley_is_split_in_the_middle():
    rng = np.random.default_rng(4)
    values = np.concatenate((rng.uniform(0.0, 0.01, 2000), rng.uniform(0.09, 0.1, 2000)))
    threshold = change_threshold(values)
    assert threshold.natural
    assert threshold.value == pytest.approx(0.05, abs=0.01)


def _misalignment(angles: np.ndarray) -> np.ndarray:
    """1 - cos of changes at ``angles`` to a reference along x."""
    delta = np.column_stack((np.cos(angles), np.sin(angles)))
    return direction_misalignment(delta, np.tile([1.0, 0.0], (len(angles), 1)))


def test_alignment_threshold_when_every_change_follows_the_reference():
    rng = np.random.default_rng(5)
    found = alignment_threshold(_misalignment(rng.normal(0, 1e-3, 500)))
    assert found.natural
    assert found.value <= 0.05


@pytest.mark.parametrize("n", [30, 300, 3000])
def test_directions_unrelated_to_the_reference_have_no_alignment_threshold(n):
    # 1 - cos of uniform directions is U-shaped, with a valley a histogram test would take
    for seed in range(5):
        rng = np.random.default_rng(seed)
        assert not alignment_threshold(_misalignment(rng.uniform(-np.pi, np.pi, n))).natural


def test_alignment_threshold_takes_in_the_aligned_changes_among_unrelated_ones():
    rng = np.random.default_rng(2)
    aligned = rng.normal(0, np.radians(10), 300)  # the planted direction law
    backwards = np.pi + rng.normal(0, np.radians(10), 100)  # some slide back
    other = rng.uniform(-np.pi, np.pi, 600)
    found = alignment_threshold(_misalignment(np.concatenate((aligned, backwards, other))))
    assert found.natural
    # within eps' lie nearly all aligned changes (10 degrees spread) and few others
    within = np.degrees(np.arccos(1 - found.value))
    assert 15 <= within <= 45


def test_the_null_law_of_misalignment_matches_uniform_directions():
    rng = np.random.default_rng(3)
    for dim in (2, 3):
        directions = rng.normal(size=(20000, dim))
        reference = np.tile(np.eye(dim)[0], (20000, 1))
        values = direction_misalignment(directions, reference)
        for x in (0.1, 0.5, 1.0, 1.7):
            assert np.mean(values <= x) == pytest.approx(float(null_misalignment(x, dim)), abs=0.01)


def test_a_trace_grounded_before_a_feature_existed_lacks_it_and_is_learned_without_it():
    from playpen.stages.learn import perceived_features

    trace = {name: np.zeros((4, dim)) for name, dim in FEATURES.items()}
    del trace["object-heading-angle"]
    assert "object-heading-angle" not in perceived_features(trace)
    assert "object-heading" in perceived_features(trace)
