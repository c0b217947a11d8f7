"""Random places on the floor: a point drawn uniformly in a disc.

The experimenter sets the robot and its objects down with it, and the
application draws push tasks with it; every one of them draws the radius
first, then the bearing, so a seeded placement is the same wherever it is made.
"""

from __future__ import annotations

import math

import numpy as np

__all__ = ["point_in_disc"]


def point_in_disc(rng: np.random.Generator, radius: float) -> tuple[float, float]:
    """A point uniform in the disc of ``radius`` around (0, 0): two draws of ``rng``.

    >>> x, y = point_in_disc(np.random.default_rng(0), 0.5)
    >>> math.hypot(x, y) <= 0.5
    True
    """
    r = radius * math.sqrt(rng.random())
    theta = rng.uniform(-math.pi, math.pi)
    return r * math.cos(theta), r * math.sin(theta)
