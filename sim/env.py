"""A :class:`gymnasium.Env` over the playpen world.

Observation: ``{"ranges": (rays,) float32, "pose": (x, y, yaw) float32}``;
action: ``[drive, turn]`` within the robot's limits. There is no task, so the
reward is always 0 and an episode ends only by truncation after
``max_seconds``. ``info`` carries what an experimenter or a test may need:
``hand_moved``, ``object_id`` and the true ``object_pose`` (NaN when none).
The experimenter cycles through its objects, one per reset.
"""

from __future__ import annotations

from typing import Any, ClassVar

import gymnasium as gym
import numpy as np

from sim.experimenter import Experimenter
from sim.specs import (
    ExperimenterSpec,
    LaserSpec,
    ObjectsSpec,
    RobotSpec,
    WorldSpec,
    check_scene,
)
from sim.types import Command
from sim.world import World

__all__ = ["PlaypenEnv"]


class PlaypenEnv(gym.Env):
    """The playpen as a Gymnasium environment (``render_mode="rgb_array"`` draws from above)."""

    metadata: ClassVar[dict[str, Any]] = {"render_modes": ["rgb_array"], "render_fps": 10}

    def __init__(
        self,
        world: WorldSpec | None = None,
        robot: RobotSpec | None = None,
        laser: LaserSpec | None = None,
        objects: ObjectsSpec | None = None,
        experimenter: ExperimenterSpec | None = None,
        rate_hz: float = 10.0,
        max_seconds: float = 300.0,
        render_mode: str | None = None,
    ) -> None:
        self._specs = (
            world or WorldSpec(),
            robot or RobotSpec(),
            laser or LaserSpec(),
            objects or ObjectsSpec(),
            experimenter or ExperimenterSpec(),
        )
        check_scene(*self._specs)
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(
                f"render_mode: expected one of {self.metadata['render_modes']}, got {render_mode!r}"
            )
        self.render_mode = render_mode
        self.metadata = {**self.metadata, "render_fps": rate_hz}
        self._rate_hz = rate_hz
        self._max_frames = max(1, round(max_seconds * rate_hz))
        world_spec, robot_spec, laser_spec, _, _ = self._specs
        half = world_spec.room_size / 2
        bound = np.array([half, half, np.pi], dtype=np.float32)
        self.observation_space = gym.spaces.Dict(
            {
                "ranges": gym.spaces.Box(0.0, laser_spec.max_range, (laser_spec.rays,), np.float32),
                "pose": gym.spaces.Box(-bound, bound, dtype=np.float32),
            }
        )
        limits = np.array([robot_spec.max_drive, robot_spec.max_turn], dtype=np.float32)
        self.action_space = gym.spaces.Box(-limits, limits, dtype=np.float32)
        self._world: World | None = None
        self._experimenter: Experimenter | None = None
        self._steps = 1
        self._frame = 0
        self._resets = 0

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[dict[str, np.ndarray], dict[str, Any]]:
        super().reset(seed=seed)
        if seed is not None:
            self._resets = 0
        self.close()
        world_spec, robot_spec, laser_spec, objects_spec, exp_spec = self._specs
        noise_rng, hand_rng = self.np_random.spawn(2)
        self._world = World(world_spec, robot_spec, laser_spec, objects_spec, noise_rng)
        self._steps = self._world.steps_per_frame(self._rate_hz)
        self._experimenter = Experimenter(self._world, exp_spec, hand_rng)
        self._experimenter.set_robot_down()
        self._experimenter.start(exp_spec.objects[self._resets % len(exp_spec.objects)])
        self._resets += 1
        self._frame = 0
        return self._observe(), self._info(hand_moved=True)

    def step(
        self, action: np.ndarray
    ) -> tuple[dict[str, np.ndarray], float, bool, bool, dict[str, Any]]:
        if self._world is None or self._experimenter is None:
            raise RuntimeError("call reset() before step()")
        drive, turn = np.clip(action, self.action_space.low, self.action_space.high)
        self._world.command(Command(float(drive), float(turn)))
        self._world.step(self._steps)
        moved = self._experimenter.tend()
        self._frame += 1
        truncated = self._frame >= self._max_frames
        return self._observe(), 0.0, False, truncated, self._info(hand_moved=moved)

    def render(self) -> np.ndarray | None:
        if self.render_mode != "rgb_array" or self._world is None:
            return None
        return self._world.render_top()

    def close(self) -> None:
        if self._world is not None:
            self._world.close()
            self._world = None

    def _observe(self) -> dict[str, np.ndarray]:
        assert self._world is not None
        return {
            "ranges": self._world.scan().astype(np.float32),
            "pose": np.asarray(self._world.robot_pose(), dtype=np.float32),
        }

    def _info(self, hand_moved: bool) -> dict[str, Any]:
        assert self._world is not None
        assert self._experimenter is not None
        object_id = self._experimenter.object_id
        pose = (
            np.asarray(self._world.object_pose(self._world.object_names[object_id]))
            if object_id >= 0
            else np.full(3, np.nan)
        )
        return {"hand_moved": hand_moved, "object_id": object_id, "object_pose": pose}
