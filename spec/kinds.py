"""The vocabulary of what a perceptual feature is: what it is of, and its kind.

The grounding's feature table (:data:`grounding.features.KINDS`) says it of
each feature it computes; the learner's output carries it
(:class:`learner.features.Feature`); the planning bridge reads a law's role
from it (:mod:`planner.roles`). Defined here, in the bottom layer, so that
each of them speaks the same words without importing the others.
"""

from __future__ import annotations

__all__ = [
    "BEARING",
    "DISTANCE",
    "HEADING",
    "HEADING_ANGLE",
    "KINDS",
    "OBJECT",
    "OWNERS",
    "POSITION",
    "ROBOT",
]

ROBOT, OBJECT = "robot", "object"
OWNERS = (ROBOT, OBJECT)
"""What a feature may be of: the robot, or the object it was grounded from."""
POSITION, HEADING, HEADING_ANGLE, BEARING, DISTANCE = (
    "position",
    "heading",
    "heading-angle",
    "bearing",
    "distance",
)
KINDS = (POSITION, HEADING, HEADING_ANGLE, BEARING, DISTANCE)
"""The kinds of quantity a feature may be: a point in the map frame (m), a unit vector
of orientation in the map frame, that orientation as an angle (rad, wrapped deltas),
an egocentric bearing (rad, 0 ahead, positive to the left), an egocentric range (m)."""
