"""Dead reckoning: the robot's pose from what its wheel encoders counted.

:class:`Odometry` turns the ticks of the two wheels into the distance each
travelled (the nominal wheel radius: the robot does not know its own
wheels' errors) and integrates the differential drive's motion from a start
pose, frame by frame, along the arc's mean heading. The error grows with
the distance driven; correcting it against the background the robot has
learned is localisation's work.
"""

from __future__ import annotations

import math

from sim.specs import RobotSpec
from sim.types import Pose2D, wrap_angle

__all__ = ["Odometry"]


class Odometry:
    """The pose integrated from encoder ticks (see the module docstring)."""

    def __init__(self, robot: RobotSpec, start: Pose2D) -> None:
        self._per_tick = 2 * math.pi * robot.wheel_radius / robot.odometry.ticks_per_rev
        self._track = robot.track
        self.restart(start)

    def restart(self, start: Pose2D) -> None:
        """Integrate on from ``start``, the encoders (restarted too) reading zero there."""
        self.pose = Pose2D(*start)
        self._ticks = (0, 0)

    def update(self, ticks: tuple[int, int]) -> Pose2D:
        """The pose after the wheels counted ``ticks`` (since the encoders' restart)."""
        left = (ticks[0] - self._ticks[0]) * self._per_tick
        right = (ticks[1] - self._ticks[1]) * self._per_tick
        self._ticks = ticks
        distance = (left + right) / 2
        turn = (right - left) / self._track
        x, y, yaw = self.pose
        mid = yaw + turn / 2
        self.pose = Pose2D(
            x + distance * math.cos(mid), y + distance * math.sin(mid), wrap_angle(yaw + turn)
        )
        return self.pose
