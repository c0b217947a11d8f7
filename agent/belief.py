"""Where the robot believes the object is, kept from frame to frame of its percepts.

The push task's environment (:mod:`agent.pushenv`, for its ``achieved_goal``)
and the planner-and-laws agent (:mod:`agent.pushagent`, to plan, to stop and
to give up) each keep one, fed the same percepts.
"""

from __future__ import annotations

import math

import numpy as np

from agent.body import Percept
from grounding.features import named
from sim.specs import LaserSpec
from sim.types import Pose2D, wrap_angle
from spec.kinds import OBJECT, POSITION

__all__ = ["Belief"]

_OBJECT_POSITION = named(OBJECT, POSITION)
_SIGHTINGS = 5  # the belief is the median of the sightings of the last this many frames
_VIEW_MARGIN = math.radians(15)  # the believed object is looked at this far inside the view


class Belief:
    """Where the robot believes the object is: the median of its sightings over the last
    few frames (the object stands still unless pushed; the median rides out a
    misrecognised frame), kept while the object is out of view. Sightings
    older than that are forgotten: a bin pushed face-on is recognised on a
    few frames in ten, and the median of its last five sightings, a second
    old, stopped a push 15 cm past its goal (fresh seed 107). When the robot sees the object
    moved (its track broke where no motion explains it) the old sightings are
    forgotten and ``moves`` counts one more. ``unrecognised`` is how long (s),
    since the robot last recognised the object (gave it a position), it has seen
    the object whole without recognising it, or has looked where it believes the
    object is (well inside the laser's field of view and reach) and seen nothing.
    Once the robot knows where the object is, an image the field of view cuts
    does not count: beside the object, as a move around it passes, the robot
    sees a part of one face, which pins no pose (on fresh seed 103, 87 of the
    101 frames that ended a bin's push as lost). Before it has recognised the
    object once, every unrecognised image counts, so an object it never
    recognises ends the look around as soon as ``lost_seconds`` have passed.
    ``object_class`` is the shape class of its last recognition (-1: none yet)."""

    def __init__(self, rate_hz: float, laser: LaserSpec) -> None:
        self.object: tuple[float, float] | None = None
        self.object_class = -1
        self.moves = 0
        self.unrecognised = 0.0
        self._frame = 1.0 / rate_hz
        self._half_view = math.radians(laser.fov_deg) / 2 - _VIEW_MARGIN
        self._reach = laser.max_range
        self._sightings: list[tuple[float, float, float]] = []  # time, x, y

    def _in_view(self, pose: Pose2D) -> bool:
        """Whether the believed object lies well inside the laser's view from ``pose``."""
        if self.object is None:
            return False
        dx, dy = self.object[0] - pose.x, self.object[1] - pose.y
        bearing = wrap_angle(math.atan2(dy, dx) - pose.yaw)
        return abs(bearing) <= self._half_view and math.hypot(dx, dy) < self._reach

    def see(self, percept: Percept) -> None:
        """Take in one frame's percept."""
        if percept.object_moved:
            self.moves += 1
            self._sightings = []
        position = percept.features.get(_OBJECT_POSITION)
        if position is not None and all(math.isfinite(v) for v in position):
            since = percept.time - (_SIGHTINGS - 0.5) * self._frame
            recent = [s for s in self._sightings if s[0] > since]
            self._sightings = [*recent, (percept.time, *position[:2])]
            _, x, y = np.median(np.asarray(self._sightings, dtype=float), axis=0)
            self.object = (float(x), float(y))
            self.unrecognised = 0.0
            if percept.object_class >= 0:
                self.object_class = percept.object_class
        else:
            # a cut image of an object it knows is a part of a face seen from beside
            beside = percept.object_cut and self.object is not None
            if (percept.object_track >= 0 and not beside) or self._in_view(percept.pose):
                self.unrecognised += self._frame

    def settled(self, since: float) -> bool:
        """Whether the belief is made of sightings taken after ``since`` (s): most of the
        sightings it is the median of are, so that an object at rest since then is
        believed where it rests, not where it was while it moved."""
        later = sum(1 for time, _, _ in self._sightings if time > since)
        return later > len(self._sightings) // 2 and later * 2 > _SIGHTINGS

    def within(self, point: tuple[float, float], tolerance: float) -> bool:
        """Whether the object is believed within ``tolerance`` of ``point``."""
        return self.object is not None and math.dist(self.object, point) <= tolerance
