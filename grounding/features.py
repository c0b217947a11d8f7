"""The perceptual features, named as the design names them (names are API).

| name | dim | meaning |
| --- | --- | --- |
| ``robot-position`` | 2 | robot centre in the map frame, m |
| ``robot-heading`` | 2 | unit vector of the robot's heading |
| ``mean-index`` | 1 | mean bearing of the object image's rays, rad, 0 ahead, + left |
| ``min-distance`` | 1 | closest range of the object image, m |
| ``object-position`` | 2 | centre of the object's shape model in the map frame, m |
| ``object-heading`` | 2 | unit vector of the shape model's orientation |
| ``robot-heading-angle`` | 1 | the robot's heading as an angle, rad (wrapped deltas) |
| ``object-heading-angle`` | 1 | the shape model's orientation as an angle, rad (wrapped deltas) |

A failure is NaN in every component. ``robot-heading-angle`` is the scalar
form of ``robot-heading`` that the self-model needs (a turning law moves it
``up`` or ``down``), and ``object-heading-angle`` that of ``object-heading``,
so that the learner can find laws that turn the object (a push off its centre
turns a box); it fails with ``object-heading``, for a round model (no heading
to read) and wherever the pose does. Their changes must be wrapped to
[-pi, pi), see :data:`ANGULAR`. The angle is in the class model's own frame,
so only its changes within one class mean anything (the grounder reads no
pose at the frame a track's class changes).

Each feature also says what it is of and what kind of quantity it is
(:data:`KINDS`, in the words of :mod:`spec.kinds`): the robot or the object it
was grounded from, and a position, a heading (unit vector), a heading angle,
a bearing or a distance.
Whoever reads a feature's role (the planning bridge, the robot's monitor)
reads it from there, never from the feature's name.
"""

from __future__ import annotations

from spec.kinds import BEARING, DISTANCE, HEADING, HEADING_ANGLE, OBJECT, POSITION, ROBOT

__all__ = ["ANGULAR", "FEATURES", "KINDS", "OBJECT_FEATURES", "ROBOT_FEATURES", "named"]

ROBOT_FEATURES: dict[str, int] = {
    "robot-position": 2,
    "robot-heading": 2,
    "robot-heading-angle": 1,
}
OBJECT_FEATURES: dict[str, int] = {
    "mean-index": 1,
    "min-distance": 1,
    "object-position": 2,
    "object-heading": 2,
    "object-heading-angle": 1,
}
FEATURES: dict[str, int] = {**ROBOT_FEATURES, **OBJECT_FEATURES}
"""Every feature's name and dimension, in the design's order."""

KINDS: dict[str, tuple[str, str]] = {
    "robot-position": (ROBOT, POSITION),
    "robot-heading": (ROBOT, HEADING),
    "robot-heading-angle": (ROBOT, HEADING_ANGLE),
    "mean-index": (OBJECT, BEARING),
    "min-distance": (OBJECT, DISTANCE),
    "object-position": (OBJECT, POSITION),
    "object-heading": (OBJECT, HEADING),
    "object-heading-angle": (OBJECT, HEADING_ANGLE),
}
"""Every feature's owner and kind, by name: ``(of, kind)``."""

ANGULAR: frozenset[str] = frozenset(
    name for name, (_, kind) in KINDS.items() if kind == HEADING_ANGLE
)
"""Scalar features that are angles: their changes wrap around."""


def named(of: str, kind: str) -> str:
    """The name of the feature of ``of`` (robot or object) of ``kind``.

    >>> named(ROBOT, POSITION)
    'robot-position'
    """
    found = [name for name, role in KINDS.items() if role == (of, kind)]
    if len(found) != 1:
        raise KeyError(f"features: expected one {kind} of the {of}, found {len(found)}")
    return found[0]
