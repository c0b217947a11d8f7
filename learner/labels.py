"""Qualitative labels of change (paper, eqs. 9 and 10).

For a scalar feature with threshold eps: ``up`` where dp > eps, ``down`` where
dp < -eps. For a vector feature p_j and another vector feature p_k of the same
dimension: ``direction[p_k]`` where |dp_j| > eps and the cosine between dp_j
and p_k (at the step's start) exceeds 1 - eps'; ``against[p_k]`` (beyond the
paper) where |dp_j| > eps and the cosine with -p_k does: the change opposes
p_k, as a robot reversing moves against its heading. An undefined change (NaN)
is never labelled. :func:`labelled` reads which of these a law's description
asks for.
"""

from __future__ import annotations

import numpy as np

__all__ = ["against", "direction", "direction_misalignment", "down", "labelled", "up"]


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


def against(
    delta: np.ndarray, reference: np.ndarray, epsilon: float, epsilon_prime: float
) -> np.ndarray:
    """Where a vector feature changed by more than ``epsilon`` opposite to ``reference``."""
    return direction(delta, -np.asarray(reference), epsilon, epsilon_prime)


def labelled(
    mode: str,
    delta: np.ndarray,
    epsilon: float,
    epsilon_prime: float | None = None,
    reference: np.ndarray | None = None,
) -> np.ndarray:
    """Where the change a description of ``mode`` (``up``, ``down``, ``direction``,
    ``against``) names happened; the last two need ``epsilon_prime`` and the
    reference feature's values."""
    if mode == "up":
        return up(delta, epsilon)
    if mode == "down":
        return down(delta, epsilon)
    if mode not in ("direction", "against"):
        raise ValueError(f"label: expected up, down, direction or against, got {mode!r}")
    if epsilon_prime is None or reference is None:
        raise ValueError(f"label {mode!r}: needs eps' and the reference feature")
    label = direction if mode == "direction" else against
    return label(delta, reference, epsilon, epsilon_prime)
