"""Qualitative labels of change (paper, eqs. 9 and 10).

For a scalar feature with threshold eps: ``up`` where dp > eps, ``down`` where
dp < -eps. For a vector feature p_j and another vector feature p_k of the same
dimension: ``direction[p_k]`` where |dp_j| > eps and the cosine between dp_j
and p_k (at the step's start) exceeds 1 - eps'. An undefined change (NaN) is
never labelled.
"""

from __future__ import annotations

import numpy as np

__all__ = ["direction", "direction_misalignment", "down", "up"]


def up(delta: np.ndarray, epsilon: float) -> np.ndarray:
    """Where a scalar feature rose by more than ``epsilon``."""
    with np.errstate(invalid="ignore"):
        return delta.reshape(-1) > epsilon


def down(delta: np.ndarray, epsilon: float) -> np.ndarray:
    """Where a scalar feature fell by more than ``epsilon``."""
    with np.errstate(invalid="ignore"):
        return delta.reshape(-1) < -epsilon


def direction_misalignment(delta: np.ndarray, reference: np.ndarray) -> np.ndarray:
    """1 - cos(angle between each change and the reference vector); NaN where undefined."""
    norms = np.linalg.norm(delta, axis=1) * np.linalg.norm(reference, axis=1)
    with np.errstate(invalid="ignore", divide="ignore"):
        cosine = np.einsum("ij,ij->i", delta, reference) / norms
    return 1.0 - cosine


def direction(
    delta: np.ndarray, reference: np.ndarray, epsilon: float, epsilon_prime: float
) -> np.ndarray:
    """Where a vector feature changed by more than ``epsilon`` along ``reference``."""
    with np.errstate(invalid="ignore"):
        moved = np.linalg.norm(delta, axis=1) > epsilon
        aligned = direction_misalignment(delta, reference) < epsilon_prime
    return moved & aligned
