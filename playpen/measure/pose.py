"""How far the robot's own estimate of its pose is from the simulator's truth
(benchmarks and tests only): the position error's quantiles in metres and the
heading error's in degrees, over every frame of a trace, and how much the position
error moves from one frame to the next (its jitter: what a change read over a few
frames in the room's frame suffers)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["PoseError", "pose_error"]


@dataclass(frozen=True)
class PoseError:
    """Error of a pose estimate against the truth, over ``frames`` frames; ``jitter_median_m``
    is the median change of the position error from one frame to the next."""

    frames: int
    position_median_m: float
    position_p95_m: float
    position_max_m: float
    heading_p95_deg: float
    heading_max_deg: float
    jitter_median_m: float


def pose_error(estimate: np.ndarray, truth: np.ndarray) -> PoseError:
    """The error of ``estimate`` against ``truth``, both frames x (x, y, yaw)."""
    estimate, truth = np.asarray(estimate, dtype=float), np.asarray(truth, dtype=float)
    if (
        estimate.shape != truth.shape
        or estimate.ndim != 2
        or estimate.shape[1:] != (3,)
        or not len(estimate)
    ):
        raise ValueError(
            f"poses: expected two arrays of frames x 3 alike (at least one frame), "
            f"got {estimate.shape} and {truth.shape}"
        )
    offset = estimate[:, :2] - truth[:, :2]
    position = np.hypot(*offset.T)
    jitter = np.hypot(*np.diff(offset, axis=0).T) if len(offset) > 1 else np.zeros(1)
    turn = estimate[:, 2] - truth[:, 2]
    heading = np.degrees(np.abs(np.arctan2(np.sin(turn), np.cos(turn))))
    return PoseError(
        frames=len(position),
        position_median_m=float(np.median(position)),
        position_p95_m=float(np.quantile(position, 0.95)),
        position_max_m=float(position.max()),
        heading_p95_deg=float(np.quantile(heading, 0.95)),
        heading_max_deg=float(heading.max()),
        jitter_median_m=float(np.median(jitter)),
    )
