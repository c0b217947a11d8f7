"""Tracking: one identity per object across frames.

A track continues while the object of interest keeps turning up where motion
can explain it: its image's centroid moved at most ``max_speed * dt +
jump_tolerance`` since it was last seen, and it was seen within ``max_gap``
seconds, in the same recording session. Anything else (the experimenter
lifting the object to a new place, a long time out of view, a new episode)
starts a new track, so no change is ever measured across it. The grounder
also splits a track when the object's shape model stops fitting where it was
(see ``Grounder``), which catches a hand move to a nearby place.

The robot sees a hand's move only when it sees the object again: the move
happened somewhere in the frames since it last saw it where it was.
:func:`moved_spans` marks where the object vanished and where it turned up
again, so no change is measured across the move (the object lifted out of
view mid-step is no failure of whatever the robot was doing).
"""

from __future__ import annotations

import math

import numpy as np

__all__ = ["Tracker", "moved_spans"]


class Tracker:
    """Assigns track ids (0, 1, 2, ...) to successive sightings.

    ``jumped`` says whether the last sighting opened a new track because the
    object turned up further from where it was last seen than motion could
    have taken it in the time (at most ``max_gap`` of it: unseen, an object
    does not move by itself), not merely after a while out of view.
    """

    def __init__(self, max_speed: float, jump_tolerance: float, max_gap: float) -> None:
        self._max_speed = max_speed
        self._tolerance = jump_tolerance
        self._max_gap = max_gap
        self._next = 0
        self._current = -1
        self._last: tuple[float, int, float, float] | None = None  # t, session, x, y
        self.jumped = False

    def update(self, t: float, session: int, centroid: np.ndarray | None) -> int:
        """The track of this frame's sighting (``centroid`` in the map), -1 for none."""
        if centroid is None:
            return -1
        x, y = float(centroid[0]), float(centroid[1])
        last = self._last
        continues = False
        self.jumped = False
        if last is not None and session == last[1]:
            dt = t - last[0]
            jump = math.hypot(x - last[2], y - last[3])
            if 0 < dt <= self._max_gap:
                continues = jump <= self._max_speed * dt + self._tolerance
            reach = self._max_speed * min(max(dt, 0.0), self._max_gap) + self._tolerance
            self.jumped = not continues and jump > reach
        if not continues:
            self._current = self._next
            self._next += 1
        self._last = (t, session, x, y)
        return self._current

    @property
    def tracks(self) -> int:
        """How many tracks have been opened."""
        return self._next

    def split(self) -> int:
        """End the current track at this sighting; the sighting opens a new one."""
        self._current = self._next
        self._next += 1
        return self._current


def moved_spans(moved: np.ndarray, seen: np.ndarray, session: np.ndarray) -> np.ndarray:
    """Per frame, whether a hand may have moved the object then, as the robot perceives it.

    ``moved[k]``: the robot saw the object moved, dated to frame ``k``, the jump
    (:class:`~grounding.grounder.FrameGrounding`); ``seen[k]``: it was seen at
    all. Each such frame marks itself and the first frame after the object was
    last seen in the same ``session``, where it vanished. That is enough: a
    change measured over a step that crosses neither starts or ends with the
    object out of view, where its features are failures anyway, and the robot's
    own features are the hand's doing in none of them.
    """
    moved = np.asarray(moved, dtype=bool)
    seen = np.asarray(seen, dtype=bool)
    session = np.asarray(session)
    frames = np.arange(len(moved))
    begins = np.ones(len(moved), dtype=bool)
    begins[1:] = session[1:] != session[:-1]
    # per frame: the session's first frame, and the frame after the last sighting before it
    first = np.maximum.accumulate(np.where(begins, frames, 0))
    after_seen = np.concatenate(([0], np.maximum.accumulate(np.where(seen, frames, -1))[:-1] + 1))
    spans = moved.copy()
    spans[np.maximum(first, after_seen)[moved]] = True
    return spans
