"""A :class:`gymnasium.Env` over the robot's body (:class:`~agent.body.Body`).

Observation: ``{"ranges": (rays,) float32, "pose": (x, y, yaw) float32}``;
action: ``[drive, turn]`` within the robot's limits. There is no task, so the
reward is always 0 and an episode ends only by truncation after
``max_seconds``. ``info`` carries what an experimenter or a test may need:
``hand_moved``, ``object_id``, the true ``object_pose`` (NaN when none) and
the true ``robot_pose``, and ``faults``, what the world's faults did so far
this episode (``(seconds, kind, detail)`` each). ``faults`` (a
:class:`~sim.specs.FaultSpec`) makes faults strike at random; :meth:`PlaypenEnv.inject`
strikes one now. The observed pose is the robot's own (``pose_source=
"estimate"``, the default as in the config: dead reckoning from where it was
set down, localised against the background it maps as it goes, see
:mod:`agent.body`); ``"truth"`` observes the simulator's.
The experimenter cycles through its objects, one per reset.

The env runs on the same body as exploration, evaluation and pushes: a
step is :meth:`Body.act` then :meth:`Body.sense`, so the Gymnasium checker
checks the code that runs the experiments. Each reset spawns the body's
laser-noise and experimenter generators from the env's ``np_random``, the
wheel encoders' from the laser's and the faults' from the experimenter's.
"""

from __future__ import annotations

from typing import Any, ClassVar

import gymnasium as gym
import numpy as np

from agent.body import Body, Sensed
from agent.loop import advance
from agent.specs import BodySpec
from grounding.specs import DEFAULT_POSE_SOURCE
from sim import specs
from sim.types import Command

__all__ = ["PlaypenEnv"]


class PlaypenEnv(gym.Env):
    """The playpen as a Gymnasium environment (``render_mode="rgb_array"`` draws from above)."""

    metadata: ClassVar[dict[str, Any]] = {"render_modes": ["rgb_array"], "render_fps": 10}

    def __init__(
        self,
        world: specs.WorldSpec | None = None,
        robot: specs.RobotSpec | None = None,
        laser: specs.LaserSpec | None = None,
        objects: specs.ObjectsSpec | None = None,
        experimenter: specs.ExperimenterSpec | None = None,
        rate_hz: float = 10.0,
        max_seconds: float = 300.0,
        render_mode: str | None = None,
        pose_source: str = DEFAULT_POSE_SOURCE,
        faults: specs.FaultSpec | None = None,
    ) -> None:
        self._specs = (
            world or specs.WorldSpec(),
            robot or specs.RobotSpec(),
            laser or specs.LaserSpec(),
            objects or specs.ObjectsSpec(),
            experimenter or specs.ExperimenterSpec(),
        )
        specs.check_scene(*self._specs)
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(
                f"render_mode: expected one of {self.metadata['render_modes']}, got {render_mode!r}"
            )
        self.render_mode = render_mode
        self.metadata = {**self.metadata, "render_fps": rate_hz}
        self._rate_hz = rate_hz
        self._pose_source = pose_source
        self._faults = faults or specs.FaultSpec()
        self._body_spec()  # checks it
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
        self._body: Body | None = None
        self._frame = 0
        self._resets = 0

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[dict[str, np.ndarray], dict[str, Any]]:
        super().reset(seed=seed)
        if seed is not None:
            self._resets = 0
        self.close()
        noise_rng, hand_rng = self.np_random.spawn(2)
        (odometry_rng,) = noise_rng.spawn(1)  # spawning draws nothing: the laser's noise as before
        (faults_rng,) = hand_rng.spawn(1)
        self._body = Body(
            self._body_spec(),
            noise_rng,
            hand_rng,
            odometry_rng=odometry_rng,
            faults_rng=faults_rng,
        )
        objects = self._specs[-1].objects
        self._body.present(objects[self._resets % len(objects)])
        self._resets += 1
        self._frame = 0
        return self._observe(self._body.sense())

    def step(
        self, action: np.ndarray
    ) -> tuple[dict[str, np.ndarray], float, bool, bool, dict[str, Any]]:
        if self._body is None:
            raise RuntimeError("call reset() before step()")
        drive, turn = np.clip(action, self.action_space.low, self.action_space.high)
        sensed = advance(self._body, Command(float(drive), float(turn)))
        self._frame += 1
        truncated = self._frame >= self._max_frames
        observation, info = self._observe(sensed)
        return observation, 0.0, False, truncated, info

    def inject(self, kind: str) -> None:
        """Strike a fault of ``kind`` (one of :data:`sim.specs.FAULT_KINDS`) now; it shows
        from the next step on."""
        if self._body is None:
            raise RuntimeError("call reset() before inject()")
        self._body.inject(kind)

    def _body_spec(self) -> BodySpec:
        return BodySpec(
            *self._specs,
            rate_hz=self._rate_hz,
            pose_source=self._pose_source,
            faults=self._faults,
        )

    def render(self) -> np.ndarray | None:
        if self.render_mode != "rgb_array" or self._body is None:
            return None
        return self._body.world.render_top()

    def close(self) -> None:
        if self._body is not None:
            self._body.close()
            self._body = None

    def _observe(self, sensed: Sensed) -> tuple[dict[str, np.ndarray], dict[str, Any]]:
        assert self._body is not None
        truth = sensed.truth
        observation = {
            "ranges": sensed.percept.ranges.astype(np.float32),
            "pose": np.asarray(sensed.percept.pose, dtype=np.float32),
        }
        pose = np.full(3, np.nan) if truth.object_pose is None else np.asarray(truth.object_pose)
        info = {
            "hand_moved": truth.hand_moved,
            "object_id": truth.object_id,
            "object_pose": pose,
            "robot_pose": np.asarray(truth.robot),
            "faults": [(e.seconds, e.kind, e.detail) for e in self._body.faults.events],
        }
        return observation, info
