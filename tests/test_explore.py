"""The exploration episode loop: determinism, trace contents, the policy's behaviour."""

from __future__ import annotations

import math

import numpy as np
import pytest

from playpen.config import apply_overrides, replace
from playpen.rundir import EXPLORATION_KEYS
from playpen.stages.explore import explore_one, run_exploration
from sim.policies import ExplorationPolicy
from sim.types import Command, Pose2D
from spec.fields import BadField


@pytest.fixture(scope="module")
def trace():
    from playpen.config import Config

    config = apply_overrides(Config(), ["explore.episodes=2", "explore.minutes=0.5"])
    return config, run_exploration(config)


def test_same_config_and_seed_give_a_bit_identical_trace(short_config):
    a = run_exploration(short_config)
    b = run_exploration(short_config)
    assert a.keys() == b.keys()
    for key in a:
        assert a[key].tobytes() == b[key].tobytes(), key


def test_different_seeds_give_different_traces(short_config):
    a = explore_one(short_config, 0)
    b = explore_one(replace(short_config, seed=1), 0)
    assert not np.array_equal(a["robot_pose"], b["robot_pose"])
    assert not np.array_equal(a["ranges"], b["ranges"])


def test_a_process_pool_gives_the_same_trace(short_config):
    one = run_exploration(short_config, workers=1)
    two = run_exploration(short_config, workers=2)
    for key in one:
        assert one[key].tobytes() == two[key].tobytes(), key


def test_an_episode_does_not_depend_on_the_others(short_config):
    alone = explore_one(short_config, 1)
    together = run_exploration(short_config)
    mask = together["episode"] == 1
    assert np.array_equal(alone["ranges"], together["ranges"][mask])


def test_trace_arrays_and_shapes(trace):
    config, tr = trace
    n = config.explore.episodes * config.frames_per_episode
    assert set(EXPLORATION_KEYS) <= set(tr)
    assert tr["ranges"].shape == (n, config.laser.rays)
    assert tr["angles"].shape == (config.laser.rays,)
    for key, dim in (("robot_pose", 3), ("motor", 2), ("truth_object_pose", 3)):
        assert tr[key].shape == (n, dim)
    for key in ("t", "episode", "hand_moved", "object_id"):
        assert tr[key].shape == (n,)
    assert list(tr["object_names"]) == ["bin", "can"]
    assert np.allclose(np.diff(tr["t"][tr["episode"] == 0]), 1 / config.rate_hz)


def test_hand_moved_marks_every_episode_start(trace):
    _, tr = trace
    starts = np.flatnonzero(np.diff(tr["episode"], prepend=-1))
    assert tr["hand_moved"][starts].all()


def test_episodes_cycle_through_the_objects(trace):
    _, tr = trace
    assert set(tr["object_id"][tr["episode"] == 0]) <= {0, -1}
    assert set(tr["object_id"][tr["episode"] == 1]) <= {1, -1}


def test_truth_pose_is_nan_exactly_when_no_object_is_in_the_playpen(trace):
    _, tr = trace
    none = tr["object_id"] < 0
    assert np.isnan(tr["truth_object_pose"][none]).all()
    assert np.isfinite(tr["truth_object_pose"][~none]).all()


def test_hand_moves_are_the_only_jumps_of_the_object(trace):
    config, tr = trace
    pose = tr["truth_object_pose"][:, :2]
    step = np.linalg.norm(np.diff(pose, axis=0), axis=1)
    same_episode = np.diff(tr["episode"]) == 0
    # a push moves an object at most about as fast as the robot drives
    limit = 3 * config.robot.max_drive / config.rate_hz
    jumps = same_episode & (step > limit)
    assert not (jumps & ~tr["hand_moved"][1:]).any()


def test_babbled_commands_come_from_the_motor_set_and_are_held(trace):
    config, tr = trace
    commands = {tuple(c) for c in config.explore.motor_commands}
    assert {tuple(m) for m in tr["motor"]} <= commands
    inside = np.hypot(tr["robot_pose"][:, 0], tr["robot_pose"][:, 1]) <= 0.6
    # while inside, the command only changes at a multiple of the hold time from its draw
    motor = tr["motor"]
    changes = np.flatnonzero(np.any(motor[1:] != motor[:-1], axis=1)) + 1
    held = [c for c in changes if inside[c - config.hold_frames : c].all()]
    assert held, "expected some command changes made after a full hold inside"


PAPER_MOTOR_SET = (Command(0.15, 0.0), Command(0.0, 0.3), Command(0.0, -0.3))


def _policy(commands=PAPER_MOTOR_SET) -> ExplorationPolicy:
    """A policy over ``commands``, 2 s holds at 10 Hz, in the paper's playpen."""
    return ExplorationPolicy(
        commands, hold_frames=20, playpen_radius=0.6, rate_hz=10.0, rng=np.random.default_rng(0)
    )


def test_the_policy_holds_a_command_for_the_hold_time():
    policy = _policy()
    inside = Pose2D(0.0, 0.0, 0.0)
    commands = [policy.act(inside) for _ in range(200)]
    for block in range(10):
        assert len(set(commands[block * 20 : (block + 1) * 20])) == 1
    assert len(set(commands)) == 3


@pytest.mark.parametrize("yaw", [0.1, 1.5, 3.0, -2.0, -0.1])
def test_outside_the_policy_turns_towards_the_centre_then_drives(yaw):
    policy = _policy()
    pose = Pose2D(0.8, 0.0, yaw)  # the centre lies at bearing pi
    command = policy.act(pose)
    error = math.remainder(math.pi - yaw, 2 * math.pi)
    if abs(error) > 0.03:
        assert command.drive == 0
        assert math.copysign(1, command.turn) == math.copysign(1, error)
    facing = policy.act(Pose2D(0.8, 0.0, math.pi))
    assert facing == Command(0.15, 0.0)


def test_a_policy_with_turns_of_one_sign_still_gets_home():
    policy = _policy([Command(0.15, 0.0), Command(0.0, -0.3)])
    assert policy.act(Pose2D(0.8, 0.0, 2.0)) == Command(0.0, -0.3)


def test_a_robot_that_left_homes_until_it_is_back_inside_by_the_reentry_margin():
    policy = ExplorationPolicy(
        PAPER_MOTOR_SET, 20, 0.6, 10.0, np.random.default_rng(0), reentry=0.1
    )
    assert not policy.returning(Pose2D(0.59, 0.0, 0.0))  # never left: it decides
    assert policy.returning(Pose2D(0.61, 0.0, 0.0))  # out
    assert policy.returning(Pose2D(0.59, 0.0, 0.0))  # jittered back over the edge: still out
    assert not policy.returning(Pose2D(0.49, 0.0, 0.0))  # a margin inside: it decides again
    with pytest.raises(BadField, match="reentry"):
        ExplorationPolicy(PAPER_MOTOR_SET, 20, 0.6, 10.0, np.random.default_rng(0), reentry=0.6)


def test_the_robot_stays_near_the_playpen(trace):
    _, tr = trace
    r = np.hypot(tr["robot_pose"][:, 0], tr["robot_pose"][:, 1])
    assert r.max() < 0.6 + 0.15 * 2.5  # it turns back within a hold's worth of driving
