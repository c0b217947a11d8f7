"""The exploration policy: motor babbling inside the playpen.

Inside the playpen the robot draws a command at random from the motor set and
holds it for ``hold_frames`` frames. Outside, it turns towards the playpen's
centre and drives in, using the motor set's own commands: the strongest turn
of the needed sign (or of either sign, if the set has only one), then the
strongest forward drive once it faces the centre within one frame's turn.

With ``reentry`` > 0 (m), a robot that has left the playpen goes on homing
until it is that far inside the edge again (:meth:`ExplorationPolicy.returning`):
a robot turning in place on the edge, whose centre jitters across it, would
otherwise be outside every few frames and have every decision cut short.
Exploration holds its commands for seconds and uses none.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence

import numpy as np

from sim.types import Command, Pose2D, wrap_angle
from spec.fields import BadField

__all__ = ["ExplorationPolicy"]


class ExplorationPolicy:
    """Random commands from ``motor_commands`` inside a circle, homing outside it."""

    def __init__(
        self,
        motor_commands: Sequence[Command],
        hold_frames: int,
        playpen_radius: float,
        rate_hz: float,
        rng: np.random.Generator,
        reentry: float = 0.0,
    ) -> None:
        if not motor_commands:
            raise BadField("motor_commands", "expected at least one command, got none")
        if hold_frames < 1:
            raise BadField("hold_frames", f"expected at least 1, got {hold_frames}")
        self.commands = tuple(Command(*c) for c in motor_commands)
        self._hold_frames = hold_frames
        self._radius = playpen_radius
        self._rng = rng
        self._left = max((c for c in self.commands if c.turn > 0), key=_turn, default=None)
        self._right = min((c for c in self.commands if c.turn < 0), key=_turn, default=None)
        strongest = max(abs(c.turn) for c in self.commands)
        self._tolerance = strongest / rate_hz
        self._forward = max(self.commands, key=lambda c: c.drive)
        self._held: Command | None = None
        self._left_frames = 0
        if not (math.isfinite(reentry) and 0.0 <= reentry < playpen_radius):
            raise BadField(
                "reentry", f"expected a distance in [0, {playpen_radius}) m, got {reentry}"
            )
        self._reentry = reentry
        self._out = False

    def inside(self, pose: Pose2D) -> bool:
        """Whether the robot is inside the playpen, where it babbles."""
        return math.hypot(pose.x, pose.y) <= self._radius

    def returning(self, pose: Pose2D) -> bool:
        """Whether the robot should home now: it is outside the playpen, or left it and is
        not yet ``reentry`` inside the edge again (the state is kept between calls)."""
        distance = math.hypot(pose.x, pose.y)
        if distance > self._radius:
            self._out = True
        elif self._out and distance <= self._radius - self._reentry:
            self._out = False
        return self._out

    def homing(self, pose: Pose2D) -> Command:
        """The command that brings the robot back into the playpen."""
        self._held = None
        return self._homing(pose)

    @property
    def holding(self) -> Command | None:
        """The babbled command being held (None while homing or before the first)."""
        return self._held

    def act(self, pose: Pose2D, pick: Callable[[], int] | None = None) -> Command:
        """The command for this frame, given the robot's pose in the map frame.

        ``pick``, when given, chooses each new babbled command (its index in
        :attr:`commands`) instead of the uniform draw: a curious babbler's choice.
        """
        if self.inside(pose):
            if self._held is None or self._left_frames == 0:
                index = pick() if pick is not None else int(self._rng.integers(len(self.commands)))
                self._held = self.commands[index]
                self._left_frames = self._hold_frames
            self._left_frames -= 1
            return self._held
        self._held = None
        return self._homing(pose)

    def _homing(self, pose: Pose2D) -> Command:
        error = wrap_angle(math.atan2(-pose.y, -pose.x) - pose.yaw)
        if abs(error) > self._tolerance:
            preferred, other = (self._left, self._right) if error > 0 else (self._right, self._left)
            turn = preferred or other
            if turn is not None:
                return turn
        return self._forward


def _turn(command: Command) -> float:
    return command.turn
