"""Thresholds of significant change, from the distribution of changes.

For a feature's change magnitudes |dp| (norms for vectors), the histogram over
[0, 99.5th percentile] is smoothed with a Gaussian kernel
(``scipy.ndimage.gaussian_filter1d``) and its peaks found with
``scipy.signal.find_peaks``. A local minimum between two peaks is
*significant* when it lies at most ``1 - depth`` times the lower of those two
peaks (by default: at least half-way down from it). The threshold is the
first significant minimum, scanning up from zero: the natural division
between "not changing" and "changing". With none, it is the mean
plus two standard deviations of the magnitudes (the paper's fallback), and
:attr:`Threshold.natural` says which.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import numpy as np
from scipy.ndimage import gaussian_filter1d
from scipy.signal import find_peaks

from learner.errors import BadTrace

__all__ = ["Histogram", "Threshold", "change_threshold"]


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


def change_threshold(
    magnitudes: np.ndarray, bins: int = 100, sigma: float = 2.0, depth: float = 0.5
) -> Threshold:
    """The threshold of significant change for these change magnitudes (NaN ignored)."""
    values = np.asarray(magnitudes, dtype=float)
    values = values[np.isfinite(values)]
    if values.size < 2:
        raise BadTrace(f"changes: expected at least 2 defined changes, got {values.size}")
    top = float(np.quantile(values, 0.995))
    if top <= 0:
        top = float(values.max()) or 1.0
    counts, edges = np.histogram(values, bins=bins, range=(0.0, top))
    smoothed = gaussian_filter1d(counts.astype(float), sigma, mode="constant")
    histogram = Histogram(edges=edges, counts=counts, smoothed=smoothed)
    # pad so that a peak in the first or last bin is found too
    padded = np.concatenate(([0.0], smoothed, [0.0]))
    peaks, _ = find_peaks(padded)
    peaks = peaks - 1
    for left, right in itertools.pairwise(peaks):
        between = left + int(np.argmin(smoothed[left : right + 1]))
        floor = smoothed[between]
        if floor <= (1 - depth) * min(smoothed[left], smoothed[right]):
            centres = histogram.centres
            return Threshold(value=float(centres[between]), natural=True, histogram=histogram)
    fallback = float(values.mean() + 2 * values.std())
    return Threshold(value=fallback, natural=False, histogram=histogram)
