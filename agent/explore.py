"""Exploration: the robot babbles its motors while the experimenter tends the playpen.

Each frame the body senses, the babbling policy
(:class:`~sim.policies.ExplorationPolicy`: a random command of the motor set
held for ``hold_frames``, homing outside the playpen) picks a command from the
robot's pose, and the body acts. The episode's arrays record what was sensed,
the command then sent, and the truth (the object's pose, the experimenter's
hand) for records.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np

from agent.body import Body
from agent.specs import BodySpec
from sim.policies import ExplorationPolicy
from sim.specs import FAULT_KINDS

__all__ = ["explore_episode"]

_REPORT_EVERY = 100  # frames between progress reports


def explore_episode(
    spec: BodySpec,
    motors: Sequence[tuple[float, float]],
    hold_frames: int,
    frames: int,
    object_name: str,
    rngs: tuple[np.random.Generator, ...],
    progress: Callable[[int], None] | None = None,
) -> dict[str, np.ndarray]:
    """``frames`` frames of babbling with ``object_name`` in the playpen.

    ``rngs``: the laser's noise, the experimenter's hand, the policy's choices,
    the wheel encoders' errors, the faults.
    Returns per-frame ``ranges``, ``robot_pose`` (the pose the robot
    perceived: ``pose_source``), ``odometry_pose`` (dead reckoning from the
    wheel encoders), ``truth_robot_pose`` (the simulator's), ``motor``, ``hand_moved``,
    ``object_id`` and ``truth_object_pose`` (NaN while no object is down),
    ``fault_struck`` (0, or 1 + the index in :data:`sim.specs.FAULT_KINDS` of a
    fault that struck as the frame's command was held; records only), plus the
    laser's ``angles`` and the world's ``object_names``.
    ``progress`` is called with a number of frames just done.
    """
    noise_rng, hand_rng, policy_rng, odometry_rng, faults_rng = rngs
    ranges = np.empty((frames, spec.laser.rays), dtype=np.float32)
    robot_pose = np.empty((frames, 3))
    odometry_pose = np.empty((frames, 3))
    truth_robot_pose = np.empty((frames, 3))
    motor = np.empty((frames, 2))
    hand_moved = np.zeros(frames, dtype=bool)
    object_id = np.empty(frames, dtype=np.int8)
    truth = np.full((frames, 3), np.nan)
    struck = np.zeros(frames, dtype=np.int8)
    with Body(
        spec, noise_rng, hand_rng=hand_rng, odometry_rng=odometry_rng, faults_rng=faults_rng
    ) as body:
        body.present(object_name)
        policy = ExplorationPolicy(
            motors, hold_frames, spec.world.playpen_radius, spec.rate_hz, policy_rng
        )
        for k in range(frames):
            sensed = body.sense()
            percept, true = sensed.percept, sensed.truth
            robot_pose[k] = percept.pose
            odometry_pose[k] = percept.odometry
            truth_robot_pose[k] = true.robot
            ranges[k] = percept.ranges
            hand_moved[k] = true.hand_moved
            object_id[k] = true.object_id
            if true.object_pose is not None:
                truth[k] = true.object_pose
            command = policy.act(percept.pose)
            motor[k] = command
            events = len(body.faults.events)
            body.act(command)
            if len(body.faults.events) > events:
                struck[k] = 1 + FAULT_KINDS.index(body.faults.events[events].kind)
            if progress is not None and (k + 1) % _REPORT_EVERY == 0:
                progress(_REPORT_EVERY)
        angles = body.world.angles.copy()
        object_names = np.array(body.world.object_names)
    if progress is not None:
        progress(frames % _REPORT_EVERY)
    return {
        "ranges": ranges,
        "angles": angles,
        "robot_pose": robot_pose,
        "odometry_pose": odometry_pose,
        "truth_robot_pose": truth_robot_pose,
        "motor": motor,
        "hand_moved": hand_moved,
        "object_id": object_id,
        "object_names": object_names,
        "truth_object_pose": truth,
        "fault_struck": struck,
    }
