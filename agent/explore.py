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

from agent.body import Body, Sensed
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


def explore_episode(
    spec: BodySpec,
    motors: Sequence[tuple[float, float]],
    hold_frames: int,
    frames: int,
    object_name: str,
    streams: ExploreStreams,
    progress: Callable[[int], None] | None = None,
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
    """
    record = ExplorationRecord(frames, spec.laser.rays)
    with Body(
        spec,
        streams.noise,
        hand_rng=streams.hand,
        odometry_rng=streams.odometry,
        faults_rng=streams.faults,
    ) as body:
        body.present(object_name)
        policy = ExplorationPolicy(
            motors, hold_frames, spec.world.playpen_radius, spec.rate_hz, streams.policy
        )
        run(body, _Babbling(policy), record, frames, progress, _REPORT_EVERY)
        angles = body.world.angles.copy()
        object_names = np.array(body.world.object_names)
    return {**record.arrays, "angles": angles, "object_names": object_names}
