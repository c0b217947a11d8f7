"""The experimenter: keeps one object in the playpen.

At the start of an episode it puts the episode's object at a random free place
in the playpen; whenever the robot pushes it out (its centre leaves the playpen
circle) or knocks it over, it puts it back at a random free place. A free place
keeps ``clearance`` between the object's footprint circle and the robot. If no
free place turns up in ``place_tries`` draws (the robot stands in the way), the
object stays off the floor and the experimenter tries again at the next frame.
"""

from __future__ import annotations

import math

import numpy as np

from sim.placements import point_in_disc
from sim.specs import ExperimenterSpec
from sim.types import Pose2D
from sim.world import World

__all__ = ["Experimenter"]


class Experimenter:
    """Tends the playpen of ``world``; ``rng`` draws every placement."""

    def __init__(self, world: World, spec: ExperimenterSpec, rng: np.random.Generator) -> None:
        self._world = world
        self._spec = spec
        self._rng = rng
        self._radius = world.world_spec.playpen_radius
        self.current: str | None = None
        self.in_playpen = False

    @property
    def object_id(self) -> int:
        """Id of the object in the playpen, or -1 when none is there."""
        if self.current is None or not self.in_playpen:
            return -1
        return self._world.object_names.index(self.current)

    def set_robot_down(self) -> Pose2D:
        """Put the robot at rest at a random place and heading inside the playpen."""
        rng = self._rng
        reach = max(self._radius - self._world.robot_spec.radius, 0.0)
        x, y = point_in_disc(rng, reach)
        pose = Pose2D(x, y, rng.uniform(-math.pi, math.pi))
        self._world.reset_robot(pose)
        return pose

    def start(self, name: str) -> bool:
        """Begin an episode with object ``name``; the others are taken away.

        Returns whether the object was put down (it may have to wait).
        """
        for other in self._world.object_names:
            self._world.park_object(other)
        self.current = name
        self.in_playpen = False
        return self._try_place()

    def tend(self) -> bool:
        """Look at the playpen once; returns True when the object was moved by hand."""
        if self.current is None:
            return False
        if self.in_playpen:
            pose = self._world.object_pose(self.current)
            inside = math.hypot(pose.x, pose.y) <= self._radius
            if inside and self._world.object_upright(self.current):
                return False
            self._world.park_object(self.current)
            self.in_playpen = False
            return self._try_place() or True
        return self._try_place()

    def _try_place(self) -> bool:
        assert self.current is not None
        spec = self._world.objects_spec.get(self.current)
        robot = self._world.robot_pose()
        keep_off = self._world.robot_spec.radius + spec.footprint_radius + self._spec.clearance
        reach = self._radius - self._spec.place_margin
        rng = self._rng
        for _ in range(self._spec.place_tries):
            x, y = point_in_disc(rng, reach)
            if math.hypot(x - robot.x, y - robot.y) >= keep_off:
                self._world.place_object(self.current, Pose2D(x, y, rng.uniform(-math.pi, math.pi)))
                self.in_playpen = True
                return True
        return False
