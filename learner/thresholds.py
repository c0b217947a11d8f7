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

from dataclasses import dataclass

import numpy as np
from scipy.ndimage import gaussian_filter1d
from scipy.signal import find_peaks

from learner.errors import BadTrace

__all__ = ["Histogram", "Threshold", "alignment_threshold", "change_threshold"]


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


def alignment_threshold(
    misalignment: np.ndarray,
    bins: int = 100,
    sigma: float = 2.0,
    depth: float = 0.5,
    min_mass: float = 0.05,
) -> Threshold:
    """The threshold eps' on 1 - cos(dp_j, p_k), which lies in [0, 2].

    The histogram spans that whole range, so that the aligned changes form a
    mode at 0 whatever their spread. A significant minimum after it is the
    natural division, as for :func:`change_threshold`; and when all but
    ``min_mass`` of the changes lie in the first tenth of the range (every
    change goes the reference's way), the end of that tenth is one too: the
    division is between aligned and nothing.
    """
    values = np.asarray(misalignment, dtype=float)
    values = values[np.isfinite(values)]
    if values.size < 2:
        raise BadTrace(f"changes: expected at least 2 defined changes, got {values.size}")
    # a sentinel at 2 fixes the histogram's range to [0, 2]
    found = change_threshold(
        np.concatenate((values, [2.0])), bins=bins, sigma=sigma, depth=depth, min_mass=min_mass
    )
    if found.natural:
        return found
    tenth = 0.2
    if np.mean(values <= tenth) >= 1 - min_mass:
        return Threshold(value=tenth, natural=True, histogram=found.histogram)
    return found
