"""Smoothing a recorded episode's poses: each frame's registration and the odometry between.

While it acts, the robot knows its pose only from what it has sensed so far:
each scan registered to the background (:mod:`grounding.localise`). Each
registration is off by a millimetre or two, and off independently of the
frames before (on the default exploration the estimate's error moves by
2.4 mm a frame, median, about as much as the error itself), so an object's
position read in the room's frame jitters by as much from frame to frame.
Learning comes after the episode, when every frame's scan and the wheel
odometry between the frames are known: each pose can then be read from the
registrations on both sides of it, joined by the odometry, and most of that
jitter goes. This is the refine step of the small SLAM the exploration runs
(the back end's fixed-interval smoother), and it uses nothing but what the
robot sensed.

**The model.** Heading first, then position. For the heading ``h``, with
the registrations ``z`` and the odometry's turn ``d`` between frames, the
smoothed headings minimise

    sum_k (h_k - z_k)^2 / r + sum_k (h_k+1 - h_k - d_k)^2 / q

where ``r`` is the variance of a registration's error and ``q`` that of the
odometry's per-frame error (a random walk): the maximum a posteriori
trajectory of a linear-Gaussian model, solved exactly as one tridiagonal
system (the Rauch-Tung-Striebel smoother's answer, in one banded solve).
Position is smoothed the same way, each axis on its own, the odometry's
travel turned into the room's frame by the smoothed heading.

**The noise, from the data.** Neither variance is configured: a lag-``L``
residual, the registrations' change over ``L`` frames less the odometry's,
has variance ``2 r + L q``, so a straight-line fit of the residuals' variance
(robust: from their median absolute deviation) over a few lags gives both,
per episode, from what the robot sensed. A slower, faster or noisier robot
gets its own.

**An object's readings.** An object's position is registered afresh each
frame too, with white noise of its own (the laser's, through the model's
fit). :func:`reading_noise` measures it the same way, from the changes over
the same lags within one *stretch* (a run of frames reading one thing, no
odometry: ``q`` is then what the thing itself moves), and
:func:`stretch_means` reads each frame as the mean of the readings centred
on it within its stretch: a steady motion is kept, white noise's variance is
divided by the frames averaged. The application decides when (``playpen.averaging``).

Everything here takes plain arrays, like the rest of grounding.
"""

from __future__ import annotations

import numpy as np
from scipy.linalg import solve_banded

__all__ = ["noise_levels", "reading_noise", "smooth_episode", "smooth_poses", "stretch_means"]

LAGS = (1, 2, 3, 4, 6, 8)
"""The lags (frames) whose residuals' variance the noise levels are fitted to."""

_MAD_SD = 1.4826  # a normal variable's sd over its median absolute deviation
_FLOOR = 1e-14  # the least variance either term is given (a perfectly exact input)


def _spread(residual: np.ndarray) -> float:
    """The variance of ``residual``, read robustly from its median absolute deviation."""
    return float((_MAD_SD * np.median(np.abs(residual - np.median(residual)))) ** 2)


def _line(lags: list[int], variances: list[float]) -> tuple[float, float]:
    """``(r, q)`` of the straight line ``2 r + lag q`` fitted to the lags' variances."""
    design = np.column_stack((np.full(len(lags), 2.0), np.asarray(lags, dtype=float)))
    (r, q), *_ = np.linalg.lstsq(design, np.asarray(variances), rcond=None)
    return max(float(r), _FLOOR), max(float(q), _FLOOR)


def noise_levels(measured: np.ndarray, travel: np.ndarray) -> tuple[float, float]:
    """The variances ``(r, q)`` of one coordinate's registrations ``measured`` (n) and
    of the odometry's per-frame ``travel`` (n - 1), fitted to the residuals over
    :data:`LAGS` (see the module docstring); lags as long as the episode are left out."""
    moved = np.concatenate(([0.0], np.cumsum(travel)))
    lags = [lag for lag in LAGS if lag < len(measured) - 1]
    if not lags:
        return _FLOOR, _FLOOR
    variances = [
        _spread((measured[lag:] - measured[:-lag]) - (moved[lag:] - moved[:-lag])) for lag in lags
    ]
    return _line(lags, variances)


def reading_noise(values: np.ndarray, stretch: np.ndarray, least: int = 30) -> float | None:
    """The sd of the white noise in ``values`` (frames x dim, NaN where not read), from
    the changes over :data:`LAGS` between frames of one ``stretch`` (a label per frame:
    frames with one label >= 0 are readings of one thing, contiguous): the same fit as
    :func:`noise_levels` with no odometry, ``2 r + lag q`` where ``q`` is now what the
    thing itself moves; ``r`` is the mean of the axes'. None when a lag has fewer than
    ``least`` pairs of readings."""
    stretch = np.asarray(stretch)
    if not len(stretch):
        return None
    values = np.asarray(values, dtype=float).reshape(len(stretch), -1)
    read = np.isfinite(values).all(axis=1) & (stretch >= 0)
    variances = []
    for lag in LAGS:
        pair = read[lag:] & read[:-lag] & (stretch[lag:] == stretch[:-lag])
        if pair.sum() < least:
            return None
        change = (values[lag:] - values[:-lag])[pair]
        variances.append(
            float(np.mean([_spread(change[:, axis]) for axis in range(values.shape[1])]))
        )
    r, _ = _line(list(LAGS), variances)
    return float(np.sqrt(r))


def stretch_means(values: np.ndarray, stretch: np.ndarray, frames: int) -> np.ndarray:
    """``values`` (frames x dim) each replaced by the mean of the ``frames`` readings
    centred on it (an odd number; an even one is read as the next odd), or of fewer
    where the stretch ends or a reading is missing nearer: the widest centred window
    whose every frame is read and of the frame's own ``stretch`` (labels as in
    :func:`reading_noise`). A centred mean keeps a steady motion as it was and
    divides white noise's variance by the frames averaged. Frames not read, or of
    no stretch (label < 0), keep their values."""
    values = np.asarray(values, dtype=float)
    stretch = np.asarray(stretch)
    if not len(stretch):
        return values.copy()
    flat = values.reshape(len(stretch), -1)
    n = len(flat)
    read = np.isfinite(flat).all(axis=1) & (stretch >= 0)
    reach = np.where(read, 0, -1)
    for k in range(1, frames // 2 + 1):
        grow = np.zeros(n, dtype=bool)
        t = np.arange(k, n - k)
        grow[t] = (
            (reach[t] == k - 1)
            & read[t - k]
            & read[t + k]
            & (stretch[t - k] == stretch[t])
            & (stretch[t + k] == stretch[t])
        )
        reach[grow] = k
    total = np.concatenate(
        (np.zeros((1, flat.shape[1])), np.cumsum(np.where(read[:, None], flat, 0.0), axis=0))
    )
    out = flat.copy()
    t = np.flatnonzero(reach > 0)
    r = reach[t]
    out[t] = (total[t + r + 1] - total[t - r]) / (2 * r + 1)[:, None]
    return out.reshape(values.shape)


def _smoothed(measured: np.ndarray, travel: np.ndarray, r: float, q: float) -> np.ndarray:
    """The minimiser of the module docstring's sum for one coordinate."""
    n = len(measured)
    fit, step = 1.0 / r, 1.0 / q
    banded = np.zeros((3, n))
    banded[1] = fit
    banded[1, :-1] += step
    banded[1, 1:] += step
    banded[0, 1:] = -step
    banded[2, :-1] = -step
    rhs = fit * measured
    rhs[:-1] -= step * travel
    rhs[1:] += step * travel
    return solve_banded((1, 1), banded, rhs)


def _travel(odometry: np.ndarray, heading: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The odometry's travel between frames (robot frame), turned into the room's frame
    by ``heading`` at the frame it starts from."""
    dx, dy = np.diff(odometry[:, 0]), np.diff(odometry[:, 1])
    c, s = np.cos(odometry[:-1, 2]), np.sin(odometry[:-1, 2])
    ahead, left = c * dx + s * dy, -s * dx + c * dy
    c, s = np.cos(heading[:-1]), np.sin(heading[:-1])
    return c * ahead - s * left, s * ahead + c * left


def smooth_episode(poses: np.ndarray, odometry: np.ndarray) -> np.ndarray:
    """One episode's ``poses`` (frames x 3: x, y, yaw as localised, frame by frame)
    smoothed with its dead-reckoned ``odometry`` (frames x 3); yaw wrapped to
    [-pi, pi). Fewer than three frames are returned as they are."""
    poses = np.asarray(poses, dtype=float)
    odometry = np.asarray(odometry, dtype=float)
    if len(poses) < 3:
        return poses.copy()
    measured = np.unwrap(poses[:, 2])
    turn = np.diff(np.unwrap(odometry[:, 2]))
    heading = _smoothed(measured, turn, *noise_levels(measured, turn))
    out = np.empty_like(poses)
    out[:, 2] = np.remainder(heading + np.pi, 2 * np.pi) - np.pi
    # one noise level for both axes, fitted with the registered headings' travel
    rough = _travel(odometry, poses[:, 2])
    levels = [noise_levels(poses[:, axis], rough[axis]) for axis in (0, 1)]
    r, q = (float(np.mean(pair)) for pair in zip(*levels, strict=True))
    travel = _travel(odometry, heading)
    for axis in (0, 1):
        out[:, axis] = _smoothed(poses[:, axis], travel[axis], r, q)
    return out


def smooth_poses(poses: np.ndarray, odometry: np.ndarray, episodes: np.ndarray) -> np.ndarray:
    """Every episode of a trace smoothed on its own (:func:`smooth_episode`);
    ``episodes`` gives each frame's episode."""
    out = np.empty_like(np.asarray(poses, dtype=float))
    for episode in np.unique(episodes):
        rows = np.flatnonzero(episodes == episode)
        out[rows] = smooth_episode(poses[rows], odometry[rows])
    return out
