"""The push task as a Gymnasium environment: one object, one goal, the robot's own senses.

:class:`PushEnv` is goal-conditioned in the convention of Gymnasium-Robotics'
Fetch tasks. An episode puts the robot and one object down (seeded free
places, or the ``options`` of :meth:`PushEnv.reset`), lets the robot stand
still for a few frames, and then each :meth:`PushEnv.step` holds one motor
command, ``(drive m/s, turn rad/s)`` within the body's limits, for one frame
(``1 / rate_hz`` s) and senses. The observation is a dict:

- ``observation``: what the robot perceives, and nothing of the simulator's
  truth: its own pose estimate (x, y, cos and sin of its heading), whether
  it has the object in view (its image found) and recognised (a position
  read), the object's ``min-distance`` and ``mean-index`` (0 when out of
  view), and where the robot believes the object is (below);
- ``achieved_goal``: where the robot believes the object is, the median of
  its last few sightings, kept while it is out of view (:class:`Belief`);
  ``+inf`` until it has been recognised once;
- ``desired_goal``: the goal (x, y).

:meth:`PushEnv.compute_reward` is Fetch's sparse reward, ``-1`` while the
achieved goal is farther than ``tolerance`` from the desired one, else 0,
vectorised over leading axes, so hindsight relabelling works on stored
transitions. ``info["is_success"]`` and ``info["error"]`` are judged on the
simulator's truth (the object's true distance from the goal within
``tolerance``), as a benchmark judges, and ``info["within"]`` at each of
:data:`JUDGED_AT`; ``info["frame"]`` and ``info["episode"]`` number the
frame and the episode. ``info["percepts"]`` carries the frames' full
:class:`~agent.body.Percept` (every feature the robot grounded), for agents
that read more than the observation: the planner-and-laws agent
(:class:`agent.pushagent.PushAgent`) reads its features from there.

An episode is never *terminated* (the task has no absorbing state, as in
Fetch); it is *truncated* at ``max_seconds`` of simulated time. Episode
``k`` (``reset(seed=k)``; without a seed, the one after the last) draws
from ``streams(k)``: placements, laser noise, grounding, the wheel
encoders, the faults, and the goal, so an episode is a pure function of the
experiment's seed and ``k`` (an agent that draws takes its own generator,
the push stream's ``choice``: :func:`push_streams`). Each episode has a body of its own (a fresh
pybullet world), closed at the next reset or :meth:`PushEnv.close`.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any, ClassVar

import gymnasium as gym
import numpy as np

from agent.belief import Belief
from agent.body import Body, Percept, Perception, Sensed
from agent.errors import BadRequest
from agent.loop import advance
from agent.specs import BodySpec
from agent.streams import PushStreams
from grounding.features import named
from sim.placements import point_in_disc
from sim.types import Command, Pose2D
from spec.kinds import BEARING, DISTANCE, OBJECT, POSITION

__all__ = [
    "JUDGED_AT",
    "MIN_TRAVEL",
    "Goal",
    "PushEnv",
    "check_request",
    "free_place",
    "push_streams",
]

JUDGED_AT = (0.05, 0.10)
"""The tolerances (m) every push is judged at besides its own: 5 cm, as the Fetch push
task of Gymnasium-Robotics judges success, and 10 cm, ``plan.tolerance``'s default."""
MIN_TRAVEL = 0.25
"""A drawn goal lies at least this far (m) from the object's start."""
SETTLE_FRAMES = 5
"""Frames the robot stands still after it is set down, before the first observation."""
_DISTANCE, _BEARING, _POSITION = (named(OBJECT, k) for k in (DISTANCE, BEARING, POSITION))
_PLACE_TRIES = 200
_OBSERVATION = 10  # robot x, y, cos, sin; in view, recognised; min-distance, mean-index; x, y


@dataclass(frozen=True)
class Goal:
    """Where the object should end: ``x``, ``y`` (m), optionally ``yaw`` (rad)."""

    x: float
    y: float
    yaw: float | None = None


def check_request(spec: BodySpec, object_name: str, goal: Goal) -> None:
    """Refuse, with BadRequest naming why, a push that cannot be asked for."""
    names = spec.objects.names
    if object_name not in names:
        raise BadRequest("object", f"expected one of {', '.join(names)}, got {object_name!r}")
    if goal.yaw is not None:
        raise BadRequest(
            "goal",
            "a yaw was given, but no accepted law turns the object "
            "(the pose domain moves the object's position only); give X,Y",
        )
    floor = spec.world.playpen_radius
    if math.hypot(goal.x, goal.y) > floor:
        raise BadRequest(
            "goal",
            f"({goal.x:g}, {goal.y:g}) is outside the reachable floor, "
            f"the playpen of radius {floor} m around (0, 0)",
        )


def free_place(
    rng: np.random.Generator, radius: float, keep_off: tuple[float, float] | None, gap: float
) -> tuple[float, float]:
    """A point drawn in the disc of ``radius`` at least ``gap`` from ``keep_off``."""
    for _ in range(_PLACE_TRIES):
        x, y = point_in_disc(rng, radius)
        if keep_off is None or math.hypot(x - keep_off[0], y - keep_off[1]) >= gap:
            return (x, y)
    raise BadRequest("start", f"found no free place within {radius} m in {_PLACE_TRIES} draws")


def push_streams(seed: int) -> Callable[[int], PushStreams]:
    """Episode ``k``'s generators for an experiment of ``seed``: push ``k``'s stream
    (:attr:`agent.streams.Stream.PUSH`, :class:`agent.streams.PushStreams`)."""

    def streams(episode: int) -> PushStreams:
        return PushStreams.of(seed, episode)

    return streams


def _value(features: Mapping[str, tuple[float, ...]], name: str) -> float:
    value = features.get(name, (math.nan,))[0]
    return float(value) if math.isfinite(value) else math.nan


class PushEnv(gym.Env):
    """Push ``object_name`` to a goal, with the robot's own senses (module docstring).

    ``spec``: the body; ``perception``: what the robot perceives with (its
    learned grid and shape library); ``streams(k)``: episode ``k``'s
    generators (:class:`agent.streams.PushStreams`: placements, laser noise,
    the agent's own, not drawn here, grounding, the wheel encoders, the
    faults, and the goal's when none is given);
    ``max_seconds``: the episode's length in simulated time; ``tolerance``:
    success, and the reward's threshold (m); ``film_every``: keep a picture
    from above every that many frames (:attr:`film`); ``render_mode``:
    ``"rgb_array"`` renders the playpen from above.
    """

    metadata: ClassVar[dict[str, Any]] = {"render_modes": ["rgb_array"], "render_fps": 10}

    def __init__(
        self,
        spec: BodySpec,
        perception: Perception,
        object_name: str,
        streams: Callable[[int], tuple[np.random.Generator, ...]],
        max_seconds: float,
        tolerance: float = JUDGED_AT[0],
        film_every: int | None = None,
        render_mode: str | None = None,
    ) -> None:
        if object_name not in spec.objects.names:
            names = ", ".join(spec.objects.names)
            raise BadRequest("object", f"expected one of {names}, got {object_name!r}")
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise BadRequest("render_mode", f"expected 'rgb_array' or None, got {render_mode!r}")
        self.body_spec = spec
        self.perception = perception
        self.object_name = object_name
        self.streams = streams
        self.tolerance = float(tolerance)
        self.limit = round(max_seconds * spec.rate_hz)
        self.film_every = film_every
        self.render_mode = render_mode
        self.metadata = {**self.metadata, "render_fps": spec.rate_hz}
        limits = np.array([spec.robot.max_drive, spec.robot.max_turn], dtype=np.float32)
        self.action_space = gym.spaces.Box(-limits, limits, dtype=np.float32)
        unbounded = {"low": -np.inf, "high": np.inf, "dtype": np.float64}
        self.observation_space = gym.spaces.Dict(
            {
                "observation": gym.spaces.Box(shape=(_OBSERVATION,), **unbounded),
                "achieved_goal": gym.spaces.Box(shape=(2,), **unbounded),
                "desired_goal": gym.spaces.Box(shape=(2,), **unbounded),
            }
        )
        self.body: Body | None = None
        self.goal: Goal | None = None
        self.start: dict[str, list[float]] = {}
        self.belief: Belief | None = None
        self.episode = -1

    # --- the episode --------------------------------------------------------

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[dict[str, np.ndarray], dict[str, Any]]:
        """Start episode ``seed`` (else the next one). ``options``: ``goal`` (a
        :class:`Goal` or (x, y)), ``start`` (the object's (x, y)), ``robot`` (the
        robot's (x, y, yaw)); each drawn from the episode's streams when absent."""
        super().reset(seed=seed)
        self.episode = self.episode + 1 if seed is None else int(seed)
        options = options or {}
        spec = self.body_spec
        streams = self.streams(self.episode)
        place_rng = streams.place
        floor = spec.world.playpen_radius
        margin = spec.experimenter.place_margin
        start = options.get("start")
        if start is None:
            start = free_place(place_rng, floor - margin, None, 0.0)
        elif math.hypot(*start) > floor:
            raise BadRequest(
                "start",
                f"({start[0]:g}, {start[1]:g}) is outside the playpen "
                f"(radius {floor} m around (0, 0))",
            )
        start = (float(start[0]), float(start[1]))
        yaw = place_rng.uniform(-math.pi, math.pi)
        robot = options.get("robot")
        if robot is None:
            footprint = spec.objects.get(self.object_name).footprint_radius
            gap = spec.robot.radius + footprint + spec.experimenter.clearance
            xy = free_place(place_rng, floor, start, gap)
            robot = (xy[0], xy[1], place_rng.uniform(-math.pi, math.pi))
        goal = options.get("goal")
        if goal is None:
            goal = free_place(streams.goal, floor - margin, start, MIN_TRAVEL)
        self.goal = goal if isinstance(goal, Goal) else Goal(*goal)
        check_request(spec, self.object_name, self.goal)
        self.start = {"object": [start[0], start[1], yaw], "robot": [float(v) for v in robot]}
        self._close_body()
        self.body = Body(
            spec,
            streams.noise,
            perception=self.perception,
            grounding_rng=streams.grounding,
            film_every=self.film_every,
            odometry_rng=streams.odometry,
            faults_rng=streams.faults,
        )
        self.body.stage(self.object_name, Pose2D(start[0], start[1], yaw), Pose2D(*robot))
        self.belief = Belief(spec.rate_hz, spec.laser)
        percepts = [self._see(self.body.sense())]
        for _ in range(SETTLE_FRAMES):
            percepts.append(self._see(advance(self.body, Command(0.0, 0.0))))
        return self._observation(), self._info(percepts)

    def step(
        self, action: np.ndarray
    ) -> tuple[dict[str, np.ndarray], float, bool, bool, dict[str, Any]]:
        """Hold ``action`` (drive m/s, turn rad/s; clipped to the body's limits) one frame."""
        if self.body is None:
            raise BadRequest("step", "call reset() first")
        low, high = self.action_space.low, self.action_space.high
        drive, turn = (float(v) for v in np.clip(np.asarray(action, dtype=float), low, high))
        percept = self._see(advance(self.body, Command(drive, turn)))
        observation = self._observation()
        info = self._info([percept])
        reward = float(
            self.compute_reward(observation["achieved_goal"], observation["desired_goal"], info)
        )
        truncated = self.body.frame >= self.limit
        return observation, reward, False, truncated, info

    def compute_reward(
        self, achieved_goal: np.ndarray, desired_goal: np.ndarray, info: Any
    ) -> np.ndarray:
        """Fetch's sparse reward: -1 where ``achieved_goal`` lies farther than
        ``tolerance`` from ``desired_goal`` (last axis: x, y), else 0."""
        gap = np.linalg.norm(np.asarray(achieved_goal) - np.asarray(desired_goal), axis=-1)
        return -(gap > self.tolerance).astype(np.float32)

    def render(self) -> np.ndarray | None:
        """The playpen from above (``render_mode="rgb_array"``), else None."""
        if self.render_mode != "rgb_array" or self.body is None:
            return None
        return self.body.world.render_top()

    def close(self) -> None:
        """Close the episode's simulator."""
        self._close_body()

    # --- what the robot sees, and how it is judged ----------------------------

    @property
    def frame(self) -> int:
        """Frames since the episode's body was made."""
        return 0 if self.body is None else self.body.frame

    @property
    def film(self) -> tuple[np.ndarray, ...]:
        """The pictures from above kept so far (``film_every``)."""
        return () if self.body is None else tuple(self.body.film)

    @property
    def faults(self) -> tuple:
        """What the world's faults did so far in the episode."""
        return () if self.body is None else tuple(self.body.faults.events)

    def judge(self) -> float:
        """The object's true distance from the goal (m): the simulator's, for judging."""
        assert self.body is not None
        assert self.goal is not None
        truth = self.body.world.object_pose(self.object_name)
        return math.dist((truth.x, truth.y), (self.goal.x, self.goal.y))

    def _see(self, sensed: Sensed) -> Percept:
        """Feed a frame's percept to the belief; the percept."""
        assert self.belief is not None
        self.belief.see(sensed.percept)
        return sensed.percept

    def _observation(self) -> dict[str, np.ndarray]:
        assert self.body is not None
        assert self.belief is not None
        assert self.goal is not None
        percept = self.body.percept
        assert percept is not None
        features = percept.features
        pose = percept.pose
        distance, bearing = _value(features, _DISTANCE), _value(features, _BEARING)
        position = features.get(_POSITION, (math.nan, math.nan))
        recognised = all(math.isfinite(v) for v in position)
        believed = self.belief.object
        achieved = np.full(2, np.inf) if believed is None else np.array(believed, dtype=float)
        vector = np.array(
            [
                pose.x,
                pose.y,
                math.cos(pose.yaw),
                math.sin(pose.yaw),
                float(math.isfinite(distance)),
                float(recognised),
                distance if math.isfinite(distance) else 0.0,
                bearing if math.isfinite(bearing) else 0.0,
                *(achieved if believed is not None else (0.0, 0.0)),
            ],
            dtype=float,
        )
        return {
            "observation": vector,
            "achieved_goal": achieved,
            "desired_goal": np.array([self.goal.x, self.goal.y], dtype=float),
        }

    def _info(self, percepts: list[Percept]) -> dict[str, Any]:
        error = self.judge()
        return {
            "is_success": float(error <= self.tolerance),
            "error": error,
            "within": {f"{t:.2f}": error <= t for t in JUDGED_AT},
            "percepts": tuple(percepts),
            "frame": self.frame,
            "episode": self.episode,
        }

    def _close_body(self) -> None:
        if self.body is not None:
            self.body.close()
            self.body = None
