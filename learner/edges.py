"""Context bounds that hold at their edge: where a law will be run from.

The greedy conjunction places each bound where the F-measure over all the
examples is best. That admits a fringe just inside the bound where the
change happens only about half the time: it adds more recall than it costs
precision, averaged over how exploration happened to visit the context.
But a law is not run where exploration went. Back-chaining brings the robot
into a law's context from outside, so it starts the law just inside a
bound, again and again (the turning laws alternate at their own bound; the
approach law hands over to the push law at the edge of contact). Judged
there, a law whose fringe works half the time fails.

So each context atom is tightened until the *edge band* inside it shows the
change at least ``bar`` of the time. The band is the examples within one
significant change of the bound (``width``: the variable's own threshold of
significant change), widened inward to the ``min_examples`` nearest the
bound where it holds fewer: a bound at the sparse rim of the data is judged
by the examples nearest it, not waved through. Only when the whole context
holds fewer than ``min_examples`` is there too little to say; and where no
band of at least ``min_examples`` passes, the bound stays where the F-measure
put it (shrinking it to the last few examples, where the data ends, would
keep a sliver that works no better), and the evaluation judges it. Bounds are
tightened one at a time, in the order they were chosen, each among the
examples the other atoms keep.

>>> import numpy as np
>>> from learner.conjunction import Atom
>>> x = np.linspace(0.0, 2.0, 2001)
>>> works = x < 1.0            # the change happens only below 1.0 ...
>>> works[(x > 1.0) & (x < 1.5)] = np.arange(((x > 1.0) & (x < 1.5)).sum()) % 2 == 0
>>> atom = Atom("x", "<=", 1.5)  # ... but the bound admits a half-working fringe
>>> tight = tighten_edges((atom,), {"x": x}, works, np.ones_like(works), {"x": 0.2}, 0.8, 10)
>>> round(tight[0].threshold, 2)  # the band (0.88, 1.08] works 80 % of the time
1.08
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence

import numpy as np

from learner.conjunction import Atom

__all__ = ["tighten_edges"]


def _edge(
    values: np.ndarray, positive: np.ndarray, atom: Atom, width: float, bar: float, least: float
) -> float:
    """The bound nearest ``atom``'s own, inward, whose edge band passes."""
    flip = atom.op == ">="
    x = -values if flip else values
    limit = -atom.threshold if flip else atom.threshold
    order = np.argsort(x, kind="stable")
    x, hits = x[order], positive[order].astype(np.int64)
    inside = x <= limit
    x, hits = x[inside], hits[inside]
    if x.size < max(least, 1):
        return atom.threshold  # the whole context holds too few to say
    cumulative = np.concatenate(([0], np.cumsum(hits)))
    top = np.arange(1, x.size + 1)  # band of candidate j: x in (x[j] - width, x[j]] ...
    bottom = np.searchsorted(x, x - width, side="right")
    # ... or, where that holds too few, the ``least`` examples nearest the bound
    bottom = np.maximum(np.minimum(bottom, top - math.ceil(least)), 0)
    count = top - bottom
    share = (cumulative[top] - cumulative[bottom]) / count
    # a candidate with fewer than ``least`` examples at or inside it has too few to
    # judge its band by: it cannot be chosen (else a context with no working edge
    # would shrink to its last ``least`` examples, where the data ends)
    good = (count >= least) & (share >= bar)
    # candidates from the bound inward; the last of equal values stands for them all
    last = np.concatenate((x[1:] != x[:-1], [True]))
    passing = np.flatnonzero(good & last)
    if passing.size == 0 or passing[-1] == x.size - 1:
        return atom.threshold  # nothing passes, or the bound passes as it is
    chosen = float(x[passing[-1]])
    return -chosen if flip else chosen


def tighten_edges(
    atoms: Sequence[Atom],
    variables: Mapping[str, np.ndarray],
    positive: np.ndarray,
    valid: np.ndarray,
    widths: Mapping[str, float],
    bar: float,
    min_examples: float,
) -> tuple[Atom, ...]:
    """``atoms`` with each bound on a variable of ``widths`` moved inward until its
    edge band shows the change at least ``bar`` of the time (module docstring);
    atoms on other variables (the motors) are kept as they are."""
    atoms = list(atoms)
    for k, atom in enumerate(atoms):
        if atom.variable not in widths:
            continue
        keep = valid.copy()
        for j, other in enumerate(atoms):
            if j != k:
                keep &= other.holds(variables[other.variable])
        values = variables[atom.variable]
        keep &= np.isfinite(values)
        bound = _edge(values[keep], positive[keep], atom, widths[atom.variable], bar, min_examples)
        atoms[k] = Atom(atom.variable, atom.op, bound)
    return tuple(atoms)
