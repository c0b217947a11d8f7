"""The smoother of a recorded episode's poses: it must take out the registrations'
frame-to-frame noise, follow the odometry's turns across the wrap, fit its noise
levels from the data alone, and keep episodes apart."""

from __future__ import annotations

import numpy as np
import pytest

from grounding.smoothing import noise_levels, smooth_episode, smooth_poses
from playpen.config import apply_overrides
from playpen.measure.pose import pose_error
from playpen.stages.ground import exploration_poses


def _episode(rng: np.random.Generator, frames: int, sd_fix: float, sd_odo: float, yaw: float = 0.0):
    """A robot driving and turning at random: its true poses, its odometry (the true
    motion plus a random walk of error) and registrations (the truth plus white
    noise of ``sd_fix``, and half its number in radians in heading)."""
    drive = np.repeat(rng.uniform(0.0, 0.01, frames // 20 + 1), 20)[: frames - 1]
    turn = np.repeat(rng.uniform(-0.05, 0.05, frames // 20 + 1), 20)[: frames - 1]
    truth = np.zeros((frames, 3))
    truth[0, 2] = yaw
    odometry = np.zeros((frames, 3))
    for k in range(frames - 1):
        x, y, yaw = truth[k]
        truth[k + 1] = (x + drive[k] * np.cos(yaw), y + drive[k] * np.sin(yaw), yaw + turn[k])
        ahead = drive[k] + rng.normal(0.0, sd_odo)
        ox, oy, oyaw = odometry[k]
        odometry[k + 1] = (
            ox + ahead * np.cos(oyaw),
            oy + ahead * np.sin(oyaw),
            oyaw + turn[k] + rng.normal(0.0, sd_odo),
        )
    measured = truth + rng.normal(0.0, 1.0, truth.shape) * (sd_fix, sd_fix, sd_fix * 0.5)
    wrap = np.remainder(measured[:, 2] + np.pi, 2 * np.pi) - np.pi
    return truth, odometry, np.column_stack((measured[:, :2], wrap))


def _position_rms(poses: np.ndarray, truth: np.ndarray) -> float:
    return float(np.sqrt(np.mean(np.sum((poses[:, :2] - truth[:, :2]) ** 2, axis=1))))


def _heading_rms(poses: np.ndarray, truth: np.ndarray) -> float:
    error = np.remainder(poses[:, 2] - truth[:, 2] + np.pi, 2 * np.pi) - np.pi
    return float(np.sqrt(np.mean(error**2)))


def test_smoothing_takes_out_most_of_the_registrations_noise() -> None:
    rng = np.random.default_rng(7)
    truth, odometry, measured = _episode(rng, 2000, sd_fix=0.003, sd_odo=0.0005)
    smoothed = smooth_episode(measured, odometry)
    assert _position_rms(smoothed, truth) < 0.5 * _position_rms(measured, truth)
    assert _heading_rms(smoothed, truth) < 0.6 * _heading_rms(measured, truth)
    step = np.linalg.norm(np.diff(smoothed[:, :2] - truth[:, :2], axis=0), axis=1)
    raw = np.linalg.norm(np.diff(measured[:, :2] - truth[:, :2], axis=0), axis=1)
    assert np.median(step) < 0.3 * np.median(raw)


def test_noise_levels_are_read_from_the_data() -> None:
    rng = np.random.default_rng(3)
    _, odometry, measured = _episode(rng, 4000, sd_fix=0.003, sd_odo=0.0005)
    # the heading: registrations' noise 0.0015 rad, odometry's 0.0005 rad a frame
    turn = np.diff(np.unwrap(odometry[:, 2]))
    r, q = noise_levels(np.unwrap(measured[:, 2]), turn)
    assert np.sqrt(r) == pytest.approx(0.0015, rel=0.35)
    assert np.sqrt(q) == pytest.approx(0.0005, rel=0.35)


def test_smoothing_trusts_the_registrations_when_the_odometry_is_poor() -> None:
    """With odometry far noisier than the registrations the smoother must stay with
    the registrations (the noise levels are fitted, not assumed)."""
    rng = np.random.default_rng(11)
    truth, odometry, measured = _episode(rng, 1500, sd_fix=0.001, sd_odo=0.02)
    smoothed = smooth_episode(measured, odometry)
    assert _position_rms(smoothed, truth) < 1.1 * _position_rms(measured, truth)


def test_headings_are_followed_across_the_wrap() -> None:
    rng = np.random.default_rng(5)
    truth, odometry, measured = _episode(rng, 1500, sd_fix=0.002, sd_odo=0.0005, yaw=3.0)
    assert np.any(np.abs(np.diff(measured[:, 2])) > np.pi)  # its heading wraps
    smoothed = smooth_episode(measured, odometry)
    assert np.all(np.abs(smoothed[:, 2]) <= np.pi)
    assert _heading_rms(smoothed, truth) < _heading_rms(measured, truth)


def test_episodes_are_smoothed_apart_and_short_ones_kept() -> None:
    rng = np.random.default_rng(9)
    _, odo_a, meas_a = _episode(rng, 400, 0.003, 0.0005)
    truth_b, odo_b, meas_b = _episode(rng, 400, 0.003, 0.0005)
    shift = np.array([1.0, -0.5, 0.0])  # the second episode starts elsewhere
    poses = np.vstack((meas_a, meas_b + shift, meas_a[:2]))
    odometry = np.vstack((odo_a, odo_b, odo_a[:2]))
    episodes = np.repeat([0, 1, 2], [400, 400, 2])
    smoothed = smooth_poses(poses, odometry, episodes)
    np.testing.assert_array_equal(smoothed[:400], smooth_episode(meas_a, odo_a))
    np.testing.assert_array_equal(smoothed[400:800], smooth_episode(meas_b + shift, odo_b))
    np.testing.assert_array_equal(smoothed[800:], meas_a[:2])
    assert _position_rms(smoothed[400:800], truth_b + shift) < _position_rms(
        meas_b + shift, truth_b + shift
    )


def test_the_default_exploration_is_grounded_from_smoothed_poses(default_run) -> None:
    """On the default exploration the poses grounding reads are the robot's own,
    smoothed: off the truth by less from frame to frame, and no further overall;
    the switch and the truth ablation read the trace's poses as they are."""
    config, trace, _ = default_run
    truth = trace["truth_robot_pose"]
    smoothed = exploration_poses(config, trace)
    raw, smooth = pose_error(trace["robot_pose"], truth), pose_error(smoothed, truth)
    assert smooth.jitter_median_m < 0.5 * raw.jitter_median_m
    assert smooth.position_p95_m <= raw.position_p95_m
    assert smooth.heading_p95_deg <= raw.heading_p95_deg
    for off in ("grounding.localise.smooth=false", 'grounding.pose_source="truth"'):
        as_recorded = exploration_poses(apply_overrides(config, [off]), trace)
        np.testing.assert_array_equal(as_recorded, trace["robot_pose"])
