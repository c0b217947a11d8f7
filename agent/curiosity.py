"""Curious babbling: the robot prefers the commands whose outcome it predicts worst.

A curious babbler is still a babbler: it chooses among the same motor
commands, holds each for the same time, homes the same way outside the
playpen, and decides from nothing but what it perceives. What changes is the
choice of each new command. The robot keeps, for each *cell* of what it
perceives of the object and each command, counts of the *outcomes* that
followed holding the command there (:class:`OutcomeCounts`), and draws the
next command with probability proportional to ``exp(H / temperature)``,
where ``H`` is the predictive entropy of that command's outcomes in the
present cell: the "uncertainty motivation" of Oudeyer & Kaplan's typology
of intrinsic motivation (Frontiers in Neurorobotics, 2007), with a
Dirichlet prior of total mass one (Perks') over the outcomes, so that a
command never tried in a cell is the most uncertain of all.

Both the cells and the outcomes are read from the robot's first episode of
random babbling (:meth:`Curiosity.learn`), as the learner reads its own
thresholds, so that nothing about the playpen or the object is typed in:

- a cell is the object's distance (``min-distance``) and bearing
  (``mean-index``), each cut at the quantiles of its values in that episode
  into ``bins`` bands, plus one cell for "no object in view";
- an outcome is what changed significantly over the hold: ``min-distance``
  up, down or neither, ``mean-index`` up, down or neither, and
  ``object-position`` moved or not over the hold, each against the
  threshold of significant change the learner reads from that episode's
  changes over its own step (:func:`learner.thresholds.change_threshold`);
  or the object came into view, or went out of it.

A hold cut short (the robot left the playpen and homed) teaches nothing.

With a ``lookahead`` (a discount in [0, 1)) a command's value is its
entropy in the present cell plus, discounted, the most to be had in the
cells it has led to, by value iteration on the counted moves between cells
(:meth:`OutcomeCounts.values`): the robot heads for where there is more to
learn, as in Storck, Hochreiter & Schmidhuber's *Reinforcement driven
information acquisition* (1995). It is off by default: on the development
seeds it did no better (docs/decisions.md, "Curious babbling").
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from grounding.features import named
from learner.errors import BadTrace
from learner.thresholds import change_threshold
from spec import kinds

__all__ = ["OUTCOMES", "Curiosity", "OutcomeCounts", "outcome"]

DISTANCE, BEARING, POSITION = (
    named(kinds.OBJECT, kind) for kind in (kinds.DISTANCE, kinds.BEARING, kinds.POSITION)
)
"""The perceived features a curious babbler's cells and outcomes are made of: the object's
distance, bearing and position, found by their kinds."""

OUT_OF_VIEW, INTO_VIEW = 0, 1
OUTCOMES = 2 + 3 * 3 * 2
"""Outcomes a hold can have: out of view, into view, and the 18 combinations of
``min-distance`` (up, down, neither) x ``mean-index`` (the same) x ``object-position``
(moved or not)."""


def _sign(change: float, threshold: float) -> int:
    """0 for no significant change, 1 for up, 2 for down."""
    if change > threshold:
        return 1
    if change < -threshold:
        return 2
    return 0


@dataclass(frozen=True)
class Curiosity:
    """What a curious babbler perceives by: each feature's band edges and threshold of
    significant change, the softness of its choice (``temperature``, nats) and the
    discount of what a command leads to (``lookahead``; 0: the present cell only)."""

    distance_edges: tuple[float, ...]
    bearing_edges: tuple[float, ...]
    thresholds: Mapping[str, float]
    temperature: float
    lookahead: float = 0.0

    @classmethod
    def learn(
        cls,
        features: Mapping[str, np.ndarray],
        track: np.ndarray,
        step_frames: int,
        bins: int,
        temperature: float,
        lookahead: float = 0.0,
    ) -> Curiosity:
        """Read cells and thresholds from a grounded episode of random babbling.

        ``features``: frames x dim arrays by name (NaN where the object is not seen);
        ``track``: each frame's object track (-1: not seen). A change is counted over
        ``step_frames`` frames (the learner's step) within one track. A feature with
        fewer than two such changes gets no threshold (no change of it is significant).
        """
        distance = np.asarray(features[DISTANCE], dtype=float)[:, 0]
        bearing = np.asarray(features[BEARING], dtype=float)[:, 0]
        quantiles = np.arange(1, bins) / bins
        seen = np.isfinite(distance) & np.isfinite(bearing)

        def edges(values: np.ndarray) -> tuple[float, ...]:
            if not seen.any():
                return ()
            return tuple(float(q) for q in np.quantile(values[seen], quantiles))

        track = np.asarray(track)
        lag = step_frames
        same = (track[lag:] == track[:-lag]) & (track[lag:] >= 0)
        thresholds = {}
        for name in (DISTANCE, BEARING, POSITION):
            values = np.asarray(features[name], dtype=float)
            change = values[lag:] - values[:-lag]
            magnitude = np.linalg.norm(change, axis=1)[same]
            try:
                thresholds[name] = change_threshold(magnitude).value
            except BadTrace:
                thresholds[name] = float("inf")
        return cls(edges(distance), edges(bearing), thresholds, temperature, lookahead)

    @property
    def cells(self) -> int:
        """Cells of the robot's view: distance bands x bearing bands, and "not in view"."""
        return 1 + (len(self.distance_edges) + 1) * (len(self.bearing_edges) + 1)

    def cell(self, features: Mapping[str, tuple[float, ...]]) -> int:
        """The cell of a frame's features (0: no object in view)."""
        distance = features.get(DISTANCE, (float("nan"),))[0]
        bearing = features.get(BEARING, (float("nan"),))[0]
        if not (np.isfinite(distance) and np.isfinite(bearing)):
            return 0
        row = int(np.searchsorted(self.distance_edges, distance))
        column = int(np.searchsorted(self.bearing_edges, bearing))
        return 1 + row * (len(self.bearing_edges) + 1) + column

    def choose(self, counts: OutcomeCounts, cell: int, rng: np.random.Generator) -> int:
        """A command's index, drawn with probability growing with its value in ``cell``
        (its outcome's entropy, and with a lookahead what it leads to)."""
        value = counts.values(self.lookahead)[cell]
        weights = np.exp((value - value.max()) / self.temperature)
        return int(rng.choice(len(weights), p=weights / weights.sum()))


def outcome(
    before: Mapping[str, tuple[float, ...]],
    after: Mapping[str, tuple[float, ...]],
    thresholds: Mapping[str, float],
) -> int:
    """What changed significantly between two frames' features (an index below
    :data:`OUTCOMES`)."""
    seen_before = np.isfinite(before.get(DISTANCE, (np.nan,))[0])
    seen_after = np.isfinite(after.get(DISTANCE, (np.nan,))[0])
    if not seen_after:
        return OUT_OF_VIEW
    if not seen_before:
        return INTO_VIEW
    distance = _sign(after[DISTANCE][0] - before[DISTANCE][0], thresholds[DISTANCE])
    bearing = _sign(after[BEARING][0] - before[BEARING][0], thresholds[BEARING])
    moved = float(np.linalg.norm(np.subtract(after[POSITION], before[POSITION])))
    shifted = int(moved > thresholds[POSITION])  # NaN (no pose): not moved
    return 2 + (distance * 3 + bearing) * 2 + shifted


class OutcomeCounts:
    """Counts of outcomes by cell and command, and their predictive entropy."""

    def __init__(
        self,
        cells: int,
        commands: int,
        counts: np.ndarray | None = None,
        moves: np.ndarray | None = None,
    ) -> None:
        self.counts = _checked("counts", counts, (cells, commands, OUTCOMES))
        self.moves = _checked("moves", moves, (cells, commands, cells))

    def add(self, cell: int, command: int, result: int, after: int | None = None) -> None:
        """One more hold of ``command`` in ``cell`` that had outcome ``result`` (and
        ended in cell ``after``)."""
        self.counts[cell, command, result] += 1.0
        if after is not None:
            self.moves[cell, command, after] += 1.0

    def values(self, discount: float, sweeps: int = 60) -> np.ndarray:
        """Cells x commands: a command's outcome entropy in a cell plus, discounted, the
        most to be had in the cells it leads to (value iteration on the counted
        moves between cells, each cell's row under a uniform prior of mass one)."""
        cells = self.counts.shape[0]
        reward = np.stack([self.entropy(c) for c in range(cells)])
        if discount <= 0.0:
            return reward
        p = (self.moves + 1.0 / cells) / (self.moves.sum(axis=2, keepdims=True) + 1.0)
        q = reward.copy()
        for _ in range(sweeps):
            q = reward + discount * p @ q.max(axis=1)
        return q

    def entropy(self, cell: int) -> np.ndarray:
        """Each command's predictive entropy of outcomes in ``cell`` (nats), under a
        Dirichlet prior of total mass one spread evenly over the outcomes."""
        seen = self.counts[cell]
        p = (seen + 1.0 / OUTCOMES) / (seen.sum(axis=1, keepdims=True) + 1.0)
        return -(p * np.log(p)).sum(axis=1)


def _checked(name: str, given: np.ndarray | None, shape: tuple[int, ...]) -> np.ndarray:
    """A copy of ``given`` counts (zeros when None), checked to have ``shape``."""
    if given is None:
        return np.zeros(shape)
    if np.shape(given) != shape:
        raise ValueError(f"{name}: expected shape {shape}, got {np.shape(given)}")
    return np.array(given, dtype=float)
