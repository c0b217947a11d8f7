"""The agent layer: the body's two calls, the law runner's hold, and the streams."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from agent.body import Body, Percept, Truth
from agent.loop import advance
from agent.runner import LawRunner
from agent.specs import BodySpec
from agent.streams import Stream, generator, generators
from planner.executive import Chaining
from playpen.config import Config
from sim.types import Command, Pose2D
from tests.support import APPROACH, CHAIN, UP


@pytest.fixture
def spec() -> BodySpec:
    return Config().body


def test_a_percept_holds_nothing_of_the_simulators_truth():
    # what a policy may decide from, and what is kept for records, are two types
    seen = {f.name for f in dataclasses.fields(Percept)}
    true = {f.name for f in dataclasses.fields(Truth)}
    assert seen == {
        "time",
        "pose",
        "ranges",
        "features",
        "odometry",
        "object_track",
        "object_moved",
        "object_moved_ago",
        "object_cut",
        "object_class",  # the class the robot recognised, from its own library
    }
    assert not seen & true
    assert {"hand_moved", "object_pose"} <= true


def test_the_body_senses_then_acts_one_frame_at_a_time(spec):
    with Body(spec, np.random.default_rng(0), hand_rng=np.random.default_rng(1)) as body:
        body.present("bin")
        first = body.sense()
        assert first.truth.hand_moved  # the experimenter just put the bin down
        assert first.truth.object_id == spec.objects.names.index("bin")
        assert first.percept.features == {}  # no perception given: the scan only
        assert first.percept.ranges.shape == (spec.laser.rays,)
        for _ in range(10):
            body.act(Command(0.15, 0.0))
        later = body.sense()
    assert body.frame == 10
    assert later.percept.time == pytest.approx(10 / spec.rate_hz)
    moved = np.hypot(
        later.percept.pose.x - first.percept.pose.x, later.percept.pose.y - first.percept.pose.y
    )
    assert 0.1 < moved < 0.2  # 1 s at 0.15 m/s (the wheels take a moment to spin up)


def test_a_staged_scene_has_the_object_where_it_was_put(spec):
    with Body(spec, np.random.default_rng(0)) as body:
        body.stage("can", Pose2D(0.3, -0.2, 0.0), Pose2D(-0.3, 0.0, 0.0))
        truth = body.sense().truth
    assert truth.object_id == spec.objects.names.index("can")
    assert truth.object_pose is not None
    assert (truth.object_pose.x, truth.object_pose.y) == pytest.approx((0.3, -0.2), abs=1e-6)


def test_a_body_without_an_experimenter_cannot_present_an_object(spec):
    with Body(spec, np.random.default_rng(0)) as body, pytest.raises(ValueError, match="hand"):
        body.present("bin")


def test_the_runner_holds_a_decision_for_one_learner_step():
    runner = LawRunner(CHAIN, [(0.15, 0.0), (0.0, 0.3)], 3, np.random.default_rng(0))
    facing = {"min-distance": 0.5, "mean-index": 0.0}  # the approach law's context holds
    decisions = []
    for _ in range(7):
        command, decision = runner.step(APPROACH.id, facing)
        decisions.append(decision is not None)
        assert command == Command(0.15, 0.0)
    assert decisions == [True, False, False, True, False, False, True]
    assert not runner.idle
    runner.release()
    assert runner.idle
    _, decision = runner.step(UP.id, {"mean-index": 0.5})
    assert decision is not None
    assert decision.law == UP.id


def _run(body, commands):
    """Each command ``commands`` yields acted out in the frame loop's step form until it
    returns (:func:`agent.loop.advance`); its return value."""
    try:
        command = next(commands)
        while True:
            advance(body, command)
            command = commands.send(None)
    except StopIteration as stop:
        return stop.value


def test_the_runner_runs_a_law_until_done_or_out_of_budget(spec):
    runner = LawRunner([UP], [(0.0, 0.3), (0.0, -0.3)], 2, np.random.default_rng(0))
    with Body(spec, np.random.default_rng(0)) as body:
        body.stage("bin", Pose2D(0.4, 0.0, 0.0), Pose2D(0.0, 0.0, 0.0))
        body.sense()
        assert not _run(body, runner.steps(body, UP.id, lambda: False, budget=5, limit=100))
        assert body.frame == 5
        done = runner.steps(body, UP.id, lambda: body.frame >= 7, budget=5, limit=100)
        assert _run(body, done)
        assert body.frame == 7
        assert not _run(body, runner.steps(body, UP.id, lambda: False, budget=50, limit=12))
        assert body.frame == 12  # the body's limit stops it first


def test_an_unmet_context_back_chains_to_a_law_that_meets_it():
    runner = LawRunner(CHAIN, [(0.15, 0.0), (0.0, 0.3)], 1, np.random.default_rng(0))
    _, decision = runner.step(APPROACH.id, {"min-distance": 0.5, "mean-index": 1.0})
    assert decision is not None
    assert decision.chain == (APPROACH.id, "mean-index:down")
    assert decision.command == (0.0, 0.3)  # the turning law's command, not the approach's


def test_the_runner_remembers_what_it_last_saw_until_told_to_forget():
    runner = LawRunner(
        CHAIN, [(0.15, 0.0), (0.0, 0.3)], 1, np.random.default_rng(0), Chaining(memory=True)
    )
    runner.step(APPROACH.id, {"min-distance": 0.5, "mean-index": 1.0})  # seen, off to one side
    unseen = {"min-distance": np.nan, "mean-index": np.nan}
    _, decision = runner.step(APPROACH.id, unseen)
    assert decision is not None
    assert decision.chain == (APPROACH.id, "mean-index:down")  # turns back to where it was
    runner.forget()
    _, decision = runner.step(APPROACH.id, unseen)
    assert decision is not None
    assert decision.law is None  # nothing remembered: a random command


def test_each_stream_and_key_draws_its_own_numbers():
    a = [g.random() for g in generators(0, Stream.EXPLORE, 1, count=3)]
    b = [g.random() for g in generators(0, Stream.EVALUATE, 1, count=3)]
    c = [g.random() for g in generators(0, Stream.EXPLORE, 2, count=3)]
    assert len({*a, *b, *c}) == 9
    assert generator(0, Stream.GROUND, 4).random() == generator(0, Stream.GROUND, 4).random()
    # the same key as SeedSequence(seed, spawn_key=(stream, *key)), so runs keep their draws
    root = np.random.SeedSequence(0, spawn_key=(1, 4))
    assert generator(0, Stream.GROUND, 4).random() == np.random.default_rng(root).random()
