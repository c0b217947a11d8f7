"""An evaluation episode: the robot runs one law wherever it would babble.

Set up as exploration is: the experimenter tends the playpen, the objects
take turns (``turn`` frames each, cycling), and outside the playpen the robot
homes until it is ``reentry`` inside the edge again. Inside, the
:class:`~agent.runner.LawRunner` runs the target law through the
back-chaining executive over the laws in play, deciding every learner step;
the robot perceives online (:class:`~agent.body.Perception`). The episode
runs in the robot's frame loop (:func:`agent.loop.run`): the law under test
is its policy, :class:`EpisodeArrays` its recorder.

How long the episode runs is the caller's: at most ``frames``, and when a
``look`` is given it is asked, between two decisions, every ``look_every``
decisions from frame ``earliest`` on, whether the evidence so far decides;
the episode ends at the first yes.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from agent.body import Body, Perception, Sensed
from agent.loop import run
from agent.runner import LawRunner
from agent.specs import BodySpec
from agent.streams import EvaluateStreams
from grounding.features import FEATURES
from learner.laws import ControlLaw
from planner.executive import PAPER, Chaining
from sim.policies import ExplorationPolicy
from sim.types import Command

__all__ = ["EvaluationSchedule", "evaluation_episode", "homing_reentry"]

Look = Callable[[dict[str, np.ndarray]], bool]
"""Asked with the episode's frames so far: whether the evidence decides (end now)."""


@dataclass(frozen=True)
class EvaluationSchedule:
    """How an evaluation episode runs: at most ``frames``; the objects' ``turn`` (frames,
    at least one); a learner step of ``decide_every`` frames; and when to ``look`` at
    the evidence (from frame ``earliest``, every ``look_every`` decisions)."""

    frames: int
    turn: int
    decide_every: int
    look: Look | None = None
    earliest: int = 0
    look_every: int = 1


def homing_reentry(
    spec: BodySpec, motors: Sequence[tuple[float, float]], decide_every: int
) -> float:
    """How far inside the edge a robot that left the playpen homes to (m): one learner
    step of its fastest forward drive, at most half the playpen's radius."""
    drive = max(max(pair[0] for pair in motors), 0.0)
    return min(drive * decide_every / spec.rate_hz, spec.world.playpen_radius / 2)


def evaluation_episode(
    spec: BodySpec,
    perception: Perception,
    laws: Sequence[ControlLaw],
    target: str,
    motors: Sequence[tuple[float, float]],
    hold_frames: int,
    schedule: EvaluationSchedule,
    streams: EvaluateStreams,
    chaining: Chaining = PAPER,
) -> dict[str, np.ndarray]:
    """Run law ``target`` among ``laws`` for one episode; its per-frame arrays.

    ``streams``: the episode's generators (:class:`agent.streams.EvaluateStreams`).
    The arrays:
    each feature by name, ``motor``, ``hand_moved`` (the experimenter's flag,
    for records), ``perceived_move`` (the robot saw the object moved by a hand),
    ``object_track`` (-1: not seen), ``episode``, ``robot_pose`` (as the robot
    perceived it), ``truth_robot_pose`` and ``truth_object_pose`` (the simulator's, for
    records only), ``decided`` (a command was chosen at this
    frame) and ``ran`` (the target's own context held, so its command was
    chosen), meaningful where ``decided``.
    """
    arrays = EpisodeArrays(schedule.frames)
    runner = LawRunner(laws, motors, schedule.decide_every, streams.choice, chaining)
    with Body(
        spec,
        streams.noise,
        streams.hand,
        perception,
        streams.grounding,
        odometry_rng=streams.odometry,
        faults_rng=streams.faults,
    ) as body:
        # the babbling policy only homes here (inside, the runner chooses): it draws nothing
        reentry = homing_reentry(spec, motors, schedule.decide_every)
        homing = ExplorationPolicy(
            motors, hold_frames, spec.world.playpen_radius, spec.rate_hz, streams.choice, reentry
        )
        trial = _Trial(body, runner, homing, target, schedule, arrays, spec.experimenter.objects)
        stop = run(body, trial, arrays, schedule.frames)
    return arrays.upto(stop)


class _Trial:
    """The law under test as a frame policy (:class:`agent.loop.FramePolicy`): the
    objects take turns, the evidence is looked at between decisions, the robot homes
    outside the playpen and runs the target law (back-chaining) inside it."""

    def __init__(
        self,
        body: Body,
        runner: LawRunner,
        homing: ExplorationPolicy,
        target: str,
        schedule: EvaluationSchedule,
        arrays: EpisodeArrays,
        names: Sequence[str],
    ) -> None:
        self.body, self.runner, self.homing, self.target = body, runner, homing, target
        self.schedule, self.arrays, self.names = schedule, arrays, names
        self.turn = max(schedule.turn, 1)
        self.made = self.looked = 0  # decisions so far, and when the evidence was last looked at

    def begin(self, frame: int) -> bool:
        schedule, runner = self.schedule, self.runner
        if frame % self.turn == 0 and (frame == 0 or len(self.names) > 1):
            self.body.present(self.names[(frame // self.turn) % len(self.names)])
            runner.release()
            runner.forget()
        if (
            schedule.look is not None
            and frame >= schedule.earliest
            and self.made >= self.looked + schedule.look_every
            and runner.idle
        ):
            self.looked = self.made
            if schedule.look(self.arrays.upto(frame)):
                return False
        return True

    def decide(self, frame: int, sensed: Sensed) -> Command:
        pose = sensed.percept.pose
        if self.homing.returning(pose):
            self.runner.release()
            return self.homing.homing(pose)
        command, decision = self.runner.step(self.target, sensed.percept.features)
        if decision is not None:
            self.arrays.decided[frame] = True
            self.arrays.ran[frame] = decision.law == self.target
            self.made += 1
        return command


class EpisodeArrays:
    """The per-frame arrays of an evaluation episode of at most ``n`` frames."""

    def __init__(self, n: int) -> None:
        self.features = {name: np.full((n, dim), np.nan) for name, dim in FEATURES.items()}
        self.motor = np.zeros((n, 2))
        self.robot_pose = np.zeros((n, 3))
        self.truth_robot_pose = np.zeros((n, 3))
        self.truth = np.full((n, 3), np.nan)
        self.hand_moved = np.zeros(n, dtype=bool)
        self.perceived_move = np.zeros(n, dtype=bool)
        self.object_track = np.full(n, -1, dtype=np.int32)
        self.decided = np.zeros(n, dtype=bool)
        self.ran = np.zeros(n, dtype=bool)

    def record(self, k: int, sensed: Sensed, command: Command, struck: int = 0) -> None:
        """Frame ``k``'s percept and truth, and the command then held
        (:class:`agent.loop.Recorder`; a fault that struck is not kept here)."""
        self.motor[k] = command
        self.robot_pose[k] = sensed.percept.pose
        self.truth_robot_pose[k] = sensed.truth.robot
        if sensed.truth.object_pose is not None:
            self.truth[k] = sensed.truth.object_pose
        for name, value in sensed.percept.features.items():
            self.features[name][k] = value
        self.hand_moved[k] = sensed.truth.hand_moved
        if sensed.percept.object_moved:  # seen now, dated back to when it showed
            self.perceived_move[k - sensed.percept.object_moved_ago] = True
        self.object_track[k] = sensed.percept.object_track

    def upto(self, k: int) -> dict[str, np.ndarray]:
        """Frames ``0 .. k - 1``, by name (views, not copies)."""
        return {
            **{name: values[:k] for name, values in self.features.items()},
            "motor": self.motor[:k],
            "robot_pose": self.robot_pose[:k],
            "truth_robot_pose": self.truth_robot_pose[:k],
            "truth_object_pose": self.truth[:k],
            "hand_moved": self.hand_moved[:k],
            "perceived_move": self.perceived_move[:k],
            "object_track": self.object_track[:k],
            "episode": np.zeros(k, dtype=np.int32),
            "decided": self.decided[:k],
            "ran": self.ran[:k],
        }
