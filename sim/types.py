"""Small value types that cross the simulator's edge.

pybullet answers in nested tuples; the simulator converts them here, once, so
the rest of the code reads ``pose.yaw`` and never ``result[1][2]``.
"""

from __future__ import annotations

import math
from typing import NamedTuple

__all__ = ["Command", "Pose2D", "wrap_angle"]


class Pose2D(NamedTuple):
    """A planar pose in the map frame: position in m, yaw in rad (CCW from +x)."""

    x: float
    y: float
    yaw: float


class Command(NamedTuple):
    """A motor command: ``drive`` in m/s (forward positive), ``turn`` in rad/s (CCW positive)."""

    drive: float
    turn: float


def wrap_angle(angle: float) -> float:
    """Wrap an angle to [-pi, pi).

    >>> round(wrap_angle(3 * math.pi / 2), 6)
    -1.570796
    """
    return (angle + math.pi) % (2.0 * math.pi) - math.pi
