"""Exploration: the robot babbles its motors while the experimenter tends the playpen.

The babbling policy (:class:`~sim.policies.ExplorationPolicy`: a random
command of the motor set held for ``hold_frames``, homing outside the
playpen) runs in the robot's frame loop (:func:`agent.loop.run`), picking a
command from the robot's pose each frame; :class:`ExplorationRecord` keeps
what was sensed, the command then sent, and the truth (the object's pose,
the experimenter's hand) for records, in the arrays
:data:`agent.record.EXPLORATION_COLUMNS` declares.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np

from agent.body import Body, Perception, Sensed
from agent.curiosity import Curiosity, OutcomeCounts, outcome
from agent.loop import run
from agent.record import ExplorationRecord
from agent.specs import BodySpec
from agent.streams import ExploreStreams
from sim.policies import ExplorationPolicy
from sim.types import Command

__all__ = ["explore_episode"]

_REPORT_EVERY = 100  # frames between progress reports


class _Babbling:
    """The babbling policy as a frame policy (:class:`agent.loop.FramePolicy`)."""

    def __init__(self, policy: ExplorationPolicy) -> None:
        self.policy = policy

    def begin(self, frame: int) -> bool:
        return True

    def decide(self, frame: int, sensed: Sensed) -> Command:
        return self.policy.act(sensed.percept.pose)


class _Curious(_Babbling):
    """Curious babbling (:mod:`agent.curiosity`) as a frame policy: each new command is
    chosen by ``curiosity`` from ``counts``, which learn each full hold's outcome."""

    def __init__(
        self,
        policy: ExplorationPolicy,
        curiosity: Curiosity,
        counts: OutcomeCounts,
        rng: np.random.Generator,
    ) -> None:
        super().__init__(policy)
        self.curiosity = curiosity
        self.counts = counts
        self._rng = rng
        self._open: tuple[int, int, dict] | None = None  # cell, command, features at start

    def decide(self, frame: int, sensed: Sensed) -> Command:
        def pick() -> int:  # called only when a new command is due: once a hold
            features = dict(sensed.percept.features)
            cell = self.curiosity.cell(features)
            if self._open is not None:  # the last hold ran whole: learn its outcome
                start, command, before = self._open
                result = outcome(before, features, self.curiosity.thresholds)
                self.counts.add(start, command, result, cell)
            choice = self.curiosity.choose(self.counts, cell, self._rng)
            self._open = (cell, choice, features)
            return choice

        command = self.policy.act(sensed.percept.pose, pick)
        if self.policy.holding is None:
            self._open = None  # homing cut the hold short: it teaches nothing
        return command


def explore_episode(
    spec: BodySpec,
    motors: Sequence[tuple[float, float]],
    hold_frames: int,
    frames: int,
    object_name: str,
    streams: ExploreStreams,
    progress: Callable[[int], None] | None = None,
    curious: tuple[Perception, Curiosity, OutcomeCounts] | None = None,
) -> dict[str, np.ndarray]:
    """``frames`` frames of babbling with ``object_name`` in the playpen.

    ``streams``: the episode's generators (:class:`agent.streams.ExploreStreams`).
    Returns per-frame ``ranges``, ``robot_pose`` (the pose the robot
    perceived: ``pose_source``), ``odometry_pose`` (dead reckoning from the
    wheel encoders), ``truth_robot_pose`` (the simulator's), ``motor``, ``hand_moved``,
    ``object_id`` and ``truth_object_pose`` (NaN while no object is down),
    ``fault_struck`` (0, or 1 + the index in :data:`sim.specs.FAULT_KINDS` of a
    fault that struck as the frame's command was held; records only), plus the
    laser's ``angles`` and the world's ``object_names``.
    ``progress`` is called with a number of frames just done.

    ``curious``: babble curiously (:mod:`agent.curiosity`), perceiving online with
    the perception given, choosing by the curiosity given, and adding each hold's
    outcome to the counts given (they are updated in place).
    """
    record = ExplorationRecord(frames, spec.laser.rays)
    with Body(
        spec,
        streams.noise,
        hand_rng=streams.hand,
        perception=curious[0] if curious is not None else None,
        grounding_rng=streams.grounding if curious is not None else None,
        odometry_rng=streams.odometry,
        faults_rng=streams.faults,
    ) as body:
        body.present(object_name)
        policy = ExplorationPolicy(
            motors, hold_frames, spec.world.playpen_radius, spec.rate_hz, streams.policy
        )
        babbler = _Babbling(policy)
        if curious is not None:
            babbler = _Curious(policy, curious[1], curious[2], streams.policy)
        run(body, babbler, record, frames, progress, _REPORT_EVERY)
        angles = body.world.angles.copy()
        object_names = np.array(body.world.object_names)
    return {**record.arrays, "angles": angles, "object_names": object_names}
