"""The greedy conjunction: where a qualitative change is reliable.

Given examples labelled positive (the change happened) or not, and scalar
variables (perceptual features for the context C, motor components for the
result R), the conjunction of atoms ``v <= theta`` / ``v >= theta`` is grown
greedily, like splitting one branch of a decision tree. At each step every
variable is sorted once within the current branch, positives are counted
cumulatively, and every threshold of both directions is scored in one pass by
the F-measure sqrt(precision * recall) the conjunction would have (recall
counted against all positives). The best atom is added when it is
*significant*: it raises F by at least ``min_gain``, and the positive rate
inside it beats the branch's by a one-sided binomial z-test at ``z`` (3.29,
p < 0.0005). Otherwise, or after ``max_atoms`` atoms, the search stops. An
example whose variable is NaN (a failed feature) never satisfies its atom.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

__all__ = ["Atom", "Conjunction", "Figures", "grow_conjunction"]


@dataclass(frozen=True)
class Atom:
    """``variable <= threshold`` (``op == "<="``) or ``variable >= threshold``."""

    variable: str
    op: str
    threshold: float

    def __post_init__(self) -> None:
        if self.op not in ("<=", ">="):
            raise ValueError(f"op: expected '<=' or '>=', got {self.op!r}")

    def holds(self, values: np.ndarray) -> np.ndarray:
        """Where the atom holds (False where the value is NaN)."""
        with np.errstate(invalid="ignore"):
            return values <= self.threshold if self.op == "<=" else values >= self.threshold


@dataclass(frozen=True)
class Figures:
    """Precision, recall and support (examples inside) of a conjunction on its examples."""

    precision: float
    recall: float
    support: int

    @property
    def f_measure(self) -> float:
        """sqrt(precision * recall)."""
        return math.sqrt(self.precision * self.recall)


@dataclass(frozen=True)
class Conjunction(Figures):
    """Atoms in the order they were chosen, with the figures of their conjunction."""

    atoms: tuple[Atom, ...] = ()


def _best_split(
    values: np.ndarray, positive: np.ndarray, total_positive: int
) -> tuple[float, str, float, int, int]:
    """Best (F, op, threshold, count, positives) over every threshold of one variable."""
    finite = np.isfinite(values)
    v = values[finite]
    y = positive[finite]
    if v.size < 2:
        return (0.0, "<=", math.nan, 0, 0)
    order = np.argsort(v, kind="stable")
    v, y = v[order], y[order].astype(np.int64)
    cum = np.cumsum(y)
    # split after index i (between v[i] and v[i+1]) only where the value changes
    cut = np.flatnonzero(v[1:] > v[:-1])
    if cut.size == 0:
        return (0.0, "<=", math.nan, 0, 0)
    n = v.size
    below_count = cut + 1
    below_pos = cum[cut]
    above_count = n - below_count
    above_pos = cum[-1] - below_pos
    best = (0.0, "<=", math.nan, 0, 0)
    for op, count, pos in (("<=", below_count, below_pos), (">=", above_count, above_pos)):
        with np.errstate(invalid="ignore", divide="ignore"):
            f = np.sqrt((pos / count) * (pos / total_positive))
        f = np.nan_to_num(f)
        i = int(np.argmax(f))
        if f[i] > best[0]:
            theta = float((v[cut[i]] + v[cut[i] + 1]) / 2)
            best = (float(f[i]), op, theta, int(count[i]), int(pos[i]))
    return best


def grow_conjunction(
    variables: Mapping[str, np.ndarray],
    positive: np.ndarray,
    min_gain: float = 0.01,
    z: float = 3.29,
    max_atoms: int = 6,
) -> Conjunction:
    """Grow the conjunction of atoms over ``variables`` that best isolates ``positive``."""
    positive = np.asarray(positive, dtype=bool)
    total = int(positive.sum())
    inside = np.ones(len(positive), dtype=bool)
    atoms: list[Atom] = []
    precision = total / max(len(positive), 1)
    recall = 1.0
    current_f = math.sqrt(precision * recall)
    if total == 0:
        return Conjunction(atoms=(), precision=0.0, recall=0.0, support=len(positive))
    while len(atoms) < max_atoms:
        best: tuple[float, str, str, float, int, int] | None = None
        for name in sorted(variables):
            f, op, theta, count, pos = _best_split(variables[name][inside], positive[inside], total)
            if count and (best is None or f > best[0]):
                best = (f, name, op, theta, count, pos)
        if best is None:
            break
        f, name, op, theta, count, pos = best
        rate = precision
        gain_ok = f >= current_f + min_gain
        spread = math.sqrt(max(rate * (1 - rate), 1e-12) / count)
        significant = (pos / count - rate) / spread >= z
        if not (gain_ok and significant):
            break
        atom = Atom(variable=name, op=op, threshold=theta)
        atoms.append(atom)
        inside &= atom.holds(variables[name])
        precision = pos / count
        recall = pos / total
        current_f = f
    return Conjunction(
        atoms=tuple(atoms), precision=precision, recall=recall, support=int(inside.sum())
    )
