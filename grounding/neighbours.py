"""Points and their neighbours within a radius: the join behind a weighted local mean.

Both smoothings of noisy points read each point's neighbourhood the same
way: a shape model drawn onto its surface (:func:`grounding.shapes`'s
thinning) and a localisation map whose cells are merged back onto their
walls (:mod:`grounding.localise`). Plain arrays in and out.
"""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree

__all__ = ["neighbourhoods", "weighted_means"]


def neighbourhoods(points: np.ndarray, radius: float) -> tuple[np.ndarray, np.ndarray]:
    """Index pairs ``(i, j)``: every point ``j`` within ``radius`` of point ``i``, each
    point its own neighbour too (both arrays list each pair both ways)."""
    n = len(points)
    own = np.arange(n)
    pairs = cKDTree(points).query_pairs(radius, output_type="ndarray")
    i = np.concatenate((pairs[:, 0], pairs[:, 1], own))
    j = np.concatenate((pairs[:, 1], pairs[:, 0], own))
    return i, j


def weighted_means(
    points: np.ndarray, weights: np.ndarray, i: np.ndarray, j: np.ndarray
) -> np.ndarray:
    """Per point ``i``, the ``weights``-weighted mean of its neighbours ``j``
    (:func:`neighbourhoods`)."""
    n = len(points)
    w = weights[j]
    total = np.bincount(i, w, n)
    return np.column_stack([np.bincount(i, w * points[j, k], n) / total for k in (0, 1)])
