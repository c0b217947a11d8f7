"""The Gymnasium wrapper: the env checker and two-instance determinism."""

from __future__ import annotations

import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

from agent.env import PlaypenEnv
from spec.fields import BadField


def test_passes_the_gymnasium_env_checker():
    env = PlaypenEnv(max_seconds=3.0, render_mode="rgb_array")
    try:
        check_env(env, skip_render_check=False)
    finally:
        env.close()


def test_two_instances_with_one_seed_step_identically():
    a, b = PlaypenEnv(max_seconds=2.0), PlaypenEnv(max_seconds=2.0)
    try:
        oa, _ = a.reset(seed=11)
        ob, _ = b.reset(seed=11)
        a.action_space.seed(5)
        actions = [a.action_space.sample() for _ in range(20)]
        for action in actions:
            oa, _, _, ta, ia = a.step(action)
            ob, _, _, tb, ib = b.step(action)
            assert np.array_equal(oa["ranges"], ob["ranges"])
            assert np.array_equal(oa["pose"], ob["pose"])
            assert ta == tb
            assert np.array_equal(ia["object_pose"], ib["object_pose"])
        assert ta  # 20 frames at 10 Hz reach the 2 s limit
    finally:
        a.close()
        b.close()


def test_resets_cycle_the_objects():
    env = PlaypenEnv(max_seconds=1.0)
    try:
        ids = [env.reset(seed=0 if i == 0 else None)[1]["object_id"] for i in range(3)]
        assert ids == [0, 1, 0]
    finally:
        env.close()


def test_the_observed_pose_is_the_robots_own():
    env = PlaypenEnv(max_seconds=20.0)
    observation, info = env.reset(seed=3)
    seen, true = [], []
    for _ in range(150):
        observation, _, _, _, info = env.step(np.array([0.15, 0.3], dtype=np.float32))
        seen.append(observation["pose"])
        true.append(info["robot_pose"])
    env.close()
    error = np.hypot(*(np.array(seen)[:, :2] - np.array(true)[:, :2]).T)
    assert error.max() < 0.03
    assert error.max() > 0  # its own estimate, not the simulator's pose
    with pytest.raises(BadField, match="pose_source"):
        PlaypenEnv(pose_source="guess")
