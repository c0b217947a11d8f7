"""The robot decides from what it senses: with ``grounding.pose_source = "estimate"``
nothing it decides with reads the simulator's pose of itself or of the object."""

from __future__ import annotations

import inspect
from pathlib import Path

import numpy as np
import pytest

from agent.explore import explore_episode
from agent.push import Goal
from agent.streams import ExploreStreams
from playpen.config import apply_overrides
from playpen.measure.pose import pose_error
from playpen.stages.learn import disturbed
from playpen.stages.push import push_in_run
from sim.world import World

READERS = {
    # the body's sensing: the laser is cast from where the robot truly is, and the
    # truth is kept apart (agent.body.Truth); the start pose is where it was set down
    ("body.py", "sense"),
    ("body.py", "__init__"),
    ("experimenter.py", "tend"),  # the experimenter is not the robot
    ("experimenter.py", "_try_place"),
}
JUDGE = ("pushenv.py", "judge")  # the environment judges a push (info["error"]); the agent never


@pytest.fixture
def truth_readers(monkeypatch):
    """Who asked the world for a true pose: (method, file, function) per call."""
    calls: list[tuple[str, str, str]] = []
    for name in ("robot_pose", "object_pose"):
        original = getattr(World, name)

        def spy(self, *args, _original=original, _name=name):
            caller = inspect.stack()[1]
            calls.append((_name, Path(caller.filename).name, caller.function))
            return _original(self, *args)

        monkeypatch.setattr(World, name, spy)
    return calls


def test_what_the_robot_decides_with_never_reads_the_simulators_poses(
    default_evaluated, truth_readers
):
    run, config, *_ = default_evaluated
    own = apply_overrides(config, ["grounding.pose_source=estimate"])
    arrays = explore_episode(
        own.body,
        own.explore.motor_commands,
        own.hold_frames,
        300,
        "can",
        ExploreStreams.of(own.seed, 0),
    )
    push = push_in_run(run, own, "can", Goal(0.1, 0.05), index=7, start=(-0.15, 0.05))
    callers = {(file, function) for _, file, function in truth_readers}
    assert callers - READERS <= {JUDGE}
    assert ("object_pose", *JUDGE) in truth_readers  # the judgement does read it
    assert all(name == "object_pose" for name, *where in truth_readers if tuple(where) == JUDGE)
    # and what the robot decided with was its own estimate, near the truth
    assert not np.array_equal(arrays["robot_pose"], arrays["truth_robot_pose"])
    error = pose_error(arrays["robot_pose"], arrays["truth_robot_pose"])
    assert error.position_p95_m < 0.03
    assert push.sim_seconds > 0


def test_with_interventions_seen_the_learner_never_reads_the_experimenters_flag(default_run):
    config, trace, _ = default_run
    arrays = dict(trace)
    seen = apply_overrides(config, ['learn.interventions="seen"'])
    told = apply_overrides(config, ['learn.interventions="told"'])
    skip = disturbed(seen, arrays)
    # every hand move is seen (at the object's next sighting), so the frames it
    # disturbed are skipped, whatever the flag says
    assert skip.sum() >= arrays["hand_moved"].sum()
    scrambled = {**arrays, "hand_moved": np.random.default_rng(0).random(len(skip)) < 0.5}
    assert np.array_equal(disturbed(seen, scrambled), skip)
    assert not np.array_equal(disturbed(told, scrambled), disturbed(told, arrays))
    old = {k: v for k, v in arrays.items() if k != "perceived_move"}
    with pytest.raises(KeyError, match="ground the run again"):
        disturbed(seen, old)
