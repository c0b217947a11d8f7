"""Checking raw scans and turning returns into points in the map frame.

Treatment of odd ranges, the same everywhere in grounding:

- NaN: the ray is missing. It gives no free-space evidence and is never part
  of an object.
- +inf, or a range at or beyond ``max_range``: no return. The ray is free space
  up to ``max_range`` and is never part of an object.
- A negative range, -inf, a scan whose length differs from the angles, or a
  pose that is not (x, y, yaw): :class:`BadScan`, naming what came.
"""

from __future__ import annotations

import numpy as np

from grounding.errors import BadScan

__all__ = ["check_scans", "returns_mask", "to_map"]


def check_scans(ranges: np.ndarray, angles: np.ndarray, poses: np.ndarray) -> None:
    """Raise :class:`BadScan` unless ``ranges`` (frames x rays) fits ``angles`` and ``poses``."""
    if angles.ndim != 1 or angles.size == 0:
        raise BadScan(f"angles: expected a non-empty 1-D array, got shape {angles.shape}")
    if ranges.ndim != 2 or ranges.shape[1] != angles.size:
        raise BadScan(
            f"ranges: expected frames x {angles.size} (one per angle), got shape {ranges.shape}"
        )
    if poses.shape != (ranges.shape[0], 3):
        raise BadScan(
            f"robot poses: expected {ranges.shape[0]} x 3 (x, y, yaw), got shape {poses.shape}"
        )
    with np.errstate(invalid="ignore"):
        negative = ranges < 0
    if negative.any():
        frame, ray = np.argwhere(negative)[0]
        raise BadScan(
            f"ranges: expected ranges >= 0 (NaN for a missing ray, inf for no return), "
            f"got {ranges[frame, ray]} at frame {frame}, ray {ray}"
        )
    if not np.isfinite(poses).all():
        frame = int(np.flatnonzero(~np.isfinite(poses).all(axis=1))[0])
        raise BadScan(f"robot poses: expected finite values, got {poses[frame]} at frame {frame}")


def returns_mask(ranges: np.ndarray, max_range: float) -> np.ndarray:
    """True where a ray hit something: finite and short of ``max_range``."""
    with np.errstate(invalid="ignore"):
        return np.isfinite(ranges) & (ranges < max_range)


def to_map(ranges: np.ndarray, angles: np.ndarray, pose: np.ndarray) -> np.ndarray:
    """Points (n x 2) in the map frame of rays at ``angles`` with ``ranges``, seen from ``pose``."""
    heading = angles + pose[2]
    return np.column_stack((pose[0] + ranges * np.cos(heading), pose[1] + ranges * np.sin(heading)))
