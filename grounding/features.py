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
"""

from __future__ import annotations

__all__ = ["ANGULAR", "FEATURES", "OBJECT_FEATURES", "ROBOT_FEATURES"]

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

ANGULAR: frozenset[str] = frozenset({"robot-heading-angle", "object-heading-angle"})
"""Scalar features that are angles: their changes wrap around."""
