"""Curious babbling: outcomes, their entropy, the choice it makes, and the episodes it runs."""

from __future__ import annotations

import math

import numpy as np
import pytest

from agent.curiosity import INTO_VIEW, OUT_OF_VIEW, OUTCOMES, Curiosity, OutcomeCounts, outcome
from agent.streams import ExploreStreams, Stream, generators
from playpen.config import Config, apply_overrides
from playpen.stages.explore import explore_one, first_look, run_exploration
from sim.policies import ExplorationPolicy
from sim.types import Pose2D
from spec.fields import BadField

THRESHOLDS = {"min-distance": 0.05, "mean-index": 0.2, "object-position": 0.05}
NAN = float("nan")


def frame(distance: float, bearing: float, x: float = 0.0, y: float = 0.0) -> dict:
    return {"min-distance": (distance,), "mean-index": (bearing,), "object-position": (x, y)}


def test_an_outcome_names_what_changed_beyond_its_threshold():
    start = frame(0.5, 0.0)
    assert outcome(start, frame(NAN, NAN), THRESHOLDS) == OUT_OF_VIEW
    assert outcome(frame(NAN, NAN), start, THRESHOLDS) == INTO_VIEW
    still = outcome(start, frame(0.52, 0.1, 0.01), THRESHOLDS)
    nearer = outcome(start, frame(0.3, 0.1), THRESHOLDS)
    turned = outcome(start, frame(0.5, 0.5), THRESHOLDS)
    other_way = outcome(start, frame(0.5, -0.5), THRESHOLDS)
    pushed = outcome(start, frame(0.5, 0.0, 0.2), THRESHOLDS)
    codes = [still, nearer, turned, other_way, pushed]
    assert len(set(codes)) == len(codes)
    assert all(2 <= code < OUTCOMES for code in codes)
    assert outcome(start, frame(0.5, 0.0, NAN, NAN), THRESHOLDS) == still  # no pose: not moved


def test_an_untried_command_is_the_most_uncertain_and_repetition_makes_it_certain():
    counts = OutcomeCounts(cells=2, commands=3)
    assert np.allclose(counts.entropy(1), math.log(OUTCOMES))
    for _ in range(30):
        counts.add(1, 0, 5)
    counts.add(1, 1, 5)
    counts.add(1, 1, 7)
    entropy = counts.entropy(1)
    assert entropy[0] < 0.3 < entropy[1] < entropy[2]
    assert np.allclose(counts.entropy(0), math.log(OUTCOMES))  # other cells untouched


def test_counts_of_the_wrong_shape_are_refused():
    with pytest.raises(ValueError, match="counts: expected shape"):
        OutcomeCounts(3, 2, np.zeros((3, 2, 4)))


def test_the_choice_prefers_the_command_whose_outcome_is_least_predictable():
    curiosity = Curiosity((), (), THRESHOLDS, temperature=0.25)
    counts = OutcomeCounts(curiosity.cells, 3)
    for k in range(20):
        counts.add(0, 0, 3)  # always the same
        counts.add(0, 1, 3 + k % 2)  # one of two
        counts.add(0, 2, 3 + k % 5)  # one of five
    rng = np.random.default_rng(1)
    picks = np.bincount([curiosity.choose(counts, 0, rng) for _ in range(2000)], minlength=3)
    assert picks[2] > picks[1] > picks[0]
    uniform = Curiosity((), (), THRESHOLDS, temperature=1e6)
    flat = np.bincount([uniform.choose(counts, 0, rng) for _ in range(3000)], minlength=3)
    assert flat.min() > 850  # a large temperature babbles at random


def test_cells_are_the_first_episodes_quantile_bands_and_one_for_out_of_view():
    rng = np.random.default_rng(0)
    n = 3000
    distance = rng.uniform(0.2, 2.0, n)
    bearing = rng.uniform(-1.5, 1.5, n)
    distance[:300] = np.nan
    features = {
        "min-distance": distance[:, None],
        "mean-index": bearing[:, None],
        "object-position": np.zeros((n, 2)),
    }
    track = np.where(np.isnan(distance), -1, 0)
    curiosity = Curiosity.learn(features, track, step_frames=7, bins=3, temperature=0.25)
    assert curiosity.cells == 10
    seen = ~np.isnan(distance)
    assert np.allclose(curiosity.distance_edges, np.quantile(distance[seen], [1 / 3, 2 / 3]))
    assert curiosity.cell(frame(NAN, 0.0)) == 0
    near_left = curiosity.cell(frame(0.21, -1.4))
    far_right = curiosity.cell(frame(1.99, 1.4))
    assert (near_left, far_right) == (1, 9)
    assert 0.0 < curiosity.thresholds["mean-index"] < 3.0
    # never tracked: no change can be counted, so none is significant
    blind = Curiosity.learn(features, np.full(n, -1), step_frames=7, bins=3, temperature=0.25)
    assert set(blind.thresholds.values()) == {math.inf}


def test_the_policy_holds_the_command_it_is_given_and_draws_nothing():
    rng = np.random.default_rng(0)
    policy = ExplorationPolicy(((0.1, 0.0), (0.0, 0.3)), 3, 1.0, 10.0, rng)
    state = rng.bit_generator.state
    picks = []

    def pick() -> int:
        picks.append(1)
        return 1

    commands = [policy.act(Pose2D(0.0, 0.0, 0.0), pick) for _ in range(7)]
    assert all(c == policy.commands[1] for c in commands)
    assert len(picks) == 3  # one a hold of 3 frames
    assert rng.bit_generator.state == state
    assert policy.holding == policy.commands[1]
    with pytest.raises(BadField):
        ExplorationPolicy((), 3, 1.0, 10.0, rng)


def test_the_exploration_streams_kept_their_draws_when_grounding_was_added():
    before = generators(5, Stream.EXPLORE, 2, count=5)
    now = ExploreStreams.of(5, 2)
    kept = (now.noise, now.hand, now.policy, now.odometry, now.faults)
    for old, new in zip(before, kept, strict=True):
        assert old.random() == new.random()


@pytest.fixture(scope="module")
def curious_config() -> Config:
    return apply_overrides(
        Config(), ["explore.episodes=3", "explore.minutes=1", "explore.policy=curious", "seed=7"]
    )


@pytest.fixture(scope="module")
def curious_trace(curious_config):
    return run_exploration(curious_config)


def test_a_curious_exploration_begins_with_the_random_episode(curious_config, curious_trace):
    random = explore_one(apply_overrides(curious_config, ["explore.policy=random"]), 0)
    first = curious_trace["episode"] == 0
    assert np.array_equal(random["motor"], curious_trace["motor"][first])
    assert "curiosity_counts" not in curious_trace


def test_curious_episodes_babble_otherwise_than_random_ones(curious_config, curious_trace):
    random = run_exploration(apply_overrides(curious_config, ["explore.policy=random"]))
    later = curious_trace["episode"] > 0
    assert not np.array_equal(random["motor"][later], curious_trace["motor"][later])
    commands = {tuple(c) for c in curious_config.explore.motor_commands}
    assert {tuple(m) for m in curious_trace["motor"]} <= commands | {(0.0, 0.0)}


def test_a_curious_exploration_resumes_as_if_never_interrupted(
    curious_config, curious_trace, tmp_path
):
    run_exploration(curious_config, keep=tmp_path)
    (tmp_path / "episode-2.npz").unlink()
    again = run_exploration(curious_config, keep=tmp_path, workers=2)
    for key in curious_trace:
        assert curious_trace[key].tobytes() == again[key].tobytes(), key


def test_the_first_look_learns_a_perception_and_cells(curious_config, curious_trace):
    first = curious_trace["episode"] == 0
    part = {
        key: value[first] if value.ndim and len(value) == len(first) else value
        for key, value in curious_trace.items()
    }
    perception, curiosity = first_look(curious_config, part)
    assert perception.models
    assert curiosity.cells == 1 + curious_config.explore.curiosity_bins**2
    assert all(0 < t < math.inf for t in curiosity.thresholds.values())


def test_the_lookahead_draws_the_robot_towards_cells_it_cannot_predict():
    counts = OutcomeCounts(cells=3, commands=2)
    for k in range(40):
        counts.add(1, 0, 4, after=2)  # command 0 leads from cell 1 to cell 2
        counts.add(1, 1, 4, after=1)  # command 1 stays in cell 1
        counts.add(2, 0, 2 + k % 8, after=2)  # in cell 2 nothing is predictable
        counts.add(2, 1, 2 + k % 8, after=2)
    here = counts.values(0.0)[1]
    ahead = counts.values(0.8)[1]
    assert abs(here[0] - here[1]) < 1e-9  # alike now
    assert ahead[0] > ahead[1] + 1.0  # but one leads where there is more to learn
    curiosity = Curiosity((), (), THRESHOLDS, temperature=0.25, lookahead=0.8)
    rng = np.random.default_rng(3)
    assert sum(curiosity.choose(counts, 1, rng) == 0 for _ in range(200)) > 180
