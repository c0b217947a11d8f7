"""Exploration: the robot babbles its motors while the experimenter tends the playpen.

The babbling policy (:class:`~sim.policies.ExplorationPolicy`: a random
command of the motor set held for ``hold_frames``, homing outside the
playpen) runs in the robot's frame loop (:func:`agent.loop.run`), picking a
command from the robot's pose each frame; :class:`ExplorationRecord` keeps
what was sensed, the command then sent, and the truth (the object's pose,
the experimenter's hand) for records, in the arrays
:data:`EXPLORATION_COLUMNS` declares.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np

from agent.body import Body, Sensed
from agent.loop import run
from agent.specs import BodySpec
from agent.streams import ExploreStreams
from sim.policies import ExplorationPolicy
from sim.types import Command

__all__ = ["EXPLORATION_COLUMNS", "ExplorationRecord", "explore_episode"]

_REPORT_EVERY = 100  # frames between progress reports

EXPLORATION_COLUMNS: dict[str, tuple[type, tuple[str, ...]]] = {
    "ranges": (np.float32, ("rays",)),
    "robot_pose": (np.float64, ("3",)),
    "odometry_pose": (np.float64, ("3",)),
    "truth_robot_pose": (np.float64, ("3",)),
    "motor": (np.float64, ("2",)),
    "hand_moved": (np.bool_, ()),
    "object_id": (np.int8, ()),
    "truth_object_pose": (np.float64, ("3",)),
    "fault_struck": (np.int8, ()),
}
"""What an exploration episode records per frame, declared once: each array's dtype and
its dimensions after the frames (``rays``: the laser's)."""


class ExplorationRecord:
    """An exploration episode's frames, in the arrays :data:`EXPLORATION_COLUMNS` declares."""

    def __init__(self, frames: int, rays: int) -> None:
        sizes = {"rays": rays}
        self.arrays = {
            name: np.zeros((frames, *(sizes.get(d) or int(d) for d in dims)), dtype=dtype)
            for name, (dtype, dims) in EXPLORATION_COLUMNS.items()
        }
        self.arrays["truth_object_pose"][:] = np.nan  # NaN while no object is down

    def record(self, frame: int, sensed: Sensed, command: Command, struck: int) -> None:
        """Keep frame ``frame`` (:class:`agent.loop.Recorder`)."""
        percept, true, arrays = sensed.percept, sensed.truth, self.arrays
        arrays["robot_pose"][frame] = percept.pose
        arrays["odometry_pose"][frame] = percept.odometry
        arrays["truth_robot_pose"][frame] = true.robot
        arrays["ranges"][frame] = percept.ranges
        arrays["hand_moved"][frame] = true.hand_moved
        arrays["object_id"][frame] = true.object_id
        if true.object_pose is not None:
            arrays["truth_object_pose"][frame] = true.object_pose
        arrays["motor"][frame] = command
        arrays["fault_struck"][frame] = struck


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
