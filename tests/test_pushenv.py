"""The push task as a Gymnasium environment: registered, goal-conditioned, checked, and
the robot's own agent on it pushes as ``playpen push`` does."""

from __future__ import annotations

import warnings

import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import playpen.envs
from agent.push import Goal, run_episode
from playpen.stages.push import push_in_run


@pytest.fixture
def env(default_evaluated):
    made = gymnasium.make(playpen.envs.ENV_ID, run=default_evaluated[0].path, object_name="can")
    yield made
    made.close()


def test_the_environment_passes_gymnasiums_checker(default_evaluated):
    env = playpen.envs.make_push_env(default_evaluated[0].path, "can", max_seconds=5.0)
    with warnings.catch_warnings():
        # the positions are unbounded, as in Fetch's spaces: the checker warns of infinities
        warnings.filterwarnings("ignore", message=".*infinity.*")
        warnings.filterwarnings("ignore", message=".*symmetric and normalized Box action.*")
        check_env(env)
    env.close()


def test_observations_are_goal_conditioned_and_the_reward_is_vectorised(env):
    observation, info = env.reset(seed=3, options={"start": (-0.2, 0.1), "goal": (0.2, -0.1)})
    assert set(observation) == {"observation", "achieved_goal", "desired_goal"}
    assert env.observation_space.contains(observation)
    assert np.array_equal(observation["desired_goal"], [0.2, -0.1])
    assert 0.0 <= info["is_success"] <= 1.0
    assert info["error"] == pytest.approx(np.hypot(0.4, 0.2), abs=0.02)  # the object's truth
    for _ in range(3):
        observation, reward, terminated, _, info = env.step(env.action_space.sample())
        assert not terminated
        assert reward in (-1.0, 0.0)
    unwrapped = env.unwrapped
    achieved = np.array([[0.0, 0.0], [0.2, -0.08], [5.0, 5.0]])
    rewards = unwrapped.compute_reward(achieved, np.array([0.2, -0.1]), None)
    assert rewards.tolist() == [-1.0, 0.0, -1.0]  # within 5 cm is 0, as in Fetch
    assert len(info["percepts"]) == 1


def test_an_episode_is_the_same_for_the_same_seed_and_another_for_another(env):
    first, _ = env.reset(seed=11)
    again, _ = env.reset(seed=11)
    other, _ = env.reset(seed=12)
    assert all(np.array_equal(first[k], again[k]) for k in first)
    assert not np.array_equal(first["desired_goal"], other["desired_goal"])


def test_the_planner_agent_on_the_environment_pushes_as_playpen_push_does(default_evaluated, env):
    run, config, *_ = default_evaluated
    agent = playpen.envs.planner_agent(env)
    options = {"start": (-0.15, 0.05), "goal": (0.15, -0.05)}
    observation, info = env.reset(seed=7, options=options)
    last = run_episode(env, agent, observation, info)
    assert agent.done
    pushed = push_in_run(run, config, "can", Goal(0.15, -0.05), 7, start=(-0.15, 0.05))
    assert last["error"] == pushed.final_error
    assert agent.outcome.steps == pushed.steps
    assert agent.outcome.ending.value == pushed.ending


def test_a_random_policy_runs_on_the_same_goals_until_the_episode_is_truncated(
    default_evaluated,
):
    env = playpen.envs.make_push_env(default_evaluated[0].path, "bin", max_seconds=3.0)
    rng = np.random.default_rng(0)
    observation, info = env.reset(seed=5)

    def policy(observation, info):
        return rng.uniform(env.action_space.low, env.action_space.high)

    last = run_episode(env, policy, observation, info)
    assert env.frame == round(3.0 * 10)
    assert last["frame"] == env.frame
    env.close()


def test_an_image_the_field_of_view_cuts_does_not_count_towards_lost():
    from agent.body import Percept
    from agent.pushenv import Belief
    from sim.specs import LaserSpec
    from sim.types import Pose2D

    def frame(cut: bool) -> Percept:
        unread = {"object-position": (float("nan"), float("nan"))}
        return Percept(0.0, Pose2D(0, 0, 0), np.zeros(3), unread, object_track=2, object_cut=cut)

    belief = Belief(10.0, LaserSpec())
    for _ in range(10):
        belief.see(frame(cut=True))
    assert belief.unrecognised == pytest.approx(1.0)  # never recognised: every image counts
    known = {"object-position": (0.0, 0.5)}  # beside the robot, at the edge of its view
    belief.see(Percept(0.0, Pose2D(0, 0, 0), np.zeros(3), known, object_track=2))
    assert belief.unrecognised == 0.0
    for _ in range(10):
        belief.see(frame(cut=True))
    assert belief.unrecognised == 0.0  # part of one face beside a known object: not lost
    for _ in range(10):
        belief.see(frame(cut=False))
    assert belief.unrecognised == pytest.approx(1.0)  # seen whole and not recognised


def test_the_belief_rides_out_one_misread_frame_and_forgets_old_sightings():
    from agent.body import Percept
    from agent.pushenv import Belief
    from sim.specs import LaserSpec
    from sim.types import Pose2D

    def sighting(t: float, x: float) -> Percept:
        seen = {"object-position": (x, 0.5)}
        return Percept(t, Pose2D(0, 0, 0), np.zeros(3), seen, object_track=1)

    belief = Belief(10.0, LaserSpec())
    for k, x in enumerate([0.0, 0.0, 0.3, 0.0, 0.0]):  # one frame misread 30 cm off
        belief.see(sighting(0.1 * k, x))
        assert belief.object == pytest.approx((0.0, 0.5))
    # pushed on and seen again a second later, on one frame: the old sightings are gone
    belief.see(sighting(1.5, 0.12))
    assert belief.object == pytest.approx((0.12, 0.5))
    assert belief.object_class == -1  # recognised as no class yet
    belief.see(Percept(1.6, Pose2D(0, 0, 0), np.zeros(3), {}, object_track=1, object_class=2))
    assert belief.object_class == -1  # a frame that gives no position names no class
    named = {"object-position": (0.12, 0.5)}
    belief.see(Percept(1.7, Pose2D(0, 0, 0), np.zeros(3), named, object_track=1, object_class=1))
    assert belief.object_class == 1


def test_the_belief_of_a_pushed_object_lags_until_it_has_settled():
    from agent.body import Percept
    from agent.pushenv import Belief
    from sim.specs import LaserSpec
    from sim.types import Pose2D

    def sighting(t: float, x: float) -> Percept:
        seen = {"object-position": (x, 0.5)}
        return Percept(t, Pose2D(0, 0, 0), np.zeros(3), seen, object_track=1)

    belief = Belief(10.0, LaserSpec())
    for k in range(10):  # pushed at 0.3 m/s: 3 cm a frame
        belief.see(sighting(0.1 * k, 0.03 * k))
    assert belief.object[0] == pytest.approx(0.21)  # the median lags the last, 0.27, by 6 cm
    stopped = 0.9
    assert not belief.settled(stopped)
    belief.see(sighting(1.0, 0.27))
    belief.see(sighting(1.1, 0.27))
    assert not belief.settled(stopped)  # two of five sightings since it stopped
    belief.see(sighting(1.2, 0.27))
    assert belief.settled(stopped)
    assert belief.object[0] == pytest.approx(0.27)  # where it rests


def test_the_agent_nears_an_object_it_sees_but_cannot_place_and_turns_when_it_sees_none(
    default_evaluated,
):
    from agent.body import Percept
    from planner.roles import Role, read_roles
    from playpen.records import read_features
    from playpen.run_laws import accepted_laws
    from sim.types import Pose2D

    run = default_evaluated[0]
    roles = read_roles(accepted_laws(run), read_features(run))
    approach = dict(roles.law(Role.APPROACH).command)
    turning = dict(roles.of(Role.TURN)[0].law.command)
    assert approach["drive"] > 0  # the learned approach drives; the turning law does not
    assert turning["drive"] == 0

    def first_command(features: dict, track: int, cut: bool = False) -> np.ndarray:
        made = playpen.envs.make_push_env(run.path, "bin")
        agent = playpen.envs.planner_agent(made)
        percept = Percept(
            0.0, Pose2D(0, 0, 0), np.zeros(180), features, object_track=track, object_cut=cut
        )
        info = {"frame": 0, "percepts": [percept], "episode": 7}
        command = agent({"desired_goal": np.array([0.1, 0.1])}, info)
        made.close()
        return command

    unplaced = {
        "object-position": (float("nan"), float("nan")),
        "min-distance": (0.65,),
        "mean-index": (0.0,),  # straight ahead: the approach law's context holds
    }
    assert first_command(unplaced, track=3) == pytest.approx([approach["drive"], approach["turn"]])
    turn = pytest.approx([turning["drive"], turning["turn"]])
    # seen nothing, or a scrap at the edge of the view: it looks around
    assert first_command({"object-position": (float("nan"), float("nan"))}, track=-1) == turn
    assert first_command(unplaced, track=3, cut=True) == turn


def test_a_bad_request_names_its_part_in_words_for_any_caller(default_evaluated):
    from agent.errors import BadRequest

    with pytest.raises(BadRequest, match=r"^object: expected one of bin, can, got 'cup'$"):
        playpen.envs.make_push_env(default_evaluated[0].path, "cup", max_seconds=5.0)
    env = playpen.envs.make_push_env(default_evaluated[0].path, "can", max_seconds=5.0)
    try:
        with pytest.raises(BadRequest, match=r"^start: \(2, 0\) is outside the playpen"):
            env.reset(seed=1, options={"start": (2.0, 0.0), "goal": (0.2, 0.0)})
    finally:
        env.close()
