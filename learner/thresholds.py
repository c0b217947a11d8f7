"""Thresholds of significant change, from the distribution of changes.

For a feature's change magnitudes |dp| (norms for vectors), the histogram over
[0, 99.5th percentile] is smoothed with a Gaussian kernel
(``scipy.ndimage.gaussian_filter1d``) and its local minima found with
``scipy.signal.find_peaks``. A local minimum is
*significant* when it lies at most ``1 - depth`` times the lower of the
highest peaks on either side of it (by default: at least half-way down, so a
small bump in the valley does not hide it) and at least ``min_mass``
of the changes lie on either side of it (a dip in a sparse tail divides
nothing). The threshold is the middle of the first significant minimum's
floor, scanning up from zero: the natural division between "not changing"
and "changing". Values that come in whole steps (the mean of a run of ray
angles moves in half-ray steps) get one bin per step, so the histogram shows
no comb of empty bins between them; the smoothing kernel keeps its width in
the values' own units (``sigma`` bins of ``bins`` over the range). With no
such minimum, it is the mean
plus two standard deviations of the magnitudes (the paper's fallback), and
:attr:`Threshold.natural` says which.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.ndimage import gaussian_filter1d
from scipy.signal import find_peaks
from scipy.special import betainc

from learner.errors import BadTrace

__all__ = [
    "Histogram",
    "Threshold",
    "alignment_threshold",
    "change_threshold",
    "null_misalignment",
]


@dataclass(frozen=True, eq=False)
class Histogram:
    """The smoothed histogram a threshold was read from (for reports and plots)."""

    edges: np.ndarray
    counts: np.ndarray
    smoothed: np.ndarray

    @property
    def centres(self) -> np.ndarray:
        """Bin centres."""
        return (self.edges[:-1] + self.edges[1:]) / 2


@dataclass(frozen=True, eq=False)
class Threshold:
    """A threshold of significant change; ``natural`` when read at a significant minimum."""

    value: float
    natural: bool
    histogram: Histogram


def _quantum(values: np.ndarray) -> float:
    """The step of values that come in whole steps (a mean of ray angles), else 0."""
    levels = np.unique(np.round(values, 9))
    if len(levels) < 3 or len(levels) > len(values) / 3:
        return 0.0  # continuous values: nearly every one different
    return float(np.median(np.diff(levels)))


def change_threshold(
    magnitudes: np.ndarray,
    bins: int = 100,
    sigma: float = 2.0,
    depth: float = 0.5,
    min_mass: float = 0.05,
) -> Threshold:
    """The threshold of significant change for these change magnitudes (NaN ignored)."""
    values = np.asarray(magnitudes, dtype=float)
    values = values[np.isfinite(values)]
    if values.size < 2:
        raise BadTrace(f"changes: expected at least 2 defined changes, got {values.size}")
    top = float(np.quantile(values, 0.995))
    if top <= 0:
        top = float(values.max()) or 1.0
    quantum = _quantum(values)
    if quantum > top / bins:
        # one bin per level, centred on it: finer bins would show a comb of empty gaps
        edges = np.arange(-quantum / 2, top + quantum, quantum)
    else:
        edges = np.linspace(0.0, top, bins + 1)
    counts, edges = np.histogram(values, bins=edges)
    # the kernel's width is sigma bins of the plain histogram, whatever bins are used
    width = sigma * (top / bins) / float(edges[1] - edges[0])
    smoothed = gaussian_filter1d(counts.astype(float), width, mode="constant")
    histogram = Histogram(edges=edges, counts=counts, smoothed=smoothed)
    below = np.cumsum(counts) / values.size
    minima, _ = find_peaks(-np.concatenate(([np.inf], smoothed, [np.inf])))
    for low in minima - 1:
        if low <= 0 or low >= len(smoothed) - 1:
            continue
        left = int(np.argmax(smoothed[:low]))
        right = low + 1 + int(np.argmax(smoothed[low + 1 :]))
        lower_peak = min(smoothed[left], smoothed[right])
        span = smoothed[left : right + 1]
        floor = float(span.min())
        if floor > (1 - depth) * lower_peak:
            continue
        # the middle of the valley's floor, so an empty gap is split in two
        flat = np.flatnonzero(span <= floor + 0.05 * (lower_peak - floor))
        between = left + int(flat[len(flat) // 2])
        if min(below[between], 1.0 - below[between]) < min_mass:
            continue  # a dip in a sparse tail, not the division between two kinds of change
        centres = histogram.centres
        return Threshold(value=float(centres[between]), natural=True, histogram=histogram)
    fallback = float(values.mean() + 2 * values.std())
    return Threshold(value=fallback, natural=False, histogram=histogram)


def null_misalignment(x: np.ndarray | float, dim: int) -> np.ndarray:
    """P(1 - cos <= x) for a change whose direction is independent of the reference.

    For a direction uniform on the unit sphere in ``dim`` dimensions, the
    cosine c to any fixed vector has (1 + c) / 2 ~ Beta(a, a) with
    a = (dim - 1) / 2, so 1 - cos <= x has the regularised incomplete beta
    I_{x/2}(a, a): the arcsine law in the plane, whose density is U-shaped.

    >>> round(float(null_misalignment(1.0, 2)), 9)  # half of all directions lie within 90 degrees
    0.5
    """
    a = (dim - 1) / 2
    return betainc(a, a, np.clip(np.asarray(x, dtype=float) / 2, 0.0, 1.0))


def alignment_threshold(
    misalignment: np.ndarray,
    dim: int = 2,
    bins: int = 100,
    sigma: float = 2.0,
    min_mass: float = 0.05,
    z: float = 3.29,
    overlap: float = 1.0,
    null: np.ndarray | None = None,
) -> Threshold:
    """The threshold eps' on 1 - cos(dp_j, p_k), which lies in [0, 2].

    ``null``: a sample of misalignments to use as the null in place of
    :func:`null_misalignment`'s uniform directions (for example the same
    changes against the reference at another time, which keeps whatever
    preferred directions each has on its own and breaks only their pairing;
    ``benchmarks/bench_direction_threshold.py`` compares the two).

    A valley in the histogram of 1 - cos cannot be the division here, as it
    is for :func:`change_threshold`: changes whose direction has nothing to
    do with p_k follow the U-shaped law of :func:`null_misalignment`, with
    modes at 0 and 2 and a valley between, and changes against p_k (an
    object that slides back) add a mode at 2 that moves the valley to 90
    degrees. So eps' is read against that null instead: of the candidates
    ``k / bins`` (k = 1 .. bins/2, up to 90 degrees), the one where the share
    of changes within it exceeds the null's share the most (the one-sided
    Kolmogorov-Smirnov point: beyond it the changes are no denser than
    unrelated ones, so it is where the aligned mode ends). It is *natural*
    (the changes do follow p_k) when that excess is at least ``min_mass``,
    the share is at least twice the null's, and a one-sided binomial z-test
    of the share against the null's reaches ``z`` (counting ``n / overlap``
    independent changes when steps overlap in time). The histogram (over
    [0, 2], smoothed as for
    :func:`change_threshold`) is kept for pictures.
    """
    values = np.asarray(misalignment, dtype=float)
    values = np.sort(values[np.isfinite(values)])
    if values.size < 2:
        raise BadTrace(f"changes: expected at least 2 defined changes, got {values.size}")
    edges = np.linspace(0.0, 2.0, bins + 1)
    counts, _ = np.histogram(values, bins=edges)
    smoothed = gaussian_filter1d(counts.astype(float), sigma, mode="constant")
    histogram = Histogram(edges=edges, counts=counts, smoothed=smoothed)
    candidates = edges[1 : bins // 2 + 1]
    share = np.searchsorted(values, candidates, side="right") / values.size
    if null is None:
        null = null_misalignment(candidates, dim)
    else:
        drawn = np.sort(np.asarray(null, dtype=float)[np.isfinite(null)])
        if drawn.size == 0:
            raise BadTrace("null: expected at least one defined misalignment, got none")
        null = np.searchsorted(drawn, candidates, side="right") / drawn.size
        null = np.clip(null, 0.5 / drawn.size, 1.0 - 0.5 / drawn.size)
    excess = share - null
    best = int(np.argmax(excess))
    score = excess[best] / math.sqrt(null[best] * (1 - null[best]) * overlap / values.size)
    natural = bool(
        score >= z and share[best] >= 2 * null[best] and share[best] - null[best] >= min_mass
    )
    return Threshold(value=float(candidates[best]), natural=natural, histogram=histogram)
