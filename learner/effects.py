"""What a law did when it ran: the size of its property's change per learner step.

Evaluation counts whether a law's change happened (:mod:`learner.evidence`);
:class:`Effect` says how large it was, over the steps in which the law ran
and its change happened: the mean and the standard deviation of
``|dp|`` (a scalar's change, wrapped for an angle) or ``||dp||`` (a vector's:
the distance a position moved), and how many steps they are over. The
planning bridge sizes its lattice from these figures (a drive law's
per-step displacement is a cell; a turning law's per-step turn says how many
steps a sector takes).

>>> import numpy as np
>>> e = Effect.of(np.array([[0.1, 0.0], [0.0, 0.12]]), "evaluation")
>>> round(e.mean, 3), e.steps
(0.11, 2)
>>> Effect.from_json(e.as_json()) == e
True
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

__all__ = ["SOURCES", "Effect"]

SOURCES = ("evaluation", "exploration")
"""Where an effect was measured: the law's evaluation runs, or (a fallback where those
are too few) the exploration's steps in the law's context and result."""


@dataclass(frozen=True)
class Effect:
    """The size of a law's change per learner step where it happened (module docstring)."""

    mean: float
    sd: float
    steps: int
    source: str

    def __post_init__(self) -> None:
        if self.source not in SOURCES:
            raise ValueError(f"effect: source must be one of {SOURCES}, got {self.source!r}")

    @classmethod
    def of(cls, changes: np.ndarray, source: str) -> Effect:
        """The effect of ``changes`` (one row per step, or a flat array of scalars); NaN
        mean and sd over no step."""
        rows = np.asarray(changes, dtype=float)
        if rows.size == 0:
            return cls(math.nan, math.nan, 0, source)
        sizes = np.linalg.norm(rows.reshape(len(rows), -1), axis=1)
        sizes = sizes[np.isfinite(sizes)]
        if sizes.size == 0:
            return cls(math.nan, math.nan, 0, source)
        sd = float(np.std(sizes, ddof=1)) if sizes.size > 1 else 0.0
        return cls(float(np.mean(sizes)), sd, int(sizes.size), source)

    def as_json(self) -> dict[str, Any]:
        return {
            "mean": None if math.isnan(self.mean) else self.mean,
            "sd": None if math.isnan(self.sd) else self.sd,
            "steps": self.steps,
            "source": self.source,
        }

    @classmethod
    def from_json(cls, data: Mapping[str, Any]) -> Effect:
        """The effect :meth:`as_json` wrote (KeyError/TypeError/ValueError when malformed)."""
        mean, sd = data["mean"], data["sd"]
        return cls(
            math.nan if mean is None else float(mean),
            math.nan if sd is None else float(sd),
            int(data["steps"]),
            str(data["source"]),
        )
