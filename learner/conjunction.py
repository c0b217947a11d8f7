"""The greedy conjunction: where a qualitative change is reliable.

Given examples labelled positive (the change happened) or not, and scalar
variables (perceptual features for the context C, motor components for the
result R), the conjunction of atoms ``v <= theta`` / ``v >= theta`` is grown
greedily, like splitting one branch of a decision tree. At each step every
variable is sorted once within the current branch, positives are counted
cumulatively, and every threshold of both directions is scored in one pass by
the F-measure sqrt(precision * recall) the conjunction would have (recall
counted against all positives). Each variable is sorted once for the whole
search (:func:`sort_orders`); a branch keeps the examples of that order that
it holds, so every step costs linear time per variable. The best atom is added when it is
*significant*: it raises F by at least ``min_gain``, and the positive rate
inside it beats the branch's by a one-sided z-test at ``z`` (3.29,
p < 0.0005; examples that overlap in time count as fewer, see
``overlap``). The examples inside are drawn from the branch, so the test
carries the finite-population factor ``(branch - inside) / branch``: it is
the two-proportion test of the examples the atom keeps against those it
leaves out, which is what "separates positives from negatives" means (an
atom that cuts off a small corner where the change never happens is
judged by that corner, not diluted by the branch it leaves intact).
Otherwise, or after ``max_atoms`` atoms, the search stops, unless a
two-sided bound ``low <= v <= high`` of one variable (``bands``), judged as
one atom by the same two tests, passes where each of its sides alone did not:
a bound the object's bearing needs on both sides splits its evidence between
two atoms. An example whose variable is NaN (a failed feature) never
satisfies its atom.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

__all__ = ["Atom", "Conjunction", "Figures", "grow_conjunction", "sort_orders"]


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


def sort_orders(variables: Mapping[str, np.ndarray]) -> dict[str, np.ndarray]:
    """Each variable's finite examples, in ascending order (stable): sorted once, reused."""
    orders = {}
    for name, values in variables.items():
        order = np.argsort(values, kind="stable")
        orders[name] = order[np.isfinite(values[order])]
    return orders


def _best_split(
    v: np.ndarray, positive: np.ndarray, total_positive: int
) -> tuple[float, str, float, int, int]:
    """Best (F, op, threshold, count, positives) over every threshold of one sorted variable."""
    best = (0.0, "<=", math.nan, 0, 0)
    for op in ("<=", ">="):
        f, theta, count, pos = _best_side(v, positive, total_positive, op)
        if f > best[0]:
            best = (f, op, theta, count, pos)
    return best


def _best_side(
    v: np.ndarray, positive: np.ndarray, total_positive: int, op: str
) -> tuple[float, float, int, int]:
    """Best (F, threshold, count, positives) of the atoms ``v op threshold`` over one sorted
    variable (count 0: none, the variable takes one value)."""
    if v.size < 2:
        return (0.0, math.nan, 0, 0)
    cum = np.cumsum(positive, dtype=np.int64)
    # split after index i (between v[i] and v[i+1]) only where the value changes
    cut = np.flatnonzero(v[1:] > v[:-1])
    if cut.size == 0:
        return (0.0, math.nan, 0, 0)
    below_count = cut + 1
    below_pos = cum[cut]
    if op == "<=":
        count, pos = below_count, below_pos
    else:
        count, pos = v.size - below_count, cum[-1] - below_pos
    f = np.sqrt(pos / count * (pos / total_positive))
    i = int(np.argmax(f))
    theta = float((v[cut[i]] + v[cut[i] + 1]) / 2)
    return (float(f[i]), theta, int(count[i]), int(pos[i]))


def _best_band(
    variables: Mapping[str, np.ndarray],
    positive: np.ndarray,
    inside: np.ndarray,
    orders: Mapping[str, np.ndarray],
    total: int,
    widths: Mapping[str, float],
) -> tuple[float, tuple[Atom, Atom], int, int] | None:
    """The best two-sided bound ``low <= v <= high`` of the branch ``inside`` over the
    variables of ``widths``: for each, the best cut of one side, then the best cut of
    the other side within it, either side first; a band narrower than the variable's
    width (its threshold of significant change) is no band. (F, its two atoms, count,
    positives), or None."""
    best = None
    for name in sorted(widths):
        values = variables[name]
        order = orders[name]
        kept = order[inside[order]]  # the branch, still in sorted order
        for first, second in (("<=", ">="), (">=", "<=")):
            _, theta, count, _ = _best_side(values[kept], positive[kept], total, first)
            if not count:
                continue
            near = Atom(variable=name, op=first, threshold=theta)
            within = kept[near.holds(values[kept])]
            f, other, count, pos = _best_side(values[within], positive[within], total, second)
            if not count or abs(other - theta) < widths[name]:
                continue
            if best is None or f > best[0]:
                best = (f, (near, Atom(variable=name, op=second, threshold=other)), count, pos)
    return best


@dataclass(frozen=True)
class _Test:
    """Whether a candidate (an atom, or a band as one) is kept: it raises F by at least
    ``min_gain``, and the positive rate inside it beats the branch's (``rate``) by the
    one-sided z-test, counting ``overlap`` examples as one."""

    rate: float
    branch: int
    current_f: float
    min_gain: float
    overlap: float
    z: float

    def passes(self, f: float, count: int, pos: int) -> bool:
        # the inside is drawn from the branch: finite-population correction (the test
        # of inside against the examples the atom leaves out)
        rate, branch = self.rate, self.branch
        spread = math.sqrt(
            max(rate * (1 - rate), 1e-12) * self.overlap / count * max(branch - count, 0) / branch
        )
        significant = spread > 0 and (pos / count - rate) / spread >= self.z
        return f >= self.current_f + self.min_gain and significant


def grow_conjunction(
    variables: Mapping[str, np.ndarray],
    positive: np.ndarray,
    min_gain: float = 0.01,
    z: float = 3.29,
    max_atoms: int = 6,
    overlap: float = 1.0,
    inside: np.ndarray | None = None,
    orders: Mapping[str, np.ndarray] | None = None,
    bands: Mapping[str, float] | None = None,
) -> Conjunction:
    """Grow the conjunction of atoms over ``variables`` that best isolates ``positive``.

    ``overlap`` is how many examples share each one's information (steps that
    overlap in time): the z-test counts ``count / overlap`` independent ones.
    Only the examples of ``inside`` (default: all) take part; ``orders`` are
    the variables' :func:`sort_orders`, when the caller grows many
    conjunctions over the same variables.

    ``bands``: the variables that may be bounded on both sides at once, each
    with the least width of such a band. Where the greedy search would stop,
    because its best single atom fails the gain or the z-test, the best band
    (:func:`_best_band`) is judged by the same gain and test, as one atom, and
    added as its two atoms if it passes. A bound the object's bearing needs on
    both sides (ahead of the robot, neither left nor right) splits its evidence
    between two one-sided atoms, each of which may fail the test alone where
    the two together pass it. None (the default): the paper's greedy search of
    one-sided atoms alone.
    """
    positive = np.asarray(positive, dtype=bool)
    inside = np.ones(len(positive), dtype=bool) if inside is None else inside.copy()
    orders = sort_orders(variables) if orders is None else orders
    positive = positive & inside
    total = int(positive.sum())
    atoms: list[Atom] = []
    precision = total / max(int(inside.sum()), 1)
    recall = 1.0
    current_f = math.sqrt(precision * recall)
    if total == 0:
        return Conjunction(atoms=(), precision=0.0, recall=0.0, support=int(inside.sum()))
    names = sorted(variables)
    while len(atoms) < max_atoms:
        best: tuple[float, str, str, float, int, int] | None = None
        for name in names:
            order = orders[name]
            kept = order[inside[order]]  # the branch, still in sorted order
            f, op, theta, count, pos = _best_split(variables[name][kept], positive[kept], total)
            if count and (best is None or f > best[0]):
                best = (f, name, op, theta, count, pos)
        if best is None:
            break
        f, name, op, theta, count, pos = best
        branch = int(inside.sum())
        # each candidate against the branch as it stands: precision its positive rate
        test = _Test(precision, branch, current_f, min_gain, overlap, z)
        chosen: tuple[Atom, ...] = (Atom(variable=name, op=op, threshold=theta),)
        if not test.passes(f, count, pos):
            band = None
            if bands and len(atoms) + 2 <= max_atoms:
                band = _best_band(variables, positive, inside, orders, total, bands)
            if band is None or not test.passes(band[0], band[2], band[3]):
                break
            f, chosen, count, pos = band
        for atom in chosen:
            atoms.append(atom)
            inside &= atom.holds(variables[atom.variable])
        precision = pos / count
        recall = pos / total
        current_f = f
    return Conjunction(
        atoms=tuple(atoms), precision=precision, recall=recall, support=int(inside.sum())
    )
