"""The robot's wheel encoders: ticks counted as each wheel turns.

An :class:`Encoders` reads the wheels' joint angles from the simulator and
counts whole ticks of them (:class:`~sim.specs.OdometrySpec`), with the
errors a real robot's odometry has: each wheel's effective radius is off by
a share drawn once (``scale_error``), and each frame the travel counted is
off by a share drawn afresh (``slip``). Without a generator it counts
exactly, to the tick. What the ticks mean (a pose) is the robot's own
business: :mod:`agent.odometry`.
"""

from __future__ import annotations

import math

import numpy as np

from sim.specs import OdometrySpec
from sim.world import World

__all__ = ["Encoders"]


class Encoders:
    """The two wheel encoders of ``world``'s robot (left, right)."""

    def __init__(
        self, world: World, spec: OdometrySpec, rng: np.random.Generator | None = None
    ) -> None:
        self._world = world
        self._spec = spec
        self._rng = rng
        self._scale = np.ones(2)
        if rng is not None and spec.scale_error > 0:
            self._scale = 1.0 + rng.normal(0.0, spec.scale_error, 2)
        self.restart()

    def restart(self) -> None:
        """Count from zero again: the robot was set down (its wheels' angles reset)."""
        self._last = np.array(self._world.wheel_angles())
        self._turned = np.zeros(2)

    def read(self) -> tuple[int, int]:
        """The ticks each wheel has counted since :meth:`restart`."""
        now = np.array(self._world.wheel_angles())
        turned = (now - self._last) * self._scale
        self._last = now
        if self._rng is not None and self._spec.slip > 0:
            turned = turned * (1.0 + self._rng.normal(0.0, self._spec.slip, 2))
        self._turned += turned
        ticks = np.floor(self._turned / (2 * math.pi) * self._spec.ticks_per_rev)
        return (int(ticks[0]), int(ticks[1]))
