"""How often the robot sees the experimenter's hand as the experimenter's own flag
says it moved the object (benchmarks and tests only).

The flag ``hand_moved`` is the experimenter's; ``perceived_move`` is the robot's
(:class:`grounding.grounder.FrameGrounding`: the object's track broke where no
motion explains it, and its model no longer fits where it was; the flag is dated
to the jump). The robot can only see a move when it next sees the object, so
each hand move is judged at the first sighting after it, and only when the
object was seen before it in the same episode (a first placement has nothing to
be compared with).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

__all__ = ["InterventionAgreement", "intervention_agreement"]


@dataclass(frozen=True)
class InterventionAgreement:
    """``hand_moves`` judged, ``seen`` of them perceived at the next sighting; ``perceived``
    moves, ``explained`` of them by a hand move since the sighting before."""

    hand_moves: int
    seen: int
    perceived: int
    explained: int

    @property
    def recall(self) -> float:
        """Share of the experimenter's moves the robot saw (NaN with none)."""
        return self.seen / self.hand_moves if self.hand_moves else float("nan")

    @property
    def precision(self) -> float:
        """Share of the robot's perceived moves the experimenter made (NaN with none)."""
        return self.explained / self.perceived if self.perceived else float("nan")


def intervention_agreement(trace: Mapping[str, np.ndarray]) -> InterventionAgreement:
    """The agreement of ``perceived_move`` with ``hand_moved`` over a grounded trace."""
    episode, seen = trace["episode"], trace["object_track"] >= 0
    hand, perceived = trace["hand_moved"], trace["perceived_move"]
    counts = np.zeros(4, dtype=int)  # hand moves, seen, perceived, explained
    current, sighted, pending = None, False, False
    for k in range(len(episode)):
        if episode[k] != current:
            current, sighted, pending = episode[k], False, False
        pending |= bool(hand[k])
        if not seen[k]:
            continue
        if pending and sighted:
            counts[0] += 1
            counts[1] += bool(perceived[k])
        if perceived[k]:
            counts[2] += 1
            counts[3] += pending
        sighted, pending = True, False
    return InterventionAgreement(*(int(c) for c in counts))
